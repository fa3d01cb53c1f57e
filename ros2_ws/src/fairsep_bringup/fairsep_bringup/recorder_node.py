"""recorder: records every /fairsep/* topic, /clock and /diagnostics as raw CDR into a rosbag2 bag.

Subscriptions are raw (the CDR bytes, never deserialised). The known topics of
:mod:`fairsep_common.ros.topics` are subscribed at start-up: latched topics with their
publishers' profile (reliable, transient-local with their depth, so their history arrives);
volatile streams KEEP_ALL with ``stream_reliability`` (default best-effort: half the
publishers' per-sample cost of a reliable reader, bench/recording.py; what it misses shows as
``unseen``; ``reliable``: a busy recorder makes the middleware wait instead). The ROS graph is
polled every ``discovery_period_s`` for further topics matching ``topics_regex``, subscribed
with a QoS adapted to their publishers.

Per-message path: the subscriptions sit on a node no executor spins; the writer thread of
:class:`~fairsep_common.bag.writer.BackgroundBagWriter` wakes every ``poll_period_s``, takes every
pending message straight from each subscription (bytes + MessageInfo, one C call each) and
writes it. One wake-up serves many messages, instead of one executor round per message. The
MCAP file is chunked and flushed every ``flush_period_s``; a recorder killed with SIGKILL leaves
a file that ``recover-bag`` makes readable again.

Flow control: after every round of takes, the writer thread publishes the stamp of the newest
state taken so far on ``/fairsep/run/recorder_progress`` (rosgraph_msgs/Clock, not recorded),
again in rounds that took none, so that a lost announcement is replaced one poll later. A
lockstep simulator flies at most ``recorder_window_steps`` steps ahead of that, so a recorder
that falls behind (a stall under load) slows the loop down instead of losing best-effort
samples. A recorder that does not record the state announces nothing (no publisher).

Time stamps (rosbag2 conventions): ``log_time`` is the receive time: the middleware's reception
time stamp (system clock), or with ``use_sim_time`` the sim time of the latest /clock message
the recorder received before the message (read from the recorded /clock itself, so it does not
depend on when the writer thread woke up); ``publish_time`` is the publisher's source time stamp
(system clock).

Loss accounting: per topic, ``received`` (taken from the middleware), ``written`` (to the bag),
``lost = received - written``, and ``missed``: samples the middleware reports as lost before
receipt (``message_lost`` events, e.g. a publisher's KEEP_LAST history overwrote samples the
recorder had not acknowledged yet), and ``unseen``: samples its publishers' sequence numbers say
were published but never received (e.g. what a restarted controller sent before the recorder
matched its new writer; :class:`~fairsep_common.integrity.SequenceTracker`). ``unseen`` per topic
is stored in the bag's ``custom_data`` (``fairsep.recorder.unseen``).
"""

from __future__ import annotations

import bisect
import importlib
import re
import signal
import struct
import sys
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.clock import Clock
from rclpy.clock_type import ClockType
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions
from rclpy.subscription import Subscription
from rosgraph_msgs.msg import Clock as ClockMsg
from std_msgs.msg import Header

from fairsep_common.bag.definitions import (
    MessageDefinitionError,
    MessageDefinitionSource,
    normalize_type_name,
)
from fairsep_common.bag.metadata import BagError, Qos, TopicSpec, qos_profile
from fairsep_common.bag.writer import BackgroundBagWriter, BagWriter
from fairsep_common.exit_codes import EXIT_FAILED, EXIT_INVALID_INPUT, EXIT_OK
from fairsep_common.integrity import SequenceTracker
from fairsep_common.ros import topics
from fairsep_common.ros.parameters import (
    ParameterError,
    declare,
    descriptor,
    init_or_refuse,
    refuse_unknown_parameters,
)

__all__ = ["KNOWN_TOPICS", "RecorderNode", "main", "qos_record", "subscriber_node_name"]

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


def qos_record(profile: QoSProfile) -> Qos:
    """A rclpy QoS profile as the rosbags QoS record a bag's metadata stores."""
    return qos_profile(
        history=profile.history.name,
        depth=int(profile.depth),
        reliability=profile.reliability.name,
        durability=profile.durability.name,
        deadline_ns=int(profile.deadline.nanoseconds),
        lifespan_ns=int(profile.lifespan.nanoseconds),
        liveliness=profile.liveliness.name,
        liveliness_lease_duration_ns=int(profile.liveliness_lease_duration.nanoseconds),
        avoid_ros_namespace_conventions=bool(profile.avoid_ros_namespace_conventions),
    )


