"""Design requests: what a synthesis is asked for, and the designs shipped as package data.

Solver-free (no cvxpy): the scenario runner and the controller node read design requests (e.g.
the plant a design is made for) without loading the solver. A request is synthesised by
:func:`fairsep_control.core.synthesizer.synthesize_request`.

Design YAML (``fairsep_control/data/designs/<name>.yaml`` or any file)::

    name: default
    plant: paper-3.2            # preset or plant YAML
    theorem: 4-corrected        # 1, 2, 3, 4, 4-corrected
    disk: {d: 0.5, r: 2.0}      # pole region C(d, r) [1/s] (region theorems)
    objective: min-gain         # feasibility, min-gain, max-decay
    u_max_rad: 0.30             # elevator limit [rad] guaranteed from every x0 of x0_set
    x0_set: [[omega_z, alpha], ...]
    solver: CLARABEL            # or SCS
    max_gain_norm: 5.0          # ||K_j|| bound (max-decay without u_max)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

from fairsep_common.design import Disk
from fairsep_common.errors import DesignError
from fairsep_common.yaml_files import parse_yaml, read_yaml
from fairsep_control.core.errors import SynthesisError

__all__ = [
    "ENVELOPE_FORMULATION",
    "PAPER_DISK_DESIGN",
    "SAME_AS_KEY",
    "DesignRequest",
    "EnvelopeDesignRequest",
    "default_design_request",
    "design_request_from_mapping",
    "load_design_request",
    "load_named_request",
    "paper_disk_design_request",
]

#: The ``formulation`` key of an envelope-robust design YAML (docs/synthesis.md).
ENVELOPE_FORMULATION = "envelope-robust"


@dataclass(frozen=True)
class DesignRequest:
    """Everything a synthesis needs, as read from a design YAML or the CLI.

    Attributes:
        plant: preset name or plant YAML path.
        theorem: one of :data:`fairsep_control.core.lmis.THEOREMS`.
        disk: pole region or None.
        objective: one of :data:`fairsep_control.core.lmis.OBJECTIVES`.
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


@dataclass(frozen=True)
class EnvelopeDesignRequest:
    """An envelope-robust design (docs/synthesis.md, "Envelope-robust design").

    Design YAML::

        name: envelope-robust
        formulation: envelope-robust
        envelope: envelope-3000       # data/envelopes/<name>.yaml or a vertex file
        integral_action: true         # augment with alpha_integral = int (alpha - alpha0) dt
        region: {decay: 1.0, sector_half_angle_deg: 45.0}   # Re < -decay [1/s], zeta >= cos
        mismatch_window_s: 0.15       # both mismatched directions certified for tau
        objective: min-gain
        u_max_rad: 0.30
        x0_set: [[omega_z, alpha], ...]   # the integrator starts at 0

    Attributes:
        envelope: shipped envelope name or vertex file.
        integral_action: augment the state with the integral of alpha.
        decay: a [1/s]: every pole has Re < -a, V decays like exp(-2 a t).
        sector_half_angle_deg: theta [deg]: damping ratio >= cos(theta).
        mismatch_window_s: tau [s] or None.
        objective: ``min-gain``.
        u_max: elevator limit [rad] or None; x0_set: its initial states (SI).
        name: the design's name.
    """

    envelope: str
    integral_action: bool
    decay: float
    sector_half_angle_deg: float
    mismatch_window_s: float | None = None
    objective: str = "min-gain"
    u_max: float | None = None
    x0_set: tuple[tuple[float, ...], ...] = field(default_factory=tuple)
    name: str = ""

    @property
    def plant(self) -> str:
        """What the design is made for (the envelope, not a plant preset)."""
        return f"envelope:{self.envelope}"


#: The key of a shipped design YAML that names another shipped design as its content
#: (``default.yaml``: ``same_as: envelope-robust``), so the numbers have one home.
SAME_AS_KEY = "same_as"


