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

import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from rclpy.duration import Duration
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.serialization import serialize_message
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
from fairsep_common.ros.executors import (
    HotLoop,
    make_executor,
    pin_threads,
    request_realtime_priority,
)
from fairsep_common.ros.parameters import ParameterError, init_or_refuse
from fairsep_common.ros.provenance import HeldMessages, guard_message, source_guard
from fairsep_common.ros.record_batch import RecordBatchPublisher
from fairsep_common.ros.stamps import stamp_parts, stamp_seconds, time_msg
from fairsep_common.ros.topics import (
    AERO_DISTURBANCE_TOPIC,
    CLOCK_TOPIC,
    CONTROLLER_STATUS_TOPIC,
    ELEVATOR_COMMAND_TOPIC,
    RECORDER_PROGRESS_TOPIC,
    SEPARATION_PHASE_TOPIC,
    SEPARATION_TOPIC,
    SIMULATOR_STATUS_TOPIC,
    STATE_TOPIC,
    clock_qos,
    latched_qos,
    loop_reader_qos,
    recorder_progress_qos,
    run_status_qos,
    separation_qos,
    stream_publisher_qos,
)
from fairsep_msgs.msg import (
    AeroDisturbance,
    ControllerStatus,
    ElevatorCommand,
    SeparationEvent,
    VehicleState,
)
from fairsep_sim.core.simulation import StepOutput
from fairsep_sim.departure import DepartureWatch
from fairsep_sim.flow_control import RecorderFlowControl
from fairsep_sim.loop_statistics import LoopStatistics
from fairsep_sim.peer_discovery import missing_controller_message, subscribes_to_loop
from fairsep_sim.simulator_messages import (
    CLOCK_CDR,
    COMMAND_CDR,
    disturbance_msg,
    event_msg,
    run_status_msg,
    state_cdr,
)
from fairsep_sim.simulator_parameters import SimulatorParameters, declare_simulator_parameters

