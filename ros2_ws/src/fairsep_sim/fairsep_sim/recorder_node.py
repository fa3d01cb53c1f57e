"""recorder: records every /fairsep/* topic, /clock and /diagnostics as raw CDR into a rosbag2 bag.

Subscriptions are raw (``raw=True``: the CDR bytes, never deserialised). The known topics of
:mod:`fairsep_control.topics` are subscribed at start-up with their own QoS (latched topics
transient-local, so their history arrives), and the ROS graph is polled every
``discovery_period_s`` for further topics matching ``topics_regex``, subscribed with a QoS
adapted to their publishers. Messages go through :class:`~fairsep_sim.core.bag_io.
BackgroundBagWriter` into an MCAP file that is chunked and flushed every ``flush_period_s``; a
recorder killed with SIGKILL leaves a file that ``recover-bag`` makes readable again.

Time stamps (rosbag2 conventions): ``log_time`` is the receive time on the recorder's clock
(ROS time: sim time from /clock when ``use_sim_time`` is true, else the system clock; without
sim time the middleware's reception time stamp is used, which is the same clock);
``publish_time`` is the publisher's source time stamp (system clock).

Loss accounting: per topic, ``received`` messages handed over by the middleware, ``written``
to the bag, ``lost = received - written``, and ``missed``: gaps in each publisher's
publication sequence numbers (messages the middleware never delivered, e.g. because the
recorder's queue overflowed).
"""

from __future__ import annotations

import importlib
import re
import signal
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import rclpy
from rclpy.executors import Executor, ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions
from rclpy.subscription import Subscription

from fairsep_control import topics
from fairsep_sim.core.bag_io import (
    BackgroundBagWriter,
    BagError,
    BagWriter,
    QosRecord,
    TopicSpec,
)
from fairsep_sim.core.message_definitions import (
    MessageDefinitionError,
    MessageDefinitionSource,
    normalize_type_name,
)

__all__ = ["KNOWN_TOPICS", "RecorderNode", "main", "qos_record"]

#: Topics of the fairsep graph, their types and the QoS their publishers offer.
KNOWN_TOPICS: dict[str, tuple[str, Callable[[], QoSProfile]]] = {
    topics.STATE_TOPIC: ("fairsep_msgs/msg/VehicleState", topics.stream_qos),
    topics.AERO_DISTURBANCE_TOPIC: ("fairsep_msgs/msg/AeroDisturbance", topics.stream_qos),
    topics.SEPARATION_TOPIC: ("fairsep_msgs/msg/SeparationEvent", topics.separation_qos),
    topics.ELEVATOR_COMMAND_TOPIC: ("fairsep_msgs/msg/ElevatorCommand", topics.stream_qos),
    topics.CONTROLLER_STATUS_TOPIC: ("fairsep_msgs/msg/ControllerStatus", topics.stream_qos),
    topics.GAIN_SET_TOPIC: ("fairsep_msgs/msg/GainSet", topics.latched_qos),
    topics.CLOCK_TOPIC: ("rosgraph_msgs/msg/Clock", topics.clock_qos),
    topics.DIAGNOSTICS_TOPIC: ("diagnostic_msgs/msg/DiagnosticArray", topics.stream_qos),
}

DEFAULT_QUEUE_DEPTH = 1000


def qos_record(profile: QoSProfile) -> QosRecord:
    """A rclpy QoS profile in rosbag2's metadata form."""
    return QosRecord(
        history=profile.history.name.lower(),
        depth=int(profile.depth),
        reliability=profile.reliability.name.lower(),
        durability=profile.durability.name.lower(),
        deadline_ns=int(profile.deadline.nanoseconds),
        lifespan_ns=int(profile.lifespan.nanoseconds),
        liveliness=profile.liveliness.name.lower(),
        liveliness_lease_duration_ns=int(profile.liveliness_lease_duration.nanoseconds),
        avoid_ros_namespace_conventions=bool(profile.avoid_ros_namespace_conventions),
    )


def _message_class(type_name: str) -> Any:
    """The Python class of a ROS message type name (``pkg/msg/Type``)."""
    package, name = normalize_type_name(type_name)
    return getattr(importlib.import_module(f"{package}.msg"), name)


def _recorder_qos(profile: QoSProfile, queue_depth: int) -> QoSProfile:
    """The publishers' QoS with a deeper history for volatile streams.

    Depth is not part of QoS matching; it is the recorder's receive buffer, deep so that a
    briefly busy recorder does not drop. Transient-local topics keep their depth (it says how
    much latched history they offer).
    """
    if profile.durability == DurabilityPolicy.TRANSIENT_LOCAL:
        return profile
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST,
        depth=max(int(profile.depth), queue_depth),
        reliability=profile.reliability,
        durability=profile.durability,
    )


@dataclass
class _RecordedTopic:
    """One recorded topic: its subscription, channel and counters."""

    name: str
    type_name: str
    qos: QoSProfile
    channel_id: int = -1
    received: int = 0
    missed: int = 0
    last_sequence: dict[bytes, int] = field(default_factory=dict)
    subscription: Subscription[Any] | None = None


