"""Compiled batch kernels for dispersion campaigns: many closed-loop runs in one call.

The campaign path of :mod:`fairsep_sim.core.batch_simulation`. Besides the sensor-noise generator
that both the reference path (fairsep_montecarlo.reference_flight) and the batch path use, so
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
from numba.extending import register_jitable
from numba.np.unsafe.ndarray import to_fixed_tuple

from fairsep_common import control_law, settling, trim_schedule
from fairsep_sim.core.atmosphere import EARTH_RADIUS_M, STANDARD_GRAVITY_M_S2
from fairsep_sim.core.kernel import (
    _BAD_ALTITUDE,
    _BAD_SPEED,
    _BOLT,
    _BOLT_DURATION,
    _BOLT_PEAK,
    _C_D,
    _C_L,
    _C_MZ,
    _H,
    _H0,
    _HAS_DISTURBANCE,
    _HIGH,
    _HS,
    _LIMIT,
    _LOW,
    _OK,
    _RATE_LIMIT,
    _RHO0,
    _ROW,
    _SOUND,
    _SWITCH,
    _TAU,
    _TOLERANCE,
    _WINDOW_END,
    _history,
)

__all__ = [
    "BATCH_METRICS",
    "LINEAR_SCALARS",
    "MAX_KNOTS",
    "ROW_WIDTH",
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
"""Column order of the kernels' metrics output (names of fairsep_montecarlo.run_metrics.METRICS)."""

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


_fixed_tuple = cast(Callable[[FloatArray, int], tuple[float, ...]], to_fixed_tuple)
"""numba's to_fixed_tuple (an array row as a UniTuple of a compile-time length), typed."""


def _compiled(function: _F) -> _F:
    """numba.njit(cache=True), typed as the plain function (compiled on the first call)."""
    return cast(_F, numba.njit(cache=True)(function))


def _inlined(function: _F) -> _F:
    """numba.njit(inline="always"): inlined into its caller (no call, no reference counting)."""
    return cast(_F, numba.njit(cache=True, inline="always")(function))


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


# The law, the trim interpolation and the settling rule are fairsep_common's own source, compiled
# here and inlined into the cached callers (no disk cache of their own): the batch path decides,
# interpolates and measures exactly as the supervisor and analyze do. numba's disk cache of the
# callers is keyed on this file, not on fairsep_common's: after editing one of these functions,
# clear the cache (this package's __pycache__/batch_kernel.*.nbi and .nbc) or the batch flies the
# old one (fairsep_montecarlo's batch-equals-reference test then fails).
_bracket = numba.njit(inline="always")(trim_schedule.bracket)
"""fairsep_common.trim_schedule.bracket, compiled."""

_bilinear = numba.njit(inline="always")(trim_schedule.bilinear)
"""fairsep_common.trim_schedule.bilinear, compiled."""

for _helper in (control_law.feedback, control_law.saturate, control_law.held_command):
    register_jitable(inline="always")(_helper)  # callable from compiled decide

_state_fault = numba.njit(inline="always")(control_law.state_fault)
"""fairsep_common.control_law.state_fault, compiled."""

_law = numba.njit(inline="always")(control_law.decide)
"""fairsep_common.control_law.decide, compiled."""

_settling_time = numba.njit(inline="always")(settling.settling_time)
"""fairsep_common.settling.settling_time, compiled."""

_SETTLING_BAND: Final = settling.SETTLING_BAND


@_inlined
def _decide(  # noqa: PLR0917 (numba calls are positional)
    omega: float,
    alpha: float,
    mach: float,
    q_pa: float,
    mode: int,
    gains: FloatArray,
    trim_mach: FloatArray,
    trim_q: FloatArray,
    trim_x0: FloatArray,
    trim_u0: FloatArray,
    u_limit: float,
    limits: FloatArray,
    last_good: float,
) -> tuple[float, int, int]:
    """SwitchingSupervisor.decide for one state: (command, saturated, hold).

    The operating point (x0_j, u0_j) at (Mach, q) from the trim tables as OperatingPoints.at
    finds it (a fixed point: 1 x 1 tables, empty grids), the watchdog's range checks (a batch has
    no clock: never stale) and the law, all by fairsep_common's functions.
    """
    j = mode - 1
    mach_at = _bracket(trim_mach, mach)
    q_at = _bracket(trim_q, q_pa)
    u0 = _bilinear(trim_u0[j], mach_at, q_at)
    x00 = _bilinear(trim_x0[j, :, :, 0], mach_at, q_at)
    x01 = _bilinear(trim_x0[j, :, :, 1], mach_at, q_at)
    scheduled = trim_mach.shape[0] != 0
    fault = _state_fault(
        omega, alpha, mach, q_pa, scheduled, limits[0], limits[1], math.nan, math.inf
    )
    u, u_unsat = _law(omega, alpha, x00, x01, u0, gains[j], u_limit, fault, last_good)
    return u, 1 if u != u_unsat else 0, 0 if fault == control_law.ACCEPTED else 1