def _message_class(type_name: str) -> Any:
    """The Python class of a ROS message type name (``pkg/msg/Type``)."""
    package, name = normalize_type_name(type_name)
    return getattr(importlib.import_module(f"{package}.msg"), name)


OUTPUT_DIR = descriptor("bag directory to create ('' = fairsep_<date>-<time>)")
TOPICS_REGEX = descriptor("record every topic whose name matches this regular expression")
EXTRA_TOPICS = descriptor("further topics to record by exact name")
CHUNK_SIZE = descriptor("MCAP chunk size [bytes]", integer_range=(1, 2**31 - 1))
FLUSH_PERIOD = descriptor("wall time between flushes of the bag file [s]")
DISCOVERY_PERIOD = descriptor("wall time between polls of the ROS graph for new topics [s]")
COMPRESSION = descriptor("MCAP chunk compression", constraints="zstd, lz4 or none")
POLL_PERIOD = descriptor("wall time between the writer thread's takes [s]")
STREAM_RELIABILITY = descriptor(
    "reliability of the recorder's subscriptions to volatile streams (latched topics: reliable)",
    constraints="best_effort or reliable",
)
STREAM_RELIABILITIES = {
    "best_effort": ReliabilityPolicy.BEST_EFFORT,
    "reliable": ReliabilityPolicy.RELIABLE,
}


def subscriber_node_name(recorder_name: str) -> str:
    """The hidden node holding the recorder's subscriptions (the simulator waits for it)."""
    return f"_{recorder_name}_subscriptions"


#: ``custom_data`` key of the per-topic unseen counts (``topic=n,...``; empty: none unseen).
UNSEEN_KEY = "fairsep.recorder.unseen"
#: ``custom_data`` key of the reliability the volatile streams were recorded with.
STREAM_RELIABILITY_KEY = "fairsep.recorder.stream_reliability"

#: How often the writer thread serves message_lost events [s].
EVENT_CHECK_PERIOD_S = 0.2


def _never_called(_message: bytes) -> None:
    """Callback of subscriptions no executor spins (their messages are taken directly)."""


def _clock_ns(data: bytes) -> int:
    """Sim time [ns] in a serialized rosgraph_msgs/Clock (CDR: 4-byte header, int32, uint32).

    Also the header stamp of a serialized message starting with a std_msgs/Header (the state).

    Hand decoder on the writer thread's per-message path: 1.5 us per /clock against 6.8 us for
    rosbags' ``deserialize_cdr`` and 43 us for rclpy's ``deserialize_message`` (measured here).
    """
    order = "<" if data[1] & 1 else ">"
    seconds, nanoseconds = struct.unpack_from(f"{order}iI", data, 4)
    return int(seconds) * 1_000_000_000 + int(nanoseconds)


