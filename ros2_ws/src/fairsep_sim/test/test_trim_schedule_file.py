"""The shipped trim schedule is the nonlinear model's own trim, at the grid nodes and between."""

from __future__ import annotations

import math

import numpy as np

from fairsep_common.trim_schedule import load_trim_schedule
from fairsep_sim.core.longitudinal import LongitudinalModel
from fairsep_sim.core.scenario import load_scenario
from fairsep_sim.core.simulation import Simulation
from fairsep_sim.core.trim import trim
from fairsep_sim.core.trim_grid import (
    altitude_for_dynamic_pressure,
    compute_trim_schedule,
    default_grid,
)
from fairsep_sim.core.vehicle import load_vehicle

#: Bilinear interpolation error between nodes, measured at every cell centre: 0.0089 deg in
#: alpha and 0.0083 deg in delta_e at worst (the low-q corner, where trim alpha ~ 1/q bends most).
BETWEEN_NODES_RAD = math.radians(0.01)


def test_the_shipped_file_is_current_with_the_trim_routine() -> None:
    """Regenerate with tools/trim_schedule.py --write if this fails."""
    shipped = load_trim_schedule("default")
    vehicle = load_vehicle("default")
    mach, q = default_grid(vehicle)
    np.testing.assert_array_equal(shipped.mach_grid, mach)
    np.testing.assert_allclose(shipped.dynamic_pressure_grid_pa, q, rtol=1e-14, atol=0.0)
    fresh = compute_trim_schedule(vehicle, mach, q, "default")
    assert shipped.mode_names == fresh.mode_names == vehicle.configuration_names
    np.testing.assert_allclose(shipped.x0, fresh.x0, rtol=0.0, atol=1e-12)
    np.testing.assert_allclose(shipped.u0_rad, fresh.u0_rad, rtol=0.0, atol=1e-12)


def test_between_the_nodes_the_schedule_is_the_trim_within_the_stated_tolerance() -> None:
    schedule = load_trim_schedule("default")
    vehicle = load_vehicle("default")
    model = LongitudinalModel(vehicle, vehicle.atmosphere())
    worst = 0.0
    for i in range(schedule.mach_grid.size - 1):
        for k in range(schedule.dynamic_pressure_grid_pa.size - 1):
            mach = 0.5 * float(schedule.mach_grid[i] + schedule.mach_grid[i + 1])
            q_pa = 0.5 * float(
                schedule.dynamic_pressure_grid_pa[k] + schedule.dynamic_pressure_grid_pa[k + 1]
            )
            altitude_m = altitude_for_dynamic_pressure(model, mach, q_pa)
            for j, name in enumerate(schedule.mode_names):
                point = trim(model, name, mach, altitude_m)
                x0, u0 = schedule.at(j + 1, mach, q_pa)
                worst = max(worst, abs(x0[1] - point.alpha_rad), abs(u0 - point.delta_e_rad))
                assert x0[0] == 0.0
    assert 1e-5 < worst <= BETWEEN_NODES_RAD  # interpolated, not looked up, yet within 0.01 deg


def test_at_the_initial_condition_the_schedule_is_todays_fixed_trim() -> None:
    simulation = Simulation(load_scenario("separation-nonlinear"), duration_s=0.01)
    fixed = simulation.controller_trim(fixed=True)
    scheduled = simulation.controller_trim()
    assert scheduled.scheduled and not fixed.scheduled
    state = simulation.reset().state
    for mode in (1, 2):
        x_fixed, u_fixed = fixed.at(mode, state.mach, state.dynamic_pressure_pa)
        x_scheduled, u_scheduled = scheduled.at(mode, state.mach, state.dynamic_pressure_pa)
        # The node's altitude is solved to 1e-9 m: 1.2e-15 rad measured.
        np.testing.assert_allclose(x_scheduled, x_fixed, rtol=0.0, atol=1e-14)
        assert abs(u_scheduled - u_fixed) <= 1e-14