#: Realtime: housekeeping waits for a step whose command is in hand, at most this long [s].
HOUSEKEEPING_LIMIT_S = 0.1
#: Longest wait at the end of a run for every reader's acknowledgement [s]: a recorder that lags
#: behind the loop (under load) is still receiving the last samples when the loop ends; with
#: 1 s a loaded recorded run once lost its last 230 of 601 states from the bag.
FINAL_DELIVERY_S = 4.0
#: The same once the recorder has announced the last state: a grace for other readers [s].
FINAL_GRACE_S = 0.1
#: Most entries of one record batch (the simulator's: state and /clock per step, a disturbance
#: now and then; about 200 steps): what a recorder killed between two of its polls can lose at
#: most, per publisher. Below BATCH_PERIOD_S of steps on a fast host, the cap sets the batch
#: rate, and each batch costs the loop a delivery: at 100 entries a composed loop at 14,000
#: steps/s handed over about 280 batches/s and lost 29 % to recording, at 400 about 10-14 %
#: (docs/recording.md, "Batches per second").
BATCH_MAX_ENTRIES = 400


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
        #: The parameters as declared and validated (fairsep_sim.simulator_parameters).
        self.parameters = declare_simulator_parameters(self)
        self.sim = self.parameters.simulation()
        self._create_endpoints(self.parameters.controller_node)
        #: Flow control (lockstep): the recorder's progress and the loop's lead over it.
        self.flow = RecorderFlowControl(
            self.parameters.recorder_window_steps,
            self.parameters.control_rate_hz,
            self.parameters.recorder_timeout_s,
        )
        #: What the run counts: commands missed or late, latency, schedule, messages.
        self.stats = LoopStatistics(self.sim.n_steps)
        self._init_loop_state(self.parameters)
        self.create_timer(0.01, self._on_timer)
        self.get_logger().info(
            f"scenario {self.parameters.scenario}: {self.sim.n_steps} steps at"
            f" {self.parameters.control_rate_hz:g} Hz, {self.parameters.substeps} substeps,"
            f" separation t0 = {self.parameters.separation_time_s:g} s, mode {self.mode}"
        )

    @property
    def mode(self) -> str:
        """``lockstep`` or ``realtime`` (module docstring)."""
        return self.parameters.mode

    @property
    def realtime_priority(self) -> int:
        """SCHED_FIFO priority asked for in realtime mode (0: normal scheduling)."""
        return self.parameters.realtime_priority

    def _create_endpoints(self, controller_node: str) -> None:
        """Publishers, subscriptions and the source guards of the controller's messages."""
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
        # The recorder's copy of the per-step streams, in batches (fairsep_common.ros.record_batch):
        # entry 0 /clock, 1 the state, 2 the disturbance, logged at their step's sim time.
        self.record_batch = RecordBatchPublisher(
            self, (CLOCK_TOPIC, STATE_TOPIC, AERO_DISTURBANCE_TOPIC)
        )
        # Source integrity (fairsep_common.integrity): commands and acknowledgements only from
        # the controller, in sequence.
        self.command_guard = source_guard(self, ELEVATOR_COMMAND_TOPIC, controller_node)
        self.status_guard = source_guard(self, CONTROLLER_STATUS_TOPIC, controller_node)
        # Flow control believes only the recorder's progress.
        self.progress_guard = source_guard(
            self, RECORDER_PROGRESS_TOPIC, self.parameters.recorder_node
        )
        self.command_held = HeldMessages(self, self._on_command)
        self.status_held = HeldMessages(self, self._on_status)
        # Raw: the callback reads the CDR bytes through a view (COMMAND_CDR), no message built.
        self.command_sub = self.create_subscription(
            ElevatorCommand, ELEVATOR_COMMAND_TOPIC, self._on_command, loop_reader_qos(), raw=True
        )
        self.status_sub = self.create_subscription(
            ControllerStatus, CONTROLLER_STATUS_TOPIC, self._on_status, loop_reader_qos()
        )
        # Flow control (lockstep): the recorder's progress, taken on the step path only when the
        # loop is a window ahead of what it last heard (about once per window); housekeeping
        # serves whatever else arrives (the recorder repeats it every poll, ~100/s wall).
        self.recorder_progress_sub = self.create_subscription(
            Clock, RECORDER_PROGRESS_TOPIC, self._on_recorder_progress, recorder_progress_qos()
        )

    def _init_loop_state(self, parameters: SimulatorParameters) -> None:
        """The run's state before the first step: phase, steps in hand, commands, schedule."""
        self.separation_phase = 0  # the phase announced last, carried by every state
        self.phase = Phase.WAITING_FOR_PEERS
        self._ready_since: float | None = None
        self.current: StepOutput | None = None
        self.pending: StepOutput | None = None
        self.pending_phase = 0
        self.acknowledged_phase = 0
        self.last_command_rad = 0.0
        #: Step of the command whose deflection is ``last_command_rad`` (None: none received).
        self.last_command_step: int | None = None
        #: (step of the command flown, held) over the interval ending at the next state
        #: published: VehicleState.flown_command_step / flown_command_held.
        self._flown: tuple[int, bool] = (0, False)
        self.fresh_command = False
        self.exit_code = EXIT_OK
        #: The controller's signs of life (judged when a command is overdue).
        self.departure = DepartureWatch(parameters.departure_timeout_s)
        #: Commands missed in the current stretch (warned about once, at its start).
        self._missed_in_episode = 0
        self._published_at = time.monotonic()
        self._started_at = time.monotonic()
        self._cpu_start_s = time.process_time()
        self._wall_start = 0.0
        self._schedule_origin = 0.0
        self._next_progress = 0.0
        self.control_period_s = 1.0 / parameters.control_rate_hz
        #: Disturbance keep-alive in steps (0: every step), and the last one published.
        self._keep_alive_steps = round(
            parameters.disturbance_keep_alive_s * parameters.control_rate_hz
        )
        self._last_disturbance: Any = None
        self._last_disturbance_step = -1
        #: Realtime: the next step, flown as soon as its command arrived (published at its tick).
        self._prepared: StepOutput | None = None
        #: Batches published when the recorder announced the last state (None: it did not):
        #: the recorder holds every one of them, so the final wait need not wait for its acks.
        self._batches_confirmed: int | None = None
        #: A record batch is handed over at this many entries at the latest (two or three per
        #: step: at most half the flow control window in steps, and at most BATCH_MAX_ENTRIES
        #: so that a killed recorder loses little), or every BATCH_PERIOD_S.
        self._batch_entries = max(min(parameters.recorder_window_steps, BATCH_MAX_ENTRIES), 8)

    # --- peers and commands -------------------------------------------------------------------
    def state_subscribers(self) -> int:
        """Subscribers of the state: of its topic, and of the record batches that carry it."""
        return (
            self.state_pub.get_subscription_count()
            + self.record_batch.publisher.get_subscription_count()
        )

    def _peers_ready(self) -> bool:
        ready = (
            self.state_subscribers() >= self.parameters.min_state_subscribers
            and self.count_publishers(ELEVATOR_COMMAND_TOPIC) >= 1
            and self.status_pub.get_subscription_count() >= self.parameters.min_status_subscribers
        )
        if ready and self.parameters.wait_for_subscriber_node:
            # The recorder (or another listener) must subscribe to every loop topic, and our own
            # publishers must have matched its subscriptions (writer side: what delivery needs).
            streams_matched = self.record_batch.publisher.get_subscription_count() >= 1 or (
                self.disturbance_pub.get_subscription_count() >= 1
                and self.clock_pub.get_subscription_count() >= 1
            )
            ready = (
                subscribes_to_loop(self, self.parameters.wait_for_subscriber_node)
                and streams_matched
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
        return now - self._ready_since >= self.parameters.start_delay_s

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
        self.stats.commands_received += 1
        current = self.current
        step = int(command.step)
        self.stats.note_answer(step, time.monotonic())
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
            self.last_command_step = step
        self.fresh_command = True
        if self.phase is not Phase.AWAITING_COMMAND:
            return
        if self.mode == "lockstep":
            self._advance()
        elif not self.sim.done:
            # Realtime: fly the step now, publish its state at its tick (the tick then costs
            # only the publication, and the step's physics is off the next round trip).
            self._prepared = self._fly()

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
        """The timeouts of the phase the run is in (the 10 ms timer, served by housekeeping)."""
        now = time.monotonic()
        self.record_batch.maybe_flush(now)
        if self.phase is Phase.WAITING_FOR_PEERS:
            self._wait_for_peers(now)
        elif self.phase is Phase.AWAITING_EVENT_ACK:
            self._check_handshake(now)
        elif self.phase is Phase.AWAITING_RECORDER:
            self._check_recorder(now)
        elif self.phase is Phase.AWAITING_COMMAND and self.mode == "lockstep":
            self._check_command(now)  # realtime ticks come from run_once's schedule

    def _wait_for_peers(self, now: float) -> None:
        """Start once the peers are there; refuse a second simulation or a missing controller."""
        parameters = self.parameters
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
        elif now - self._started_at > parameters.discovery_timeout_s:
            self.get_logger().error(
                missing_controller_message(
                    parameters,
                    self.state_subscribers(),
                    self.status_pub.get_subscription_count(),
                )
            )
            self.exit_code = EXIT_REFUSED
            self.phase = Phase.DONE

    def _check_handshake(self, now: float) -> None:
        """Go on without the controller's acknowledgement once the handshake timed out."""
        if now - self._published_at > self.parameters.handshake_timeout_s:
            self.stats.handshake_timeouts += 1
            self.get_logger().warning(
                f"no controller acknowledgement of separation phase {self.pending_phase}"
                f" within {self.parameters.handshake_timeout_s:g} s; continuing"
            )
            self._release_pending()

    def _check_recorder(self, now: float) -> None:
        """Give up on a recorder that left the graph or whose progress did not come in time."""
        departed = self.recorder_progress_sub.get_publisher_count() == 0
        if not (departed or self.flow.overdue(now)):
            return
        self.flow.give_up()
        why = (
            "the recorder left the graph"
            if departed
            else f"the recorder's progress did not come within the window for"
            f" {self.parameters.recorder_timeout_s:g} s"
        )
        going_on = "ending the run" if self.sim.done else "flying on without flow control"
        self.get_logger().warning(
            f"{why} at step {self.current.step if self.current else -1} (its newest"
            f" state: sim {self.flow.progress_s:.3f} s); {going_on}: the bag may"
            " miss samples"
        )
        self._advance()

    def _check_command(self, now: float) -> None:
        """Lockstep: hold the last command once the step's is overdue (or end, if departed)."""
        if now - self._published_at <= self.parameters.command_timeout_s:
            return
        if self._controller_departed(now):
            return
        self.stats.missed_commands += 1
        self._missed_in_episode += 1
        if self._missed_in_episode == 1:  # one warning per episode, not per step
            self.get_logger().warning(
                f"no command for step {self.current.step if self.current else -1} within"
                f" {self.parameters.command_timeout_s:g} s; holding"
                f" {self.last_command_rad:.4g} rad (the run ends if none arrives for"
                f" {self.parameters.departure_timeout_s:g} s)"
            )
        self._advance()

    def _realtime_tick(self, now: float) -> None:
        """Fly the step whose tick has come: its own command if it arrived, else held (late).

        At the tick after the last state there is nothing left to fly: the run ends.
        """
        if not self.fresh_command and not self.sim.done:
            self.stats.late_commands += 1
            # A lagging realtime controller still answers (older steps): look at the graph
            # only when nothing at all arrived since the last look.
            heard = self.departure.heard(self.stats.commands_received, now)
            if not heard and self._controller_departed(now):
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
                fairsep_bringup.composed_flight: the controller's separation and state). They are
                pumped before this node's own in the same take / wait: the state this node
                publishes is delivered to them inside ``publish`` (same DDS participant), their
                callbacks run here and publish the command, which this node then takes without a
                wake-up.
        """
        if self.phase is Phase.WAITING_FOR_PEERS:
            loop.executor.spin_once(timeout_sec=0.01)  # the 10 ms timer starts the run
            return
        if self.mode == "realtime" and self.phase is Phase.AWAITING_COMMAND:
            self._realtime_round(loop, peers)
            return
        if self.phase is Phase.AWAITING_COMMAND:
            loop.wait((*peers, self.command_sub), loop.seconds_to_housekeeping())
        elif self.phase is Phase.AWAITING_EVENT_ACK:
            loop.wait((*peers, self.status_sub, self.command_sub), loop.seconds_to_housekeeping())
        elif self.phase is Phase.AWAITING_RECORDER:
            loop.wait((self.recorder_progress_sub,), loop.seconds_to_housekeeping())
        loop.housekeeping()

    def _realtime_round(self, loop: HotLoop, peers: Sequence[Subscription[Any]]) -> None:
        """Realtime: wait for the step's command until its tick, then fly the tick."""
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
        self._schedule_origin += self.stats.note_tick(now - tick_at, self.control_period_s)
        self._realtime_tick(now)

    def _controller_departed(self, now: float) -> bool:
        """End the run if the controller has left: no command publisher, or none for too long.

        Called only when a command is overdue (:mod:`fairsep_sim.departure`). Returns True when
        the run was ended (phase DONE, exit code EXIT_INCOMPLETE).
        """
        listed = self.count_publishers(ELEVATOR_COMMAND_TOPIC) > 0
        reason = self.departure.reason(
            now, self.stats.commands_received, listed, self._published_at
        )
        if reason is None:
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
        self.flow.active = (
            self.mode == "lockstep"
            and self.parameters.recorder_window_steps > 0
            and self.recorder_progress_sub.get_publisher_count() > 0
        )
        if self.flow.active:
            self.get_logger().info(
                f"flow control: at most {self.parameters.recorder_window_steps} steps ahead of the"
                " recorder's progress"
            )
        self._wall_start = time.monotonic()
        self._cpu_start_s = time.process_time()
        self._schedule_origin = self._wall_start  # realtime: wall time of step 0's tick
        self._next_progress = self._wall_start + self.parameters.progress_period_s
        self.get_logger().info("peers discovered; starting")
        self._flown = (0, False)  # the first state ends no interval
        self._publish(self.sim.reset())

    def _advance(self) -> None:
        """Fly the next step, or finish after the last one; with flow control, first wait
        while the recorder is a window behind (after the last step: until it has the last
        state, so the run ends with every state in the bag; bounded by recorder_timeout_s)."""
        if self.flow.active and self._recorder_behind():
            if self.phase is not Phase.AWAITING_RECORDER:
                self.phase = Phase.AWAITING_RECORDER
                self.flow.start_wait(time.monotonic())
                # The recorder needs the states it has not got yet, written at once.
                self.record_batch.flush(awaited=True)
            return  # run_once waits for the recorder's progress; _on_recorder_progress goes on
        if self.phase is Phase.AWAITING_RECORDER:
            self.flow.end_wait(time.monotonic())
        if self.sim.done:
            current = self.current
            if self.flow.active and current is not None and not self.flow.ahead(current.t_s, True):
                self._batches_confirmed = self.record_batch.published  # it has the last state
            self._finish()
            return
        self._publish(self._fly())

    def _fly(self) -> StepOutput:
        """Fly the next step on the command in hand, noting which command that is: the state
        it ends in carries that command's step, and whether it was held (the answer to the
        step just flown from was late, missing or non-finite; or no command came yet)."""
        flown = self.last_command_step
        current = self.current
        self._flown = (
            flown if flown is not None else 0,
            flown is None or current is None or flown != current.step,
        )
        return self.sim.step(self.last_command_rad)

    def _recorder_behind(self) -> bool:
        """True if the step last published is a window or more ahead of the recorder's progress
        (after the last step: if the recorder has not announced the last state).

        The progress is taken only when the last one heard is a window behind (a recorder
        announces it every poll, ~10 ms wall): one take per window in steady state.
        """
        current = self.current
        if current is None or not self.flow.ahead(current.t_s, self.sim.done):
            return False
        with self.recorder_progress_sub.handle:
            taken = self.recorder_progress_sub.handle.take_message(Clock, False)
        if taken is not None and self._recorder_spoke(taken[1]):
            self.flow.note_progress(stamp_seconds(taken[0].clock))
        return self.flow.ahead(current.t_s, self.sim.done)

    def _recorder_spoke(self, info: Any) -> bool:
        """True if a progress message comes from the recorder (others are refused, counted)."""
        logger = self.get_logger()
        return guard_message(self.progress_guard, info, logger.info, logger.warning).accepted

    def _on_recorder_progress(self, progress: Clock, info: MessageInfo) -> None:
        if not self._recorder_spoke(info):
            return
        self.flow.note_progress(stamp_seconds(progress.clock))
        current = self.current
        if (
            self.phase is Phase.AWAITING_RECORDER
            and current is not None
            and not self.flow.ahead(current.t_s, self.sim.done)
        ):
            self._advance()

    def _publish(self, output: StepOutput) -> None:
        self.fresh_command = False
        for event in output.events:
            self.separation_phase = max(self.separation_phase, int(event.phase))
            message = event_msg(event)
            self.separation_pub.publish(message)
            self.separation_phase_pub.publish(message)  # the latest phase, latched alone
        if output.events and self.parameters.event_handshake and self.mode == "lockstep":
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
        stamp_ns = sec * 1_000_000_000 + nanosec
        batch = self.record_batch
        clock = CLOCK_CDR.encode(sec, nanosec)
        sent_ns = time.time_ns()
        self.clock_pub.publish(clock)
        batch.add(0, stamp_ns, sent_ns, clock)
        self.current = output
        self.phase = Phase.AWAITING_COMMAND
        self._published_at = time.monotonic()
        self.stats.state_published_at[output.step] = self._published_at
        state = state_cdr(output, sec, nanosec, self.separation_phase, self._flown)
        sent_ns = time.time_ns()
        self.state_pub.publish(state)
        batch.add(1, stamp_ns, sent_ns, state)
        # The disturbance is informational (nobody waits for it): published after the state
        # (off the critical path, it overlaps the controller's work), and only when it changes
        # or the keep-alive is due, and at the last step; `analyze` holds it between messages.
        values = output.disturbance
        if (
            values != self._last_disturbance
            or output.step - self._last_disturbance_step >= self._keep_alive_steps
            or output.step >= self.sim.n_steps
        ):
            disturbance = disturbance_msg(output, time_msg(output.t_s))
            if batch.active:  # serialised once: the same bytes on the topic and in the batch
                data = serialize_message(disturbance)
                sent_ns = time.time_ns()
                self.disturbance_pub.publish(data)
                batch.add(2, stamp_ns, sent_ns, data)
            else:
                self.disturbance_pub.publish(disturbance)
            self._last_disturbance = values
            self._last_disturbance_step = output.step
            self.stats.disturbances_published += 1
        # A batch well inside the flow control window, or its period is over. Half a window
        # ahead of the recorder's progress, the batch asks it to write at once, so that its
        # progress arrives before the loop reaches the window (RecorderFlowControl.flush_wanted).
        if len(batch.buffer) >= self._batch_entries or batch.due(self._published_at):
            urgent = self.flow.active and self.flow.flush_wanted(output.t_s)
            batch.flush(self._published_at, awaited=urgent)
        self._report_progress(output)

    def wait_for_delivery(self, timeout_s: float = FINAL_DELIVERY_S) -> bool:
        """Wait (bounded) until every reader acknowledged every sample published.

        Called before the process exits: a reliable sample still being (re)sent when the writer
        disappears is lost for a slow reader (the last states of a run, for the recorder).
        Bounded because Fast DDS readers acknowledge on the writer's next heartbeat (seconds
        apart); the samples themselves are already delivered by then in the normal case, but a
        recorder lagging behind the loop under load is still receiving them (FINAL_DELIVERY_S).
        When the recorder announced the last state and no batch followed, the record is
        complete and the wait is at most FINAL_GRACE_S, for readers outside the run: the
        acknowledgements come at the writers' next heartbeat, and waiting for them cost every
        recorded run 1.2-1.8 s.

        Returns:
            True if every reader acknowledged, or the recorder has the last state.
        """
        self.record_batch.flush()
        recorded = self._batches_confirmed == self.record_batch.published
        if recorded:
            timeout_s = min(timeout_s, FINAL_GRACE_S)
        deadline = time.monotonic() + timeout_s
        acked = True
        publishers = (
            self.record_batch.publisher,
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
        return acked or recorded

    def _finish(self) -> None:
        self.phase = Phase.DONE
        self.record_batch.flush()
        elapsed = max(time.monotonic() - self._wall_start, 1e-9)
        sim_time = self.current.t_s if self.current else 0.0
        self.get_logger().info(
            self.stats.summary_line(
                sim_time,
                elapsed,
                self.mode,
                self.flow,
                refused=(self.command_guard.foreign, self.command_guard.out_of_order),
                cpu_s=time.process_time() - self._cpu_start_s,
            )
        )
        self._publish_status(self.sim.n_steps, sim_time, sim_time / elapsed, done=True)

    def _report_progress(self, output: StepOutput) -> None:
        now = time.monotonic()
        if now < self._next_progress:
            return
        self._next_progress = now + self.parameters.progress_period_s
        elapsed = max(now - self._wall_start, 1e-9)
        self.get_logger().info(
            f"t = {output.t_s:7.3f} s  step {output.step}/{self.sim.n_steps}"
            f"  real-time factor {output.t_s / elapsed:.2f}"
        )
        self._publish_status(output.step, output.t_s, output.t_s / elapsed, done=False)

    def _publish_status(self, step: int, sim_time_s: float, rtf: float, done: bool) -> None:
        """Latch the run's progress on SIMULATOR_STATUS_TOPIC (what ``scenario`` draws)."""
        refused = (self.command_guard.foreign, self.command_guard.out_of_order)
        values = self.stats.status_values(step, sim_time_s, rtf, refused)
        if done:  # the run's loop figures (scenario writes them into summary.json)
            values |= {"done": "true"} | self.stats.final_values(self.mode, self.flow)
        message = "done" if done else self.phase.value
        self.status_pub.publish(run_status_msg("simulator", message, values))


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
        if node.parameters.cpu_affinity:
            node.get_logger().info(pin_threads(node.parameters.cpu_affinity))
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
