"""The simulator's messages: the state and /clock as raw CDR, the disturbance, the events."""

from __future__ import annotations

from typing import Any

from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rosgraph_msgs.msg import Clock

from fairsep_common.ros.cdr import codec
from fairsep_common.ros.stamps import time_msg
from fairsep_msgs.msg import AeroDisturbance, ElevatorCommand, SeparationEvent, VehicleState
from fairsep_sim.core.simulation import StepOutput

__all__ = [
    "CLOCK_CDR",
    "COMMAND_CDR",
    "STATE_CDR",
    "STATE_FRAME_ID",
    "disturbance_msg",
    "event_msg",
    "run_status_msg",
    "state_cdr",
]

#: Raw CDR of the per-step messages (the state and /clock published, the command taken).
STATE_CDR = codec(VehicleState)
CLOCK_CDR = codec(Clock)
COMMAND_CDR = codec(ElevatorCommand)
#: The frame of the state, the disturbance and the events (header.frame_id).
STATE_FRAME_ID = "body"


def state_cdr(
    output: StepOutput,
    sec: int,
    nanosec: int,
    separation_phase: int,
    flown_command: tuple[int, bool] = (0, False),
) -> bytes:
    """The VehicleState of ``output`` as raw CDR (stamp ``sec``/``nanosec``), every field in
    STATE_CDR.leaf_names order.

    ``flown_command``: (step, held) of the command flown over the interval that ended at this
    state (VehicleState.flown_command_step / flown_command_held; held: not the answer to
    ``output.step - 1``).
    """
    state = output.state
    return STATE_CDR.encode(
        sec,
        nanosec,
        STATE_FRAME_ID,
        output.step,
        state.omega_z_rad_s,
        state.alpha_rad,
        state.pitch_rad,
        state.flight_path_angle_rad,
        state.speed_m_s,
        state.altitude_m,
        state.downrange_m,
        state.mach,
        state.dynamic_pressure_pa,
        state.delta_e_rad,
        state.configuration,
        separation_phase,
        *flown_command,
    )


def disturbance_msg(output: StepOutput, stamp: Time) -> AeroDisturbance:
    """The AeroDisturbance of ``output``: the separation loads, F(t) and the loads' state rates."""
    disturbance = output.disturbance
    msg = AeroDisturbance()
    msg.header.stamp = stamp
    msg.header.frame_id = STATE_FRAME_ID
    msg.step = output.step
    msg.delta_c_l = disturbance.delta_c_l
    msg.delta_c_d = disturbance.delta_c_d
    msg.delta_c_y = disturbance.delta_c_y
    msg.delta_c_mz = disturbance.delta_c_mz
    msg.moment_z = disturbance.moment_z_nm
    msg.bolt_torque = disturbance.bolt_torque_nm
    msg.uncertainty_factor = [float(v) for v in disturbance.uncertainty_factor]
    msg.uncertainty_rows, msg.uncertainty_cols = disturbance.uncertainty_shape
    msg.state_rate_omega_z = disturbance.state_rate_omega_z_rad_s2
    msg.state_rate_alpha = disturbance.state_rate_alpha_rad_s
    return msg


def event_msg(event: Any) -> SeparationEvent:
    """The SeparationEvent of one event of the separation sequence."""
    msg = SeparationEvent()
    msg.header.stamp = time_msg(event.t_s)
    msg.header.frame_id = STATE_FRAME_ID
    msg.phase = event.phase
    msg.time_since_bolt = event.time_since_bolt_s
    msg.relative_position_x = event.relative_position_x_m
    msg.relative_position_y = event.relative_position_y_m
    return msg


def run_status_msg(name: str, message: str, values: dict[str, str]) -> DiagnosticArray:
    """The run status ``scenario`` follows: one OK DiagnosticStatus with the run's figures."""
    status = DiagnosticStatus(
        level=DiagnosticStatus.OK,
        name=name,
        message=message,
        values=[KeyValue(key=key, value=value) for key, value in values.items()],
    )
    return DiagnosticArray(status=[status])
