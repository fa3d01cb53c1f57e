"""recorder: records every /fairsep/* topic, /clock and /diagnostics as raw CDR into a rosbag2 bag.

Batch path (``stream_source:=batch``, the default): the per-step streams (state, disturbance,
/clock, command, controller status) come in the simulator's and the controller's record batches
(``/fairsep/record/batch``, :mod:`fairsep_common.ros.record_batch`): one delivery per batch, not
per sample. Each batch is unpacked into the same channels, log times and bytes a per-message
recording gets, and accepted only from the node that owns its topics (``simulator_node``,
``controller_node``; docs/recording.md, "Provenance"). Foreign publishers on the per-step topics
are counted (a counting subscription exists only while the graph lists one), on the latched loop
topics written apart (``/fairsep/record/foreign/<name>``) and counted; the counts are stored in
the bag's ``custom_data`` (``fairsep.recorder.foreign``).

Subscriptions are raw (the CDR bytes, never deserialised). The known topics of
:mod:`fairsep_common.ros.topics` not in the batches are subscribed at start-up: latched topics
with their publishers' profile (reliable, transient-local, so their history arrives); volatile
streams KEEP_ALL with ``stream_reliability`` (default best-effort: half the publishers'
per-sample cost of a reliable reader, bench/recording.py; what it misses shows as ``unseen``;
``reliable``: a busy recorder makes the middleware wait instead). With
``stream_source:=messages`` the per-step streams are subscribed that way too. The ROS graph is
polled every ``discovery_period_s`` for further topics matching ``topics_regex``, subscribed
with a QoS adapted to their publishers.

Per-message path: the subscriptions sit on a node no executor spins; the writer thread of
:class:`~fairsep_common.bag.writer.BackgroundBagWriter` wakes every ``poll_period_s``, takes every
pending message straight from each subscription (bytes + MessageInfo, one C call each) and
writes it. One wake-up serves many messages, instead of one executor round per message. The
MCAP file is chunked and flushed every ``flush_period_s`` (batch path: at most
``durable_period_s`` after what a round took, and at once when the batches pause for longer
than 2.5 batch periods: the loop waits, or the run ended); a
recorder killed with SIGKILL leaves a file that ``recover-bag`` makes readable again. A write
error (a full disk) is logged when it happens and stops the recording; the bag is closed as it
is and marked partial, and the process exits 4.

Flow control: after a round of takes, once what it took is written (batch path: flushed to the
file, so a kill cannot take back what was announced), the writer thread publishes the stamp of
the newest state taken so far on ``/fairsep/run/recorder_progress`` (rosgraph_msgs/Clock, not
recorded) if it is new, and the last one again every 0.1 s, so that a lost announcement is
replaced (each announcement costs the simulator's process a delivery, so not one per 10 ms
round). A lockstep simulator flies at
most ``recorder_window_steps`` steps ahead of that, so a recorder that falls behind (a stall
under load) slows the loop down instead of losing best-effort samples. A recorder that does not
record the state announces nothing (no publisher).

Time stamps (docs/recording.md, "Format"): with ``use_sim_time``, ``log_time`` is sim time: a
batch entry's is the sim time of its step, as its publisher gave it; a message arriving on its
own topic gets the latest /clock the simulator published before it (batch path), or the latest
/clock taken before it (per-message path). Without it, the reception stamp (system clock).
``publish_time`` is the publisher's source time stamp (batch entries: its clock read just before
publication).

Loss accounting: per topic, ``received`` (taken from the middleware), ``written`` (to the bag),
``lost = received - written``, and ``missed``: samples the middleware reports as lost before
receipt (``message_lost`` events, e.g. a publisher's KEEP_LAST history overwrote samples the
recorder had not acknowledged yet), and ``unseen``: samples its publishers' sequence numbers say
were published but never received (e.g. what a restarted controller sent before the recorder
matched its new writer; :class:`~fairsep_common.integrity.SequenceTracker`; batch path: the
batches' ``topic_first``). ``unseen`` per topic is stored in the bag's ``custom_data``
(``fairsep.recorder.unseen``).
"""

from __future__ import annotations

import bisect
import contextlib
import importlib
import json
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
from rclpy.timer import Timer
from rosgraph_msgs.msg import Clock as ClockMsg
from std_msgs.msg import Header

