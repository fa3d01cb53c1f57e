"""Reading a YAML file without a traceback: every failure becomes the caller's FairsepError.

Every fairsep YAML loader (plant, scenario, design request, gains file, bag metadata) reads
through :func:`read_yaml` / :func:`parse_yaml`, so a binary file, a file that is not UTF-8, a
YAML syntax error or a pathologically nested document is reported as one line naming the file,
never as a ``UnicodeDecodeError`` or ``RecursionError`` traceback (issue 14, finding 5).
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import yaml

from fairsep_common.errors import FairsepError

__all__ = ["MAX_YAML_BYTES", "parse_yaml", "read_yaml"]

#: Largest YAML file any loader reads [bytes]: the shipped files are a few kB, a gains file of a
#: large plant a few hundred; more is not a fairsep file.
MAX_YAML_BYTES = 16 * 1024 * 1024


def parse_yaml(text: str, where: str, error_type: type[FairsepError]) -> Any:
    """``yaml.safe_load(text)``, raising ``error_type`` (naming ``where``) on any failure."""
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as error:
        detail = " ".join(str(error).split())
        raise error_type(f"{where}: not valid YAML ({detail})") from None
    except RecursionError:
        raise error_type(f"{where}: YAML nested too deeply") from None
    except (ValueError, TypeError, OverflowError) as error:  # e.g. a bad timestamp scalar
        raise error_type(f"{where}: not valid YAML ({error})") from None


def read_yaml(
    path: str | os.PathLike[str], error_type: type[FairsepError], what: str = "YAML file"
) -> Any:
    """Read and parse a YAML file, raising ``error_type`` with one line naming it on failure.

    Args:
        path: the file.
        error_type: the loader's FairsepError subclass.
        what: what the file is, for the message (``plant YAML``, ``gains file``, ...).

    Raises:
        error_type: unreadable, larger than :data:`MAX_YAML_BYTES`, not UTF-8 text (e.g. a
            binary file), or not valid YAML.
    """
    source = Path(path)
    try:
        size = source.stat().st_size
        if size > MAX_YAML_BYTES:
            raise error_type(f"{source}: {what} of {size} bytes exceeds {MAX_YAML_BYTES} bytes")
        raw = source.read_bytes()
    except OSError as error:
        raise error_type(f"cannot read {what} {source}: {error.strerror or error}") from None
    if b"\0" in raw:
        raise error_type(f"{source}: {what} is binary, not YAML text")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as error:
        raise error_type(
            f"{source}: {what} is not UTF-8 text (byte {error.start}); not a YAML file"
        ) from None
    return parse_yaml(text, str(source), error_type)
