"""The switching controller node: u = sat(u0_c + K_j z), j switched on /fairsep/separation.

z = [x - x0_c, xi]: the deviation from the operating point of the configuration c the airframe
is in (VehicleState.configuration) and, for a design with integral action, the integrator xi
(fairsep_common.control_law, the law's one home; published in ControllerStatus.integrator_state).

Gains come from, in order: ``gain_set.*`` parameters (a gains file written by ``synthesize``,
passed with ``--ros-args --params-file gains.yaml``), the file named by the ``gains_file``
parameter, or a synthesis at start-up of the ``design`` parameter (default: the project's default
design). Whatever the source, the certificate is re-verified independently before the node
starts; uncertified gains are refused (non-zero exit, the failed check named).

Per VehicleState the node publishes an ElevatorCommand (same stamp, same step); a
ControllerStatus every ``status_period_steps`` states and at every switch, hold or saturated
command, and on every separation event (the simulator's lockstep handshake waits for that one).
The state is taken and the command published as raw CDR (:mod:`fairsep_common.ros.cdr`: no
Python message built on the per-step path). The GainSet it flies is latched on /fairsep/gain_set.
The watchdog turns a non-finite, out-of-range or stale state into a hold command plus a
diagnostic.

Parameters (docs/ros.md) are declared with descriptors; an unknown override is refused at
start-up. ``u_limit_rad``, the watchdog limits and the status/diagnostic periods can be set in
flight (validated first, applied from the next state, GainSet republished); the rest are
read-only.
"""

from __future__ import annotations

import math
import signal
import sys
import time
from typing import Any

import numpy as np
import rclpy
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rcl_interfaces.msg import SetParametersResult
from rclpy.clock import Clock
from rclpy.clock_type import ClockType
from rclpy.duration import Duration
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.serialization import serialize_message
from rclpy.signals import SignalHandlerOptions
from rclpy.subscription import MessageInfo

from fairsep_common.design import Design, flown_about, gain_set_message_fields
from fairsep_common.errors import FairsepError
from fairsep_common.exit_codes import EXIT_INVALID_INPUT, EXIT_OK
from fairsep_common.feedback import SwitchingStateFeedback
from fairsep_common.gains_file import PARAMETER_PREFIX, design_to_parameters
from fairsep_common.integrity import PhaseGuard
from fairsep_common.phases import DEFAULT_TRIGGER_PHASE
from fairsep_common.ros.cdr import codec
from fairsep_common.ros.executors import (
    HotLoop,
    declare_cpu_affinity,
    make_executor,
    pin_threads,
    request_realtime_priority,
)
from fairsep_common.ros.parameters import (
    ParameterError,
    declare,
    declare_overrides,
    descriptor,
    init_or_refuse,
    is_overridden,
    refuse_unknown_parameters,
    unknown_parameter_message,
)
from fairsep_common.ros.parameters import params_files as params_files_in
from fairsep_common.ros.provenance import HeldMessages, guard_message, source_guard
from fairsep_common.ros.record_batch import RecordBatchPublisher
from fairsep_common.ros.sim_time import GuardedSimTime
from fairsep_common.ros.stamps import parts_seconds, stamp_seconds, time_msg
from fairsep_common.ros.topics import (
    CONTROLLER_STATUS_TOPIC,
    DIAGNOSTICS_TOPIC,
    ELEVATOR_COMMAND_TOPIC,
    GAIN_SET_TOPIC,
    SEPARATION_TOPIC,
    STATE_TOPIC,
    latched_qos,
    loop_reader_qos,
    separation_qos,
    stream_publisher_qos,
)
from fairsep_common.supervisor import (
    DEFAULT_U_LIMIT_RAD,
    SupervisorError,
    SwitchingSupervisor,
    WatchdogLimits,
)
from fairsep_common.trim_schedule import OperatingPoints, TrimScheduleError, load_trim_schedule
from fairsep_control.core.design_source import resolve_design
from fairsep_msgs.msg import (
    ControllerStatus,
    ElevatorCommand,
    GainSet,
    SeparationEvent,
    VehicleState,
)

