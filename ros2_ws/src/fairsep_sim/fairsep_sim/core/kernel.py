"""Compiled step kernel of the nonlinear plant: one control period in scalar floats.

The simulator's hot path. It integrates the augmented state
z = [V, theta, vartheta, omega_z, H, x, delta_e] over one control period with ``substeps``
classical RK4 steps, exactly as :meth:`fairsep_sim.core.simulation.Simulation` does on its
reference path (:func:`fairsep_sim.core.integrator.rk4_step` over
:meth:`fairsep_sim.core.longitudinal.LongitudinalModel.derivatives`), but as scalar float code
compiled once by numba (``cache=True``): no per-call numpy temporaries, dataclasses or dictionary
look-ups, every configuration constant (mass, inertia, S, L, the eq. 9 polynomial coefficients,
the atmosphere's law, the actuator, the separation histories) resolved once at construction.

Same equations (eq. 8 as corrected in docs/physics.md, eq. 9 coefficients plus pitch damping,
eq. 9's exponential density law, inverse-square gravity, the actuator of
:class:`fairsep_sim.core.actuator.ElevatorActuator`, the increments and bolt torque of
:class:`fairsep_sim.core.separation.DisturbanceProfile`), written with the same floating-point
operations in the same order as the reference: tests/sim/test_kernel.py checks agreement to
1e-12 relative on random states and bit identity of whole runs. The readable reference stays
:meth:`LongitudinalModel.derivatives`. Only the exponential atmosphere is compiled; a vehicle on
another atmosphere (US76) flies the reference path (:func:`kernel_supports`).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any, Final, TypeVar, cast

import numba
import numpy as np
import numpy.typing as npt

from fairsep_common.phases import CONFIGURATION_WITH_FAIRING
from fairsep_sim.core.actuator import ElevatorActuator
from fairsep_sim.core.atmosphere import (
    EARTH_RADIUS_M,
    STANDARD_GRAVITY_M_S2,
    Atmosphere,
    ExponentialAtmosphere,
)
from fairsep_sim.core.errors import FairsepSimError, ModelError
from fairsep_sim.core.longitudinal import LONGITUDINAL_STATE, LongitudinalModel
from fairsep_sim.core.separation import TIME_TOLERANCE_S, IncrementHistory, SeparationSequence
from fairsep_sim.core.vehicle import POLYNOMIAL_TERMS

__all__ = ["AUGMENTED_STATE_SIZE", "NonlinearStepKernel", "kernel_supports"]

FloatArray = npt.NDArray[np.float64]
_F = TypeVar("_F", bound=Callable[..., Any])

AUGMENTED_STATE_SIZE: Final = len(LONGITUDINAL_STATE) + 1
"""[the six states of LONGITUDINAL_STATE, delta_e_rad]."""

# Row layout of the per-configuration constants: m, J_z, S, L, then the C_D, C_L, C_mz
# polynomial coefficients in POLYNOMIAL_TERMS order (11 each).
_N_TERMS: Final = len(POLYNOMIAL_TERMS)
_C_D: Final = 4
_C_L: Final = _C_D + _N_TERMS
_C_MZ: Final = _C_L + _N_TERMS
_ROW: Final = _C_MZ + _N_TERMS

# Scalars: index of each in the kernel's ``scalars`` vector.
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
    _N_SCALARS,
) = range(18)

# Rows of the increment tables: the three increments the equations use.
_HISTORY_C_L, _HISTORY_C_D, _HISTORY_C_MZ = 0, 1, 2

_OK: Final = 0
_BAD_SPEED: Final = 1
_BAD_ALTITUDE: Final = 2


def _compiled(function: _F) -> _F:
    """numba.njit(cache=True), typed as the plain function (compiled on the first call)."""
    return cast(_F, numba.njit(cache=True)(function))


@_compiled
def _history(
    knots: FloatArray, shape: FloatArray, count: int, peak: float, since_s: float
) -> float:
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


@_compiled
def _rates(  # noqa: PLR0917 (numba calls are positional)
    t_s: float,
    speed_m_s: float,
    gamma_rad: float,
    pitch_rad: float,
    omega_rad_s: float,
    altitude_m: float,
    delta_rad: float,
    command_rad: float,
    c: FloatArray,
    scalars: FloatArray,
    knots: FloatArray,
    shapes: FloatArray,
    counts: npt.NDArray[np.int64],
    peaks: FloatArray,
    out: FloatArray,
) -> int:
    """dz/dt into ``out`` (eq. 8-9 with the separation loads, and the actuator rate).

    Returns _OK, or _BAD_SPEED / _BAD_ALTITUDE (the offending value in out[0]).
    """
    if not 0.0 < speed_m_s < math.inf:
        out[0] = speed_m_s
        return _BAD_SPEED
    if not scalars[_LOW] <= altitude_m <= scalars[_HIGH]:  # also refuses NaN
        out[0] = altitude_m
        return _BAD_ALTITUDE
    # Separation loads (DisturbanceProfile.values), zero outside (t0, t0 + end).
    dcl = 0.0
    dcd = 0.0
    dcmz = 0.0
    bolt_nm = 0.0
    bolt_s = scalars[_BOLT]
    if scalars[_HAS_DISTURBANCE] != 0.0 and bolt_s < t_s < scalars[_WINDOW_END]:
        since_s = t_s - bolt_s
        dcl = _history(
            knots[_HISTORY_C_L], shapes[_HISTORY_C_L], counts[_HISTORY_C_L], peaks[0], since_s
        )
        dcd = _history(
            knots[_HISTORY_C_D], shapes[_HISTORY_C_D], counts[_HISTORY_C_D], peaks[1], since_s
        )
        dcmz = _history(
            knots[_HISTORY_C_MZ], shapes[_HISTORY_C_MZ], counts[_HISTORY_C_MZ], peaks[2], since_s
        )
        duration_s = scalars[_BOLT_DURATION]
        if 0.0 < since_s < duration_s:
            bolt_nm = scalars[_BOLT_PEAK] * math.sin(math.pi * since_s / duration_s)
    # Air (eq. 9 density law, isothermal speed of sound), flight condition.
    density_kg_m3 = scalars[_RHO0] * math.exp(-(altitude_m - scalars[_H0]) / scalars[_HS])
    a = pitch_rad - gamma_rad
    d = delta_rad
    mach = speed_m_s / scalars[_SOUND]
    q_pa = 0.5 * density_kg_m3 * speed_m_s * speed_m_s
    wb = omega_rad_s * c[3] / speed_m_s
    # Coefficients (AeroPolynomial.value, eq. 9 plus pitch damping) plus increments.
    coefficients = [0.0, 0.0, 0.0]
    for k, first in enumerate((_C_D, _C_L, _C_MZ)):
        p = c[first : first + _N_TERMS]
        coefficients[k] = (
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
    c_d = coefficients[0] + dcd
    c_l = coefficients[1] + dcl
    c_mz = coefficients[2] + dcmz
    q_s = q_pa * c[2]
    ratio = EARTH_RADIUS_M / (EARTH_RADIUS_M + altitude_m)
    g_m_s2 = STANDARD_GRAVITY_M_S2 * ratio * ratio
    sin_gamma = math.sin(gamma_rad)
    cos_gamma = math.cos(gamma_rad)
    out[0] = -q_s * c_d / c[0] - g_m_s2 * sin_gamma
    out[1] = (q_s * c_l / c[0] - g_m_s2 * cos_gamma) / speed_m_s
    out[2] = omega_rad_s
    out[3] = (q_s * c[3] * c_mz + bolt_nm) / c[1]
    out[4] = speed_m_s * sin_gamma
    out[5] = speed_m_s * cos_gamma
    # Actuator (ElevatorActuator.rate): first-order lag, position then rate limit.
    limit = scalars[_LIMIT]
    target = -limit if command_rad < -limit else min(command_rad, limit)
    rate = (target - delta_rad) / scalars[_TAU]
    rate_limit = scalars[_RATE_LIMIT]
    out[6] = -rate_limit if rate < -rate_limit else min(rate, rate_limit)
    return _OK


@_compiled
def _advance(  # noqa: PLR0917 (numba calls are positional)
    z: FloatArray,
    t_k_s: float,
    command_rad: float,
    substeps: int,
    configurations: FloatArray,
    scalars: FloatArray,
    knots: FloatArray,
    shapes: FloatArray,
    counts: npt.NDArray[np.int64],
    peaks: FloatArray,
    out: FloatArray,
) -> int:
    """``substeps`` RK4 steps (integrator.rk4_step) over one period from z into ``out``.

    Returns _OK, or the status of the first stage that failed (its value in out[0]).
    """
    h = scalars[_H]
    half = 0.5 * h
    sixth = h / 6.0
    limit = scalars[_LIMIT]
    x = z.copy()
    stage = np.empty(7)
    k1 = np.empty(7)
    k2 = np.empty(7)
    k3 = np.empty(7)
    k4 = np.empty(7)
    for i in range(substeps):
        t_a = t_k_s + i * h
        # SeparationSequence.configuration_at: 1 before the switch time, 2 from it on.
        c = configurations[1 if t_a + scalars[_TOLERANCE] >= scalars[_SWITCH] else 0]
        for stage_index in range(4):
            if stage_index == 0:
                t_stage = t_a
                stage[:] = x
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
                out[0] = k[0]
                return status
        for n in range(7):
            x[n] = x[n] + sixth * (k1[n] + 2.0 * k2[n] + 2.0 * k3[n] + k4[n])
        x[6] = -limit if x[6] < -limit else min(x[6], limit)
    out[:] = x
    return _OK


def kernel_supports(atmosphere: Atmosphere) -> bool:
    """True if the compiled kernel covers this atmosphere model (the exponential law, eq. 9)."""
    return isinstance(atmosphere, ExponentialAtmosphere)


class NonlinearStepKernel:
    """RK4 substeps of the nonlinear plant plus actuator over one control period, compiled.

    Piecewise-constant inputs (the configuration) are sampled at each substep start, the
    separation increments and the bolt torque at every RK4 stage, the command is held over the
    period (zero-order hold) and delta_e is clamped to its position limit after each substep,
    as on the reference path (docs/physics.md, "Integrator and step API"). The compile (or the
    load of numba's on-disk cache) happens in the constructor, before step 0.
    """

    def __init__(
        self,
        model: LongitudinalModel,
        configuration_names: Sequence[str],
        sequence: SeparationSequence,
        *,
        actuator: ElevatorActuator,
        substep_s: float,
        substeps: int,
    ) -> None:
        """Resolve every constant of the right-hand side once, then compile.

        Args:
            model: the reference model; its vehicle and atmosphere are read here, never per step.
            configuration_names: the vehicle's configuration names, index j - 1 = configuration j.
            sequence: the separation sequence (switch time, bolt time, disturbance).
            actuator: the elevator actuator.
            substep_s: RK4 step h (s).
            substeps: RK4 steps per control period (>= 1).

        Raises:
            ModelError: for an atmosphere the kernel does not cover (see :func:`kernel_supports`)
                or a vehicle with other than two configurations.
        """
        atmosphere = model.atmosphere
        if not isinstance(atmosphere, ExponentialAtmosphere):
            raise ModelError(
                f"the compiled kernel covers the exponential atmosphere only, not "
                f"{type(atmosphere).__name__}"
            )
        if len(configuration_names) != 2:
            raise ModelError(
                f"the compiled kernel flies two configurations, got {len(configuration_names)}"
            )
        self.model = model
        self.substeps = int(substeps)
        self.configurations = np.array(
            [_configuration_row(model, name) for name in configuration_names], dtype=np.float64
        )
        disturbance = sequence.disturbance
        scalars = np.zeros(_N_SCALARS, dtype=np.float64)
        scalars[_H] = substep_s
        scalars[_RHO0] = atmosphere.rho0_kg_m3
        scalars[_H0] = atmosphere.h0_m
        scalars[_HS] = atmosphere.scale_height_m
        scalars[_SOUND] = atmosphere.properties(atmosphere.h0_m).speed_of_sound_m_s
        scalars[_LOW], scalars[_HIGH] = atmosphere.altitude_range_m
        scalars[_TAU] = actuator.time_constant_s
        scalars[_LIMIT] = actuator.position_limit_rad
        scalars[_RATE_LIMIT] = actuator.rate_limit_rad_s
        scalars[_SWITCH] = sequence.switch_time_s
        scalars[_BOLT] = sequence.bolt_time_s
        scalars[_TOLERANCE] = TIME_TOLERANCE_S
        histories: tuple[IncrementHistory, ...] = ()
        if disturbance is not None:
            scalars[_HAS_DISTURBANCE] = 1.0
            scalars[_WINDOW_END] = sequence.bolt_time_s + disturbance.end_offset_s
            scalars[_BOLT_PEAK] = disturbance.bolt_torque_peak_nm
            scalars[_BOLT_DURATION] = disturbance.bolt_pulse_duration_s
            histories = (disturbance.c_l, disturbance.c_d, disturbance.c_mz)
        width = max((len(h.knot_offsets_s) for h in histories), default=2)
        self.knots = np.zeros((3, width), dtype=np.float64)
        self.shapes = np.zeros((3, width), dtype=np.float64)
        self.counts = np.full(3, 2, dtype=np.int64)
        self.peaks = np.zeros(3, dtype=np.float64)
        for row, history in enumerate(histories):
            count = len(history.knot_offsets_s)
            self.knots[row, :count] = history.knot_offsets_s
            self.shapes[row, :count] = history.shape
            self.counts[row] = count
            self.peaks[row] = history.peak
        self.scalars = scalars
        self._out = np.empty(AUGMENTED_STATE_SIZE, dtype=np.float64)
        self._warm_up()

    def _warm_up(self) -> None:
        """Compile (or load the cached machine code) now, not on the first step."""
        probe = np.zeros(AUGMENTED_STATE_SIZE, dtype=np.float64)
        probe[0] = 1.0  # V > 0; the rest need not be a flight condition
        probe[4] = self.scalars[_H0]
        self._call(probe, 0.0, 0.0)
        self.rates(0.0, probe, CONFIGURATION_WITH_FAIRING, 0.0)

    def _call(self, z: FloatArray, t_k_s: float, command_rad: float) -> int:
        return int(
            _advance(
                z,
                t_k_s,
                command_rad,
                self.substeps,
                self.configurations,
                self.scalars,
                self.knots,
                self.shapes,
                self.counts,
                self.peaks,
                self._out,
            )
        )

    def advance(self, z: FloatArray, t_k_s: float, command_rad: float) -> FloatArray:
        """The augmented state one control period after t_k_s under a held command.

        Substep i starts at t_k_s + i h (multiplied, never accumulated).

        Args:
            z: augmented state (7,) at t_k_s, float64.
            t_k_s: time of z (s).
            command_rad: elevator command held over the period (rad, finite).

        Returns:
            A new (7,) array.

        Raises:
            ModelError: if a stage leaves the model's domain, with the reference's message.
        """
        status = self._call(z, t_k_s, command_rad)
        if status != _OK:
            self._raise(status, float(self._out[0]))
        return self._out.copy()

    def rates(
        self, t_s: float, z: FloatArray, configuration: int, command_rad: float
    ) -> FloatArray:
        """dz/dt of the augmented state at t_s in a configuration (1 or 2), compiled.

        Raises:
            ModelError: as :meth:`LongitudinalModel.derivatives` for speed and altitude.
        """
        out = np.empty(AUGMENTED_STATE_SIZE, dtype=np.float64)
        status = _rates(
            t_s,
            float(z[0]),
            float(z[1]),
            float(z[2]),
            float(z[3]),
            float(z[4]),
            float(z[6]),
            command_rad,
            self.configurations[configuration - 1],
            self.scalars,
            self.knots,
            self.shapes,
            self.counts,
            self.peaks,
            out,
        )
        if status != _OK:
            self._raise(int(status), float(out[0]))
        return out

    def _raise(self, status: int, value: float) -> None:
        if status == _BAD_SPEED:
            raise ModelError(f"speed_m_s = {value!r} must be finite and > 0")
        try:
            self.model.atmosphere.properties(value)
        except FairsepSimError as error:
            raise ModelError(str(error)) from None
        raise ModelError(f"altitude_m = {value!r} is outside the atmosphere")


def _configuration_row(model: LongitudinalModel, name: str) -> list[float]:
    """m, J_z, S, L, then the C_D, C_L, C_mz coefficients in POLYNOMIAL_TERMS order."""
    config = model.configuration(name)
    aero = config.aero
    row = [
        config.mass_kg,
        config.inertia_zz_kg_m2,
        config.reference_area_m2,
        config.reference_length_m,
    ]
    for polynomial in (aero.c_d, aero.c_l, aero.c_mz):
        row.extend(float(getattr(polynomial, term)) for term in POLYNOMIAL_TERMS)
    assert len(row) == _ROW
    return row
