"""The switching controller node: u = sat(u0 + K_j (x - x0)), j switched on /fairsep/separation.

Gains come from, in order: ``gain_set.*`` parameters (a gains file written by ``synthesize``,
passed with ``--ros-args --params-file gains.yaml``), the file named by the ``gains_file``
parameter, or a synthesis at start-up of the ``design`` parameter (default: the project's default
design). Whatever the source, the certificate is re-verified independently before the node
starts; uncertified gains are refused (non-zero exit, the failed check named).

Per VehicleState the node publishes an ElevatorCommand (same stamp, same step); a
ControllerStatus every ``status_period_steps`` states and at every switch, hold or saturated
command, and on every separation event (the simulator's lockstep handshake waits for that one).
The GainSet it flies is latched on /fairsep/gain_set. The watchdog turns a non-finite,
out-of-range or stale state into a hold command plus a diagnostic.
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
from rclpy.duration import Duration
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from fairsep_common.design import gain_set_message_fields
from fairsep_common.feedback import SwitchingStateFeedback
from fairsep_common.gains_file import PARAMETER_PREFIX
from fairsep_common.phases import DEFAULT_TRIGGER_PHASE
from fairsep_common.ros.executors import make_executor
from fairsep_common.ros.stamps import stamp_seconds, time_msg
from fairsep_common.ros.topics import (
    CONTROLLER_STATUS_TOPIC,
    DIAGNOSTICS_TOPIC,
    ELEVATOR_COMMAND_TOPIC,
    GAIN_SET_TOPIC,
    SEPARATION_TOPIC,
    STATE_TOPIC,
    latched_qos,
    separation_qos,
    stream_publisher_qos,
    stream_qos,
)
from fairsep_common.supervisor import DEFAULT_U_LIMIT_RAD, SwitchingSupervisor, WatchdogLimits
from fairsep_control.core.design_source import DesignSourceError, resolve_design
from fairsep_msgs.msg import (
    ControllerStatus,
    ElevatorCommand,
    GainSet,
    SeparationEvent,
    VehicleState,
)

DIAGNOSTIC_NAME = "fairsep/controller"


class ControllerNode(Node):
    """See the module docstring."""

    def __init__(self, **node_options: Any) -> None:
        super().__init__(
            "controller",
            automatically_declare_parameters_from_overrides=True,
            **node_options,
        )
        gains_file = str(self._param("gains_file", ""))
        design_name = str(self._param("design", "default"))
        self.trigger_phase = int(self._param("trigger_phase", DEFAULT_TRIGGER_PHASE))
        u_limit = float(self._param("u_limit_rad", DEFAULT_U_LIMIT_RAD))
        x_trim = [float(v) for v in self._param("x_trim", [0.0, 0.0])]
        u_trim = [float(v) for v in self._param("u_trim_rad", [0.0])]
        limits = WatchdogLimits(
            max_abs_omega_z_rad_s=float(self._param("max_abs_omega_z_rad_s", 3.0)),
            max_abs_alpha_rad=float(self._param("max_abs_alpha_rad", 0.6)),
            stale_limit_s=float(self._param("stale_limit_s", 0.05)),
        )
        self.diagnostic_period_steps = int(self._param("diagnostic_period_steps", 1000))
        self.status_period_steps = int(self._param("status_period_steps", 10))
        if self.status_period_steps < 1 or self.diagnostic_period_steps < 1:
            raise ValueError("status_period_steps and diagnostic_period_steps must be >= 1")

        overrides = {
            name: parameter.value
            for name, parameter in self._parameters.items()
            if name.startswith(PARAMETER_PREFIX)
        }
        self.design, self.design_source = resolve_design(overrides, gains_file, design_name)
        self.law = SwitchingStateFeedback(self.design, None)  # saturation: the supervisor's
        n_states = len(self.design.state_order)
        if len(x_trim) % n_states:
            raise ValueError(
                f"parameter 'x_trim' must hold {n_states} values per mode, got {len(x_trim)}"
            )
        self.supervisor = SwitchingSupervisor(
            law=self.law,
            x_trim=np.asarray(x_trim, dtype=float).reshape(-1, n_states),
            u_trim_rad=np.asarray(u_trim, dtype=float),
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
        # Separation first: with both ready, the executor serves subscriptions in creation order.
        self.create_subscription(
            SeparationEvent, SEPARATION_TOPIC, self._on_separation, separation_qos()
        )
        self.create_subscription(VehicleState, STATE_TOPIC, self._on_state, stream_qos())

        self.gain_set_msg = self._gain_set_message(x_trim, u_trim, u_limit)
        self.gain_set_pub.publish(self.gain_set_msg)
        self.states_answered = 0
        self.configuration = 0  # VehicleState.configuration of the state last answered
        self.last_stamp = Time()
        self._last_reason = ""
        self.get_logger().info(
            f"flying gain set {self.design.id} ({self.design_source}; theorem"
            f" {self.design.theorem}, {self.design.status}); trigger phase {self.trigger_phase}"
        )

    def _param(self, name: str, default: Any) -> Any:
        if self.has_parameter(name):
            return self.get_parameter(name).value
        return self.declare_parameter(name, default).value

    # --- callbacks ----------------------------------------------------------------------------
    def _on_separation(self, event: SeparationEvent) -> None:
        if self.supervisor.on_separation_phase(int(event.phase)):
            self.get_logger().info(
                f"separation phase {event.phase} at t = {stamp_seconds(event.header.stamp):.4f} s:"
                f" switching to mode {self.supervisor.mode}"
            )
        self._publish_status(event.header.stamp, saturated=False, lyapunov=math.nan)

    def _on_state(self, state: VehicleState) -> None:
        stamp_s = stamp_seconds(state.header.stamp)
        # Staleness is judged against sim time only: stamps are sim time, and without /clock
        # (use_sim_time false or no clock yet) there is nothing to compare them with.
        clock = self.get_clock()
        age_s = None
        if getattr(clock, "ros_time_is_active", False):
            now_s = clock.now().nanoseconds * 1e-9
            age_s = now_s - stamp_s if now_s > 0.0 else None
        x = np.array([state.omega_z, state.alpha], dtype=float)
        decision = self.supervisor.decide(x, int(state.step), stamp_s, age_s)

        command = ElevatorCommand()
        command.header = state.header
        command.step = state.step
        command.delta_e = decision.delta_e_rad
        command.delta_e_unsaturated = decision.delta_e_unsaturated_rad
        command.mode = decision.mode
        command.hold = decision.hold
        self.command_pub.publish(command)
        self.last_stamp = state.header.stamp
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
            self._publish_status(state.header.stamp, decision.saturated, decision.lyapunov_value)

        if decision.hold and decision.reason != self._last_reason:
            self.get_logger().warning(f"step {state.step}: {decision.reason}; holding command")
        if decision.reason != self._last_reason or (
            self.states_answered % self.diagnostic_period_steps == 0
        ):
            self._publish_diagnostics(decision.reason)
        self._last_reason = decision.reason

    # --- outputs ------------------------------------------------------------------------------
    def _publish_status(self, stamp: Time, saturated: bool, lyapunov: float) -> None:
        supervisor = self.supervisor
        status = ControllerStatus()
        status.header.stamp = stamp
        status.active_mode = supervisor.mode
        status.gain_set_id = self.design.id
        status.lyapunov_value = lyapunov
        status.saturated = saturated
        status.mode_mismatch = self.configuration not in (0, supervisor.mode)
        status.late_steps = supervisor.late_steps
        status.missed_steps = supervisor.missed_steps
        status.rejected_states = supervisor.rejected_states
        status.switch_count = supervisor.switch_count
        status.last_switch_time = time_msg(supervisor.last_switch_time_s)
        status.separation_phase = supervisor.separation_phase
        self.status_pub.publish(status)

    def _publish_diagnostics(self, reason: str) -> None:
        supervisor = self.supervisor
        status = DiagnosticStatus()
        status.name = DIAGNOSTIC_NAME
        status.hardware_id = "fairsep"
        status.level = DiagnosticStatus.ERROR if reason else DiagnosticStatus.OK
        status.message = f"holding: {reason}" if reason else "ok"
        status.values = [
            KeyValue(key="mode", value=str(supervisor.mode)),
            KeyValue(key="gain_set_id", value=self.design.id),
            KeyValue(key="rejected_states", value=str(supervisor.rejected_states)),
            KeyValue(key="missed_steps", value=str(supervisor.missed_steps)),
            KeyValue(key="late_steps", value=str(supervisor.late_steps)),
        ]
        array = DiagnosticArray()
        array.header.stamp = self.last_stamp
        array.status = [status]
        self.diagnostics_pub.publish(array)

    def _gain_set_message(
        self, x_trim: list[float], u_trim: list[float], u_limit: float
    ) -> GainSet:
        msg = GainSet()
        msg.header.stamp = self.get_clock().now().to_msg()
        for name, value in gain_set_message_fields(self.design).items():
            setattr(msg, name, value)
        msg.x_trim = [float(v) for v in x_trim]
        msg.u_trim = [float(v) for v in u_trim]
        msg.u_limit = float(u_limit)
        return msg


def main(args: list[str] | None = None) -> None:
    """Run the controller until SIGINT/SIGTERM; exit 2 on refused gains or bad parameters.

    rclpy's own signal handlers are not installed: they would invalidate the context at once,
    and the last commands could not be acknowledged by the recorder before the process exits.
    """
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    stop_requested: list[int] = []
    for signum in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signum, lambda received, _frame: stop_requested.append(received))
    node: ControllerNode | None = None
    code = 0
    try:
        node = ControllerNode()
        executor = make_executor()
        executor.add_node(node)
        while not stop_requested and rclpy.ok():
            executor.spin_once(timeout_sec=0.1)
        # Let the recorder acknowledge the last commands. Bounded and short: the simulator has
        # usually exited already, and a vanished reader would hold the wait until its lease ends.
        deadline = time.monotonic() + 0.5
        for publisher in (node.command_pub, node.status_pub, node.diagnostics_pub):
            remaining = max(deadline - time.monotonic(), 0.0)
            publisher.wait_for_all_acked(Duration(nanoseconds=int(remaining * 1e9)))
    except (KeyboardInterrupt, ExternalShutdownException):
        code = 0
    except (DesignSourceError, ValueError) as error:
        print(f"controller: {error}", file=sys.stderr)
        code = 2
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    sys.exit(code)


__all__ = ["ControllerNode", "main"]

if __name__ == "__main__":
    main()
