"""Bounded inputs (ROS-free): what a path, a YAML document or a quoted value may cost at most.

Every file fairsep reads is small (a few kB of YAML, a bag of a flight), so a hostile or broken
input is refused by its kind and size before it is read, and by its expanded shape before it is
used:

- :func:`regular_file`: a path must be a regular file (a FIFO would block the reader forever, a
  device such as /dev/zero never ends); a symlink is followed, its target judged.
- :func:`check_yaml_tree`: a composed YAML document may expand to at most
  :data:`MAX_YAML_NODES` nodes (an alias "bomb" of nine nested aliases of nine expands to 10^9
  while its text is a few hundred bytes), and no sequence may be longer than
  :data:`MAX_YAML_SEQUENCE` items (the longest list the law can use).
- :func:`quote`: an error message shows at most :data:`QUOTE_CHARS` characters of a bad value.
- :func:`ros_domain_id`: ``ROS_DOMAIN_ID`` within what the middleware can open.
"""

from __future__ import annotations

import os
import reprlib
import stat
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import yaml

from fairsep_common.errors import FairsepError

__all__ = [
    "MAX_ROS_DOMAIN_ID",
    "MAX_YAML_NODES",
    "MAX_YAML_SEQUENCE",
    "QUOTE_CHARS",
    "BoundedInputError",
    "check_yaml_tree",
    "no_symlinks",
    "quote",
    "regular_file",
    "ros_domain_id",
]

#: Characters of a bad value an error message quotes (then "... (N characters)").
QUOTE_CHARS = 80
#: Nodes a YAML document may expand to, aliases counted at every use: the largest shipped
#: file (a trim schedule) has a few thousand.
MAX_YAML_NODES = 200_000
#: Items of the longest YAML sequence any loader accepts: the law flies n = 2 states and m = 1
#: input per mode, so K_j has 2 entries and P, W 4; the longest list a fairsep file holds is a
#: trim schedule's table (modes x Mach nodes x q nodes), far below this.
MAX_YAML_SEQUENCE = 10_000
#: Largest ROS domain id: Fast DDS computes its ports from the id and refuses above 232.
MAX_ROS_DOMAIN_ID = 232


class BoundedInputError(FairsepError):
    """An input is of the wrong kind or too large; the message names it."""


def quote(value: Any, limit: int = QUOTE_CHARS) -> str:
    """``repr(value)`` cut to about ``limit`` characters, never built in full: a long string is
    cut (its length said), a container's repr is made by :mod:`reprlib` (a few items per level).
    A short value reads exactly as its ``repr``."""
    if isinstance(value, str | bytes):
        text = repr(value[: limit + 1])
        if len(value) <= limit:
            return text
        return f"{text[:limit]}... ({len(value)} characters)"
    text = _REPR.repr(value)
    return text if len(text) <= limit else f"{text[:limit]}..."


_REPR = reprlib.Repr()
_REPR.maxstring = QUOTE_CHARS
_REPR.maxother = QUOTE_CHARS
_REPR.maxlist = _REPR.maxtuple = _REPR.maxdict = _REPR.maxset = 8
_REPR.maxlevel = 3


def _kind(mode: int) -> str:
    for test, name in (
        (stat.S_ISDIR, "a directory"),
        (stat.S_ISFIFO, "a FIFO (named pipe)"),
        (stat.S_ISCHR, "a character device"),
        (stat.S_ISBLK, "a block device"),
        (stat.S_ISSOCK, "a socket"),
    ):
        if test(mode):
            return name
    return "not a regular file"