def _shipped_mapping(spec: str) -> tuple[Any, str]:
    resource = resources.files("fairsep_control").joinpath("data", "designs", f"{spec}.yaml")
    if not resource.is_file():
        raise SynthesisError(f"design {spec!r} is neither a named design nor a readable file")
    origin = f"design {spec}"
    return parse_yaml(resource.read_text(encoding="utf-8"), origin, SynthesisError), origin


def _named_mapping(spec: str) -> tuple[Any, str]:
    """The parsed YAML of a named design or a design file, and where it came from.

    A shipped design of the form ``{name, description, same_as: OTHER}`` is OTHER's mapping
    under its own name (one level: OTHER must not be an alias itself).
    """
    path = Path(spec)
    if path.is_file():
        return read_yaml(path, SynthesisError, "design YAML"), str(path)
    data, origin = _shipped_mapping(spec)
    if isinstance(data, dict) and SAME_AS_KEY in data:
        unknown = set(data) - {"name", "description", SAME_AS_KEY}
        if unknown:
            raise SynthesisError(f"{origin}: an alias takes no other keys, got {sorted(unknown)}")
        target = str(data[SAME_AS_KEY])
        content, _ = _shipped_mapping(target)
        if not isinstance(content, dict) or SAME_AS_KEY in content:
            raise SynthesisError(f"{origin}: same_as {target!r} must be a design, not an alias")
        return {**content, "name": str(data.get("name", spec))}, f"{origin} (same as {target})"
    return data, origin


def load_named_request(spec: str) -> DesignRequest | EnvelopeDesignRequest:
    """A named design or design file of either formulation (paper theorems or envelope-robust).

    Raises:
        SynthesisError: unknown name, unreadable file or malformed keys.
    """
    data, origin = _named_mapping(spec)
    if isinstance(data, dict) and data.get("formulation") == ENVELOPE_FORMULATION:
        return envelope_request_from_mapping(data, origin, spec)
    return design_request_from_mapping(data, origin, spec)


def envelope_request_from_mapping(data: Any, origin: str, spec: str = "") -> EnvelopeDesignRequest:
    """The request of a parsed envelope-robust design YAML (keys: :class:`EnvelopeDesignRequest`).

    Raises:
        SynthesisError: unknown or missing keys, or malformed values (named).
    """
    if not isinstance(data, dict):
        raise SynthesisError(f"{origin}: expected a mapping")
    allowed = {
        "name",
        "formulation",
        "description",
        "envelope",
        "integral_action",
        "region",
        "mismatch_window_s",
        "objective",
        "u_max_rad",
        "x0_set",
    }
    unknown = set(data) - allowed
    if unknown:
        raise SynthesisError(f"{origin}: unknown keys {sorted(unknown)}")
    try:
        region = data["region"]
        if not isinstance(region, dict):
            raise SynthesisError(
                f"{origin}: region must be a mapping {{decay, sector_half_angle_deg}}"
            )
        decay = _positive(region, "decay", origin)
        theta = _positive(region, "sector_half_angle_deg", origin)
        if decay is None or theta is None or not theta < 90.0:
            raise SynthesisError(
                f"{origin}: region needs decay > 0 and 0 < sector_half_angle_deg < 90"
            )
        integral = data.get("integral_action", False)
        if not isinstance(integral, bool):
            raise SynthesisError(f"{origin}: integral_action must be true or false")
        objective = str(data.get("objective", "min-gain"))
        if objective != "min-gain":
            raise SynthesisError(f"{origin}: objective must be min-gain, got {objective!r}")
        x0_set = tuple(tuple(float(v) for v in x0) for x0 in data.get("x0_set") or [])
        if not all(math.isfinite(v) for x0 in x0_set for v in x0):
            raise SynthesisError(f"{origin}: x0_set must hold finite numbers")
        u_max = _positive(data, "u_max_rad", origin)
        if u_max is not None and (not x0_set or not all(any(x0) for x0 in x0_set)):
            raise SynthesisError(f"{origin}: u_max_rad needs a non-empty x0_set of non-zero states")
        return EnvelopeDesignRequest(
            envelope=str(data["envelope"]),
            integral_action=integral,
            decay=decay,
            sector_half_angle_deg=theta,
            mismatch_window_s=_positive(data, "mismatch_window_s", origin),
            objective=objective,
            u_max=u_max,
            x0_set=x0_set,
            name=str(data.get("name", spec)),
        )
    except KeyError as error:
        raise SynthesisError(f"{origin}: missing key {error}") from None
    except (TypeError, ValueError, OverflowError, AttributeError) as error:
        raise SynthesisError(f"{origin}: malformed design ({error})") from None


