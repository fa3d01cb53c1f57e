"""ROS 2 message definitions and RIHS01 type hashes as rosbag2 stores them (ROS-free).

rosbag2 (and mcap-ros2-support, rosbags, Foxglove) expect a ``ros2msg`` schema to be the main
type's ``.msg`` text followed by every type it depends on, each introduced by a line of 80 ``=``
and ``MSG: pkg/Type``. The ``.msg`` files come from the ``share/<pkg>/msg/`` directories of the
ament prefixes (``AMENT_PREFIX_PATH``, then the Python prefix, where the ROS 2 wheels put their
share directories). Each type is parsed into a rosbags typestore (``get_types_from_msg`` +
``register``); the typestore gives the dependencies (in the order of its own msgdef generation)
and the RIHS01 hash (``hash_rihs01``, equal to the hash rosidl installs in the ``.json`` type
description). The schema text itself is the installed ``.msg`` files': rosbags' generated
definition drops comments (the fields' units), rosbag2 keeps them.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, cast

from rosbags.interfaces import Nodetype
from rosbags.typesys import Stores, get_types_from_msg, get_typestore
from rosbags.typesys.store import Typestore

from fairsep_common.bag.metadata import BagError

__all__ = [
    "SEPARATOR",
    "MessageDefinitionError",
    "MessageDefinitionSource",
    "default_prefixes",
    "normalize_type_name",
]

#: Line between concatenated definitions (rosbag2's local message definition source).
SEPARATOR = "=" * 80


class MessageDefinitionError(BagError):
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


class MessageDefinitionSource:
    """Definitions and type hashes of installed message packages, through a rosbags typestore.

    The typestore starts empty and holds exactly the installed ``.msg`` files' types, so the
    definitions and hashes are those of what the installed packages publish.

    Args:
        share_dir_of: maps a package name to its share directory (or ``None`` when unknown);
            by default the share directories under :func:`default_prefixes` are searched.
    """

    def __init__(self, share_dir_of: Callable[[str], Path | None] | None = None) -> None:
        self._share_dir_of = share_dir_of or self._search_prefixes
        self._prefixes: Sequence[Path] = default_prefixes()
        self._msg_cache: dict[tuple[str, str], str] = {}
        self.typestore: Typestore = get_typestore(Stores.EMPTY)

    def _search_prefixes(self, package: str) -> Path | None:
        for prefix in self._prefixes:
            candidate = prefix / "share" / package
            if (candidate / "msg").is_dir():
                return candidate
        return None

    def _file(self, package: str, name: str) -> Path:
        share = self._share_dir_of(package)
        if share is None:
            raise MessageDefinitionError(
                f"package {package!r} not found (searched AMENT_PREFIX_PATH and {sys.prefix}); "
                "source the workspace's install/setup.bash"
            )
        path = Path(share) / "msg" / f"{name}.msg"
        if not path.is_file():
            raise MessageDefinitionError(f"{package}/msg/{name}: {path} does not exist")
        return path

    def msg_text(self, type_name: str) -> str:
        """The ``.msg`` file text of one type (comments kept, as rosbag2 stores it)."""
        key = normalize_type_name(type_name)
        if key not in self._msg_cache:
            self._msg_cache[key] = self._file(*key).read_text(encoding="utf-8")
        return self._msg_cache[key]

    def _register(self, type_name: str) -> str:
        """Parse a type and (recursively) the types it uses into the typestore; its full name."""
        package, name = normalize_type_name(type_name)
        full_name = f"{package}/msg/{name}"
        if full_name in self.typestore.fielddefs:
            return full_name
        try:
            types = get_types_from_msg(self.msg_text(full_name), full_name)
            self.typestore.register(types)
        except MessageDefinitionError:
            raise
        except Exception as error:  # rosbags' parser or a clash with a registered type
            raise MessageDefinitionError(f"{full_name}: cannot parse its .msg ({error})") from None
        for _, node in self.typestore.fielddefs[full_name][1]:
            kind, detail = cast("tuple[int, Any]", node)
            if kind in (Nodetype.ARRAY, Nodetype.SEQUENCE):
                kind, detail = detail[0]  # (element node, length)
            if kind == Nodetype.NAME:
                self._register(str(detail))
        return full_name

    def definition(self, type_name: str) -> str:
        """The concatenated ``ros2msg`` definition: main type, then each dependency once.

        Dependencies are listed depth-first in order of first use (as the typestore's
        ``generate_msgdef`` lists them), each as ``SEPARATOR\\nMSG: pkg/Type\\n<text>``.
        """
        full_name = self._register(type_name)
        dependencies: dict[str, tuple[str, str]] = {}
        self.typestore.gendefhash(full_name, dependencies, ros_version=2)
        parts = [self.msg_text(full_name).rstrip("\n")]
        for dependency in dependencies:
            package, name = normalize_type_name(dependency)
            text = self.msg_text(dependency).rstrip("\n")
            parts.append(f"{SEPARATOR}\nMSG: {package}/{name}\n{text}")
        return "\n".join(parts) + "\n"

    def type_hash(self, type_name: str) -> str:
        """The RIHS01 type description hash of a type (rosbags' ``hash_rihs01``)."""
        return self.typestore.hash_rihs01(self._register(type_name))
