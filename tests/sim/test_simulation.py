"""Simulation step/run API, linear state fill, batched linear runs, closed-loop helper."""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np
import pytest

from fairsep_common.phases import SeparationPhase
from fairsep_sim.core.linear_batch import FactorTable, LinearBatchSimulation
from fairsep_sim.core.scenario import UncertaintySpec, load_scenario
from fairsep_sim.core.simulation import Simulation, SimulationError, simulate_closed_loop

GAINS = (np.array([[0.2, -1.5]]), np.array([[0.08, -0.4]]))


def test_step_api_and_linear_state_fill() -> None:
    sim = Simulation(load_scenario("paper-3.1-linear"), control_rate_hz=100.0, duration_s=0.05)
    assert sim.n_steps == 5
    assert sim.control_period_s == 0.01
    first = sim.reset()
    assert first.step == 0 and first.t_s == 0.0
    assert [e.phase for e in first.events] == [SeparationPhase.ARMED]
    assert first.events[0].time_since_bolt_s == -20.0
    state = first.state
    assert state.omega_z_rad_s == math.radians(1.0) and state.alpha_rad == 0.0
    # Trim condition computed from the atmosphere: Mach 5.6 at 21 km (PAPER_NOTES).
    assert math.isclose(state.speed_m_s, 1655.9, abs_tol=0.05)
    assert math.isclose(state.dynamic_pressure_pa, 103.8e3, rel_tol=1e-3)
    assert state.mach == 5.6 and state.altitude_m == 21000.0 and state.configuration == 1
    assert first.disturbance.uncertainty_shape == (0, 0)
    outputs = [sim.step(0.0) for _ in range(5)]
    assert [o.step for o in outputs] == [1, 2, 3, 4, 5]
    assert sim.done
    last = outputs[-1].state
    assert last.pitch_rad == last.flight_path_angle_rad + last.alpha_rad
    assert math.isclose(last.downrange_m, last.speed_m_s * 0.05)
    with pytest.raises(SimulationError, match="done"):
        sim.step(0.0)
    assert sim.reset().state == first.state


def test_uncertain_scenario_reports_f_and_loads() -> None:
    sim = Simulation(load_scenario("paper-3.2-linear-uncertain"), duration_s=20.2)
    result = sim.run(lambda o: 0.0)
    assert result.t_s.shape == (sim.n_steps + 1,)
    assert result.delta_e_command_rad.shape == (sim.n_steps,)
    during = (result.t_s > 20.0) & (result.t_s < 20.24)
    assert np.min(result.delta_c_mz[during]) < 0.0 < np.max(result.delta_c_mz[during])
    assert np.all(result.delta_c_mz[result.t_s < 20.0] == 0.0)
    np.testing.assert_allclose(
        result.moment_z_nm[during],
        result.dynamic_pressure_pa[during] * 0.4**2 * math.pi / 4 * 4.0 * result.delta_c_mz[during],
        rtol=1e-6,
    )
    output = sim.reset()
    assert output.disturbance.uncertainty_factor == (1.0,)
    assert output.disturbance.uncertainty_shape == (1, 1)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"control_rate_hz": 0.0}, "control_rate_hz"),
        ({"substeps": 0}, "substeps"),
        ({"duration_s": -1.0}, "duration_s"),
        ({"separation_time_s": -1.0}, "separation_time_s"),
    ],
)
def test_bad_arguments(kwargs: dict[str, float], message: str) -> None:
    with pytest.raises(SimulationError, match=message):
        Simulation(load_scenario("paper-3.1-linear"), **kwargs)  # type: ignore[arg-type]


def test_closed_loop_helper_switches_gains_at_the_phase() -> None:
    scenario = load_scenario("paper-3.1-linear")
    result = simulate_closed_loop(scenario, GAINS, duration_s=20.5)
    k = int(np.argmax(result.t_s >= 20.0))
    state = (result.omega_z_rad_s[k], result.alpha_rad[k])
    expected = GAINS[1][0, 0] * state[0] + GAINS[1][0, 1] * state[1]
    assert result.delta_e_command_rad[k] == expected
    before = GAINS[0][0, 0] * result.omega_z_rad_s[k - 1] + GAINS[0][0, 1] * result.alpha_rad[k - 1]
    assert result.delta_e_command_rad[k - 1] == before


def test_batched_linear_runs_equal_single_runs() -> None:
    scenario = load_scenario("paper-3.2-linear-uncertain")
    seeds = (11, 12, 13)
    options: dict[str, Any] = {
        "duration_s": 1.3,
        "control_rate_hz": 500.0,
        "separation_time_s": 1.0,
    }
    batch = LinearBatchSimulation(
        scenario, FactorTable.random((1, 1), seeds, 0.05, 1.3), **options
    ).run(GAINS)
    for n, seed in enumerate(seeds):
        single_scenario = dataclasses.replace(
            scenario, uncertainty=UncertaintySpec(profile="random", seed=seed, hold_time_s=0.05)
        )
        single = simulate_closed_loop(single_scenario, GAINS, **options)
        np.testing.assert_array_equal(batch.omega_z_rad_s[n], single.omega_z_rad_s)
        np.testing.assert_array_equal(batch.alpha_rad[n], single.alpha_rad)
        np.testing.assert_array_equal(batch.delta_e_rad[n], single.delta_e_rad)
        np.testing.assert_array_equal(batch.delta_e_command_rad[n], single.delta_e_command_rad)
    # The seeds matter (the test would pass vacuously otherwise).
    assert not np.array_equal(batch.omega_z_rad_s[0], batch.omega_z_rad_s[1])


def test_nonlinear_scenario_starts_in_trim_and_separates() -> None:
    scenario = load_scenario("separation-nonlinear")
    sim = Simulation(scenario, separation_time_s=0.1, duration_s=0.6)
    op = sim.operating_point
    first = sim.reset()
    assert math.isclose(first.state.alpha_rad, op.alpha_rad)
    assert first.state.delta_e_rad == op.delta_e_rad
    assert math.isclose(first.state.mach, 5.6, rel_tol=1e-9)
    result = sim.run(lambda o: op.delta_e_rad)
    quiet = result.t_s < 0.1
    assert np.max(np.abs(result.omega_z_rad_s[quiet])) < 1e-4  # trimmed: nothing happens
    assert np.max(np.abs(result.omega_z_rad_s)) > 1e-2  # the separation kicks the vehicle
    assert result.configuration[-1] == 2