@_compiled
def _derivatives(  # noqa: PLR0917 (numba calls are positional)
    speed_m_s: float,
    gamma_rad: float,
    pitch_rad: float,
    omega_rad_s: float,
    altitude_m: float,
    delta_rad: float,
    command_rad: float,
    dcl: float,
    dcd: float,
    dcmz: float,
    bolt_nm: float,
    c: tuple[float, ...],
    air: tuple[float, ...],
    actuator: tuple[float, ...],
) -> tuple[int, float, float, float, float, float, float, float]:
    """dz/dt (eq. 8-9 with given separation loads, and the actuator rate), scalars only.

    fairsep_sim.core.kernel._rates after its loads, written with the same floating-point
    operations in the same order (test_dispersion.py: batch runs equal fly_one's, which flies
    the kernel, to the bit), but free of arrays, so numba needs no reference counting per call
    (``_rates`` costs ~2.5x more for that). Compiled once and called: inlined into the four RK4
    stages it is ~15 % faster but compiles 1.5x longer. ``c`` is a configuration row as a
    tuple (m, J_z, S, L, then C_D, C_L, C_mz in POLYNOMIAL_TERMS order), ``air`` (rho0, h0,
    scale height, speed of sound, lowest, highest altitude), ``actuator`` (time constant,
    position limit, rate limit).

    Returns:
        (status, the seven rates): status _OK, or _BAD_SPEED / _BAD_ALTITUDE with the
        offending value first.
    """
    if not 0.0 < speed_m_s < math.inf:
        return _BAD_SPEED, speed_m_s, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    if not air[4] <= altitude_m <= air[5]:  # also refuses NaN
        return _BAD_ALTITUDE, altitude_m, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    # Air (eq. 9 density law, isothermal speed of sound), flight condition.
    density_kg_m3 = air[0] * math.exp(-(altitude_m - air[1]) / air[2])
    a = pitch_rad - gamma_rad
    d = delta_rad
    mach = speed_m_s / air[3]
    q_pa = 0.5 * density_kg_m3 * speed_m_s * speed_m_s
    wb = omega_rad_s * c[3] / speed_m_s
    # Coefficients (AeroPolynomial.value, eq. 9 plus pitch damping) plus increments.
    c_d = (
        c[_C_D]
        + c[_C_D + 1] * a
        + c[_C_D + 2] * d
        + c[_C_D + 3] * mach
        + c[_C_D + 4] * a * a
        + c[_C_D + 5] * d * d
        + c[_C_D + 6] * a * d
        + c[_C_D + 7] * mach * a
        + c[_C_D + 8] * mach * d
        + c[_C_D + 9] * mach * mach
        + c[_C_D + 10] * wb
    ) + dcd
    c_l = (
        c[_C_L]
        + c[_C_L + 1] * a
        + c[_C_L + 2] * d
        + c[_C_L + 3] * mach
        + c[_C_L + 4] * a * a
        + c[_C_L + 5] * d * d
        + c[_C_L + 6] * a * d
        + c[_C_L + 7] * mach * a
        + c[_C_L + 8] * mach * d
        + c[_C_L + 9] * mach * mach
        + c[_C_L + 10] * wb
    ) + dcl
    c_mz = (
        c[_C_MZ]
        + c[_C_MZ + 1] * a
        + c[_C_MZ + 2] * d
        + c[_C_MZ + 3] * mach
        + c[_C_MZ + 4] * a * a
        + c[_C_MZ + 5] * d * d
        + c[_C_MZ + 6] * a * d
        + c[_C_MZ + 7] * mach * a
        + c[_C_MZ + 8] * mach * d
        + c[_C_MZ + 9] * mach * mach
        + c[_C_MZ + 10] * wb
    ) + dcmz
    q_s = q_pa * c[2]
    ratio = EARTH_RADIUS_M / (EARTH_RADIUS_M + altitude_m)
    g_m_s2 = STANDARD_GRAVITY_M_S2 * ratio * ratio
    sin_gamma = math.sin(gamma_rad)
    cos_gamma = math.cos(gamma_rad)
    # Actuator (ElevatorActuator.rate): first-order lag, position then rate limit.
    limit = actuator[1]
    target = -limit if command_rad < -limit else min(command_rad, limit)
    rate = (target - delta_rad) / actuator[0]
    rate_limit = actuator[2]
    return (
        _OK,
        -q_s * c_d / c[0] - g_m_s2 * sin_gamma,
        (q_s * c_l / c[0] - g_m_s2 * cos_gamma) / speed_m_s,
        omega_rad_s,
        (q_s * c[3] * c_mz + bolt_nm) / c[1],
        speed_m_s * sin_gamma,
        speed_m_s * cos_gamma,
        -rate_limit if rate < -rate_limit else min(rate, rate_limit),
    )


