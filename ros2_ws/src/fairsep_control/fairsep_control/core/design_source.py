"""Where the controller's gains come from, and the independent re-check before flight.

ROS-free and solver-free (cvxpy is imported only when a design has to be synthesised). The
controller node hands over its ``gain_set.*`` parameters (from a gains file passed with
``--params-file``), a ``gains_file`` path and a design name; :func:`resolve_design` returns the
first source that is given, re-verified with :func:`fairsep_control.core.certificates.certify`
against the plant it names. Nothing uncertified leaves this module.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from fairsep_common.design import Design
from fairsep_common.errors import FairsepError
from fairsep_common.gains_file import PARAMETER_PREFIX, design_from_parameters, load_gains_yaml
from fairsep_common.plant import load_plant
from fairsep_control.core.certificates import certify
from fairsep_control.core.errors import FairsepControlError
from fairsep_control.core.requests import load_design_request

__all__ = ["DesignSourceError", "recheck", "resolve_design", "synthesise_named_design"]


class DesignSourceError(FairsepControlError):
    """No usable, certified design could be obtained; the message names the source and check."""


def recheck(design: Design) -> Design:
    """Re-run the independent certificate on the design's own plant; raise if any check fails.

    Raises:
        DesignSourceError: the plant cannot be loaded, or a check fails (named, with margin).
    """
    if design.status != "certified" or design.P is None or design.W is None:
        raise DesignSourceError(f"gain set {design.id}: status {design.status!r}, not certified")
    plant = load_plant(design.plant)
    region = None if design.region is None else (design.region.d, design.region.r)
    # decay_rate = 2 d is what the synthesis certified; u_max (if any) is re-checked on the
    # ellipsoid {x^T P x <= 1}; the x0 set is not stored, so its containment is not re-checked.
    # A certified mismatch window (docs/mismatch.md) is re-checked too.
    window = None if design.mismatch is None else design.mismatch.required_window_s
    checks = certify(
        plant,
        design.gains,
        design.P,
        design.W,
        region,
        0.5 * design.decay_rate,
        design.u_max,
        mismatch_window_s=window,
    )
    failed = [check for check in checks if not check.passed]
    if failed:
        worst = min(failed, key=lambda check: check.margin)
        raise DesignSourceError(
            f"gain set {design.id}: independent check {worst.name} fails"
            f" (margin {worst.margin:.3g}); {len(failed)} check(s) failed; refusing to fly it"
        )
    return design


def synthesise_named_design(design_name: str) -> Design:
    """Synthesise a named design (or design YAML) at start-up; the only path that loads cvxpy.

    Raises:
        DesignSourceError: the design is not certified.
        FairsepError: the request is malformed or cannot be posed.
    """
    request = load_design_request(design_name)
    # Lazy: only a controller started without gains needs the solver.
    from fairsep_control.core.synthesizer import synthesize_request  # noqa: PLC0415

    design = synthesize_request(request)
    if design.status != "certified":
        raise DesignSourceError(f"design {design_name!r} is {design.status}: {design.message}")
    return design


def resolve_design(
    parameters: Mapping[str, Any], gains_file: str, design_name: str
) -> tuple[Design, str]:
    """The design to fly and a description of where it came from.

    Args:
        parameters: the node's parameters (only ``gain_set.*`` entries are used).
        gains_file: path of a gains YAML, or "".
        design_name: named design (or design YAML) to synthesise when neither is given.

    Raises:
        DesignSourceError: the source is malformed, uncertified or fails the re-check.
    """
    try:
        if any(name.startswith(PARAMETER_PREFIX) for name in parameters):
            design, source = design_from_parameters(parameters), "gain_set parameters"
        elif gains_file:
            design, source = load_gains_yaml(gains_file), f"gains file {gains_file}"
        else:
            design = synthesise_named_design(design_name)
            source = f"synthesised design {design_name!r}"
        return recheck(design), source
    except DesignSourceError:
        raise
    except FairsepError as error:
        raise DesignSourceError(str(error)) from None