DIAGNOSTIC_NAME = "fairsep/controller"
#: Raw CDR of the per-step messages (the state taken, the command published).
STATE_CDR = codec(VehicleState)
COMMAND_CDR = codec(ElevatorCommand)
#: The state's header fields, read in one C call (the command echoes them).
_STATE_HEADER = STATE_CDR.getter("header.stamp.sec", "header.stamp.nanosec", "header.frame_id")
#: Watchdog parameters (fields of WatchdogLimits), changeable in flight.
WATCHDOG_PARAMETERS = ("max_abs_omega_z_rad_s", "max_abs_alpha_rad", "stale_limit_s")

GAINS_FILE = descriptor(
    "path of a gains YAML written by 'synthesize' (used when no gain_set.* parameters are"
    " given); '' = none"
)
DESIGN = descriptor(
    "named design (e.g. 'default') or design YAML, synthesised and certified at start-up when"
    " neither gain_set.* parameters nor gains_file are given"
)
TRIGGER_PHASE = descriptor(
    "first separation phase that selects mode 2 (1 = BOLT_FIRED = t0 .. 5 = LATERAL_PUSH_DONE)",
    integer_range=(1, 5),
)
U_LIMIT = descriptor(
    "elevator saturation of the absolute command, |delta_e| <= u_limit_rad [rad]; 0 = none."
    " Applied in flight from the next state on and republished on /fairsep/gain_set",
    read_only=False,
    floating_range=(0.0, 0.5 * math.pi),
    constraints="must exceed |u_trim_rad|",
)
X_TRIM = descriptor(
    "operating points x0_j = [omega_z rad/s, alpha rad] the law is flown about, n values per"
    " mode (or n for all modes)"
)
U_TRIM = descriptor("trim elevator u0_j [rad], one per mode (or one for all modes)")
TRIM_SCHEDULE = descriptor(
    "trim schedule flown instead of x_trim / u_trim_rad: a preset name (e.g. 'default') or a"
    " schedule YAML (fairsep_common/data/trim_schedules, docs/trim-schedule.md); its id is"
    " verified; '' = fixed operating points"
)
TRIM_ID = descriptor(
    "expected id of the operating points given by x_trim / u_trim_rad (OperatingPoints.id with"
    " the design's mode names); refused when they do not hash to it; '' = not checked"
)
MAX_OMEGA = descriptor(
    "watchdog: a state with |omega_z| above this is held, not fed to the law [rad/s]",
    read_only=False,
    constraints="finite, > 0",
)
MAX_ALPHA = descriptor(
    "watchdog: a state with |alpha| above this is held, not fed to the law [rad]",
    read_only=False,
    floating_range=(0.0, 0.5 * math.pi),
    constraints="> 0",
)
STALE = descriptor(
    "watchdog: a state older than this against sim time is held, not fed to the law [s]",
    read_only=False,
    constraints="finite, > 0",
)
STATUS_PERIOD = descriptor(
    "publish a ControllerStatus every this many states (and at every switch, hold, saturated"
    " command and separation event) [states]",
    read_only=False,
    integer_range=(1, 2**31 - 1),
)
DIAGNOSTIC_PERIOD = descriptor(
    "publish /diagnostics every this many states (and at every change of the watchdog verdict)"
    " [states]",
    read_only=False,
    integer_range=(1, 2**31 - 1),
)
SIMULATOR_NODE = descriptor(
    "node whose /fairsep/state and /fairsep/separation publishers are trusted (publisher identity"
    " from the message info; other publishers are refused and counted); '' = the first"
    " publisher heard on each topic"
)
REALTIME_PRIORITY = descriptor(
    "run the node's threads under SCHED_FIFO at this priority (1..99), for a realtime run on a"
    " loaded machine; 0 = normal scheduling (never for lockstep, whose loop never sleeps)",
    integer_range=(0, 99),
)
GAIN_SET = descriptor(
    "the certified gain set (a gains file from 'synthesize', passed with --params-file);"
    " re-certified at start-up"
)


