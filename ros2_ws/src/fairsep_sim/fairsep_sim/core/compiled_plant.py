"""The plant models, compiled: nonlinear and linear plant with separation loads and actuator.

One implementation of each model, compiled by numba (``cache=True``) and flown by every path:
:class:`fairsep_sim.core.simulation.Simulation` (and so the simulator node, replay and
``fly_one``) steps :class:`fairsep_sim.core.plants.NonlinearPlant` / ``LinearPlant``, which call
:func:`advance_run` here; the batch loop over many runs
(:mod:`fairsep_sim.core.batch_kernel`) calls the same :func:`nonlinear_step` /
:func:`linear_step` with the same per-run arrays, built by those plants.

* Nonlinear: z = [V, theta, vartheta, omega_z, H, x, delta_e]; eq. 8 as corrected in
  docs/physics.md, the eq. 9 coefficients plus pitch damping, eq. 9's exponential density law,
  inverse-square gravity, the separation increments added to the coefficients and the bolt
  torque as an extra moment (:class:`fairsep_sim.core.separation.DisturbanceProfile`).
  :meth:`fairsep_sim.core.longitudinal.LongitudinalModel.derivatives` is the readable form of
  :func:`nonlinear_rates`, with the same floating-point operations in the same order (tests:
  1e-12 relative on random states, bit identity of whole runs against an RK4 over it).
* Linear: z = [omega_z, alpha, delta_e]; x_dot = (A_j + D_j F E_j) x + B_j delta_e + w(t)
  (paper eqs. 10-13, section 2.4) with the loads mapped into
  w = [(q S L dC_mz + M_bolt) / J_z, -q S dC_L / (m V)] at the operating point
  (:func:`fairsep_sim.core.simulation.load_state_rates`).
* Both: the actuator of :class:`fairsep_sim.core.actuator.ElevatorActuator` (first-order lag,
  position then rate limit), the command held over the period (zero-order hold), ``substeps``
  classical RK4 steps per control period, the configuration (and F) sampled at each substep
  start, the loads at every RK4 stage, delta_e clamped to its limit after each substep
  (docs/physics.md, "Integrator and step API").

Per-run constants travel as plain arrays: a configuration row per mode (:data:`ROW_WIDTH`), the
scalars of :data:`SCALARS`, and the three increment histories (knots, shapes, counts, peaks in
the rows C_L, C_D, C_mz); a single run holds all but the rows in one constants vector
(:data:`CONSTANTS_WIDTH`), the batch stacks them per run. Inside the compiled code they become
tuples (each element one load at a constant index), so the rates need no reference counting
per call.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any, Final, TypeVar, cast

import numba
import numpy as np
import numpy.typing as npt
from numba.core import cgutils, types
from numba.core.errors import TypingError
from numba.extending import intrinsic
from numba.np.arrayobj import load_item

from fairsep_sim.core.atmosphere import EARTH_RADIUS_M, STANDARD_GRAVITY_M_S2
from fairsep_sim.core.vehicle import POLYNOMIAL_TERMS

__all__ = [
    "BAD_ALTITUDE",
    "BAD_SPEED",
    "CONSTANTS_WIDTH",
    "MAX_KNOTS",
    "OK",
    "ROW_WIDTH",
    "SCALARS",
    "actuator_of",
    "advance_run",
    "advance_state",
    "air_of",
    "constants_loads",
    "constants_views",
    "flight_condition",
    "linear_rates",
    "linear_step",
    "nonlinear_rates",
    "nonlinear_step",
    "run_constants",
    "run_loads",
    "separation_loads",
    "state_flight_condition",
]

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
FloatMatrix = np.ndarray[tuple[int, int], np.dtype[np.float64]]
_F = TypeVar("_F", bound=Callable[..., Any])

OK: Final = 0
"""Status of a step or rate evaluation that stayed inside the model's domain."""
BAD_SPEED: Final = 1
"""Status: V not finite and > 0 (the offending value is returned with it)."""
BAD_ALTITUDE: Final = 2
"""Status: H outside the atmosphere's range, or NaN."""

