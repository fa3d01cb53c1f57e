"""Topic names and QoS profiles of the fairsep topic graph: one place for both sides.

Every endpoint in fairsep (simulator, controller, recorder, replay, tests) takes its name and
QoS from here, so publishers and subscribers always match.

- State, disturbance, commands and status: reliable, keep-last. The lockstep loop relies on
  reliable delivery; depth bounds memory when a peer stalls.
- Latched facts (separation phase, gain set): reliable + transient-local, so a node that joins
  late (a restarted controller, a recorder) still receives them.
- /clock: best effort would be the ROS default for high-rate clocks, but the simulator is the only
  time source and lockstep must not skip time, so it is reliable too.
"""

from __future__ import annotations

from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from fairsep_common.bag import batch as _batch

NAMESPACE = "/fairsep"
STATE_TOPIC = f"{NAMESPACE}/state"
AERO_DISTURBANCE_TOPIC = f"{NAMESPACE}/aero_disturbance"
SEPARATION_TOPIC = f"{NAMESPACE}/separation"
ELEVATOR_COMMAND_TOPIC = f"{NAMESPACE}/elevator_cmd"
CONTROLLER_STATUS_TOPIC = f"{NAMESPACE}/controller_status"
GAIN_SET_TOPIC = f"{NAMESPACE}/gain_set"
CLOCK_TOPIC = "/clock"
DIAGNOSTICS_TOPIC = "/diagnostics"
#: Run orchestration status (diagnostic_msgs/DiagnosticArray, latched): what the ``scenario``
#: runner waits for and draws progress from. Not flight data: the recorder does not record it.
RUN_STATUS_NAMESPACE = f"{NAMESPACE}/run"
RECORDER_STATUS_TOPIC = f"{RUN_STATUS_NAMESPACE}/recorder_status"
SIMULATOR_STATUS_TOPIC = f"{RUN_STATUS_NAMESPACE}/simulator_status"
#: The recorder's progress (rosgraph_msgs/Clock): the header stamp (sim time) of the newest state
#: the recorder has taken from the middleware, announced after every round of takes. A lockstep
#: simulator runs at most ``recorder_window_steps`` steps ahead of it (flow control: a recorder
#: that falls behind slows the loop down instead of losing samples).
RECORDER_PROGRESS_TOPIC = f"{RUN_STATUS_NAMESPACE}/recorder_progress"
#: The current separation phase (fairsep_msgs/SeparationEvent, latched, depth 1): what
#: ``ros2 topic echo --once`` shows at once. The full history stays on SEPARATION_TOPIC, whose
#: depth-6 latched history an echo with default QoS prints oldest first (ARMED).
SEPARATION_PHASE_TOPIC = f"{RUN_STATUS_NAMESPACE}/separation_phase"
#: Batches of per-step messages for the recorder (fairsep_msgs/RecordBatch, reliable): each node
#: that owns per-step topics hands the recorder its samples there every few tens of ms
#: (fairsep_common.ros.record_batch); the per-step topics themselves stay published. The names
#: live with the batch format (ROS-free, read by the flight reader too).
RECORD_NAMESPACE = _batch.RECORD_NAMESPACE
RECORD_BATCH_TOPIC = _batch.RECORD_BATCH_TOPIC
FOREIGN_NAMESPACE = _batch.FOREIGN_NAMESPACE

#: Number of separation phases (ARMED .. LATERAL_PUSH_DONE); the latched history keeps them all.
SEPARATION_PHASE_COUNT = 6

STREAM_DEPTH = 10
#: History depth of stream *publishers*. Depth is not part of QoS matching, so a publisher can
#: keep more than its subscribers: a reliable KEEP_LAST writer drops a sample from its history
#: (for every reader) once `depth` newer ones are written, so a reader that lags by more than
#: that, e.g. the recorder between two of its 10 ms polls at several thousand steps/s, silently
#: loses samples. 1000 samples = 1 s at the default control rate.
PUBLISHER_DEPTH = 1000
#: History depth of the record batch publishers: 1000 batches, about 20 s of samples.
RECORD_BATCH_DEPTH = 1000


def stream_qos(depth: int = STREAM_DEPTH) -> QoSProfile:
    """Reliable, volatile, keep-last QoS for per-step streams (state, commands, status)."""
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST,
        depth=depth,
        reliability=ReliabilityPolicy.RELIABLE,
        durability=DurabilityPolicy.VOLATILE,
    )


#: History depth of the loop's own stream *readers* (the controller's state, the simulator's
#: commands and statuses). A reader's KEEP_LAST history is shared by every publisher it matched:
#: a flood from another publisher evicts the peer's oldest sample once ``depth`` newer ones wait,
#: so the depth is the lead a flood needs over the reader's takes before the loop loses a step.
#: 1000 samples: about 50 ms of a 20 k/s flood (STREAM_DEPTH = 10 was lost within a scheduler
#: tick on a loaded machine).
LOOP_READER_DEPTH = 1000


def loop_reader_qos() -> QoSProfile:
    """:func:`stream_qos` for the loop's own readers: history LOOP_READER_DEPTH."""
    return stream_qos(LOOP_READER_DEPTH)


def stream_publisher_qos() -> QoSProfile:
    """:func:`stream_qos` for publishers: the same policies, history PUBLISHER_DEPTH."""
    return stream_qos(PUBLISHER_DEPTH)


def latched_qos(depth: int = 1) -> QoSProfile:
    """Reliable, transient-local QoS: late joiners receive the last ``depth`` messages."""
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST,
        depth=depth,
        reliability=ReliabilityPolicy.RELIABLE,
        durability=DurabilityPolicy.TRANSIENT_LOCAL,
    )


def run_status_qos() -> QoSProfile:
    """Latched QoS of the run status topics: a late subscriber gets the newest status."""
    return latched_qos(1)


def recorder_progress_qos() -> QoSProfile:
    """QoS of the recorder's progress: best-effort, volatile, keep-last 1 (only the newest
    counts; the recorder announces each new one and repeats the last every 0.1 s, so a lost
    one is superseded, also while the loop waits and sends no new states)."""
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST,
        depth=1,
        reliability=ReliabilityPolicy.BEST_EFFORT,
        durability=DurabilityPolicy.VOLATILE,
    )


def is_run_status_topic(name: str) -> bool:
    """True for the run orchestration status topics (never recorded)."""
    return name.startswith(RUN_STATUS_NAMESPACE + "/")


def record_batch_qos() -> QoSProfile:
    """QoS of RECORD_BATCH_TOPIC: reliable, volatile, keep-last RECORD_BATCH_DEPTH (a stalled
    recorder holds the loop back by flow control long before the history would wrap)."""
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST,
        depth=RECORD_BATCH_DEPTH,
        reliability=ReliabilityPolicy.RELIABLE,
        durability=DurabilityPolicy.VOLATILE,
    )


def is_record_topic(name: str) -> bool:
    """True for the recorder's own topics (batches in, foreign copies out: never recorded)."""
    return name.startswith(RECORD_NAMESPACE + "/")


def separation_qos() -> QoSProfile:
    """Latched QoS for /fairsep/separation, keeping every phase of the sequence."""
    return latched_qos(SEPARATION_PHASE_COUNT)


def clock_qos() -> QoSProfile:
    """QoS of the /clock publisher: reliable, keep-last PUBLISHER_DEPTH (the recorder keeps
    every tick; rclpy's own time source subscribes best-effort, depth 1, and matches)."""
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST,
        depth=PUBLISHER_DEPTH,
        reliability=ReliabilityPolicy.RELIABLE,
        durability=DurabilityPolicy.VOLATILE,
    )