ROW_WIDTH: Final = _ROW
"""Width of a configuration row (the nonlinear kernel's; linear rows are zero-padded to it)."""

MAX_KNOTS: Final = 16
"""Most knots an increment history may have on the batch path (the shipped ones have 13)."""


_history_of = numba.njit(inline="always")(cast(Any, _history).py_func)
"""kernel._history (IncrementHistory.value): its source compiled again, inlined, for tuples (no
disk cache of its own: it lives in its cached callers)."""


@_inlined
def _loads(t_s: float, loads: Any) -> tuple[float, float, float, float]:
    """(dC_L, dC_D, dC_mz, bolt torque) at t_s (DisturbanceProfile.values), zero outside.

    ``loads``: (knots x 3, shapes x 3 as tuples, counts, peaks, bolt time, window end, bolt
    peak, bolt duration, has-disturbance flag), rows C_L, C_D, C_mz as in the kernel.
    """
    dcl = 0.0
    dcd = 0.0
    dcmz = 0.0
    bolt_nm = 0.0
    bolt_s = loads[8]
    if loads[12] != 0.0 and bolt_s < t_s < loads[9]:
        since_s = t_s - bolt_s
        counts = loads[6]
        peaks = loads[7]
        dcl = _history_of(loads[0], loads[3], counts[0], peaks[0], since_s)
        dcd = _history_of(loads[1], loads[4], counts[1], peaks[1], since_s)
        dcmz = _history_of(loads[2], loads[5], counts[2], peaks[2], since_s)
        duration_s = loads[11]
        if 0.0 < since_s < duration_s:
            bolt_nm = loads[10] * math.sin(math.pi * since_s / duration_s)
    return dcl, dcd, dcmz, bolt_nm


@_inlined
def _loads_tuple(  # noqa: PLR0917 (numba calls are positional)
    knots: FloatArray,
    shapes: FloatArray,
    counts: IntArray,
    peaks: FloatArray,
    bolt_s: float,
    window_end_s: float,
    bolt_peak_nm: float,
    bolt_duration_s: float,
    has_disturbance: float,
) -> Any:
    """The ``loads`` tuple of :func:`_loads` from one run's rows (built once per run)."""
    return (
        _fixed_tuple(knots[0], MAX_KNOTS),
        _fixed_tuple(knots[1], MAX_KNOTS),
        _fixed_tuple(knots[2], MAX_KNOTS),
        _fixed_tuple(shapes[0], MAX_KNOTS),
        _fixed_tuple(shapes[1], MAX_KNOTS),
        _fixed_tuple(shapes[2], MAX_KNOTS),
        (counts[0], counts[1], counts[2]),
        (peaks[0], peaks[1], peaks[2]),
        bolt_s,
        window_end_s,
        bolt_peak_nm,
        bolt_duration_s,
        has_disturbance,
    )


