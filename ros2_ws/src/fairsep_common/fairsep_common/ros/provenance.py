"""Message provenance from rclpy: publisher GID and sequence number, the graph's endpoint owners.

The ROS side of :mod:`fairsep_common.integrity`: a subscription callback taking a second
argument receives rclpy's ``MessageInfo`` (``publisher_gid``, ``publication_sequence_number``);
:func:`source_guard` builds a :class:`~fairsep_common.integrity.SourceGuard` whose owner lookup
asks the node's graph cache (``get_publishers_info_by_topic``), only for publishers not seen
before. Not authenticated: see docs/ros.md ("Source integrity").
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

from rclpy.node import Node

from fairsep_common.integrity import SourceCheck, SourceGuard

__all__ = ["guard_message", "message_source", "publisher_owners", "source_guard"]


def message_source(info: Any) -> tuple[bytes | None, int | None]:
    """(publisher GID bytes, publication sequence number) of a MessageInfo (None: not given)."""
    gid = info.get("publisher_gid")
    data = gid.get("data") if isinstance(gid, dict) else None
    return (bytes(data) if data is not None else None), info.get("publication_sequence_number")


def publisher_owners(node: Node, topic: str) -> dict[bytes, str]:
    """GID -> fully qualified owning node name of every publisher of ``topic`` in the graph."""
    owners = {}
    for endpoint in node.get_publishers_info_by_topic(topic):
        namespace = endpoint.node_namespace.rstrip("/")
        owners[bytes(endpoint.endpoint_gid)] = f"{namespace}/{endpoint.node_name}"
    return owners


def source_guard(node: Node, topic: str, peer_node: str) -> SourceGuard:
    """A SourceGuard of ``topic`` trusting ``peer_node`` ('' = the first publisher heard).

    A relative ``peer_node`` (``simulator``) is resolved in ``node``'s own namespace, so a stack
    started under a namespace trusts its own peer.
    """
    if peer_node and not peer_node.startswith("/"):
        peer_node = f"{node.get_namespace().rstrip('/')}/{peer_node}"

    def owner_of(gid: bytes) -> str | None:
        return publisher_owners(node, topic).get(gid)

    return SourceGuard(topic, peer_node, owner_of)


def guard_message(
    guard: SourceGuard, info: Any, log: Callable[[str], Any], warn: Callable[[str], Any]
) -> SourceCheck:
    """Judge one message's source; log a pairing once (``log``) and each refusal once per source
    and kind (``warn``). The one call at a node's message entry point."""
    gid, sequence = message_source(info)
    check = guard.check(gid, sequence, time.monotonic())
    if check.first and check.reason:
        # One call site per severity: rclpy's logger refuses a severity change at one site.
        if check.accepted:
            log(check.reason)
        else:
            warn(check.reason)
    return check
