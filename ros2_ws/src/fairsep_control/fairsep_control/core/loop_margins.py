"""Gain and phase margins at the elevator of the sampled state-feedback loop (numpy/scipy only).

The loop is broken at the elevator command. The plant x' = A x + B delta with the elevator
actuator delta' = (delta_cmd - delta) / tau_a is discretised exactly with a zero-order hold of
the control period T (the law samples x at t_k and holds delta_cmd = K x_k until t_k + T; the
simulator's own sample-and-hold): [x; delta]_{k+1} = Phi [x; delta]_k + Gamma delta_cmd_k. The
return ratio at the elevator command is L(z) = -[K 0] (z I - Phi)^-1 Gamma, evaluated on
z = exp(j w T) for w up to the Nyquist frequency pi / T. It is exact for the sampled loop (no
delay approximation of the hold). The actuator's rate and position limits are not in it.

Margins (the usual definitions, for an open loop that may be unstable):

- gain margin: every crossing of the negative real axis at -c (the grid's ends z = 1 and z = -1
  included) gives a critical gain 1 / c; the
  upper margin is the smallest critical gain above 1, the lower margin the largest below 1
  (present when the open loop needs a minimum gain, e.g. a statically unstable airframe);
  ``gain_margin_db`` = min(20 log10 upper, -20 log10 lower) (inf when there is none);
- phase margin: at every gain crossover |L| = 1, the angle between L and -1; the smallest;
- ``closed_loop_radius``: the spectral radius of Phi + Gamma [K 0], < 1 for a stable sampled
  loop (the margins mean nothing otherwise).
"""

from __future__ import annotations

import cmath
import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from scipy.linalg import expm

__all__ = ["LoopMargins", "loop_margins", "sampled_loop"]

FloatArray = npt.NDArray[np.float64]

#: Frequency grid points (log-spaced from :data:`LOWEST_FREQUENCY` to pi / T).
GRID_POINTS = 20000
LOWEST_FREQUENCY = 1e-3  # rad/s


@dataclass(frozen=True)
class LoopMargins:
    """Margins of one loop (module docstring).

    Attributes:
        gain_margin_db: min of the upper and lower margins [dB] (inf: none).
        upper_gain_margin_db: 20 log10 of the smallest critical gain > 1 [dB] (inf: none).
        lower_gain_margin_db: -20 log10 of the largest critical gain < 1 [dB] (inf: none).
        phase_margin_deg: smallest phase margin over the gain crossovers [deg] (inf: none).
        crossover_rad_s: the gain crossover frequency of the smallest phase margin [rad/s].
        closed_loop_radius: spectral radius of the sampled closed loop [-].
    """

    gain_margin_db: float
    upper_gain_margin_db: float
    lower_gain_margin_db: float
    phase_margin_deg: float
    crossover_rad_s: float
    closed_loop_radius: float


def sampled_loop(
    A: npt.ArrayLike, B: npt.ArrayLike, actuator_time_constant_s: float, period_s: float
) -> tuple[FloatArray, FloatArray]:
    """Phi, Gamma of the plant with its first-order actuator under a zero-order hold of T."""
    A = np.asarray(A, dtype=np.float64)
    B = np.asarray(B, dtype=np.float64)
    n = A.shape[0]
    continuous = np.zeros((n + 2, n + 2))
    continuous[:n, :n] = A
    continuous[:n, n : n + 1] = B
    continuous[n, n] = -1.0 / actuator_time_constant_s
    continuous[n, n + 1] = 1.0 / actuator_time_constant_s
    discrete = expm(continuous * period_s)
    return discrete[: n + 1, : n + 1], discrete[: n + 1, n + 1 :]


def _interpolate(values: npt.NDArray[np.complex128], index: int, fraction: float) -> complex:
    return complex(values[index] + fraction * (values[index + 1] - values[index]))


def loop_margins(
    A: npt.ArrayLike,
    B: npt.ArrayLike,
    K: npt.ArrayLike,
    actuator_time_constant_s: float,
    period_s: float,
) -> LoopMargins:
    """Margins at the elevator of u = K x on (A, B) with the actuator lag and the hold T."""
    Phi, Gamma = sampled_loop(A, B, actuator_time_constant_s, period_s)
    n = Phi.shape[0]
    K_row = np.zeros((1, n))
    K_row[0, : n - 1] = np.asarray(K, dtype=np.float64).reshape(-1)
    radius = float(np.max(np.abs(np.linalg.eigvals(Phi + Gamma @ K_row))))
    frequencies = np.logspace(
        math.log10(LOWEST_FREQUENCY), math.log10(math.pi / period_s), GRID_POINTS
    )
    z = np.exp(1j * frequencies * period_s)
    # Resolvent by the eigendecomposition of Phi (distinct eigenvalues: the actuator pole and
    # the airframe's are apart); checked against a direct solve at one frequency.
    eigenvalues, vectors = np.linalg.eig(Phi)
    left = (K_row @ vectors).reshape(-1)
    right = np.linalg.solve(vectors, Gamma).reshape(-1)
    L = -((left * right)[None, :] / (z[:, None] - eigenvalues[None, :])).sum(axis=1)
    probe = -(K_row @ np.linalg.solve(z[0] * np.eye(n) - Phi, Gamma))[0, 0]
    if not np.isclose(probe, L[0], rtol=1e-6, atol=1e-12):
        L = np.array([-(K_row @ np.linalg.solve(zz * np.eye(n) - Phi, Gamma))[0, 0] for zz in z])
    upper: list[float] = []
    lower: list[float] = []
    imag = L.imag
    for i in np.nonzero(np.sign(imag[:-1]) != np.sign(imag[1:]))[0]:
        fraction = imag[i] / (imag[i] - imag[i + 1]) if imag[i] != imag[i + 1] else 0.0
        real = _interpolate(L, int(i), float(fraction)).real
        if real < 0.0:
            critical = -1.0 / real
            (upper if critical > 1.0 else lower).append(critical)
    # The grid's ends are on the real axis too: z = 1 (w = 0; infinite with an integrator) and
    # z = -1 (the Nyquist frequency).
    for end in (1.0, -1.0):
        if np.min(np.abs(eigenvalues - end)) > 1e-12:
            value = -(K_row @ np.linalg.solve(end * np.eye(n) - Phi, Gamma))[0, 0]
            if value.real < 0.0:
                critical = -1.0 / float(value.real)
                (upper if critical > 1.0 else lower).append(critical)
    upper_db = 20.0 * math.log10(min(upper)) if upper else math.inf
    lower_db = -20.0 * math.log10(max(lower)) if lower else math.inf
    magnitude = np.abs(L) - 1.0
    phase_margin, crossover = math.inf, math.nan
    for i in np.nonzero(np.sign(magnitude[:-1]) != np.sign(magnitude[1:]))[0]:
        fraction = magnitude[i] / (magnitude[i] - magnitude[i + 1])
        angle = math.degrees(cmath.phase(_interpolate(L, int(i), float(fraction))))
        margin = 180.0 - abs(angle)  # angle between L and -1
        if margin < phase_margin:
            phase_margin = margin
            crossover = float(frequencies[i] + fraction * (frequencies[i + 1] - frequencies[i]))
    return LoopMargins(
        gain_margin_db=min(upper_db, lower_db),
        upper_gain_margin_db=upper_db,
        lower_gain_margin_db=lower_db,
        phase_margin_deg=phase_margin,
        crossover_rad_s=crossover,
        closed_loop_radius=radius,
    )