def _recorder_qos(
    profile: QoSProfile, stream_reliability: ReliabilityPolicy = ReliabilityPolicy.BEST_EFFORT
) -> QoSProfile:
    """The publishers' QoS, with KEEP_ALL history and ``stream_reliability`` for volatile streams.

    History is not part of QoS matching; it is the recorder's receive buffer: KEEP_ALL, so
    nothing the middleware delivered is overwritten before the writer thread takes it (a
    KEEP_LAST 10 reader lost 74 % of the samples in bench/recording.py). Best-effort (the
    default) matches a reliable publisher and costs it about half of a reliable reader per
    sample (no heartbeats, acknowledgements or per-reader history bookkeeping;
    bench/recording.py); what it does not receive shows as a gap in its publisher's sequence
    numbers (``unseen``, stored in the bag). Reliable: a briefly busy recorder makes the
    publishers wait instead, and samples a KEEP_LAST publisher drops before the recorder
    acknowledged them are reported as ``message_lost`` (``missed``). Transient-local topics keep
    their exact profile (reliable, and its depth is the latched history they offer).
    """
    if profile.durability == DurabilityPolicy.TRANSIENT_LOCAL:
        return profile
    return QoSProfile(
        history=HistoryPolicy.KEEP_ALL,
        depth=int(profile.depth),
        reliability=stream_reliability
        if profile.reliability == ReliabilityPolicy.RELIABLE
        else profile.reliability,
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
    message_class: Any = None
    subscription: Subscription[Any] | None = None
    sequences: SequenceTracker = field(default_factory=SequenceTracker)


class RecorderNode(Node):
    """Records the fairsep topics into a rosbag2 MCAP bag; see the module docstring.

    Raises:
        BagError: ``output_dir`` exists and is not empty, or the bag cannot be created.
    """

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("recorder", **kwargs)
        output_dir = str(declare(self, "output_dir", "", OUTPUT_DIR))
        self._topics_regex = re.compile(
            str(declare(self, "topics_regex", "^/fairsep/.*", TOPICS_REGEX))
        )
        self._extra_topics = frozenset(
            str(name)
            for name in declare(
                self, "extra_topics", [topics.CLOCK_TOPIC, topics.DIAGNOSTICS_TOPIC], EXTRA_TOPICS
            )
        )
        chunk_size_bytes = int(declare(self, "chunk_size_bytes", 1024 * 1024, CHUNK_SIZE))
        flush_period_s = float(declare(self, "flush_period_s", 1.0, FLUSH_PERIOD))
        discovery_period_s = float(declare(self, "discovery_period_s", 0.5, DISCOVERY_PERIOD))
        compression = str(declare(self, "compression", "zstd", COMPRESSION))
        poll_period_s = float(declare(self, "poll_period_s", 0.01, POLL_PERIOD))
        reliability_name = str(
            declare(self, "stream_reliability", "best_effort", STREAM_RELIABILITY)
        )
        refuse_unknown_parameters(self)
        if reliability_name not in STREAM_RELIABILITIES:
            raise ValueError(
                f"stream_reliability {reliability_name!r}: expected one of"
                f" {', '.join(sorted(STREAM_RELIABILITIES))}"
            )
        self._stream_reliability = STREAM_RELIABILITIES[reliability_name]
        self._cpu_start_s = time.process_time()
        self._use_sim_time = bool(self.get_parameter("use_sim_time").value)
        # With use_sim_time the node's time source subscribes to /clock and the executor would
        # wake for every tick (1000/s and more in lockstep), for a clock nothing here reads: the
        # timers run on the steady clock and log times come from the recorded /clock itself.
        # use_sim_time still says which log time the bag gets.
        self._time_source.ros_time_is_active = False

        bag_dir = Path(output_dir or time.strftime("fairsep_%Y_%m_%d-%H_%M_%S"))
        self.bag_dir = bag_dir
        writer = BagWriter(
            bag_dir,
            chunk_size_bytes=chunk_size_bytes,
            compression=compression,
            custom_data={
                "fairsep.recorder": "fairsep_sim recorder",
                STREAM_RELIABILITY_KEY: reliability_name,
            },
        )
        self._recorded: dict[str, _RecordedTopic] = {}
        #: What the writer thread polls; replaced (never mutated) when a topic is added.
        self._polled: tuple[_RecordedTopic, ...] = ()
        self._clock_marks: list[tuple[int, int]] = []  # (receive time, sim time) [ns]
        self._sim_now_ns = 0
        # Subscriptions live on a node no executor spins: the writer thread takes their
        # messages directly, many per wake-up, instead of one executor callback per message.
        # Helper nodes are hidden (a leading "_"): `ros2 node list` and `ros2 param list` skip
        # them, since they have no parameter services to answer with.
        self._subscriber_node = Node(
            subscriber_node_name(self.get_name()),
            context=self.context,
            start_parameter_services=False,
            enable_rosout=False,
        )
        # Their message_lost event handlers live on a third node, checked by the writer thread
        # without waiting: in a wait set that blocks, rmw_fastrtps wakes them on every message.
        self._events_node = Node(
            f"_{self.get_name()}_events",
            context=self.context,
            start_parameter_services=False,
            enable_rosout=False,
        )
        # The helper nodes get the process's global ``-p use_sim_time:=true`` too: their time
        # sources would subscribe /clock, two more readers the simulator writes every tick to
        # (best-effort depth 1, never taken; bench/recording.py: each reader costs the publisher
        # tens of us per sample). Neither reads a clock.
        for helper in (self._subscriber_node, self._events_node):
            helper._time_source.ros_time_is_active = False
        self._events_executor = SingleThreadedExecutor(context=self.context)
        self._events_executor.add_node(self._events_node)
        self._events_lock = threading.Lock()
        self._events_checked = 0.0
        self._definitions = MessageDefinitionSource()
        self._bag = BackgroundBagWriter(
            writer,
            flush_period_s=flush_period_s,
            poll_period_s=poll_period_s,
            poll=self._take_all,
            autostart=False,
        )
        self._skipped: set[str] = set()
        self._finished = False
        #: The topic whose stamps give the sim time of log_time: /clock when recorded, else
        #: the state (its header stamp is the sim time of its step, the one /clock announces).
        self._time_topic = (
            topics.CLOCK_TOPIC if self._wanted(topics.CLOCK_TOPIC) else topics.STATE_TOPIC
        )
        self.get_logger().info(
            f"recording to {bag_dir} (chunk {chunk_size_bytes} B, {compression}, flush every "
            f"{flush_period_s} s, {'sim' if self._use_sim_time else 'system'} time)"
        )
        # Flow control of a lockstep loop (before the subscriptions, so that the simulator,
        # which waits for those, finds this publisher too): after every round of takes, the stamp
        # of the newest state taken. Published from the writer thread (publish is thread-safe).
        # Only a recorder of the state announces: a simulator that sees the publisher waits for it.
        self._progress_pub = (
            self.create_publisher(
                ClockMsg, topics.RECORDER_PROGRESS_TOPIC, topics.recorder_progress_qos()
            )
            if self._wanted(topics.STATE_TOPIC)
            else None
        )
        self._progress = ClockMsg()
        #: Stamp of the newest state taken [ns] (None: none yet), announced after every round.
        self._progress_ns: int | None = None
        for name, (type_name, qos_factory) in KNOWN_TOPICS.items():
            if self._wanted(name):
                self._subscribe(
                    name, type_name, _recorder_qos(qos_factory(), self._stream_reliability)
                )
        # Wall-clock (steady) timers: with use_sim_time a ROS-time timer would not fire before
        # /clock runs, and the run starts only once the recorder has matched the publishers.
        steady = Clock(clock_type=ClockType.STEADY_TIME)
        self._discovery_timer = self.create_timer(discovery_period_s, self._discover, clock=steady)
        self._matched: set[str] = set()
        self._status_pub = self.create_publisher(
            DiagnosticArray, topics.RECORDER_STATUS_TOPIC, topics.run_status_qos()
        )
        self._publish_status()
        self._matching_timer = self.create_timer(0.05, self._report_matches, clock=steady)
        self._bag.start()

    def _wanted(self, name: str) -> bool:
        if topics.is_run_status_topic(name):
            return False  # run orchestration chatter, not flight data
        return name in self._extra_topics or self._topics_regex.search(name) is not None

    def _publish_status(self) -> None:
        """Latch the recorder's status: the topics whose subscription matched a publisher."""
        status = DiagnosticStatus(
            level=DiagnosticStatus.OK,
            name="recorder",
            message=f"recording to {self.bag_dir}; {len(self._matched)} topic(s) matched",
            values=[KeyValue(key="matched", value=",".join(sorted(self._matched)))],
        )
        self._status_pub.publish(DiagnosticArray(header=Header(), status=[status]))

    def _subscribe(self, name: str, type_name: str, qos: QoSProfile) -> None:
        try:
            message_class = _message_class(type_name)
        except (ImportError, AttributeError, MessageDefinitionError) as error:
            self._skipped.add(name)
            self.get_logger().warning(f"not recording {name}: type {type_name} unusable ({error})")
            return
        recorded = _RecordedTopic(
            name=name, type_name=type_name, qos=qos, message_class=message_class
        )
        subscription = self._subscriber_node.create_subscription(
            message_class,
            name,
            _never_called,
            qos,
            raw=True,
            event_callbacks=SubscriptionEventCallbacks(
                message_lost=lambda lost: self._on_message_lost(recorded, lost)
            ),
        )
        with self._events_lock:
            for handler in subscription.event_handlers:
                self._subscriber_node.remove_waitable(handler)
                self._events_node.add_waitable(handler)
        recorded.subscription = subscription
        if name == self._time_topic:
            self._polled = (recorded, *self._polled)  # first: it dates the others
        else:
            self._polled = (*self._polled, recorded)
        self._recorded[name] = recorded
        self.get_logger().info(
            f"subscribed {name} [{type_name}] {qos.reliability.name.lower()} "
            f"{qos.durability.name.lower()} {qos.history.name.lower()}"
            + (f" depth {qos.depth}" if qos.history == HistoryPolicy.KEEP_LAST else "")
        )

    def _take_all(self) -> int:
        """Take every message the middleware holds for the recorder (writer thread).

        ``log_time``: the middleware's receive time (system clock), or with ``use_sim_time`` the
        sim time of the latest /clock message received before it. ``publish_time``: the
        publisher's source time stamp (system clock).
        """
        taken = 0
        put = self._bag.put
        sim_time = self._use_sim_time
        newest_state: bytes | None = None
        for recorded in self._polled:
            subscription = recorded.subscription
            if subscription is None:
                continue
            is_clock = sim_time and recorded.name == self._time_topic
            is_state = recorded.name == topics.STATE_TOPIC
            with subscription.handle:
                take = subscription.handle.take_message
                message_class = recorded.message_class
                while (result := take(message_class, True)) is not None:
                    data, info = result
                    received_ns = info["received_timestamp"]
                    if recorded.channel_id < 0:
                        self._register(recorded)
                    recorded.received += 1
                    gid = info["publisher_gid"]
                    recorded.sequences.observe(
                        gid["data"] if gid else None, info["publication_sequence_number"]
                    )
                    if is_clock:
                        self._sim_now_ns = _clock_ns(data)
                        self._clock_marks.append((received_ns, self._sim_now_ns))
                        log_time = self._sim_now_ns
                    elif sim_time:
                        log_time = self._sim_time_at(received_ns)
                    else:
                        log_time = received_ns
                    put((recorded.channel_id, log_time, info["source_timestamp"], data))
                    if is_state:
                        newest_state = data
                    taken += 1
        if len(self._clock_marks) > 1:
            del self._clock_marks[:-1]  # the latest mark dates messages of the next round
        if newest_state is not None:
            self._progress_ns = _clock_ns(newest_state)
        if self._progress_ns is not None:
            self._publish_progress(self._progress_ns)
        if time.monotonic() - self._events_checked >= EVENT_CHECK_PERIOD_S:
            self.check_events()
        return taken

    def _publish_progress(self, stamp_ns: int) -> None:
        """Announce the stamp of the newest state taken (RECORDER_PROGRESS_TOPIC)."""
        if self._progress_pub is None:
            return
        stamp = self._progress.clock
        stamp.sec, stamp.nanosec = divmod(stamp_ns, 1_000_000_000)
        self._progress_pub.publish(self._progress)

    def check_events(self) -> None:
        """Serve pending message_lost events (never waits; called from the writer thread)."""
        self._events_checked = time.monotonic()
        with self._events_lock:
            for _ in range(len(self._polled)):
                self._events_executor.spin_once(timeout_sec=0.0)

    def _sim_time_at(self, received_ns: int) -> int:
        """Sim time of the latest /clock message received before ``received_ns`` (0 if none)."""
        marks = self._clock_marks
        index = bisect.bisect_right(marks, (received_ns, 2**63)) - 1
        return marks[index][1] if index >= 0 else (marks[0][1] if marks else 0)

    def _on_message_lost(self, recorded: _RecordedTopic, lost: Any) -> None:
        """The middleware reports samples this subscription will never receive."""
        recorded.missed = int(lost.total_count)
        self.get_logger().warning(
            f"{recorded.name}: {lost.total_count_change} message(s) lost before receipt "
            f"({lost.total_count} so far)"
        )

    def _offered_qos(self, recorded: _RecordedTopic) -> tuple[Qos, ...]:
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

    def _report_matches(self) -> None:
        """Log ``matched <topic>`` and republish the status once a topic has matched a publisher.

        The ``scenario`` tool waits for the status (RECORDER_STATUS_TOPIC) before it starts the
        simulator, so no message of the run is published before the recorder can receive it.
        """
        before = len(self._matched)
        for name, recorded in list(self._recorded.items()):
            if name in self._matched or recorded.subscription is None:
                continue
            count = recorded.subscription.get_publisher_count()
            if count > 0:
                self._matched.add(name)
                self.get_logger().info(f"matched {name} ({count} publisher(s))")
        if len(self._matched) != before:
            self._publish_status()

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
                history=HistoryPolicy.KEEP_ALL,
                depth=max(1, *(int(p.depth) for p in profiles)),
                # latched: reliable (their history); streams: stream_reliability
                reliability=ReliabilityPolicy.BEST_EFFORT
                if not reliable
                else (ReliabilityPolicy.RELIABLE if latched else self._stream_reliability),
                durability=DurabilityPolicy.TRANSIENT_LOCAL
                if latched
                else DurabilityPolicy.VOLATILE,
            )
            self._subscribe(name, type_names[0], qos)

    def _before_finish(self) -> None:
        """Last look at loss events; store topics without messages (as rosbag2 does)."""
        self.check_events()
        for recorded in self._recorded.values():
            if recorded.channel_id < 0:
                self._register(recorded)
        unseen = {r.name: r.sequences.unseen for r in self._recorded.values()}
        self._bag.writer.custom_data[UNSEEN_KEY] = ",".join(
            f"{name}={count}" for name, count in sorted(unseen.items()) if count
        )

    @property
    def received_total(self) -> int:
        """Messages received so far over all topics."""
        return sum(r.received for r in self._recorded.values())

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
        error: BagError | None = None
        try:
            summary = self._bag.close(before_finish=self._before_finish)
            written = summary.counts
        except BagError as failure:
            error = failure
            written = self._bag.writer.counts
        for recorded in self._recorded.values():
            if recorded.subscription is not None:
                for handler in recorded.subscription.event_handlers:  # back to their node
                    self._events_node.remove_waitable(handler)
                    self._subscriber_node.add_waitable(handler)
                self._subscriber_node.destroy_subscription(recorded.subscription)
                recorded.subscription = None
        self._subscriber_node.destroy_node()
        self._events_executor.shutdown(timeout_sec=1.0)
        self._events_node.destroy_node()
        logger = self.get_logger()
        total_received = total_written = total_missed = total_unseen = 0
        for name in sorted(self._recorded):
            recorded = self._recorded[name]
            count = written.get(name, 0)
            total_received += recorded.received
            total_written += count
            total_missed += recorded.missed
            total_unseen += recorded.sequences.unseen
            logger.info(
                f"{name}: received={recorded.received} written={count} "
                f"lost={recorded.received - count} missed={recorded.missed}"
                f" unseen={recorded.sequences.unseen}"
            )
        lost = total_received - total_written
        line = (
            f"total: received={total_received} written={total_written} lost={lost} "
            f"missed={total_missed} unseen={total_unseen} bag={self.bag_dir}; "
            f"cpu {time.process_time() - self._cpu_start_s:.2f} s"
        )
        if error is not None:
            logger.error(f"{line}; writing failed: {error}")
        elif lost or total_missed or total_unseen:
            logger.warning(line)
        else:
            logger.info(line)
        return error is None and lost == 0


