"""Gains YAML and ``gain_set.*`` parameters: a certified design for the controller node.

Both are the one serialisation of :mod:`fairsep_common.design` (:func:`design_to_dict`), placed
as a ROS 2 parameter file (docs/CONTRACTS.md)::

    /**:                     # any node name: works with `-r __node:=ctrl2` too
      ros__parameters:
        gain_set:
          id: ...            # content hash, re-checked on load
          status: certified
          K: {<mode>: [row-major m x n], ...}
          P: [row-major n x n]
          ...

ROS reads that file into the node's parameters ``gain_set.id``, ``gain_set.K.<mode>``, ...;
:func:`design_from_parameters` nests them back into the mapping and parses it directly (the file
is parsed once, by ROS). Floats are written with Python's shortest round-trip repr, so a file
loads back to the same numbers bit for bit.
"""

from __future__ import annotations

import array
import os
import tempfile
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import yaml

from fairsep_common.design import Design, design_from_dict, design_to_dict
from fairsep_common.errors import DesignError, GainFileError
from fairsep_common.yaml_files import read_yaml

__all__ = [
    "NODE_NAME",
    "PARAMETER_PREFIX",
    "design_from_parameters",
    "design_to_parameters",
    "load_gains_yaml",
    "nest_parameters",
    "write_gains_yaml",
]

#: Node name under which the parameters are filed: the wildcard, so the file is read by the
#: controller whatever it is named (``-r __node:=...``). Files keyed by a node name (e.g. the
#: former ``controller:``) still load.
NODE_NAME = "/**"
#: Prefix of the node's gain set parameters.
PARAMETER_PREFIX = "gain_set."

#: What the parameters are called in error messages.
_PARAMETERS = "gain_set parameters"


def _flatten(mapping: Mapping[str, Any], prefix: str, flat: dict[str, Any]) -> dict[str, Any]:
    for key, value in mapping.items():
        if isinstance(value, Mapping):
            _flatten(value, f"{prefix}{key}.", flat)
        else:
            flat[prefix + key] = value
    return flat


def design_to_parameters(design: Design) -> dict[str, Any]:
    """The ``gain_set.*`` parameters of a certified design (``{"gain_set.K.<mode>": [...]}``).

    Raises:
        GainFileError: when the design is not certified (it must never be flown).
    """
    try:
        return _flatten(design_to_dict(design), PARAMETER_PREFIX, {})
    except DesignError as error:
        raise GainFileError(str(error)) from None


def nest_parameters(flat: Mapping[str, Any]) -> dict[str, Any]:
    """``{"gain_set.K.with_fairing": [...]}`` -> ``{"K": {"with_fairing": [...]}}``.

    Names without the ``gain_set.`` prefix are ignored; array values (list, tuple, array.array)
    become lists.
    """
    nested: dict[str, Any] = {}
    for name, value in flat.items():
        if not name.startswith(PARAMETER_PREFIX):
            continue
        parts = name[len(PARAMETER_PREFIX) :].split(".")
        node = nested
        for part in parts[:-1]:
            child = node.setdefault(part, {})
            if not isinstance(child, dict):
                raise GainFileError(f"{_PARAMETERS}: {name!r} nests under a value, not a mapping")
            node = child
        if isinstance(node.get(parts[-1]), dict):
            raise GainFileError(f"{_PARAMETERS}: {name!r} is a mapping of further parameters")
        node[parts[-1]] = list(value) if isinstance(value, list | tuple | array.array) else value
    return nested


def design_from_parameters(flat: Mapping[str, Any], where: str = _PARAMETERS) -> Design:
    """The certified design of a node's ``gain_set.*`` parameters (other names are ignored).

    Args:
        flat: the node's parameters.
        where: what they came from, for the error messages (e.g. the params file).

    Raises:
        GainFileError: malformed, not certified, or its id does not match its contents.
    """
    try:
        return design_from_dict(nest_parameters(flat), where)
    except DesignError as error:
        raise GainFileError(str(error)) from None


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
    try:
        gain_set = design_to_dict(design)
    except DesignError as error:
        raise GainFileError(str(error)) from None
    document = {node_name: {"ros__parameters": {"gain_set": gain_set}}}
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
    document = read_yaml(source, GainFileError, "gains file")
    where = str(source)
    node = _get(document, _node_key(document), where)
    gain_set = _get(_get(node, "ros__parameters", where), "gain_set", where)
    try:
        return design_from_dict(gain_set, where)
    except DesignError as error:
        raise GainFileError(str(error)) from None
