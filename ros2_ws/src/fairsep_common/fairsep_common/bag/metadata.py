"""What a rosbag2 bag records about itself: topics, QoS, ``metadata.yaml``, the ``.mcap`` file.

A bag is a directory holding ``<name>_0.mcap`` and ``metadata.yaml`` (rosbag2 format version 9,
what ``ros2 bag info`` of Jazzy/Kilted reads). QoS profiles are rosbags' :class:`Qos` records;
rosbags' ``dump_qos_v9`` / ``parse_qos`` turn them into and out of rosbag2's mapping form (in
``metadata.yaml`` and in each MCAP channel's ``offered_qos_profiles``). ``metadata.yaml`` itself
is written here: rosbags writes it only from its own :class:`~rosbags.rosbag2.Writer`, which
:mod:`fairsep_common.bag.writer` cannot use (see there).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
from rosbags.interfaces import (
    Qos,
    QosDurability,
    QosHistory,
    QosLiveliness,
    QosReliability,
    QosTime,
)

from fairsep_common.bounded import regular_file
from fairsep_common.errors import FairsepError
from fairsep_common.yaml_files import read_yaml

__all__ = [
    "METADATA_FILE",
    "MISSING_KEY",
    "PARTIAL_KEY",
    "ROSBAG2_VERSION",
    "ROS_DISTRO",
    "BagError",
    "BagSummary",
    "Qos",
    "TopicSpec",
    "TopicSummary",
    "dump_qos",
    "find_mcap_file",
    "load_qos",
    "metadata_dict",
    "qos_profile",
    "read_metadata",
    "write_metadata",
]

ROSBAG2_VERSION = 9
METADATA_FILE = "metadata.yaml"
ROS_DISTRO = "kilted"
#: ``custom_data`` keys of a bag that is known to be incomplete: ``fairsep.partial`` ``'true'``,
#: and ``fairsep.missing`` saying what is missing (a recovered bag, or one whose writing failed).
PARTIAL_KEY = "fairsep.partial"
MISSING_KEY = "fairsep.missing"


class BagError(FairsepError):
    """A bag that cannot be created, written, read or recovered; the message names the file."""


def _time(nanoseconds: int) -> QosTime:
    return QosTime(nanoseconds // 1_000_000_000, nanoseconds % 1_000_000_000)


def qos_profile(
    *,
    history: str = "keep_last",
    depth: int = 10,
    reliability: str = "reliable",
    durability: str = "volatile",
    deadline_ns: int = 0,
    lifespan_ns: int = 0,
    liveliness: str = "system_default",
    liveliness_lease_duration_ns: int = 0,
    avoid_ros_namespace_conventions: bool = False,
) -> Qos:
    """A rosbags QoS record from policy names (any case, as rclpy's enums name them) and ns.

    Raises:
        BagError: a policy name rosbags does not know.
    """
    try:
        return Qos(
            history=QosHistory[history.upper()],
            depth=depth,
            reliability=QosReliability[reliability.upper()],
            durability=QosDurability[durability.upper()],
            deadline=_time(deadline_ns),
            lifespan=_time(lifespan_ns),
            liveliness=QosLiveliness[liveliness.upper()],
            liveliness_lease_duration=_time(liveliness_lease_duration_ns),
            avoid_ros_namespace_conventions=avoid_ros_namespace_conventions,
        )
    except KeyError as error:
        raise BagError(f"unknown QoS policy value {error}") from None


def dump_qos(profiles: Sequence[Qos]) -> str:
    """The YAML text of a QoS list, as rosbag2 stores it in MCAP channel metadata."""
    if not profiles:
        return ""
    # rosbags.rosbag2 imported at use: it loads its whole Reader/Writer (~50 ms), which a bag
    # read by fairsep's own one-pass reader never needs
    from rosbags.rosbag2.metadata import dump_qos_v9  # noqa: PLC0415

    return yaml.safe_dump(dump_qos_v9(list(profiles)), sort_keys=False).strip()


def load_qos(text: str) -> tuple[Qos, ...]:
    """Parse the ``offered_qos_profiles`` text of an MCAP channel (rosbags' parser).

    Raises:
        BagError: the text is not a YAML list of QoS mappings.
    """
    from rosbags.rosbag2.metadata import parse_qos  # noqa: PLC0415 (see dump_qos)

    try:
        return tuple(parse_qos(text))
    except Exception as error:  # rosbags' ReaderError, or a mapping lacking a policy
        raise BagError(f"offered_qos_profiles unreadable ({error}): {text[:80]!r}") from None


@dataclass(frozen=True)
class TopicSpec:
    """What a bag records about one topic.

    Args:
        name: topic name, e.g. ``/fairsep/state``.
        type: ROS type name, e.g. ``fairsep_msgs/msg/VehicleState``.
        message_definition: concatenated ``ros2msg`` definition (main type first).
        type_description_hash: RIHS01 hash of the type (``""`` if unknown).
        offered_qos_profiles: QoS of the publishers (or the recorder's subscription).
        serialization_format: ``cdr`` for ROS 2 messages.
    """

    name: str
    type: str
    message_definition: str
    type_description_hash: str = ""
    offered_qos_profiles: tuple[Qos, ...] = ()
    serialization_format: str = "cdr"


@dataclass(frozen=True)
class TopicSummary:
    """A topic and how many of its messages a bag holds."""

    spec: TopicSpec
    message_count: int


@dataclass(frozen=True)
class BagSummary:
    """Contents of a finished bag, as written to ``metadata.yaml``."""

    bag_dir: Path
    mcap_file: str
    topics: tuple[TopicSummary, ...]
    start_time_ns: int
    end_time_ns: int
    custom_data: Mapping[str, str] = field(default_factory=dict)

    @property
    def message_count(self) -> int:
        """Messages over all topics."""
        return sum(t.message_count for t in self.topics)

    @property
    def counts(self) -> dict[str, int]:
        """Messages per topic name."""
        return {t.spec.name: t.message_count for t in self.topics}


def metadata_dict(summary: BagSummary) -> dict[str, Any]:
    """The ``rosbag2_bagfile_information`` mapping (rosbag2 format version 9) of a bag."""
    from rosbags.rosbag2.metadata import dump_qos_v9  # noqa: PLC0415 (see dump_qos)

    duration = max(0, summary.end_time_ns - summary.start_time_ns) if summary.topics else 0
    start = summary.start_time_ns if summary.message_count else 0
    count = summary.message_count
    return {
        "version": ROSBAG2_VERSION,
        "storage_identifier": "mcap",
        "duration": {"nanoseconds": duration},
        "starting_time": {"nanoseconds_since_epoch": start},
        "message_count": count,
        "topics_with_message_count": [
            {
                "topic_metadata": {
                    "name": t.spec.name,
                    "type": t.spec.type,
                    "serialization_format": t.spec.serialization_format,
                    "offered_qos_profiles": dump_qos_v9(list(t.spec.offered_qos_profiles)),
                    "type_description_hash": t.spec.type_description_hash,
                },
                "message_count": t.message_count,
            }
            for t in summary.topics
        ],
        # MCAP chunk compression is internal to the storage plugin: rosbag2 leaves these empty.
        "compression_format": "",
        "compression_mode": "",
        "relative_file_paths": [summary.mcap_file],
        "files": [
            {
                "path": summary.mcap_file,
                "starting_time": {"nanoseconds_since_epoch": start},
                "duration": {"nanoseconds": duration},
                "message_count": count,
            }
        ],
        "custom_data": dict(summary.custom_data),
        "ros_distro": ROS_DISTRO,
    }


def write_metadata(summary: BagSummary) -> Path:
    """Write ``metadata.yaml`` atomically (temporary file, then rename); return its path."""
    path = summary.bag_dir / METADATA_FILE
    text = yaml.safe_dump(
        {"rosbag2_bagfile_information": metadata_dict(summary)}, sort_keys=False, width=1000
    )
    temporary = path.with_suffix(".yaml.tmp")
    temporary.write_text(text, encoding="utf-8")
    temporary.replace(path)
    return path


def read_metadata(bag_dir: Path) -> dict[str, Any]:
    """The ``rosbag2_bagfile_information`` mapping of a bag's ``metadata.yaml``.

    Raises:
        BagError: the file is missing or not rosbag2 metadata.
    """
    path = Path(bag_dir) / METADATA_FILE
    loaded = read_yaml(path, BagError, "rosbag2 metadata")
    if not isinstance(loaded, dict) or not isinstance(
        loaded.get("rosbag2_bagfile_information"), dict
    ):
        raise BagError(f"{path}: no rosbag2_bagfile_information mapping")
    info: dict[str, Any] = loaded["rosbag2_bagfile_information"]
    return info


def _inside(bag_dir: Path, relative: str) -> bool:
    """True when ``relative`` names a file inside ``bag_dir`` (no ``..`` or absolute escape)."""
    try:
        return (bag_dir / relative).resolve().is_relative_to(bag_dir.resolve())
    except (OSError, ValueError):
        return False


def find_mcap_file(bag_dir: Path) -> Path:
    """The bag's ``.mcap`` file: the one ``metadata.yaml`` names, else the only ``*.mcap``.

    An unreadable ``metadata.yaml`` (a damaged bag) is passed over for the directory listing.

    Raises:
        BagError: none or several candidates, or it is not a regular file (a FIFO, a device).
    """
    bag_dir = Path(bag_dir)
    if (bag_dir / METADATA_FILE).is_file():
        try:
            files = read_metadata(bag_dir).get("relative_file_paths") or []
        except BagError:
            files = []
        if not isinstance(files, list) or not all(isinstance(f, str) for f in files):
            files = []
        if len(files) == 1 and _inside(bag_dir, files[0]) and (bag_dir / files[0]).exists():
            return regular_file(bag_dir / str(files[0]), "bag file", error_type=BagError)
    candidates = sorted(bag_dir.glob("*.mcap"))
    if len(candidates) != 1:
        raise BagError(
            f"{bag_dir}: not a rosbag2 bag: expected exactly one .mcap file, found"
            f" {[c.name for c in candidates] or 'none'}"
        )
    return regular_file(candidates[0], "bag file", error_type=BagError)  # a FIFO would block
