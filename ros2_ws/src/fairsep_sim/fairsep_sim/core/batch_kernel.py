"""Compiled batch kernels for dispersion campaigns: many closed-loop runs in one call.

The campaign path of :mod:`fairsep_sim.core.dispersion`. Besides the sensor-noise generator that
both the reference path (:func:`fairsep_sim.core.dispersion.fly_one`) and the batch path use, so
that a run's noise is a pure function of (seed, step, channel), it holds the compiled loops over
runs and steps (see :func:`fly_nonlinear_batch` and :func:`fly_linear_batch`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any, Final, TypeVar, cast

import numba
import numpy as np
import numpy.typing as npt

from fairsep_sim.core.kernel import (
    _H,
    _LIMIT,
    _OK,
    _SWITCH,
    _TOLERANCE,
    _history,
    _rates,
)

__all__ = [
    "BATCH_METRICS",
    "LINEAR_SCALARS",
    "fly_linear_batch",
    "fly_nonlinear_batch",
    "sensor_noise",
]

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]

BATCH_METRICS: Final = (
    "peak_omega_z_rad_s",
    "peak_alpha_dev_rad",
    "peak_delta_e_rad",
    "time_saturated_s",
    "hold_steps",
    "switch_time_s",
    "settling_time_s",
    "settling_time_alpha_s",
    "final_omega_z_rad_s",
    "final_alpha_dev_rad",
    "diverged",
)
"""Column order of the kernels' metrics output (names of fairsep_sim.core.dispersion.METRICS)."""

(
    _M_PEAK_OMEGA,
    _M_PEAK_ALPHA,
    _M_PEAK_DELTA,
    _M_SATURATED,
    _M_HOLDS,
    _M_SWITCH,
    _M_SETTLING,
    _M_SETTLING_ALPHA,
    _M_FINAL_OMEGA,
    _M_FINAL_ALPHA,
    _M_DIVERGED,
) = range(11)

LINEAR_SCALARS: Final = (
    "substep_s",
    "time_constant_s",
    "position_limit_rad",
    "rate_limit_rad_s",
    "switch_time_s",
    "bolt_time_s",
    "window_end_s",
    "has_disturbance",
    "bolt_peak_nm",
    "bolt_duration_s",
    "tolerance_s",
)
"""Layout of the linear kernel's per-run ``scalars`` row."""
(
    _L_H,
    _L_TAU,
    _L_LIMIT,
    _L_RATE_LIMIT,
    _L_SWITCH,
    _L_BOLT,
    _L_WINDOW_END,
    _L_HAS_DISTURBANCE,
    _L_BOLT_PEAK,
    _L_BOLT_DURATION,
    _L_TOLERANCE,
) = range(11)

_F = TypeVar("_F", bound=Callable[..., Any])

_GOLDEN: Final = np.uint64(0x9E3779B97F4A7C15)
_MIX_1: Final = np.uint64(0xBF58476D1CE4E5B9)
_MIX_2: Final = np.uint64(0x94D049BB133111EB)
_TWO_POW_MINUS_53: Final = 1.0 / 9007199254740992.0


def _compiled(function: _F) -> _F:
    """numba.njit(cache=True), typed as the plain function (compiled on the first call)."""
    return cast(_F, numba.njit(cache=True)(function))


@_compiled
def _splitmix64(value: np.uint64) -> np.uint64:
    """One splitmix64 output for a 64-bit input (Steele, Lea, Flood 2014)."""
    z = value + _GOLDEN
    z = (z ^ (z >> np.uint64(30))) * _MIX_1
    z = (z ^ (z >> np.uint64(27))) * _MIX_2
    return z ^ (z >> np.uint64(31))


@_compiled
def sensor_noise(seed: int, step: int, channel: int) -> float:
    """A standard normal sample, a pure function of (seed, step, channel).

    Counter-based (splitmix64 hashes of the three integers, then Box-Muller), so a run's noise
    needs no generator state: any step of any run can be drawn alone, in any order, and the
    reference and batch paths draw the same numbers. Channel 0 is omega_z, 1 is alpha.

    Args:
        seed: the run's noise seed, 0 <= seed < 2**63.
        step: the control step k (>= 0).
        channel: the sensor channel (0 or 1).
    """
    key = _splitmix64(_splitmix64(np.uint64(seed)) ^ np.uint64(2 * step + channel))
    first = _splitmix64(key)
    second = _splitmix64(first)
    u1 = (float(first >> np.uint64(11)) + 1.0) * _TWO_POW_MINUS_53  # (0, 1]
    u2 = float(second >> np.uint64(11)) * _TWO_POW_MINUS_53  # [0, 1)
    value: float = math.sqrt(-2.0 * math.log(u1)) * math.cos(2.0 * math.pi * u2)
    return value