Tuple7 = tuple[float, float, float, float, float, float, float]


@_inlined
def _plus(x: Tuple7, factor: float, k: Tuple7) -> Tuple7:
    """x + factor k, component by component (kernel._advance's stage states)."""
    return (
        x[0] + factor * k[0],
        x[1] + factor * k[1],
        x[2] + factor * k[2],
        x[3] + factor * k[3],
        x[4] + factor * k[4],
        x[5] + factor * k[5],
        x[6] + factor * k[6],
    )


@_inlined
def _stage_rates(  # noqa: PLR0917 (numba calls are positional)
    t_s: float,
    s: Tuple7,
    command_rad: float,
    c: tuple[float, ...],
    air: tuple[float, ...],
    actuator: tuple[float, ...],
    loads: Any,
) -> tuple[int, float, Tuple7]:
    """kernel._rates at one RK4 stage: (status, failing value, rates)."""
    dcl, dcd, dcmz, bolt_nm = _loads(t_s, loads)
    r = _derivatives(
        s[0], s[1], s[2], s[3], s[4], s[6], command_rad, dcl, dcd, dcmz, bolt_nm, c, air, actuator
    )
    return r[0], r[1], (r[1], r[2], r[3], r[4], r[5], r[6], r[7])


@_inlined
def _rk4_nonlinear(  # noqa: PLR0917 (numba calls are positional)
    x: Tuple7,
    t_k_s: float,
    command_rad: float,
    substeps: int,
    c1: tuple[float, ...],
    c2: tuple[float, ...],
    air: tuple[float, ...],
    actuator: tuple[float, ...],
    loads: Any,
    h: float,
    tolerance: float,
    switch_s: float,
) -> tuple[int, float, Tuple7]:
    """kernel._advance on a state tuple (the same operations): (status, failing value, x)."""
    half = 0.5 * h
    sixth = h / 6.0
    limit = actuator[1]
    for i in range(substeps):
        t_a = t_k_s + i * h
        c = c2 if t_a + tolerance >= switch_s else c1
        st, v, k1 = _stage_rates(t_a, x, command_rad, c, air, actuator, loads)
        if st != _OK:
            return st, v, x
        st, v, k2 = _stage_rates(
            t_a + half, _plus(x, half, k1), command_rad, c, air, actuator, loads
        )
        if st != _OK:
            return st, v, x
        st, v, k3 = _stage_rates(
            t_a + half, _plus(x, half, k2), command_rad, c, air, actuator, loads
        )
        if st != _OK:
            return st, v, x
        st, v, k4 = _stage_rates(t_a + h, _plus(x, h, k3), command_rad, c, air, actuator, loads)
        if st != _OK:
            return st, v, x
        delta = x[6] + sixth * (k1[6] + 2.0 * k2[6] + 2.0 * k3[6] + k4[6])
        x = (
            x[0] + sixth * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]),
            x[1] + sixth * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]),
            x[2] + sixth * (k1[2] + 2.0 * k2[2] + 2.0 * k3[2] + k4[2]),
            x[3] + sixth * (k1[3] + 2.0 * k2[3] + 2.0 * k3[3] + k4[3]),
            x[4] + sixth * (k1[4] + 2.0 * k2[4] + 2.0 * k3[4] + k4[4]),
            x[5] + sixth * (k1[5] + 2.0 * k2[5] + 2.0 * k3[5] + k4[5]),
            -limit if delta < -limit else min(delta, limit),
        )
    return _OK, 0.0, x


