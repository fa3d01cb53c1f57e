"""Parameter declaration the way ``ros2 param`` users expect it.

Every fairsep node declares each parameter with a descriptor (a description with units, a range
where one exists, read-only where a change cannot take effect after start-up) and refuses, at
start-up, overrides that name no declared parameter: a typo such as ``u_limt_rad:=0.1`` would
otherwise be accepted in silence and the default flown.
"""

from __future__ import annotations

import difflib
import re
import sys
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
from rclpy.node import Node

from fairsep_common.errors import FairsepError
from fairsep_common.yaml_files import check_params_file

__all__ = [
    "READ_ONLY_NOTE",
    "ParameterError",
    "declare",
    "declare_overrides",
    "descriptor",
    "flatten",
    "init_or_refuse",
    "is_overridden",
    "params_files",
    "refuse_unknown_parameters",
    "unknown_parameter_message",
]

#: What a read-only parameter's descriptor says about changing it.
READ_ONLY_NOTE = "read-only: fixed at start-up (restart the node with a new value)"


class ParameterError(FairsepError, ValueError):
    """A parameter given to a node is unknown or has a value the node cannot use."""


def descriptor(
    description: str,
    *,
    read_only: bool = True,
    floating_range: tuple[float, float] | None = None,
    integer_range: tuple[int, int] | None = None,
    constraints: str = "",
) -> ParameterDescriptor:
    """A ParameterDescriptor (what ``ros2 param describe`` shows).

    Args:
        description: what the parameter means, with its unit.
        read_only: True where a change after start-up could not take effect.
        floating_range: inclusive (from, to) of a double parameter.
        integer_range: inclusive (from, to) of an integer parameter.
        constraints: further constraints in words (shown as "Constraints").
    """
    notes = [text for text in (constraints, READ_ONLY_NOTE if read_only else "") if text]
    result = ParameterDescriptor(
        description=description,
        read_only=read_only,
        additional_constraints="; ".join(notes),
    )
    if floating_range is not None:
        result.floating_point_range = [
            FloatingPointRange(
                from_value=float(floating_range[0]), to_value=float(floating_range[1]), step=0.0
            )
        ]
    if integer_range is not None:
        result.integer_range = [
            IntegerRange(from_value=int(integer_range[0]), to_value=int(integer_range[1]), step=1)
        ]
    return result


def declare(node: Node, name: str, default: Any, description: ParameterDescriptor) -> Any:
    """Declare ``name`` with its default and descriptor; return its (possibly overridden) value.

    Raises:
        ParameterError: the override has the wrong type or lies outside the declared range.
    """
    try:
        value = node.declare_parameter(name, default, description).value
    except Exception as error:  # rclpy's InvalidParameter{Type,Value}Exception
        if type(error).__name__.startswith("InvalidParameter"):
            raise ParameterError(f"parameter {name!r}: {error}") from None
        raise
    if value is None and isinstance(default, list | tuple):
        return []  # an override of ``[]``: the ROS parser cannot type an empty list (NOT_SET)
    return value


def unknown_parameter_message(unknown: Iterable[str], known: Iterable[str]) -> str:
    """One line naming the unknown parameters, each with the nearest known name (if any)."""
    candidates = sorted(set(known))
    parts = []
    for name in sorted(unknown):
        close = difflib.get_close_matches(name, candidates, n=1)
        parts.append(f"{name!r} (did you mean {close[0]!r}?)" if close else repr(name))
    return f"unknown parameter(s) {', '.join(parts)}; known: {', '.join(candidates)}"


def _overrides(node: Node) -> list[str]:
    """Names of the parameter overrides the node was started with (-p, --params-file, options).

    rclpy keeps them in ``Node._parameter_overrides`` (present since Dashing); there is no
    public accessor, and a node created without ``automatically_declare_parameters_from_overrides``
    silently ignores every override it does not declare.
    """
    return list(getattr(node, "_parameter_overrides", {}))


