"""Envelope-robust switched synthesis: one common W over every vertex of both configurations.

A formulation beside the paper's theorems (docs/synthesis.md, "Envelope-robust design"). The
plant is the set of linearisations of an envelope file (:mod:`fairsep_control.core.envelope`),
optionally augmented with int alpha dt. Decision variables: W = P^-1 > 0 (common to every vertex
of every configuration) and Z_j = K_j W (one per configuration). With M = A_v W + B_v Z_j for
every vertex v of configuration j, and eps = :data:`fairsep_control.core.lmis.MARGIN`:

- decay rate a (Chilali and Gahinet 1996, the half-plane Re s < -a):
  M + M^T + 2 a W <= -eps W;
- damping sector of half-angle theta (Chilali and Gahinet 1996, the conic sector):
  [[sin t (M + M^T), cos t (M - M^T)], [cos t (M^T - M), sin t (M + M^T)]] <= -eps diag(W, W);
- mismatched pairs (vertex v of configuration i flown with Z_j, j != i): with
  M_ij = A_v W + B_v Z_j, M_ij + M_ij^T - beta W <= -eps W, beta = ln(e) / tau = 1 / tau;
- the elevator limit on the invariant ellipsoid {x^T W^-1 x <= 1} (lmis.ellipsoid_lmis):
  W >= W_FLOOR s I, [[1, x0^T], [x0, W]] >= 0 for every x0, [[u_max^2, Z_j], [Z_j^T, W]] >= 0;
- objective min-gain: minimise sum kappa_j with [[kappa_j, Z_j], [Z_j^T, W]] >= 0.

Every constraint is affine in (W, Z_j), so the common W certifies the intersection region (the
LMI region of Chilali and Gahinet is the intersection of the half-plane and the sector) and the
decay of V = x^T W^-1 x for arbitrary switching among all the vertices of a configuration. The
result is certified by :func:`fairsep_control.core.envelope_certificate.certify_envelope`, which
re-checks the vertices and the interior points with numpy and computes the loop margins.

The design records what the law and its re-check need beyond K_j and P: the integrator (its
state, the envelope's control period as T and the law's anti-windup/reset rule), the LMI region
and the envelope (name and sha256 of the vertex file), all covered by its id.
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass
from typing import Any

import cvxpy as cp
import numpy as np
import numpy.typing as npt

from fairsep_common.design import (
    MISMATCH_WINDOW_FACTOR,
    Design,
    EnvelopeReference,
    Integrator,
    LmiRegion,
    SolverInfo,
    design_id,
)
from fairsep_control.core.envelope import INTEGRAL_STATE, Envelope, augment, load_envelope
from fairsep_control.core.envelope_certificate import (
    EnvelopeCertificate,
    Region,
    certify_envelope,
)
from fairsep_control.core.errors import SynthesisError
from fairsep_control.core.lmis import MARGIN, ellipsoid_lmis, min_gain_lmis, symmetric
from fairsep_control.core.requests import EnvelopeDesignRequest

__all__ = ["ENVELOPE_THEOREM", "EnvelopeDesign", "synthesize_envelope"]

FloatArray = npt.NDArray[np.float64]

# cvxpy's star-exported atoms (bmat) are invisible to mypy; call them untyped.
_cp: Any = cp

#: The ``theorem`` field of an envelope-robust design.
ENVELOPE_THEOREM = "envelope-robust"


@dataclass(frozen=True)
class EnvelopeDesign:
    """A synthesised envelope-robust design and its independent certificate.

    Attributes:
        design: the design (gains, P, W, checks, mismatch certificate, id).
        certificate: the envelope certificate (checks, per-vertex margins, figures).
        request: what was asked for.
        envelope: the vertex file used.
    """

    design: Design
    certificate: EnvelopeCertificate | None
    request: EnvelopeDesignRequest
    envelope: Envelope


def _formulation(request: EnvelopeDesignRequest, envelope: Envelope) -> str:
    counts = ", ".join(f"{len(mode.vertex_a)} vertices of {mode.name}" for mode in envelope.modes)
    text = (
        f"envelope-robust (docs/synthesis.md): common W over {counts} (envelope {envelope.name});"
        f" LMI region Re < -{request.decay:g} and damping sector {request.sector_half_angle_deg:g}"
        " deg (Chilali-Gahinet 1996)"
    )
    if request.integral_action:
        text += "; integral action on alpha (state alpha_integral)"
    if request.mismatch_window_s is not None:
        text += (
            f"; mismatched pairs beta <= 1/tau = {1.0 / request.mismatch_window_s:.6g} 1/s "
            f"(tau = {request.mismatch_window_s:g} s)"
        )
    text += f"; margin eps={MARGIN}*W; objective {request.objective}"
    if request.u_max is not None:
        text += f"; |u| <= u_max on the invariant ellipsoid containing {len(request.x0_set)} x0"
    return text


def _x0_points(request: EnvelopeDesignRequest, n_full: int) -> list[FloatArray]:
    points = []
    for x0 in request.x0_set:
        point = np.zeros(n_full)
        if not len(x0) <= n_full:
            raise SynthesisError(f"x0 {list(x0)} has more than {n_full} entries")
        point[: len(x0)] = x0
        points.append(point)
    return points


def _vertex_lmis(
    A: FloatArray,
    B: FloatArray,
    W: FloatArray,
    Z_own: FloatArray,
    Z_other: list[FloatArray],
    *,
    decay: float,
    theta_rad: float,
    beta: float | None,
) -> list[FloatArray]:
    """The vertex LMIs of the module docstring for numeric (W, Z), batched over vertices.

    A: v x n x n, B: v x n x m, W: n x n, Z_own (the vertex's configuration) and each of
    Z_other (the other configurations, for the mismatched pairs): m x n. Returns the decay
    (v x n x n), sector (v x 2n x 2n) and mismatch (v x n x n each) matrices, each <= 0.
    """
    eps = MARGIN
    s, c = math.sin(theta_rad), math.cos(theta_rad)
    M = A @ W + B @ Z_own
    Mt = np.swapaxes(M, 1, 2)
    out = [M + Mt + (2.0 * decay + eps) * W]
    upper = np.concatenate([s * (M + Mt) + eps * W, c * (M - Mt)], axis=2)
    lower = np.concatenate([c * (Mt - M), s * (M + Mt) + eps * W], axis=2)
    out.append(np.concatenate([upper, lower], axis=1))
    if beta is not None:
        for Z_k in Z_other:
            M_mis = A @ W + B @ Z_k
            out.append(M_mis + np.swapaxes(M_mis, 1, 2) + (eps - beta) * W)
    return out


def _vertex_lmi_coefficients(
    A: FloatArray,
    B: FloatArray,
    mode: int,
    n_modes: int,
    *,
    decay: float,
    theta_rad: float,
    beta: float | None,
) -> list[FloatArray]:
    """Per LMI kind, the v x (k k) x (n n + n_modes m n) coefficients of y (W, Z_1, ...).

    The LMIs are linear and homogeneous in (W, Z), so column i is the map at the i-th unit
    vector of y (W's entries row-major, then each Z_j's), flattened row-major.
    """
    n, m = A.shape[1], B.shape[2]
    n_y = n * n + n_modes * m * n
    columns: list[list[FloatArray]] = []
    for i in range(n_y):
        unit = np.zeros(n_y)
        unit[i] = 1.0
        W = unit[: n * n].reshape(n, n)
        Zs = [
            unit[n * n + j * m * n : n * n + (j + 1) * m * n].reshape(m, n) for j in range(n_modes)
        ]
        others = [Zs[k] for k in range(n_modes) if k != mode]
        columns.append(
            _vertex_lmis(A, B, W, Zs[mode], others, decay=decay, theta_rad=theta_rad, beta=beta)
        )
    kinds = len(columns[0])
    return [
        np.stack([columns[i][kind].reshape(len(A), -1) for i in range(n_y)], axis=2)
        for kind in range(kinds)
    ]


def synthesize_envelope(request: EnvelopeDesignRequest) -> EnvelopeDesign:
    """Solve the envelope-robust LMIs (module docstring), certify, return the design.

    Raises:
        SynthesisError: the envelope cannot be read or the request is impossible.
    """
    envelope = load_envelope(request.envelope)
    region = Region(request.decay, request.sector_half_angle_deg)
    stacks = []
    for mode in envelope.modes:
        A, B = mode.vertex_a, mode.vertex_b
        if request.integral_action:
            A, B = augment(A, B)
        stacks.append((A, B))
    n_full = stacks[0][0].shape[-1]
    m = stacks[0][1].shape[-1]
    state_order = envelope.state_order + ((INTEGRAL_STATE,) if request.integral_action else ())
    W = cp.Variable((n_full, n_full), symmetric=True, name="W")
    Z = [cp.Variable((m, n_full), name=f"Z{j}") for j in range(len(envelope.modes))]
    beta = (
        None
        if request.mismatch_window_s is None
        else math.log(MISMATCH_WINDOW_FACTOR) / request.mismatch_window_s
    )
    # The vertex LMIs are linear in y = (W, Z_1, Z_2, ...) entry by entry, y a variable tied to
    # W and Z_j by equalities: each LMI is one coefficient matrix times y (exact: the map
    # evaluated on the unit basis), a few nodes for cvxpy to compile instead of a product tree.
    n_y = n_full * n_full + len(Z) * m * n_full
    y = cp.Variable(n_y, name="y")
    constraints: list[Any] = [_cp.reshape(y[: n_full * n_full], (n_full, n_full), order="C") == W]
    for j, z in enumerate(Z):
        start = n_full * n_full + j * m * n_full
        constraints.append(_cp.reshape(y[start : start + m * n_full], (m, n_full), order="C") == z)
    for j, (A_set, B_set) in enumerate(stacks):
        for coefficients in _vertex_lmi_coefficients(
            A_set,
            B_set,
            j,
            len(stacks),
            decay=request.decay,
            theta_rad=region.theta_rad,
            beta=beta,
        ):
            size = math.isqrt(coefficients.shape[1])
            for row in coefficients:
                constraints.append(symmetric(_cp.reshape(row @ y, (size, size), order="C")) << 0)
    x0 = _x0_points(request, n_full)
    if request.u_max is not None:
        scale = max(float(point @ point) for point in x0)
        x0_scaled = [point / math.sqrt(scale) for point in x0]
        constraints += ellipsoid_lmis(W, Z, x0_scaled, request.u_max**2 / scale)
    else:
        scale = 1.0
        constraints.append(symmetric(W - np.eye(n_full)) >> 0)
    kappa = cp.Variable(len(Z), name="kappa")
    constraints += min_gain_lmis(W, Z, kappa)
    problem = cp.Problem(cp.Minimize(_cp.sum(kappa)), constraints)
    start = time.perf_counter()
    try:
        _cp.Problem.solve(problem, solver=cp.CLARABEL)
        status = str(problem.status)
    except cp.error.SolverError:
        status = "solver_error"
    wall = time.perf_counter() - start
    stats = problem.solver_stats
    solve_time = float(stats.solve_time) if stats is not None and stats.solve_time else wall
    solver = SolverInfo("CLARABEL", status, solve_time)
    base = Design(
        status="infeasible",
        mode_names=envelope.mode_names,
        gains={},
        P=None,
        W=None,
        region=None,
        decay_rate=2.0 * request.decay,
        u_max=request.u_max,
        theorem=ENVELOPE_THEOREM,
        formulation=_formulation(request, envelope),
        plant=f"envelope:{envelope.name}",
        state_order=state_order,
        solver=solver,
        checks=(),
        id="",
        integrator=(
            Integrator(INTEGRAL_STATE, envelope.control_period_s)
            if request.integral_action
            else None
        ),
        lmi_region=LmiRegion(request.decay, request.sector_half_angle_deg),
        envelope=EnvelopeReference(request.envelope, envelope.sha256),
    )
    if status not in ("optimal", "optimal_inaccurate") or W.value is None:
        message = f"envelope-robust LMIs are {status} for envelope {envelope.name}"
        status_name = "infeasible" if status.startswith("infeasible") else "uncertified"
        design = dataclasses.replace(base, status=status_name, message=message)
        return EnvelopeDesign(design, None, request, envelope)
    W_value = scale * np.asarray(W.value, dtype=np.float64)
    W_value = 0.5 * (W_value + W_value.T)
    P = np.linalg.inv(W_value)
    P = 0.5 * (P + P.T)
    gains = {
        mode.name: np.asarray(
            np.linalg.solve(W_value, (scale * np.asarray(z.value)).T).T, dtype=np.float64
        )
        for mode, z in zip(envelope.modes, Z, strict=True)
    }
    certificate = certify_envelope(
        envelope,
        gains,
        P,
        W_value,
        region,
        request.mismatch_window_s,
        request.u_max,
        x0 or None,
    )
    failed = [check for check in certificate.checks if not check.passed]
    if failed:
        worst = min(failed, key=lambda check: check.margin)
        status_name = "uncertified"
        message = (
            f"{len(failed)} independent check(s) failed; worst {worst.name} by {-worst.margin:.3g}"
        )
    else:
        status_name = "certified"
        message = f"certified: {len(certificate.checks)} independent checks passed"
    design = dataclasses.replace(
        base,
        status=status_name,
        gains=gains,
        P=P,
        W=W_value,
        checks=certificate.checks,
        message=message,
        mismatch=certificate.mismatch,
    )
    design = dataclasses.replace(design, id=design_id(design))
    return EnvelopeDesign(design, certificate, request, envelope)