@_inlined
def _linear_rates(  # noqa: PLR0917 (numba calls are positional)
    t_s: float,
    omega: float,
    alpha: float,
    delta: float,
    target: float,
    c: tuple[float, ...],
    actuator: tuple[float, ...],
    loads: Any,
) -> tuple[float, float, float]:
    """Simulation._advance_linear's rates: (A + D F E) x + B delta + w(t), actuator rate.

    ``c`` = (a11, a12, a21, a22, b1, b2, 1/J_z, -q S/(m V), q S L) of the active mode.
    """
    w1 = 0.0
    w2 = 0.0
    bolt_s = loads[8]
    if loads[12] != 0.0 and bolt_s < t_s < loads[9]:
        tau_s = t_s - bolt_s
        bolt_nm = 0.0
        duration_s = loads[11]
        if 0.0 < tau_s < duration_s:
            bolt_nm = loads[10] * math.sin(math.pi * tau_s / duration_s)
        counts = loads[6]
        peaks = loads[7]
        moment = c[8] * _history_of(loads[2], loads[5], counts[2], peaks[2], tau_s) + bolt_nm
        w1 = c[6] * moment
        w2 = c[7] * _history_of(loads[0], loads[3], counts[0], peaks[0], tau_s)
    rate = (target - delta) / actuator[0]
    rate_limit = actuator[2]
    rate = -rate_limit if rate < -rate_limit else min(rate, rate_limit)
    return (
        c[0] * omega + c[1] * alpha + c[4] * delta + w1,
        c[2] * omega + c[3] * alpha + c[5] * delta + w2,
        rate,
    )


