"""What a :class:`fairsep_sim.core.simulation.Simulation` returns: per-step and per-run records.

Plain frozen dataclasses in SI units and radians (fields as in fairsep_msgs' VehicleState,
AeroDisturbance and SeparationEvent), importable without building a simulation.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

__all__ = [
    "DisturbanceData",
    "OperatingPoint",
    "RunResult",
    "SeparationPhaseChange",
    "StepOutput",
    "VehicleStateData",
]

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True)
class VehicleStateData:
    """Vehicle state at one step (fields of fairsep_msgs/VehicleState, SI and radians)."""

    omega_z_rad_s: float
    alpha_rad: float
    pitch_rad: float
    flight_path_angle_rad: float
    speed_m_s: float
    altitude_m: float
    downrange_m: float
    mach: float
    dynamic_pressure_pa: float
    delta_e_rad: float
    configuration: int


@dataclass(frozen=True)
class DisturbanceData:
    """Separation disturbance acting at one step (fields of fairsep_msgs/AeroDisturbance)."""

    delta_c_l: float
    delta_c_d: float
    delta_c_y: float
    delta_c_mz: float
    moment_z_nm: float
    bolt_torque_nm: float
    uncertainty_factor: tuple[float, ...]
    uncertainty_shape: tuple[int, int]
    #: The loads' direct contribution to d omega_z / dt at this state [rad/s^2]
    #: (:func:`fairsep_sim.core.simulation.load_state_rates`).
    state_rate_omega_z_rad_s2: float = 0.0
    #: The loads' direct contribution to d alpha / dt at this state [rad/s].
    state_rate_alpha_rad_s: float = 0.0


@dataclass(frozen=True)
class SeparationPhaseChange:
    """A separation phase began (fields of fairsep_msgs/SeparationEvent)."""

    phase: int
    t_s: float
    time_since_bolt_s: float
    relative_position_x_m: float
    relative_position_y_m: float


@dataclass(frozen=True)
class StepOutput:
    """What one reset/step returns: the state at step k, its disturbance, the phase changes."""

    step: int
    t_s: float
    state: VehicleStateData
    disturbance: DisturbanceData
    events: tuple[SeparationPhaseChange, ...]


@dataclass(frozen=True)
class OperatingPoint:
    """A trim point; a controller feeds back x - x_trim and adds the trim elevator.

    For linear scenarios alpha and delta_e are perturbations already, so both are 0.
    """

    alpha_rad: float
    delta_e_rad: float
    flight_path_angle_rad: float
    speed_m_s: float
    altitude_m: float
    mach: float
    dynamic_pressure_pa: float


@dataclass(frozen=True)
class RunResult:
    """A whole run as arrays over steps k = 0..n_steps (commands: k = 0..n_steps-1)."""

    scenario: str
    t_s: FloatArray
    omega_z_rad_s: FloatArray
    alpha_rad: FloatArray
    pitch_rad: FloatArray
    flight_path_angle_rad: FloatArray
    speed_m_s: FloatArray
    altitude_m: FloatArray
    downrange_m: FloatArray
    mach: FloatArray
    dynamic_pressure_pa: FloatArray
    delta_e_rad: FloatArray
    delta_e_command_rad: FloatArray
    configuration: npt.NDArray[np.int64]
    phase: npt.NDArray[np.int64]
    delta_c_l: FloatArray
    delta_c_d: FloatArray
    delta_c_y: FloatArray
    delta_c_mz: FloatArray
    moment_z_nm: FloatArray
    bolt_torque_nm: FloatArray
    events: tuple[SeparationPhaseChange, ...]
    operating_point: OperatingPoint
