"""The design data model: a switched state-feedback design, its certificate results, and its
one serialisation.

ROS-free and solver-free: the controller node, the gains file and the analysis use these types
without importing cvxpy (synthesis lives in fairsep_control.core.synthesis).

Serialisation. :func:`design_to_dict` / :func:`design_from_dict` map a certified design to and
from one plain mapping (numbers, strings, lists and nested mappings only). Everything else
derives from it: the gains file is that mapping under ``controller.ros__parameters.gain_set``
(:mod:`fairsep_common.gains_file`), the controller's ROS parameters are its leaves as
``gain_set.<key>[.<key>]``, and the fairsep_msgs/GainSet fields are its leaves renamed by the one
table :data:`GAIN_SET_MESSAGE_FIELDS`.

Mismatch certificate (docs/mismatch.md). :class:`Mismatch` records, for each mismatched pair
(plant mode i flown with the gains of mode j != i), the certified growth rate beta_ij of V =
x^T P x, and the mismatch window tau_max over which V grows by at most the factor
:data:`MISMATCH_WINDOW_FACTOR` = e: tau_max = ln(e) / max_ij beta_ij = 1 / max_ij beta_ij. It is
derived from P, K_j and the plant; it is serialised as the optional ``mismatch`` mapping (a gains
file written before it existed has none) and tau_max is recomputed from the stored growth rates
on load. When present it is covered by the id, like every field the law or its certificate reads.

Integral action and the envelope certificate (docs/synthesis.md, "Envelope-robust design"). A
design whose state ends in the integral of alpha carries :class:`Integrator` (the state's name,
the period T of xi_{k+1} = xi_k + T (alpha_k - alpha0) and the anti-windup/reset rule of
:mod:`fairsep_common.control_law`); an envelope-robust design carries its LMI region
(:class:`LmiRegion`: decay and damping sector) and the envelope it is certified over
(:class:`EnvelopeReference`: name and sha256 of the vertex file), so it can be flown and
re-checked from the gains file alone. They are serialised as the optional ``integrator``,
``lmi_region`` and ``envelope`` mappings (absent for the paper's designs, whose ids they leave
unchanged) and covered by the id.

Design id (docs/synthesis.md, "Design id"). :func:`design_id` hashes the canonical mapping of
:func:`design_to_dict` minus the documented non-law fields :data:`NON_LAW_FIELDS` (the id itself,
the solver's report and the check results, which the controller recomputes): gains by mode, the
mode order, P, W, the region, the decay rate, u_max, the plant, the state order, the theorem,
the mismatch certificate, and any field added to the mapping later, by construction.
"""

from __future__ import annotations

import hashlib
import json
import math
from collections.abc import Mapping
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
import numpy.typing as npt

from fairsep_common.bounded import quote
from fairsep_common.control_law import INTEGRATOR_RULE
from fairsep_common.errors import DesignError
from fairsep_common.trim_schedule import OperatingPoints

__all__ = [
    "GAIN_SET_MESSAGE_FIELDS",
    "MISMATCH_WINDOW_FACTOR",
    "NON_LAW_FIELDS",
    "Check",
    "Design",
    "Disk",
    "EnvelopeReference",
    "Integrator",
    "LmiRegion",
    "Mismatch",
    "MismatchPair",
    "SolverInfo",
    "design_from_dict",
    "design_id",
    "design_to_dict",
    "flown_about",
    "gain_set_message_fields",
    "mismatch_tau_max_s",
]

FloatArray = npt.NDArray[np.float64]

#: Top-level keys of :func:`design_to_dict` that :func:`design_id` does not hash: the id itself,
#: the solver's report (its solve time differs run to run) and the independent check results
#: (recomputed by the controller before flight). Every other key is covered.
NON_LAW_FIELDS: frozenset[str] = frozenset({"id", "solver", "checks"})

