"""Sim time only from the simulator: /clock read through a source guard.

rclpy's own time source (``use_sim_time``) takes every /clock message of the domain: a second
publisher of /clock (a forged clock jumping ahead) makes every state look stale to a node that
judges staleness against it. :class:`GuardedSimTime` subscribes to /clock itself, raw, and
accepts only the simulator's publisher, in sequence (:class:`~fairsep_common.integrity.
SourceGuard`, the guard of the loop topics); a node reads :attr:`GuardedSimTime.now_s` instead of
its rclpy clock. Its subscription is best effort, keep-last 1 (as rclpy's own), served by the
executor (the hot loop's housekeeping): a flood of forged /clock messages costs one take and one
guard check per housekeeping round, and can at most hold the sim time back (states then look
younger, never stale), never move it.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from rclpy.node import Node
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock

from fairsep_common.integrity import SourceGuard
from fairsep_common.ros.cdr import codec
from fairsep_common.ros.provenance import guard_message, source_guard
from fairsep_common.ros.stamps import parts_seconds
from fairsep_common.ros.topics import CLOCK_TOPIC

__all__ = ["GuardedSimTime", "clock_reader_qos"]

_CLOCK_CDR = codec(Clock)
_CLOCK_PARTS = _CLOCK_CDR.getter("clock.sec", "clock.nanosec")


def clock_reader_qos() -> QoSProfile:
    """QoS of a /clock reader that wants the newest tick only (rclpy's time source's own)."""
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST, depth=1, reliability=ReliabilityPolicy.BEST_EFFORT
    )


class GuardedSimTime:
    """The simulator's sim time, from its /clock publisher only.

    Args:
        node: the node that subscribes (its executor serves the subscription).
        peer_node: the node whose /clock is trusted (``simulator``; '' = the first heard).
        log: logs a pairing (once).
        warn: logs a refused source (once per source).

    Attributes:
        now_s: the newest sim time accepted [s]; None before the first.
        guard: the source guard of /clock (its ``foreign`` counts refused messages).
    """

    def __init__(
        self,
        node: Node,
        peer_node: str,
        log: Callable[[str], Any],
        warn: Callable[[str], Any],
    ) -> None:
        self.now_s: float | None = None
        self.guard: SourceGuard = source_guard(node, CLOCK_TOPIC, peer_node)
        self._log = log
        self._warn = warn
        self.subscription = node.create_subscription(
            Clock, CLOCK_TOPIC, self._on_clock, clock_reader_qos(), raw=True
        )

    def _on_clock(self, data: bytes, info: Any) -> None:
        check = guard_message(self.guard, info, self._log, self._warn)
        if check.accepted:
            self.now_s = parts_seconds(*_CLOCK_PARTS(_CLOCK_CDR.decode(data)))
