"""A cvxpy problem compiled once into affine Clarabel data, re-solved for new parameter values.

cvxpy's DPP canonicalisation guarantees that the conic data (c, A, b) of a DPP problem are affine
in the parameter values. :class:`CompiledClarabel` reads that affine map once, through the public
``Problem.get_problem_data`` at a base point and at one unit step per scalar parameter entry
(exact, because the map is affine), stores it as a dense tensor over the union sparsity pattern,
and afterwards builds the data of any parameter value with one matrix-vector product. Each solve
then costs the Clarabel setup and solve plus a few microseconds, instead of cvxpy's per-solve
parameter application and result unpacking (about 1 ms for these problems).
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import clarabel
import cvxpy as cp
import numpy as np
import numpy.typing as npt
import scipy.sparse as sp
from cvxpy.reductions.solvers.conic_solvers.clarabel_conif import dims_to_solver_cones

__all__ = ["CLARABEL_STATUS", "CompiledClarabel", "CompiledSolution"]

FloatArray = npt.NDArray[np.float64]

# cvxpy's typing is partial (untyped functions, keyword arguments unknown to mypy).
_cp: Any = cp
_dims_to_solver_cones: Any = dims_to_solver_cones

#: Clarabel status -> cvxpy status vocabulary (the strings cvxpy itself reports).
CLARABEL_STATUS: dict[str, str] = {
    "Solved": "optimal",
    "AlmostSolved": "optimal_inaccurate",
    "PrimalInfeasible": "infeasible",
    "AlmostPrimalInfeasible": "infeasible_inaccurate",
    "DualInfeasible": "unbounded",
    "AlmostDualInfeasible": "unbounded_inaccurate",
    "MaxIterations": "user_limit",
    "MaxTime": "user_limit",
    "NumericalError": "solver_error",
    "InsufficientProgress": "solver_error",
}


@dataclass(frozen=True)
class CompiledSolution:
    """Result of one compiled solve.

    Attributes:
        status: status in cvxpy's vocabulary (``optimal``, ``infeasible``, ...).
        solve_time_s: Clarabel's own solve time [s].
        wall_time_s: wall time of the whole call (data build, setup, solve, unpack) [s].
        values: variable -> value (only when a primal solution is present).
    """

    status: str
    solve_time_s: float
    wall_time_s: float
    values: dict[int, FloatArray]


class CompiledClarabel:
    """Affine parameter -> Clarabel data map of a DPP problem with 1-D variables only.

    Args:
        problem: a DPP-compliant cvxpy problem; every parameter must have a value (the base
            point of the map) and every variable must be one-dimensional.
        parameters: the parameters whose values change between solves (all of the problem's).
        settings: Clarabel settings (attribute name -> value).
    """

    def __init__(
        self,
        problem: cp.Problem,
        parameters: Sequence[cp.Parameter],
        settings: dict[str, Any] | None = None,
    ) -> None:
        if not _cp.Problem.is_dcp(problem, dpp=True):
            raise ValueError("CompiledClarabel needs a DPP-compliant problem")
        self._problem = problem
        self._parameters = list(parameters)
        self._settings = dict(settings or {})
        for variable in problem.variables():
            if variable.ndim != 1:
                raise ValueError("CompiledClarabel needs one-dimensional variables")
        base = [np.array(p.value, dtype=np.float64) for p in self._parameters]
        data, _, _ = problem.get_problem_data(cp.CLARABEL, solver_opts={})
        self._cones = _dims_to_solver_cones(data["dims"])
        param_prob = data["param_prob"]
        self._columns = {
            variable.id: (int(param_prob.var_id_to_col[variable.id]), int(variable.size))
            for variable in problem.variables()
        }
        samples = [self._grab()]
        for index, parameter in enumerate(self._parameters):
            for entry in np.ndindex(base[index].shape):
                value = base[index].copy()
                value[entry] += 1.0
                parameter.value = value
                samples.append(self._grab())
            parameter.value = base[index]
        a0, b0, c0 = samples[0]
        pattern = abs(a0)
        for a_k, _, _ in samples[1:]:
            pattern = pattern + abs(a_k)
        pattern = sp.csc_matrix(pattern)
        pattern.sort_indices()
        self._shape = a0.shape
        self._indices = pattern.indices.copy()
        self._indptr = pattern.indptr.copy()
        pattern_rows = pattern.indices
        pattern_cols = np.repeat(np.arange(pattern.shape[1]), np.diff(pattern.indptr))

        def on_pattern(matrix: sp.csc_matrix) -> FloatArray:
            return np.asarray(matrix.tocsr()[pattern_rows, pattern_cols]).ravel()

        theta0 = self._theta(base)
        slopes_a = [on_pattern(a_k) - on_pattern(a0) for a_k, _, _ in samples[1:]]
        slopes_b = [b_k - b0 for _, b_k, _ in samples[1:]]
        slopes_c = [c_k - c0 for _, _, c_k in samples[1:]]

        def tensor(value0: FloatArray, slopes: list[FloatArray]) -> FloatArray:
            if not slopes:
                return value0[:, None]
            slope = np.stack(slopes, axis=1)
            return np.column_stack([value0 - slope @ theta0, slope])

        self._tensor_a = tensor(on_pattern(a0), slopes_a)
        self._tensor_b = tensor(b0, slopes_b)
        self._tensor_c = tensor(c0, slopes_c)
        n_vars = a0.shape[1]
        self._quadratic = sp.csc_matrix((n_vars, n_vars))
        self._offsets: list[tuple[int, int]] = []
        offset = 1
        for value in base:
            self._offsets.append((offset, int(value.size)))
            offset += int(value.size)
        self._theta_buffer = np.ones(offset)
        self._clarabel_settings = clarabel.DefaultSettings()
        self._clarabel_settings.verbose = False
        for key, setting in self._settings.items():
            setattr(self._clarabel_settings, key, setting)

    def _grab(self) -> tuple[sp.csc_matrix, FloatArray, FloatArray]:
        data, _, _ = self._problem.get_problem_data(cp.CLARABEL, solver_opts={})
        return (
            sp.csc_matrix(data["A"]),
            np.asarray(data["b"], dtype=np.float64).ravel(),
            np.asarray(data["c"], dtype=np.float64).ravel(),
        )

    def _theta(self, values: Sequence[FloatArray]) -> FloatArray:
        if not values:
            return np.zeros(0)
        return np.concatenate([np.asarray(v, dtype=np.float64).ravel(order="C") for v in values])

    def solve(self, values: Mapping[int, FloatArray] | None = None) -> CompiledSolution:
        """Solve at new parameter values.

        Args:
            values: parameter id -> value; parameters not in it (or all, when None) use their
                ``.value``. Passing values skips cvxpy's per-assignment validation.

        Returns:
            The status, Clarabel's solve time and (if present) the variable values.
        """
        start = time.perf_counter()
        theta = self._theta_buffer
        for parameter, (offset, size) in zip(self._parameters, self._offsets, strict=True):
            value = values.get(parameter.id) if values is not None else None
            if value is None:
                value = np.asarray(parameter.value, dtype=np.float64)
            theta[offset : offset + size] = np.ravel(value)
        matrix = sp.csc_matrix(
            (self._tensor_a @ theta, self._indices, self._indptr), shape=self._shape
        )
        solver = clarabel.DefaultSolver(
            self._quadratic,
            self._tensor_c @ theta,
            matrix,
            self._tensor_b @ theta,
            self._cones,
            self._clarabel_settings,
        )
        solution = solver.solve()
        status = CLARABEL_STATUS.get(str(solution.status), "solver_error")
        solution_values: dict[int, FloatArray] = {}
        if status in ("optimal", "optimal_inaccurate"):
            x = np.asarray(solution.x, dtype=np.float64)
            for variable_id, (column, size) in self._columns.items():
                solution_values[variable_id] = x[column : column + size]
        wall = time.perf_counter() - start
        return CompiledSolution(status, float(solution.solve_time), wall, solution_values)