@_inlined
def _rk4_linear(  # noqa: PLR0917 (numba calls are positional)
    x: tuple[float, float, float],
    t_k_s: float,
    command_rad: float,
    substeps: int,
    c1: tuple[float, ...],
    c2: tuple[float, ...],
    actuator: tuple[float, ...],
    loads: Any,
    h: float,
    tolerance: float,
    switch_s: float,
) -> tuple[float, float, float]:
    """Simulation._advance_linear on x = (omega_z, alpha, delta_e): the same operations."""
    limit = actuator[1]
    target = -limit if command_rad < -limit else min(command_rad, limit)
    half = 0.5 * h
    sixth = h / 6.0
    omega, alpha, delta = x
    for i in range(substeps):
        t_a = t_k_s + i * h
        c = c2 if t_a + tolerance >= switch_s else c1
        k1 = _linear_rates(t_a, omega, alpha, delta, target, c, actuator, loads)
        k2 = _linear_rates(
            t_a + half,
            omega + half * k1[0],
            alpha + half * k1[1],
            delta + half * k1[2],
            target,
            c,
            actuator,
            loads,
        )
        k3 = _linear_rates(
            t_a + half,
            omega + half * k2[0],
            alpha + half * k2[1],
            delta + half * k2[2],
            target,
            c,
            actuator,
            loads,
        )
        k4 = _linear_rates(
            t_a + h,
            omega + h * k3[0],
            alpha + h * k3[1],
            delta + h * k3[2],
            target,
            c,
            actuator,
            loads,
        )
        omega += sixth * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0])
        alpha += sixth * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1])
        delta += sixth * (k1[2] + 2.0 * k2[2] + 2.0 * k3[2] + k4[2])
        delta = -limit if delta < -limit else min(delta, limit)
    return omega, alpha, delta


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
    trim_mach: FloatArray,
    trim_q: FloatArray,
    trim_x0: FloatArray,
    trim_u0: FloatArray,
    u_limit: float,
    limits: FloatArray,
    metrics: FloatArray,
    status: IntArray,
    fail_value: FloatArray,
    fail_step: IntArray,
) -> None:
    """Fly every run (row) to the end under the supervisor; metrics online, no trajectories.

    The alpha metrics are about the operating point flown at each state: alpha0 of the
    answering mode at the state's Mach and q (``alpha_buffer`` holds alpha - alpha0).
    """
    n_runs = x0.shape[0]
    size = x0.shape[1]
    times = np.empty(n_steps + 1)
    omega_buffer = np.empty(n_steps + 1)
    alpha_buffer = np.empty(n_steps + 1)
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
        c1 = _fixed_tuple(configurations[r, 0], _ROW)
        c2 = _fixed_tuple(configurations[r, 1], _ROW)
        sc = scalars[r]
        if linear:
            air = (0.0, 0.0, 1.0, 1.0, 0.0, 0.0)  # unused
            actuator = (sc[_L_TAU], sc[_L_LIMIT], sc[_L_RATE_LIMIT])
            h = sc[_L_H]
            tolerance = sc[_L_TOLERANCE]
            switch_s = sc[_L_SWITCH]
            loads = _loads_tuple(
                knots[r],
                shapes[r],
                counts[r],
                peaks[r],
                sc[_L_BOLT],
                sc[_L_WINDOW_END],
                sc[_L_BOLT_PEAK],
                sc[_L_BOLT_DURATION],
                sc[_L_HAS_DISTURBANCE],
            )
        else:
            air = (sc[_RHO0], sc[_H0], sc[_HS], sc[_SOUND], sc[_LOW], sc[_HIGH])
            actuator = (sc[_TAU], sc[_LIMIT], sc[_RATE_LIMIT])
            h = sc[_H]
            tolerance = sc[_TOLERANCE]
            switch_s = sc[_SWITCH]
            loads = _loads_tuple(
                knots[r],
                shapes[r],
                counts[r],
                peaks[r],
                sc[_BOLT],
                sc[_WINDOW_END],
                sc[_BOLT_PEAK],
                sc[_BOLT_DURATION],
                sc[_HAS_DISTURBANCE],
            )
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
            if linear:
                mach = math.nan  # fixed operating points only (a schedule needs the model)
                q_pa = math.nan
            else:  # VehicleState.mach / dynamic_pressure: LongitudinalModel.flight_condition
                mach = x[0] / air[3]
                density = air[0] * math.exp(-(x[4] - air[1]) / air[2])
                q_pa = 0.5 * density * x[0] * x[0]
            # the flown point's alpha (OperatingPoints.at, as _decide interpolates it)
            alpha0 = _bilinear(
                trim_x0[mode - 1, :, :, 1], _bracket(trim_mach, mach), _bracket(trim_q, q_pa)
            )
            alpha_dev = alpha - alpha0
            times[k] = t_k
            omega_buffer[k] = abs(omega)
            alpha_buffer[k] = alpha_dev
            if t_k >= t0:
                any_after = True
                peak_omega = max(peak_omega, abs(omega))
                peak_alpha = max(peak_alpha, abs(alpha_dev))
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
                mach,
                q_pa,
                mode,
                gains,
                trim_mach,
                trim_q,
                trim_x0,
                trim_u0,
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
                x[0], x[1], x[2] = _rk4_linear(
                    (x[0], x[1], x[2]),
                    t_k,
                    u,
                    substeps,
                    c1,
                    c2,
                    actuator,
                    loads,
                    h,
                    tolerance,
                    switch_s,
                )
            else:
                code, value, state = _rk4_nonlinear(
                    (x[0], x[1], x[2], x[3], x[4], x[5], x[6]),
                    t_k,
                    u,
                    substeps,
                    c1,
                    c2,
                    air,
                    actuator,
                    loads,
                    h,
                    tolerance,
                    switch_s,
                )
                if code != _OK:
                    status[r] = code
                    fail_value[r] = value
                    fail_step[r] = k
                    break
                for n in range(7):
                    x[n] = state[n]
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
        row[_M_FINAL_OMEGA] = x[0] if linear else x[3]
        row[_M_FINAL_ALPHA] = alpha_buffer[n_steps]
        row[_M_DIVERGED] = 1.0 if holds else 0.0
        if switch_k < n_steps:
            switch_time = switch_k * period_s
            row[_M_SWITCH] = switch_time
            row[_M_SETTLING] = _settling_time(times, omega_buffer, switch_time, _SETTLING_BAND)[0]
            # from switch_k on, alpha_buffer holds the final mode's deviation
            row[_M_SETTLING_ALPHA] = _settling_time(
                times, alpha_buffer, switch_time, _SETTLING_BAND
            )[0]
        else:
            row[_M_SWITCH] = nan
            row[_M_SETTLING] = nan
            row[_M_SETTLING_ALPHA] = nan


def fly_nonlinear_batch(**arrays: Any) -> None:
    """_fly_batch for the nonlinear model (keyword arrays: fairsep_sim.core.batch_simulation)."""
    _fly_batch(False, *_ordered(arrays))


def fly_linear_batch(**arrays: Any) -> None:
    """_fly_batch for the linear model (keyword arrays: fairsep_sim.core.batch_simulation)."""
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
    "trim_mach",
    "trim_q",
    "trim_x0",
    "trim_u0",
    "u_limit",
    "limits",
    "metrics",
    "status",
    "fail_value",
    "fail_step",
)


def _ordered(arrays: dict[str, Any]) -> list[Any]:
    return [arrays[name] for name in _ARGUMENTS]