class RecorderNode(Node):
    """Records the fairsep topics into a rosbag2 MCAP bag; see the module docstring.

    Raises:
        BagError: ``output_dir`` exists and is not empty, or the bag cannot be created.
    """

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("recorder", **kwargs)
        output_dir = str(self.declare_parameter("output_dir", "").value)
        self._topics_regex = re.compile(
            str(self.declare_parameter("topics_regex", "^/fairsep/.*").value)
        )
        self._extra_topics = frozenset(
            self.declare_parameter("extra_topics", [topics.CLOCK_TOPIC, topics.DIAGNOSTICS_TOPIC])
            .get_parameter_value()
            .string_array_value
        )
        chunk_size_bytes = int(self.declare_parameter("chunk_size_bytes", 1024 * 1024).value)
        flush_period_s = float(self.declare_parameter("flush_period_s", 1.0).value)
        discovery_period_s = float(self.declare_parameter("discovery_period_s", 0.5).value)
        compression = str(self.declare_parameter("compression", "zstd").value)
        self._queue_depth = int(self.declare_parameter("queue_depth", DEFAULT_QUEUE_DEPTH).value)
        self._use_sim_time = bool(self.get_parameter("use_sim_time").value)

        bag_dir = Path(output_dir or time.strftime("fairsep_%Y_%m_%d-%H_%M_%S"))
        self._definitions = MessageDefinitionSource()
        self._bag = BackgroundBagWriter(
            BagWriter(
                bag_dir,
                chunk_size_bytes=chunk_size_bytes,
                compression=compression,
                custom_data={"fairsep.recorder": "fairsep_sim recorder"},
            ),
            flush_period_s=flush_period_s,
        )
        self.bag_dir = bag_dir
        self._recorded: dict[str, _RecordedTopic] = {}
        self._skipped: set[str] = set()
        self._finished = False
        self.get_logger().info(
            f"recording to {bag_dir} (chunk {chunk_size_bytes} B, {compression}, flush every "
            f"{flush_period_s} s, {'sim' if self._use_sim_time else 'system'} time)"
        )
        for name, (type_name, qos_factory) in KNOWN_TOPICS.items():
            if self._wanted(name):
                self._subscribe(name, type_name, _recorder_qos(qos_factory(), self._queue_depth))
        self._discovery_timer = self.create_timer(discovery_period_s, self._discover)

    def _wanted(self, name: str) -> bool:
        return name in self._extra_topics or self._topics_regex.search(name) is not None

    def _subscribe(self, name: str, type_name: str, qos: QoSProfile) -> None:
        try:
            message_class = _message_class(type_name)
        except (ImportError, AttributeError, MessageDefinitionError) as error:
            self._skipped.add(name)
            self.get_logger().warning(f"not recording {name}: type {type_name} unusable ({error})")
            return
        recorded = _RecordedTopic(name=name, type_name=type_name, qos=qos)
        recorded.subscription = self.create_subscription(
            message_class, name, self._callback_for(recorded), qos, raw=True
        )
        self._recorded[name] = recorded
        self.get_logger().info(
            f"subscribed {name} [{type_name}] {qos.reliability.name.lower()} "
            f"{qos.durability.name.lower()} depth {qos.depth}"
        )

    def _callback_for(self, recorded: _RecordedTopic) -> Callable[[bytes, Any], None]:
        put = self._bag.put
        clock = self.get_clock()
        use_sim_time = self._use_sim_time
        last_sequence = recorded.last_sequence

        def on_message(data: bytes, info: Any) -> None:
            recorded.received += 1
            if recorded.channel_id < 0:
                self._register(recorded)
            log_time = clock.now().nanoseconds if use_sim_time else info["received_timestamp"]
            put((recorded.channel_id, log_time, info["source_timestamp"], data))
            sequence = info["publication_sequence_number"]
            if sequence is not None:
                publisher = info["publisher_gid"]["data"]
                previous = last_sequence.get(publisher)
                if previous is not None and sequence > previous + 1:
                    recorded.missed += sequence - previous - 1
                last_sequence[publisher] = sequence

        return on_message

    def _offered_qos(self, recorded: _RecordedTopic) -> tuple[QosRecord, ...]:
        """The publishers' QoS as the graph reports it, else the recorder's own."""
        try:
            infos = self.get_publishers_info_by_topic(recorded.name)
        except Exception:  # the graph query is best effort
            infos = []
        offered = tuple(qos_record(i.qos_profile) for i in infos)
        return offered or (qos_record(recorded.qos),)

    def _register(self, recorded: _RecordedTopic) -> None:
        """Create the bag channel of a topic (on its first message, when publishers are known)."""
        try:
            definition = self._definitions.definition(recorded.type_name)
            type_hash = self._definitions.type_hash(recorded.type_name)
        except MessageDefinitionError as error:
            self.get_logger().warning(f"{recorded.name}: no message definition stored ({error})")
            definition, type_hash = "", ""
        recorded.channel_id = self._bag.add_topic(
            TopicSpec(
                name=recorded.name,
                type=recorded.type_name,
                message_definition=definition,
                type_description_hash=type_hash,
                offered_qos_profiles=self._offered_qos(recorded),
            )
        )

    def _discover(self) -> None:
        """Subscribe to matching topics that appeared since the last poll."""
        for name, type_names in self.get_topic_names_and_types():
            if name in self._recorded or name in self._skipped or not self._wanted(name):
                continue
            if len(type_names) != 1:
                self._skipped.add(name)
                self.get_logger().warning(f"not recording {name}: several types {type_names}")
                continue
            publishers = self.get_publishers_info_by_topic(name)
            if not publishers:
                continue  # only subscribers so far; QoS unknown, look again next time
            profiles = [p.qos_profile for p in publishers]
            reliable = all(p.reliability == ReliabilityPolicy.RELIABLE for p in profiles)
            latched = all(p.durability == DurabilityPolicy.TRANSIENT_LOCAL for p in profiles)
            qos = QoSProfile(
                history=HistoryPolicy.KEEP_LAST,
                depth=self._queue_depth,
                reliability=ReliabilityPolicy.RELIABLE
                if reliable
                else ReliabilityPolicy.BEST_EFFORT,
                durability=DurabilityPolicy.TRANSIENT_LOCAL
                if latched
                else DurabilityPolicy.VOLATILE,
            )
            self._subscribe(name, type_names[0], qos)

    @property
    def received_total(self) -> int:
        """Messages received so far over all topics."""
        return sum(r.received for r in self._recorded.values())

    def take_pending(self, executor: Executor, timeout_s: float = 2.0) -> None:
        """Before finishing: take what the middleware already holds, until nothing arrives.

        Stops after 0.1 s without a new message or after ``timeout_s``.
        """
        self._discovery_timer.cancel()
        deadline = time.monotonic() + timeout_s
        quiet_since = time.monotonic()
        before = self.received_total
        while time.monotonic() < deadline and time.monotonic() - quiet_since < 0.1:
            executor.spin_once(timeout_sec=0.02)
            now_total = self.received_total
            if now_total != before:
                before, quiet_since = now_total, time.monotonic()

    @property
    def recorded_topics(self) -> list[str]:
        """Names of the topics subscribed so far."""
        return sorted(self._recorded)

    def finish(self) -> bool:
        """Stop recording, finish the bag and log the per-topic counts; True if nothing was lost.

        Safe to call twice. Topics subscribed but never received are stored with zero messages.
        """
        if self._finished:
            return True
        self._finished = True
        self._discovery_timer.cancel()
        for recorded in self._recorded.values():
            if recorded.subscription is not None:
                self.destroy_subscription(recorded.subscription)
                recorded.subscription = None
        for recorded in self._recorded.values():
            if recorded.channel_id < 0:
                self._register(recorded)
        error: BagError | None = None
        try:
            summary = self._bag.close()
            written = summary.counts
        except BagError as failure:
            error = failure
            written = self._bag.writer.counts
        logger = self.get_logger()
        total_received = total_written = total_missed = 0
        for name in sorted(self._recorded):
            recorded = self._recorded[name]
            count = written.get(name, 0)
            total_received += recorded.received
            total_written += count
            total_missed += recorded.missed
            logger.info(
                f"{name}: received={recorded.received} written={count} "
                f"lost={recorded.received - count} missed={recorded.missed}"
            )
        lost = total_received - total_written
        line = (
            f"total: received={total_received} written={total_written} lost={lost} "
            f"missed={total_missed} bag={self.bag_dir}"
        )
        if error is not None:
            logger.error(f"{line}; writing failed: {error}")
        elif lost or total_missed:
            logger.warning(line)
        else:
            logger.info(line)
        return error is None and lost == 0


def main(args: Sequence[str] | None = None) -> int:
    """Entry point of ``ros2 run fairsep_sim recorder``; exit code 0 when nothing was lost.

    SIGINT and SIGTERM stop the spin loop (rclpy's own handlers are not installed, so the
    context stays valid while the bag is finished and the summary is logged).
    """
    rclpy.init(
        args=None if args is None else list(args),
        signal_handler_options=SignalHandlerOptions.NO,
    )
    stop_requested: list[int] = []

    def request_stop(signum: int, _frame: object) -> None:
        stop_requested.append(signum)

    previous = {s: signal.signal(s, request_stop) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        node = RecorderNode()
    except (BagError, ValueError) as error:
        print(f"recorder: {error}", file=sys.stderr)
        rclpy.try_shutdown()
        return 2
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    try:
        while not stop_requested and rclpy.ok():
            executor.spin_once(timeout_sec=0.1)
        node.take_pending(executor)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        ok = node.finish()
        executor.shutdown(timeout_sec=1.0)
        node.destroy_node()
        rclpy.try_shutdown()
        for signum, handler in previous.items():
            signal.signal(signum, handler)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