def main(args: Sequence[str] | None = None) -> int:
    """Entry point of ``ros2 run fairsep_sim recorder``; exit code 0 when nothing was lost.

    SIGINT and SIGTERM stop the spin loop (rclpy's own handlers are not installed, so the
    context stays valid while the bag is finished and the summary is logged).
    """
    try:
        init_or_refuse(args, signal_handler_options=SignalHandlerOptions.NO)
    except ParameterError as error:
        print(f"recorder: {error}", file=sys.stderr)
        return EXIT_INVALID_INPUT
    stop_requested: list[int] = []

    def request_stop(signum: int, _frame: object) -> None:
        stop_requested.append(signum)

    previous = {s: signal.signal(s, request_stop) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        node = RecorderNode()
    except (BagError, ValueError) as error:
        print(f"recorder: {error}", file=sys.stderr)
        rclpy.try_shutdown()
        return EXIT_INVALID_INPUT
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    try:
        while not stop_requested and rclpy.ok():
            executor.spin_once(timeout_sec=0.1)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        ok = node.finish()
        executor.shutdown(timeout_sec=1.0)
        node.destroy_node()
        rclpy.try_shutdown()
        for signum, handler in previous.items():
            signal.signal(signum, handler)
    return EXIT_OK if ok else EXIT_FAILED  # stopped by SIGINT/SIGTERM is its normal end


if __name__ == "__main__":
    sys.exit(main(sys.argv))
