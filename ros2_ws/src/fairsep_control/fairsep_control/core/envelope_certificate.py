"""Independent certificate of an envelope-robust design (numpy/scipy only, no solver trust).

Recomputed from the stored linearisations (:mod:`fairsep_control.core.envelope`), K_j, P and W;
nothing the LMI solver reports is used. With W^(1/2) the symmetric root of W = P^-1 and, per
linearisation (A, B) of mode j flown with K_j, the closed loop L = A + B K_j in W-weighted
coordinates L~ = W^(-1/2) L W^(1/2) (congruent to the LMIs' M = L W), a margin is positive when
the check holds (``passed`` is margin > 0):

- ``decay_<set>:<mode>``: -lambda_max(L~ + L~^T + 2 a I) [1/s], the minimum over the set: V =
  x^T P x decays at least like exp(-2 a t) on every point of the set under arbitrary switching;
- ``sector_<set>:<mode>``: -lambda_max([[s (L~ + L~^T), c (L~ - L~^T)], [c (L~^T - L~),
  s (L~ + L~^T)]]) with s = sin(theta), c = cos(theta) [1/s]: the Chilali-Gahinet sector LMI
  (poles with damping >= cos(theta)) holds with the common P;
- ``poles_in_region_<set>:<mode>``: min over eigenvalues lambda of min(-a - Re lambda,
  -Re lambda sin(theta) - |Im lambda| cos(theta)) [1/s] (the LMIs imply it; checked directly);
- ``mismatch_window:<i>|<j>``: 1 / tau - beta_ij with beta_ij = max lambda_max(L~_ij + L~_ij^T)
  over mode i's vertices and interior points flown with K_j (V grows by at most e over tau);
- ``x0_in_ellipsoid``: 1 - max x0^T P x0; ``u_max_on_ellipsoid:<mode>``: u_max -
  sqrt(lambda_max(K_j W K_j^T)) [rad] (the ellipsoid is invariant by the decay checks);
- ``gain_margin:<mode>``, ``phase_margin:<mode>``, ``sampled_loop_stable:<mode>``: the worst
  margin at the elevator over the vertices and the two ends of the actuator lag range
  (:mod:`fairsep_control.core.loop_margins`) minus the floor (6 dB, 45 deg), and 1 - the largest
  spectral radius of the sampled closed loop.

``<set>`` is ``vertices`` (the box corners) or ``interior`` (the seeded interior points). With
integral action (K has n + 1 columns) every (A, B) is augmented with int alpha dt first
(:func:`fairsep_control.core.envelope.augment`); the loop margins then include the integrator.

Not certified: the nonlinear model between the stored points (the interior sample is a test,
not a proof), the actuator's rate and position limits, the trim offset at the switch.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from fairsep_common.design import MISMATCH_WINDOW_FACTOR, Check, Mismatch, MismatchPair
from fairsep_control.core.envelope import Envelope, ModeEnvelope, augment

__all__ = [
    "GAIN_MARGIN_FLOOR_DB",
    "PHASE_MARGIN_FLOOR_DEG",
    "EnvelopeCertificate",
    "Region",
    "certify_envelope",
    "closed_loops",
    "decay_margins",
    "sector_margins",
]

FloatArray = npt.NDArray[np.float64]

GAIN_MARGIN_FLOOR_DB = 6.0
PHASE_MARGIN_FLOOR_DEG = 45.0


@dataclass(frozen=True)
class Region:
    """The LMI region: Re(lambda) < -decay and damping >= cos(sector half-angle).

    Attributes:
        decay: a [1/s] (V decays like exp(-2 a t)).
        sector_half_angle_deg: theta [deg], 0 < theta < 90.
    """

    decay: float
    sector_half_angle_deg: float

    @property
    def theta_rad(self) -> float:
        """theta [rad]."""
        return math.radians(self.sector_half_angle_deg)


@dataclass(frozen=True)
class EnvelopeCertificate:
    """The checks, the mismatch certificate, the per-vertex loop margins and the summary figures.

    Attributes:
        checks: as in the module docstring, in a fixed order.
        mismatch: growth rates beta_ij (max over mode i's points) and the required window.
        margins: one mapping per mode, vertex and actuator lag (JSON-ready).
        figures: worst values (JSON-ready): decay/sector residuals, tau_max per pair, GM, PM.
    """

    checks: tuple[Check, ...]
    mismatch: Mismatch
    margins: tuple[dict[str, Any], ...]
    figures: dict[str, Any]


def _root(W: FloatArray) -> tuple[FloatArray, FloatArray]:
    values, vectors = np.linalg.eigh(0.5 * (W + W.T))
    root = (vectors * np.sqrt(np.clip(values, 0.0, None))) @ vectors.T
    return root, np.linalg.inv(root)


def closed_loops(A: FloatArray, B: FloatArray, K: FloatArray) -> FloatArray:
    """A + B K for a stack of (A, B)."""
    return np.asarray(A + B @ K, dtype=np.float64)


def _weighted(loops: FloatArray, W: npt.ArrayLike) -> FloatArray:
    root, inverse_root = _root(np.asarray(W, dtype=np.float64))
    return np.asarray(inverse_root @ loops @ root, dtype=np.float64)


def decay_margins(loops: FloatArray, W: npt.ArrayLike, decay: float) -> FloatArray:
    """-lambda_max(L~ + L~^T + 2 a I) per closed loop of the stack [1/s]."""
    scaled = _weighted(loops, W)
    n = scaled.shape[-1]
    symmetric = scaled + np.swapaxes(scaled, -1, -2) + 2.0 * decay * np.eye(n)
    return np.asarray(-np.linalg.eigvalsh(symmetric)[..., -1], dtype=np.float64)


def sector_margins(loops: FloatArray, W: npt.ArrayLike, theta_rad: float) -> FloatArray:
    """-lambda_max of the sector LMI in W-weighted coordinates, per closed loop [1/s]."""
    scaled = _weighted(loops, W)
    transposed = np.swapaxes(scaled, -1, -2)
    s, c = math.sin(theta_rad), math.cos(theta_rad)
    top = np.concatenate([s * (scaled + transposed), c * (scaled - transposed)], axis=-1)
    bottom = np.concatenate([c * (transposed - scaled), s * (scaled + transposed)], axis=-1)
    block = np.concatenate([top, bottom], axis=-2)
    return np.asarray(-np.linalg.eigvalsh(block)[..., -1], dtype=np.float64)


def _pole_margins(loops: FloatArray, region: Region) -> FloatArray:
    eigenvalues = np.linalg.eigvals(loops)
    s, c = math.sin(region.theta_rad), math.cos(region.theta_rad)
    decay = -region.decay - eigenvalues.real
    sector = -eigenvalues.real * s - np.abs(eigenvalues.imag) * c
    return np.asarray(np.minimum(decay, sector).min(axis=-1), dtype=np.float64)


def _growth_rates(loops: FloatArray, W: FloatArray) -> FloatArray:
    scaled = _weighted(loops, W)
    return np.asarray(
        np.linalg.eigvalsh(scaled + np.swapaxes(scaled, -1, -2))[..., -1], dtype=np.float64
    )


def _plant_sets(mode: ModeEnvelope, integral: bool) -> dict[str, tuple[FloatArray, FloatArray]]:
    sets = {
        "vertices": (mode.vertex_a, mode.vertex_b),
        "interior": (mode.interior_a, mode.interior_b),
    }
    if integral:
        sets = {name: augment(A, B) for name, (A, B) in sets.items()}
    return sets


def certify_envelope(  # noqa: PLR0917 - the certificate's inputs, as the docstring
    envelope: Envelope,
    gains: Mapping[str, npt.ArrayLike],
    P: npt.ArrayLike,
    W: npt.ArrayLike,
    region: Region,
    mismatch_window_s: float | None = None,
    u_max: float | None = None,
    x0_set: Iterable[npt.ArrayLike] | None = None,
    with_margins: bool = True,
) -> EnvelopeCertificate:
    """Run every check of the module docstring on the envelope's stored linearisations.

    Args:
        envelope: the vertex file.
        gains: mode name -> K_j (1 x n, or 1 x (n + 1) with integral action).
        P: common Lyapunov matrix; W: P^-1 as returned by the synthesis.
        region: decay a and sector half-angle theta.
        mismatch_window_s: the window tau both mismatched directions must certify [s], or None.
        u_max: elevator limit on the ellipsoid {x^T P x <= 1} [rad], or None.
        x0_set: states the ellipsoid must contain (full state, with u_max).
        with_margins: compute the loop margins at the elevator (the slow part, and the only
            one that needs scipy).
    """
    checks: list[Check] = []

    def add(name: str, margin: float) -> None:
        value = float(margin) if math.isfinite(margin) else (math.inf if margin > 0 else -math.inf)
        checks.append(Check(name, value > 0.0, value))

    P = 0.5 * (np.asarray(P, dtype=np.float64) + np.asarray(P, dtype=np.float64).T)
    W = 0.5 * (np.asarray(W, dtype=np.float64) + np.asarray(W, dtype=np.float64).T)
    K = {name: np.atleast_2d(np.asarray(gains[name], dtype=np.float64)) for name in gains}
    n_full = P.shape[0]
    integral = n_full == envelope.n_states + 1
    eigenvalues = np.linalg.eigvalsh(P)
    add("P_positive_definite", float(eigenvalues[0] / max(abs(eigenvalues[-1]), 1e-300)))
    add("P_inverse_of_W", 1e-6 - float(np.linalg.norm(P @ W - np.eye(n_full), 2)))
    # The checks are computed with W = P^-1 recomputed from P: P is what the law's V uses.
    W_p = np.asarray(np.linalg.inv(P), dtype=np.float64)
    figures: dict[str, Any] = {"integral_action": integral}
    sets = {mode.name: _plant_sets(mode, integral) for mode in envelope.modes}
    for mode in envelope.modes:
        for set_name, (A, B) in sets[mode.name].items():
            loops = closed_loops(A, B, K[mode.name])
            decay = decay_margins(loops, W_p, region.decay)
            sector = sector_margins(loops, W_p, region.theta_rad)
            poles = _pole_margins(loops, region)
            add(f"decay_{set_name}:{mode.name}", float(decay.min()))
            add(f"sector_{set_name}:{mode.name}", float(sector.min()))
            add(f"poles_in_region_{set_name}:{mode.name}", float(poles.min()))
            figures[f"decay_residual_{set_name}:{mode.name}"] = float(-decay.min())
            figures[f"sector_residual_{set_name}:{mode.name}"] = float(-sector.min())
            figures[f"points_{set_name}:{mode.name}"] = len(A)
    pairs: list[MismatchPair] = []
    allowed = (
        None if mismatch_window_s is None else math.log(MISMATCH_WINDOW_FACTOR) / mismatch_window_s
    )
    for i, plant_mode in enumerate(envelope.modes, start=1):
        for j, gain_mode in enumerate(envelope.modes, start=1):
            if i == j:
                continue
            rate = max(
                float(_growth_rates(closed_loops(A, B, K[gain_mode.name]), W_p).max())
                for A, B in sets[plant_mode.name].values()
            )
            pairs.append(MismatchPair(i, j, rate))
            figures[f"tau_max_s:{i}|{j}"] = (  # None: V never grows (unbounded window)
                math.log(MISMATCH_WINDOW_FACTOR) / rate if rate > 0.0 else None
            )
            if allowed is not None:
                add(f"mismatch_window:{i}|{j}", allowed - rate)
    mismatch = Mismatch(tuple(pairs), MISMATCH_WINDOW_FACTOR, mismatch_window_s)
    if u_max is not None:
        points = [np.asarray(x0, dtype=np.float64).ravel() for x0 in (x0_set or [])]
        if points:
            add("x0_in_ellipsoid", 1.0 - max(float(x0 @ P @ x0) for x0 in points))
        for mode in envelope.modes:
            gain = K[mode.name]
            peak = float(np.sqrt(max(float(np.linalg.eigvalsh(gain @ W_p @ gain.T)[-1]), 0.0)))
            add(f"u_max_on_ellipsoid:{mode.name}", u_max - peak)
    margins: list[dict[str, Any]] = []
    if with_margins:
        margins = _margin_checks(envelope, K, integral, add, figures)
    return EnvelopeCertificate(tuple(checks), mismatch, tuple(margins), figures)


def _margin_checks(
    envelope: Envelope,
    K: Mapping[str, FloatArray],
    integral: bool,
    add: Any,
    figures: dict[str, Any],
) -> list[dict[str, Any]]:
    """Loop margins at every vertex and both ends of the actuator lag range (module docstring)."""
    # Lazy: scipy only for the margins; the controller's pre-flight re-check is numpy alone.
    from fairsep_control.core.loop_margins import loop_margins  # noqa: PLC0415

    margins: list[dict[str, Any]] = []
    lags = sorted(set(envelope.actuator_time_constant_s))
    for mode in envelope.modes:
        A_set, B_set = mode.vertex_a, mode.vertex_b
        if integral:
            A_set, B_set = augment(A_set, B_set)
        worst_gm, worst_pm, worst_radius = math.inf, math.inf, 0.0
        for index, (A, B) in enumerate(zip(A_set, B_set, strict=True)):
            for lag in lags:
                result = loop_margins(A, B, K[mode.name], lag, envelope.control_period_s)
                worst_gm = min(worst_gm, result.gain_margin_db)
                worst_pm = min(worst_pm, result.phase_margin_deg)
                worst_radius = max(worst_radius, result.closed_loop_radius)
                margins.append(
                    {
                        "mode": mode.name,
                        "vertex": index,
                        "values": dict(
                            zip(mode.parameters, mode.vertex_values[index].tolist(), strict=True)
                        ),
                        "actuator_time_constant_s": lag,
                        "gain_margin_db": _json_float(result.gain_margin_db),
                        "upper_gain_margin_db": _json_float(result.upper_gain_margin_db),
                        "lower_gain_margin_db": _json_float(result.lower_gain_margin_db),
                        "phase_margin_deg": _json_float(result.phase_margin_deg),
                        "crossover_rad_s": _json_float(result.crossover_rad_s),
                        "closed_loop_radius": result.closed_loop_radius,
                    }
                )
        add(f"gain_margin:{mode.name}", worst_gm - GAIN_MARGIN_FLOOR_DB)
        add(f"phase_margin:{mode.name}", worst_pm - PHASE_MARGIN_FLOOR_DEG)
        add(f"sampled_loop_stable:{mode.name}", 1.0 - worst_radius)
        figures[f"worst_gain_margin_db:{mode.name}"] = _json_float(worst_gm)
        figures[f"worst_phase_margin_deg:{mode.name}"] = _json_float(worst_pm)
    return margins


def _json_float(value: float) -> float | None:
    """A float JSON can carry (None for an infinite margin: no crossing)."""
    return float(value) if math.isfinite(value) else None
