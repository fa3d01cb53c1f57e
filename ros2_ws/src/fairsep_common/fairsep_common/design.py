"""The design data model: a switched state-feedback design and its certificate results.

ROS-free and solver-free: the controller node, the gains file and the analysis use these types
without importing cvxpy (synthesis lives in fairsep_control.core.synthesis).
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from fairsep_common.errors import DesignError

__all__ = ["Check", "Design", "Disk", "SolverInfo", "design_id"]

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True)
class Check:
    """One independent verification result (positive margin = satisfied)."""

    name: str
    passed: bool
    margin: float


@dataclass(frozen=True)
class Disk:
    """Pole region C(d, r): the open disk with centre (-d - r, 0) and radius r [1/s]."""

    d: float
    r: float

    def __post_init__(self) -> None:
        if not (math.isfinite(self.d) and math.isfinite(self.r)):
            raise DesignError(f"disk C(d={self.d}, r={self.r}) must be finite")
        if self.d < 0.0 or self.r <= 0.0:
            raise DesignError(f"disk C(d={self.d}, r={self.r}) needs d >= 0 and r > 0")

    @property
    def centre(self) -> float:
        """Real part of the centre, -d - r [1/s]."""
        return -(self.d + self.r)


@dataclass(frozen=True)
class SolverInfo:
    """Solver name, its status (cvxpy vocabulary) and its own solve time [s]."""

    name: str
    status: str
    solve_time_s: float


@dataclass(frozen=True, eq=False)
class Design:
    """A synthesis result (docs/CONTRACTS.md). Only ``certified`` designs are ever written out.

    Attributes:
        status: ``certified`` | ``infeasible`` | ``uncertified``.
        mode_names: mode j -> name (1-based order).
        gains: mode name -> K_j (m x n), u = K_j x. Empty when infeasible.
        P: common Lyapunov matrix W^-1 (None when infeasible).
        W: the LMI variable W (None when infeasible).
        region: the pole disk, or None.
        decay_rate: certified decay rate 2 d of V = x^T P x [1/s].
        u_max: elevator limit guaranteed on the ellipsoid {x^T P x <= 1} [rad], or None.
        theorem: ``1`` .. ``4-corrected``.
        formulation: what was solved (objective, margin, normalisation).
        plant: preset name or file.
        state_order: state names.
        solver: solver information of the final solve.
        checks: independent verification results.
        id: content hash of gains, P, region and theorem.
        smallest_feasible_radius: for an infeasible region problem, the smallest radius at the
            requested centre that is feasible [1/s] (None if none is, or not applicable).
        message: a one-line human explanation of the status.
    """

    status: str
    mode_names: tuple[str, ...]
    gains: dict[str, FloatArray]
    P: FloatArray | None
    W: FloatArray | None
    region: Disk | None
    decay_rate: float
    u_max: float | None
    theorem: str
    formulation: str
    plant: str
    state_order: tuple[str, ...]
    solver: SolverInfo
    checks: tuple[Check, ...]
    id: str
    smallest_feasible_radius: float | None = None
    message: str = ""

    @property
    def failed_checks(self) -> tuple[Check, ...]:
        """The checks that did not pass."""
        return tuple(check for check in self.checks if not check.passed)

    def gain(self, mode_index: int) -> FloatArray:
        """K_j of the 1-based mode index j."""
        if not 1 <= mode_index <= len(self.mode_names):
            raise DesignError(f"mode index {mode_index} outside 1..{len(self.mode_names)}")
        return self.gains[self.mode_names[mode_index - 1]]


def design_id(
    gains: dict[str, FloatArray], P: FloatArray | None, region: Disk | None, theorem: str
) -> str:
    """Content hash (16 hex digits) of gains, P, region and theorem (exact float repr)."""
    content = {
        "theorem": theorem,
        "region": None if region is None else [float(region.d), float(region.r)],
        "P": None if P is None else [float(v) for v in np.asarray(P).ravel()],
        "gains": {name: [float(v) for v in np.asarray(K).ravel()] for name, K in gains.items()},
    }
    digest = hashlib.sha256(json.dumps(content, sort_keys=True).encode("utf-8")).hexdigest()
    return digest[:16]
