"""LMI synthesis of switched state feedback u = K_j x with a common Lyapunov matrix (paper 2.3-2.4).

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

Speed: each problem is built once with cvxpy Parameters (A_j, B_j, D_j D_j^T, E_j, d, r, beta,
x0, u_max^2, gain bound; all uses are DPP: parameter * variable) and, for Clarabel, compiled once
into an affine parameter -> solver-data map (:mod:`fairsep_control.core.compiled`). Sweeps over
(d, r), bisections and re-synthesis for other plants of the same shape reuse it.
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import cvxpy as cp
import numpy as np
import numpy.typing as npt
import yaml

from fairsep_common.design import Design, Disk, SolverInfo, design_id
from fairsep_common.plant import SwitchedPlant, load_plant
from fairsep_control.core.certificates import certify
from fairsep_control.core.compiled import CompiledClarabel
from fairsep_control.core.errors import SynthesisError

__all__ = [
    "DECAY_CAP",
    "ELLIPSOID_TIGHTENING",
    "FORMULATIONS",
    "MARGIN",
    "OBJECTIVES",
    "SOLVERS",
    "THEOREMS",
    "W_FLOOR",
    "Design",
    "DesignRequest",
    "Disk",
    "SolverInfo",
    "SynthesisProblem",
    "Synthesizer",
    "default_design_request",
    "design_id",
    "load_design_request",
    "synthesize",
    "synthesize_request",
]

FloatArray = npt.NDArray[np.float64]

# cvxpy's star-exported atoms (bmat, reshape, sum) are invisible to mypy; call them untyped.
_cp: Any = cp

THEOREMS: tuple[str, ...] = ("1", "2", "3", "4", "4-corrected")
REGION_THEOREMS = frozenset({"2", "4", "4-corrected"})
ROBUST_THEOREMS = frozenset({"3", "4", "4-corrected"})
OBJECTIVES: tuple[str, ...] = ("feasibility", "min-gain", "max-decay")
SOLVERS: tuple[str, ...] = ("CLARABEL", "SCS")

#: Relative strictness margin eps [1/s]: every LMI <= -eps * blockdiag(W, ..., a I).
MARGIN = 1e-3
#: Tightening of the x0-containment and u_max LMIs (fraction).
ELLIPSOID_TIGHTENING = 1e-3
#: With u_max: W >= W_FLOOR * max_i ||x0_i||^2 * I.
W_FLOOR = 1e-2
#: Largest decay parameter beta [1/s] the max-decay bisection tries.
DECAY_CAP = 1e3
#: Relative tolerance of the bisections (decay rate, smallest radius).
BISECTION_TOLERANCE = 1e-3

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

_SCS_OPTIONS: dict[str, Any] = {"eps_abs": 1e-8, "eps_rel": 1e-8, "max_iters": 200_000}
_CLARABEL_OPTIONS: dict[str, Any] = {}


def _svec_basis(n: int) -> FloatArray:
    """S with vec_C(W) = S @ w for the n(n+1)/2 upper-triangle entries w of a symmetric W."""
    pairs = [(i, j) for i in range(n) for j in range(i, n)]
    basis = np.zeros((n * n, len(pairs)))
    for k, (i, j) in enumerate(pairs):
        basis[i * n + j, k] = 1.0
        basis[j * n + i, k] = 1.0
    return basis


def _symmetric(matrix: Any) -> Any:
    return 0.5 * (matrix + matrix.T)


@dataclass
class _Solved:
    status: str
    solve_time_s: float
    wall_time_s: float
    W: FloatArray | None
    Z: list[FloatArray]


class SynthesisProblem:
    """One LMI problem built once with cvxpy Parameters and re-solved for new values.

    The structure is fixed by the theorem, objective, the plant's shape (modes, n, m, D/E sizes),
    whether an elevator limit is imposed (and with how many x0), and whether a gain bound is.
    Values (plant matrices, disk, decay parameter, x0, u_max, gain bound) change per solve.

    Args:
        plant: a plant of the structure (its values are the compile-time base point).
        theorem: one of :data:`THEOREMS`.
        objective: one of :data:`OBJECTIVES`.
        n_x0: number of initial states for the elevator limit (0 = no limit).
        gain_bound: impose ||K_j|| <= bound (a parameter).
        solver: ``CLARABEL`` (compiled path) or ``SCS`` (cvxpy DPP path).
    """

    def __init__(
        self,
        plant: SwitchedPlant,
        theorem: str,
        objective: str = "feasibility",
        *,
        n_x0: int = 0,
        gain_bound: bool = False,
        solver: str = "CLARABEL",
    ) -> None:
        self.theorem = theorem
        self.objective = objective
        self.n_x0 = n_x0
        self.solver = solver
        self._structure = _structure(plant)
        n, m = plant.n_states, plant.n_inputs
        robust = theorem in ROBUST_THEOREMS
        self.has_beta = theorem in {"1", "3", "4-corrected"} or objective == "max-decay"
        eps = MARGIN
        identity_n = np.eye(n)

        self._A = [cp.Parameter((n, n), name=f"A{j}") for j in range(len(plant.modes))]
        self._B = [cp.Parameter((n, m), name=f"B{j}") for j in range(len(plant.modes))]
        self._DD: list[cp.Parameter] = []
        self._E: list[cp.Parameter] = []
        if robust:
            for j, mode in enumerate(plant.modes):
                assert mode.E is not None
                self._DD.append(cp.Parameter((n, n), name=f"DDt{j}"))
                self._E.append(cp.Parameter(mode.E.shape, name=f"E{j}"))
        self._d = cp.Parameter(nonneg=True, name="d", value=1.0)
        self._r = cp.Parameter(pos=True, name="r", value=1.0)
        self._beta = cp.Parameter(nonneg=True, name="beta", value=0.0)
        self._x0 = [cp.Parameter(n, name=f"x0_{i}", value=np.ones(n)) for i in range(n_x0)]
        self._u2 = cp.Parameter(nonneg=True, name="u_max_sq", value=1.0)
        self._g2 = cp.Parameter(nonneg=True, name="gain_bound_sq", value=1.0)

        self._w = cp.Variable(n * (n + 1) // 2, name="w")
        W = _cp.reshape(_svec_basis(n) @ self._w, (n, n), order="C")
        self._z = [cp.Variable(m * n, name=f"z{j}") for j in range(len(plant.modes))]
        Z = [_cp.reshape(z, (m, n), order="C") for z in self._z]
        constraints: list[cp.Constraint] = []
        d, r, beta = self._d, self._r, self._beta
        shared_a = cp.Variable(1, name="a") if theorem in {"3", "4"} else None
        if shared_a is not None:
            constraints.append(shared_a >= 0)

        for j in range(len(plant.modes)):
            A, B = self._A[j], self._B[j]
            Q = A @ W + B @ Z[j]
            M = Q + Q.T
            if robust:
                DD, E = self._DD[j], self._E[j]
                q_size = E.shape[0]
                identity_q = np.eye(q_size)
                zeros_nq = np.zeros((n, q_size))
            if theorem == "1":
                constraints.append(_symmetric(M + 2 * beta * W + eps * W) << 0)
            elif theorem == "2":
                block = _cp.bmat(
                    [[M + 2 * d * W + eps * W, Q + d * W], [(Q + d * W).T, -r * W + eps * W]]
                )
                constraints.append(_symmetric(block) << 0)
            elif theorem == "3":
                assert shared_a is not None
                a = shared_a[0]
                block = _cp.bmat(
                    [
                        [M + a * DD + 2 * beta * W + eps * W, W @ E.T],
                        [E @ W, -(1 - eps) * a * identity_q],
                    ]
                )
                constraints.append(_symmetric(block) << 0)
            elif theorem == "4":
                assert shared_a is not None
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
                constraints.append(_symmetric(block) << 0)
            else:  # 4-corrected
                x_var = cp.Variable(n * (n + 1) // 2, name=f"x{j}")
                X = _cp.reshape(_svec_basis(n) @ x_var, (n, n), order="C")
                a_j = cp.Variable(1, name=f"a{j}")
                b_j = cp.Variable(1, name=f"b{j}")
                constraints += [a_j >= 0, b_j >= 0, _symmetric(X - eps * W) >> 0]
                shifted = Q + (d + r) * W
                disk = _cp.bmat(
                    [
                        [-r * X + a_j[0] * DD + eps * X, shifted, zeros_nq],
                        [shifted.T, -r * (2 * W - X) + eps * W, W @ E.T],
                        [zeros_nq.T, E @ W, -(1 - eps) * a_j[0] * identity_q],
                    ]
                )
                decay = _cp.bmat(
                    [
                        [M + 2 * beta * W + b_j[0] * DD + eps * W, W @ E.T],
                        [E @ W, -(1 - eps) * b_j[0] * identity_q],
                    ]
                )
                constraints += [_symmetric(disk) << 0, _symmetric(decay) << 0]
            if objective == "max-decay" and theorem in {"2", "4"}:
                if theorem == "2":
                    constraints.append(_symmetric(M + 2 * beta * W + eps * W) << 0)
                else:
                    b_j = cp.Variable(1, name=f"b{j}")
                    constraints.append(b_j >= 0)
                    decay = _cp.bmat(
                        [
                            [M + 2 * beta * W + b_j[0] * DD + eps * W, W @ E.T],
                            [E @ W, -(1 - eps) * b_j[0] * identity_q],
                        ]
                    )
                    constraints.append(_symmetric(decay) << 0)

        identity_m = np.eye(m)
        if n_x0:
            constraints.append(_symmetric(W - W_FLOOR * identity_n) >> 0)
            for x0 in self._x0:
                column = _cp.reshape(x0, (n, 1), order="C")
                constraints.append(
                    _symmetric(
                        _cp.bmat(
                            [[np.array([[1.0 - ELLIPSOID_TIGHTENING]]), column.T], [column, W]]
                        )
                    )
                    >> 0
                )
            for j in range(len(plant.modes)):
                constraints.append(
                    _symmetric(
                        _cp.bmat(
                            [
                                [(1.0 - ELLIPSOID_TIGHTENING) * self._u2 * identity_m, Z[j]],
                                [Z[j].T, W],
                            ]
                        )
                    )
                    >> 0
                )
        else:
            constraints.append(_symmetric(W - identity_n) >> 0)
        if gain_bound:
            for j in range(len(plant.modes)):
                constraints.append(
                    _symmetric(_cp.bmat([[self._g2 * identity_m, Z[j]], [Z[j].T, W]])) >> 0
                )
        if objective == "min-gain":
            kappa = cp.Variable(len(plant.modes), name="kappa")
            for j in range(len(plant.modes)):
                constraints.append(
                    _symmetric(_cp.bmat([[kappa[j] * identity_m, Z[j]], [Z[j].T, W]])) >> 0
                )
            goal = cp.Minimize(_cp.sum(kappa))
        else:
            goal = cp.Minimize(0)
        self._problem = cp.Problem(goal, constraints)
        if not _cp.Problem.is_dcp(
            self._problem, dpp=True
        ):  # pragma: no cover - construction invariant
            raise SynthesisError("internal error: the synthesis problem is not DPP")
        self._compiled: CompiledClarabel | None = None
        self._values: dict[int, FloatArray] = {}
        self._basis = _svec_basis(n)
        self.set_plant(plant)
        self.compile_time_s = 0.0
        if solver == "CLARABEL":
            start = time.perf_counter()
            self._compiled = CompiledClarabel(
                self._problem, self._problem.parameters(), _CLARABEL_OPTIONS
            )
            self.compile_time_s = time.perf_counter() - start
        for parameter in self._problem.parameters():
            self._values[parameter.id] = np.asarray(parameter.value, dtype=np.float64)

    @property
    def problem(self) -> cp.Problem:
        """The underlying cvxpy problem, its parameters set to the last values (cross-checks)."""
        for parameter in self._problem.parameters():
            value = self._values[parameter.id]
            parameter.value = value if parameter.ndim else float(value)
        return self._problem

    def _set(self, parameter: cp.Parameter, value: Any) -> None:
        """Record a parameter value (cvxpy's validating setter only on the cvxpy path)."""
        array = np.asarray(value, dtype=np.float64)
        if not np.all(np.isfinite(array)):
            raise SynthesisError(f"parameter {parameter.name()} must be finite")
        self._values[parameter.id] = array
        if self._compiled is None:
            parameter.value = array if parameter.ndim else float(array)

    def set_plant(self, plant: SwitchedPlant) -> None:
        """Set the plant parameter values (same structure as at construction)."""
        if _structure(plant) != self._structure:
            raise SynthesisError(
                "plant has a different structure (modes, n, m, D/E sizes) from the compiled problem"
            )
        for j, mode in enumerate(plant.modes):
            self._set(self._A[j], mode.A)
            self._set(self._B[j], mode.B)
            if self._DD:
                assert mode.D is not None and mode.E is not None
                self._set(self._DD[j], mode.D @ mode.D.T)
                self._set(self._E[j], mode.E)

    def solve(
        self,
        plant: SwitchedPlant | None = None,
        disk: Disk | None = None,
        *,
        beta: float = 0.0,
        x0_set: Sequence[FloatArray] | None = None,
        u_max: float | None = None,
        gain_bound: float | None = None,
    ) -> _Solved:
        """Set the parameter values and solve (warm: nothing is rebuilt).

        Args:
            plant: new plant values of the same structure (None keeps the last ones).
            disk: the pole region (region theorems).
            beta: decay parameter of the decay LMI [1/s].
            x0_set: initial states (exactly ``n_x0`` of them) for the elevator limit.
            u_max: the elevator limit [rad].
            gain_bound: bound on ||K_j|| (when compiled with ``gain_bound``).

        Returns:
            Status, times and the unscaled W, Z_j (None when no solution).
        """
        if plant is not None:
            self.set_plant(plant)
        if disk is not None:
            self._set(self._d, disk.d)
            self._set(self._r, disk.r)
        self._set(self._beta, beta)
        scale = 1.0
        if self.n_x0:
            if x0_set is None or len(x0_set) != self.n_x0 or u_max is None:
                raise SynthesisError(f"this problem needs {self.n_x0} x0 points and u_max")
            points = [np.asarray(x0, dtype=np.float64).ravel() for x0 in x0_set]
            scale = max(float(x0 @ x0) for x0 in points)
            for parameter, x0 in zip(self._x0, points, strict=True):
                self._set(parameter, x0 / math.sqrt(scale))
            self._set(self._u2, float(u_max) ** 2 / scale)
        if gain_bound is not None:
            self._set(self._g2, float(gain_bound) ** 2)
        if self._compiled is not None:
            result = self._compiled.solve(self._values)
            status, solve_time, wall = result.status, result.solve_time_s, result.wall_time_s
            w_value = result.values.get(self._w.id)
            z_values = [result.values.get(z.id) for z in self._z]
        else:
            start = time.perf_counter()
            try:
                _cp.Problem.solve(self._problem, solver=cp.SCS, **_SCS_OPTIONS)
                status = str(self._problem.status)
            except cp.error.SolverError:
                status = "solver_error"
            wall = time.perf_counter() - start
            stats = self._problem.solver_stats
            solve_time = float(stats.solve_time) if stats and stats.solve_time else wall
            has = status in ("optimal", "optimal_inaccurate")
            w_value = self._w.value if has else None
            z_values = [z.value if has else None for z in self._z]
        if w_value is None or any(z is None for z in z_values):
            return _Solved(status, solve_time, wall, None, [])
        n, m = self._B[0].shape
        W = scale * np.reshape(self._basis @ np.asarray(w_value), (n, n))
        Z = [scale * np.reshape(np.asarray(z), (m, n)) for z in z_values]
        return _Solved(status, solve_time, wall, W, Z)


def _structure(plant: SwitchedPlant) -> tuple[Any, ...]:
    return (
        plant.n_states,
        plant.n_inputs,
        tuple(
            (None if mode.D is None else mode.D.shape, None if mode.E is None else mode.E.shape)
            for mode in plant.modes
        ),
    )


def _has_solution(solved: _Solved) -> bool:
    return solved.W is not None and solved.status in ("optimal", "optimal_inaccurate")


@dataclass(frozen=True)
class DesignRequest:
    """Everything a synthesis needs, as read from a design YAML or the CLI.

    Attributes:
        plant: preset name or plant YAML path.
        theorem: one of :data:`THEOREMS`.
        disk: pole region or None.
        objective: one of :data:`OBJECTIVES`.
        u_max: elevator limit [rad] or None.
        x0_set: initial states [SI: rad/s, rad] the limit is guaranteed from.
        solver: ``CLARABEL`` or ``SCS``.
        max_gain_norm: bound on ||K_j|| for max-decay without u_max, or None.
        name: name of the design (``default`` for the flight stack's).
    """

    plant: str
    theorem: str
    disk: Disk | None = None
    objective: str = "feasibility"
    u_max: float | None = None
    x0_set: tuple[tuple[float, ...], ...] = field(default_factory=tuple)
    solver: str = "CLARABEL"
    max_gain_norm: float | None = None
    name: str = ""


def load_design_request(spec: str) -> DesignRequest:
    """Load a named design (``default``: package data ``data/designs/default.yaml``) or a file.

    Raises:
        SynthesisError: unknown name, unreadable file or malformed keys.
    """
    path = Path(spec)
    if path.is_file():
        text, origin = path.read_text(encoding="utf-8"), str(path)
    else:
        resource = resources.files("fairsep_control").joinpath("data", "designs", f"{spec}.yaml")
        if not resource.is_file():
            raise SynthesisError(f"design {spec!r} is neither a named design nor a readable file")
        text, origin = resource.read_text(encoding="utf-8"), f"design {spec}"
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as error:
        raise SynthesisError(f"{origin}: cannot parse YAML: {error}") from error
    if not isinstance(data, dict):
        raise SynthesisError(f"{origin}: expected a mapping")
    allowed = {
        "name",
        "plant",
        "theorem",
        "disk",
        "objective",
        "u_max_rad",
        "x0_set",
        "solver",
        "max_gain_norm",
        "description",
    }
    unknown = set(data) - allowed
    if unknown:
        raise SynthesisError(f"{origin}: unknown keys {sorted(unknown)}")
    try:
        disk_data = data.get("disk")
        disk = None if disk_data is None else Disk(float(disk_data["d"]), float(disk_data["r"]))
        x0_set = tuple(tuple(float(v) for v in x0) for x0 in data.get("x0_set") or [])
        u_max = data.get("u_max_rad")
        gain = data.get("max_gain_norm")
        return DesignRequest(
            plant=str(data["plant"]),
            theorem=str(data["theorem"]),
            disk=disk,
            objective=str(data.get("objective", "feasibility")),
            u_max=None if u_max is None else float(u_max),
            x0_set=x0_set,
            solver=str(data.get("solver", "CLARABEL")).upper(),
            max_gain_norm=None if gain is None else float(gain),
            name=str(data.get("name", spec)),
        )
    except (KeyError, TypeError, ValueError) as error:
        raise SynthesisError(f"{origin}: malformed design ({error!r})") from error


def default_design_request() -> DesignRequest:
    """The flight stack's default design (package data ``data/designs/default.yaml``)."""
    return load_design_request("default")


class Synthesizer:
    """Validated synthesis set-up whose compiled problem is reused across designs.

    Args:
        plant: plant or plant spec (preset name or YAML path).
        theorem: one of :data:`THEOREMS`.
        objective: one of :data:`OBJECTIVES`.
        u_max: elevator limit [rad] guaranteed from every state of ``x0_set``, or None.
        x0_set: initial states (n values each, SI).
        solver: ``CLARABEL`` or ``SCS``.
        max_gain_norm: ||K_j|| bound (needed by max-decay without u_max).

    Raises:
        SynthesisError, PlantError: on an impossible combination or a bad plant.
    """

    def __init__(
        self,
        plant: SwitchedPlant | str,
        theorem: str,
        objective: str = "feasibility",
        *,
        u_max: float | None = None,
        x0_set: Iterable[npt.ArrayLike] | None = None,
        solver: str = "CLARABEL",
        max_gain_norm: float | None = None,
    ) -> None:
        if isinstance(plant, str):
            self.plant_label = plant
            plant = load_plant(plant)
        else:
            self.plant_label = plant.name
        self.plant = plant
        theorem = str(theorem)
        if theorem not in THEOREMS:
            choices = ", ".join(THEOREMS)
            raise SynthesisError(f"unknown theorem {theorem!r}; choose one of {choices}")
        if objective not in OBJECTIVES:
            raise SynthesisError(
                f"unknown objective {objective!r}; choose one of {', '.join(OBJECTIVES)}"
            )
        solver = solver.upper()
        if solver not in SOLVERS:
            raise SynthesisError(f"unknown solver {solver!r}; choose one of {', '.join(SOLVERS)}")
        if theorem in ROBUST_THEOREMS and not plant.is_uncertain:
            raise SynthesisError(
                f"theorem {theorem} is for uncertain plants: plant {self.plant_label!r} has no "
                "D_j, E_j (use theorem 1 or 2, or a plant with D and E)"
            )
        points = [np.asarray(x0, dtype=np.float64).ravel() for x0 in (x0_set or [])]
        if u_max is not None:
            if not (math.isfinite(u_max) and u_max > 0.0):
                raise SynthesisError(f"u_max must be a positive number of radians, got {u_max}")
            if not points:
                raise SynthesisError("u_max needs at least one initial state x0 (x0_set)")
        elif points:
            raise SynthesisError("x0_set is only used with u_max; give u_max too")
        for x0 in points:
            if x0.shape != (plant.n_states,) or not np.all(np.isfinite(x0)):
                raise SynthesisError(
                    f"every x0 must have {plant.n_states} finite entries "
                    f"({', '.join(plant.state_order)}), got {x0.tolist()}"
                )
            if not np.any(x0):
                raise SynthesisError("x0 = 0 carries no information; drop it from x0_set")
        if max_gain_norm is not None and not (math.isfinite(max_gain_norm) and max_gain_norm > 0):
            raise SynthesisError(f"max_gain_norm must be positive, got {max_gain_norm}")
        if objective == "max-decay" and u_max is None and max_gain_norm is None:
            raise SynthesisError(
                "objective max-decay needs a bound on the control (u_max with x0_set, or "
                "max_gain_norm): without one the decay rate grows without bound with the gains"
            )
        self.theorem = theorem
        self.objective = objective
        self.u_max = u_max
        self.x0_set = tuple(points)
        self.solver = solver
        self.max_gain_norm = max_gain_norm
        self.problem = SynthesisProblem(
            plant,
            theorem,
            objective,
            n_x0=len(points),
            gain_bound=max_gain_norm is not None,
            solver=solver,
        )

    def _check_disk(self, disk: Disk | None) -> None:
        if self.theorem in REGION_THEOREMS and disk is None:
            raise SynthesisError(f"theorem {self.theorem} places poles in a disk: give disk (d, r)")
        if self.theorem not in REGION_THEOREMS and disk is not None:
            raise SynthesisError(
                f"theorem {self.theorem} has no pole region; a disk applies to theorems 2, 4 and "
                "4-corrected"
            )
        if disk is not None and disk.r <= MARGIN:
            raise SynthesisError(f"disk radius r={disk.r} must exceed the LMI margin {MARGIN}")

    def _baseline_beta(self, disk: Disk | None) -> float:
        return disk.d if disk is not None and self.problem.has_beta else 0.0

    def _solve(self, disk: Disk | None, beta: float) -> _Solved:
        return self.problem.solve(
            disk=disk,
            beta=beta,
            x0_set=self.x0_set or None,
            u_max=self.u_max,
            gain_bound=self.max_gain_norm,
        )

    def formulation(self) -> str:
        """One-line description of what is solved (stored in the design)."""
        text = f"{FORMULATIONS[self.theorem]}; objective {self.objective}; margin eps={MARGIN}*W"
        if self.u_max is not None:
            text += (
                f"; |u| <= u_max on the invariant ellipsoid containing {len(self.x0_set)} x0 "
                f"(W >= {W_FLOOR}*max|x0|^2 I)"
            )
        else:
            text += "; normalisation W >= I"
        if self.max_gain_norm is not None:
            text += f"; ||K_j|| <= {self.max_gain_norm}"
        return text

    def design(
        self,
        disk: Disk | None = None,
        plant: SwitchedPlant | None = None,
        radius_search: bool = True,
    ) -> Design:
        """Synthesise, certify independently and return the design (never raises on infeasible).

        Args:
            disk: pole region (region theorems only).
            plant: new plant values of the same structure (gain scheduling), or None.
            radius_search: for an infeasible region problem, bisect the smallest feasible radius.

        Returns:
            The design; ``status`` says whether it is certified.
        """
        self._check_disk(disk)
        if plant is not None:
            self.problem.set_plant(plant)
            self.plant = plant
        beta = self._baseline_beta(disk)
        solved = self._solve(disk, beta)
        if _has_solution(solved) and self.objective == "max-decay":
            beta, solved = self._maximise_decay(disk, beta, solved)
        if not _has_solution(solved):
            return self._infeasible(disk, solved, radius_search)
        return self._certified_or_not(disk, beta, solved)

    def _maximise_decay(
        self, disk: Disk | None, beta: float, solved: _Solved
    ) -> tuple[float, _Solved]:
        low, best = beta, solved
        high = max(1.0, 2.0 * beta)
        while high <= DECAY_CAP:
            attempt = self._solve(disk, high)
            if not _has_solution(attempt):
                break
            low, best = high, attempt
            high *= 2.0
        else:
            return low, best
        while high - low > BISECTION_TOLERANCE * max(high, 1e-6):
            middle = 0.5 * (low + high)
            attempt = self._solve(disk, middle)
            if _has_solution(attempt):
                low, best = middle, attempt
            else:
                high = middle
        return low, best

    def smallest_feasible_radius(self, disk: Disk) -> float | None:
        """Smallest feasible radius at the requested centre -(d + r), by bisection.

        Radii range from r to d + r (the disk then touches the origin, d = 0); feasibility grows
        with the radius at a fixed centre for theorems 2 and 4-corrected.

        Returns:
            The smallest feasible radius found (within 0.1 %), or None if even d = 0 fails.
        """
        centre = disk.d + disk.r

        def feasible(radius: float) -> bool:
            trial = Disk(max(centre - radius, 0.0), radius)
            return _has_solution(self._solve(trial, self._baseline_beta(trial)))

        if not feasible(centre):
            return None
        low, high = disk.r, centre
        while high - low > BISECTION_TOLERANCE * centre:
            middle = 0.5 * (low + high)
            if feasible(middle):
                high = middle
            else:
                low = middle
        return high

    def _infeasible(self, disk: Disk | None, solved: _Solved, radius_search: bool) -> Design:
        smallest = None
        if disk is not None and radius_search:
            smallest = self.smallest_feasible_radius(disk)
        if solved.status.startswith("infeasible"):
            status = "infeasible"
            message = f"theorem {self.theorem} is infeasible for plant {self.plant_label}"
            if disk is not None:
                message += f" with disk C(d={disk.d:g}, r={disk.r:g})"
                if smallest is not None:
                    message += (
                        f"; smallest feasible radius at centre {disk.centre:g}: {smallest:.4g}"
                    )
                elif radius_search:
                    message += f"; no disk centred at {disk.centre:g} is feasible"
        else:
            status = "uncertified"
            message = f"solver {self.solver} returned {solved.status} without a solution"
            if smallest is not None and disk is not None:
                message += f"; smallest feasible radius at centre {disk.centre:g}: {smallest:.4g}"
        return Design(
            status=status,
            mode_names=self.plant.mode_names,
            gains={},
            P=None,
            W=None,
            region=disk,
            decay_rate=0.0,
            u_max=self.u_max,
            theorem=self.theorem,
            formulation=self.formulation(),
            plant=self.plant_label,
            state_order=self.plant.state_order,
            solver=SolverInfo(self.solver, solved.status, solved.solve_time_s),
            checks=(),
            id="",
            smallest_feasible_radius=smallest,
            message=message,
        )

    def _certified_or_not(self, disk: Disk | None, beta: float, solved: _Solved) -> Design:
        assert solved.W is not None
        W = 0.5 * (solved.W + solved.W.T)
        P = np.linalg.inv(W)
        P = 0.5 * (P + P.T)
        gains = {
            mode.name: np.asarray(np.linalg.solve(W, Z.T).T, dtype=np.float64)  # K = Z W^-1
            for mode, Z in zip(self.plant.modes, solved.Z, strict=True)
        }
        decay_d = disk.d if disk is not None else 0.0
        if self.problem.has_beta:
            decay_d = max(decay_d, beta)
        checks = certify(
            self.plant,
            gains,
            P,
            W,
            None if disk is None else (disk.d, disk.r),
            decay_d,
            self.u_max,
            self.x0_set or None,
        )
        failed = [check for check in checks if not check.passed]
        if failed:
            worst = min(failed, key=lambda check: check.margin)
            status = "uncertified"
            message = (
                f"{len(failed)} independent check(s) failed; worst {worst.name} by "
                f"{-worst.margin:.3g}"
            )
        else:
            status = "certified"
            message = f"certified: {len(checks)} independent checks passed"
        return Design(
            status=status,
            mode_names=self.plant.mode_names,
            gains=gains,
            P=P,
            W=W,
            region=disk,
            decay_rate=2.0 * decay_d,
            u_max=self.u_max,
            theorem=self.theorem,
            formulation=self.formulation(),
            plant=self.plant_label,
            state_order=self.plant.state_order,
            solver=SolverInfo(self.solver, solved.status, solved.solve_time_s),
            checks=checks,
            id=design_id(gains, P, disk, self.theorem),
            message=message,
        )

    def sweep_radius(self, d: float, radii: Iterable[float]) -> list[Design]:
        """Designs for the disks C(d, r) over the radii, on the warm (compiled) path."""
        return [self.design(Disk(d, float(r)), radius_search=False) for r in radii]


def synthesize(  # noqa: PLR0917 - positional order fixed by docs/CONTRACTS.md
    plant: SwitchedPlant | str,
    theorem: str,
    disk: Disk | None = None,
    objective: str = "feasibility",
    u_max: float | None = None,
    x0_set: Iterable[npt.ArrayLike] | None = None,
    solver: str = "CLARABEL",
    max_gain_norm: float | None = None,
) -> Design:
    """Synthesise and independently certify switched gains (docs/CONTRACTS.md).

    Args:
        plant: plant or spec (``paper-3.1``, ``paper-3.2`` or a YAML path).
        theorem: ``1``, ``2``, ``3``, ``4`` or ``4-corrected``.
        disk: pole region C(d, r) for theorems 2, 4, 4-corrected.
        objective: ``feasibility``, ``min-gain`` or ``max-decay``.
        u_max: elevator limit [rad] guaranteed from every state of ``x0_set``.
        x0_set: initial states [rad/s, rad].
        solver: ``CLARABEL`` (default) or ``SCS``.
        max_gain_norm: ||K_j|| bound (max-decay without u_max).

    Returns:
        The design (``status`` certified, infeasible or uncertified).

    Raises:
        SynthesisError, PlantError: on an impossible request or a bad plant.
    """
    synthesizer = Synthesizer(
        plant,
        theorem,
        objective,
        u_max=u_max,
        x0_set=x0_set,
        solver=solver,
        max_gain_norm=max_gain_norm,
    )
    return synthesizer.design(disk)


def synthesize_request(request: DesignRequest) -> Design:
    """Run :func:`synthesize` for a :class:`DesignRequest` (e.g. the default design)."""
    return synthesize(
        request.plant,
        request.theorem,
        request.disk,
        request.objective,
        request.u_max,
        request.x0_set or None,
        request.solver,
        request.max_gain_norm,
    )