from fairsep_common.bag.batch import BatchError, decode_batch, foreign_topic
from fairsep_common.bag.definitions import (
    MessageDefinitionError,
    MessageDefinitionSource,
    normalize_type_name,
)
from fairsep_common.bag.metadata import BagError, Qos, TopicSpec, qos_profile
from fairsep_common.bag.reader import RECORDER_FOREIGN_KEY
from fairsep_common.bag.writer import BackgroundBagWriter, BagWriter, MessageBlock
from fairsep_common.exit_codes import EXIT_FAILED, EXIT_INCOMPLETE, EXIT_INVALID_INPUT, EXIT_OK
from fairsep_common.integrity import DEFAULT_DISCOVERY_GRACE_S, UNNAMED, SequenceTracker
from fairsep_common.ros import topics
from fairsep_common.ros.parameters import (
    ParameterError,
    declare,
    descriptor,
    init_or_refuse,
    refuse_unknown_parameters,
)
from fairsep_common.ros.provenance import message_source, publisher_owners
from fairsep_common.ros.record_batch import BATCH_PERIOD_S
from fairsep_msgs.msg import RecordBatch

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
DURABLE_PERIOD = descriptor(
    "batch path: longest wall time what the recorder took stays unflushed while samples stream"
    " in (a pause of the batches flushes at once); a kill loses at most that much [s]",
    floating_range=(0.001, 10.0),
)
DISCOVERY_PERIOD = descriptor("wall time between polls of the ROS graph for new topics [s]")
COMPRESSION = descriptor("MCAP chunk compression", constraints="zstd, lz4 or none")
POLL_PERIOD = descriptor("wall time between the writer thread's takes [s]")
STREAM_RELIABILITY = descriptor(
    "reliability of the recorder's subscriptions to volatile streams (latched topics: reliable)",
    constraints="best_effort or reliable",
)
STREAM_SOURCE = descriptor(
    "where the per-step streams come from: the nodes' record batches, or one subscription per"
    " topic (the per-message path)",
    constraints="batch or messages",
)
STREAM_SOURCES = ("batch", "messages")
OWNER_NODE = descriptor(
    "node whose publishers own its loop topics (relative names resolve in the recorder's"
    " namespace); other publishers' messages are counted as foreign, not recorded as the flight's"
)
#: Loop topics and the node (parameter) that owns them: only the owner's messages are recorded.
LOOP_TOPIC_OWNERS = {
    topics.STATE_TOPIC: "simulator_node",
    topics.AERO_DISTURBANCE_TOPIC: "simulator_node",
    topics.SEPARATION_TOPIC: "simulator_node",
    topics.CLOCK_TOPIC: "simulator_node",
    topics.ELEVATOR_COMMAND_TOPIC: "controller_node",
    topics.CONTROLLER_STATUS_TOPIC: "controller_node",
    topics.GAIN_SET_TOPIC: "controller_node",
}
#: The per-step loop topics the owners hand over in record batches (the rest: per message).
BATCHED_TOPICS = frozenset(
    {
        topics.STATE_TOPIC,
        topics.AERO_DISTURBANCE_TOPIC,
        topics.CLOCK_TOPIC,
        topics.ELEVATOR_COMMAND_TOPIC,
        topics.CONTROLLER_STATUS_TOPIC,
    }
)
#: Messages taken per round from each subscription that counts a foreign publisher's messages
#: on a batched topic; the rest is dropped by the middleware (keep-last FOREIGN_COUNT_DEPTH) and
#: still counted, from the publisher's sequence numbers. Bounds what a flood costs the recorder.
#: Wall time after which an unchanged progress is announced again [s] (best effort: a lost
#: announcement costs a waiting loop at most this long).
PROGRESS_REPEAT_S = 0.1
FOREIGN_TAKES_PER_ROUND = 200
FOREIGN_COUNT_DEPTH = 100
#: Messages of not-yet-named publishers held for judgement (beyond: judged unknown at once).
MAX_HELD = 4096
STREAM_RELIABILITIES = {
    "best_effort": ReliabilityPolicy.BEST_EFFORT,
    "reliable": ReliabilityPolicy.RELIABLE,
}


def subscriber_node_name(recorder_name: str) -> str:
    """The hidden node holding the recorder's subscriptions (the simulator waits for it)."""
    return f"_{recorder_name}_subscriptions"


#: ``custom_data`` key of the foreign messages counted (fairsep_common.bag.reader).
FOREIGN_KEY = RECORDER_FOREIGN_KEY
#: ``custom_data`` key of where the per-step streams came from (``batch`` or ``messages``).
STREAM_SOURCE_KEY = "fairsep.recorder.stream_source"
#: ``custom_data`` key of the per-topic unseen counts (``topic=n,...``; empty: none unseen).
UNSEEN_KEY = "fairsep.recorder.unseen"
#: ``custom_data`` key of the reliability the volatile streams were recorded with.
STREAM_RELIABILITY_KEY = "fairsep.recorder.stream_reliability"

#: How often the writer thread serves message_lost events [s].
EVENT_CHECK_PERIOD_S = 0.2