def _refuse_unknown_gain_set_names(design: Design, overrides: dict[str, Any]) -> None:
    """Raise ParameterError for a ``gain_set.*`` name the gains file layout does not have."""
    known = set(design_to_parameters(design))
    unknown = set(overrides) - known
    if unknown:
        raise ParameterError(f"controller: {unknown_parameter_message(unknown, known)}")


def _check_operating_points(x_trim: list[float], u_trim: list[float], design: Design) -> None:
    """Raise ParameterError unless x_trim / u_trim hold finite values, one set or one per mode."""
    n_states, n_modes = design.physical_states, len(design.mode_names)
    for name, values, size in (("x_trim", x_trim, n_states), ("u_trim_rad", u_trim, 1)):
        if not all(math.isfinite(value) for value in values):
            raise ParameterError(f"controller: parameter {name!r} must be finite, got {values}")
        if len(values) not in {size, size * n_modes}:
            raise ParameterError(
                f"controller: parameter {name!r} must hold {size} value(s) (all modes) or"
                f" {size * n_modes} ({size} per mode, {n_modes} modes), got {len(values)}"
            )


class ControllerNode(Node):
    """See the module docstring."""

    def __init__(self, *, params_files: tuple[str, ...] = (), **node_options: Any) -> None:
        """Declare the parameters, resolve and re-certify the design, make the endpoints.

        Args:
            params_files: the ``--params-file`` paths of the process command line (main passes
                them; rclpy cannot tell a node which files it was given). Those in
                ``cli_args`` are added.
            node_options: rclpy Node options (context, parameter_overrides, cli_args, ...).

        Raises:
            DesignSourceError: no certified design for the exact mapping flown (file, field).
            ParameterError: a parameter is unknown or out of range (named).
        """
        super().__init__("controller", **node_options)
        files = params_files + params_files_in(node_options.get("cli_args"))
        gains_file = str(declare(self, "gains_file", "", GAINS_FILE))
        design_name = str(declare(self, "design", "default", DESIGN))
        self.trigger_phase = int(
            declare(self, "trigger_phase", DEFAULT_TRIGGER_PHASE, TRIGGER_PHASE)
        )
        u_limit = float(declare(self, "u_limit_rad", DEFAULT_U_LIMIT_RAD, U_LIMIT))
        x_trim = [float(v) for v in declare(self, "x_trim", [0.0, 0.0], X_TRIM)]
        u_trim = [float(v) for v in declare(self, "u_trim_rad", [0.0], U_TRIM)]
        trim_schedule = str(declare(self, "trim_schedule", "", TRIM_SCHEDULE))
        trim_id = str(declare(self, "trim_id", "", TRIM_ID))
        defaults = WatchdogLimits()
        limits = WatchdogLimits(
            max_abs_omega_z_rad_s=float(
                declare(self, "max_abs_omega_z_rad_s", defaults.max_abs_omega_z_rad_s, MAX_OMEGA)
            ),
            max_abs_alpha_rad=float(
                declare(self, "max_abs_alpha_rad", defaults.max_abs_alpha_rad, MAX_ALPHA)
            ),
            stale_limit_s=float(declare(self, "stale_limit_s", defaults.stale_limit_s, STALE)),
        )
        self.diagnostic_period_steps = int(
            declare(self, "diagnostic_period_steps", 1000, DIAGNOSTIC_PERIOD)
        )
        self.status_period_steps = int(declare(self, "status_period_steps", 10, STATUS_PERIOD))
        simulator_node = str(declare(self, "simulator_node", "simulator", SIMULATOR_NODE))
        self.realtime_priority = int(declare(self, "realtime_priority", 0, REALTIME_PRIORITY))
        #: CPUs every thread of the process runs on (empty: not pinned), checked here.
        self.cpu_affinity = declare_cpu_affinity(self)
        overrides = declare_overrides(self, PARAMETER_PREFIX, GAIN_SET)
        refuse_unknown_parameters(self, allowed_prefixes=(PARAMETER_PREFIX,))

        self.design, self.design_source = resolve_design(
            overrides,
            gains_file,
            design_name,
            params_files=files,
            design_named=is_overridden(self, "design"),
        )
        if overrides:
            _refuse_unknown_gain_set_names(self.design, overrides)
        self.law = SwitchingStateFeedback(self.design, None)  # saturation: the supervisor's
        points = self._operating_points(trim_schedule, trim_id, x_trim, u_trim)
        #: The design's own id (its gains file's gain_set.id), logged and on the GainSet.
        self.design_id = self.design.id
        # The design as flown: its id covers the operating points too (published on the
        # GainSet, every ControllerStatus and the run summary).
        self.design = flown_about(self.design, points, self._points_source)
        self.supervisor = SwitchingSupervisor(
            law=self.law,
            operating_points=self.design.operating_points,
            u_limit_rad=u_limit if u_limit > 0.0 else None,
            trigger_phase=self.trigger_phase,
            limits=limits,
        )

        self.command_pub = self.create_publisher(
            ElevatorCommand, ELEVATOR_COMMAND_TOPIC, stream_publisher_qos()
        )
        self.status_pub = self.create_publisher(
            ControllerStatus, CONTROLLER_STATUS_TOPIC, stream_publisher_qos()
        )
        self.gain_set_pub = self.create_publisher(GainSet, GAIN_SET_TOPIC, latched_qos())
        self.diagnostics_pub = self.create_publisher(
            DiagnosticArray, DIAGNOSTICS_TOPIC, stream_publisher_qos()
        )
        # The recorder's copy of the per-step outputs, in batches (fairsep_common.ros.record_batch):
        # entry 0 the command, 1 the status, logged at the sim time of the state last answered.
        self.record_batch = RecordBatchPublisher(
            self, (ELEVATOR_COMMAND_TOPIC, CONTROLLER_STATUS_TOPIC)
        )
        self.create_timer(
            self.record_batch.period_s,
            lambda: self.record_batch.maybe_flush(time.monotonic()),
            clock=Clock(clock_type=ClockType.STEADY_TIME),
        )
        # Source integrity (fairsep_common.integrity): who may send states and separation events,
        # in what order, and whether phase and configuration agree.
        self.state_guard = source_guard(self, STATE_TOPIC, simulator_node)
        self.separation_guard = source_guard(self, SEPARATION_TOPIC, simulator_node)
        # Messages of a simulator the graph has not named yet: judged again, never waited for.
        self.state_held = HeldMessages(self, self._on_state)
        self.separation_held = HeldMessages(self, self._on_separation)
        self.phases = PhaseGuard()
        # Sim time only from the simulator's /clock (rclpy's clock believes any publisher):
        # what staleness is judged against, and the GainSet's stamp.
        self._use_sim_time = bool(self.get_parameter("use_sim_time").value)
        logger = self.get_logger()
        self.sim_time = (
            GuardedSimTime(self, simulator_node, logger.info, logger.warning)
            if self._use_sim_time
            else None
        )
        # Separation first: with both ready, the hot loop (and the executor) serves them in
        # this order.
        self.separation_sub = self.create_subscription(
            SeparationEvent, SEPARATION_TOPIC, self._on_separation, separation_qos()
        )
        # Raw: the callback reads the CDR bytes through a view (STATE_CDR), no message built.
        self.state_sub = self.create_subscription(
            VehicleState, STATE_TOPIC, self._on_state, loop_reader_qos(), raw=True
        )
        #: What the per-step loop waits for (fairsep_common.ros.executors.HotLoop).
        self.hot_subscriptions = (self.separation_sub, self.state_sub)

        self.gain_set_msg = self._gain_set_message(u_limit)
        self.gain_set_pub.publish(self.gain_set_msg)
        self.states_answered = 0
        self.configuration = 0  # VehicleState.configuration of the state last answered
        #: (sec, nanosec) of the stamp of the state last answered (the diagnostics' stamp).
        self.last_stamp_parts = (0, 0)
        self._last_reason = ""
        self._limits_changed = False
        # Validation before a `ros2 param set` is accepted, the change applied after it: no
        # work is added to the per-state path (the law reads the supervisor's attributes).
        self.add_on_set_parameters_callback(self._validate_parameters)
        self.add_post_set_parameters_callback(self._apply_parameters)
        self.get_logger().info(
            f"flying gain set {self.design.id} (design {self.design_id}, {self.design_source};"
            " theorem"
            f" {self.design.theorem}, {self.design.status}; operating points"
            f" {self._points_source}); trigger phase {self.trigger_phase}"
        )

    def _operating_points(
        self, trim_schedule: str, trim_id: str, x_trim: list[float], u_trim: list[float]
    ) -> OperatingPoints:
        """The operating points to fly: the schedule file, or the fixed x_trim / u_trim_rad.

        Raises:
            ParameterError: both given, wrong sizes, or they do not hash to ``trim_id``.
            TrimScheduleError: the schedule file is unreadable, edited or for other modes.
        """
        names = self.design.mode_names
        if trim_schedule:
            if any(is_overridden(self, n) for n in ("x_trim", "u_trim_rad", "trim_id")):
                raise ParameterError(
                    "controller: parameter 'trim_schedule' and x_trim / u_trim_rad / trim_id"
                    " given together; fly either the schedule or fixed operating points"
                )
            schedule = load_trim_schedule(trim_schedule)
            self._points_source = f"trim schedule {trim_schedule} (id {schedule.id})"
            return schedule.with_mode_names(names, f"trim_schedule {trim_schedule}")
        _check_operating_points(x_trim, u_trim, self.design)
        try:
            points = OperatingPoints.fixed(
                x_trim, u_trim, len(names), self.design.physical_states, names
            )
        except TrimScheduleError as error:
            raise ParameterError(f"controller: {error}") from None
        if trim_id and points.id != trim_id:
            raise ParameterError(
                f"controller: parameter 'trim_id' is {trim_id} but x_trim / u_trim_rad hash to"
                f" {points.id}: the operating points were changed (or are for other modes)"
            )
        self._points_source = f"fixed x_trim / u_trim_rad (id {points.id})"
        return points

    # --- parameters changed in flight -----------------------------------------------------------
    def _tuning(self, parameters: list[Parameter[Any]]) -> tuple[float, WatchdogLimits]:
        """The (u_limit_rad, watchdog limits) the node would fly after ``parameters``.

        Raises:
            SupervisorError: a limit is not finite and positive, or the saturation cuts the trim.
        """
        new = {parameter.name: parameter.value for parameter in parameters}
        limits = self.supervisor.limits
        u_limit = float(new.get("u_limit_rad", self.gain_set_msg.u_limit))
        limits = WatchdogLimits(
            max_abs_omega_z_rad_s=float(
                new.get("max_abs_omega_z_rad_s", limits.max_abs_omega_z_rad_s)
            ),
            max_abs_alpha_rad=float(new.get("max_abs_alpha_rad", limits.max_abs_alpha_rad)),
            stale_limit_s=float(new.get("stale_limit_s", limits.stale_limit_s)),
        )
        self.supervisor.check_u_limit(u_limit if u_limit > 0.0 else None)
        return u_limit, limits

    def _validate_parameters(self, parameters: list[Parameter[Any]]) -> SetParametersResult:
        """Accept a ``ros2 param set`` only if the law can fly the new values (before setting).

        ``use_sim_time`` is fixed for the node's life: switched in flight, "now" would jump
        between sim and wall time and every state would be judged stale (or never).
        """
        for parameter in parameters:
            if parameter.name == "use_sim_time" and parameter.value != self._use_sim_time:
                return SetParametersResult(
                    successful=False,
                    reason="use_sim_time cannot be changed in flight; restart the controller",
                )
        try:
            self._tuning(parameters)
        except SupervisorError as error:
            return SetParametersResult(successful=False, reason=str(error))
        return SetParametersResult(successful=True)

    def _apply_parameters(self, parameters: list[Parameter[Any]]) -> None:
        """Fly the parameters just set; republish the GainSet / diagnostics; log the change."""
        names = {parameter.name for parameter in parameters}
        u_limit, limits = self._tuning(parameters)
        self.supervisor.retune(u_limit if u_limit > 0.0 else None, limits)
        self.status_period_steps = int(self.get_parameter("status_period_steps").value)
        self.diagnostic_period_steps = int(self.get_parameter("diagnostic_period_steps").value)
        changed = ", ".join(f"{p.name} = {p.value}" for p in parameters)
        self.get_logger().info(f"parameters changed in flight: {changed}")
        if "u_limit_rad" in names:
            self.gain_set_msg.u_limit = u_limit
            self.gain_set_msg.header.stamp = self._now_msg()
            self.gain_set_pub.publish(self.gain_set_msg)
        if names & set(WATCHDOG_PARAMETERS):
            self._limits_changed = True
            self._publish_diagnostics(self._last_reason)

    # --- callbacks ----------------------------------------------------------------------------
    def _refused(self, reason: str = "") -> None:
        """A message refused by a guard: log each kind once (source refusals are logged by
        ``guard_message``), and tell /diagnostics then."""
        if not reason or self.phases.first_report(reason):
            if reason:
                self.get_logger().warning(f"refused: {reason}")
            self._publish_diagnostics(self._last_reason)

    def _on_separation(self, event: SeparationEvent, info: MessageInfo) -> None:
        logger = self.get_logger()
        check = guard_message(
            self.separation_guard,
            info,
            logger.info,
            logger.warning,
            held=self.separation_held,
            message=event,
        )
        if not check.accepted:
            return self._refused() if check.first else None
        if reason := self.phases.event(int(event.phase)):
            return self._refused(reason)
        if self.supervisor.on_separation_phase(self.phases.phase):
            self.get_logger().info(
                f"separation phase {event.phase} at t = {stamp_seconds(event.header.stamp):.4f} s:"
                f" switching to mode {self.supervisor.mode}"
            )
        self._publish_status(event.header.stamp, saturated=False, lyapunov=math.nan)

    def _on_state(self, data: bytes, info: MessageInfo) -> None:
        logger = self.get_logger()
        check = guard_message(
            self.state_guard, info, logger.info, logger.warning, held=self.state_held, message=data
        )
        if not check.accepted:
            return self._refused() if check.first else None
        state = STATE_CDR.decode(data)  # a read-only VehicleState view
        if reason := self.phases.state(int(state.separation_phase), int(state.configuration)):
            return self._refused(reason)
        if self.supervisor.on_separation_phase(self.phases.phase):  # the phase the state carries
            logger.info(
                f"state {state.step} in separation phase {state.separation_phase}:"
                f" switching to mode {self.supervisor.mode}"
            )
        sec, nanosec, frame_id = _STATE_HEADER(state)
        stamp_s = parts_seconds(sec, nanosec)
        # Staleness is judged against sim time only: stamps are sim time, and without /clock
        # (use_sim_time false or no clock yet) there is nothing to compare them with. "Now" is
        # the simulator's own /clock (GuardedSimTime: other publishers of /clock are refused),
        # served by the hot loop's housekeeping (50 Hz wall): the sim time last received,
        # never ahead of the simulator.
        now_s = self.sim_time.now_s if self.sim_time is not None else None
        age_s = now_s - stamp_s if now_s else None
        x = np.array([state.omega_z, state.alpha], dtype=float)
        decision = self.supervisor.decide(
            x,
            int(state.step),
            stamp_s,
            age_s,
            mach=state.mach,
            dynamic_pressure_pa=state.dynamic_pressure,
            configuration=int(state.configuration),
        )

        # The command echoes the state's header and step (COMMAND_CDR.leaf_names order).
        command = COMMAND_CDR.encode(
            sec,
            nanosec,
            frame_id,
            state.step,
            decision.delta_e_rad,
            decision.delta_e_unsaturated_rad,
            decision.mode,
            decision.hold,
        )
        sent_ns = time.time_ns()
        self.command_pub.publish(command)
        self.record_batch.add(0, sec * 1_000_000_000 + nanosec, sent_ns, command)
        self.last_stamp_parts = (sec, nanosec)
        self.states_answered += 1
        # Mode vs plant configuration (docs/mismatch.md): a status whenever their agreement changes.
        was_mismatched = self.configuration not in (0, self.supervisor.mode)
        self.configuration = int(state.configuration)
        if (
            was_mismatched != (self.configuration != self.supervisor.mode)
            or decision.switched
            or decision.hold
            or decision.saturated
            or state.step % self.status_period_steps == 0
        ):
            self._publish_status(
                Time(sec=sec, nanosec=nanosec),
                decision.saturated,
                decision.lyapunov_value,
                decision.integrator_state,
            )

        if decision.hold and decision.reason != self._last_reason:
            self.get_logger().warning(f"step {state.step}: {decision.reason}; holding command")
        if decision.reason != self._last_reason or (
            self.states_answered % self.diagnostic_period_steps == 0
        ):
            self._publish_diagnostics(decision.reason)
        self._last_reason = decision.reason
        self.record_batch.maybe_flush(time.monotonic())

    def wait_for_delivery(self, timeout_s: float = 0.5) -> bool:
        """Let the readers (the recorder) acknowledge the last commands, statuses, diagnostics.

        Bounded and short: the simulator has usually exited already, and a vanished reader would
        hold the wait until its lease ends. True if everything was acknowledged.
        """
        self.record_batch.flush()
        deadline = time.monotonic() + timeout_s
        acked = True
        publishers = (
            self.command_pub,
            self.status_pub,
            self.diagnostics_pub,
            self.record_batch.publisher,
        )
        for publisher in publishers:
            remaining = max(deadline - time.monotonic(), 0.0)
            acked = (
                publisher.wait_for_all_acked(Duration(nanoseconds=int(remaining * 1e9))) and acked
            )
        return acked

    # --- outputs ------------------------------------------------------------------------------
    def _publish_status(
        self,
        stamp: Time,
        saturated: bool,
        lyapunov: float,
        integrator_state: tuple[float, ...] = (),
    ) -> None:
        supervisor = self.supervisor
        status = ControllerStatus()
        status.header.stamp = stamp
        status.active_mode = supervisor.mode
        status.gain_set_id = self.design.id
        status.lyapunov_value = lyapunov
        status.integrator_state = list(integrator_state)
        status.saturated = saturated
        status.mode_mismatch = self.configuration not in (0, supervisor.mode)
        status.late_steps = supervisor.late_steps
        status.missed_steps = supervisor.missed_steps
        status.rejected_states = supervisor.rejected_states
        status.switch_count = supervisor.switch_count
        status.last_switch_time = time_msg(supervisor.last_switch_time_s)
        status.separation_phase = supervisor.separation_phase
        status.states_answered = self.states_answered
        status.refused_foreign = self._refused_foreign()
        status.refused_out_of_order = (
            self.state_guard.out_of_order + self.separation_guard.out_of_order
        )
        status.refused_phase = self.phases.refused
        if not self.record_batch.active:
            self.status_pub.publish(status)
            return
        # Serialised once: the same bytes go on the topic and into the recorder's batch.
        data = serialize_message(status)
        sent_ns = time.time_ns()
        self.status_pub.publish(data)
        sec, nanosec = self.last_stamp_parts
        self.record_batch.add(1, sec * 1_000_000_000 + nanosec, sent_ns, data)

    def _publish_diagnostics(self, reason: str) -> None:
        supervisor = self.supervisor
        status = DiagnosticStatus()
        status.name = DIAGNOSTIC_NAME
        status.hardware_id = "fairsep"
        refused = self._refused_foreign()
        refused += self.state_guard.out_of_order + self.separation_guard.out_of_order
        refused += self.phases.refused
        status.level = DiagnosticStatus.ERROR if reason else DiagnosticStatus.OK
        status.message = f"holding: {reason}" if reason else "ok"
        if refused and not reason:
            status.level = DiagnosticStatus.WARN
            status.message = f"ok; refused {refused} foreign, out-of-order or disagreeing messages"
        status.values = [
            KeyValue(key="mode", value=str(supervisor.mode)),
            KeyValue(key="gain_set_id", value=self.design.id),
            KeyValue(key="rejected_states", value=str(supervisor.rejected_states)),
            KeyValue(key="missed_steps", value=str(supervisor.missed_steps)),
            KeyValue(key="late_steps", value=str(supervisor.late_steps)),
            KeyValue(key="refused_foreign", value=str(self._refused_foreign())),
            KeyValue(
                key="refused_out_of_order",
                value=str(self.state_guard.out_of_order + self.separation_guard.out_of_order),
            ),
            KeyValue(key="refused_phase", value=str(self.phases.refused)),
        ]
        if self._limits_changed:
            limits = supervisor.limits
            status.values += [
                KeyValue(key=name, value=repr(float(getattr(limits, name))))
                for name in WATCHDOG_PARAMETERS
            ]
        array = DiagnosticArray()
        array.header.stamp = Time(sec=self.last_stamp_parts[0], nanosec=self.last_stamp_parts[1])
        array.status = [status]
        self.diagnostics_pub.publish(array)

    def _refused_foreign(self) -> int:
        """Messages refused from a publisher other than the simulator's: states, separation
        events and /clock."""
        refused = self.state_guard.foreign + self.separation_guard.foreign
        return refused + (self.sim_time.guard.foreign if self.sim_time is not None else 0)

    def _now_msg(self) -> Time:
        """Now as a stamp: the simulator's sim time (use_sim_time; 0 before its first /clock),
        else the system clock."""
        if self.sim_time is not None:
            return time_msg(self.sim_time.now_s or 0.0)
        return self.get_clock().now().to_msg()

    def _gain_set_message(self, u_limit: float) -> GainSet:
        msg = GainSet()
        msg.header.stamp = self._now_msg()
        for name, value in gain_set_message_fields(self.design).items():
            setattr(msg, name, value)
        assert self.design.operating_points is not None
        for name, value in self.design.operating_points.message_fields().items():
            setattr(msg, name, value)
        msg.u_limit = float(u_limit)
        msg.design_id = self.design_id
        return msg


