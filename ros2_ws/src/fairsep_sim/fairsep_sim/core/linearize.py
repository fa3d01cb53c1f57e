"""Short-period linearisation of the nonlinear model at trim (eq. 10-11, state [omega_z, alpha]).

The reduced state is z = [omega_z, alpha] and the input u = delta_e. Around a trim point
(:func:`fairsep_sim.core.trim.trim`) speed V, altitude H and flight-path angle theta are frozen
at their trim values (the short-period approximation: they change on the much slower phugoid
time scale); the pitch angle follows alpha, vartheta = theta_trim + alpha. The reduced
right-hand side is taken from the full nonlinear one::

    domega_z/dt = [dx/dt]_omega_z
    dalpha/dt   = [dx/dt]_vartheta - [dx/dt]_theta = omega_z - (Y - m g cos theta) / (m V)

and A = df/dz, B = df/du are its central differences at trim. With theta_trim = 0 the gravity
term m g cos theta is constant in z and u (its derivative g sin(theta_trim) / V with respect to
theta is zero, and theta is not a state here anyway), so it drops out of A and B; lift does not
depend on omega_z, so A(2,1) = 1. The result has the section-3 shape
A = [[-a1, -a2], [1, -a4]], B = [[-a3], [-a5]].
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Final

import numpy as np
from numpy.typing import NDArray

from fairsep_sim.core.longitudinal import (
    IDX_FLIGHT_PATH,
    IDX_OMEGA_Z,
    IDX_PITCH,
    LongitudinalModel,
)
from fairsep_sim.core.trim import TrimPoint, trim

__all__ = [
    "FROZEN_STATES",
    "INPUT_ORDER",
    "SHORT_PERIOD_STATE",
    "Linearization",
    "linearize",
    "linearize_at",
]

SHORT_PERIOD_STATE: Final = ("omega_z", "alpha")
"""State order of the linear plant (the paper's section-3 matrices)."""
INPUT_ORDER: Final = ("delta_e",)
FROZEN_STATES: Final = ("speed_m_s", "flight_path_angle_rad", "altitude_m", "downrange_m")
"""Nonlinear states held at their trim values in the short-period linearisation."""

OMEGA_STEP_RAD_S: Final = 1.0e-5
ALPHA_STEP_RAD: Final = 1.0e-5
DELTA_STEP_RAD: Final = 1.0e-5


@dataclass(frozen=True)
class Linearization:
    """A, B of the short-period model at a trim point.

    Attributes:
        A: 2 x 2, state order ``state_order``.
        B: 2 x 1, input delta_e (rad).
        state_order: ``("omega_z", "alpha")``.
        trim: the trim point linearised about.
    """

    A: NDArray[np.float64]
    B: NDArray[np.float64]
    state_order: tuple[str, ...]
    trim: TrimPoint


def _reduced_rates(
    model: LongitudinalModel,
    point: TrimPoint,
    omega_rad_s: float,
    alpha_rad: float,
    delta_e_rad: float,
) -> NDArray[np.float64]:
    """[domega_z/dt, dalpha/dt] of the nonlinear model with V, H, theta frozen at trim."""
    x = np.array(point.x, dtype=np.float64)
    x[IDX_OMEGA_Z] = omega_rad_s
    x[IDX_PITCH] = x[IDX_FLIGHT_PATH] + alpha_rad
    rates = model.derivatives(x, delta_e_rad, point.configuration)
    return np.array(
        (rates[IDX_OMEGA_Z], rates[IDX_PITCH] - rates[IDX_FLIGHT_PATH]), dtype=np.float64
    )


def linearize_at(model: LongitudinalModel, point: TrimPoint) -> Linearization:
    """Central-difference A, B of the reduced nonlinear right-hand side at a given trim point."""
    omega0 = float(point.x[IDX_OMEGA_Z])
    alpha0 = point.alpha_rad
    delta0 = point.delta_e_rad
    A = np.empty((2, 2), dtype=np.float64)
    B = np.empty((2, 1), dtype=np.float64)
    A[:, 0] = (
        _reduced_rates(model, point, omega0 + OMEGA_STEP_RAD_S, alpha0, delta0)
        - _reduced_rates(model, point, omega0 - OMEGA_STEP_RAD_S, alpha0, delta0)
    ) / (2.0 * OMEGA_STEP_RAD_S)
    A[:, 1] = (
        _reduced_rates(model, point, omega0, alpha0 + ALPHA_STEP_RAD, delta0)
        - _reduced_rates(model, point, omega0, alpha0 - ALPHA_STEP_RAD, delta0)
    ) / (2.0 * ALPHA_STEP_RAD)
    B[:, 0] = (
        _reduced_rates(model, point, omega0, alpha0, delta0 + DELTA_STEP_RAD)
        - _reduced_rates(model, point, omega0, alpha0, delta0 - DELTA_STEP_RAD)
    ) / (2.0 * DELTA_STEP_RAD)
    A.setflags(write=False)
    B.setflags(write=False)
    return Linearization(A=A, B=B, state_order=SHORT_PERIOD_STATE, trim=point)


def linearize(
    model: LongitudinalModel, configuration: str, mach: float, altitude_m: float
) -> Linearization:
    """Trim at (Mach, altitude) and linearise there (short-period, state [omega_z, alpha]).

    Raises:
        ModelError: unknown configuration or a flight condition outside the envelope.
        TrimError: no trim inside the envelope.
    """
    return linearize_at(model, trim(model, configuration, mach, altitude_m))