def init_or_refuse(args: Sequence[str] | None, **init_options: Any) -> None:
    """``rclpy.init`` that turns rcl's refusal of the arguments into a one-line ParameterError.

    rcl parses ``--params-file`` and ``-p`` while initialising, so a params file it cannot read
    (a string among the numbers of ``K``, a typo in the YAML) raises ``RCLError`` from
    ``rclpy.init``, before any node exists (not a traceback).

    Every ``--params-file`` is judged first (:func:`~fairsep_common.yaml_files.check_params_file`):
    a FIFO would block rcl's parser forever, a huge list keep it busy for minutes.

    Raises:
        ParameterError: a params file was refused, or rcl refused the arguments; the message
            keeps rcl's reason, without its source locations.
    """
    import rclpy  # noqa: PLC0415 - this module's other helpers need only a Node

    for path in params_files(sys.argv if args is None else args):
        try:
            check_params_file(path, ParameterError)
        except ParameterError as error:
            raise ParameterError(f"the ROS arguments were refused: {error}") from None
    try:
        rclpy.init(args=None if args is None else list(args), **init_options)
    except Exception as error:  # rclpy._rclpy_pybind11.RCLError has no public name
        if type(error).__name__ != "RCLError":
            raise
        reason = str(error).replace("failed to initialize rcl: ", "")
        reason = re.sub(r", at [^,]*:\d+", "", reason).strip()
        raise ParameterError(f"the ROS arguments were refused: {reason}") from None


def is_overridden(node: Node, name: str) -> bool:
    """True when the node was started with a value for ``name`` (-p, --params-file, options)."""
    return name in _overrides(node)


def params_files(arguments: Iterable[str] | None) -> tuple[str, ...]:
    """The ``--params-file`` paths among the ROS arguments of a command line (or cli_args).

    Only arguments inside ``--ros-args`` ... (``--`` ends them) count, as for rcl. A node cannot
    ask rclpy which files it was given, so the controller reads them from its own command line to
    refuse a params file that carries no gain set.
    """
    files: list[str] = []
    inside = False
    items = list(arguments or [])
    for index, item in enumerate(items):
        if item == "--ros-args":
            inside = True
        elif item == "--":
            inside = False
        elif inside and item == "--params-file" and index + 1 < len(items):
            files.append(items[index + 1])
    return tuple(files)


def declare_overrides(node: Node, prefix: str, description: ParameterDescriptor) -> dict[str, Any]:
    """Declare every override whose name starts with ``prefix``; return {name: value}.

    For parameter families whose names depend on the data (the controller's ``gain_set.*``:
    one ``gain_set.K.<mode>`` per mode). Each gets a copy of ``description``.
    """
    values: dict[str, Any] = {}
    for name in _overrides(node):
        if name.startswith(prefix) and not node.has_parameter(name):
            override = node._parameter_overrides[name]
            copy = ParameterDescriptor()
            copy.description = description.description
            copy.read_only = description.read_only
            copy.additional_constraints = description.additional_constraints
            copy.dynamic_typing = True  # the family mixes types (strings, numbers, lists)
            values[name] = node.declare_parameter(name, override.value, copy).value
    return values


def flatten(mapping: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    """``{"K": {"a": [1.0]}}`` -> ``{"K.a": [1.0]}`` (the dotted names of a parameter file)."""
    flat: dict[str, Any] = {}
    for key, value in mapping.items():
        if isinstance(value, Mapping):
            flat.update(flatten(value, f"{prefix}{key}."))
        else:
            flat[f"{prefix}{key}"] = value
    return flat


def refuse_unknown_parameters(node: Node, *, allowed_prefixes: tuple[str, ...] = ()) -> None:
    """Raise if an override names no declared parameter (call after declaring every parameter).

    Args:
        node: the node, with all its parameters declared.
        allowed_prefixes: names starting with one of these are checked elsewhere (e.g. the
            controller's ``gain_set.*``, validated against the gains file layout).

    Raises:
        ParameterError: one line naming every unknown parameter and the nearest known name.
    """
    declared = set(node.list_parameters([], 0).names)
    unknown = [
        name
        for name in _overrides(node)
        if name not in declared and not name.startswith(allowed_prefixes or ("\0",))
    ]
    if unknown:
        known = [name for name in declared if not name.startswith(allowed_prefixes or ("\0",))]
        raise ParameterError(f"{node.get_name()}: {unknown_parameter_message(unknown, known)}")
