"""Independent certificates of a switched state-feedback design (numpy/scipy only, no solver).

Everything here is recomputed from the plant and the returned numbers (K_j, P, W); nothing the LMI
solver reports is trusted. A margin is positive when the check holds; ``passed`` is
``margin > 0``. The checks:

- ``P_positive_definite``: lambda_min(P) / lambda_max(P) [-].
- ``P_inverse_of_W``: 1e-6 - ||P W - I||_2 [-] (P and W must describe the same ellipsoid).
- ``poles_in_region:<mode>``: eigenvalues of L_j = A_j + B_j K_j in the open disk C(d, r)
  (centre -d - r, radius r): r - max |lambda + d + r| [1/s]; without a region, -max Re(lambda).
- ``lyapunov_decrease:<mode>``: the common Lyapunov function V = x^T P x decays like
  exp(-2 d t) under arbitrary switching iff L_j^T P + P L_j + 2 d P < 0 for every mode. The
  margin is -lambda_max(W^(1/2) (L_j^T P + P L_j + 2 d P) W^(1/2)) [1/s]: by Sylvester's law of
  inertia it has the sign of -lambda_max(L_j^T P + P L_j + 2 d P), and its value is the decay rate
  of V still in hand beyond 2 d.
- Uncertain plants (Delta A_j = D_j F_j E_j, F^T F <= I), for every mode:
  ``robust_poles_in_region:<mode>``: the pole margin at every F of the set below (minimum);
  ``robust_lyapunov_vertices:<mode>``: the Lyapunov margin at the vertex set below;
  ``robust_lyapunov_all_F:<mode>``: the Lyapunov margin for *every* admissible F, computed by
  Petersen's lemma as max over a > 0 of -lambda_max(Y + a G G^T + a^-1 H^T H) with
  Y = W^(1/2)(L^T P + P L + 2 d P)W^(1/2), G = W^(-1/2) D, H = E W^(1/2) (exact: the lemma is
  lossless for one unstructured norm-bounded block).
  The F set: for scalar F the vertices are F = -1, +1; the pole check also uses a 41-point grid
  on [-1, 1] (eigenvalues are not convex in F). For matrix F (p x q): F = 0, every diagonal sign
  pattern +-1 (up to 2^8 of them) and 200 seeded random partial isometries (Haar), which are
  extreme points of the unit spectral-norm ball. For scalar F the vertex check is exact (the
  Lyapunov matrix is affine in F, lambda_max convex), for matrix F it is a sample; the
  all-F check is exact in both cases.
- ``x0_in_ellipsoid`` (with u_max): 1 - max_i x0_i^T P x0_i [-].
- ``u_max_on_ellipsoid:<mode>`` (with u_max): u_max - max over {x^T P x <= 1} of ||K_j x||
  = u_max - sqrt(lambda_max(K_j W K_j^T)) [rad].
- Mismatched pairs (docs/mismatch.md; :func:`mismatch_certificate`): for plant mode i flown with
  the gains K_j of mode j != i, the growth rate beta_ij = lambda_max(W^(1/2) (L_ij^T P + P L_ij)
  W^(1/2)) of V with L_ij = A_i + B_i K_j, for uncertain plants over every F (Petersen's lemma,
  as ``robust_lyapunov_all_F``: beta_ij = -robust_lyapunov_margin(L_ij, P, D_i, E_i, 0)), and
  tau_max = ln(MISMATCH_WINDOW_FACTOR) / max beta_ij. With a required window tau
  (``mismatch_window_s``): ``mismatch_window:<plant mode>|<gain mode>``, margin
  ln(MISMATCH_WINDOW_FACTOR) / tau - beta_ij [1/s] (V grows by at most e over the window).
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Mapping

import numpy as np
import numpy.typing as npt
from scipy.linalg import eigvalsh
from scipy.optimize import minimize_scalar

from fairsep_common.design import MISMATCH_WINDOW_FACTOR, Check, Mismatch, MismatchPair
from fairsep_common.plant import Mode, SwitchedPlant

__all__ = [
    "Check",
    "certify",
    "lyapunov_margin",
    "mismatch_certificate",
    "mismatch_growth_rate",
    "pole_margin",
    "robust_lyapunov_margin",
    "uncertainty_samples",
]

FloatArray = npt.NDArray[np.float64]

_SCALAR_GRID_POINTS = 41
_MAX_SIGN_PATTERNS = 256
_RANDOM_ISOMETRIES = 200
_SAMPLE_SEED = 20220132


def _symmetric(matrix: FloatArray) -> FloatArray:
    return 0.5 * (matrix + matrix.T)


def _sqrt_psd(matrix: FloatArray) -> FloatArray:
    values, vectors = np.linalg.eigh(_symmetric(matrix))
    return np.asarray((vectors * np.sqrt(np.clip(values, 0.0, None))) @ vectors.T)


def pole_margin(closed_loop: npt.ArrayLike, region: tuple[float, float] | None) -> float:
    """Distance of the closed-loop eigenvalues inside the region (positive = inside).

    Args:
        closed_loop: L = A + B K.
        region: (d, r) of the disk C(d, r) with centre -d - r and radius r, or None for the open
            left half-plane.

    Returns:
        r - max |lambda + d + r| with a region, else -max Re(lambda) [1/s].
    """
    eigenvalues = np.linalg.eigvals(np.asarray(closed_loop, dtype=np.float64))
    if region is None:
        return float(-np.max(eigenvalues.real))
    d, r = region
    return float(r - np.max(np.abs(eigenvalues + d + r)))


def lyapunov_margin(closed_loop: npt.ArrayLike, W: npt.ArrayLike, decay_d: float) -> float:
    """-lambda_max(W^(1/2) (L^T P + P L + 2 d P) W^(1/2)) with P = W^-1, in 1/s.

    Equivalently -lambda_max(L W' + W' L^T ... ) in the W-weighted coordinates: the decay rate of
    V = x^T W^-1 x still in hand beyond 2 d (paper eq. 16/20 with P = W^-1).
    """
    W = np.asarray(W, dtype=np.float64)
    root = _sqrt_psd(W)
    inverse_root = np.linalg.inv(root)
    scaled = inverse_root @ np.asarray(closed_loop, dtype=np.float64) @ root
    return float(-np.max(eigvalsh(_symmetric(scaled + scaled.T + 2.0 * decay_d * np.eye(len(W))))))


def _lyapunov_margin_p(closed_loop: FloatArray, P: FloatArray, decay_d: float) -> float:
    """Lyapunov margin computed from P itself (W = P^-1)."""
    return lyapunov_margin(closed_loop, np.asarray(np.linalg.inv(_symmetric(P))), decay_d)


def robust_lyapunov_margin(
    closed_loop: npt.ArrayLike,
    P: npt.ArrayLike,
    D: npt.ArrayLike,
    E: npt.ArrayLike,
    decay_d: float,
) -> float:
    """Lyapunov margin for every F with F^T F <= I, by Petersen's lemma (exact, scalar search).

    Y + G F H + H^T F^T G^T < 0 for all such F iff there is a > 0 with
    Y + a G G^T + a^-1 H^T H < 0. lambda_max of the latter is convex in a, so a bounded scalar
    search over log a finds the best a.

    Returns:
        max over a of -lambda_max(Y + a G G^T + a^-1 H^T H) [1/s].
    """
    W = np.asarray(np.linalg.inv(_symmetric(np.asarray(P, dtype=np.float64))), dtype=np.float64)
    root = _sqrt_psd(W)
    inverse_root = np.linalg.inv(root)
    scaled = inverse_root @ np.asarray(closed_loop, dtype=np.float64) @ root
    Y = _symmetric(scaled + scaled.T + 2.0 * decay_d * np.eye(len(W)))
    G = inverse_root @ np.asarray(D, dtype=np.float64)
    H = np.asarray(E, dtype=np.float64) @ root
    GG = G @ G.T
    HH = H.T @ H

    def worst(log_a: float) -> float:
        a = float(np.exp(log_a))
        return float(np.max(eigvalsh(_symmetric(Y + a * GG + HH / a))))

    grid = np.linspace(-25.0, 25.0, 101)
    values = [worst(float(x)) for x in grid]
    best = int(np.argmin(values))
    low, high = grid[max(best - 1, 0)], grid[min(best + 1, len(grid) - 1)]
    result = minimize_scalar(worst, bounds=(low, high), method="bounded", options={"xatol": 1e-10})
    return float(-min(float(result.fun), values[best]))


def mismatch_growth_rate(
    closed_loop: npt.ArrayLike,
    P: npt.ArrayLike,
    D: npt.ArrayLike | None = None,
    E: npt.ArrayLike | None = None,
) -> float:
    """beta: the smallest rate with L^T P + P L <= beta P (for every F^T F <= I with D, E) [1/s].

    V = x^T P x then grows at most like exp(beta t) along x' = L x (docs/mismatch.md). Nominal:
    lambda_max(W^(1/2) (L^T P + P L) W^(1/2)); uncertain: Petersen's lemma, as the certificate.
    """
    P = _symmetric(np.asarray(P, dtype=np.float64))
    if D is None or E is None:
        return -lyapunov_margin(closed_loop, np.asarray(np.linalg.inv(P)), 0.0)
    return -robust_lyapunov_margin(closed_loop, P, D, E, 0.0)


def mismatch_certificate(
    plant: SwitchedPlant,
    gains: Mapping[str, FloatArray],
    P: FloatArray,
    required_window_s: float | None = None,
) -> Mismatch:
    """beta_ij of every mismatched pair (plant mode i, gains of mode j != i; 1-based).

    Args:
        plant: the switched plant (uncertain modes over every F).
        gains: mode name -> K_j.
        P: common Lyapunov matrix.
        required_window_s: the window the design must certify [s], recorded, or None.
    """
    pairs = []
    for i, plant_mode in enumerate(plant.modes, start=1):
        for j, gain_mode in enumerate(plant.modes, start=1):
            if i == j:
                continue
            closed_loop = plant_mode.A + plant_mode.B @ np.asarray(
                gains[gain_mode.name], dtype=np.float64
            )
            rate = mismatch_growth_rate(closed_loop, P, plant_mode.D, plant_mode.E)
            pairs.append(MismatchPair(i, j, float(rate)))
    return Mismatch(tuple(pairs), MISMATCH_WINDOW_FACTOR, required_window_s)


def uncertainty_samples(p: int, q: int) -> list[FloatArray]:
    """The F set the sampled checks use (see the module docstring).

    Args:
        p: rows of F (columns of D).
        q: columns of F (rows of E).

    Returns:
        A list of p x q matrices with ||F||_2 <= 1.
    """
    if p == 1 and q == 1:
        return [np.array([[value]]) for value in np.linspace(-1.0, 1.0, _SCALAR_GRID_POINTS)]
    samples: list[FloatArray] = [np.zeros((p, q))]
    k = min(p, q)
    for count, signs in enumerate(itertools.product((-1.0, 1.0), repeat=k)):
        if count >= _MAX_SIGN_PATTERNS:
            break
        F = np.zeros((p, q))
        F[np.arange(k), np.arange(k)] = signs
        samples.append(F)
    rng = np.random.default_rng(_SAMPLE_SEED)
    size = max(p, q)
    for _ in range(_RANDOM_ISOMETRIES):
        Q, R = np.linalg.qr(rng.standard_normal((size, size)))
        Q = Q * np.sign(np.diag(R))
        samples.append(Q[:p, :q])
    return samples


def _vertices(p: int, q: int) -> list[FloatArray]:
    if p == 1 and q == 1:
        return [np.array([[-1.0]]), np.array([[1.0]])]
    return uncertainty_samples(p, q)


def certify(  # noqa: PLR0917 - the certificate's inputs, in the order of the docstring
    plant: SwitchedPlant,
    gains: Mapping[str, FloatArray],
    P: FloatArray,
    W: FloatArray,
    region: tuple[float, float] | None,
    decay_d: float,
    u_max: float | None = None,
    x0_set: Iterable[npt.ArrayLike] | None = None,
    mismatch_window_s: float | None = None,
) -> tuple[Check, ...]:
    """Run every independent check of a design (module docstring lists them).

    Args:
        plant: the switched plant (uncertain modes are checked over F too).
        gains: mode name -> K_j (m x n), u = K_j x.
        P: common Lyapunov matrix (n x n).
        W: P^-1 as returned by the synthesis (n x n).
        region: (d, r) of the pole disk C(d, r), or None.
        decay_d: the certified decay parameter d (V decays like exp(-2 d t)); 0 for plain
            stability.
        u_max: elevator limit guaranteed on the ellipsoid {x^T P x <= 1} [rad], or None.
        x0_set: initial states that the ellipsoid must contain (with u_max).
        mismatch_window_s: mismatch window every mismatched pair must certify [s], or None.

    Returns:
        The checks, in a fixed order.
    """
    checks: list[Check] = []

    def add(name: str, margin: float) -> None:
        margin = float(margin) if np.isfinite(margin) else float("-inf")
        checks.append(Check(name, margin > 0.0, margin))

    P_sym = _symmetric(np.asarray(P, dtype=np.float64))
    W_sym = _symmetric(np.asarray(W, dtype=np.float64))
    eigenvalues_p = eigvalsh(P_sym)
    add("P_positive_definite", float(eigenvalues_p[0] / max(abs(eigenvalues_p[-1]), 1e-300)))
    if eigenvalues_p[0] <= 0.0:
        return tuple(checks)
    identity = np.eye(len(P_sym))
    add("P_inverse_of_W", 1e-6 - float(np.linalg.norm(P_sym @ W_sym - identity, 2)))
    for mode in plant.modes:
        closed_loop = mode.A + mode.B @ np.asarray(gains[mode.name], dtype=np.float64)
        add(f"poles_in_region:{mode.name}", pole_margin(closed_loop, region))
        add(f"lyapunov_decrease:{mode.name}", _lyapunov_margin_p(closed_loop, P_sym, decay_d))
    if plant.is_uncertain:
        for mode in plant.modes:
            checks.extend(_robust_checks(mode, gains[mode.name], P_sym, region, decay_d))
    if u_max is not None:
        points = [np.asarray(x0, dtype=np.float64).ravel() for x0 in (x0_set or [])]
        if points:
            add("x0_in_ellipsoid", 1.0 - max(float(x0 @ P_sym @ x0) for x0 in points))
        W_from_p = np.linalg.inv(P_sym)
        for mode in plant.modes:
            K = np.asarray(gains[mode.name], dtype=np.float64)
            peak = float(np.sqrt(max(float(np.max(eigvalsh(_symmetric(K @ W_from_p @ K.T)))), 0.0)))
            add(f"u_max_on_ellipsoid:{mode.name}", u_max - peak)
    if mismatch_window_s is not None:
        allowed = float(np.log(MISMATCH_WINDOW_FACTOR)) / mismatch_window_s
        for pair in mismatch_certificate(plant, gains, P_sym).pairs:
            add(f"mismatch_window:{pair.plant_mode}|{pair.gain_mode}", allowed - pair.growth_rate)
    return tuple(checks)


def _robust_checks(
    mode: Mode,
    K: FloatArray,
    P: FloatArray,
    region: tuple[float, float] | None,
    decay_d: float,
) -> list[Check]:
    assert mode.D is not None and mode.E is not None
    D, E = mode.D, mode.E
    nominal = mode.A + mode.B @ np.asarray(K, dtype=np.float64)
    p, q = D.shape[1], E.shape[0]
    pole = min(pole_margin(nominal + D @ F @ E, region) for F in uncertainty_samples(p, q))
    vertex = min(_lyapunov_margin_p(nominal + D @ F @ E, P, decay_d) for F in _vertices(p, q))
    exact = robust_lyapunov_margin(nominal, P, D, E, decay_d)
    return [
        Check(f"robust_poles_in_region:{mode.name}", pole > 0.0, float(pole)),
        Check(f"robust_lyapunov_vertices:{mode.name}", vertex > 0.0, float(vertex)),
        Check(f"robust_lyapunov_all_F:{mode.name}", exact > 0.0, float(exact)),
    ]
