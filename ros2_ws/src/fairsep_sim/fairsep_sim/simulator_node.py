"""The simulator node: flies a scenario and publishes state, disturbance, separation and /clock.

Modes:
- ``lockstep`` (default): publish the state of step k, wait for the ElevatorCommand of step k,
  then advance. Deterministic and as fast as DDS allows. A command that does not arrive within
  ``command_timeout_s`` (wall time) is counted as missed; the previous command is held.
  At a step where the separation phase changes, the event is published first and the simulator
  waits (up to ``handshake_timeout_s``) for a ControllerStatus acknowledging that phase before it
  publishes the state, so the controller switches at the same step in every run.
- ``realtime``: paced by the wall clock at the control rate: the state of step k is published
  at wall time start + k / rate (an absolute schedule: a slip is caught up, never accumulated).
  Step k flies the command computed from the state of step k if it arrived before the next
  tick, else the previous command, and the step is counted as late (docs/ros.md, "Realtime").

Per step the node wakes once, on the command (:class:`~fairsep_common.ros.executors.HotLoop`);
the state, /clock and the command cross rclpy as raw CDR (:mod:`fairsep_common.ros.cdr`: bytes
published and taken, no Python message built);
the controller status (the separation handshake), timers and parameter services are served at
the hot loop's housekeeping rate, or waited for when the handshake needs them. The disturbance is
published when it changes, and every ``disturbance_keep_alive_s`` of sim time.

The node is the time source: it publishes /clock and never uses sim time itself.
"""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Sequence
from enum import Enum
from typing import Any

import numpy as np
import rclpy
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.duration import Duration
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node, NodeNameNonExistentError
from rclpy.subscription import MessageInfo, Subscription
from rosgraph_msgs.msg import Clock

from fairsep_common.errors import FairsepError
from fairsep_common.exit_codes import (
    EXIT_INCOMPLETE,
    EXIT_INTERRUPTED,
    EXIT_INVALID_INPUT,
    EXIT_OK,
    EXIT_REFUSED,
)
from fairsep_common.integrity import Verdict
from fairsep_common.ros.cdr import codec
from fairsep_common.ros.executors import HotLoop, make_executor, request_realtime_priority
from fairsep_common.ros.parameters import (
    ParameterError,
    declare,
    descriptor,
    init_or_refuse,
    refuse_unknown_parameters,
)
from fairsep_common.ros.provenance import HeldMessages, guard_message, source_guard
from fairsep_common.ros.stamps import stamp_parts, stamp_seconds, time_msg
from fairsep_common.ros.topics import (
    AERO_DISTURBANCE_TOPIC,
    CLOCK_TOPIC,
    CONTROLLER_STATUS_TOPIC,
    DIAGNOSTICS_TOPIC,
    ELEVATOR_COMMAND_TOPIC,
    GAIN_SET_TOPIC,
    RECORDER_PROGRESS_TOPIC,
    SEPARATION_PHASE_TOPIC,
    SEPARATION_TOPIC,
    SIMULATOR_STATUS_TOPIC,
    STATE_TOPIC,
    clock_qos,
    latched_qos,
    recorder_progress_qos,
    run_status_qos,
    separation_qos,
    stream_publisher_qos,
    stream_qos,
)
from fairsep_msgs.msg import (
    AeroDisturbance,
    ControllerStatus,
    ElevatorCommand,
    SeparationEvent,
    VehicleState,
)
from fairsep_sim.core.scenario import load_scenario
from fairsep_sim.core.simulation import Simulation, StepOutput

MODES = ("lockstep", "realtime")
#: Raw CDR of the per-step messages (the state and /clock published, the command taken).
STATE_CDR = codec(VehicleState)
CLOCK_CDR = codec(Clock)
COMMAND_CDR = codec(ElevatorCommand)
#: VehicleState.header.frame_id.
STATE_FRAME_ID = "body"
#: Longest wall-time wait or period a parameter may ask for [s] (a day: longer is a typo).
MAX_WAIT_S = 86_400.0
#: Realtime: a tick later than this many periods moves the schedule on instead of bursting.
MAX_CATCH_UP_PERIODS = 5
#: Realtime: housekeeping waits for a step whose command is in hand, at most this long [s].
HOUSEKEEPING_LIMIT_S = 0.1
#: Longest wait at the end of a run for every reader's acknowledgement [s]: a recorder that lags
#: behind the loop (under load) is still receiving the last samples when the loop ends; with
#: 1 s a loaded recorded run once lost its last 230 of 601 states from the bag.
FINAL_DELIVERY_S = 4.0
#: Flow control (lockstep): steps the loop may run ahead of the recorder's progress. Bounded by
#: the middleware's buffers, not by time: about 3 samples per step (state, command, /clock) stay
#: well inside the 512 descriptors of a Fast DDS shared-memory port the recorder's reader
#: drains, which a composed loop overran (601 states lost) when nothing held it back.
DEFAULT_RECORDER_WINDOW_STEPS = 100
#: Topics a recorder must subscribe to before the run starts (``wait_for_subscriber_node``).
LOOP_TOPICS = frozenset(
    {
        STATE_TOPIC,
        AERO_DISTURBANCE_TOPIC,
        SEPARATION_TOPIC,
        CLOCK_TOPIC,
        ELEVATOR_COMMAND_TOPIC,
        CONTROLLER_STATUS_TOPIC,
        GAIN_SET_TOPIC,
        DIAGNOSTICS_TOPIC,
    }
)


