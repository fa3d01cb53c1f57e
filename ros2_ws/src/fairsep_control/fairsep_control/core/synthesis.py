"""LMI synthesis of switched state feedback u = K_j x with a common Lyapunov matrix (paper 2.3-2.4).

The public entry of the synthesis (docs/CONTRACTS.md, docs/synthesis.md); the code lives in
modules of one concern each:

- :mod:`fairsep_control.core.lmis`: the LMI constraints per theorem (1, 2, 3, 4 as printed,
  4-corrected), the elevator limit, gain bound and min-gain LMIs, margins and formulations;
- :mod:`fairsep_control.core.problem`: :class:`SynthesisProblem`, one cvxpy problem built once
  with Parameters and re-solved (compiled Clarabel path, :mod:`fairsep_control.core.compiled`);
- :mod:`fairsep_control.core.synthesizer`: :class:`Synthesizer` (validation, objectives,
  bisections, independent certification), :func:`synthesize`, :func:`synthesize_request`;
- :mod:`fairsep_control.core.requests`: :class:`DesignRequest` and the shipped designs
  (solver-free: import it, not this module, where cvxpy is not needed).

The design data model (:class:`Design`, :class:`Disk`, :class:`SolverInfo`, :func:`design_id`)
is :mod:`fairsep_common.design`'s, re-exported here.
"""

from __future__ import annotations

from fairsep_common.design import Design, Disk, SolverInfo, design_id
from fairsep_control.core.lmis import (
    ELLIPSOID_TIGHTENING,
    FORMULATIONS,
    MARGIN,
    OBJECTIVES,
    REGION_THEOREMS,
    ROBUST_THEOREMS,
    THEOREMS,
    W_FLOOR,
)
from fairsep_control.core.problem import SOLVERS, SynthesisProblem
from fairsep_control.core.requests import (
    DesignRequest,
    default_design_request,
    load_design_request,
    paper_disk_design_request,
)
from fairsep_control.core.synthesizer import (
    BISECTION_TOLERANCE,
    DECAY_CAP,
    Synthesizer,
    synthesize,
    synthesize_request,
)

__all__ = [
    "BISECTION_TOLERANCE",
    "DECAY_CAP",
    "ELLIPSOID_TIGHTENING",
    "FORMULATIONS",
    "MARGIN",
    "OBJECTIVES",
    "REGION_THEOREMS",
    "ROBUST_THEOREMS",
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
    "paper_disk_design_request",
    "synthesize",
    "synthesize_request",
]
