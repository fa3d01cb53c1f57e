"""Synthesis of certified switched gains: validation, objectives, bisections, certification.

:class:`Synthesizer` validates a request, builds its :class:`~fairsep_control.core.problem.
SynthesisProblem` once and reuses it across disks, decay parameters and plants of the same shape;
:meth:`Synthesizer.design` solves, maximises the decay rate (``max-decay``: doubling, then
bisection of beta up to :data:`DECAY_CAP`), searches the smallest feasible radius of an infeasible
region problem, and certifies the result independently
(:func:`fairsep_control.core.certificates.certify`): K_j = Z_j W^-1, P = W^-1, decay rate 2 d.
Every design with P also carries its mismatch certificate (growth rates beta_ij of the
mismatched pairs and tau_max, :func:`fairsep_control.core.certificates.mismatch_certificate`);
with ``mismatch_window_s`` the mismatched-pair LMIs bound beta_ij by
ln(MISMATCH_WINDOW_FACTOR) / tau so that the window tau is certified (docs/mismatch.md).
:func:`synthesize` and :func:`synthesize_request` are the one-call entries (docs/CONTRACTS.md).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterable

import numpy as np
import numpy.typing as npt

from fairsep_common.design import MISMATCH_WINDOW_FACTOR, Design, Disk, SolverInfo, design_id
from fairsep_common.plant import SwitchedPlant, load_plant
from fairsep_control.core.certificates import certify, mismatch_certificate
from fairsep_control.core.errors import SynthesisError
from fairsep_control.core.lmis import (
    FORMULATIONS,
    MARGIN,
    OBJECTIVES,
    REGION_THEOREMS,
    ROBUST_THEOREMS,
    THEOREMS,
    W_FLOOR,
)
from fairsep_control.core.problem import SOLVERS, Solved, SynthesisProblem, has_solution
from fairsep_control.core.requests import DesignRequest

__all__ = [
    "BISECTION_TOLERANCE",
    "DECAY_CAP",
    "Synthesizer",
    "synthesize",
    "synthesize_request",
]

#: Largest decay parameter beta [1/s] the max-decay bisection tries.
DECAY_CAP = 1e3
#: Relative tolerance of the bisections (decay rate, smallest radius).
BISECTION_TOLERANCE = 1e-3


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
        mismatch_window_s: mismatch window [s] every mismatched pair must certify (adds the
            mismatched-pair LMIs), or None.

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
        mismatch_window_s: float | None = None,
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
        if mismatch_window_s is not None:
            if not (math.isfinite(mismatch_window_s) and mismatch_window_s > 0.0):
                raise SynthesisError(
                    f"mismatch window must be a positive number of seconds, got {mismatch_window_s}"
                )
            if len(plant.modes) < 2:
                raise SynthesisError("a mismatch window needs a plant with at least two modes")
        self.max_gain_norm = max_gain_norm
        self.mismatch_window_s = mismatch_window_s
        self.mismatch_growth = (
            None
            if mismatch_window_s is None
            else math.log(MISMATCH_WINDOW_FACTOR) / mismatch_window_s
        )
        self.problem = SynthesisProblem(
            plant,
            theorem,
            objective,
            n_x0=len(points),
            gain_bound=max_gain_norm is not None,
            mismatch=mismatch_window_s is not None,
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

    def _solve(self, disk: Disk | None, beta: float) -> Solved:
        return self.problem.solve(
            disk=disk,
            beta=beta,
            x0_set=self.x0_set or None,
            u_max=self.u_max,
            gain_bound=self.max_gain_norm,
            mismatch_growth=self.mismatch_growth,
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
        if self.mismatch_window_s is not None:
            text += (
                "; mismatched pairs A_i W + W A_i^T + B_i Z_j + Z_j^T B_i^T <= beta W (robust "
                f"form with D_i, E_i), beta = 1/tau = {self.mismatch_growth:.6g} 1/s for the "
                f"window tau = {self.mismatch_window_s:g} s"
            )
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
        if has_solution(solved) and self.objective == "max-decay":
            beta, solved = self._maximise_decay(disk, beta, solved)
        if not has_solution(solved):
            return self._infeasible(disk, solved, radius_search)
        return self._certified_or_not(disk, beta, solved)

    def _maximise_decay(
        self, disk: Disk | None, beta: float, solved: Solved
    ) -> tuple[float, Solved]:
        low, best = beta, solved
        high = max(1.0, 2.0 * beta)
        while high <= DECAY_CAP:
            attempt = self._solve(disk, high)
            if not has_solution(attempt):
                break
            low, best = high, attempt
            high *= 2.0
        else:
            return low, best
        while high - low > BISECTION_TOLERANCE * max(high, 1e-6):
            middle = 0.5 * (low + high)
            attempt = self._solve(disk, middle)
            if has_solution(attempt):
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
            return has_solution(self._solve(trial, self._baseline_beta(trial)))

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

    def _infeasible(self, disk: Disk | None, solved: Solved, radius_search: bool) -> Design:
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

    def _certified_or_not(self, disk: Disk | None, beta: float, solved: Solved) -> Design:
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
            self.mismatch_window_s,
        )
        mismatch = (
            mismatch_certificate(self.plant, gains, P, self.mismatch_window_s)
            if len(self.plant.modes) > 1
            else None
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
        design = Design(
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
            id="",
            message=message,
            mismatch=mismatch,
        )
        return dataclasses.replace(design, id=design_id(design))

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
    mismatch_window_s: float | None = None,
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
        mismatch_window_s: mismatch window [s] to certify (docs/mismatch.md), or None.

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
        mismatch_window_s=mismatch_window_s,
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
