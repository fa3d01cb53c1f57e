"""Compiled batch loop for dispersion campaigns: many closed-loop runs in one call.

The campaign path of :mod:`fairsep_sim.core.batch_simulation`: :func:`fly_nonlinear_batch` and
:func:`fly_linear_batch` fly every run to the end under the supervisor's law, metrics computed
online, each run stepped by the very compiled plant a single :class:`fairsep_sim.core.
simulation.Simulation` steps (:func:`fairsep_sim.core.compiled_plant.advance_state`, on the
arrays of that run's ``Simulation.plant``). Also the sensor-noise generator that both the
reference path (fairsep_montecarlo.reference_flight) and the batch path use, so that a
run's noise is a pure function of (seed, step, channel).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any, Final, TypeVar, cast

import numba
import numpy as np
import numpy.typing as npt
from numba.extending import register_jitable

from fairsep_common import control_law, settling, trim_schedule
from fairsep_sim.core import compiled_plant as plant
from fairsep_sim.core.numba_cache import key_cache_on

# The cached functions below compile fairsep_common's law, trim interpolation and settling rule
# and the compiled plant: their disk cache is keyed on those sources too, so an edit of any of
# them recompiles the kernel (a stale law is never flown).
key_cache_on(__file__, (control_law, settling, trim_schedule, plant))

__all__ = ["BATCH_METRICS", "fly_linear_batch", "fly_nonlinear_batch", "sensor_noise"]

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
    "settling_time_relative_s",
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
    _M_SETTLING_RELATIVE,
    _M_FINAL_OMEGA,
    _M_FINAL_ALPHA,
    _M_DIVERGED,
) = range(11)

_F = TypeVar("_F", bound=Callable[..., Any])

_GOLDEN: Final = np.uint64(0x9E3779B97F4A7C15)
_MIX_1: Final = np.uint64(0xBF58476D1CE4E5B9)
_MIX_2: Final = np.uint64(0x94D049BB133111EB)
_TWO_POW_MINUS_53: Final = 1.0 / 9007199254740992.0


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
# interpolates and measures exactly as the supervisor and analyze do (the callers' cache is keyed
# on those sources: key_cache_on above).
_bracket = numba.njit(inline="always")(trim_schedule.bracket)
"""fairsep_common.trim_schedule.bracket, compiled."""

_bilinear = numba.njit(inline="always")(trim_schedule.bilinear)
"""fairsep_common.trim_schedule.bilinear, compiled."""

for _helper in (
    control_law.feedback,
    control_law.saturate,
    control_law.held_command,
    control_law.command,
    control_law.lyapunov_interval,
    control_law.reset_integrator,
    control_law.integrate,
):
    register_jitable(inline="always")(_helper)  # callable from compiled decide

_command = numba.njit(inline="always")(control_law.command)
"""fairsep_common.control_law.command, compiled."""

_saturate = numba.njit(inline="always")(control_law.saturate)
"""fairsep_common.control_law.saturate, compiled."""

_state_fault = numba.njit(inline="always")(control_law.state_fault)
"""fairsep_common.control_law.state_fault, compiled."""

_law = numba.njit(inline="always")(control_law.decide)
"""fairsep_common.control_law.decide, compiled."""

_band_settling_time = numba.njit(inline="always")(settling.band_settling_time)
"""fairsep_common.settling.band_settling_time, compiled."""

_settling_time = numba.njit(inline="always")(settling.settling_time)
"""fairsep_common.settling.settling_time, compiled."""

_SETTLING_BAND: Final = settling.SETTLING_BAND
_OMEGA_BAND_RAD_S: Final = settling.OMEGA_BAND_RAD_S
_ALPHA_BAND_RAD: Final = settling.ALPHA_BAND_RAD


@_inlined
def _point(
    configuration: int,
    mach_at: Any,
    q_at: Any,
    trim_x0: FloatArray,
    trim_u0: FloatArray,
) -> tuple[float, float, float]:
    """(omega0, alpha0, u0) of a configuration at the bracketed (Mach, q), as OperatingPoints.at."""
    c = configuration - 1
    u0 = _bilinear(trim_u0[c], mach_at, q_at)
    x00 = _bilinear(trim_x0[c, :, :, 0], mach_at, q_at)
    x01 = _bilinear(trim_x0[c, :, :, 1], mach_at, q_at)
    return x00, x01, u0


@_inlined
def _decide(  # noqa: PLR0917 (numba calls are positional)
    omega: float,
    alpha: float,
    mach: float,
    q_pa: float,
    mode: int,
    configuration: int,
    gains: FloatArray,
    trim_mach: FloatArray,
    trim_q: FloatArray,
    trim_x0: FloatArray,
    trim_u0: FloatArray,
    u_limit: float,
    limits: FloatArray,
    last_good: float,
    integrator: float,
    flown_mode: int,
    flown_configuration: int,
    p_integral: FloatArray,
    integrator_period_s: float,
) -> tuple[float, int, int, float]:
    """SwitchingSupervisor.decide for one state: (command, saturated, hold, xi next).

    The operating point (x0_c, u0_c) of the airframe's configuration at (Mach, q) from the trim
    tables as OperatingPoints.at finds it (a fixed point: 1 x 1 tables, empty grids), the
    watchdog's range checks (a batch has no clock: never stale), the bumpless transfer's old
    command after a change of the (mode, configuration) pair flown, and the law, all by
    fairsep_common's functions in the supervisor's order.
    """
    mach_at = _bracket(trim_mach, mach)
    q_at = _bracket(trim_q, q_pa)
    x00, x01, u0 = _point(configuration, mach_at, q_at, trim_x0, trim_u0)
    scheduled = trim_mach.shape[0] != 0
    fault = _state_fault(
        omega, alpha, mach, q_pa, scheduled, limits[0], limits[1], math.nan, math.inf
    )
    transfer = math.nan
    if (
        gains.shape[1] > 2
        and fault == control_law.ACCEPTED
        and flown_mode != 0
        and (flown_mode != mode or flown_configuration != configuration)
    ):
        b00, b01, b0 = _point(flown_configuration, mach_at, q_at, trim_x0, trim_u0)
        transfer = _saturate(
            _command(omega, alpha, b00, b01, b0, gains[flown_mode - 1], integrator), u_limit
        )
    u, u_unsat, _, xi_next = _law(
        omega,
        alpha,
        x00,
        x01,
        u0,
        gains[mode - 1],
        u_limit,
        fault,
        last_good,
        integrator,
        transfer,
        p_integral,
        integrator_period_s,
    )
    return u, 1 if u != u_unsat else 0, 0 if fault == control_law.ACCEPTED else 1, xi_next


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
    p_integral: FloatArray,
    integrator_period_s: float,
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

    The alpha metrics are about the operating point of the configuration the airframe is in at
    each state (SeparationSequence.configuration_at: the switch time ``switch_s``), at the
    state's Mach and q (``alpha_buffer`` holds alpha - alpha0; the peak leaves out the step
    between the two configurations' points); a watchdog hold counts as a saturated command
    (fairsep_montecarlo.run_metrics.METRICS).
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
        sc = scalars[r]
        air = plant.air_of(sc)
        run = plant.run_constants(
            configurations[r], sc, plant.run_loads(knots[r], shapes[r], counts[r], peaks[r], sc)
        )
        last_good = math.nan
        integrator = 0.0
        flown_mode = 0  # the (mode, configuration) last flown (0: none yet)
        flown_configuration = 0
        holds = 0
        saturated = 0
        peak_omega = 0.0
        peak_alpha = 0.0
        peak_delta = 0.0
        any_after = False
        status[r] = plant.OK
        tolerance, switch_s = run[6], run[7]  # run_constants: time tolerance, switch time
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
            # the airframe's configuration (SeparationSequence.configuration_at, as the step)
            configuration = 2 if t_k + tolerance >= switch_s else 1
            if linear:
                mach = math.nan  # fixed operating points only (a schedule needs the model)
                q_pa = math.nan
            else:  # VehicleState.mach / dynamic_pressure: LongitudinalModel.flight_condition
                mach, q_pa = plant.flight_condition(x[0], x[4], air)
            # each configuration's alpha0 (OperatingPoints.at, as _decide interpolates it)
            mach_at = _bracket(trim_mach, mach)
            q_at = _bracket(trim_q, q_pa)
            alpha0_with = _bilinear(trim_x0[0, :, :, 1], mach_at, q_at)
            alpha0_without = _bilinear(trim_x0[1, :, :, 1], mach_at, q_at)
            alpha_dev = alpha - (alpha0_without if configuration == 2 else alpha0_with)
            # the distance from the span of the two points (the step between them not counted)
            excursion = max(
                alpha - max(alpha0_with, alpha0_without),
                min(alpha0_with, alpha0_without) - alpha,
                0.0,
            )
            times[k] = t_k
            omega_buffer[k] = omega
            alpha_buffer[k] = alpha_dev
            if t_k >= t0:
                any_after = True
                peak_omega = max(peak_omega, abs(omega))
                peak_alpha = max(peak_alpha, excursion)
                peak_delta = max(peak_delta, abs(delta))
            if k == n_steps:
                break
            noise_omega = sensor_noise(seed, k, 0) if omega_sigma != 0.0 else 0.0
            noise_alpha = sensor_noise(seed, k, 1) if alpha_sigma != 0.0 else 0.0
            measured_omega = omega + omega_bias + omega_sigma * noise_omega
            measured_alpha = alpha + alpha_bias + alpha_sigma * noise_alpha
            u, clipped, hold, xi_next = _decide(
                measured_omega,
                measured_alpha,
                mach,
                q_pa,
                mode,
                configuration,
                gains,
                trim_mach,
                trim_q,
                trim_x0,
                trim_u0,
                u_limit,
                limits,
                last_good,
                integrator,
                flown_mode,
                flown_configuration,
                p_integral,
                integrator_period_s,
            )
            if hold:
                holds += 1
                saturated += 1  # a hold is a command outside the law's authority
            else:
                last_good = u
                integrator = xi_next
                flown_mode = mode
                flown_configuration = configuration
                saturated += clipped
            code, value = plant.advance_state(linear, x, t_k, u, substeps, run)
            if code != plant.OK:
                status[r] = code
                fail_value[r] = value
                fail_step[r] = k
                break
        row = metrics[r]
        if status[r] != plant.OK:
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
            row[_M_SETTLING_RELATIVE] = _settling_time(
                times, omega_buffer, switch_time, _SETTLING_BAND
            )[0]
        else:
            row[_M_SWITCH] = nan
            row[_M_SETTLING_RELATIVE] = nan
        row[_M_SETTLING] = _band_settling_time(
            times, omega_buffer, alpha_buffer, t0, _OMEGA_BAND_RAD_S, _ALPHA_BAND_RAD
        )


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
    "p_integral",
    "integrator_period_s",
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