SCENARIO = descriptor("scenario name (e.g. separation-nonlinear) or scenario YAML file")
MODE = descriptor(
    "lockstep: wait for the command of every step; realtime: paced by the wall clock",
    constraints="lockstep or realtime",
)
CONTROL_RATE = descriptor("control (and state publication) rate [Hz]", constraints="> 0")
SUBSTEPS = descriptor("RK4 integration substeps per control period", integer_range=(1, 10_000))
SEPARATION_TIME = descriptor(
    "separation start t0 (bolt fired), sim time [s]", constraints=">= 0, < duration_s"
)
DURATION = descriptor("flight duration, sim time [s]", constraints="> 0, <= 3600")
COMMAND_TIMEOUT = descriptor(
    "lockstep: wall time to wait for a step's command before holding the last one and"
    " counting it missed [s]",
    constraints="> 0",
)
DEPARTURE_TIMEOUT = descriptor(
    "wall time without any command after which the controller counts as departed and the run"
    " ends (exit 4); the run also ends at once when no node publishes commands any more [s]",
    constraints="> 0",
)
DISCOVERY_TIMEOUT = descriptor(
    "wall time to wait for the controller before giving up [s]", constraints="> 0"
)
MIN_STATE_SUBSCRIBERS = descriptor(
    "subscribers of the state topic needed before the run starts (2 with a recorder)",
    integer_range=(0, 1000),
)
MIN_STATUS_SUBSCRIBERS = descriptor(
    "subscribers of the run status topic (/fairsep/run/simulator_status) needed before the run"
    " starts (1 under scenario: its progress monitor, which must see the run's end)",
    integer_range=(0, 1000),
)
WAIT_FOR_SUBSCRIBER_NODE = descriptor(
    "node that must subscribe to every loop topic before the run starts (the recorder's"
    " subscriber node); '' = none"
)
START_DELAY = descriptor("settle time after the peers are discovered [s]", constraints=">= 0")
EVENT_HANDSHAKE = descriptor(
    "lockstep: at a separation phase wait for the controller's acknowledgement before the"
    " state of that step"
)
HANDSHAKE_TIMEOUT = descriptor(
    "wall time to wait for the separation handshake [s]", constraints="> 0"
)
CONTROLLER_NODE = descriptor(
    "node whose /fairsep/elevator_cmd and /fairsep/controller_status publishers are trusted"
    " (publisher identity from the message info); a command from any other publisher ends a"
    " lockstep run (exit 3) and is refused in realtime; '' = the first publisher heard"
)
PROGRESS_PERIOD = descriptor(
    "wall time between progress log lines and run status [s]", constraints="> 0"
)
REALTIME_PRIORITY = descriptor(
    "realtime mode: run the node's threads under SCHED_FIFO at this priority (1..99) so the"
    " 1 ms deadline holds on a loaded machine; 0 = normal scheduling. Ignored in lockstep",
    integer_range=(0, 99),
)
RECORDER_WINDOW = descriptor(
    "lockstep with a recorder that announces its progress (/fairsep/run/recorder_progress):"
    " fly at most this many steps ahead of the newest state it has taken, so that a recorder"
    " that falls behind slows the loop down instead of losing samples; after the last step,"
    " the run ends once it has the last state; 0 = no flow control",
    integer_range=(0, 1_000_000),
)
RECORDER_TIMEOUT = descriptor(
    "wall time the loop waits for a lagging recorder's progress before it flies on without"
    " flow control (warned once; after the last step: before it ends the run) [s]",
    constraints="> 0",
)
DISTURBANCE_KEEP_ALIVE = descriptor(
    "the aero disturbance is published when it changes and at least every this much sim time"
    " (a keep-alive); 0 = at every step [s]",
    constraints=">= 0",
)


class Phase(Enum):
    """Where the simulator is in its run."""

    WAITING_FOR_PEERS = "waiting for peers"
    AWAITING_COMMAND = "awaiting command"
    AWAITING_EVENT_ACK = "awaiting event acknowledgement"
    AWAITING_RECORDER = "awaiting the recorder"
    DONE = "done"


