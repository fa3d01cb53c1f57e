"""Where the controller's gains come from, and the independent re-check before flight.

ROS-free. The controller node hands over its ``gain_set.*`` parameters (from a gains file passed
with ``--params-file``), a ``gains_file`` path and a design name; :func:`resolve_design` returns
the first source that is given, re-verified with :func:`fairsep_control.core.certificates.certify`
against the plant it names. Nothing uncertified leaves this module.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Mapping
from typing import Any

import numpy as np
import yaml

from fairsep_common.design import Design
from fairsep_common.errors import FairsepError
from fairsep_common.gains_file import NODE_NAME, load_gains_yaml
from fairsep_common.plant import load_plant
from fairsep_control.core.certificates import certify
from fairsep_control.core.errors import FairsepControlError
from fairsep_control.core.synthesis import load_design_request, synthesize_request

__all__ = ["DesignSourceError", "gain_set_fields", "recheck", "resolve_design"]

PARAMETER_PREFIX = "gain_set."


class DesignSourceError(FairsepControlError):
    """No usable, certified design could be obtained; the message names the source and check."""


def nest_parameters(flat: Mapping[str, Any]) -> dict[str, Any]:
    """``{"gain_set.K.with_fairing": [...]}`` -> ``{"K": {"with_fairing": [...]}}``."""
    nested: dict[str, Any] = {}
    for name, value in flat.items():
        if not name.startswith(PARAMETER_PREFIX):
            continue
        parts = name[len(PARAMETER_PREFIX) :].split(".")
        node = nested
        for part in parts[:-1]:
            node = node.setdefault(part, {})
        node[parts[-1]] = list(value) if isinstance(value, list | tuple) else value
    return nested


def _design_from_parameters(flat: Mapping[str, Any]) -> Design:
    """Parse ``gain_set.*`` parameters with the gains-file parser (one validation path)."""
    document = {NODE_NAME: {"ros__parameters": {"gain_set": nest_parameters(flat)}}}
    descriptor, path = tempfile.mkstemp(prefix="fairsep-gains-", suffix=".yaml")
    try:
        with os.fdopen(descriptor, "w", encoding="utf-8") as handle:
            yaml.safe_dump(document, handle)
        return load_gains_yaml(path)
    finally:
        os.unlink(path)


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
    checks = certify(
        plant, design.gains, design.P, design.W, region, 0.5 * design.decay_rate, design.u_max
    )
    failed = [check for check in checks if not check.passed]
    if failed:
        worst = min(failed, key=lambda check: check.margin)
        raise DesignSourceError(
            f"gain set {design.id}: independent check {worst.name} fails"
            f" (margin {worst.margin:.3g}); {len(failed)} check(s) failed; refusing to fly it"
        )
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
            design, source = _design_from_parameters(parameters), "gain_set parameters"
        elif gains_file:
            design, source = load_gains_yaml(gains_file), f"gains file {gains_file}"
        else:
            design = synthesize_request(load_design_request(design_name))
            source = f"synthesised design {design_name!r}"
            if design.status != "certified":
                raise DesignSourceError(
                    f"design {design_name!r} is {design.status}: {design.message}"
                )
        return recheck(design), source
    except DesignSourceError:
        raise
    except FairsepError as error:
        raise DesignSourceError(str(error)) from None


def _flat(matrix: Any) -> list[float]:
    return [float(v) for v in np.asarray(matrix, dtype=np.float64).ravel(order="C")]


def gain_set_fields(design: Design) -> dict[str, Any]:
    """The fairsep_msgs/GainSet fields (except header and operating point) of a design."""
    assert design.P is not None and design.W is not None
    gains = [design.gains[name] for name in design.mode_names]
    return {
        "id": design.id,
        "mode_names": list(design.mode_names),
        "state_order": list(design.state_order),
        "n_states": int(design.P.shape[0]),
        "n_inputs": int(gains[0].shape[0]),
        "gains": [v for K in gains for v in _flat(K)],
        "p": _flat(design.P),
        "w": _flat(design.W),
        "has_region": design.region is not None,
        "region_d": 0.0 if design.region is None else float(design.region.d),
        "region_r": 0.0 if design.region is None else float(design.region.r),
        "decay_rate": float(design.decay_rate),
        "u_max": 0.0 if design.u_max is None else float(design.u_max),
        "theorem": design.theorem,
        "formulation": design.formulation,
        "plant": design.plant,
        "solver": design.solver.name,
        "solver_status": design.solver.status,
        "solve_time": float(design.solver.solve_time_s),
        "status": design.status,
        "check_names": [check.name for check in design.checks],
        "check_passed": [bool(check.passed) for check in design.checks],
        "check_margins": [float(check.margin) for check in design.checks],
    }
