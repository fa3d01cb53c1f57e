"""ROS 2 message definitions in the form rosbag2 stores them in MCAP schemas (ROS-free).

rosbag2 (and mcap-ros2-support, rosbags, Foxglove) expect a ``ros2msg`` schema to be the main
type's ``.msg`` text followed by every type it depends on, each introduced by a line of 80 ``=``
and ``MSG: pkg/Type``. This module builds that text from the ``.msg`` files installed in the
``share/<pkg>/msg/`` directories of the ament prefixes (``AMENT_PREFIX_PATH``, then the Python
prefix, where the ROS 2 wheels put their share directories), and reads the RIHS01 type hash from
the ``.json`` type description next to each ``.msg``.
"""

from __future__ import annotations

import json
import os
import re
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

__all__ = [
    "SEPARATOR",
    "MessageDefinitionError",
    "MessageDefinitionSource",
    "default_prefixes",
    "normalize_type_name",
]

#: Line between concatenated definitions (rosbag2's local message definition source).
SEPARATOR = "=" * 80

PRIMITIVE_TYPES = frozenset(
    {
        "bool",
        "byte",
        "char",
        "float32",
        "float64",
        "int8",
        "uint8",
        "int16",
        "uint16",
        "int32",
        "uint32",
        "int64",
        "uint64",
        "string",
        "wstring",
    }
)

_FIELD_TYPE = re.compile(r"^\s*([A-Za-z][A-Za-z0-9_/]*)")


class MessageDefinitionError(Exception):
    """A message type whose ``.msg`` file cannot be found or parsed."""


def normalize_type_name(type_name: str) -> tuple[str, str]:
    """Split ``pkg/msg/Type`` or ``pkg/Type`` into ``(pkg, Type)``.

    Raises:
        MessageDefinitionError: the name has neither form.
    """
    parts = type_name.split("/")
    if len(parts) == 3 and parts[1] == "msg" and all(parts):
        return parts[0], parts[2]
    if len(parts) == 2 and all(parts):
        return parts[0], parts[1]
    raise MessageDefinitionError(
        f"message type {type_name!r} is not of the form 'pkg/msg/Type' or 'pkg/Type'"
    )


def default_prefixes() -> list[Path]:
    """Install prefixes to search: ``AMENT_PREFIX_PATH`` entries, then ``sys.prefix``."""
    prefixes = [Path(p) for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p]
    prefixes.append(Path(sys.prefix))
    return prefixes


def _dependencies(package: str, text: str) -> list[tuple[str, str]]:
    """Non-primitive field types of a ``.msg`` text as ``(pkg, Type)``, in order of appearance."""
    found: list[tuple[str, str]] = []
    for raw_line in text.splitlines():
        line = raw_line.split("#", 1)[0].strip()
        if not line:
            continue
        match = _FIELD_TYPE.match(line)
        if match is None:
            continue
        base = match.group(1)
        if base in PRIMITIVE_TYPES:
            continue  # constants ("uint8 ARMED=0") are always of primitive types
        dependency = normalize_type_name(base) if "/" in base else (package, base)
        if dependency not in found:
            found.append(dependency)
    return found


class MessageDefinitionSource:
    """Finds ``.msg`` texts and type hashes of installed message packages.

    Args:
        share_dir_of: maps a package name to its share directory (or ``None`` when unknown);
            by default the share directories under :func:`default_prefixes` are searched.
    """

    def __init__(self, share_dir_of: Callable[[str], Path | None] | None = None) -> None:
        self._share_dir_of = share_dir_of or self._search_prefixes
        self._prefixes: Sequence[Path] = default_prefixes()
        self._msg_cache: dict[tuple[str, str], str] = {}

    def _search_prefixes(self, package: str) -> Path | None:
        for prefix in self._prefixes:
            candidate = prefix / "share" / package
            if (candidate / "msg").is_dir():
                return candidate
        return None

    def _file(self, package: str, name: str, suffix: str) -> Path:
        share = self._share_dir_of(package)
        if share is None:
            raise MessageDefinitionError(
                f"package {package!r} not found (searched AMENT_PREFIX_PATH and {sys.prefix}); "
                "source the workspace's install/setup.bash"
            )
        path = Path(share) / "msg" / f"{name}{suffix}"
        if not path.is_file():
            raise MessageDefinitionError(f"{package}/msg/{name}: {path} does not exist")
        return path

    def msg_text(self, type_name: str) -> str:
        """The ``.msg`` file text of one type (comments kept, as rosbag2 stores it)."""
        key = normalize_type_name(type_name)
        if key not in self._msg_cache:
            self._msg_cache[key] = self._file(*key, ".msg").read_text(encoding="utf-8")
        return self._msg_cache[key]

    def definition(self, type_name: str) -> str:
        """The concatenated ``ros2msg`` definition: main type, then each dependency once.

        Dependencies are listed depth-first in order of first use, each as
        ``SEPARATOR\\nMSG: pkg/Type\\n<text>``.
        """
        main = normalize_type_name(type_name)
        parts = [self.msg_text(type_name).rstrip("\n")]
        seen = {main}
        pending = list(reversed(_dependencies(main[0], self.msg_text(type_name))))
        while pending:
            package, name = pending.pop()
            if (package, name) in seen:
                continue
            seen.add((package, name))
            text = self.msg_text(f"{package}/{name}")
            parts.append(f"{SEPARATOR}\nMSG: {package}/{name}\n{text.rstrip(chr(10))}")
            pending.extend(reversed(_dependencies(package, text)))
        return "\n".join(parts) + "\n"

    def type_hash(self, type_name: str) -> str:
        """The RIHS01 type description hash of a type, or ``""`` when no ``.json`` is installed."""
        package, name = normalize_type_name(type_name)
        try:
            path = self._file(package, name, ".json")
        except MessageDefinitionError:
            return ""
        full_name = f"{package}/msg/{name}"
        try:
            hashes = json.loads(path.read_text(encoding="utf-8"))["type_hashes"]
        except (ValueError, KeyError) as error:
            raise MessageDefinitionError(f"{path}: no type_hashes ({error})") from error
        for entry in hashes:
            if entry.get("type_name") == full_name:
                return str(entry["hash_string"])
        return ""