def regular_file(
    path: str | os.PathLike[str],
    what: str,
    max_bytes: int | None = None,
    error_type: type[FairsepError] = BoundedInputError,
) -> Path:
    """``path`` if it is a regular file (a symlink's target judged) of at most ``max_bytes``.

    Judged with ``stat`` alone: nothing is opened, so a FIFO does not block and a device is
    not read.

    Raises:
        error_type: missing, unreadable, not a regular file (named: FIFO, device, ...) or too
            large.
    """
    source = Path(path)
    try:
        info = source.stat()
    except FileNotFoundError:
        raise error_type(f"{what} {source}: no such file") from None
    except OSError as error:
        raise error_type(f"cannot read {what} {source}: {error.strerror or error}") from None
    if not stat.S_ISREG(info.st_mode):
        raise error_type(f"{what} {source} is {_kind(info.st_mode)}, not a regular file")
    if max_bytes is not None and info.st_size > max_bytes:
        raise error_type(f"{what} {source}: {info.st_size} bytes exceeds {max_bytes} bytes")
    return source


def no_symlinks(
    directory: Path, what: str, error_type: type[FairsepError] = BoundedInputError
) -> None:
    """Refuse ``directory`` if it, or an entry in it, is a symlink: what is written there
    would land wherever the link points (outside the run)."""
    if directory.is_symlink():
        raise error_type(f"{what} {directory} is a symlink; refusing to write through it")
    if directory.is_dir():
        for entry in directory.iterdir():
            if entry.is_symlink():
                raise error_type(f"{what} {directory} holds a symlink {entry.name}; refusing")


def check_yaml_tree(
    root: yaml.Node | None,
    where: str,
    error_type: type[FairsepError] = BoundedInputError,
    max_nodes: int = MAX_YAML_NODES,
    max_sequence: int = MAX_YAML_SEQUENCE,
) -> None:
    """Refuse a composed YAML document that expands too far or holds too long a sequence.

    Walks the node graph once (iteratively; an aliased node's expanded size is computed once and
    counted at every use), before any Python object is constructed.

    Raises:
        error_type: more than ``max_nodes`` nodes once aliases are expanded, a recursive alias,
            or a sequence longer than ``max_sequence``.
    """
    if root is None:
        return
    sizes: dict[int, int] = {}
    on_path: set[int] = set()
    stack: list[tuple[yaml.Node, bool]] = [(root, False)]
    while stack:
        node, children_done = stack.pop()
        key = id(node)
        if children_done:
            on_path.discard(key)
            total = 1 + sum(sizes[id(child)] for child in _children(node))
            if total > max_nodes:
                raise error_type(
                    f"{where}: the YAML expands to more than {max_nodes} nodes (aliases"
                    " counted at every use); not a fairsep file"
                )
            sizes[key] = total
            continue
        if key in sizes:
            continue
        if key in on_path:
            raise error_type(f"{where}: a recursive YAML alias; not a fairsep file")
        if isinstance(node, yaml.SequenceNode) and len(node.value) > max_sequence:
            raise error_type(
                f"{where}: a list of {len(node.value)} items (line {node.start_mark.line + 1});"
                f" no fairsep list is longer than {max_sequence}"
            )
        on_path.add(key)
        stack.append((node, True))
        stack.extend((child, False) for child in _children(node) if id(child) not in sizes)


def _children(node: yaml.Node) -> list[yaml.Node]:
    if isinstance(node, yaml.SequenceNode):
        return list(node.value)
    if isinstance(node, yaml.MappingNode):
        return [item for pair in node.value for item in pair]
    return []


def ros_domain_id(
    environ: Mapping[str, str] = os.environ,
    error_type: type[FairsepError] = BoundedInputError,
) -> int | None:
    """``ROS_DOMAIN_ID`` as an int (None when unset or empty: the default domain).

    Raises:
        error_type: not an integer in 0..MAX_ROS_DOMAIN_ID.
    """
    raw = environ.get("ROS_DOMAIN_ID", "").strip()
    if not raw:
        return None
    if not raw.isdigit() or int(raw) > MAX_ROS_DOMAIN_ID:
        raise error_type(
            f"ROS_DOMAIN_ID={quote(raw)[1:-1] if len(raw) <= QUOTE_CHARS else quote(raw)}"
            f" is not a ROS domain id (an integer 0..{MAX_ROS_DOMAIN_ID})"
        )
    return int(raw)
