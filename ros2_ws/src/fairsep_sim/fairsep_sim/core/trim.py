"""Trim of the nonlinear longitudinal model (eq. 8-9) in level, unpowered flight.

The trim point at Mach M and altitude H is level flight (theta = 0) with no pitch rate, speed
V = M a(H), and the angle of attack alpha and elevator delta_e that solve the two balances of
the model's own right-hand side::

    J_z domega_z/dt = q S L C_mz(alpha, delta_e, M) = 0          (moment balance)
    m V dtheta/dt   = q S C_L(alpha, delta_e, M) - m g = 0        (vertical force balance)

The vehicle has no thrust, so the axial balance cannot hold: at trim dV/dt = -q S C_D / m < 0,
which the trim point reports (``speed_rate_m_s2``) and the short-period linearisation ignores
(speed is frozen there). The two equations are solved by Newton's method from alpha = delta_e = 0
with a central-difference Jacobian of the right-hand side; the iteration is deterministic.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from fairsep_sim.core.atmosphere import gravity_m_s2
from fairsep_sim.core.errors import FairsepSimError, ModelError, TrimError
from fairsep_sim.core.longitudinal import (
    IDX_ALTITUDE,
    IDX_FLIGHT_PATH,
    IDX_OMEGA_Z,
    IDX_PITCH,
    IDX_SPEED,
    LONGITUDINAL_STATE,
    LongitudinalModel,
)

__all__ = ["TrimPoint", "check_flight_condition", "trim"]

_MAX_ITERATIONS = 50
_JACOBIAN_STEP = 1.0e-6  # rad, for both alpha and delta_e
_MAX_NEWTON_STEP_RAD = 0.05
_TOLERANCE = 1.0e-12  # on the moment coefficient and on the load-factor error


@dataclass(frozen=True)
class TrimPoint:
    """A trimmed flight condition of one configuration.

    Attributes:
        x: full state at trim, order LONGITUDINAL_STATE (theta = 0, omega_z = 0, downrange 0).
        alpha_rad: trim angle of attack.
        delta_e_rad: trim elevator deflection.
        configuration: configuration name.
        mach: Mach number.
        altitude_m: altitude.
        speed_m_s: V = Mach a(H).
        dynamic_pressure_pa: q at trim.
        speed_rate_m_s2: dV/dt at trim (negative: unpowered, drag is not balanced).
        iterations: Newton iterations used.
    """

    x: NDArray[np.float64]
    alpha_rad: float
    delta_e_rad: float
    configuration: str
    mach: float
    altitude_m: float
    speed_m_s: float
    dynamic_pressure_pa: float
    speed_rate_m_s2: float
    iterations: int


def check_flight_condition(model: LongitudinalModel, mach: float, altitude_m: float) -> None:
    """Refuse a Mach number or altitude outside the vehicle's envelope.

    Raises:
        ModelError: naming ``mach`` or ``altitude_m`` and the valid range.
    """
    envelope = model.vehicle.envelope
    for name, value, (low, high) in (
        ("mach", mach, envelope.mach_range),
        ("altitude_m", altitude_m, envelope.altitude_range_m),
    ):
        if not math.isfinite(value):
            raise ModelError(f"{name} = {value!r} must be finite")
        if not low <= value <= high:
            raise ModelError(
                f"{name} = {value:g} is outside the model's validity range [{low:g}, {high:g}]"
            )


def _state(speed_m_s: float, altitude_m: float, alpha_rad: float) -> NDArray[np.float64]:
    x = np.zeros(len(LONGITUDINAL_STATE), dtype=np.float64)
    x[IDX_SPEED] = speed_m_s
    x[IDX_FLIGHT_PATH] = 0.0
    x[IDX_PITCH] = alpha_rad
    x[IDX_OMEGA_Z] = 0.0
    x[IDX_ALTITUDE] = altitude_m
    return x


def trim(model: LongitudinalModel, configuration: str, mach: float, altitude_m: float) -> TrimPoint:
    """Trim one configuration in level unpowered flight at (Mach, altitude).

    Args:
        model: the nonlinear model.
        configuration: configuration name.
        mach: flight Mach number.
        altitude_m: geometric altitude.

    Returns:
        The trim point.

    Raises:
        ModelError: unknown configuration or a flight condition outside the envelope.
        TrimError: no trim with |alpha| and |delta_e| inside the envelope's limits.
    """
    config = model.configuration(configuration)
    check_flight_condition(model, mach, altitude_m)
    try:
        air = model.atmosphere.properties(altitude_m)
    except FairsepSimError as error:
        raise ModelError(str(error)) from None
    speed_m_s = mach * air.speed_of_sound_m_s
    q_pa = 0.5 * air.density_kg_m3 * speed_m_s * speed_m_s
    # Scale the residuals to a moment coefficient and a load-factor error.
    moment_scale = config.inertia_zz_kg_m2 / (
        q_pa * config.reference_area_m2 * config.reference_length_m
    )
    force_scale = speed_m_s / gravity_m_s2(altitude_m)

    def residual(z: NDArray[np.float64]) -> NDArray[np.float64]:
        rates = model.derivatives(_state(speed_m_s, altitude_m, z[0]), float(z[1]), configuration)
        return np.array(
            (rates[IDX_OMEGA_Z] * moment_scale, rates[IDX_FLIGHT_PATH] * force_scale),
            dtype=np.float64,
        )

    z = np.zeros(2, dtype=np.float64)
    envelope = model.vehicle.envelope
    converged = False
    iterations = 0
    for iterations in range(1, _MAX_ITERATIONS + 1):  # noqa: B007 - reported below
        r = residual(z)
        if float(np.max(np.abs(r))) <= _TOLERANCE:
            converged = True
            break
        jacobian = np.empty((2, 2), dtype=np.float64)
        for column in range(2):
            step = np.zeros(2, dtype=np.float64)
            step[column] = _JACOBIAN_STEP
            jacobian[:, column] = (residual(z + step) - residual(z - step)) / (2.0 * _JACOBIAN_STEP)
        try:
            newton = np.linalg.solve(jacobian, -r)
        except np.linalg.LinAlgError:
            raise TrimError(
                f"trim of {configuration!r} at Mach {mach:g}, {altitude_m:g} m: singular Jacobian"
            ) from None
        largest = float(np.max(np.abs(newton)))
        if largest > _MAX_NEWTON_STEP_RAD:
            newton *= _MAX_NEWTON_STEP_RAD / largest
        z = z + newton
        if (
            abs(z[0]) > 2.0 * envelope.alpha_limit_rad
            or abs(z[1]) > 2.0 * envelope.delta_e_limit_rad
        ):
            break
    alpha_rad, delta_e_rad = float(z[0]), float(z[1])
    where = f"trim of {configuration!r} at Mach {mach:g}, altitude {altitude_m:g} m"
    if not converged:
        raise TrimError(
            f"{where}: no trim found with |alpha| <= {math.degrees(envelope.alpha_limit_rad):g} deg"
            f" and |delta_e| <= {math.degrees(envelope.delta_e_limit_rad):g} deg"
        )
    if abs(alpha_rad) > envelope.alpha_limit_rad or abs(delta_e_rad) > envelope.delta_e_limit_rad:
        raise TrimError(
            f"{where}: trim alpha = {math.degrees(alpha_rad):.3f} deg, delta_e = "
            f"{math.degrees(delta_e_rad):.3f} deg is outside |alpha| <= "
            f"{math.degrees(envelope.alpha_limit_rad):g} deg, |delta_e| <= "
            f"{math.degrees(envelope.delta_e_limit_rad):g} deg"
        )
    x = _state(speed_m_s, altitude_m, alpha_rad)
    rates = model.derivatives(x, delta_e_rad, configuration)
    x.setflags(write=False)
    return TrimPoint(
        x=x,
        alpha_rad=alpha_rad,
        delta_e_rad=delta_e_rad,
        configuration=configuration,
        mach=mach,
        altitude_m=altitude_m,
        speed_m_s=speed_m_s,
        dynamic_pressure_pa=q_pa,
        speed_rate_m_s2=float(rates[IDX_SPEED]),
        iterations=iterations,
    )