#: A subscription handle's take: (CDR bytes, MessageInfo), None when nothing is pending.
_Take = Callable[[Any, bool], "tuple[bytes, Any] | None"]


def _qualified(node_name: str, namespace: str) -> str:
    """A node name made fully qualified (a relative one in ``namespace``)."""
    return node_name if node_name.startswith("/") else f"{namespace}/{node_name}"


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
    #: Fully qualified node whose publishers own the topic ('' = anyone's messages are recorded).
    owner: str = ""
    #: Taken from the record batches (no subscription of its own while no foreign publisher).
    batched: bool = False
    #: Channel of a foreign publisher's messages (latched loop topics; -1: none yet).
    foreign_channel: int = -1

    @property
    def latched_loop(self) -> bool:
        """A loop topic with an owner, subscribed per message with its latched history."""
        return bool(self.owner) and self.qos.durability == DurabilityPolicy.TRANSIENT_LOCAL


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
        durable_period_s = float(declare(self, "durable_period_s", 0.25, DURABLE_PERIOD))
        discovery_period_s = float(declare(self, "discovery_period_s", 0.5, DISCOVERY_PERIOD))
        compression = str(declare(self, "compression", "zstd", COMPRESSION))
        poll_period_s = float(declare(self, "poll_period_s", 0.01, POLL_PERIOD))
        reliability_name = str(
            declare(self, "stream_reliability", "best_effort", STREAM_RELIABILITY)
        )
        self.stream_source = str(declare(self, "stream_source", "batch", STREAM_SOURCE))
        owners = {
            parameter: str(declare(self, parameter, default, OWNER_NODE))
            for parameter, default in (
                ("simulator_node", "simulator"),
                ("controller_node", "controller"),
            )
        }
        refuse_unknown_parameters(self)
        if self.stream_source not in STREAM_SOURCES:
            raise ValueError(
                f"stream_source {self.stream_source!r}: expected one of {', '.join(STREAM_SOURCES)}"
            )
        namespace = self.get_namespace().rstrip("/")
        #: Loop topic -> fully qualified owner node (its publishers' messages are the flight's).
        self._owner_of_topic = {
            topic: _qualified(owners[parameter], namespace)
            for topic, parameter in LOOP_TOPIC_OWNERS.items()
            if owners[parameter]
        }
        self._batching = self.stream_source == "batch"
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
                STREAM_SOURCE_KEY: self.stream_source,
            },
        )
        self._recorded: dict[str, _RecordedTopic] = {}
        #: Logs ``matched <topic>`` until every recorded topic has matched (_report_matches).
        self._matching_timer: Timer | None = None
        #: What the writer thread polls; replaced (never mutated) when a topic is added.
        self._polled: tuple[_RecordedTopic, ...] = ()
        self._clock_marks: list[tuple[int, int]] = []  # (receive time, sim time) [ns]
        self._sim_now_ns = 0
        # Batch path: the simulator's /clock entries as (publish time, sim time) [ns], which date
        # the messages that still arrive one by one (latched topics, /diagnostics); those wait
        # in _undated until a batch covers their publication.
        self._batch_marks: list[tuple[int, int]] = []
        self._undated: list[tuple[_RecordedTopic, int, int, bytes, bool]] = []
        #: Foreign messages counted: topic -> "<node or 'unknown'> <gid prefix>" -> count.
        self._foreign: dict[str, dict[str, int]] = {}
        #: Publisher GID -> owning node as the graph named it (cached once named).
        self._owners: dict[bytes, str] = {}
        #: Messages of publishers the graph has not named yet: (topic, data, info, first seen).
        self._held: list[tuple[str, bytes, Any, float, int]] = []
        self._held_gids: set[bytes] = set()
        #: Per (batch publisher, topic): messages accounted so far (topic_first bookkeeping).
        self._batch_counts: dict[tuple[bytes, str], int] = {}
        self._batch_sequences = SequenceTracker()
        self._batches_received = 0
        #: Batched topics with a foreign publisher in the graph (set by the discovery poll) and
        #: the subscriptions that count its messages (made and taken by the writer thread).
        self._foreign_present: frozenset[str] = frozenset()
        self._counting: dict[str, Subscription[Any]] = {}
        self.foreign_taken = 0
        #: Per batched topic, per foreign publisher: the last sequence number counted.
        self._foreign_sequences: dict[str, dict[str, int]] = {}
        self.write_error: BaseException | None = None
        self.stop_requested = threading.Event()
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
            flush_after_poll=self._batching,
            durable_period_s=durable_period_s,
            # A running loop hands over a batch every BATCH_PERIOD_S: a longer silence is a
            # pause (the loop waits for this recorder's progress, or the run ended).
            quiet_period_s=2.5 * BATCH_PERIOD_S,
            on_error=self._on_write_error,
            after_cycle=self._announce_progress,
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
        #: Wall time (monotonic) of the last progress announcement.
        self._announced_at = 0.0
        #: ... and of the newest state taken, announced once written.
        self._taken_ns: int | None = None
        self._batch_sub: Subscription[Any] | None = None
        for name, (type_name, qos_factory) in KNOWN_TOPICS.items():
            if not self._wanted(name):
                continue
            if self._batching and name in BATCHED_TOPICS:
                self._add_batched(name, type_name, qos_factory())
            else:
                self._subscribe(
                    name, type_name, _recorder_qos(qos_factory(), self._stream_reliability)
                )
        if self._batching:
            self._batch_sub = self._subscriber_node.create_subscription(
                RecordBatch,
                topics.RECORD_BATCH_TOPIC,
                _never_called,
                QoSProfile(
                    history=HistoryPolicy.KEEP_ALL,
                    depth=topics.RECORD_BATCH_DEPTH,
                    reliability=ReliabilityPolicy.RELIABLE,
                    durability=DurabilityPolicy.VOLATILE,
                ),
                raw=True,
            )
            self.get_logger().info(
                f"per-step streams from {topics.RECORD_BATCH_TOPIC}: "
                + ", ".join(sorted(n for n, r in self._recorded.items() if r.batched))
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
        if topics.is_run_status_topic(name) or topics.is_record_topic(name):
            return False  # run orchestration chatter and the recorder's own: not flight data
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
            name=name,
            type_name=type_name,
            qos=qos,
            message_class=message_class,
            # Per message, provenance is judged on the latched loop topics; the per-step ones
            # get it on the batch path (stream_source messages records what arrives, as before).
            owner=self._owner_of_topic.get(name, "")
            if qos.durability == DurabilityPolicy.TRANSIENT_LOCAL
            else "",
        )
        if recorded.latched_loop:
            # A deeper reader than the publishers' history (depth is not matched): a flood of
            # a foreign publisher cannot push the owner's latched messages out before a take.
            qos = QoSProfile(
                history=qos.history,
                depth=max(int(qos.depth), FOREIGN_COUNT_DEPTH),
                reliability=qos.reliability,
                durability=qos.durability,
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
        self._load_definition(type_name)
        if self._matching_timer is not None and self._matching_timer.is_canceled():
            self._matching_timer.reset()  # a topic to match again (see _report_matches)
        self.get_logger().info(
            f"subscribed {name} [{type_name}] {qos.reliability.name.lower()} "
            f"{qos.durability.name.lower()} {qos.history.name.lower()}"
            + (f" depth {qos.depth}" if qos.history == HistoryPolicy.KEEP_LAST else "")
        )

    def _take_all(self) -> int:
        """Take every message the middleware holds for the recorder (writer thread).

        ``log_time``: the middleware's receive time (system clock), or with ``use_sim_time`` the
        sim time of the latest /clock message received before it (batch path: the sim time the
        batch entry carries, and for per-message topics the latest /clock the simulator
        published before the message). ``publish_time``: the publisher's source time stamp
        (system clock; batch entries: the publisher's clock read just before publication).
        """
        taken = 0
        put = self._bag.put
        sim_time = self._use_sim_time
        newest_state: int | None = None
        now = time.monotonic()
        if self._held:
            self._judge_held(now)
        if self._batch_sub is not None:
            batch_taken, newest_state = self._take_batches(now)
            taken += batch_taken
        for recorded in self._polled:
            subscription = recorded.subscription
            if subscription is None:
                continue
            is_clock = sim_time and not self._batching and recorded.name == self._time_topic
            is_state = recorded.name == topics.STATE_TOPIC
            owner = recorded.owner
            # A flood on a latched loop topic costs at most this many takes per round (its
            # reader keeps the newest FOREIGN_COUNT_DEPTH; the owner's few messages fit).
            limit = FOREIGN_TAKES_PER_ROUND if recorded.latched_loop else 2**62
            with subscription.handle:
                take: _Take = subscription.handle.take_message
                message_class = recorded.message_class
                while limit and (result := take(message_class, True)) is not None:
                    limit -= 1
                    data, info = result
                    received_ns = info["received_timestamp"]
                    if is_clock:
                        log_time = _clock_ns(data)
                    elif sim_time and not self._batching:
                        log_time = self._sim_time_at(received_ns)
                    else:
                        log_time = received_ns
                    if owner and self._judge(recorded.name, data, info, now, log_time) is not True:
                        continue  # foreign (counted) or held until its node is named
                    self._note_received(recorded, info)
                    taken += 1
                    if self._batching and sim_time:
                        self._undated.append(
                            (recorded, info["source_timestamp"], received_ns, data, False)
                        )
                        continue
                    if is_clock:  # sim time only from the owner's /clock (judged above)
                        self._sim_now_ns = log_time
                        self._clock_marks.append((received_ns, log_time))
                    put((recorded.channel_id, log_time, info["source_timestamp"], data))
                    if is_state:
                        newest_state = _clock_ns(data)
        if self._counting or self._foreign_present:
            self._take_counting()
        if self._undated:
            self._date_undated(final=False)
        if len(self._clock_marks) > 1:
            del self._clock_marks[:-1]  # the latest mark dates messages of the next round
        if newest_state is not None:
            self._taken_ns = newest_state
        if time.monotonic() - self._events_checked >= EVENT_CHECK_PERIOD_S:
            self.check_events()
        return taken

    def _note_received(self, recorded: _RecordedTopic, info: Any) -> None:
        """Count one received message of ``recorded`` (registering its channel on the first)."""
        if recorded.channel_id < 0:
            self._register(recorded)
        recorded.received += 1
        gid = info["publisher_gid"]
        recorded.sequences.observe(
            gid["data"] if gid else None, info["publication_sequence_number"]
        )

    # --- the batch path -----------------------------------------------------------------------
    def _add_batched(self, name: str, type_name: str, qos: QoSProfile) -> None:
        """A per-step topic taken from the owners' record batches (no subscription of its own)."""
        self._recorded[name] = _RecordedTopic(
            name=name,
            type_name=type_name,
            qos=qos,
            owner=self._owner_of_topic.get(name, ""),
            batched=True,
        )
        self._load_definition(type_name)

    def _load_definition(self, type_name: str) -> None:
        """Load a type's definition and hash now (cached): the first message of each topic
        then costs the writer thread no parsing (which, in the per-message path, held the
        first rounds long enough to date the first statuses a quarter second late)."""
        with contextlib.suppress(MessageDefinitionError):  # _register warns on first message
            self._definitions.definition(type_name)
            self._definitions.type_hash(type_name)

    def _take_batches(self, now: float) -> tuple[int, int | None]:
        """Take every record batch; unpack the owners' ones into their topics' channels.

        Returns the entries written and the stamp of the newest state among them [ns].
        """
        assert self._batch_sub is not None
        taken = 0
        newest_state: int | None = None
        subscription = self._batch_sub
        with subscription.handle:
            take: _Take = subscription.handle.take_message
            while (result := take(RecordBatch, True)) is not None:
                data, info = result
                gid, sequence = message_source(info)
                self._batch_sequences.observe(gid, sequence)
                self._batches_received += 1
                owner = self._judge(topics.RECORD_BATCH_TOPIC, data, info, now, 0)
                if isinstance(owner, str):
                    written, state_ns = self._unpack(data, gid or b"", owner)
                    taken += written
                    if state_ns is not None:
                        newest_state = state_ns
        return taken, newest_state

    def _unpack(self, data: bytes, gid: bytes, owner: str) -> tuple[int, int | None]:
        """Write the entries of one batch of ``owner`` (entries of topics it does not own are
        counted as foreign). Returns the entries written and the newest state's stamp [ns]."""
        try:
            batch = decode_batch(data)
        except BatchError as error:
            self.get_logger().warning(f"{topics.RECORD_BATCH_TOPIC}: unreadable batch ({error})")
            return 0, None
        if batch.awaited:  # its owner waits for the progress past it: written at once
            self._bag.flush_soon()
        table: list[_RecordedTopic | None] = []
        counts = [0] * len(batch.topics)
        for index in batch.topic_index:
            counts[index] += 1
        for position, name in enumerate(batch.topics):
            recorded = self._recorded.get(name)
            if recorded is None or not recorded.batched or recorded.owner != owner:
                table.append(None)
                self._count_foreign(name, owner, gid, counts[position])
                continue
            table.append(recorded)
            key = (gid, name)
            first = batch.topic_first[position]
            seen = self._batch_counts.get(key, 0)
            if first > seen:
                recorded.sequences.unseen += first - seen
            self._batch_counts[key] = max(seen, first + counts[position])
        # The entries as one block (BagWriter.write_many): per entry only a channel lookup.
        channel_of = [-1] * len(table)
        clock_index = state_index = -1
        for position, recorded in enumerate(table):
            if recorded is None or not counts[position]:
                continue
            if recorded.channel_id < 0:
                self._register(recorded)
            recorded.received += counts[position]
            channel_of[position] = recorded.channel_id
            if recorded.name == topics.CLOCK_TOPIC:
                clock_index = position
            elif recorded.name == topics.STATE_TOPIC:
                state_index = position
        entries = batch.topic_index
        logs = batch.log_time_ns
        publish = batch.publish_time_ns
        messages = batch.messages
        if any(recorded is None and counts[p] for p, recorded in enumerate(table)):
            kept = [k for k, index in enumerate(entries) if channel_of[index] >= 0]
            entries = tuple(entries[k] for k in kept)
            logs = tuple(logs[k] for k in kept)
            publish = tuple(publish[k] for k in kept)
            messages = tuple(messages[k] for k in kept)
        if not entries:
            return 0, None
        if clock_index >= 0:
            self._batch_marks.extend(
                (publish_ns, log_ns)
                for index, publish_ns, log_ns in zip(entries, publish, logs, strict=True)
                if index == clock_index
            )
        newest_state: int | None = None
        if state_index >= 0:
            for k in range(len(entries) - 1, -1, -1):
                if entries[k] == state_index:
                    newest_state = logs[k]
                    break
        channels = [channel_of[index] for index in entries]
        self._bag.put(
            MessageBlock(channels, logs if self._use_sim_time else publish, publish, messages)
        )
        return len(entries), newest_state

    def _date_undated(self, final: bool) -> None:
        """Write the per-message topics' messages whose log time the batches now give: the sim
        time of the latest /clock the simulator published before the message (0 before any).
        ``final``: write all (the recording ends; no later batch will come)."""
        marks = self._batch_marks
        newest = marks[-1][0] if marks else -1
        keep: list[tuple[_RecordedTopic, int, int, bytes, bool]] = []
        for entry in self._undated:
            recorded, source_ns, _received_ns, data, foreign = entry
            if source_ns > newest and not final:
                keep.append(entry)
                continue
            index = bisect.bisect_right(marks, (source_ns, 2**63)) - 1
            log_time = marks[index][1] if index >= 0 else 0
            channel = recorded.foreign_channel if foreign else recorded.channel_id
            if final:
                self._bag.writer.write(channel, log_time, data, source_ns)
            else:
                self._bag.put((channel, log_time, source_ns, data))
        self._undated = keep
        if keep:
            oldest = min(entry[1] for entry in keep)
            index = max(bisect.bisect_right(marks, (oldest, 2**63)) - 1, 0)
        else:
            index = len(marks) - 1
        if index > 0:
            del marks[:index]

    # --- provenance ---------------------------------------------------------------------------
    def _owner(self, topic: str, gid: bytes) -> str | None:
        """The node owning publisher ``gid`` of ``topic`` (UNNAMED: listed, not named; None:
        not listed); cached once named."""
        owner = self._owners.get(gid)
        if owner is not None:
            return owner
        owner = publisher_owners(self, topic).get(gid)
        if owner:
            self._owners[gid] = owner
        return owner

    def _judge(
        self, topic: str, data: bytes, info: Any, now: float, log_time: int
    ) -> str | bool | None:
        """Whose message this is: True if the topic's owner's (per-message topics), the owner's
        name (batches), False if foreign (counted; latched topics: written to the foreign
        channel), None if held until the graph names the publisher's node (``log_time``: the
        one it gets on the per-message path, kept with it)."""
        gid, _sequence = message_source(info)
        if gid is not None and gid in self._held_gids:
            owner = None  # judged in order with its held messages (no graph query per message)
        else:
            owner = self._owner(topic, gid) if gid is not None else None
        if gid is not None and not owner and len(self._held) < MAX_HELD:
            self._held.append((topic, data, info, now, log_time))
            self._held_gids.add(gid)
            return None
        return self._verdict(topic, data, info, gid, owner or "")

    def _verdict(
        self, topic: str, data: bytes, info: Any, gid: bytes | None, owner: str
    ) -> str | bool:
        if topic == topics.RECORD_BATCH_TOPIC:
            if owner and owner in self._owner_of_topic.values():
                return owner
            try:
                batch = decode_batch(data)
            except BatchError:
                return False
            for name in batch.topics:
                self._count_foreign(
                    name,
                    owner,
                    gid or b"",
                    sum(1 for t in batch.topic_index if batch.topics[t] == name),
                )
            return False
        recorded = self._recorded[topic]
        if owner == recorded.owner:
            return True
        self._count_foreign(topic, owner, gid or b"", 1)
        if recorded.subscription is not None and not recorded.batched:
            self._write_foreign(recorded, data, info)
        return False

    def _judge_held(self, now: float) -> None:
        """Judge the held messages whose publisher the graph now names (or whose grace ran
        out), oldest first; accepted ones are recorded as if they had just arrived."""
        held, self._held = self._held, []
        self._held_gids = set()
        graph: dict[str, dict[bytes, str]] = {}  # one graph query per topic and round
        for position, (topic, data, info, since, log_time) in enumerate(held):
            gid, _sequence = message_source(info)
            owner = self._owners.get(gid) if gid is not None else None
            if gid is not None and owner is None:
                if topic not in graph:
                    graph[topic] = publisher_owners(self, topic)
                owner = graph[topic].get(gid)
                if owner:
                    self._owners[gid] = owner
            if not owner and now - since < DEFAULT_DISCOVERY_GRACE_S:
                self._held = held[position:] + self._held
                self._held_gids = {g for h in self._held if (g := message_source(h[2])[0])}
                return
            verdict = self._verdict(topic, data, info, gid, owner or "")
            if verdict is False:
                continue
            if topic == topics.RECORD_BATCH_TOPIC:
                self._unpack(data, gid or b"", str(verdict))
                continue
            recorded = self._recorded[topic]
            self._note_received(recorded, info)
            source_ns = info["source_timestamp"]
            if self._batching and self._use_sim_time:
                self._undated.append((recorded, source_ns, info["received_timestamp"], data, False))
            else:
                self._bag.put((recorded.channel_id, log_time, source_ns, data))

    def _count_foreign(self, topic: str, owner: str, gid: bytes, count: int) -> None:
        if count <= 0:
            return
        label = f"{owner or 'unknown'} {gid[:8].hex() or '?'}"
        per_topic = self._foreign.setdefault(topic, {})
        if label not in per_topic:
            self.get_logger().warning(
                f"{topic}: messages of a foreign publisher ({label}) are not recorded as the"
                " flight's; counted"
            )
        per_topic[label] = per_topic.get(label, 0) + count

    def _write_foreign(self, recorded: _RecordedTopic, data: bytes, info: Any) -> None:
        """A latched loop topic's foreign message: into its own topic, never mixed in."""
        if recorded.foreign_channel < 0:
            recorded.foreign_channel = self._bag.add_topic(
                TopicSpec(
                    name=foreign_topic(recorded.name),
                    type=recorded.type_name,
                    message_definition=self._definitions.definition(recorded.type_name),
                    type_description_hash=self._definitions.type_hash(recorded.type_name),
                    offered_qos_profiles=(qos_record(recorded.qos),),
                )
            )
        source_ns = info["source_timestamp"]
        if self._batching and self._use_sim_time:
            self._undated.append((recorded, source_ns, info["received_timestamp"], data, True))
            return
        received_ns = info["received_timestamp"]
        log_time = self._sim_time_at(received_ns) if self._use_sim_time else received_ns
        self._bag.put((recorded.foreign_channel, log_time, source_ns, data))

    def _take_counting(self) -> None:
        """Count the foreign publishers' messages on batched topics (writer thread): subscribe
        while the graph lists one, take at most FOREIGN_TAKES_PER_ROUND per round, count each
        foreign publisher by its sequence numbers (what it published, taken or not)."""
        present = self._foreign_present
        for name in present - self._counting.keys():
            recorded = self._recorded[name]
            self._counting[name] = self._subscriber_node.create_subscription(
                _message_class(recorded.type_name),
                name,
                _never_called,
                QoSProfile(
                    history=HistoryPolicy.KEEP_LAST,
                    depth=FOREIGN_COUNT_DEPTH,
                    reliability=ReliabilityPolicy.BEST_EFFORT,
                    durability=DurabilityPolicy.VOLATILE,
                ),
                raw=True,
            )
            self.get_logger().warning(f"{name}: a foreign publisher is in the graph; counting it")
        for name, subscription in list(self._counting.items()):
            owner_expected = self._recorded[name].owner
            last = self._foreign_sequences.setdefault(name, {})
            with subscription.handle:
                take: _Take = subscription.handle.take_message
                for _ in range(FOREIGN_TAKES_PER_ROUND):
                    result = take(subscription.msg_type, True)
                    if result is None:
                        break
                    self.foreign_taken += 1
                    gid, sequence = message_source(result[1])
                    if gid is None:
                        continue
                    owner = self._owner(name, gid) or ""
                    if owner == owner_expected:
                        continue
                    label = f"{owner or 'unknown'} {gid[:8].hex()}"
                    previous = last.get(label, 0)
                    if sequence is not None and sequence > previous:
                        last[label] = sequence
                        self._count_foreign(name, owner, gid, sequence - previous)
            if name not in present:
                self._subscriber_node.destroy_subscription(subscription)
                del self._counting[name]

    def _on_write_error(self, error: BaseException) -> None:
        """The writer thread stopped on an error (e.g. a full disk): say so now, stop."""
        self.write_error = error
        self.get_logger().error(
            f"writing {self.bag_dir} failed: {type(error).__name__}: {error}; stopping the"
            " recording (the bag keeps every chunk written before)"
        )
        self.stop_requested.set()

    def _announce_progress(self, durable: bool) -> None:
        """After a cycle: announce the newest state taken once it is written (batch path:
        flushed to the file; ``durable``); repeat the last one announced every
        PROGRESS_REPEAT_S, so a lost announcement is superseded (writer thread). Each one
        costs a delivery in the simulator's process: not one per 10 ms round."""
        if durable and self._taken_ns is not None and self._taken_ns != self._progress_ns:
            self._progress_ns = self._taken_ns
        elif time.monotonic() - self._announced_at < PROGRESS_REPEAT_S:
            return
        if self._progress_ns is not None:
            self._announced_at = time.monotonic()
            self._publish_progress(self._progress_ns)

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
        batch_owners: set[str] | None = None
        for name, recorded in list(self._recorded.items()):
            if name in self._matched:
                continue
            if recorded.batched:
                # Matched once the batch subscription has a publisher of the topic's owner.
                if self._batch_sub is None or not self._batch_sub.get_publisher_count():
                    continue
                if batch_owners is None:
                    batch_owners = set(publisher_owners(self, topics.RECORD_BATCH_TOPIC).values())
                if recorded.owner in batch_owners:
                    self._matched.add(name)
                    self.get_logger().info(f"matched {name} (in {recorded.owner}'s batches)")
                continue
            if recorded.subscription is None:
                continue
            count = recorded.subscription.get_publisher_count()
            if count > 0:
                self._matched.add(name)
                self.get_logger().info(f"matched {name} ({count} publisher(s))")
        if len(self._matched) != before:
            self._publish_status()
        if self._matching_timer is not None and len(self._matched) == len(self._recorded):
            # Everything matched: no wake-up every 50 ms for the rest of the run (each is an
            # executor round in this process); a topic subscribed later re-arms it.
            self._matching_timer.cancel()

    def _discover(self) -> None:
        """Subscribe to matching topics that appeared since the last poll; note the batched
        topics on which the graph lists a publisher other than their owner's (the writer thread
        then counts its messages)."""
        if self._batching:
            foreign = set()
            for name, recorded in self._recorded.items():
                if not recorded.batched or not recorded.owner:
                    continue
                owners = publisher_owners(self, name).values()
                if any(owner not in (UNNAMED, recorded.owner) for owner in owners):
                    foreign.add(name)
            self._foreign_present = frozenset(foreign)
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
        if self._undated:
            self._date_undated(final=True)
        unseen = {r.name: r.sequences.unseen for r in self._recorded.values()}
        if self._batch_sequences.unseen:
            unseen[topics.RECORD_BATCH_TOPIC] = self._batch_sequences.unseen
        custom = self._bag.writer.custom_data
        custom[UNSEEN_KEY] = ",".join(
            f"{name}={count}" for name, count in sorted(unseen.items()) if count
        )
        custom[FOREIGN_KEY] = json.dumps(self._foreign, sort_keys=True)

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
            if self.write_error is None:
                self.write_error = failure
        for subscription in (*self._counting.values(), self._batch_sub):
            if subscription is not None:
                self._subscriber_node.destroy_subscription(subscription)
        self._counting.clear()
        self._batch_sub = None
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
        if self._batching:
            logger.info(
                f"{topics.RECORD_BATCH_TOPIC}: batches received={self._batches_received}"
                f" unseen={self._batch_sequences.unseen}"
            )
        foreign = sum(sum(counts.values()) for counts in self._foreign.values())
        if foreign:
            logger.warning(
                f"foreign messages (not recorded as the flight's): {foreign}"
                f" {json.dumps(self._foreign, sort_keys=True)}; {self.foreign_taken} taken to"
                " count them"
            )
        lost = total_received - total_written
        line = (
            f"total: received={total_received} written={total_written} lost={lost} "
            f"missed={total_missed} unseen={total_unseen} bag={self.bag_dir}; foreign {foreign};"
            f" cpu {time.process_time() - self._cpu_start_s:.2f} s"
        )
        if error is not None:
            logger.error(f"{line}; writing failed, the bag is partial: {error}")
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
        while not stop_requested and not node.stop_requested.is_set() and rclpy.ok():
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
    if node.write_error is not None:
        print(
            f"recorder: writing {node.bag_dir} failed ({node.write_error}); the bag is partial"
            f" (readable up to its last chunk); exit code {EXIT_INCOMPLETE}",
            file=sys.stderr,
        )
        return EXIT_INCOMPLETE
    return EXIT_OK if ok else EXIT_FAILED  # stopped by SIGINT/SIGTERM is its normal end


if __name__ == "__main__":
    sys.exit(main(sys.argv))