class SimulatorNode(Node):
    """Publishes the simulated flight; see the module docstring for the modes."""

    def __init__(self, **node_options: Any) -> None:
        super().__init__("simulator", **node_options)
        self.scenario_name = str(declare(self, "scenario", "separation-nonlinear", SCENARIO))
        self.mode = str(declare(self, "mode", "lockstep", MODE))
        control_rate_hz = float(declare(self, "control_rate_hz", 1000.0, CONTROL_RATE))
        substeps = int(declare(self, "substeps", 4, SUBSTEPS))
        separation_time_s = float(declare(self, "separation_time_s", 20.0, SEPARATION_TIME))
        duration_s = float(declare(self, "duration_s", 40.0, DURATION))
        self.command_timeout_s = float(declare(self, "command_timeout_s", 0.5, COMMAND_TIMEOUT))
        self.departure_timeout_s = float(
            declare(self, "departure_timeout_s", 5.0, DEPARTURE_TIMEOUT)
        )
        self.discovery_timeout_s = float(
            declare(self, "discovery_timeout_s", 30.0, DISCOVERY_TIMEOUT)
        )
        self.min_state_subscribers = int(
            declare(self, "min_state_subscribers", 1, MIN_STATE_SUBSCRIBERS)
        )
        self.min_status_subscribers = int(
            declare(self, "min_status_subscribers", 0, MIN_STATUS_SUBSCRIBERS)
        )
        self.wait_for_subscriber_node = str(
            declare(self, "wait_for_subscriber_node", "", WAIT_FOR_SUBSCRIBER_NODE)
        )
        self.start_delay_s = float(declare(self, "start_delay_s", 0.0, START_DELAY))
        self.event_handshake = bool(declare(self, "event_handshake", True, EVENT_HANDSHAKE))
        self.handshake_timeout_s = float(
            declare(self, "handshake_timeout_s", 1.0, HANDSHAKE_TIMEOUT)
        )
        self.progress_period_s = float(declare(self, "progress_period_s", 2.0, PROGRESS_PERIOD))
        controller_node = str(declare(self, "controller_node", "controller", CONTROLLER_NODE))
        self.realtime_priority = int(declare(self, "realtime_priority", 0, REALTIME_PRIORITY))
        disturbance_keep_alive_s = float(
            declare(self, "disturbance_keep_alive_s", 0.1, DISTURBANCE_KEEP_ALIVE)
        )
        self.recorder_window_steps = int(
            declare(self, "recorder_window_steps", DEFAULT_RECORDER_WINDOW_STEPS, RECORDER_WINDOW)
        )
        self.recorder_timeout_s = float(declare(self, "recorder_timeout_s", 5.0, RECORDER_TIMEOUT))
        refuse_unknown_parameters(self)
        if self.mode not in MODES:
            raise ValueError(f"parameter 'mode' must be one of {MODES}, got {self.mode!r}")
        for name, value in (
            ("control_rate_hz", control_rate_hz),
            ("duration_s", duration_s),
            ("command_timeout_s", self.command_timeout_s),
            ("departure_timeout_s", self.departure_timeout_s),
            ("recorder_timeout_s", self.recorder_timeout_s),
        ):
            if not (math.isfinite(value) and value > 0.0):
                raise ValueError(f"parameter '{name}' must be finite and > 0, got {value}")
        for name, value in (
            ("discovery_timeout_s", self.discovery_timeout_s),
            ("handshake_timeout_s", self.handshake_timeout_s),
            ("progress_period_s", self.progress_period_s),
        ):
            if not (math.isfinite(value) and 0.0 < value <= MAX_WAIT_S):
                raise ValueError(
                    f"parameter '{name}' must be in (0, {MAX_WAIT_S:g}] s, got {value}"
                )
        if not (math.isfinite(self.start_delay_s) and 0.0 <= self.start_delay_s <= MAX_WAIT_S):
            raise ValueError(
                f"parameter 'start_delay_s' must be in [0, {MAX_WAIT_S:g}] s,"
                f" got {self.start_delay_s}"
            )
        if math.isfinite(separation_time_s) and separation_time_s >= duration_s:
            raise ValueError(
                f"parameter 'separation_time_s' = {separation_time_s} s must lie inside the run"
                f" (duration_s = {duration_s} s): no separation would be flown"
            )
        if not (math.isfinite(disturbance_keep_alive_s) and disturbance_keep_alive_s >= 0.0):
            raise ValueError(
                "parameter 'disturbance_keep_alive_s' must be finite and >= 0, got"
                f" {disturbance_keep_alive_s}"
            )
        if substeps < 1:
            raise ValueError(f"parameter 'substeps' must be >= 1, got {substeps}")
        self.sim = Simulation(
            load_scenario(self.scenario_name),
            control_rate_hz=control_rate_hz,
            substeps=substeps,
            separation_time_s=separation_time_s,
            duration_s=duration_s,
        )

        self.state_pub = self.create_publisher(VehicleState, STATE_TOPIC, stream_publisher_qos())
        self.disturbance_pub = self.create_publisher(
            AeroDisturbance, AERO_DISTURBANCE_TOPIC, stream_publisher_qos()
        )
        self.separation_pub = self.create_publisher(
            SeparationEvent, SEPARATION_TOPIC, separation_qos()
        )
        self.clock_pub = self.create_publisher(Clock, CLOCK_TOPIC, clock_qos())
        self.separation_phase_pub = self.create_publisher(
            SeparationEvent, SEPARATION_PHASE_TOPIC, latched_qos()
        )
        self.status_pub = self.create_publisher(
            DiagnosticArray, SIMULATOR_STATUS_TOPIC, run_status_qos()
        )
        # Source integrity (fairsep_common.integrity): commands and acknowledgements only from
        # the controller, in sequence.
        self.command_guard = source_guard(self, ELEVATOR_COMMAND_TOPIC, controller_node)
        self.status_guard = source_guard(self, CONTROLLER_STATUS_TOPIC, controller_node)
        self.command_held = HeldMessages(self, self._on_command)
        self.status_held = HeldMessages(self, self._on_status)
        self.separation_phase = 0  # the phase announced last, carried by every state
        # Raw: the callback reads the CDR bytes through a view (COMMAND_CDR), no message built.
        self.command_sub = self.create_subscription(
            ElevatorCommand, ELEVATOR_COMMAND_TOPIC, self._on_command, stream_qos(), raw=True
        )
        self.status_sub = self.create_subscription(
            ControllerStatus, CONTROLLER_STATUS_TOPIC, self._on_status, stream_qos()
        )
        # Flow control (lockstep): the recorder's progress, taken on the step path only when the
        # loop is a window ahead of what it last heard (about once per window); housekeeping
        # serves whatever else arrives (the recorder repeats it every poll, ~100/s wall).
        self.recorder_progress_sub = self.create_subscription(
            Clock, RECORDER_PROGRESS_TOPIC, self._on_recorder_progress, recorder_progress_qos()
        )
        #: Flow control: the window in sim time [s] (half a step less, against rounding).
        self._recorder_window_s = (self.recorder_window_steps - 0.5) / control_rate_hz
        #: ... and after the last step: the recorder must have taken the last state itself.
        self._recorder_final_window_s = 0.5 / control_rate_hz
        #: Sim time of the newest state the recorder announced it has taken [s].
        self.recorder_progress_s = -math.inf
        #: Active once a recorder's progress publisher is seen at the start (lockstep only).
        self.flow_control = False
        #: Steps held back for the recorder, their wall time [s], and the flow-control timeouts.
        self.recorder_waits = 0
        self.recorder_wait_s = 0.0
        self.recorder_timeouts = 0
        self._recorder_wait_since = 0.0

        self.phase = Phase.WAITING_FOR_PEERS
        self._ready_since: float | None = None
        self.current: StepOutput | None = None
        self.pending: StepOutput | None = None
        self.pending_phase = 0
        self.acknowledged_phase = 0
        self.last_command_rad = 0.0
        self.fresh_command = False
        self.missed_commands = 0
        self.late_commands = 0
        self.handshake_timeouts = 0
        self.commands_received = 0
        self.exit_code = EXIT_OK
        #: Wall time since which no command at all has arrived (judged when one is overdue).
        self._silent_since: float | None = None
        self._received_at_check = 0
        # The graph listed a command publisher at some look (before that, an empty listing may
        # only mean the node-name mapping has not arrived yet: DDS delivers data first).
        self._command_publisher_listed = False
        #: Commands missed in the current stretch (warned about once, at its start).
        self._missed_in_episode = 0
        self._published_at = time.monotonic()
        self._started_at = time.monotonic()
        self._cpu_start_s = time.process_time()
        self._wall_start = 0.0
        self._schedule_origin = 0.0
        self._next_progress = 0.0
        self.control_period_s = 1.0 / control_rate_hz
        #: Disturbance keep-alive in steps (0: every step), and the last one published.
        self._keep_alive_steps = round(disturbance_keep_alive_s * control_rate_hz)
        self._last_disturbance: Any = None
        self._last_disturbance_step = -1
        self.disturbances_published = 0
        #: Wall time from publishing a step's state to receiving its command [s], per step
        #: (nan: no command for that step).
        self.latency_s = np.full(self.sim.n_steps + 1, np.nan)
        self._state_published_at = np.full(self.sim.n_steps + 1, np.nan)
        #: Realtime: states published more than half a period behind their schedule.
        self.behind_schedule = 0
        #: Realtime: wall time the schedule was moved on by (ticks too late to catch up) [s].
        self.slipped_s = 0.0
        self._max_behind_s = 0.0
        #: Realtime: the next step, flown as soon as its command arrived (published at its tick).
        self._prepared: StepOutput | None = None
        self.create_timer(0.01, self._on_timer)
        self.get_logger().info(
            f"scenario {self.scenario_name}: {self.sim.n_steps} steps at {control_rate_hz:g} Hz,"
            f" {substeps} substeps, separation t0 = {separation_time_s:g} s, mode {self.mode}"
        )

    # --- peers and commands -------------------------------------------------------------------
    def _peers_ready(self) -> bool:
        ready = (
            self.state_pub.get_subscription_count() >= self.min_state_subscribers
            and self.count_publishers(ELEVATOR_COMMAND_TOPIC) >= 1
            and self.status_pub.get_subscription_count() >= self.min_status_subscribers
        )
        if ready and self.wait_for_subscriber_node:
            # The recorder (or another listener) must subscribe to every loop topic, and our own
            # publishers must have matched its subscriptions (writer side: what delivery needs).
            ready = (
                self._node_subscribes_everything(self.wait_for_subscriber_node)
                and self.disturbance_pub.get_subscription_count() >= 1
                and self.clock_pub.get_subscription_count() >= 1
                and self.separation_pub.get_subscription_count() >= 2
            )
        if not ready:
            self._ready_since = None
            return False
        now = time.monotonic()
        if self._ready_since is None:
            self._ready_since = now
        # Graph discovery runs slightly ahead of endpoint matching in the other processes;
        # the settle delay lets every publisher match, e.g., the recorder's subscriptions.
        return now - self._ready_since >= self.start_delay_s

    def _node_subscribes_everything(self, node_name: str) -> bool:
        """True once ``node_name`` subscribes to every topic of the loop (e.g. the recorder)."""
        namespace = "/"
        if "/" in node_name.strip("/"):
            namespace, node_name = node_name.rsplit("/", 1)
        try:
            topics = {
                name
                for name, _types in self.get_subscriber_names_and_types_by_node(
                    node_name.strip("/"), namespace or "/"
                )
            }
        except NodeNameNonExistentError:  # the node has not been discovered yet
            return False
        return topics >= LOOP_TOPICS

    def _on_command(self, data: bytes, info: MessageInfo) -> None:
        logger = self.get_logger()
        check = guard_message(
            self.command_guard,
            info,
            logger.info,
            logger.warning,
            held=self.command_held,
            message=data,
        )
        if not check.accepted:
            return self._foreign_command(check.verdict)
        command = COMMAND_CDR.decode(data)  # a read-only ElevatorCommand view
        self.commands_received += 1
        current = self.current
        step = int(command.step)
        if 0 <= step <= self.sim.n_steps and math.isnan(self.latency_s[step]):
            # Every step's first answer, on time or not (a late one is not flown).
            self.latency_s[step] = time.monotonic() - self._state_published_at[step]
        if current is None or step != current.step:
            return  # an answer to an old step (after a timeout) or before the start
        if self.fresh_command:
            return  # a second answer to the same step: the first one is flown
        if self._missed_in_episode:
            self._commands_resumed(command.step)
        if not math.isfinite(command.delta_e):
            self.get_logger().warning(f"non-finite command at step {command.step}; holding")
        else:
            self.last_command_rad = float(command.delta_e)
        self.fresh_command = True
        if self.phase is not Phase.AWAITING_COMMAND:
            return
        if self.mode == "lockstep":
            self._advance()
        elif not self.sim.done:
            # Realtime: fly the step now, publish its state at its tick (the tick then costs
            # only the publication, and the step's physics is off the next round trip).
            self._prepared = self.sim.step(self.last_command_rad)

    def _foreign_command(self, verdict: Verdict) -> None:
        """A refused command: a second command source ends a lockstep run (exit 3)."""
        if verdict is not Verdict.FOREIGN or self.mode != "lockstep":
            return
        if self.phase in (Phase.WAITING_FOR_PEERS, Phase.DONE):
            return  # not flying yet (refused and counted) or already over
        step = self.current.step if self.current else -1
        self.get_logger().error(
            f"a second source of {ELEVATOR_COMMAND_TOPIC} at step {step}: commands from a"
            f" publisher other than the controller's; ending the run (exit code {EXIT_REFUSED})"
        )
        self.exit_code = EXIT_REFUSED
        self.phase = Phase.DONE
        self._publish_status(step, self.current.t_s if self.current else 0.0, math.nan, False)

    def _on_status(self, status: ControllerStatus, info: MessageInfo) -> None:
        logger = self.get_logger()
        check = guard_message(
            self.status_guard,
            info,
            logger.info,
            logger.warning,
            held=self.status_held,
            message=status,
        )
        if not check.accepted:
            return
        self.acknowledged_phase = max(self.acknowledged_phase, int(status.separation_phase))
        if self.phase is Phase.AWAITING_EVENT_ACK and self.acknowledged_phase >= self.pending_phase:
            self._release_pending()

    def _on_timer(self) -> None:
        now = time.monotonic()
        if self.phase is Phase.WAITING_FOR_PEERS:
            others = self.count_publishers(STATE_TOPIC) - 1
            if others > 0:
                self.get_logger().error(
                    f"{others} other publisher(s) of {STATE_TOPIC} in ROS domain"
                    f" {self.context.get_domain_id()}: another simulation is running there;"
                    " two would fly one controller. Use another ROS_DOMAIN_ID."
                )
                self.exit_code = EXIT_REFUSED
                self.phase = Phase.DONE
            elif self._peers_ready():
                self._start()
            elif now - self._started_at > self.discovery_timeout_s:
                self.get_logger().error(
                    f"no controller after {self.discovery_timeout_s:g} s: need a subscriber on"
                    f" {STATE_TOPIC} (have {self.state_pub.get_subscription_count()},"
                    f" need {self.min_state_subscribers}) and a publisher on"
                    f" {ELEVATOR_COMMAND_TOPIC}"
                    + (
                        f"; and {self.min_status_subscribers} subscriber(s) on"
                        f" {SIMULATOR_STATUS_TOPIC} (have"
                        f" {self.status_pub.get_subscription_count()})"
                        if self.min_status_subscribers
                        else ""
                    )
                )
                self.exit_code = EXIT_REFUSED
                self.phase = Phase.DONE
            return
        if self.phase is Phase.AWAITING_EVENT_ACK:
            if now - self._published_at > self.handshake_timeout_s:
                self.handshake_timeouts += 1
                self.get_logger().warning(
                    f"no controller acknowledgement of separation phase {self.pending_phase}"
                    f" within {self.handshake_timeout_s:g} s; continuing"
                )
                self._release_pending()
            return
        if self.phase is Phase.AWAITING_RECORDER:
            departed = self.recorder_progress_sub.get_publisher_count() == 0
            if departed or now - self._recorder_wait_since > self.recorder_timeout_s:
                self.recorder_timeouts += 1
                self.flow_control = False
                why = (
                    "the recorder left the graph"
                    if departed
                    else f"the recorder's progress did not come within the window for"
                    f" {self.recorder_timeout_s:g} s"
                )
                going_on = "ending the run" if self.sim.done else "flying on without flow control"
                self.get_logger().warning(
                    f"{why} at step {self.current.step if self.current else -1} (its newest"
                    f" state: sim {self.recorder_progress_s:.3f} s); {going_on}: the bag may"
                    " miss samples"
                )
                self._advance()
            return
        if self.phase is not Phase.AWAITING_COMMAND or self.mode == "realtime":
            return  # realtime ticks come from run_once's schedule
        if now - self._published_at > self.command_timeout_s:
            if self._controller_departed(now):
                return
            self.missed_commands += 1
            self._missed_in_episode += 1
            if self._missed_in_episode == 1:  # one warning per episode, not per step
                self.get_logger().warning(
                    f"no command for step {self.current.step if self.current else -1} within"
                    f" {self.command_timeout_s:g} s; holding {self.last_command_rad:.4g} rad"
                    f" (the run ends if none arrives for {self.departure_timeout_s:g} s)"
                )
            self._advance()

    def _realtime_tick(self, now: float) -> None:
        """Fly the step whose tick has come: its own command if it arrived, else held (late).

        At the tick after the last state there is nothing left to fly: the run ends.
        """
        if not self.fresh_command and not self.sim.done:
            self.late_commands += 1
            # A lagging realtime controller still answers (older steps): look at the graph
            # only when nothing at all arrived since the last look.
            if self.commands_received != self._received_at_check:
                self._received_at_check = self.commands_received
                self._silent_since = now
            elif self._controller_departed(now):
                return
        prepared, self._prepared = self._prepared, None
        if prepared is not None:
            self._publish(prepared)
        else:
            self._advance()

    # --- the loop -----------------------------------------------------------------------------
    def run_once(self, loop: HotLoop, peers: Sequence[Subscription[Any]] = ()) -> None:
        """One round of the main loop: wait for what the current phase needs, then act.

        Args:
            loop: the hot loop of this node (its executor serves the housekeeping).
            peers: hot subscriptions of nodes hosted in the same process (the composed layout,
                fairsep_bringup.flight: the controller's separation and state). They are pumped
                before this node's own in the same take / wait: the state this node publishes is
                delivered to them inside ``publish`` (same DDS participant), their callbacks run
                here and publish the command, which this node then takes without a wake-up.
        """
        if self.phase is Phase.WAITING_FOR_PEERS:
            loop.executor.spin_once(timeout_sec=0.01)  # the 10 ms timer starts the run
            return
        if self.mode == "realtime" and self.phase is Phase.AWAITING_COMMAND:
            current = self.current
            assert current is not None
            tick_at = self._schedule_origin + (current.step + 1) * self.control_period_s
            now = time.monotonic()
            if now < tick_at:
                if not self.fresh_command:
                    loop.wait((*peers, self.command_sub), tick_at - now)
                # With the step's command in hand there is slack until the tick: housekeeping
                # then (or when long overdue), never while a command may be on its way.
                if self.fresh_command or now - loop.last_housekeeping > HOUSEKEEPING_LIMIT_S:
                    loop.housekeeping()
                if self.fresh_command:  # nothing to wait for but the tick
                    time.sleep(max(tick_at - time.monotonic(), 0.0))
                return
            if not self.fresh_command:  # a command that came at the last moment
                loop.take_pending((*peers, self.command_sub))
            behind_s = now - tick_at
            if behind_s > 0.5 * self.control_period_s:
                self.behind_schedule += 1
            self._max_behind_s = max(self._max_behind_s, behind_s)
            if behind_s > MAX_CATCH_UP_PERIODS * self.control_period_s:
                # Too far behind to catch up in a burst (which would flood the controller with
                # states it cannot answer in time): move the schedule on, and count the slip
                # (it lowers the real-time factor).
                self._schedule_origin += behind_s
                self.slipped_s += behind_s
            self._realtime_tick(now)
            return
        if self.phase is Phase.AWAITING_COMMAND:
            loop.wait((*peers, self.command_sub), loop.seconds_to_housekeeping())
        elif self.phase is Phase.AWAITING_EVENT_ACK:
            loop.wait((*peers, self.status_sub, self.command_sub), loop.seconds_to_housekeeping())
        elif self.phase is Phase.AWAITING_RECORDER:
            loop.wait((self.recorder_progress_sub,), loop.seconds_to_housekeeping())
        loop.housekeeping()

    def _controller_departed(self, now: float) -> bool:
        """End the run if the controller has left: no command publisher, or none for too long.

        Called only when a command is overdue (never on the per-step path): a command for any
        step received since the last look counts as a sign of life (a realtime controller that
        lags behind is slow, not gone). Returns True when the run was ended (phase DONE, exit
        code EXIT_INCOMPLETE).
        """
        received = self.commands_received
        if received != self._received_at_check:  # heard from it (any step) since the last look
            self._received_at_check = received
            self._silent_since = now
        elif self._silent_since is None:
            self._silent_since = self._published_at
        silent_s = now - self._silent_since
        listed = self.count_publishers(ELEVATOR_COMMAND_TOPIC) > 0
        self._command_publisher_listed = self._command_publisher_listed or listed
        if not listed and (self._command_publisher_listed or received > 0):
            # A controller heard from (or seen in the graph) is gone from the graph. One never
            # listed yet is judged by its silence only: under load a run's first commands can
            # arrive before the graph maps the controller's endpoints to its node.
            reason = f"no node publishes {ELEVATOR_COMMAND_TOPIC} any more"
        elif silent_s > self.departure_timeout_s:
            reason = f"no command for {silent_s:.1f} s (departure_timeout_s)"
        else:
            return False
        step = self.current.step if self.current else -1
        self.get_logger().error(
            f"the controller has departed at step {step}/{self.sim.n_steps}: {reason};"
            f" ending the run (exit code {EXIT_INCOMPLETE})"
        )
        self.exit_code = EXIT_INCOMPLETE
        self.phase = Phase.DONE
        sim_time = self.current.t_s if self.current else 0.0
        self._publish_status(step, sim_time, math.nan, done=False)
        return True

    def _commands_resumed(self, step: int) -> None:
        """Close an episode of missed commands (logged once, with its length)."""
        self.get_logger().info(
            f"commands resumed at step {step} after {self._missed_in_episode} missed"
        )
        self._missed_in_episode = 0

    # --- stepping -----------------------------------------------------------------------------
    def _start(self) -> None:
        self.flow_control = (
            self.mode == "lockstep"
            and self.recorder_window_steps > 0
            and self.recorder_progress_sub.get_publisher_count() > 0
        )
        if self.flow_control:
            self.get_logger().info(
                f"flow control: at most {self.recorder_window_steps} steps ahead of the"
                " recorder's progress"
            )
        self._wall_start = time.monotonic()
        self._cpu_start_s = time.process_time()
        self._schedule_origin = self._wall_start  # realtime: wall time of step 0's tick
        self._next_progress = self._wall_start + self.progress_period_s
        self.get_logger().info("peers discovered; starting")
        self._publish(self.sim.reset())

    def _advance(self) -> None:
        """Fly the next step, or finish after the last one; with flow control, first wait
        while the recorder is a window behind (after the last step: until it has the last
        state, so the run ends with every state in the bag; bounded by recorder_timeout_s)."""
        if self.flow_control and self._recorder_behind():
            if self.phase is not Phase.AWAITING_RECORDER:
                self.phase = Phase.AWAITING_RECORDER
                self.recorder_waits += 1
                self._recorder_wait_since = time.monotonic()
            return  # run_once waits for the recorder's progress; _on_recorder_progress goes on
        if self.phase is Phase.AWAITING_RECORDER:
            self.recorder_wait_s += time.monotonic() - self._recorder_wait_since
        if self.sim.done:
            self._finish()
            return
        self._publish(self.sim.step(self.last_command_rad))

    def _allowed_lead_s(self) -> float:
        """How far [s sim] the step last published may be ahead of the recorder's progress."""
        return self._recorder_final_window_s if self.sim.done else self._recorder_window_s

    def _recorder_behind(self) -> bool:
        """True if the step last published is a window or more ahead of the recorder's progress
        (after the last step: if the recorder has not announced the last state).

        The progress is taken only when the last one heard is a window behind (a recorder
        announces it every poll, ~10 ms wall): one take per window in steady state.
        """
        current = self.current
        allowed_s = self._allowed_lead_s()
        if current is None or current.t_s - self.recorder_progress_s < allowed_s:
            return False
        with self.recorder_progress_sub.handle:
            taken = self.recorder_progress_sub.handle.take_message(Clock, False)
        if taken is not None:
            self.recorder_progress_s = max(self.recorder_progress_s, stamp_seconds(taken[0].clock))
        return current.t_s - self.recorder_progress_s >= allowed_s

    def _on_recorder_progress(self, progress: Clock) -> None:
        self.recorder_progress_s = max(self.recorder_progress_s, stamp_seconds(progress.clock))
        current = self.current
        if (
            self.phase is Phase.AWAITING_RECORDER
            and current is not None
            and current.t_s - self.recorder_progress_s < self._allowed_lead_s()
        ):
            self._advance()

    def _publish(self, output: StepOutput) -> None:
        self.fresh_command = False
        for event in output.events:
            self.separation_phase = max(self.separation_phase, int(event.phase))
            message = self._event_msg(event)
            self.separation_pub.publish(message)
            self.separation_phase_pub.publish(message)  # the latest phase, latched alone
        if output.events and self.event_handshake and self.mode == "lockstep":
            self.pending = output
            self.pending_phase = max(event.phase for event in output.events)
            self.phase = Phase.AWAITING_EVENT_ACK
            self._published_at = time.monotonic()
            if self.acknowledged_phase >= self.pending_phase:
                self._release_pending()
            return
        self._publish_stream(output)

    def _release_pending(self) -> None:
        output, self.pending = self.pending, None
        if output is not None:
            self._publish_stream(output)

    def _publish_stream(self, output: StepOutput) -> None:
        # /clock and the state as raw CDR (fairsep_common.ros.cdr): rclpy's conversion of a
        # Python message cost more than the rest of the publication.
        sec, nanosec = stamp_parts(output.t_s)
        self.clock_pub.publish(CLOCK_CDR.encode(sec, nanosec))
        self.current = output
        self.phase = Phase.AWAITING_COMMAND
        self._published_at = time.monotonic()
        self._state_published_at[output.step] = self._published_at
        self.state_pub.publish(self._state_cdr(output, sec, nanosec, self.separation_phase))
        # The disturbance is informational (nobody waits for it): published after the state
        # (off the critical path, it overlaps the controller's work), and only when it changes
        # or the keep-alive is due, and at the last step; `analyze` holds it between messages.
        values = output.disturbance
        if (
            values != self._last_disturbance
            or output.step - self._last_disturbance_step >= self._keep_alive_steps
            or output.step >= self.sim.n_steps
        ):
            self.disturbance_pub.publish(self._disturbance_msg(output, time_msg(output.t_s)))
            self._last_disturbance = values
            self._last_disturbance_step = output.step
            self.disturbances_published += 1
        self._report_progress(output)

    def wait_for_delivery(self, timeout_s: float = FINAL_DELIVERY_S) -> bool:
        """Wait (bounded) until every reader acknowledged every sample published.

        Called before the process exits: a reliable sample still being (re)sent when the writer
        disappears is lost for a slow reader (the last states of a run, for the recorder).
        Bounded because Fast DDS readers acknowledge on the writer's next heartbeat (seconds
        apart); the samples themselves are already delivered by then in the normal case, but a
        recorder lagging behind the loop under load is still receiving them (FINAL_DELIVERY_S).
        """
        deadline = time.monotonic() + timeout_s
        acked = True
        publishers = (
            self.state_pub,
            self.disturbance_pub,
            self.clock_pub,
            self.separation_pub,
            self.separation_phase_pub,
            self.status_pub,
        )
        for publisher in publishers:
            remaining_ns = int(max(deadline - time.monotonic(), 0.0) * 1e9)
            acked = publisher.wait_for_all_acked(Duration(nanoseconds=remaining_ns)) and acked
        return acked

    def _finish(self) -> None:
        self.phase = Phase.DONE
        elapsed = max(time.monotonic() - self._wall_start, 1e-9)
        sim_time = self.current.t_s if self.current else 0.0
        latency = self.latency_stats()
        self.get_logger().info(
            f"done: {self.sim.n_steps} steps, sim {sim_time:.3f} s in {elapsed:.2f} s wall"
            f" (real-time factor {sim_time / elapsed:.2f}), missed commands"
            f" {self.missed_commands}, late commands {self.late_commands}, handshake timeouts"
            f" {self.handshake_timeouts}, refused commands {self.command_guard.foreign}"
            f" foreign / {self.command_guard.out_of_order} out of order; state->command latency p50"
            f" {1e3 * latency['p50_s']:.3f} ms, p99 {1e3 * latency['p99_s']:.3f} ms, max"
            f" {1e3 * latency['max_s']:.3f} ms over {latency['answered']} steps;"
            f" {self.disturbances_published} disturbance messages; process CPU"
            f" {time.process_time() - self._cpu_start_s:.2f} s"
            + (
                f"; flow control waited {self.recorder_waits} time(s) for the recorder,"
                f" {self.recorder_wait_s:.3f} s wall, {self.recorder_timeouts} timeout(s)"
                if self.flow_control or self.recorder_timeouts
                else ""
            )
            + (
                f"; {self.behind_schedule} states published > half a period late (worst"
                f" {1e3 * self._max_behind_s:.3f} ms), schedule moved on by"
                f" {1e3 * self.slipped_s:.1f} ms"
                if self.mode == "realtime"
                else ""
            )
        )
        self._publish_status(self.sim.n_steps, sim_time, sim_time / elapsed, done=True)

    def latency_stats(self) -> dict[str, Any]:
        """Round trip over the steps answered: state published to its command received.

        Wall time in the simulator, from just before the state of step k is published to the
        receipt of the first ElevatorCommand of step k, whether it came in time to be flown or
        not. Steps flown: every step but the last (whose state is published, never flown).
        """
        flown = self.latency_s[: self.sim.n_steps]
        answered = flown[np.isfinite(flown)]
        nan = math.nan
        return {
            "steps_flown": int(flown.size),
            "answered": int(answered.size),
            "p50_s": float(np.percentile(answered, 50)) if answered.size else nan,
            "p99_s": float(np.percentile(answered, 99)) if answered.size else nan,
            "max_s": float(answered.max()) if answered.size else nan,
        }

    def _report_progress(self, output: StepOutput) -> None:
        now = time.monotonic()
        if now < self._next_progress:
            return
        self._next_progress = now + self.progress_period_s
        elapsed = max(now - self._wall_start, 1e-9)
        self.get_logger().info(
            f"t = {output.t_s:7.3f} s  step {output.step}/{self.sim.n_steps}"
            f"  real-time factor {output.t_s / elapsed:.2f}"
        )
        self._publish_status(output.step, output.t_s, output.t_s / elapsed, done=False)

    def _publish_status(self, step: int, sim_time_s: float, rtf: float, done: bool) -> None:
        """Latch the run's progress on SIMULATOR_STATUS_TOPIC (what ``scenario`` draws)."""
        values = {
            "step": str(step),
            "n_steps": str(self.sim.n_steps),
            "sim_time_s": repr(float(sim_time_s)),
            "real_time_factor": repr(float(rtf)),
            "done": "true" if done else "false",
            "refused_foreign_commands": str(self.command_guard.foreign),
            "refused_out_of_order_commands": str(self.command_guard.out_of_order),
        }
        if done:  # the run's loop figures (scenario writes them into summary.json)
            latency = self.latency_stats()
            flown = max(latency["steps_flown"], 1)
            values |= {
                "mode": self.mode,
                "late_commands": str(self.late_commands),
                "missed_commands": str(self.missed_commands),
                "handshake_timeouts": str(self.handshake_timeouts),
                "fresh_share": repr((flown - self.late_commands - self.missed_commands) / flown),
                "latency_p50_s": repr(latency["p50_s"]),
                "latency_p99_s": repr(latency["p99_s"]),
                "latency_max_s": repr(latency["max_s"]),
                "latency_answered": str(latency["answered"]),
                "behind_schedule": str(self.behind_schedule),
                "max_behind_schedule_s": repr(self._max_behind_s),
                "schedule_slipped_s": repr(self.slipped_s),
                "disturbance_messages": str(self.disturbances_published),
                "flow_control": "true" if self.flow_control or self.recorder_timeouts else "false",
                "recorder_waits": str(self.recorder_waits),
                "recorder_wait_s": repr(self.recorder_wait_s),
                "recorder_timeouts": str(self.recorder_timeouts),
            }
        status = DiagnosticStatus(
            level=DiagnosticStatus.OK,
            name="simulator",
            message="done" if done else self.phase.value,
            values=[KeyValue(key=key, value=value) for key, value in values.items()],
        )
        self.status_pub.publish(DiagnosticArray(status=[status]))

    # --- messages -----------------------------------------------------------------------------
    @staticmethod
    def _state_cdr(output: StepOutput, sec: int, nanosec: int, separation_phase: int) -> bytes:
        """The VehicleState of ``output`` as raw CDR (stamp ``sec``/``nanosec``), every field in
        STATE_CDR.leaf_names order."""
        state = output.state
        return STATE_CDR.encode(
            sec,
            nanosec,
            STATE_FRAME_ID,
            output.step,
            state.omega_z_rad_s,
            state.alpha_rad,
            state.pitch_rad,
            state.flight_path_angle_rad,
            state.speed_m_s,
            state.altitude_m,
            state.downrange_m,
            state.mach,
            state.dynamic_pressure_pa,
            state.delta_e_rad,
            state.configuration,
            separation_phase,
        )

    @staticmethod
    def _disturbance_msg(output: StepOutput, stamp: Time) -> AeroDisturbance:
        disturbance = output.disturbance
        msg = AeroDisturbance()
        msg.header.stamp = stamp
        msg.header.frame_id = "body"
        msg.step = output.step
        msg.delta_c_l = disturbance.delta_c_l
        msg.delta_c_d = disturbance.delta_c_d
        msg.delta_c_y = disturbance.delta_c_y
        msg.delta_c_mz = disturbance.delta_c_mz
        msg.moment_z = disturbance.moment_z_nm
        msg.bolt_torque = disturbance.bolt_torque_nm
        msg.uncertainty_factor = [float(v) for v in disturbance.uncertainty_factor]
        msg.uncertainty_rows, msg.uncertainty_cols = disturbance.uncertainty_shape
        msg.state_rate_omega_z = disturbance.state_rate_omega_z_rad_s2
        msg.state_rate_alpha = disturbance.state_rate_alpha_rad_s
        return msg

    @staticmethod
    def _event_msg(event: Any) -> SeparationEvent:
        msg = SeparationEvent()
        msg.header.stamp = time_msg(event.t_s)
        msg.header.frame_id = "body"
        msg.phase = event.phase
        msg.time_since_bolt = event.time_since_bolt_s
        msg.relative_position_x = event.relative_position_x_m
        msg.relative_position_y = event.relative_position_y_m
        return msg


