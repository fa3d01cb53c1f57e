"""fairsep_common's law, trim interpolation and settling rule compiled as the batch kernel does.

The batch kernel (fairsep_sim.core.batch_kernel) compiles these functions from their one home;
compiled, they must give the bits the controller node gets from the plain Python.
"""

from __future__ import annotations

import math
from typing import Any

import numba
import numpy as np

from fairsep_common import control_law, settling, trim_schedule
from fairsep_sim.core import batch_kernel

assert batch_kernel.BATCH_METRICS  # importing the kernel registers the law's helpers with numba


def _compiled(function: Any) -> Any:
    return numba.njit(function)


def test_the_compiled_law_decides_to_the_bit() -> None:
    decide = _compiled(control_law.decide)
    fault = _compiled(control_law.state_fault)
    rng = np.random.default_rng(17)
    gains = rng.normal(size=(400, 3))
    states = rng.normal(size=(400, 2)) * [1.5, 0.4]
    states[::37, 1] = math.nan
    points = rng.normal(size=(400, 3)) * [0.01, 0.05, 0.03]
    last = np.where(rng.uniform(size=400) < 0.5, math.nan, rng.normal(size=400) * 0.1)
    integrators = rng.normal(size=400) * 0.05
    transfers = np.where(rng.uniform(size=400) < 0.5, math.nan, rng.normal(size=400) * 0.2)
    root = rng.normal(size=(3, 3))
    p_row = (root @ root.T + 0.1 * np.eye(3))[2]
    rows = zip(gains, states, points, last, integrators, transfers, strict=True)
    for gain, (omega, alpha), (x00, x01, u0), held, xi, transfer in rows:
        arguments = (omega, alpha, 5.6, 1e5, True, 3.0, 0.6, math.nan, 0.05)
        code = control_law.state_fault(*arguments)
        assert fault(*arguments) == code
        for limit in (0.2, math.inf):
            for row in (gain, np.ascontiguousarray(gain[:2])):  # with and without integrator
                law = (
                    omega,
                    alpha,
                    x00,
                    x01,
                    u0,
                    row,
                    limit,
                    code,
                    held,
                    xi,
                    transfer,
                    p_row,
                    1e-3,
                )
                expected = control_law.decide(*law)
                actual = decide(*law)
                assert np.array_equal(actual, expected, equal_nan=True)
    assert any(control_law.state_fault(o, a, 5.6, 1e5, True, 3.0, 0.6, 0.0, 1.0) for o, a in states)


def test_the_compiled_interpolation_is_the_schedules_to_the_bit() -> None:
    bracket = _compiled(trim_schedule.bracket)
    bilinear = _compiled(trim_schedule.bilinear)
    rng = np.random.default_rng(19)
    mach_grid = np.array([5.0, 5.4, 5.8, 6.2])
    q_grid = np.array([6e4, 9e4, 1.3e5])
    table = rng.normal(size=(4, 3))
    for mach, q in zip(rng.uniform(4.8, 6.4, 300), rng.uniform(5e4, 1.4e5, 300), strict=True):
        mach_at, q_at = bracket(mach_grid, mach), bracket(q_grid, q)
        assert mach_at == trim_schedule.bracket(mach_grid, mach)
        assert bilinear(table, mach_at, q_at) == trim_schedule.interpolate(
            table, mach_grid, q_grid, mach, q
        )


def test_the_compiled_settling_rule_is_analyzes_to_the_bit() -> None:
    rule = _compiled(settling.settling_time)
    rng = np.random.default_rng(23)
    times = np.arange(2001) * 1e-3
    for _ in range(50):
        decay = rng.uniform(1.0, 30.0)
        deviation = np.exp(-decay * times) * np.cos(rng.uniform(5, 40) * times)
        deviation[-rng.integers(1, 50) :] *= rng.uniform(0.0, 2.0)
        t_from = float(times[rng.integers(0, 1500)])
        expected = settling.settling_time(times, deviation, t_from, settling.SETTLING_BAND)
        actual = rule(times, deviation, t_from, settling.SETTLING_BAND)
        assert np.array_equal(actual, expected, equal_nan=True)


def test_the_compiled_band_settling_rule_is_the_campaigns_to_the_bit() -> None:
    rule = _compiled(settling.band_settling_time)
    rng = np.random.default_rng(29)
    times = np.arange(2001) * 1e-3
    for _ in range(50):
        decay = rng.uniform(1.0, 30.0)
        omega = rng.uniform(0.0, 0.2) * np.exp(-decay * times) * np.cos(rng.uniform(5, 40) * times)
        alpha = rng.uniform(0.0, 0.05) * np.exp(-decay * times)
        alpha[-rng.integers(1, 50) :] *= rng.uniform(0.0, 3.0)
        t_from = float(times[rng.integers(0, 1500)])
        bands = (settling.OMEGA_BAND_RAD_S, settling.ALPHA_BAND_RAD)
        expected = settling.band_settling_time(times, omega, alpha, t_from, *bands)
        assert rule(times, omega, alpha, t_from, *bands) == expected or (
            math.isnan(expected) and math.isnan(rule(times, omega, alpha, t_from, *bands))
        )
