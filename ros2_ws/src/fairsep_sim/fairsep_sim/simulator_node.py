"""The simulator node: flies a scenario and publishes state, disturbance, separation and /clock.

Modes:
- ``lockstep`` (default): publish the state of step k, wait for the ElevatorCommand of step k,
  then advance. Deterministic and as fast as DDS allows. A command that does not arrive within
  ``command_timeout_s`` (wall time) is counted as missed; the previous command is held.
  At a step where the separation phase changes, the event is published first and the simulator
  waits (up to ``handshake_timeout_s``) for a ControllerStatus acknowledging that phase before it
  publishes the state, so the controller switches at the same step in every run.
- ``realtime``: paced by the wall clock at the control rate; whatever command is newest is used;
  a step without a fresh command is counted as late.

The node is the time source: it publishes /clock and never uses sim time itself.
"""

from __future__ import annotations

import math
import sys
import time
from enum import Enum
from typing import Any

import rclpy
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.duration import Duration
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node, NodeNameNonExistentError
from rosgraph_msgs.msg import Clock

from fairsep_common.errors import FairsepError
from fairsep_common.exit_codes import (
    EXIT_INCOMPLETE,
    EXIT_INTERRUPTED,
    EXIT_INVALID_INPUT,
    EXIT_OK,
    EXIT_REFUSED,
)
from fairsep_common.ros.executors import make_executor
from fairsep_common.ros.parameters import (
    ParameterError,
    declare,
    descriptor,
    init_or_refuse,
    refuse_unknown_parameters,
)
from fairsep_common.ros.stamps import time_msg
from fairsep_common.ros.topics import (
    AERO_DISTURBANCE_TOPIC,
    CLOCK_TOPIC,
    CONTROLLER_STATUS_TOPIC,
    DIAGNOSTICS_TOPIC,
    ELEVATOR_COMMAND_TOPIC,
    GAIN_SET_TOPIC,
    SEPARATION_PHASE_TOPIC,
    SEPARATION_TOPIC,
    SIMULATOR_STATUS_TOPIC,
    STATE_TOPIC,
    clock_qos,
    latched_qos,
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
#: Longest wall-time wait or period a parameter may ask for [s] (a day: longer is a typo).
MAX_WAIT_S = 86_400.0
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
PROGRESS_PERIOD = descriptor(
    "wall time between progress log lines and run status [s]", constraints="> 0"
)


class Phase(Enum):
    """Where the simulator is in its run."""

    WAITING_FOR_PEERS = "waiting for peers"
    AWAITING_COMMAND = "awaiting command"
    AWAITING_EVENT_ACK = "awaiting event acknowledgement"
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
        self.wait_for_subscriber_node = str(
            declare(self, "wait_for_subscriber_node", "", WAIT_FOR_SUBSCRIBER_NODE)
        )
        self.start_delay_s = float(declare(self, "start_delay_s", 0.0, START_DELAY))
        self.event_handshake = bool(declare(self, "event_handshake", True, EVENT_HANDSHAKE))
        self.handshake_timeout_s = float(
            declare(self, "handshake_timeout_s", 1.0, HANDSHAKE_TIMEOUT)
        )
        self.progress_period_s = float(declare(self, "progress_period_s", 2.0, PROGRESS_PERIOD))
        refuse_unknown_parameters(self)
        if self.mode not in MODES:
            raise ValueError(f"parameter 'mode' must be one of {MODES}, got {self.mode!r}")
        for name, value in (
            ("control_rate_hz", control_rate_hz),
            ("duration_s", duration_s),
            ("command_timeout_s", self.command_timeout_s),
            ("departure_timeout_s", self.departure_timeout_s),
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
        self.create_subscription(
            ElevatorCommand, ELEVATOR_COMMAND_TOPIC, self._on_command, stream_qos()
        )
        self.create_subscription(
            ControllerStatus, CONTROLLER_STATUS_TOPIC, self._on_status, stream_qos()
        )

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
        #: Commands missed in the current stretch (warned about once, at its start).
        self._missed_in_episode = 0
        self._published_at = time.monotonic()
        self._started_at = time.monotonic()
        self._wall_start = 0.0
        self._next_progress = 0.0
        period = 1.0 / control_rate_hz if self.mode == "realtime" else 0.01
        self.create_timer(period, self._on_timer)
        self.get_logger().info(
            f"scenario {self.scenario_name}: {self.sim.n_steps} steps at {control_rate_hz:g} Hz,"
            f" {substeps} substeps, separation t0 = {separation_time_s:g} s, mode {self.mode}"
        )

    # --- peers and commands -------------------------------------------------------------------
    def _peers_ready(self) -> bool:
        ready = (
            self.state_pub.get_subscription_count() >= self.min_state_subscribers
            and self.count_publishers(ELEVATOR_COMMAND_TOPIC) >= 1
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

    def _on_command(self, command: ElevatorCommand) -> None:
        self.commands_received += 1
        current = self.current
        if current is None or command.step != current.step:
            return  # an answer to an old step (after a timeout) or before the start
        if self._missed_in_episode:
            self._commands_resumed(command.step)
        if not math.isfinite(command.delta_e):
            self.get_logger().warning(f"non-finite command at step {command.step}; holding")
        else:
            self.last_command_rad = float(command.delta_e)
        self.fresh_command = True
        if self.mode == "lockstep" and self.phase is Phase.AWAITING_COMMAND:
            self._advance()

    def _on_status(self, status: ControllerStatus) -> None:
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
        if self.phase is not Phase.AWAITING_COMMAND:
            return
        if self.mode == "realtime":
            if not self.fresh_command:
                self.late_commands += 1
                # A lagging realtime controller still answers (older steps): look at the graph
                # only when nothing at all arrived since the last look.
                if self.commands_received != self._received_at_check:
                    self._received_at_check = self.commands_received
                    self._silent_since = now
                elif self._controller_departed(now):
                    return
            self._advance()
        elif now - self._published_at > self.command_timeout_s:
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
        if self.count_publishers(ELEVATOR_COMMAND_TOPIC) == 0:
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
        self._wall_start = time.monotonic()
        self._next_progress = self._wall_start + self.progress_period_s
        self.get_logger().info("peers discovered; starting")
        self._publish(self.sim.reset())

    def _advance(self) -> None:
        if self.sim.done:
            self._finish()
            return
        self._publish(self.sim.step(self.last_command_rad))

    def _publish(self, output: StepOutput) -> None:
        self.fresh_command = False
        for event in output.events:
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
        stamp = time_msg(output.t_s)
        self.clock_pub.publish(Clock(clock=stamp))
        self.current = output
        self.phase = Phase.AWAITING_COMMAND
        self._published_at = time.monotonic()
        self.state_pub.publish(self._state_msg(output, stamp))
        # The disturbance is informational (nobody waits for it): publishing it after the state
        # takes it off the lockstep loop's critical path (it overlaps the controller's work).
        self.disturbance_pub.publish(self._disturbance_msg(output, stamp))
        self._report_progress(output)

    def wait_for_delivery(self, timeout_s: float = 1.0) -> bool:
        """Wait (bounded) until every reader acknowledged every sample published.

        Called before the process exits: a reliable sample still being (re)sent when the writer
        disappears is lost for a slow reader (the last states of a run, for the recorder).
        Bounded because Fast DDS readers acknowledge on the writer's next heartbeat (seconds
        apart); the samples themselves are already delivered by then in the normal case.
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
        self.get_logger().info(
            f"done: {self.sim.n_steps} steps, sim {sim_time:.3f} s in {elapsed:.2f} s wall"
            f" (real-time factor {sim_time / elapsed:.2f}), missed commands"
            f" {self.missed_commands}, late commands {self.late_commands}, handshake timeouts"
            f" {self.handshake_timeouts}"
        )
        self._publish_status(self.sim.n_steps, sim_time, sim_time / elapsed, done=True)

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
    def _state_msg(output: StepOutput, stamp: Time) -> VehicleState:
        state = output.state
        msg = VehicleState()
        msg.header.stamp = stamp
        msg.header.frame_id = "body"
        msg.step = output.step
        msg.omega_z = state.omega_z_rad_s
        msg.alpha = state.alpha_rad
        msg.pitch = state.pitch_rad
        msg.flight_path_angle = state.flight_path_angle_rad
        msg.speed = state.speed_m_s
        msg.altitude = state.altitude_m
        msg.downrange = state.downrange_m
        msg.mach = state.mach
        msg.dynamic_pressure = state.dynamic_pressure_pa
        msg.delta_e = state.delta_e_rad
        msg.configuration = state.configuration
        return msg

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
        while rclpy.ok() and node.phase is not Phase.DONE:
            executor.spin_once(timeout_sec=0.1)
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
