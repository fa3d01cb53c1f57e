"""The compiled nonlinear step kernel against the readable reference path."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fairsep_sim.core.errors import ModelError
from fairsep_sim.core.kernel import NonlinearStepKernel, kernel_supports
from fairsep_sim.core.longitudinal import AeroIncrements
from fairsep_sim.core.scenario import load_scenario
from fairsep_sim.core.simulation import Simulation

SCENARIO = "separation-nonlinear"


def _simulation(**options: float) -> Simulation:
    return Simulation(load_scenario(SCENARIO), **options)  # type: ignore[arg-type]


def _kernel(sim: Simulation) -> NonlinearStepKernel:
    kernel = sim._kernel
    assert kernel is not None
    return kernel


def test_the_shipped_vehicle_flies_the_kernel() -> None:
    sim = _simulation(duration_s=0.01)
    assert kernel_supports(sim._model.atmosphere)
    assert sim._kernel is not None
    assert _simulation(duration_s=0.01, compiled=False)._kernel is None


def test_rates_agree_with_the_reference_on_random_states() -> None:
    # Random states over the model's sanity envelope (tests/sim/test_longitudinal.py), both
    # configurations, with and without the separation loads (times inside and outside the
    # disturbance window), commands inside and beyond the position limit.
    sim = _simulation(duration_s=0.01)
    kernel = _kernel(sim)
    model = sim._model
    names = sim._configuration_names
    bolt_s = sim.sequence.bolt_time_s
    rng = np.random.default_rng(20221)
    for _ in range(2000):
        z = np.array(
            (
                rng.uniform(1200.0, 2400.0),
                rng.uniform(-0.2, 0.2),
                rng.uniform(-0.3, 0.3),
                rng.uniform(-0.5, 0.5),
                rng.uniform(15e3, 40e3),
                rng.uniform(0.0, 1e5),
                rng.uniform(-0.35, 0.35),
            )
        )
        t_s = bolt_s + rng.uniform(-0.05, 0.3)
        configuration = int(rng.integers(1, 3))
        command = rng.uniform(-0.5, 0.5)
        loads = sim.sequence.increments(t_s)
        inside = bolt_s < t_s < bolt_s + sim.sequence.disturbance.end_offset_s  # type: ignore[union-attr]
        increments = AeroIncrements(loads.delta_c_l, loads.delta_c_d, loads.delta_c_mz)
        expected = np.empty(7)
        expected[:6] = model.derivatives(
            z[:6],
            float(z[6]),
            names[configuration - 1],
            increments if inside else AeroIncrements(),
            loads.bolt_torque_nm if inside else 0.0,
        )
        expected[6] = sim.actuator.rate(float(z[6]), command)
        got = kernel.rates(t_s, z, configuration, command)
        np.testing.assert_allclose(got, expected, rtol=1e-12, atol=0.0)


def test_a_run_through_the_separation_is_bit_identical_to_the_reference() -> None:
    # Separation at 0.1 s: the bolt pulse, every increment knot, the configuration switch and a
    # command that saturates the actuator's rate, all within 0.5 s.
    def fly(compiled: bool) -> np.ndarray:
        sim = _simulation(separation_time_s=0.1, duration_s=0.5, compiled=compiled)
        out = sim.reset()
        rows = []
        while not sim.done:
            command = 0.3 * math.sin(40.0 * out.t_s) - 2.0 * out.state.omega_z_rad_s
            out = sim.step(command)
            rows.append(sim._z.copy())
        return np.array(rows)

    compiled, reference = fly(True), fly(False)
    assert np.array_equal(compiled, reference)
    assert np.max(np.abs(np.diff(compiled[:, 6]))) == pytest.approx(
        math.radians(300.0) * 1e-3, rel=1e-9
    )  # the rate limit was reached


def test_two_compiled_runs_are_bit_identical() -> None:
    def fly() -> np.ndarray:
        sim = _simulation(separation_time_s=0.1, duration_s=0.3)
        out = sim.reset()
        rows = []
        while not sim.done:
            out = sim.step(0.01 - 0.5 * out.state.omega_z_rad_s)
            rows.append(sim._z.copy())
        return np.array(rows)

    assert np.array_equal(fly(), fly())


def test_kernel_raises_the_reference_errors() -> None:
    kernel = _kernel(_simulation(duration_s=0.01))
    z = np.array((1650.0, 0.0, 0.02, 0.0, 21e3, 0.0, 0.0))
    bad_speed = z.copy()
    bad_speed[0] = -1.0
    with pytest.raises(ModelError, match="speed_m_s"):
        kernel.advance(bad_speed, 0.0, 0.0)
    for altitude_m in (-6e3, 2e5, math.nan):
        high = z.copy()
        high[4] = altitude_m
        with pytest.raises(ModelError, match="altitude_m"):
            kernel.advance(high, 0.0, 0.0)
        with pytest.raises(ModelError, match="altitude_m"):
            kernel.rates(0.0, high, 1, 0.0)