def load_design_request(spec: str) -> DesignRequest:
    """Load a named design (``default``: package data ``data/designs/default.yaml``) or a file.

    Only the paper-theorem formulation; an envelope-robust design is refused with a message
    (:func:`load_named_request` reads both, as the controller and ``synthesize`` do).

    Raises:
        SynthesisError: unknown name, unreadable file or malformed keys.
    """
    data, origin = _named_mapping(spec)
    return design_request_from_mapping(data, origin, spec)


def _positive(data: dict[str, Any], key: str, origin: str) -> float | None:
    value = data.get(key)
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise SynthesisError(f"{origin}: {key} must be a number, got {value!r}")
    if not (math.isfinite(value) and value > 0.0):
        raise SynthesisError(f"{origin}: {key} must be finite and > 0, got {value!r}")
    return float(value)


def design_request_from_mapping(data: Any, origin: str, spec: str = "") -> DesignRequest:
    """The request of a parsed design YAML (keys as in ``data/designs/default.yaml``).

    Raises:
        SynthesisError: not a mapping, unknown or missing keys, or malformed values (named).
    """
    if not isinstance(data, dict):
        raise SynthesisError(f"{origin}: expected a mapping")
    if data.get("formulation") == ENVELOPE_FORMULATION:
        raise SynthesisError(
            f"{origin}: an envelope-robust design (formulation {ENVELOPE_FORMULATION}), not a"
            " paper-theorem request: give it with --design NAME (synthesize, the controller's"
            " design parameter, a campaign's case.design), not theorem options"
        )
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
        if not all(math.isfinite(v) for x0 in x0_set for v in x0):
            raise SynthesisError(f"{origin}: x0_set must hold finite numbers")
        return DesignRequest(
            plant=str(data["plant"]),
            theorem=str(data["theorem"]),
            disk=disk,
            objective=str(data.get("objective", "feasibility")),
            u_max=_positive(data, "u_max_rad", origin),
            x0_set=x0_set,
            solver=str(data.get("solver", "CLARABEL")).upper(),
            max_gain_norm=_positive(data, "max_gain_norm", origin),
            name=str(data.get("name", spec)),
        )
    except KeyError as error:
        raise SynthesisError(f"{origin}: missing key {error}") from None
    except (TypeError, ValueError, OverflowError) as error:
        raise SynthesisError(f"{origin}: malformed design ({error})") from None
    except DesignError as error:
        raise SynthesisError(f"{origin}: disk: {error}") from None


#: The paper-theorem design the flight stack flew before the envelope-robust default: the
#: paper-3.2 plant with corrected Theorem 4 in the disk C(0.5, 2) (``data/designs``).
PAPER_DISK_DESIGN = "paper-3.2-disk"


def default_design_request() -> DesignRequest | EnvelopeDesignRequest:
    """The flight stack's default design (package data ``data/designs/default.yaml``)."""
    return load_named_request("default")


def paper_disk_design_request() -> DesignRequest:
    """The paper-theorem design :data:`PAPER_DISK_DESIGN` (corrected Theorem 4, disk)."""
    return load_design_request(PAPER_DISK_DESIGN)