def main(args: list[str] | None = None) -> None:
    """Run the simulator until the scenario is flown; exit codes as in docs/ros.md.

    0 flown; 2 bad parameter or scenario; 3 no controller discovered, or another simulation in
    the ROS domain; 4 the controller departed during the run; 130 interrupted before the end.
    """
    try:
        init_or_refuse(args)
    except ParameterError as error:
        print(f"simulator: {error}", file=sys.stderr)
        sys.exit(EXIT_INVALID_INPUT)
    node: SimulatorNode | None = None
    code = 0
    try:
        node = SimulatorNode()
        executor = make_executor()
        executor.add_node(node)
        loop = HotLoop(node, executor)
        if node.mode == "realtime" and node.realtime_priority:
            node.get_logger().info(request_realtime_priority(node.realtime_priority))
        while rclpy.ok() and node.phase is not Phase.DONE:
            node.run_once(loop)
        code = node.exit_code
        node.wait_for_delivery()
    except (KeyboardInterrupt, ExternalShutdownException):
        code = EXIT_INTERRUPTED if node is None or node.phase is not Phase.DONE else node.exit_code
    except (ValueError, OSError, FairsepError) as error:  # bad parameters or scenario
        print(f"simulator: {error}", file=sys.stderr)
        code = EXIT_INVALID_INPUT
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    sys.exit(code)


if __name__ == "__main__":
    main()
