"""Reading a YAML file without a traceback: every failure becomes the caller's FairsepError.

Every fairsep YAML loader (plant, scenario, design request, gains file, bag metadata) reads
through :func:`read_yaml` / :func:`parse_yaml`, so a binary file, a file that is not UTF-8, a
YAML syntax error or a pathologically nested document is reported as one line naming the file,
never as a ``UnicodeDecodeError`` or ``RecursionError`` traceback. Inputs
are bounded (:mod:`fairsep_common.bounded`): a path must be a regular file (a FIFO or a device
is refused by its kind, never opened) of at most :data:`MAX_YAML_BYTES`, and the composed
document may expand (aliases counted at every use) to at most
:data:`~fairsep_common.bounded.MAX_YAML_NODES` nodes with no list longer than
:data:`~fairsep_common.bounded.MAX_YAML_SEQUENCE`, judged before any value is built.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import yaml

from fairsep_common.bounded import check_yaml_tree, regular_file
from fairsep_common.errors import FairsepError

__all__ = [
    "MAX_PARAMS_FILE_BYTES",
    "MAX_PARAMS_FILE_ITEMS",
    "MAX_YAML_BYTES",
    "check_params_file",
    "parse_yaml",
    "read_text",
    "read_yaml",
]

#: Largest YAML file any loader reads [bytes]: the shipped files are at most a few tens of kB
#: (the law flies two states and one input); more is not a fairsep file.
MAX_YAML_BYTES = 4 * 1024 * 1024
#: Largest ROS params file (``--params-file``) a node accepts [bytes]: a gains file is ~3 kB.
MAX_PARAMS_FILE_BYTES = 256 * 1024
#: Most list items a params file may hold, judged on its raw text (item separators counted)
#: before any parser runs: rcl's own parser would otherwise take minutes over a K of 10^6.
MAX_PARAMS_FILE_ITEMS = 20_000
#: libyaml's parser when PyYAML was built with it (the same nodes and safe construction, about 4x
#: faster on the envelope files' ~50,000 nodes), else the pure-Python one.
_SAFE_LOADER: Any = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def parse_yaml(text: str, where: str, error_type: type[FairsepError]) -> Any:
    """``yaml.safe_load(text)`` of a bounded document, raising ``error_type`` (naming ``where``)
    on any failure (:func:`~fairsep_common.bounded.check_yaml_tree` before construction)."""
    try:
        loader = _SAFE_LOADER(text)
        try:
            node = loader.get_single_node()
            check_yaml_tree(node, where, error_type)
            return None if node is None else loader.construct_document(node)
        finally:
            loader.dispose()
    except yaml.YAMLError as error:
        detail = " ".join(str(error).split())
        raise error_type(f"{where}: not valid YAML ({detail})") from None
    except RecursionError:
        raise error_type(f"{where}: YAML nested too deeply") from None
    except (ValueError, TypeError, OverflowError) as error:  # e.g. a bad timestamp scalar
        raise error_type(f"{where}: not valid YAML ({error})") from None


def read_text(path: str | os.PathLike[str], what: str, error_type: type[FairsepError]) -> str:
    """The UTF-8 text of a bounded regular file (see :func:`read_yaml`), one line on failure."""
    source = regular_file(path, what, MAX_YAML_BYTES, error_type)
    try:
        raw = source.read_bytes()
    except OSError as error:
        raise error_type(f"cannot read {what} {source}: {error.strerror or error}") from None
    if b"\0" in raw:
        raise error_type(f"{source}: {what} is binary, not YAML text")
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as error:
        raise error_type(
            f"{source}: {what} is not UTF-8 text (byte {error.start}); not a YAML file"
        ) from None


def check_params_file(path: str | os.PathLike[str], error_type: type[FairsepError]) -> None:
    """Refuse a ``--params-file`` before rcl parses it: not a regular file, larger than
    :data:`MAX_PARAMS_FILE_BYTES`, more than :data:`MAX_PARAMS_FILE_ITEMS` list items (a
    cheap count of ``,`` and ``- `` first), or not a bounded YAML document.

    Raises:
        error_type: naming the file and what is wrong with it.
    """
    what = "params file"
    text = read_text(regular_file(path, what, MAX_PARAMS_FILE_BYTES, error_type), what, error_type)
    items = text.count(",") + text.count("- ")
    if items > MAX_PARAMS_FILE_ITEMS:
        raise error_type(
            f"{what} {path}: about {items} list items; a fairsep params file has fewer than"
            f" {MAX_PARAMS_FILE_ITEMS} (the law flies two states and one input per mode)"
        )
    parse_yaml(text, f"{what} {path}", error_type)


def read_yaml(
    path: str | os.PathLike[str], error_type: type[FairsepError], what: str = "YAML file"
) -> Any:
    """Read and parse a YAML file, raising ``error_type`` with one line naming it on failure.

    Args:
        path: the file.
        error_type: the loader's FairsepError subclass.
        what: what the file is, for the message (``plant YAML``, ``gains file``, ...).

    Raises:
        error_type: missing, unreadable, not a regular file (a FIFO, a device), larger than
            :data:`MAX_YAML_BYTES`, not UTF-8 text (e.g. a binary file), not valid YAML, or
            beyond the bounds of :func:`~fairsep_common.bounded.check_yaml_tree`.
    """
    return parse_yaml(read_text(path, what, error_type), str(Path(path)), error_type)
