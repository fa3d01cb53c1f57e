"""Gains YAML: a certified design as a ROS 2 parameter file for the controller node.

Layout (docs/CONTRACTS.md)::

    /**:                     # any node name: works with `-r __node:=ctrl2` too
      ros__parameters:
        gain_set:
          id: ...            # content hash, re-checked on load
          status: certified
          K: {<mode>: [row-major m x n], ...}
          P: [row-major n x n]
          ...

Floats are written with Python's shortest round-trip repr, so a file loads back to the same
numbers bit for bit. Lists are never empty (ROS parameters cannot type an empty list), which is
why only certified designs (they always have checks) can be written.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt
import yaml

from fairsep_common.design import Check, Design, Disk, SolverInfo, design_id
from fairsep_common.errors import DesignError, GainFileError

__all__ = ["NODE_NAME", "design_to_parameters", "load_gains_yaml", "write_gains_yaml"]

FloatArray = npt.NDArray[np.float64]

#: Node name under which the parameters are filed: the wildcard, so the file is read by the
#: controller whatever it is named (``-r __node:=...``). Files keyed by a node name (e.g. the
#: former ``controller:``) still load.
NODE_NAME = "/**"


def _floats(matrix: FloatArray) -> list[float]:
    return [float(value) for value in np.asarray(matrix, dtype=np.float64).ravel(order="C")]


def design_to_parameters(design: Design) -> dict[str, Any]:
    """The ``gain_set`` parameter mapping of a certified design.

    Raises:
        GainFileError: when the design is not certified (it must never be flown).
    """
    if design.status != "certified" or design.P is None or design.W is None:
        raise GainFileError(
            f"refusing to write a {design.status} design: only certified designs are written"
        )
    region = design.region
    return {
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


def write_gains_yaml(
    design: Design, path: str | os.PathLike[str], node_name: str = NODE_NAME
) -> None:
    """Write a certified design as a ROS 2 parameter file (atomically: temp file + rename).

    Args:
        design: a certified design.
        path: the file to write.
        node_name: the node the parameters are filed under (default ``/**``: any node).

    Raises:
        GainFileError: the design is not certified, or the file cannot be written.
    """
    document = {node_name: {"ros__parameters": {"gain_set": design_to_parameters(design)}}}
    target = Path(path)
    header = (
        f"# fairsep gain set {design.id}: theorem {design.theorem}, plant {design.plant}.\n"
        "# ROS 2 parameter file of the controller node; u = K_j x, matrices row-major.\n"
    )
    text = header + yaml.safe_dump(document, sort_keys=False, default_flow_style=None, width=100)
    try:
        directory = target.parent if str(target.parent) else Path(".")
        descriptor, temporary = tempfile.mkstemp(prefix=f".{target.name}.", dir=directory)
        with os.fdopen(descriptor, "w", encoding="utf-8") as handle:
            handle.write(text)
        os.replace(temporary, target)
    except OSError as error:
        raise GainFileError(f"cannot write gains file {target}: {error}") from error


def _get(mapping: Any, key: str, where: str) -> Any:
    if not isinstance(mapping, dict) or key not in mapping:
        raise GainFileError(f"{where}: missing key {key!r}")
    return mapping[key]


def _matrix(values: Any, rows: int, cols: int, where: str) -> FloatArray:
    try:
        array = np.array(values, dtype=np.float64)
    except (TypeError, ValueError) as error:
        raise GainFileError(f"{where} is not a list of numbers") from error
    if array.shape != (rows * cols,) or not np.all(np.isfinite(array)):
        raise GainFileError(f"{where} must hold {rows * cols} finite numbers (row-major)")
    return array.reshape(rows, cols)


def _node_key(document: Any) -> str:
    """The node entry holding the gain set: ``/**`` if present, else the only entry that has one."""
    if not isinstance(document, dict) or NODE_NAME in document:
        return NODE_NAME
    holders = [
        str(key)
        for key, value in document.items()
        if isinstance(value, dict)
        and isinstance(value.get("ros__parameters"), dict)
        and "gain_set" in value["ros__parameters"]
    ]
    return holders[0] if len(holders) == 1 else NODE_NAME


def load_gains_yaml(path: str | os.PathLike[str]) -> Design:
    """Load a gains file written by :func:`write_gains_yaml` back into a :class:`Design`.

    Raises:
        GainFileError: unreadable, malformed, not certified, or its id does not match its
            contents (the file was edited).
    """
    source = Path(path)
    try:
        document = yaml.safe_load(source.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as error:
        raise GainFileError(f"cannot read gains file {source}: {error}") from error
    where = str(source)
    node = _get(document, _node_key(document), where)
    gain_set = _get(_get(node, "ros__parameters", where), "gain_set", where)
    try:
        n = int(_get(gain_set, "n_states", where))
        m = int(_get(gain_set, "n_inputs", where))
        mode_names = tuple(str(name) for name in _get(gain_set, "mode_names", where))
        K_map = _get(gain_set, "K", where)
        gains = {
            name: _matrix(_get(K_map, name, f"{where} K"), m, n, f"{where} K.{name}")
            for name in mode_names
        }
        P = _matrix(_get(gain_set, "P", where), n, n, f"{where} P")
        W = _matrix(_get(gain_set, "W", where), n, n, f"{where} W")
        region_map = _get(gain_set, "region", where)
        region = (
            Disk(float(_get(region_map, "d", where)), float(_get(region_map, "r", where)))
            if bool(_get(region_map, "has_region", where))
            else None
        )
        u_max = float(_get(gain_set, "u_max", where))
        solver_map = _get(gain_set, "solver", where)
        checks_map = _get(gain_set, "checks", where)
        names = list(_get(checks_map, "names", where))
        passed = list(_get(checks_map, "passed", where))
        margins = list(_get(checks_map, "margins", where))
        if not len(names) == len(passed) == len(margins):
            raise GainFileError(f"{where}: checks names/passed/margins differ in length")
        design = Design(
            status=str(_get(gain_set, "status", where)),
            mode_names=mode_names,
            gains=gains,
            P=P,
            W=W,
            region=region,
            decay_rate=float(_get(gain_set, "decay_rate", where)),
            u_max=None if u_max == 0.0 else u_max,
            theorem=str(_get(gain_set, "theorem", where)),
            formulation=str(_get(gain_set, "formulation", where)),
            plant=str(_get(gain_set, "plant", where)),
            state_order=tuple(str(s) for s in _get(gain_set, "state_order", where)),
            solver=SolverInfo(
                str(_get(solver_map, "name", where)),
                str(_get(solver_map, "status", where)),
                float(_get(solver_map, "solve_time_s", where)),
            ),
            checks=tuple(
                Check(str(name), bool(ok), float(margin))
                for name, ok, margin in zip(names, passed, margins, strict=True)
            ),
            id=str(_get(gain_set, "id", where)),
            message="loaded from " + where,
        )
    except GainFileError:
        raise
    except DesignError as error:
        raise GainFileError(f"{where}: {error}") from error
    except (TypeError, ValueError) as error:
        raise GainFileError(f"{where}: malformed gain set ({error})") from error
    if design.status != "certified":
        raise GainFileError(f"{where}: gain set status is {design.status!r}, not certified")
    if not all(check.passed for check in design.checks):
        raise GainFileError(f"{where}: gain set records failed checks")
    expected = design_id(design.gains, design.P, design.region, design.theorem)
    if expected != design.id:
        raise GainFileError(
            f"{where}: id {design.id} does not match the contents (hash {expected}); "
            "the file was edited after synthesis"
        )
    return design