@_compiled
def _settling(
    values: FloatArray, n_states: int, first: int, period_s: float, t_from_s: float
) -> float:
    """fairsep_analysis's 2 % settling time of |values[first:n_states]| after t_from_s (NaN: None).

    The same decisions as fairsep_sim.core.dispersion.settling_time_s on the same samples.
    """
    if first >= n_states:
        return math.nan
    peak = 0.0
    for k in range(first, n_states):
        v = values[k]
        if not math.isfinite(v):
            return math.nan
        peak = max(peak, v)
    if peak == 0.0:
        return 0.0
    band = 0.02 * peak
    last = -1
    for k in range(n_states - 1, first - 1, -1):
        if values[k] > band:
            last = k
            break
    if last == n_states - 1:
        return math.nan
    t_next: float = (last + 1) * period_s
    return t_next - t_from_s


@_compiled
def _decide(  # noqa: PLR0917 (numba calls are positional)
    omega: float,
    alpha: float,
    mode: int,
    gains: FloatArray,
    x_trim: FloatArray,
    u_trim: FloatArray,
    u_limit: float,
    limits: FloatArray,
    last_good: float,
) -> tuple[float, int, int]:
    """SwitchingSupervisor.decide for one state: (command, saturated, hold).

    Range checks (non-finite, |omega_z|, |alpha|) reject the state: a hold of the last good
    command (u0_j if none, ``last_good`` NaN); else u = sat(u0_j + K_j (x - x0_j)).
    """
    j = mode - 1
    u0 = u_trim[j]
    if not (
        math.isfinite(omega)
        and math.isfinite(alpha)
        and abs(omega) <= limits[0]
        and abs(alpha) <= limits[1]
    ):
        held = u0 if math.isnan(last_good) else last_good
        return held, 0, 1
    dx0 = omega - x_trim[j, 0]
    dx1 = alpha - x_trim[j, 1]
    u_unsat = (gains[j, 0] * dx0 + gains[j, 1] * dx1) + u0
    u = min(max(u_unsat, -u_limit), u_limit)
    return u, 1 if u != u_unsat else 0, 0


@_compiled
def _rk4_nonlinear(  # noqa: PLR0917 (numba calls are positional)
    x: FloatArray,
    t_k_s: float,
    command_rad: float,
    substeps: int,
    configurations: FloatArray,
    scalars: FloatArray,
    knots: FloatArray,
    shapes: FloatArray,
    counts: IntArray,
    peaks: FloatArray,
    work: FloatArray,
) -> tuple[int, float]:
    """kernel._advance in place on x (the same operations), scratch rows in ``work`` (5 x 7)."""
    h = scalars[_H]
    half = 0.5 * h
    sixth = h / 6.0
    limit = scalars[_LIMIT]
    stage = work[0]
    k1 = work[1]
    k2 = work[2]
    k3 = work[3]
    k4 = work[4]
    for i in range(substeps):
        t_a = t_k_s + i * h
        c = configurations[1 if t_a + scalars[_TOLERANCE] >= scalars[_SWITCH] else 0]
        for stage_index in range(4):
            if stage_index == 0:
                t_stage = t_a
                for n in range(7):
                    stage[n] = x[n]
                k = k1
            elif stage_index == 1:
                t_stage = t_a + half
                for n in range(7):
                    stage[n] = x[n] + half * k1[n]
                k = k2
            elif stage_index == 2:
                t_stage = t_a + half
                for n in range(7):
                    stage[n] = x[n] + half * k2[n]
                k = k3
            else:
                t_stage = t_a + h
                for n in range(7):
                    stage[n] = x[n] + h * k3[n]
                k = k4
            status = _rates(
                t_stage,
                stage[0],
                stage[1],
                stage[2],
                stage[3],
                stage[4],
                stage[6],
                command_rad,
                c,
                scalars,
                knots,
                shapes,
                counts,
                peaks,
                k,
            )
            if status != _OK:
                return status, k[0]
        for n in range(7):
            x[n] = x[n] + sixth * (k1[n] + 2.0 * k2[n] + 2.0 * k3[n] + k4[n])
        x[6] = -limit if x[6] < -limit else min(x[6], limit)
    return _OK, 0.0