def main(args: list[str] | None = None) -> None:
    """Run the controller until SIGINT/SIGTERM (exit 0); exit 2 on refused gains or parameters.

    rclpy's own signal handlers are not installed: they would invalidate the context at once,
    and the last commands could not be acknowledged by the recorder before the process exits.
    """
    try:
        init_or_refuse(args, signal_handler_options=SignalHandlerOptions.NO)
    except ParameterError as error:
        print(f"controller: {error}", file=sys.stderr)
        sys.exit(EXIT_INVALID_INPUT)
    stop_requested: list[int] = []
    for signum in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signum, lambda received, _frame: stop_requested.append(received))
    node: ControllerNode | None = None
    code = EXIT_OK
    try:
        node = ControllerNode(params_files=params_files_in(sys.argv if args is None else args))
        executor = make_executor()
        executor.add_node(node)
        # Per step: one wake-up, on the state (separation events in the same wait set); the
        # rest of the node (parameter services, /clock, events) at the housekeeping rate.
        loop = HotLoop(node, executor)
        if node.cpu_affinity:
            node.get_logger().info(pin_threads(node.cpu_affinity))
        if node.realtime_priority:
            node.get_logger().info(request_realtime_priority(node.realtime_priority))
        while not stop_requested and rclpy.ok():
            loop.wait(node.hot_subscriptions, loop.seconds_to_housekeeping())
            loop.housekeeping()
        node.wait_for_delivery()
    except (KeyboardInterrupt, ExternalShutdownException):
        code = EXIT_OK  # serving until stopped is the controller's work: stopped = done
    except (FairsepError, ValueError) as error:  # DesignSourceError, ParameterError, ...
        message = str(error)
        prefix = "" if message.startswith("controller:") else "controller: "
        print(f"{prefix}{message}", file=sys.stderr)
        code = EXIT_INVALID_INPUT
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    sys.exit(code)


__all__ = ["ControllerNode", "main"]

if __name__ == "__main__":
    main()
