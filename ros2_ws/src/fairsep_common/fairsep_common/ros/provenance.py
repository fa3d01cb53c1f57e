"""Message provenance from rclpy: publisher GID and sequence number, the graph's endpoint owners.

The ROS side of :mod:`fairsep_common.integrity`: a subscription callback taking a second
argument receives rclpy's ``MessageInfo`` (``publisher_gid``, ``publication_sequence_number``);
:func:`source_guard` builds a :class:`~fairsep_common.integrity.SourceGuard` whose owner lookup
asks the node's graph cache (``get_publishers_info_by_topic``), only for publishers not seen
before. Not authenticated: see docs/ros.md ("Source integrity").

A message whose publisher's node the graph has not named yet is *pending*
(:attr:`~fairsep_common.integrity.Verdict.PENDING`): :class:`HeldMessages` keeps the newest few
and passes them to their callback again, in order, before the next message of the topic and on a
short steady-clock timer served by the node's executor (the housekeeping of the hot loop), so the
discovery grace never blocks a callback.
"""

from __future__ import annotations

import time
from collections import deque
from collections.abc import Callable
from typing import Any

from rclpy.clock import Clock
from rclpy.clock_type import ClockType
from rclpy.node import Node
from rclpy.timer import Timer

from fairsep_common.integrity import UNNAMED, SourceCheck, SourceGuard, Verdict

__all__ = [
    "HELD_MESSAGES",
    "HeldMessages",
    "guard_message",
    "message_source",
    "publisher_owners",
    "source_guard",
]

#: rclpy's (rmw_dds_common's) names of an endpoint whose node the graph cache does not know yet.
UNKNOWN_NODE_NAME = "_NODE_NAME_UNKNOWN_"
UNKNOWN_NODE_NAMESPACE = "_NODE_NAMESPACE_UNKNOWN_"
#: Pending messages kept per topic (the newest; enough for the six latched separation phases).
HELD_MESSAGES = 16
#: Steady-clock period of the retry of held messages [s].
RETRY_PERIOD_S = 0.005


def message_source(info: Any) -> tuple[bytes | None, int | None]:
    """(publisher GID bytes, publication sequence number) of a MessageInfo (None: not given)."""
    gid = info.get("publisher_gid")
    data = gid.get("data") if isinstance(gid, dict) else None
    return (bytes(data) if data is not None else None), info.get("publication_sequence_number")


def publisher_owners(node: Node, topic: str) -> dict[bytes, str]:
    """GID -> fully qualified owning node name of every publisher of ``topic`` in the graph.

    An endpoint listed under rclpy's placeholder (its node's name has not reached the graph
    cache yet) maps to :data:`~fairsep_common.integrity.UNNAMED`, never to the placeholder.
    """
    owners = {}
    for endpoint in node.get_publishers_info_by_topic(topic):
        if (
            endpoint.node_name == UNKNOWN_NODE_NAME
            or endpoint.node_namespace.strip("/") == UNKNOWN_NODE_NAMESPACE
        ):
            owners[bytes(endpoint.endpoint_gid)] = UNNAMED
            continue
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


class HeldMessages:
    """Pending messages of one subscription, passed to its callback again until judged.

    Args:
        node: the node whose executor serves the retry timer.
        callback: the subscription's callback (message, MessageInfo); it calls
            :func:`guard_message` with this object, which re-holds a message still pending.
        capacity: messages kept (the oldest are dropped beyond it).
    """

    def __init__(
        self, node: Node, callback: Callable[[Any, Any], Any], capacity: int = HELD_MESSAGES
    ) -> None:
        self._node = node
        self._callback = callback
        self._held: deque[tuple[Any, Any]] = deque(maxlen=capacity)
        self._timer: Timer | None = None
        #: True while held messages are being passed to the callback again.
        self.replaying = False

    def __len__(self) -> int:
        return len(self._held)

    def hold(self, message: Any, info: Any) -> None:
        """Keep a pending message; start the retry timer."""
        self._held.append((message, info))
        if self._timer is None:
            steady = Clock(clock_type=ClockType.STEADY_TIME)
            self._timer = self._node.create_timer(RETRY_PERIOD_S, self.replay, clock=steady)
        elif self._timer.is_canceled():
            self._timer.reset()

    def replay(self) -> None:
        """Pass the held messages to the callback again, oldest first (judged anew); the first
        one still pending keeps itself and the rest held, in order, unjudged."""
        if self.replaying:
            return
        self.replaying = True
        try:
            held = list(self._held)
            self._held.clear()
            for index, (message, info) in enumerate(held):
                self._callback(message, info)
                if self._held:  # still pending: so are the younger ones (not asked again)
                    self._held.extend(held[index + 1 :])
                    break
        finally:
            self.replaying = False
        if not self._held and self._timer is not None:
            self._timer.cancel()


def _sent_s(info: Any, now_s: float) -> float | None:
    """When the message was sent (its source time stamp, system clock) on the monotonic clock
    of ``now_s``; never later than now (a publisher's clock ahead of ours counts as now)."""
    stamp_ns = info.get("source_timestamp") or 0
    if stamp_ns <= 0:
        return None
    return now_s - max(time.time_ns() - stamp_ns, 0) * 1e-9


def guard_message(
    guard: SourceGuard,
    info: Any,
    log: Callable[[str], Any],
    warn: Callable[[str], Any],
    *,
    held: HeldMessages | None = None,
    message: Any = None,
) -> SourceCheck:
    """Judge one message's source; log a pairing or a hold once (``log``) and each refusal once
    per source and kind (``warn``). The one call at a node's message entry point.

    With ``held``, messages held earlier are judged first (in order) and a pending ``message``
    is held; without it, a pending message is dropped (judged again with the next one).
    """
    if held is not None and len(held) and not held.replaying:
        held.replay()
    gid, sequence = message_source(info)
    if gid in guard.known_foreign:  # another node's publisher: a set lookup, no clock read
        return guard.refuse_known()
    now_s = time.monotonic()
    check = guard.check(gid, sequence, now_s, _sent_s(info, now_s))
    if check.verdict is Verdict.PENDING and held is not None:
        held.hold(message, info)
    if check.first and check.reason:
        # One call site per severity: rclpy's logger refuses a severity change at one site.
        if check.accepted or check.verdict is Verdict.PENDING:
            log(check.reason)
        else:
            warn(check.reason)
    return check
