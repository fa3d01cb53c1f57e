"""Which publishers ``scenario`` believes: those of the processes it started.

Anyone in the ROS domain can publish on ``/fairsep/run/*`` or ``/fairsep/controller_status``: a
forged simulator status would set the summary's real-time factor and loop counters, a forged
ControllerStatus its rejected states. The runner knows the process ids of its children, and Fast
DDS writes the low 16 bits of the publishing process's id into every GUID it makes (prefix bytes
4..5, little endian, after the vendor id ``01 0f`` and the host id), so a message's publisher
GID (rclpy's ``MessageInfo``) says which process sent it, with no graph lookup and no discovery
race. Another middleware's GIDs carry no process id: there the owning node's name in the ROS
graph is checked instead (a publisher the graph has not named yet is refused). Not
authenticated (docs/ros.md, "Source integrity"): a process whose id matches a child's in its low
16 bits, or spoofed RTPS traffic, is believed.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from fairsep_common.integrity import format_gid

__all__ = ["FAST_DDS_VENDOR", "RunSources", "guid_process"]

#: RTPS vendor id of eProsima Fast DDS, the first two bytes of its GUID prefixes.
FAST_DDS_VENDOR = b"\x01\x0f"
#: Publishers of foreign sources remembered per topic (bounds memory under a flood).
MAX_NAMED_FOREIGN = 8


def guid_process(gid: bytes | None) -> int | None:
    """The low 16 bits of the publishing process's id in a Fast DDS GUID (None: not Fast DDS)."""
    if gid is None or len(gid) < 12 or gid[:2] != FAST_DDS_VENDOR:
        return None
    return int.from_bytes(gid[4:6], "little")


@dataclass
class ForeignSource:
    """Messages of one topic refused from publishers outside the run."""

    messages: int = 0
    publishers: list[str] = field(default_factory=list)


@dataclass
class RunSources:
    """The run's own processes (by id) and the nodes they host; what else spoke, per topic.

    Args:
        owner_of: graph lookup (topic, GID) -> owning node's fully qualified name (None: not
            listed); used only for GIDs without a process id.
    """

    owner_of: Callable[[str, bytes], str | None]
    _processes: dict[int, str] = field(default_factory=dict)
    _nodes: set[str] = field(default_factory=set)
    foreign: dict[str, ForeignSource] = field(default_factory=dict)

    def trust(self, pid: int, name: str, nodes: tuple[str, ...]) -> None:
        """Believe the process ``pid`` (a child called ``name``) and its ``nodes``."""
        self._processes[pid & 0xFFFF] = name
        self._nodes.update(node if node.startswith("/") else f"/{node}" for node in nodes)

    def accept(self, topic: str, gid: bytes | None) -> bool:
        """True if a message of ``topic`` with publisher ``gid`` comes from the run's own
        processes; else it is counted (and its publisher named) as foreign."""
        process = guid_process(gid)
        if process is not None:
            if process in self._processes:
                return True
            who = f"process {process} (low 16 bits) {format_gid(gid)}"
        else:
            owner = self.owner_of(topic, gid) if gid is not None else None
            if owner and owner in self._nodes:
                return True
            who = f"node {owner or '?'} {format_gid(gid)}"
        source = self.foreign.setdefault(topic, ForeignSource())
        source.messages += 1
        if who not in source.publishers and len(source.publishers) < MAX_NAMED_FOREIGN:
            source.publishers.append(who)
        return False

    def report(self) -> dict[str, dict[str, object]]:
        """What foreign sources spoke: topic -> {messages, publishers} (JSON-ready)."""
        return {
            topic: {"messages": source.messages, "publishers": list(source.publishers)}
            for topic, source in sorted(self.foreign.items())
        }
