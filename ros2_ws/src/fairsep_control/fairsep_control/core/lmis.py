"""The LMI constraints of the synthesis, one builder per theorem (paper 2.3-2.4, docs/theorem4.md).

Decision variables: a common W = P^-1 > 0 and free Z_j = K_j W (m x n; the paper calls Z_j
"symmetric positive definite", but it is K_j W, a free matrix). K_j = Z_j W^-1. Notation:
M_j = A_j W + W A_j^T + B_j Z_j + Z_j^T B_j^T, Q_j = A_j W + B_j Z_j = L_j W, q = d + r.

Formulations (``theorem``):

- ``1`` Theorem 1 (eq. 16): M_j + 2 beta W < 0 (beta = 0 unless the decay rate is maximised).
- ``2`` Theorem 2, eq. 17 as printed: [[M_j + 2 d W, Q_j + d W], [*, -r W]] < 0. By a Schur
  complement this is exactly the disk LMI (A_cl + q I) W (A_cl + q I)^T < r^2 W: poles in
  C(d, r) and V = x^T W^-1 x decays like exp(-2 d t) under arbitrary switching.
- ``3`` Theorem 3 (eqs. 22-26, Lemma 1), common scalar a as printed:
  [[M_j + a D_j D_j^T + 2 beta W, W E_j^T], [E_j W, -a I]] < 0.
- ``4`` Theorem 4, eq. 27 exactly as printed (common scalar a). Its proof is wrong (eq. 30); it
  is implemented so that its feasibility can be reported, and its designs are certified or
  refused like any other (docs/theorem4.md).
- ``4-corrected`` the robust pole-region LMI derived in docs/theorem4.md: per mode, the dilated
  (slack-variable) disk LMI with its own X_j > 0 and Petersen multiplier a_j,
  [[-r X_j + a_j D_j D_j^T, Q_j + q W, 0], [*, -r (2 W - X_j), W E_j^T], [0, E_j W, -a_j I]] < 0,
  which puts the poles of A_j + D_j F E_j + B_j K_j in C(d, r) for every F^T F <= I, plus the
  robust decay LMI with the common W and multiplier b_j,
  [[M_j + 2 d W + b_j D_j D_j^T, W E_j^T], [E_j W, -b_j I]] < 0, which makes V = x^T W^-1 x decay
  like exp(-2 d t) under arbitrary switching and arbitrary time-varying F(t).

Mismatch window (docs/mismatch.md; ``--mismatch-window``): for every ordered pair i != j (plant
mode i flown with the gains of mode j), M_ij - beta_mis W < 0 with M_ij = A_i W + W A_i^T +
B_i Z_j + Z_j^T B_i^T, i.e. V grows at most like exp(beta_mis t) while the modes disagree; for
uncertain plants the robust form with multiplier c_ij (Petersen's lemma, as the robust decay LMI):
[[M_ij - beta_mis W + c_ij D_i D_i^T, W E_i^T], [E_i W, -c_ij I]] < 0.

Strictness and normalisation. The LMIs are strict and homogeneous in (W, Z_j, X_j, a, b). Each is
imposed as LMI <= -eps * blockdiag(W or X_j, ..., a I) with eps = :data:`MARGIN` = 1e-3 1/s: the
margin is relative, so it is scale-free and means "eps/2 of extra decay of V". Without an
elevator limit the scale is fixed by W >= I (lossless: K = Z W^-1 is scale-free). With u_max the
problem is no longer homogeneous; W is then bounded by W >= :data:`W_FLOOR` * s I with
s = max_i ||x0_i||^2 (the ellipsoid contains a ball of radius 0.1 max ||x0||), and the two
constraints are tightened by :data:`ELLIPSOID_TIGHTENING` (0.1 %).

Elevator limit (beyond the paper, docs/synthesis.md): x0^T W^-1 x0 <= 1 as
[[1, x0^T], [x0, W]] >= 0 for every x0 of the set, and max over {x^T W^-1 x <= 1} of ||K_j x||
<= u_max as [[u_max^2 I, Z_j], [Z_j^T, W]] >= 0. With the (robust) decay LMI the ellipsoid is
invariant under arbitrary switching, so |u(t)| <= u_max for all t from any x0 of the set.

Objectives: ``feasibility``; ``min-gain`` minimises sum_j kappa_j with
[[kappa_j I, Z_j], [Z_j^T, W]] >= 0, i.e. K_j W K_j^T <= kappa_j (with W >= I this bounds
||K_j||^2; with u_max it bounds the largest |u|^2 on the invariant ellipsoid); ``max-decay``
bisects the largest beta with a (robust) decay LMI M_j + 2 beta W < 0, which needs a bound on the
control (u_max, or ``max_gain_norm``: ||K_j|| <= max_gain_norm via [[g^2 I, Z_j], [Z_j^T, W]] >= 0
with W >= I), otherwise the decay rate is unbounded by high gain.

The builders take cvxpy expressions (W, Z_j, Q_j, M_j) and parameters (D_j D_j^T, E_j, d, r,
beta, x0, u_max^2, gain bound^2) and return constraints; the problem that holds them is
:mod:`fairsep_control.core.problem`. Every use of a parameter is DPP (parameter * variable).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import cvxpy as cp
import numpy as np
import numpy.typing as npt

__all__ = [
    "ELLIPSOID_TIGHTENING",
    "FORMULATIONS",
    "MARGIN",
    "OBJECTIVES",
    "REGION_THEOREMS",
    "ROBUST_THEOREMS",
    "THEOREMS",
    "W_FLOOR",
    "corrected_theorem4_lmis",
    "decay_lmi",
    "ellipsoid_lmis",
    "gain_bound_lmis",
    "min_gain_lmis",
    "mismatch_lmis",
    "mode_lmis",
    "negative_semidefinite",
    "normalisation_lmi",
    "positive_semidefinite",
    "robust_decay_lmi",
    "svec_basis",
    "symmetric",
    "theorem2_lmi",
    "theorem3_lmi",
    "theorem4_lmi",
]

FloatArray = npt.NDArray[np.float64]

# cvxpy's star-exported atoms (bmat, reshape, sum) are invisible to mypy; call them untyped.
_cp: Any = cp

THEOREMS: tuple[str, ...] = ("1", "2", "3", "4", "4-corrected")
REGION_THEOREMS = frozenset({"2", "4", "4-corrected"})
ROBUST_THEOREMS = frozenset({"3", "4", "4-corrected"})
OBJECTIVES: tuple[str, ...] = ("feasibility", "min-gain", "max-decay")

#: Relative strictness margin eps [1/s]: every LMI <= -eps * blockdiag(W, ..., a I).
MARGIN = 1e-3
#: Tightening of the x0-containment and u_max LMIs (fraction).
ELLIPSOID_TIGHTENING = 1e-3
#: With u_max: W >= W_FLOOR * max_i ||x0_i||^2 * I.
W_FLOOR = 1e-2

FORMULATIONS: dict[str, str] = {
    "1": "Theorem 1 (eq. 16): common W, free Z_j",
    "2": "Theorem 2 (eq. 17 as printed, disk C(d, r)): common W, free Z_j",
    "3": "Theorem 3 (eqs. 22-26, Lemma 1, common scalar a): common W, free Z_j",
    "4": "Theorem 4 (eq. 27 exactly as printed, common scalar a): common W, free Z_j",
    "4-corrected": (
        "corrected Theorem 4 (docs/theorem4.md): dilated robust disk LMI with per-mode X_j and "
        "Petersen multipliers a_j, robust decay LMI with common W and multipliers b_j"
    ),
}


def svec_basis(n: int) -> FloatArray:
    """S with vec_C(W) = S @ w for the n(n+1)/2 upper-triangle entries w of a symmetric W."""
    pairs = [(i, j) for i in range(n) for j in range(i, n)]
    basis = np.zeros((n * n, len(pairs)))
    for k, (i, j) in enumerate(pairs):
        basis[i * n + j, k] = 1.0
        basis[j * n + i, k] = 1.0
    return basis


def symmetric(matrix: Any) -> Any:
    """(X + X^T) / 2: the symmetric part cvxpy needs for a semidefinite constraint."""
    return 0.5 * (matrix + matrix.T)


def negative_semidefinite(matrix: Any) -> cp.Constraint:
    """symmetric(matrix) << 0 (strictness comes from the margin terms in the matrix)."""
    constraint: cp.Constraint = symmetric(matrix) << 0
    return constraint


def positive_semidefinite(matrix: Any) -> cp.Constraint:
    """symmetric(matrix) >> 0."""
    constraint: cp.Constraint = symmetric(matrix) >> 0
    return constraint


def decay_lmi(M: Any, W: Any, *, beta: Any) -> cp.Constraint:
    """Theorem 1 (eq. 16) with decay beta: M_j + 2 beta W + eps W <= 0."""
    eps = MARGIN
    return negative_semidefinite(M + 2 * beta * W + eps * W)


def theorem2_lmi(M: Any, Q: Any, W: Any, *, d: Any, r: Any) -> cp.Constraint:
    """Theorem 2 (eq. 17 as printed): [[M_j + 2 d W, Q_j + d W], [*, -r W]] < 0."""
    eps = MARGIN
    block = _cp.bmat([[M + 2 * d * W + eps * W, Q + d * W], [(Q + d * W).T, -r * W + eps * W]])
    return negative_semidefinite(block)


def theorem3_lmi(M: Any, W: Any, DD: Any, E: Any, *, shared_a: Any, beta: Any) -> cp.Constraint:
    """Theorem 3 (eqs. 22-26): [[M_j + a D_j D_j^T + 2 beta W, W E_j^T], [E_j W, -a I]] < 0."""
    eps = MARGIN
    identity_q = np.eye(E.shape[0])
    a = shared_a[0]
    block = _cp.bmat(
        [
            [M + a * DD + 2 * beta * W + eps * W, W @ E.T],
            [E @ W, -(1 - eps) * a * identity_q],
        ]
    )
    return negative_semidefinite(block)


def theorem4_lmi(
    M: Any, Q: Any, W: Any, DD: Any, E: Any, *, shared_a: Any, d: Any, r: Any
) -> cp.Constraint:
    """Theorem 4, eq. 27 exactly as printed (common scalar a; docs/theorem4.md)."""
    eps = MARGIN
    n, q_size = W.shape[0], E.shape[0]
    identity_q = np.eye(q_size)
    zeros_nq = np.zeros((n, q_size))
    a = shared_a[0]
    zeros_qn = np.zeros((q_size, n))
    zeros_qq = np.zeros((q_size, q_size))
    block = _cp.bmat(
        [
            [M + a * DD + 2 * d * W + eps * W, W @ E.T, Q + d * W, zeros_nq],
            [E @ W, -(1 - eps) * a * identity_q, zeros_qn, zeros_qq],
            [(Q + d * W).T, zeros_nq, -r * W + eps * W, W @ E.T],
            [zeros_qn, zeros_qq, E @ W, -(1 - eps) * a * identity_q],
        ]
    )
    return negative_semidefinite(block)


def robust_decay_lmi(M: Any, W: Any, DD: Any, E: Any, *, b: Any, beta: Any) -> cp.Constraint:
    """Robust decay with multiplier b_j: [[M_j + 2 beta W + b_j D_j D_j^T, W E_j^T], [*, -b_j I]].

    ``b`` is the one-entry variable b_j (its constraint b_j >= 0 is the caller's).
    """
    eps = MARGIN
    identity_q = np.eye(E.shape[0])
    decay = _cp.bmat(
        [
            [M + 2 * beta * W + b[0] * DD + eps * W, W @ E.T],
            [E @ W, -(1 - eps) * b[0] * identity_q],
        ]
    )
    return negative_semidefinite(decay)


def mismatch_lmis(  # noqa: PLR0917 - the pair's indices and matrices, as mode_lmis
    i: int, j: int, M: Any, W: Any, DD: Any, E: Any, *, growth: Any
) -> list[cp.Constraint]:
    """Mismatched pair (plant i, gains j): M_ij - growth W + eps W <= 0, robust with D_i, E_i.

    ``M`` is M_ij = A_i W + W A_i^T + B_i Z_j + Z_j^T B_i^T; ``DD``/``E`` are D_i D_i^T and E_i
    (None for a certain plant); ``growth`` the bound beta_mis [1/s] (a parameter).
    """
    eps = MARGIN
    if DD is None:
        return [negative_semidefinite(M - growth * W + eps * W)]
    identity_q = np.eye(E.shape[0])
    c_ij = cp.Variable(1, name=f"c{i}_{j}")
    block = _cp.bmat(
        [
            [M - growth * W + c_ij[0] * DD + eps * W, W @ E.T],
            [E @ W, -(1 - eps) * c_ij[0] * identity_q],
        ]
    )
    return [c_ij >= 0, negative_semidefinite(block)]


def corrected_theorem4_lmis(  # noqa: PLR0917 - the LMI's matrices in docs/theorem4.md's order
    j: int, M: Any, Q: Any, W: Any, DD: Any, E: Any, *, d: Any, r: Any, beta: Any
) -> list[cp.Constraint]:
    """Corrected Theorem 4 for mode j: dilated robust disk LMI (X_j, a_j) + robust decay (b_j)."""
    eps = MARGIN
    n, q_size = W.shape[0], E.shape[0]
    identity_q = np.eye(q_size)
    zeros_nq = np.zeros((n, q_size))
    x_var = cp.Variable(n * (n + 1) // 2, name=f"x{j}")
    X = _cp.reshape(svec_basis(n) @ x_var, (n, n), order="C")
    a_j = cp.Variable(1, name=f"a{j}")
    b_j = cp.Variable(1, name=f"b{j}")
    constraints: list[cp.Constraint] = [a_j >= 0, b_j >= 0, symmetric(X - eps * W) >> 0]
    shifted = Q + (d + r) * W
    disk = _cp.bmat(
        [
            [-r * X + a_j[0] * DD + eps * X, shifted, zeros_nq],
            [shifted.T, -r * (2 * W - X) + eps * W, W @ E.T],
            [zeros_nq.T, E @ W, -(1 - eps) * a_j[0] * identity_q],
        ]
    )
    constraints += [symmetric(disk) << 0, robust_decay_lmi(M, W, DD, E, b=b_j, beta=beta)]
    return constraints


def mode_lmis(  # noqa: PLR0917 - one mode's matrices, as the problem holds them
    theorem: str,
    objective: str,
    j: int,
    M: Any,
    Q: Any,
    W: Any,
    DD: Any,
    E: Any,
    *,
    shared_a: Any,
    d: Any,
    r: Any,
    beta: Any,
) -> list[cp.Constraint]:
    """The constraints of mode j for a theorem (and the decay LMI max-decay adds to 2 and 4).

    Args:
        theorem: one of :data:`THEOREMS`.
        objective: one of :data:`OBJECTIVES`.
        j: mode index (0-based; names the per-mode variables).
        M: M_j; Q: Q_j; W: the common W.
        DD: D_j D_j^T and E: E_j (robust theorems; None otherwise).
        shared_a: the common multiplier a of theorems 3 and 4 (None otherwise).
        d: disk parameter d; r: disk radius r; beta: decay parameter.
    """
    constraints: list[cp.Constraint] = []
    if theorem == "1":
        constraints.append(decay_lmi(M, W, beta=beta))
    elif theorem == "2":
        constraints.append(theorem2_lmi(M, Q, W, d=d, r=r))
    elif theorem == "3":
        constraints.append(theorem3_lmi(M, W, DD, E, shared_a=shared_a, beta=beta))
    elif theorem == "4":
        constraints.append(theorem4_lmi(M, Q, W, DD, E, shared_a=shared_a, d=d, r=r))
    else:  # 4-corrected
        constraints += corrected_theorem4_lmis(j, M, Q, W, DD, E, d=d, r=r, beta=beta)
    if objective == "max-decay" and theorem in {"2", "4"}:
        if theorem == "2":
            constraints.append(decay_lmi(M, W, beta=beta))
        else:
            b_j = cp.Variable(1, name=f"b{j}")
            constraints += [b_j >= 0, robust_decay_lmi(M, W, DD, E, b=b_j, beta=beta)]
    return constraints


def ellipsoid_lmis(W: Any, Z: Sequence[Any], x0: Sequence[Any], u_max_sq: Any) -> list[Any]:
    """Elevator limit: W >= W_FLOOR I, x0^T W^-1 x0 <= 1 per x0, ||K_j x|| <= u_max on the set.

    ``x0`` are the (scaled) initial-state parameters, ``u_max_sq`` the (scaled) u_max^2.
    """
    n = W.shape[0]
    m = Z[0].shape[0]
    identity_n = np.eye(n)
    identity_m = np.eye(m)
    constraints: list[Any] = [symmetric(W - W_FLOOR * identity_n) >> 0]
    for point in x0:
        column = _cp.reshape(point, (n, 1), order="C")
        constraints.append(
            symmetric(_cp.bmat([[np.array([[1.0 - ELLIPSOID_TIGHTENING]]), column.T], [column, W]]))
            >> 0
        )
    for Z_j in Z:
        constraints.append(
            symmetric(
                _cp.bmat(
                    [
                        [(1.0 - ELLIPSOID_TIGHTENING) * u_max_sq * identity_m, Z_j],
                        [Z_j.T, W],
                    ]
                )
            )
            >> 0
        )
    return constraints


def normalisation_lmi(W: Any) -> cp.Constraint:
    """W >= I: fixes the scale of the homogeneous problem (no elevator limit)."""
    return positive_semidefinite(W - np.eye(W.shape[0]))


def gain_bound_lmis(W: Any, Z: Sequence[Any], gain_bound_sq: Any) -> list[cp.Constraint]:
    """||K_j|| <= g with W >= I: [[g^2 I, Z_j], [Z_j^T, W]] >= 0 for every mode."""
    identity_m = np.eye(Z[0].shape[0])
    return [symmetric(_cp.bmat([[gain_bound_sq * identity_m, Z_j], [Z_j.T, W]])) >> 0 for Z_j in Z]


def min_gain_lmis(W: Any, Z: Sequence[Any], kappa: Any) -> list[cp.Constraint]:
    """min-gain: K_j W K_j^T <= kappa_j as [[kappa_j I, Z_j], [Z_j^T, W]] >= 0 for every mode."""
    identity_m = np.eye(Z[0].shape[0])
    return [
        symmetric(_cp.bmat([[kappa[j] * identity_m, Z_j], [Z_j.T, W]])) >> 0
        for j, Z_j in enumerate(Z)
    ]
