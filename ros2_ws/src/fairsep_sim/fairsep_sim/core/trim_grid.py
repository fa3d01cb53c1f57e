"""Computing the trim schedule: the nonlinear model's trim points over a (Mach, q) grid.

Each grid node (M, q) is flown at the altitude H where the vehicle's atmosphere gives that q at
that Mach number, q = rho(H) (M a(H))^2 / 2 (monotone in H, solved by bisection to 1e-9 m), and
trimmed there per configuration with :func:`fairsep_sim.core.trim.trim`: level unpowered flight,
omega_z = 0, the same definition as the scenario's fixed operating point. The result is a
:class:`fairsep_common.trim_schedule.OperatingPoints` the controller reads as data (the package
graph keeps fairsep_sim out of the controller): ``tools/trim_schedule.py`` writes it to
``fairsep_common/data/trim_schedules/<name>.yaml`` and a test keeps the shipped file current.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from fairsep_common.trim_schedule import OperatingPoints
from fairsep_sim.core.errors import ModelError
from fairsep_sim.core.longitudinal import IDX_OMEGA_Z, LongitudinalModel
from fairsep_sim.core.trim import trim
from fairsep_sim.core.vehicle import VehicleData

__all__ = ["DEFINITION", "altitude_for_dynamic_pressure", "compute_trim_schedule", "default_grid"]

#: The schedule's definition line (stored in the file and covered by its id).
DEFINITION = (
    "fairsep_sim.core.trim.trim per configuration: level unpowered flight (theta = 0,"
    " omega_z = 0) at the altitude giving q at Mach M in the vehicle's default atmosphere"
)

_BISECTIONS = 200
_ALTITUDE_TOLERANCE_M = 1.0e-9


def altitude_for_dynamic_pressure(model: LongitudinalModel, mach: float, q_pa: float) -> float:
    """The altitude [m] in the vehicle's envelope where Mach ``mach`` has dynamic pressure q.

    Raises:
        ModelError: no altitude in the envelope gives that q.
    """
    low, high = model.vehicle.envelope.altitude_range_m

    def q_at(altitude_m: float) -> float:
        air = model.atmosphere.properties(altitude_m)
        speed = mach * air.speed_of_sound_m_s
        return 0.5 * air.density_kg_m3 * speed * speed

    if not q_at(high) <= q_pa <= q_at(low):
        raise ModelError(
            f"q = {q_pa:g} Pa at Mach {mach:g} is outside the envelope's altitudes"
            f" [{low:g}, {high:g}] m"
        )
    for _ in range(_BISECTIONS):
        middle = 0.5 * (low + high)
        if q_at(middle) > q_pa:
            low = middle
        else:
            high = middle
        if high - low <= _ALTITUDE_TOLERANCE_M:
            break
    return 0.5 * (low + high)


def default_grid(vehicle: VehicleData) -> tuple[list[float], list[float]]:
    """The shipped grid: nodes through the vehicle's reference trim point (M0, q0).

    Mach M0 - 1.0 .. M0 + 0.4 in steps of 0.2, q from 0.6 q0 to 1.4 q0 in steps of 0.05 q0
    (the 40 s unpowered flight of ``separation-nonlinear`` stays inside: Mach 5.60 -> 5.20,
    q 103.8 -> about 92 kPa; so do the example Monte Carlo campaign's dispersed starts,
    Mach 5.4-5.8 at 20-22 km, q up to 1.26 q0).
    """
    model = LongitudinalModel(vehicle, vehicle.atmosphere())
    air = model.atmosphere.properties(vehicle.trim_altitude_m)
    speed = vehicle.trim_mach * air.speed_of_sound_m_s
    q0 = 0.5 * air.density_kg_m3 * speed * speed
    mach = [round(vehicle.trim_mach + 0.2 * k, 12) for k in range(-5, 3)]
    q = [q0 * (1.0 + 0.05 * k) for k in range(-8, 9)]
    return mach, q


def compute_trim_schedule(
    vehicle: VehicleData,
    mach_grid: Sequence[float],
    dynamic_pressure_grid_pa: Sequence[float],
    vehicle_name: str | None = None,
) -> OperatingPoints:
    """Trim every configuration at every grid node (module docstring).

    Args:
        vehicle: the vehicle data (nominal: what the flight computer carries).
        mach_grid: Mach nodes, strictly increasing.
        dynamic_pressure_grid_pa: q nodes [Pa], strictly increasing.
        vehicle_name: the name recorded in the schedule (default ``vehicle.name``).

    Returns:
        The schedule, modes in the vehicle's configuration order.

    Raises:
        ModelError / TrimError: a node outside the envelope or without a trim.
    """
    model = LongitudinalModel(vehicle, vehicle.atmosphere())
    names = vehicle.configuration_names
    n_mach, n_q = len(mach_grid), len(dynamic_pressure_grid_pa)
    x0 = np.zeros((len(names), n_mach, n_q, 2))
    u0 = np.zeros((len(names), n_mach, n_q))
    for i, mach in enumerate(mach_grid):
        for k, q_pa in enumerate(dynamic_pressure_grid_pa):
            altitude_m = altitude_for_dynamic_pressure(model, float(mach), float(q_pa))
            for j, name in enumerate(names):
                point = trim(model, name, float(mach), altitude_m)
                x0[j, i, k] = (float(point.x[IDX_OMEGA_Z]), point.alpha_rad)
                u0[j, i, k] = point.delta_e_rad
    return OperatingPoints(
        mode_names=names,
        mach_grid=np.asarray(mach_grid, dtype=np.float64),
        dynamic_pressure_grid_pa=np.asarray(dynamic_pressure_grid_pa, dtype=np.float64),
        x0=x0,
        u0_rad=u0,
        vehicle=vehicle.name if vehicle_name is None else vehicle_name,
        definition=DEFINITION,
    )
