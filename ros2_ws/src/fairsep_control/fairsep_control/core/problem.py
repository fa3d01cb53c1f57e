"""One LMI synthesis problem, built once with cvxpy Parameters and re-solved for new values.

The constraints are :mod:`fairsep_control.core.lmis`'s; this module holds them in one cvxpy
problem whose parameters (A_j, B_j, D_j D_j^T, E_j, d, r, beta, x0, u_max^2, gain bound; all
uses are DPP: parameter * variable) change per solve. For Clarabel it is compiled once into an
affine parameter -> solver-data map (:mod:`fairsep_control.core.compiled`), so sweeps over
(d, r), bisections and re-synthesis for other plants of the same shape reuse it; SCS goes
through cvxpy's own DPP re-solve.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import cvxpy as cp
import numpy as np
import numpy.typing as npt

from fairsep_common.design import Disk
from fairsep_common.plant import SwitchedPlant
from fairsep_control.core.compiled import CompiledClarabel
from fairsep_control.core.errors import SynthesisError
from fairsep_control.core.lmis import (
    ROBUST_THEOREMS,
    ellipsoid_lmis,
    gain_bound_lmis,
    min_gain_lmis,
    mismatch_lmis,
    mode_lmis,
    normalisation_lmi,
    svec_basis,
)

__all__ = ["SOLVERS", "Solved", "SynthesisProblem", "has_solution", "structure"]

FloatArray = npt.NDArray[np.float64]

# cvxpy's star-exported atoms (bmat, reshape, sum) are invisible to mypy; call them untyped.
_cp: Any = cp

SOLVERS: tuple[str, ...] = ("CLARABEL", "SCS")

_SCS_OPTIONS: dict[str, Any] = {"eps_abs": 1e-8, "eps_rel": 1e-8, "max_iters": 200_000}
_CLARABEL_OPTIONS: dict[str, Any] = {}


@dataclass
class Solved:
    """Result of one solve: status, solver and wall times [s], and the unscaled W, Z_j."""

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
        theorem: one of :data:`fairsep_control.core.lmis.THEOREMS`.
        objective: one of :data:`fairsep_control.core.lmis.OBJECTIVES`.
        n_x0: number of initial states for the elevator limit (0 = no limit).
        gain_bound: impose ||K_j|| <= bound (a parameter).
        mismatch: impose the mismatched-pair growth bound (a parameter; docs/mismatch.md).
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
        mismatch: bool = False,
        solver: str = "CLARABEL",
    ) -> None:
        self.theorem = theorem
        self.objective = objective
        self.n_x0 = n_x0
        self.solver = solver
        self.mismatch = mismatch
        self._structure = structure(plant)
        n = plant.n_states
        self.has_beta = theorem in {"1", "3", "4-corrected"} or objective == "max-decay"
        self._declare_parameters(plant)
        constraints, goal = self._constraints(plant, gain_bound)
        self._problem = cp.Problem(goal, constraints)
        if not _cp.Problem.is_dcp(
            self._problem, dpp=True
        ):  # pragma: no cover - construction invariant
            raise SynthesisError("internal error: the synthesis problem is not DPP")
        self._compiled: CompiledClarabel | None = None
        self._values: dict[int, FloatArray] = {}
        self._basis = svec_basis(n)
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

    def _declare_parameters(self, plant: SwitchedPlant) -> None:
        """The cvxpy Parameters of the plant, disk, decay, elevator limit and gain bound."""
        n, m = plant.n_states, plant.n_inputs
        self._A = [cp.Parameter((n, n), name=f"A{j}") for j in range(len(plant.modes))]
        self._B = [cp.Parameter((n, m), name=f"B{j}") for j in range(len(plant.modes))]
        self._DD: list[cp.Parameter] = []
        self._E: list[cp.Parameter] = []
        if self.theorem in ROBUST_THEOREMS:
            for j, mode in enumerate(plant.modes):
                assert mode.E is not None
                self._DD.append(cp.Parameter((n, n), name=f"DDt{j}"))
                self._E.append(cp.Parameter(mode.E.shape, name=f"E{j}"))
        # A nominal theorem on an uncertain plant: the mismatch LMIs still take D_i, E_i.
        self._mismatch_DD: list[cp.Parameter] = []
        self._mismatch_E: list[cp.Parameter] = []
        if self.mismatch and not self._DD and plant.is_uncertain:
            for j, mode in enumerate(plant.modes):
                assert mode.E is not None
                self._mismatch_DD.append(cp.Parameter((n, n), name=f"mDDt{j}"))
                self._mismatch_E.append(cp.Parameter(mode.E.shape, name=f"mE{j}"))
        self._d = cp.Parameter(nonneg=True, name="d", value=1.0)
        self._r = cp.Parameter(pos=True, name="r", value=1.0)
        self._beta = cp.Parameter(nonneg=True, name="beta", value=0.0)
        self._x0 = [cp.Parameter(n, name=f"x0_{i}", value=np.ones(n)) for i in range(self.n_x0)]
        self._u2 = cp.Parameter(nonneg=True, name="u_max_sq", value=1.0)
        self._g2 = cp.Parameter(nonneg=True, name="gain_bound_sq", value=1.0)
        self._growth = cp.Parameter(name="mismatch_growth", value=1.0)

    def _constraints(
        self, plant: SwitchedPlant, gain_bound: bool
    ) -> tuple[list[cp.Constraint], cp.Minimize]:
        """The variables W (svec w), Z_j, the constraints of every mode and the objective."""
        n, m = plant.n_states, plant.n_inputs
        theorem, objective = self.theorem, self.objective
        self._w = cp.Variable(n * (n + 1) // 2, name="w")
        W = _cp.reshape(svec_basis(n) @ self._w, (n, n), order="C")
        self._z = [cp.Variable(m * n, name=f"z{j}") for j in range(len(plant.modes))]
        Z = [_cp.reshape(z, (m, n), order="C") for z in self._z]
        constraints: list[cp.Constraint] = []
        shared_a = cp.Variable(1, name="a") if theorem in {"3", "4"} else None
        if shared_a is not None:
            constraints.append(shared_a >= 0)
        for j in range(len(plant.modes)):
            Q = self._A[j] @ W + self._B[j] @ Z[j]
            M = Q + Q.T
            DD, E = (self._DD[j], self._E[j]) if self._DD else (None, None)
            constraints += mode_lmis(
                theorem,
                objective,
                j,
                M,
                Q,
                W,
                DD,
                E,
                shared_a=shared_a,
                d=self._d,
                r=self._r,
                beta=self._beta,
            )
        if self.mismatch:
            constraints += self._mismatch_constraints(plant, W, Z)
        if self.n_x0:
            constraints += ellipsoid_lmis(W, Z, self._x0, self._u2)
        else:
            constraints.append(normalisation_lmi(W))
        if gain_bound:
            constraints += gain_bound_lmis(W, Z, self._g2)
        if objective == "min-gain":
            kappa = cp.Variable(len(plant.modes), name="kappa")
            constraints += min_gain_lmis(W, Z, kappa)
            return constraints, cp.Minimize(_cp.sum(kappa))
        return constraints, cp.Minimize(0)

    def _mismatch_constraints(self, plant: SwitchedPlant, W: Any, Z: list[Any]) -> list[Any]:
        """The mismatched-pair LMIs of every ordered pair i != j (robust when D_i, E_i exist)."""
        constraints: list[Any] = []
        for i in range(len(plant.modes)):
            DD, E = (self._DD[i], self._E[i]) if self._DD else (None, None)
            if self._mismatch_DD:
                DD, E = self._mismatch_DD[i], self._mismatch_E[i]
            for j in range(len(plant.modes)):
                if i != j:
                    Q = self._A[i] @ W + self._B[i] @ Z[j]
                    constraints += mismatch_lmis(i, j, Q + Q.T, W, DD, E, growth=self._growth)
        return constraints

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
        if structure(plant) != self._structure:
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
            if self._mismatch_DD:
                assert mode.D is not None and mode.E is not None
                self._set(self._mismatch_DD[j], mode.D @ mode.D.T)
                self._set(self._mismatch_E[j], mode.E)

    def solve(
        self,
        plant: SwitchedPlant | None = None,
        disk: Disk | None = None,
        *,
        beta: float = 0.0,
        x0_set: Sequence[FloatArray] | None = None,
        u_max: float | None = None,
        gain_bound: float | None = None,
        mismatch_growth: float | None = None,
    ) -> Solved:
        """Set the parameter values and solve (warm: nothing is rebuilt).

        Args:
            plant: new plant values of the same structure (None keeps the last ones).
            disk: the pole region (region theorems).
            beta: decay parameter of the decay LMI [1/s].
            x0_set: initial states (exactly ``n_x0`` of them) for the elevator limit.
            u_max: the elevator limit [rad].
            gain_bound: bound on ||K_j|| (when compiled with ``gain_bound``).
            mismatch_growth: bound on the mismatched pairs' growth rate [1/s] (when compiled
                with ``mismatch``).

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
        if mismatch_growth is not None:
            self._set(self._growth, float(mismatch_growth))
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
            return Solved(status, solve_time, wall, None, [])
        n, m = self._B[0].shape
        W = scale * np.reshape(self._basis @ np.asarray(w_value), (n, n))
        Z = [scale * np.reshape(np.asarray(z), (m, n)) for z in z_values]
        return Solved(status, solve_time, wall, W, Z)


def structure(plant: SwitchedPlant) -> tuple[Any, ...]:
    """What fixes a compiled problem's shape: n, m and every mode's D/E sizes."""
    return (
        plant.n_states,
        plant.n_inputs,
        tuple(
            (None if mode.D is None else mode.D.shape, None if mode.E is None else mode.E.shape)
            for mode in plant.modes
        ),
    )


def has_solution(solved: Solved) -> bool:
    """Whether a solve returned W and Z_j with an optimal (or optimal_inaccurate) status."""
    return solved.W is not None and solved.status in ("optimal", "optimal_inaccurate")
