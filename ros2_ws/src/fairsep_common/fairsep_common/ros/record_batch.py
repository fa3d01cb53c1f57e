"""Handing the recorder per-step samples in batches: the publishing side of RECORD_BATCH_TOPIC.

A node that publishes per-step topics calls :meth:`RecordBatchPublisher.add` after each
publication with the bytes it just published (a few list appends), and
:meth:`RecordBatchPublisher.maybe_flush` on its step path: every ``period_s`` (wall) the batch is
published as one ``fairsep_msgs/RecordBatch`` (:mod:`fairsep_common.bag.batch`), so the recorder
costs the loop one delivery per batch instead of one per sample. The per-step topics are still
published for every other subscriber.

Nothing is buffered while no recorder subscribes (checked at every flush): the samples are
counted all the same, so the recorder sees what it missed as a gap (``topic_first``).
"""

from __future__ import annotations

import time
from collections.abc import Sequence

from rclpy.node import Node

from fairsep_common.bag.batch import BatchBuffer
from fairsep_common.ros.topics import RECORD_BATCH_TOPIC, record_batch_qos
from fairsep_msgs.msg import RecordBatch

__all__ = ["BATCH_PERIOD_S", "RecordBatchPublisher"]

#: Wall time between two batches [s]: ~40 steps of a 2 kHz lockstep loop per delivery.
BATCH_PERIOD_S = 0.02


class RecordBatchPublisher:
    """A node's batches of its per-step samples for the recorder.

    Args:
        node: the publishing node (owner of ``topics``: the recorder accepts its batches only
            for the topics the node owns).
        topics: the topics batched; :meth:`add` names them by index.
        period_s: wall time between batches [s].
    """

    def __init__(self, node: Node, topics: Sequence[str], period_s: float = BATCH_PERIOD_S):
        self.publisher = node.create_publisher(RecordBatch, RECORD_BATCH_TOPIC, record_batch_qos())
        self.buffer = BatchBuffer(tuple(topics))
        self.period_s = period_s
        #: A recorder subscribes (refreshed at every flush); samples are kept only then.
        self.active = self.publisher.get_subscription_count() > 0
        self._due = time.monotonic() + period_s
        #: Batches published so far.
        self.published = 0

    def add(self, topic: int, log_time_ns: int, publish_time_ns: int, data: bytes) -> None:
        """One sample of topic index ``topic``: its log time (sim time of its step) [ns], the
        system clock read just before it was published [ns], its CDR bytes (as published)."""
        if len(data) & 3:  # as delivered: rmw_fastrtps pads a payload with zeros to 4 bytes
            data += bytes(4 - (len(data) & 3))
        self.buffer.append(topic, log_time_ns, publish_time_ns, data, self.active)

    def due(self, now: float) -> bool:
        """True once ``period_s`` has passed since the last batch (``now``: monotonic [s])."""
        return now >= self._due

    def maybe_flush(self, now: float) -> None:
        """Publish the batch once it is :meth:`due`."""
        if self.due(now):
            self.flush(now)

    def flush(self, now: float | None = None, awaited: bool = False) -> None:
        """Publish what is buffered (if anything) and look again whether a recorder listens.
        ``awaited``: the caller waits, or soon will, for the recorder's progress past this batch
        (the recorder writes it to the file at once instead of at its next durable period)."""
        data = self.buffer.take(awaited)
        if data is not None:
            self.publisher.publish(data)
            self.published += 1
        self.active = self.publisher.get_subscription_count() > 0
        self._due = (time.monotonic() if now is None else now) + self.period_s