@_compiled
def _linear_rates(  # noqa: PLR0917 (numba calls are positional)
    t_s: float,
    omega: float,
    alpha: float,
    delta: float,
    target: float,
    c: FloatArray,
    scalars: FloatArray,
    knots: FloatArray,
    shapes: FloatArray,
    counts: IntArray,
    peaks: FloatArray,
    out: FloatArray,
) -> None:
    """Simulation._advance_linear's rates: (A + D F E) x + B delta + w(t), actuator rate."""
    w1 = 0.0
    w2 = 0.0
    bolt_s = scalars[_L_BOLT]
    if scalars[_L_HAS_DISTURBANCE] != 0.0 and bolt_s < t_s < scalars[_L_WINDOW_END]:
        tau_s = t_s - bolt_s
        bolt_nm = 0.0
        duration_s = scalars[_L_BOLT_DURATION]
        if 0.0 < tau_s < duration_s:
            bolt_nm = scalars[_L_BOLT_PEAK] * math.sin(math.pi * tau_s / duration_s)
        moment = c[8] * _history(knots[0], shapes[0], counts[0], peaks[0], tau_s) + bolt_nm
        w1 = c[6] * moment
        w2 = c[7] * _history(knots[1], shapes[1], counts[1], peaks[1], tau_s)
    rate = (target - delta) / scalars[_L_TAU]
    rate_limit = scalars[_L_RATE_LIMIT]
    rate = -rate_limit if rate < -rate_limit else min(rate, rate_limit)
    out[0] = c[0] * omega + c[1] * alpha + c[4] * delta + w1
    out[1] = c[2] * omega + c[3] * alpha + c[5] * delta + w2
    out[2] = rate


@_compiled
def _rk4_linear(  # noqa: PLR0917 (numba calls are positional)
    x: FloatArray,
    t_k_s: float,
    command_rad: float,
    substeps: int,
    coefficients: FloatArray,
    scalars: FloatArray,
    knots: FloatArray,
    shapes: FloatArray,
    counts: IntArray,
    peaks: FloatArray,
    work: FloatArray,
) -> None:
    """Simulation._advance_linear in place on x = [omega_z, alpha, delta_e]."""
    limit = scalars[_L_LIMIT]
    target = -limit if command_rad < -limit else min(command_rad, limit)
    h = scalars[_L_H]
    half = 0.5 * h
    sixth = h / 6.0
    k1 = work[1]
    k2 = work[2]
    k3 = work[3]
    k4 = work[4]
    omega = x[0]
    alpha = x[1]
    delta = x[2]
    for i in range(substeps):
        t_a = t_k_s + i * h
        c = coefficients[1 if t_a + scalars[_L_TOLERANCE] >= scalars[_L_SWITCH] else 0]
        _linear_rates(
            t_a, omega, alpha, delta, target, c, scalars, knots, shapes, counts, peaks, k1
        )
        _linear_rates(
            t_a + half,
            omega + half * k1[0],
            alpha + half * k1[1],
            delta + half * k1[2],
            target,
            c,
            scalars,
            knots,
            shapes,
            counts,
            peaks,
            k2,
        )
        _linear_rates(
            t_a + half,
            omega + half * k2[0],
            alpha + half * k2[1],
            delta + half * k2[2],
            target,
            c,
            scalars,
            knots,
            shapes,
            counts,
            peaks,
            k3,
        )
        _linear_rates(
            t_a + h,
            omega + h * k3[0],
            alpha + h * k3[1],
            delta + h * k3[2],
            target,
            c,
            scalars,
            knots,
            shapes,
            counts,
            peaks,
            k4,
        )
        omega += sixth * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0])
        alpha += sixth * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1])
        delta += sixth * (k1[2] + 2.0 * k2[2] + 2.0 * k3[2] + k4[2])
        delta = -limit if delta < -limit else min(delta, limit)
    x[0] = omega
    x[1] = alpha
    x[2] = delta