#: The factor V may grow by over a certified mismatch window: V_after <= e * V_before [-].
MISMATCH_WINDOW_FACTOR = math.e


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
class Integrator:
    """The integral state a design flies (fairsep_common.control_law).

    Attributes:
        state: its name in ``state_order`` (the last state), e.g. ``alpha_integral``.
        period_s: T of xi_{k+1} = xi_k + T (alpha_k - alpha0_c) [s] (the certified period).
        rule: the anti-windup and reset rule (:data:`fairsep_common.control_law.INTEGRATOR_RULE`).
    """

    state: str
    period_s: float
    rule: str = INTEGRATOR_RULE


@dataclass(frozen=True)
class LmiRegion:
    """The LMI pole region of an envelope-robust design (Chilali and Gahinet 1996).

    Attributes:
        decay: every closed-loop pole has Re < -decay [1/s].
        sector_half_angle_deg: damping sector half angle theta: damping >= cos(theta) [deg].
    """

    decay: float
    sector_half_angle_deg: float


@dataclass(frozen=True)
class EnvelopeReference:
    """The envelope (vertex file) a design is certified over.

    Attributes:
        name: the envelope's name (a shipped ``data/envelopes/<name>.yaml`` or a file).
        sha256: SHA-256 of the file's bytes (hex): the re-check refuses any other file.
    """

    name: str
    sha256: str


@dataclass(frozen=True)
class SolverInfo:
    """Solver name, its status (cvxpy vocabulary) and its own solve time [s]."""

    name: str
    status: str
    solve_time_s: float


@dataclass(frozen=True)
class MismatchPair:
    """Plant mode i flown with the gains of mode j != i (1-based) and its certified growth rate.

    ``growth_rate`` is beta_ij [1/s], the smallest beta with L_ij^T P + P L_ij <= beta P for
    L_ij = A_i + D_i F E_i + B_i K_j and every admissible F: V = x^T P x grows at most like
    exp(beta_ij t) while the modes disagree (negative: it still decays).
    """

    plant_mode: int
    gain_mode: int
    growth_rate: float


def mismatch_tau_max_s(
    growth_rates: tuple[float, ...] | list[float], factor: float = MISMATCH_WINDOW_FACTOR
) -> float:
    """Largest window tau with exp(beta tau) <= factor for every beta: ln(factor) / max beta [s].

    Returns:
        The window [s]; ``inf`` when no rate is positive (V never grows while mismatched).
    """
    worst = max(growth_rates, default=0.0)
    return math.log(factor) / worst if worst > 0.0 else math.inf