# Configuration row: m, J_z, S, L, then the C_D, C_L, C_mz polynomial coefficients in
# POLYNOMIAL_TERMS order (11 each). A linear row holds (a11, a12, a21, a22, b1, b2, 1/J_z,
# -q S/(m V), q S L), zero-padded.
_N_TERMS: Final = len(POLYNOMIAL_TERMS)
_C_D: Final = 4
_C_L: Final = _C_D + _N_TERMS
_C_MZ: Final = _C_L + _N_TERMS
ROW_WIDTH: Final = _C_MZ + _N_TERMS
"""Width of a configuration row (the nonlinear one; linear rows are zero-padded to it)."""

MAX_KNOTS: Final = 16
"""Most knots an increment history may have (the shipped ones have 13): the compiled plant holds
each history as a tuple of this length."""

SCALARS: Final = (
    "substep_s",
    "rho0_kg_m3",
    "h0_m",
    "scale_height_m",
    "speed_of_sound_m_s",
    "lowest_altitude_m",
    "highest_altitude_m",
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
"""Layout of a run's ``scalars`` vector (the air entries are zero for the linear plant)."""
(
    _H,
    _RHO0,
    _H0,
    _HS,
    _SOUND,
    _LOW,
    _HIGH,
    _TAU,
    _LIMIT,
    _RATE_LIMIT,
    _SWITCH,
    _BOLT,
    _WINDOW_END,
    _HAS_DISTURBANCE,
    _BOLT_PEAK,
    _BOLT_DURATION,
    _TOLERANCE,
) = range(len(SCALARS))

_KNOTS_AT: Final = len(SCALARS)
_SHAPES_AT: Final = _KNOTS_AT + 3 * MAX_KNOTS
_PEAKS_AT: Final = _SHAPES_AT + 3 * MAX_KNOTS
_COUNTS_AT: Final = _PEAKS_AT + 3
CONSTANTS_WIDTH: Final = _COUNTS_AT + 3
"""Length of a run's ``constants`` vector, the single run's step input besides the
configuration rows: the SCALARS, then the C_L, C_D, C_mz histories' knots and shapes
(3 x MAX_KNOTS each, row by row), their peaks and their knot counts (3 each, the counts as
floats). :func:`constants_views` names the parts."""
# The start of each history row in the constants vector (compile-time constants for _tuple_at).
_KNOTS_0, _KNOTS_1, _KNOTS_2 = (_KNOTS_AT + row * MAX_KNOTS for row in range(3))
_SHAPES_0, _SHAPES_1, _SHAPES_2 = (_SHAPES_AT + row * MAX_KNOTS for row in range(3))


@intrinsic
def _tuple_at(typingctx: Any, array: Any, start: Any, length: Any) -> Any:
    """array[start:start + length] as a UniTuple, start and length compile-time constants.

    Every element is one load at a constant index (numba's to_fixed_tuple sets the elements in
    a loop with a run-time index, which costs a few µs per step for the ~170 constants of a run).
    No bounds check: the caller's layout guarantees the range.
    """
    if not (
        isinstance(array, types.Array)
        and array.ndim == 1
        and isinstance(start, types.IntegerLiteral)
        and isinstance(length, types.IntegerLiteral)
    ):
        raise TypingError("_tuple_at takes a 1-d array and literal start and length")
    first = int(start.literal_value)
    tuple_type = types.UniTuple(array.dtype, int(length.literal_value))  # type: ignore[no-untyped-call]

    def codegen(context: Any, builder: Any, signature: Any, args: Any) -> Any:
        array_type = signature.args[0]
        view = context.make_array(array_type)(context, builder, args[0])
        out = context.get_constant_undef(tuple_type)
        for i in range(tuple_type.count):
            index = context.get_constant(types.intp, first + i)
            pointer = cgutils.get_item_pointer(  # type: ignore[no-untyped-call]
                context, builder, array_type, view, [index]
            )
            value = load_item(context, builder, array_type, pointer)  # type: ignore[no-untyped-call]
            out = builder.insert_value(out, value, i)
        return out

    return tuple_type(array, start, length), codegen


_fixed_tuple = cast(Callable[[FloatArray, int, int], tuple[float, ...]], _tuple_at)
"""_tuple_at, typed for mypy."""

Tuple7 = tuple[float, float, float, float, float, float, float]
Tuple3 = tuple[float, float, float]


def _compiled(function: _F) -> _F:
    """numba.njit(cache=True), typed as the plain function (compiled on the first call)."""
    return cast(_F, numba.njit(cache=True)(function))


def _inlined(function: _F) -> _F:
    """numba.njit(inline="always"): inlined into its caller (no call, no reference counting)."""
    return cast(_F, numba.njit(cache=True, inline="always")(function))


# --- per-run constants ----------------------------------------------------------------------


@_inlined
def air_of(scalars: FloatArray) -> tuple[float, float, float, float, float, float]:
    """(rho0, h0, scale height, speed of sound, lowest, highest altitude) of a run."""
    return (
        scalars[_RHO0],
        scalars[_H0],
        scalars[_HS],
        scalars[_SOUND],
        scalars[_LOW],
        scalars[_HIGH],
    )


@_inlined
def actuator_of(scalars: FloatArray) -> tuple[float, float, float]:
    """(time constant, position limit, rate limit) of a run's actuator."""
    return scalars[_TAU], scalars[_LIMIT], scalars[_RATE_LIMIT]


@_inlined
def _loads_of(
    knots: tuple[Any, Any, Any],
    shapes: tuple[Any, Any, Any],
    counts: tuple[int, int, int],
    peaks: tuple[float, float, float],
    scalars: FloatArray,
) -> Any:
    """The ``loads`` tuple of :func:`separation_loads` from the histories' tuples."""
    return (
        knots[0],
        knots[1],
        knots[2],
        shapes[0],
        shapes[1],
        shapes[2],
        counts,
        peaks,
        scalars[_BOLT],
        scalars[_WINDOW_END],
        scalars[_BOLT_PEAK],
        scalars[_BOLT_DURATION],
        scalars[_HAS_DISTURBANCE],
    )


@_inlined
def run_loads(
    knots: FloatArray, shapes: FloatArray, counts: IntArray, peaks: FloatArray, scalars: FloatArray
) -> Any:
    """A run's ``loads`` tuple (:func:`separation_loads`), the histories as tuples of MAX_KNOTS.

    ``knots``, ``shapes``: (3, MAX_KNOTS) rows C_L, C_D, C_mz (zero-padded); ``counts``,
    ``peaks``: (3,).
    """
    return _loads_of(
        (
            _fixed_tuple(knots[0], 0, MAX_KNOTS),
            _fixed_tuple(knots[1], 0, MAX_KNOTS),
            _fixed_tuple(knots[2], 0, MAX_KNOTS),
        ),
        (
            _fixed_tuple(shapes[0], 0, MAX_KNOTS),
            _fixed_tuple(shapes[1], 0, MAX_KNOTS),
            _fixed_tuple(shapes[2], 0, MAX_KNOTS),
        ),
        (counts[0], counts[1], counts[2]),
        (peaks[0], peaks[1], peaks[2]),
        scalars,
    )


@_inlined
def constants_loads(constants: FloatArray) -> Any:
    """:func:`run_loads` of a run's ``constants`` vector (:data:`CONSTANTS_WIDTH`)."""
    return _loads_of(
        (
            _fixed_tuple(constants, _KNOTS_0, MAX_KNOTS),
            _fixed_tuple(constants, _KNOTS_1, MAX_KNOTS),
            _fixed_tuple(constants, _KNOTS_2, MAX_KNOTS),
        ),
        (
            _fixed_tuple(constants, _SHAPES_0, MAX_KNOTS),
            _fixed_tuple(constants, _SHAPES_1, MAX_KNOTS),
            _fixed_tuple(constants, _SHAPES_2, MAX_KNOTS),
        ),
        (
            int(constants[_COUNTS_AT]),
            int(constants[_COUNTS_AT + 1]),
            int(constants[_COUNTS_AT + 2]),
        ),
        (constants[_PEAKS_AT], constants[_PEAKS_AT + 1], constants[_PEAKS_AT + 2]),
        constants,
    )


def constants_views(
    constants: FloatArray,
) -> tuple[FloatArray, FloatMatrix, FloatMatrix, FloatArray, FloatArray]:
    """Views of a constants vector: scalars (SCALARS order), knots and shapes (3, MAX_KNOTS),
    peaks (3,), knot counts (3,, floats); writing a view writes the vector."""
    if constants.shape != (CONSTANTS_WIDTH,):
        raise ValueError(f"constants has shape {constants.shape}, not ({CONSTANTS_WIDTH},)")
    return (
        constants[:_KNOTS_AT],
        constants[_KNOTS_AT:_SHAPES_AT].reshape(3, MAX_KNOTS),
        constants[_SHAPES_AT:_PEAKS_AT].reshape(3, MAX_KNOTS),
        constants[_PEAKS_AT:_COUNTS_AT],
        constants[_COUNTS_AT:],
    )


@_inlined
def run_constants(configurations: FloatArray, scalars: FloatArray, loads: Any) -> Any:
    """What a step reads of a run: (c1, c2, air, actuator, loads, h, tolerance, switch time).

    ``configurations``: the (2, ROW_WIDTH) rows of modes 1 and 2; ``loads``: the run's
    :func:`run_loads`.
    """
    return (
        _fixed_tuple(configurations[0], 0, ROW_WIDTH),
        _fixed_tuple(configurations[1], 0, ROW_WIDTH),
        air_of(scalars),
        actuator_of(scalars),
        loads,
        scalars[_H],
        scalars[_TOLERANCE],
        scalars[_SWITCH],
    )


# --- separation loads -----------------------------------------------------------------------


@_inlined
def _increment(knots: Any, shape: Any, count: int, peak: float, since_s: float) -> float:
    """IncrementHistory.value: peak times the piecewise-linear shape, zero outside the knots."""
    if since_s < knots[0] or since_s > knots[count - 1]:
        return 0.0
    i = 0  # bisect_right(knots, since_s) - 1, at most count - 2
    while i + 1 < count and knots[i + 1] <= since_s:
        i += 1
    i = min(i, count - 2)
    t_a = knots[i]
    t_b = knots[i + 1]
    s_a = shape[i]
    s_b = shape[i + 1]
    value: float = peak * (s_a + (s_b - s_a) * (since_s - t_a) / (t_b - t_a))
    return value


@_inlined
def _bolt_torque(since_s: float, loads: Any) -> float:
    """DisturbanceProfile.bolt_torque_nm: the half-sine pulse (N m)."""
    duration_s = loads[11]
    if 0.0 < since_s < duration_s:
        torque: float = loads[10] * math.sin(math.pi * since_s / duration_s)
        return torque
    return 0.0


@_inlined
def separation_loads(t_s: float, loads: Any) -> tuple[float, float, float, float]:
    """(dC_L, dC_D, dC_mz, bolt torque) at t_s (DisturbanceProfile.values), zero outside.

    ``loads``: (knots x 3, shapes x 3, counts, peaks, bolt time, window end, bolt peak, bolt
    duration, has-disturbance flag), rows C_L, C_D, C_mz.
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
        dcl = _increment(loads[0], loads[3], counts[0], peaks[0], since_s)
        dcd = _increment(loads[1], loads[4], counts[1], peaks[1], since_s)
        dcmz = _increment(loads[2], loads[5], counts[2], peaks[2], since_s)
        bolt_nm = _bolt_torque(since_s, loads)
    return dcl, dcd, dcmz, bolt_nm


# --- nonlinear plant ------------------------------------------------------------------------


@_inlined
def flight_condition(
    speed_m_s: float, altitude_m: float, air: tuple[float, ...]
) -> tuple[float, float]:
    """(Mach, q Pa): eq. 9's density law, isothermal speed of sound."""
    density_kg_m3 = air[0] * math.exp(-(altitude_m - air[1]) / air[2])
    mach = speed_m_s / air[3]
    q_pa = 0.5 * density_kg_m3 * speed_m_s * speed_m_s
    return mach, q_pa


@_inlined
def _polynomial(p: tuple[float, ...], a: float, d: float, mach: float, wb: float) -> float:
    """AeroPolynomial.value: eq. 9 plus pitch damping, the 11 coefficients in POLYNOMIAL_TERMS
    order (a static slice of a configuration row)."""
    value: float = (
        p[0]
        + p[1] * a
        + p[2] * d
        + p[3] * mach
        + p[4] * a * a
        + p[5] * d * d
        + p[6] * a * d
        + p[7] * mach * a
        + p[8] * mach * d
        + p[9] * mach * mach
        + p[10] * wb
    )
    return value


@_inlined
def _actuator_rate(delta_rad: float, command_rad: float, actuator: tuple[float, ...]) -> float:
    """ElevatorActuator.rate: first-order lag, position then rate limit."""
    limit = actuator[1]
    target = -limit if command_rad < -limit else min(command_rad, limit)
    rate = (target - delta_rad) / actuator[0]
    rate_limit = actuator[2]
    return -rate_limit if rate < -rate_limit else min(rate, rate_limit)


@_compiled
def nonlinear_rates(  # noqa: PLR0917 (numba calls are positional)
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
    """dz/dt of the nonlinear plant (eq. 8-9 with given loads, and the actuator rate).

    ``c`` is a configuration row as a tuple, ``air`` of :func:`air_of`, ``actuator`` of
    :func:`actuator_of`. Compiled once and called, not inlined (inlined into the four RK4
    stages it is ~15 % faster but compiles 1.5x longer).

    Returns:
        (status, the seven rates): status OK, or BAD_SPEED / BAD_ALTITUDE with the offending
        value first.
    """
    if not 0.0 < speed_m_s < math.inf:
        return BAD_SPEED, speed_m_s, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    if not air[4] <= altitude_m <= air[5]:  # also refuses NaN
        return BAD_ALTITUDE, altitude_m, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    mach, q_pa = flight_condition(speed_m_s, altitude_m, air)
    a = pitch_rad - gamma_rad
    d = delta_rad
    wb = omega_rad_s * c[3] / speed_m_s
    c_d = _polynomial(c[_C_D:_C_L], a, d, mach, wb) + dcd
    c_l = _polynomial(c[_C_L:_C_MZ], a, d, mach, wb) + dcl
    c_mz = _polynomial(c[_C_MZ:ROW_WIDTH], a, d, mach, wb) + dcmz
    q_s = q_pa * c[2]
    ratio = EARTH_RADIUS_M / (EARTH_RADIUS_M + altitude_m)
    g_m_s2 = STANDARD_GRAVITY_M_S2 * ratio * ratio
    sin_gamma = math.sin(gamma_rad)
    cos_gamma = math.cos(gamma_rad)
    return (
        OK,
        -q_s * c_d / c[0] - g_m_s2 * sin_gamma,
        (q_s * c_l / c[0] - g_m_s2 * cos_gamma) / speed_m_s,
        omega_rad_s,
        (q_s * c[3] * c_mz + bolt_nm) / c[1],
        speed_m_s * sin_gamma,
        speed_m_s * cos_gamma,
        _actuator_rate(delta_rad, command_rad, actuator),
    )


@_inlined
def _plus(x: Tuple7, factor: float, k: Tuple7) -> Tuple7:
    """x + factor k, component by component (an RK4 stage state)."""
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
def _plus3(x: Tuple3, factor: float, k: Tuple3) -> Tuple3:
    """x + factor k for the linear plant's state."""
    return x[0] + factor * k[0], x[1] + factor * k[1], x[2] + factor * k[2]


@_inlined
def _rk4_sum(  # noqa: PLR0917 (numba calls are positional)
    x: float, sixth: float, k1: float, k2: float, k3: float, k4: float
) -> float:
    """x + h/6 (k1 + 2 k2 + 2 k3 + k4): one component of an RK4 step."""
    return x + sixth * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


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
    """The rates at one RK4 stage, loads included: (status, failing value, rates)."""
    dcl, dcd, dcmz, bolt_nm = separation_loads(t_s, loads)
    r = nonlinear_rates(
        s[0], s[1], s[2], s[3], s[4], s[6], command_rad, dcl, dcd, dcmz, bolt_nm, c, air, actuator
    )
    return r[0], r[1], (r[1], r[2], r[3], r[4], r[5], r[6], r[7])


@_inlined
def nonlinear_step(
    x: Tuple7,
    t_k_s: float,
    command_rad: float,
    substeps: int,
    run: Any,
) -> tuple[int, float, Tuple7]:
    """One control period of the nonlinear plant: ``substeps`` RK4 steps of h from t_k_s.

    Substep i starts at t_k_s + i h (multiplied, never accumulated) in configuration 1 (row
    ``c1``) before the switch time, 2 (``c2``) from it on (SeparationSequence.configuration_at);
    ``run`` is the run's :func:`run_constants`.

    Returns:
        (status, failing value, x): OK and the state one period later, or the status of the
        first stage that failed, its offending value and the state it started from.
    """
    c1, c2, air, actuator, loads, h, tolerance, switch_s = run
    half = 0.5 * h
    sixth = h / 6.0
    limit = actuator[1]
    for i in range(substeps):
        t_a = t_k_s + i * h
        c = c2 if t_a + tolerance >= switch_s else c1
        st, v, k1 = _stage_rates(t_a, x, command_rad, c, air, actuator, loads)
        if st != OK:
            return st, v, x
        st, v, k2 = _stage_rates(
            t_a + half, _plus(x, half, k1), command_rad, c, air, actuator, loads
        )
        if st != OK:
            return st, v, x
        st, v, k3 = _stage_rates(
            t_a + half, _plus(x, half, k2), command_rad, c, air, actuator, loads
        )
        if st != OK:
            return st, v, x
        st, v, k4 = _stage_rates(t_a + h, _plus(x, h, k3), command_rad, c, air, actuator, loads)
        if st != OK:
            return st, v, x
        delta = _rk4_sum(x[6], sixth, k1[6], k2[6], k3[6], k4[6])
        x = (
            _rk4_sum(x[0], sixth, k1[0], k2[0], k3[0], k4[0]),
            _rk4_sum(x[1], sixth, k1[1], k2[1], k3[1], k4[1]),
            _rk4_sum(x[2], sixth, k1[2], k2[2], k3[2], k4[2]),
            _rk4_sum(x[3], sixth, k1[3], k2[3], k3[3], k4[3]),
            _rk4_sum(x[4], sixth, k1[4], k2[4], k3[4], k4[4]),
            _rk4_sum(x[5], sixth, k1[5], k2[5], k3[5], k4[5]),
            -limit if delta < -limit else min(delta, limit),
        )
    return OK, 0.0, x


# --- linear plant ---------------------------------------------------------------------------


@_inlined
def linear_rates(  # noqa: PLR0917 (numba calls are positional)
    t_s: float,
    x: Tuple3,
    target: float,
    c: tuple[float, ...],
    actuator: tuple[float, ...],
    loads: Any,
) -> tuple[float, float, float]:
    """(A + D F E) x + B delta + w(t) and the actuator rate towards ``target`` (clipped command).

    ``x`` = (omega_z, alpha, delta_e).

    ``c`` = (a11, a12, a21, a22, b1, b2, 1/J_z, -q S/(m V), q S L) of the active mode.
    """
    w1 = 0.0
    w2 = 0.0
    bolt_s = loads[8]
    if loads[12] != 0.0 and bolt_s < t_s < loads[9]:
        tau_s = t_s - bolt_s
        bolt_nm = _bolt_torque(tau_s, loads)
        counts = loads[6]
        peaks = loads[7]
        moment = c[8] * _increment(loads[2], loads[5], counts[2], peaks[2], tau_s) + bolt_nm
        w1 = c[6] * moment
        w2 = c[7] * _increment(loads[0], loads[3], counts[0], peaks[0], tau_s)
    omega, alpha, delta = x
    rate = (target - delta) / actuator[0]
    rate_limit = actuator[2]
    rate = -rate_limit if rate < -rate_limit else min(rate, rate_limit)
    return (
        c[0] * omega + c[1] * alpha + c[4] * delta + w1,
        c[2] * omega + c[3] * alpha + c[5] * delta + w2,
        rate,
    )


@_inlined
def linear_step(
    x: Tuple3,
    t_k_s: float,
    command_rad: float,
    substeps: int,
    run: Any,
) -> Tuple3:
    """One control period of the linear plant on x = (omega_z, alpha, delta_e).

    The same schedule as :func:`nonlinear_step` (substep starts, configuration switch, clamp).
    """
    c1, c2, _, actuator, loads, h, tolerance, switch_s = run
    limit = actuator[1]
    target = -limit if command_rad < -limit else min(command_rad, limit)
    half = 0.5 * h
    sixth = h / 6.0
    for i in range(substeps):
        t_a = t_k_s + i * h
        c = c2 if t_a + tolerance >= switch_s else c1
        k1 = linear_rates(t_a, x, target, c, actuator, loads)
        k2 = linear_rates(t_a + half, _plus3(x, half, k1), target, c, actuator, loads)
        k3 = linear_rates(t_a + half, _plus3(x, half, k2), target, c, actuator, loads)
        k4 = linear_rates(t_a + h, _plus3(x, h, k3), target, c, actuator, loads)
        delta = _rk4_sum(x[2], sixth, k1[2], k2[2], k3[2], k4[2])
        x = (
            _rk4_sum(x[0], sixth, k1[0], k2[0], k3[0], k4[0]),
            _rk4_sum(x[1], sixth, k1[1], k2[1], k3[1], k4[1]),
            -limit if delta < -limit else min(delta, limit),
        )
    return x


# --- single-run entry points (arrays in, arrays out) ----------------------------------------


@_compiled
def state_flight_condition(z: FloatArray, constants: FloatArray) -> tuple[int, float, float, float]:
    """(status, alpha rad, Mach, q Pa) of the nonlinear augmented state z (7,): the readable
    model's ``flight_condition`` (LongitudinalModel), the same operations in the same order.

    ``constants``: the run's constants vector (its air scalars). Status BAD_SPEED or
    BAD_ALTITUDE (with the offending value second) where the readable model raises.
    """
    speed_m_s = z[0]
    altitude_m = z[4]
    if not 0.0 < speed_m_s < math.inf:
        return BAD_SPEED, speed_m_s, 0.0, 0.0
    air = air_of(constants)
    if not air[4] <= altitude_m <= air[5]:  # also refuses NaN
        return BAD_ALTITUDE, altitude_m, 0.0, 0.0
    mach, q_pa = flight_condition(speed_m_s, altitude_m, air)
    return OK, z[2] - z[1], mach, q_pa


@_inlined
def advance_state(  # noqa: PLR0917 (numba calls are positional)
    linear: bool, z: FloatArray, t_k_s: float, command_rad: float, substeps: int, run: Any
) -> tuple[int, float]:
    """One control period of either plant on the state array z, in place.

    Returns:
        (OK, 0.0), or the status of the first failed stage and its offending value (z is then
        left as it was).
    """
    if linear:
        z[0], z[1], z[2] = linear_step((z[0], z[1], z[2]), t_k_s, command_rad, substeps, run)
        return OK, 0.0
    code, value, x = nonlinear_step(
        (z[0], z[1], z[2], z[3], z[4], z[5], z[6]), t_k_s, command_rad, substeps, run
    )
    if code != OK:
        return code, value
    for n in range(7):
        z[n] = x[n]
    return OK, 0.0


@_compiled
def advance_run(  # noqa: PLR0917 (numba calls are positional)
    linear: bool,
    z: FloatArray,
    t_k_s: float,
    command_rad: float,
    substeps: int,
    configurations: FloatArray,
    constants: FloatArray,
    out: FloatArray,
) -> int:
    """One run's step (:func:`advance_state`) from z into ``out``.

    ``configurations``: the (2, ROW_WIDTH) rows of modes 1 and 2; ``constants``: the run's
    constants vector (:data:`CONSTANTS_WIDTH`; its SCALARS come first, so it is its own
    ``scalars``).

    Returns:
        The status (OK, or that of the first failed stage, its offending value in out[0]).
    """
    out[:] = z
    run = run_constants(configurations, constants, constants_loads(constants))
    code, value = advance_state(linear, out, t_k_s, command_rad, substeps, run)
    if code != OK:
        out[0] = value
    return code