@_compiled
def _fly_batch(  # noqa: PLR0917 (numba calls are positional; one loop)
    linear: bool,
    x0: FloatArray,
    configurations: FloatArray,
    scalars: FloatArray,
    knots: FloatArray,
    shapes: FloatArray,
    counts: IntArray,
    peaks: FloatArray,
    substeps: int,
    period_s: float,
    n_steps: int,
    trigger_step: IntArray,
    t0_s: FloatArray,
    sensor: FloatArray,
    seeds: IntArray,
    gains: FloatArray,
    x_trim: FloatArray,
    u_trim: FloatArray,
    u_limit: float,
    limits: FloatArray,
    metrics: FloatArray,
    status: IntArray,
    fail_value: FloatArray,
    fail_step: IntArray,
) -> None:
    """Fly every run (row) to the end under the supervisor; metrics online, no trajectories."""
    n_runs = x0.shape[0]
    size = x0.shape[1]
    omega_buffer = np.empty(n_steps + 1)
    alpha_buffer = np.empty(n_steps + 1)
    work = np.empty((5, 7))
    x = np.empty(size)
    for r in range(n_runs):
        for n in range(size):
            x[n] = x0[r, n]
        switch_k = trigger_step[r]
        t0 = t0_s[r]
        omega_bias = sensor[r, 0]
        omega_sigma = sensor[r, 1]
        alpha_bias = sensor[r, 2]
        alpha_sigma = sensor[r, 3]
        seed = seeds[r]
        last_good = math.nan
        holds = 0
        saturated = 0
        peak_omega = 0.0
        peak_alpha = 0.0
        peak_delta = 0.0
        any_after = False
        status[r] = _OK
        for k in range(n_steps + 1):
            t_k = k * period_s
            if linear:
                omega = x[0]
                alpha = x[1]
                delta = x[2]
            else:
                omega = x[3]
                alpha = x[2] - x[1]
                delta = x[6]
            mode = 2 if k >= switch_k else 1
            omega_buffer[k] = abs(omega)
            alpha_buffer[k] = alpha
            if t_k >= t0:
                any_after = True
                peak_omega = max(peak_omega, abs(omega))
                peak_alpha = max(peak_alpha, abs(alpha - x_trim[mode - 1, 1]))
                peak_delta = max(peak_delta, abs(delta))
            if k == n_steps:
                break
            noise_omega = sensor_noise(seed, k, 0) if omega_sigma != 0.0 else 0.0
            noise_alpha = sensor_noise(seed, k, 1) if alpha_sigma != 0.0 else 0.0
            measured_omega = omega + omega_bias + omega_sigma * noise_omega
            measured_alpha = alpha + alpha_bias + alpha_sigma * noise_alpha
            u, clipped, hold = _decide(
                measured_omega,
                measured_alpha,
                mode,
                gains,
                x_trim,
                u_trim,
                u_limit,
                limits,
                last_good,
            )
            if hold:
                holds += 1
            else:
                last_good = u
            saturated += clipped
            if linear:
                _rk4_linear(
                    x,
                    t_k,
                    u,
                    substeps,
                    configurations[r],
                    scalars[r],
                    knots[r],
                    shapes[r],
                    counts[r],
                    peaks[r],
                    work,
                )
            else:
                code, value = _rk4_nonlinear(
                    x,
                    t_k,
                    u,
                    substeps,
                    configurations[r],
                    scalars[r],
                    knots[r],
                    shapes[r],
                    counts[r],
                    peaks[r],
                    work,
                )
                if code != _OK:
                    status[r] = code
                    fail_value[r] = value
                    fail_step[r] = k
                    break
        row = metrics[r]
        if status[r] != _OK:
            for m in range(row.size):
                row[m] = math.nan
            continue
        nan = math.nan
        row[_M_PEAK_OMEGA] = peak_omega if any_after else nan
        row[_M_PEAK_ALPHA] = peak_alpha if any_after else nan
        row[_M_PEAK_DELTA] = peak_delta if any_after else nan
        row[_M_SATURATED] = saturated * period_s
        row[_M_HOLDS] = float(holds)
        final_mode = 2 if n_steps >= switch_k else 1
        alpha_ref = x_trim[final_mode - 1, 1]
        row[_M_FINAL_OMEGA] = x[0] if linear else x[3]
        row[_M_FINAL_ALPHA] = alpha_buffer[n_steps] - alpha_ref
        row[_M_DIVERGED] = 1.0 if holds else 0.0
        if switch_k < n_steps:
            switch_time = switch_k * period_s
            row[_M_SWITCH] = switch_time
            row[_M_SETTLING] = _settling(omega_buffer, n_steps + 1, switch_k, period_s, switch_time)
            for k in range(n_steps + 1):
                alpha_buffer[k] = abs(alpha_buffer[k] - alpha_ref)
            row[_M_SETTLING_ALPHA] = _settling(
                alpha_buffer, n_steps + 1, switch_k, period_s, switch_time
            )
        else:
            row[_M_SWITCH] = nan
            row[_M_SETTLING] = nan
            row[_M_SETTLING_ALPHA] = nan


def fly_nonlinear_batch(**arrays: Any) -> None:
    """_fly_batch for the nonlinear model (keyword arrays, see fairsep_sim.core.dispersion)."""
    _fly_batch(False, *_ordered(arrays))


def fly_linear_batch(**arrays: Any) -> None:
    """_fly_batch for the linear model (keyword arrays, see fairsep_sim.core.dispersion)."""
    _fly_batch(True, *_ordered(arrays))


_ARGUMENTS: Final = (
    "x0",
    "configurations",
    "scalars",
    "knots",
    "shapes",
    "counts",
    "peaks",
    "substeps",
    "period_s",
    "n_steps",
    "trigger_step",
    "t0_s",
    "sensor",
    "seeds",
    "gains",
    "x_trim",
    "u_trim",
    "u_limit",
    "limits",
    "metrics",
    "status",
    "fail_value",
    "fail_step",
)


def _ordered(arrays: dict[str, Any]) -> list[Any]:
    return [arrays[name] for name in _ARGUMENTS]