@dataclass(frozen=True)
class Mismatch:
    """The mismatch certificate of a design (module docstring, docs/mismatch.md).

    Attributes:
        pairs: every mismatched pair (i, j), i != j, in (i, j) order.
        window_factor: the factor V may grow by over a certified window [-].
        required_window_s: the window the synthesis was asked to certify
            (``--mismatch-window``) [s], or None.
    """

    pairs: tuple[MismatchPair, ...]
    window_factor: float = MISMATCH_WINDOW_FACTOR
    required_window_s: float | None = None

    @property
    def tau_max_s(self) -> float:
        """Largest certified mismatch window over all pairs [s] (``inf``: V never grows)."""
        return mismatch_tau_max_s([pair.growth_rate for pair in self.pairs], self.window_factor)

    def growth_rate(self, plant_mode: int, gain_mode: int) -> float:
        """beta_ij of one pair (1-based modes) [1/s].

        Raises:
            DesignError: the pair is not recorded.
        """
        for pair in self.pairs:
            if (pair.plant_mode, pair.gain_mode) == (plant_mode, gain_mode):
                return pair.growth_rate
        raise DesignError(f"no mismatched pair plant mode {plant_mode}, gain mode {gain_mode}")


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
        id: content hash of every field the law and its certificate read (:func:`design_id`).
        smallest_feasible_radius: for an infeasible region problem, the smallest radius at the
            requested centre that is feasible [1/s] (None if none is, or not applicable).
        message: a one-line human explanation of the status.
        mismatch: growth rates of the mismatched pairs and tau_max (None: not computed, e.g.
            an old gains file, or a single-mode plant).
        operating_points: the operating points the controller flies the gains about (fixed or
            a trim schedule, fairsep_common.trim_schedule), attached by :func:`flown_about`;
            None for a synthesised design (its gains file carries none).
        integrator: the integral state (None: the state has no integrator).
        lmi_region: the decay + damping-sector region (None: the paper's disk or none).
        envelope: the envelope it is certified over (None: a plant preset or file).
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
    mismatch: Mismatch | None = None
    operating_points: OperatingPoints | None = None
    integrator: Integrator | None = None
    lmi_region: LmiRegion | None = None
    envelope: EnvelopeReference | None = None

    @property
    def physical_states(self) -> int:
        """States of the airframe the operating points are given in (state_order minus xi)."""
        return len(self.state_order) - (0 if self.integrator is None else 1)

    @property
    def failed_checks(self) -> tuple[Check, ...]:
        """The checks that did not pass."""
        return tuple(check for check in self.checks if not check.passed)

    def gain(self, mode_index: int) -> FloatArray:
        """K_j of the 1-based mode index j."""
        if not 1 <= mode_index <= len(self.mode_names):
            raise DesignError(f"mode index {mode_index} outside 1..{len(self.mode_names)}")
        return self.gains[self.mode_names[mode_index - 1]]


def _hash(content: Mapping[str, Any]) -> str:
    text = json.dumps(content, sort_keys=True, allow_nan=True, separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]


def design_id(design: Design) -> str:
    """Content hash (16 hex digits) of :func:`design_to_dict` minus :data:`NON_LAW_FIELDS`.

    Floats are hashed by their exact repr, lists in order (so the mode order is covered: mode
    j flies ``K[mode_names[j - 1]]``). Works for uncertified designs too (they are never written
    out, but carry an id for reports).

    Raises:
        DesignError: the design has no P or W (infeasible; its id is ``""``).
    """
    mapping = _mapping(design)
    return _hash({key: value for key, value in mapping.items() if key not in NON_LAW_FIELDS})


def _legacy_design_id(
    gains: Mapping[str, FloatArray], P: FloatArray, region: Disk | None, theorem: str
) -> str:
    """The id scheme before mode order, decay rate, u_max, plant and mismatch were covered."""
    content = {
        "theorem": theorem,
        "region": None if region is None else [float(region.d), float(region.r)],
        "P": [float(v) for v in np.asarray(P).ravel()],
        "gains": {name: [float(v) for v in np.asarray(K).ravel()] for name, K in gains.items()},
    }
    digest = hashlib.sha256(json.dumps(content, sort_keys=True).encode("utf-8")).hexdigest()
    return digest[:16]


def _floats(matrix: FloatArray) -> list[float]:
    return [float(value) for value in np.asarray(matrix, dtype=np.float64).ravel(order="C")]


def design_to_dict(design: Design) -> dict[str, Any]:
    """The plain mapping of a certified design (layout: docs/CONTRACTS.md, ``gain_set``).

    Matrices are row-major lists of floats, ``K`` maps each mode name to its K_j (m x n). No list
    is empty (ROS parameters cannot type an empty list), which is why only certified designs (they
    always have checks) have one.

    Raises:
        DesignError: when the design is not certified (it must never be written or flown).
    """
    if design.status != "certified" or design.P is None or design.W is None:
        raise DesignError(
            f"refusing to write a {design.status} design: only certified designs are written"
        )
    return _mapping(design)


def _mapping(design: Design) -> dict[str, Any]:
    """:func:`design_to_dict` without the certified-only guard (needs P and W)."""
    if design.P is None or design.W is None or not design.gains:
        raise DesignError(f"a {design.status} design without gains, P and W has no mapping")
    region = design.region
    mapping: dict[str, Any] = {
        "id": design.id,
        "status": design.status,
        "theorem": design.theorem,
        "formulation": design.formulation,
        "plant": design.plant,
        "state_order": list(design.state_order),
        "mode_names": list(design.mode_names),
        "n_states": int(design.P.shape[0]),
        "n_inputs": int(next(iter(design.gains.values())).shape[0]),
        "K": {name: _floats(design.gains[name]) for name in design.mode_names},
        "P": _floats(design.P),
        "W": _floats(design.W),
        "region": {
            "has_region": region is not None,
            "d": 0.0 if region is None else float(region.d),
            "r": 0.0 if region is None else float(region.r),
        },
        "decay_rate": float(design.decay_rate),
        "u_max": 0.0 if design.u_max is None else float(design.u_max),
        "solver": {
            "name": design.solver.name,
            "status": design.solver.status,
            "solve_time_s": float(design.solver.solve_time_s),
        },
        "checks": {
            "names": [check.name for check in design.checks],
            "passed": [bool(check.passed) for check in design.checks],
            "margins": [float(check.margin) for check in design.checks],
        },
    }
    if design.mismatch is not None and design.mismatch.pairs:
        mismatch = design.mismatch
        mapping["mismatch"] = {
            "plant_modes": [int(pair.plant_mode) for pair in mismatch.pairs],
            "gain_modes": [int(pair.gain_mode) for pair in mismatch.pairs],
            "growth_rates": [float(pair.growth_rate) for pair in mismatch.pairs],
            "window_factor": float(mismatch.window_factor),
            "required_window_s": float(mismatch.required_window_s or 0.0),
        }
    if design.integrator is not None:
        mapping["integrator"] = {
            "state": design.integrator.state,
            "period_s": float(design.integrator.period_s),
            "rule": design.integrator.rule,
        }
    if design.lmi_region is not None:
        mapping["lmi_region"] = {
            "decay": float(design.lmi_region.decay),
            "sector_half_angle_deg": float(design.lmi_region.sector_half_angle_deg),
        }
    if design.envelope is not None:
        mapping["envelope"] = {"name": design.envelope.name, "sha256": design.envelope.sha256}
    if design.operating_points is not None:
        mapping["operating_points"] = design.operating_points.law_mapping()
    return mapping


def flown_about(design: Design, points: OperatingPoints, where: str) -> Design:
    """The design as flown about ``points``: the points attached and the id recomputed.

    The id then covers the operating points too (every grid node and table value, the mode
    order), so the gain set id a controller publishes names the whole law it flies.

    Raises:
        TrimScheduleError: the points' modes do not match the design's (naming ``where``).
    """
    named = points.with_mode_names(design.mode_names, where)
    attached = replace(design, operating_points=named, id="")
    return replace(attached, id=design_id(attached))


def _get(mapping: Any, key: str, where: str) -> Any:
    if not isinstance(mapping, Mapping) or key not in mapping:
        raise DesignError(f"{where}: missing key {key!r}")
    return mapping[key]


def _matrix(values: Any, rows: int, cols: int, where: str) -> FloatArray:
    try:
        array = np.array(values, dtype=np.float64)
    except (TypeError, ValueError) as error:
        raise DesignError(f"{where} is not a list of numbers") from error
    if array.shape != (rows * cols,) or not np.all(np.isfinite(array)):
        raise DesignError(f"{where} must hold {rows * cols} finite numbers (row-major)")
    return array.reshape(rows, cols)


def _count(value: Any, where: str) -> int:
    """A positive integer field (bool and non-integral numbers refused)."""
    if isinstance(value, bool) or not isinstance(value, int | float) or value != int(value):
        raise DesignError(f"{where} must be a positive integer, got {quote(value)}")
    if not 1 <= int(value) <= 1000:
        raise DesignError(f"{where} must be a positive integer up to 1000, got {quote(value)}")
    return int(value)


def _non_negative(value: Any, where: str) -> float:
    """A finite, non-negative real field."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise DesignError(f"{where} must be a number, got {quote(value)}")
    if not (math.isfinite(value) and value >= 0.0):
        raise DesignError(f"{where} must be finite and >= 0, got {quote(value)}")
    return float(value)


def _region(region_map: Any, where: str) -> Disk | None:
    if not bool(_get(region_map, "has_region", where)):
        return None
    d, r = float(_get(region_map, "d", where)), float(_get(region_map, "r", where))
    try:
        return Disk(d, r)
    except DesignError as error:
        raise DesignError(f"{where}: {error}") from error


def _mismatch(mapping: Mapping[str, Any], where: str) -> Mismatch | None:
    """The optional ``mismatch`` mapping (absent in gains files written before it existed)."""
    if "mismatch" not in mapping:
        return None
    block = mapping["mismatch"]
    plant_modes = [int(v) for v in _get(block, "plant_modes", where)]
    gain_modes = [int(v) for v in _get(block, "gain_modes", where)]
    rates = [float(v) for v in _get(block, "growth_rates", where)]
    if not len(plant_modes) == len(gain_modes) == len(rates):
        raise DesignError(f"{where}: mismatch plant_modes/gain_modes/growth_rates differ in length")
    required = float(_get(block, "required_window_s", where))
    return Mismatch(
        pairs=tuple(
            MismatchPair(i, j, rate)
            for i, j, rate in zip(plant_modes, gain_modes, rates, strict=True)
        ),
        window_factor=float(_get(block, "window_factor", where)),
        required_window_s=required if required > 0.0 else None,
    )


def _integrator(
    mapping: Mapping[str, Any], state_order: tuple[str, ...], where: str
) -> Integrator | None:
    """The optional ``integrator`` mapping: the last state's name, T > 0 and the law's rule."""
    if "integrator" not in mapping:
        return None
    block = mapping["integrator"]
    here = f"{where} integrator"
    state = str(_get(block, "state", here))
    if not state_order or state != state_order[-1]:
        raise DesignError(f"{here}: state {state!r} is not the last of state_order")
    period = _get(block, "period_s", here)
    if isinstance(period, bool) or not isinstance(period, int | float) or not period > 0.0:
        raise DesignError(f"{here}: period_s must be a number > 0, got {quote(period)}")
    if not math.isfinite(period):
        raise DesignError(f"{here}: period_s must be finite, got {quote(period)}")
    rule = str(_get(block, "rule", here))
    if rule != INTEGRATOR_RULE:
        raise DesignError(
            f"{here}: rule {rule!r} is not the law's ({INTEGRATOR_RULE!r}); refusing to fly it"
        )
    return Integrator(state, float(period), rule)


def _lmi_region(mapping: Mapping[str, Any], where: str) -> LmiRegion | None:
    """The optional ``lmi_region`` mapping (decay > 0, 0 < sector half angle < 90 deg)."""
    if "lmi_region" not in mapping:
        return None
    block = mapping["lmi_region"]
    here = f"{where} lmi_region"
    decay = _non_negative(_get(block, "decay", here), f"{here} decay")
    theta = _non_negative(_get(block, "sector_half_angle_deg", here), f"{here} sector")
    if not (decay > 0.0 and 0.0 < theta < 90.0):
        raise DesignError(f"{here}: needs decay > 0 and 0 < sector_half_angle_deg < 90")
    return LmiRegion(decay, theta)


def _envelope(mapping: Mapping[str, Any], where: str) -> EnvelopeReference | None:
    """The optional ``envelope`` mapping (name and sha256 of the vertex file)."""
    if "envelope" not in mapping:
        return None
    block = mapping["envelope"]
    here = f"{where} envelope"
    return EnvelopeReference(str(_get(block, "name", here)), str(_get(block, "sha256", here)))


def _parse(mapping: Mapping[str, Any], where: str) -> Design:
    """The design of a mapping written by :func:`design_to_dict` (no content checks)."""
    n = _count(_get(mapping, "n_states", where), f"{where} n_states")
    m = _count(_get(mapping, "n_inputs", where), f"{where} n_inputs")
    names = _get(mapping, "mode_names", where)
    if not isinstance(names, list | tuple) or not names:
        raise DesignError(f"{where}: field mode_names must be a non-empty list of mode names")
    mode_names = tuple(str(name) for name in names)
    if len(set(mode_names)) != len(mode_names):
        raise DesignError(f"{where}: field mode_names {list(mode_names)} repeats a mode")
    K_map = _get(mapping, "K", where)
    gains = {
        name: _matrix(_get(K_map, name, f"{where} K"), m, n, f"{where} K.{name}")
        for name in mode_names
    }
    P = _matrix(_get(mapping, "P", where), n, n, f"{where} P")
    W = _matrix(_get(mapping, "W", where), n, n, f"{where} W")
    region = _region(_get(mapping, "region", where), where)
    u_max = _non_negative(_get(mapping, "u_max", where), f"{where} u_max")
    solver_map = _get(mapping, "solver", where)
    checks_map = _get(mapping, "checks", where)
    names = list(_get(checks_map, "names", where))
    passed = list(_get(checks_map, "passed", where))
    margins = list(_get(checks_map, "margins", where))
    if not len(names) == len(passed) == len(margins):
        raise DesignError(f"{where}: checks names/passed/margins differ in length")
    state_order = tuple(str(s) for s in _get(mapping, "state_order", where))
    return Design(
        status=str(_get(mapping, "status", where)),
        mode_names=mode_names,
        gains=gains,
        P=P,
        W=W,
        region=region,
        decay_rate=_non_negative(_get(mapping, "decay_rate", where), f"{where} decay_rate"),
        u_max=None if u_max == 0.0 else u_max,
        theorem=str(_get(mapping, "theorem", where)),
        formulation=str(_get(mapping, "formulation", where)),
        plant=str(_get(mapping, "plant", where)),
        state_order=state_order,
        solver=SolverInfo(
            str(_get(solver_map, "name", where)),
            str(_get(solver_map, "status", where)),
            float(_get(solver_map, "solve_time_s", where)),
        ),
        checks=tuple(
            Check(str(name), bool(ok), float(margin))
            for name, ok, margin in zip(names, passed, margins, strict=True)
        ),
        id=str(_get(mapping, "id", where)),
        message="loaded from " + where,
        mismatch=_mismatch(mapping, where),
        integrator=_integrator(mapping, state_order, where),
        lmi_region=_lmi_region(mapping, where),
        envelope=_envelope(mapping, where),
    )


def design_from_dict(mapping: Mapping[str, Any], where: str = "gain set") -> Design:
    """The certified design of a mapping written by :func:`design_to_dict`, checked.

    Args:
        mapping: the plain mapping (e.g. a gains file's ``gain_set``).
        where: what the mapping came from, for the error messages.

    Raises:
        DesignError: malformed, not certified, records failed checks, or its id does not match
            its contents (it was edited after synthesis).
    """
    try:
        design = _parse(mapping, where)
    except (TypeError, ValueError, OverflowError) as error:
        raise DesignError(f"{where}: malformed gain set ({error})") from error
    if design.status != "certified":
        raise DesignError(f"{where}: gain set status is {design.status!r}, not certified")
    if not all(check.passed for check in design.checks):
        raise DesignError(f"{where}: gain set records failed checks")
    expected = design_id(design)
    if expected != design.id:
        assert design.P is not None
        if _legacy_design_id(design.gains, design.P, design.region, design.theorem) == design.id:
            raise DesignError(
                f"{where}: field id {design.id} is of the old id scheme, which did not cover the"
                " mode order, decay_rate, u_max or plant; regenerate the gains file with"
                " 'synthesize ... --out' (docs/synthesis.md, Design id)"
            )
        raise DesignError(
            f"{where}: field id {design.id} does not match the contents (hash {expected}): a"
            f" field it covers ({', '.join(_covered_fields(mapping))}) was edited after synthesis"
        )
    return design


def _covered_fields(mapping: Mapping[str, Any]) -> list[str]:
    return [str(key) for key in mapping if key not in NON_LAW_FIELDS]


#: fairsep_msgs/GainSet field -> key path in :func:`design_to_dict`'s mapping. The message's
#: ``gains`` holds the ``K`` mapping stacked mode-major (in ``mode_names`` order).
GAIN_SET_MESSAGE_FIELDS: dict[str, tuple[str, ...]] = {
    "id": ("id",),
    "mode_names": ("mode_names",),
    "state_order": ("state_order",),
    "n_states": ("n_states",),
    "n_inputs": ("n_inputs",),
    "gains": ("K",),
    "p": ("P",),
    "w": ("W",),
    "has_region": ("region", "has_region"),
    "region_d": ("region", "d"),
    "region_r": ("region", "r"),
    "decay_rate": ("decay_rate",),
    "u_max": ("u_max",),
    "theorem": ("theorem",),
    "formulation": ("formulation",),
    "plant": ("plant",),
    "solver": ("solver", "name"),
    "solver_status": ("solver", "status"),
    "solve_time": ("solver", "solve_time_s"),
    "status": ("status",),
    "check_names": ("checks", "names"),
    "check_passed": ("checks", "passed"),
    "check_margins": ("checks", "margins"),
    "mismatch_plant_modes": ("mismatch", "plant_modes"),
    "mismatch_gain_modes": ("mismatch", "gain_modes"),
    "mismatch_growth_rates": ("mismatch", "growth_rates"),
    "mismatch_window_factor": ("mismatch", "window_factor"),
    "mismatch_required_window_s": ("mismatch", "required_window_s"),
    "integrator_state": ("integrator", "state"),
    "integrator_period": ("integrator", "period_s"),
    "integrator_rule": ("integrator", "rule"),
    "has_lmi_region": ("lmi_region", "has_region"),
    "region_decay": ("lmi_region", "decay"),
    "region_sector_half_angle_deg": ("lmi_region", "sector_half_angle_deg"),
    "envelope_id": ("envelope", "name"),
    "envelope_sha256": ("envelope", "sha256"),
}

#: The message's values of the optional ``mismatch`` leaves when a design has none.
_ABSENT_MISMATCH: dict[str, Any] = {
    "plant_modes": [],
    "gain_modes": [],
    "growth_rates": [],
    "window_factor": 0.0,
    "required_window_s": 0.0,
}

#: The message's values of the optional integrator, LMI region and envelope leaves when absent.
_ABSENT_OPTIONAL: dict[str, dict[str, Any]] = {
    "integrator": {"state": "", "period_s": 0.0, "rule": ""},
    "lmi_region": {"decay": 0.0, "sector_half_angle_deg": 0.0},
    "envelope": {"name": "", "sha256": ""},
}


def gain_set_message_fields(design: Design) -> dict[str, Any]:
    """The fairsep_msgs/GainSet fields (all but header and operating point) of a certified design.

    Raises:
        DesignError: the design is not certified.
    """
    mapping = design_to_dict(design)
    mapping.setdefault("mismatch", _ABSENT_MISMATCH)
    for key, absent in _ABSENT_OPTIONAL.items():
        mapping[key] = {"has_region": key in mapping, **mapping.get(key, absent)}
    fields: dict[str, Any] = {}
    for field_name, path in GAIN_SET_MESSAGE_FIELDS.items():
        value: Any = mapping
        for key in path:
            value = value[key]
        if isinstance(value, dict):  # K: mode name -> K_j, stacked mode-major
            value = [v for name in mapping["mode_names"] for v in value[name]]
        fields[field_name] = value
    return fields
