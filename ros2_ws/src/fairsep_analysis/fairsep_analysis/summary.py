"""The JSON-ready metrics of an analysed flight: run, separation and switch timing, lockstep."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from fairsep_analysis.alignment import AlignedCommands, AlignedStates
from fairsep_analysis.phase_metrics import SeparationTiming
from fairsep_analysis.reductions import nan_to_none
from fairsep_common.bag.reader import FlightLog
from fairsep_common.phases import PHASE_NAMES

__all__ = ["flight_summary"]

#: The command topic's name as the recorder stores it (fairsep_common.ros.topics, ROS-free here).
ELEVATOR_COMMAND_TOPIC_NAME = "/fairsep/elevator_cmd"


def flight_summary(  # noqa: PLR0917 - the results of every step
    log: FlightLog,
    states: AlignedStates,
    commands: AlignedCommands,
    switch: SeparationTiming,
    peaks_after_switch: tuple[float | None, float | None],
    gap_after: NDArray[np.int64],
    phases: dict[str, Any],
    certificate: dict[str, Any],
    mismatch_windows: list[dict[str, Any]],
) -> dict[str, Any]:
    """Step 10: the JSON-ready metrics: run, separation and switch timing, lockstep, phases."""
    t, step, dt = states.t, states.step, states.dt
    t0, switch_time, config_time = switch.t0, switch.switch_time, switch.config_time
    has_command = commands.has_command
    t_end = float(t[-1])
    counted = log.last_status is not None or bool(log.status_t_s.size)  # statuses recorded
    events = {PHASE_NAMES.get(phase, str(phase)): time_s for phase, time_s in log.separation_events}
    peak_omega, peak_alpha = peaks_after_switch
    return {
        "bag": str(log.bag_dir),
        "partial": log.partial,
        "partial_reason": log.partial_reason,
        "states": states.n_steps,
        "duplicate_states": states.duplicate_states,
        "first_step": int(step[0]),
        "last_step": int(step[-1]),
        "start_s": float(t[0]),
        "end_s": t_end,
        "duration_s": float(t_end - t[0]),
        "control_period_s": nan_to_none(dt),
        "message_counts": dict(log.message_counts),
        "separation": {
            "event_times_s": events,
            "bolt_fired_time_s": nan_to_none(t0),
            "lateral_push_done_time_s": nan_to_none(switch.t4),
            "switch_time_s": nan_to_none(switch_time),
            "switch_step": switch.switch_step,
            "switch_delay_after_bolt_fired_s": nan_to_none(switch_time - t0),
            "switch_delay_after_bolt_fired_steps": round((switch_time - t0) / dt)
            if math.isfinite((switch_time - t0) / dt)
            else None,
            "configuration_change_time_s": nan_to_none(config_time),
            "switch_minus_configuration_change_s": nan_to_none(switch_time - config_time),
            "peak_abs_omega_z_after_switch_rad_s": peak_omega,
            "peak_abs_alpha_deviation_after_switch_rad": peak_alpha,
        },
        "lockstep": {
            # Reconstructed over controller restarts (the last status alone restarts from 0).
            "late_steps": _total(phases, "late_steps") if counted else None,
            "missed_steps": _total(phases, "missed_steps") if counted else None,
            "rejected_states": _total(phases, "rejected_states") if counted else None,
            "controller_restarts": _total(phases, "controller_restarts"),
            "refused_messages": _total(phases, "refused_messages"),
            "commands_not_recorded": log.recorder_unseen.get(ELEVATOR_COMMAND_TOPIC_NAME, 0),
            "recorder_unseen": dict(log.recorder_unseen),
            "states_without_command": int(np.count_nonzero(~has_command)),
            "states_missing_from_bag": int(np.sum(gap_after)),
            "commands_without_recorded_state": int(
                np.count_nonzero(~np.isin(np.unique(log.command_step), step))
            ),
            "command_stamp_mismatches": commands.stamp_mismatch,
            "hold_steps": int(np.count_nonzero(commands.hold)),
            # Steps flown on a held command (late or missing answer), from the simulator's own
            # record (VehicleState.flown_command_held); None for a bag whose states lack it.
            "steps_flown_on_held_command": int(np.count_nonzero(commands.held))
            if commands.flown_recorded
            else None,
        },
        "phases": phases,
        "certificate": certificate,
        "mismatch_windows": mismatch_windows,
    }


def _total(phases: dict[str, Any], key: str) -> int:
    """A per-phase count summed over the phases."""
    return int(sum(int(phase[key]) for phase in phases.values()))
