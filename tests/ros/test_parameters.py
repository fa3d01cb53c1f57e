"""Parameters as `ros2 param` users see them, over real DDS with rclpy's own parameter client.

A set that reports success must take effect (or be refused with a
reason), descriptors carry text and range, a typo is refused at start-up naming the nearest
name, a renamed controller still flies its gains file, and every visible node answers
``list_parameters`` at once.
"""

from __future__ import annotations

import subprocess
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import yaml
from rcl_interfaces.msg import ParameterType
from rclpy.parameter import Parameter
from rclpy.parameter_client import AsyncParameterClient
from rclpy.task import Future

from fairsep_bringup.recorder_node import RecorderNode
from fairsep_common.ros.parameters import ParameterError
from fairsep_common.ros.topics import (
    ELEVATOR_COMMAND_TOPIC,
    GAIN_SET_TOPIC,
    SEPARATION_PHASE_TOPIC,
    SEPARATION_TOPIC,
    STATE_TOPIC,
    latched_qos,
    stream_qos,
)
from fairsep_control.controller_node import ControllerNode
from fairsep_msgs.msg import ElevatorCommand, GainSet, SeparationEvent, VehicleState
from fairsep_sim.simulator_node import Phase, SimulatorNode
from ros_harness import INSTALL_DIR, RosTestEnv

CONTROLLER = INSTALL_DIR / "fairsep_control" / "lib" / "fairsep_control" / "controller"
SIMULATOR = INSTALL_DIR / "fairsep_sim" / "lib" / "fairsep_sim" / "simulator"
LINEAR = "paper-3.2-linear-uncertain"
#: A simulator that waits for peers that never come (so it does not fly during the test).
WAITING_SIMULATOR = [
    Parameter("scenario", value=LINEAR),
    Parameter("min_state_subscribers", value=99),
]


@pytest.fixture
def controller(ros: RosTestEnv, gains_file: Path) -> ControllerNode:
    """A controller in this test's context, flying the gains file."""
    return ros.adopt(
        ControllerNode(
            context=ros.context,
            parameter_overrides=[
                Parameter("gains_file", value=str(gains_file)),
                # a probe stands in for the simulator: trust the first publisher heard
                Parameter("simulator_node", value=""),
            ],
        )
    )


def wait(ros: RosTestEnv, future: Future[Any], timeout_s: float = 5.0) -> Any:
    """Spin until ``future`` is done; its result."""
    ros.spin_until(future.done, timeout_s, "a parameter service answer")
    return future.result()


def client(ros: RosTestEnv, node_name: str) -> AsyncParameterClient:
    """rclpy's parameter client for ``node_name``, its services discovered."""
    parameter_client = AsyncParameterClient(
        ros.node(f"param_client_{time.monotonic_ns()}"), node_name
    )
    ros.spin_until(parameter_client.services_are_ready, 10.0, f"{node_name} parameter services")
    return parameter_client


def set_one(ros: RosTestEnv, parameters: AsyncParameterClient, name: str, value: Any) -> Any:
    """``ros2 param set``: the SetParametersResult of one parameter."""
    response = wait(ros, parameters.set_parameters([Parameter(name, value=value)]))
    (result,) = response.results
    return result


def command_for(ros: RosTestEnv, alpha_rad: float, step: int) -> ElevatorCommand:
    """Publish one state (with a large alpha error) and return the controller's answer.

    One probe node per test sends every state: the controller trusts the first publisher it
    hears (``simulator_node`` ''), and a second live one would be refused as foreign.
    """
    probe = getattr(ros, "_parameters_probe", None)
    if probe is None:
        node = ros.node("probe")
        received: list[ElevatorCommand] = []
        node.create_subscription(
            ElevatorCommand, ELEVATOR_COMMAND_TOPIC, received.append, stream_qos()
        )
        publisher = node.create_publisher(VehicleState, STATE_TOPIC, stream_qos())
        ros.wait_for_publisher_match(publisher)
        ros.spin_until(lambda: node.count_publishers(ELEVATOR_COMMAND_TOPIC) >= 1)
        probe = (received, publisher)
        setattr(ros, "_parameters_probe", probe)  # noqa: B010
    received, publisher = probe
    before = len(received)
    state = VehicleState()
    state.step = step
    state.alpha = alpha_rad
    publisher.publish(state)
    ros.spin_until(lambda: len(received) > before, what="a command")
    return received[-1]


def test_u_limit_set_in_flight_clips_commands_and_republishes_gain_set(
    ros: RosTestEnv, controller: ControllerNode
) -> None:
    gain_sets: list[GainSet] = []
    listener = ros.node("gain_set_listener")
    listener.create_subscription(GainSet, GAIN_SET_TOPIC, gain_sets.append, latched_qos())
    ros.spin_until(lambda: bool(gain_sets), what="the latched GainSet")
    before = command_for(ros, 0.5, 1)
    assert abs(before.delta_e) > 1e-3  # a real correction, far from the new limit

    parameters = client(ros, "controller")
    result = set_one(ros, parameters, "u_limit_rad", 1.0e-12)
    assert result.successful, result.reason
    ros.spin_until(lambda: gain_sets[-1].u_limit == 1.0e-12, what="the republished GainSet")
    after = command_for(ros, 0.5, 2)
    assert abs(after.delta_e) <= 1.0e-12
    assert after.delta_e_unsaturated == pytest.approx(before.delta_e_unsaturated)
    assert controller.supervisor.u_limit_rad == 1.0e-12


@pytest.mark.parametrize(
    ("name", "value", "reason"),
    [
        ("u_limit_rad", -0.1, "range"),  # outside the descriptor's range
        ("max_abs_alpha_rad", 0.0, "max_abs_alpha_rad must be finite and > 0"),
        ("stale_limit_s", -1.0, "stale_limit_s must be finite and > 0"),
        ("trigger_phase", 3, "read-only"),
        ("gains_file", "/tmp/other.yaml", "read-only"),
        ("x_trim", [0.0, 0.1], "read-only"),
    ],
)
def test_refused_sets_keep_the_flown_law_and_say_why(
    ros: RosTestEnv, controller: ControllerNode, name: str, value: Any, reason: str
) -> None:
    before = controller.get_parameter(name).value
    limits = controller.supervisor.limits
    result = set_one(ros, client(ros, "controller"), name, value)
    assert not result.successful
    assert reason in result.reason
    assert controller.get_parameter(name).value == before
    assert controller.supervisor.limits == limits
    assert controller.supervisor.trigger_phase == controller.trigger_phase


def test_watchdog_limit_set_in_flight_is_applied(
    ros: RosTestEnv, controller: ControllerNode
) -> None:
    result = set_one(ros, client(ros, "controller"), "max_abs_alpha_rad", 0.1)
    assert result.successful, result.reason
    assert controller.supervisor.limits.max_abs_alpha_rad == 0.1
    command = command_for(ros, 0.2, 1)  # |alpha| 0.2 > 0.1 now: held
    assert command.hold


def test_descriptors_carry_text_range_and_read_only(
    ros: RosTestEnv, controller: ControllerNode
) -> None:
    parameters = client(ros, "controller")
    names = ["u_limit_rad", "trigger_phase", "max_abs_omega_z_rad_s", "gains_file"]
    response = wait(ros, parameters.describe_parameters(names))
    described = {d.name: d for d in response.descriptors}
    u_limit = described["u_limit_rad"]
    assert u_limit.type == ParameterType.PARAMETER_DOUBLE
    assert "[rad]" in u_limit.description and "saturation" in u_limit.description
    assert not u_limit.read_only
    (span,) = u_limit.floating_point_range
    assert (span.from_value, span.to_value) == pytest.approx((0.0, 1.5707963267948966))
    trigger = described["trigger_phase"]
    assert trigger.read_only and "read-only" in trigger.additional_constraints
    (phases,) = trigger.integer_range
    assert (phases.from_value, phases.to_value) == (1, 5)
    assert "[rad/s]" in described["max_abs_omega_z_rad_s"].description
    assert described["gains_file"].read_only


def test_simulator_parameters_are_read_only(ros: RosTestEnv) -> None:
    simulator = ros.adopt(SimulatorNode(context=ros.context, parameter_overrides=WAITING_SIMULATOR))
    result = set_one(ros, client(ros, "simulator"), "duration_s", 1.0)
    assert not result.successful and "read-only" in result.reason
    assert simulator.get_parameter("duration_s").value == 40.0
    response = wait(ros, client(ros, "simulator").describe_parameters(["duration_s"]))
    assert "[s]" in response.descriptors[0].description


@pytest.mark.parametrize(
    ("factory", "typo", "nearest"),
    [
        ("controller", "u_limt_rad", "u_limit_rad"),
        ("simulator", "duraton_s", "duration_s"),
        ("recorder", "output_dri", "output_dir"),
    ],
)
def test_unknown_parameter_is_refused_naming_the_nearest(
    ros: RosTestEnv, tmp_path: Path, factory: str, typo: str, nearest: str
) -> None:
    overrides = [Parameter(typo, value=0.1)]
    with pytest.raises(ParameterError, match=rf"'{typo}' \(did you mean '{nearest}'\?\)"):
        if factory == "controller":
            ControllerNode(context=ros.context, parameter_overrides=overrides)
        elif factory == "simulator":
            SimulatorNode(context=ros.context, parameter_overrides=overrides)
        else:
            RecorderNode(
                context=ros.context,
                parameter_overrides=[
                    *overrides,
                    Parameter("output_dir", value=str(tmp_path / "b")),
                ],
            )


def test_an_empty_list_on_the_command_line_is_an_empty_list(
    ros: RosTestEnv, tmp_path: Path
) -> None:
    """``-p extra_topics:=[]``: the ROS parser cannot type an empty list (NOT_SET); the recorder
    records no extra topic instead of failing with a traceback."""
    recorder = ros.adopt(
        RecorderNode(
            context=ros.context,
            cli_args=["--ros-args", "-p", "extra_topics:=[]"],
            parameter_overrides=[Parameter("output_dir", value=str(tmp_path / "b"))],
        )
    )
    assert recorder._extra_topics == frozenset()
    recorder.finish()


def test_controller_executable_refuses_a_typo_with_exit_2() -> None:
    result = subprocess.run(
        [str(CONTROLLER), "--ros-args", "-p", "u_limt_rad:=0.1"],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert result.returncode == 2, result.stdout + result.stderr
    lines = [line for line in result.stderr.splitlines() if "unknown parameter" in line]
    assert len(lines) == 1 and "did you mean 'u_limit_rad'?" in lines[0], result.stderr


def test_unknown_gain_set_entry_is_refused(ros: RosTestEnv, gains_file: Path) -> None:
    with pytest.raises(ParameterError, match=r"'gain_set.decay_rat' \(did you mean"):
        ControllerNode(
            context=ros.context,
            cli_args=[
                "--ros-args",
                "--params-file",
                str(gains_file),
                "-p",
                "gain_set.decay_rat:=1.0",
            ],
        )


def test_renamed_controller_flies_its_gains_file(ros: RosTestEnv, gains_file: Path) -> None:
    renamed = ros.adopt(
        ControllerNode(
            context=ros.context,
            cli_args=["--ros-args", "--params-file", str(gains_file), "-r", "__node:=ctrl2"],
        )
    )
    assert renamed.get_name() == "ctrl2"
    assert renamed.design_source == "gain_set parameters"
    assert renamed.get_parameter("gain_set.status").value == "certified"


@pytest.fixture
def recorder(ros: RosTestEnv, tmp_path: Path) -> Iterator[RecorderNode]:
    """A recorder in this test's context (its bag finished in teardown)."""
    node = RecorderNode(
        context=ros.context,
        parameter_overrides=[Parameter("output_dir", value=str(tmp_path / "bag"))],
    )
    ros.adopt(node)
    yield node
    node.finish()


def test_every_visible_node_answers_list_parameters_within_1_s(
    ros: RosTestEnv, controller: ControllerNode, recorder: RecorderNode
) -> None:
    ros.adopt(SimulatorNode(context=ros.context, parameter_overrides=WAITING_SIMULATOR))
    probe = ros.node("_list_probe")
    expected = {"controller", "simulator", "recorder"}

    def visible() -> set[str]:
        return {
            name
            for name, _namespace in probe.get_node_names_and_namespaces()
            if not name.startswith("_")
        }

    ros.spin_until(lambda: expected <= visible(), what="the three nodes")
    hidden = {name for name, _ in probe.get_node_names_and_namespaces()} - visible()
    assert {"_recorder_subscriptions", "_recorder_events"} <= hidden
    for name in sorted(visible()):
        parameters = AsyncParameterClient(probe, name)
        started = time.monotonic()
        ros.spin_until(parameters.services_are_ready, 1.0, f"{name} parameter services")
        response = wait(
            ros, parameters.list_parameters(), timeout_s=1.0 - (time.monotonic() - started)
        )
        assert response.result.names, name
        assert time.monotonic() - started < 1.0, name


def test_current_separation_phase_is_readable_at_once(
    ros: RosTestEnv, controller: ControllerNode
) -> None:
    """An echo-like late subscriber (latched, depth 10) sees the current phase first and alone."""
    simulator = ros.adopt(
        SimulatorNode(
            context=ros.context,
            parameter_overrides=[
                Parameter("scenario", value=LINEAR),
                Parameter("duration_s", value=0.6),
                Parameter("separation_time_s", value=0.2),
            ],
        )
    )
    ros.spin_until(lambda: simulator.phase is Phase.DONE, 60.0, "the flight")
    late = ros.node("late_echo")
    current: list[SeparationEvent] = []
    history: list[SeparationEvent] = []
    late.create_subscription(
        SeparationEvent, SEPARATION_PHASE_TOPIC, current.append, latched_qos(10)
    )
    late.create_subscription(SeparationEvent, SEPARATION_TOPIC, history.append, latched_qos(10))
    ros.spin_until(lambda: bool(current) and len(history) == 6, what="the latched phases")
    ros.spin_for(0.2)
    assert [event.phase for event in current] == [SeparationEvent.LATERAL_PUSH_DONE]
    assert history[0].phase == SeparationEvent.ARMED  # why the history topic is not enough


def test_use_sim_time_cannot_be_switched_in_flight(ros: RosTestEnv, gains_file: Path) -> None:
    controller = ros.adopt(
        ControllerNode(
            context=ros.context,
            parameter_overrides=[
                Parameter("gains_file", value=str(gains_file)),
                Parameter("use_sim_time", value=True),
            ],
        )
    )
    result = set_one(ros, client(ros, "controller"), "use_sim_time", False)
    assert not result.successful
    assert "use_sim_time" in result.reason
    assert controller.get_parameter("use_sim_time").value is True
    assert getattr(controller.get_clock(), "ros_time_is_active", False)  # still sim time


def test_the_gain_set_carries_the_gains_files_design_id_beside_the_flown_id(
    ros: RosTestEnv, controller: ControllerNode, gains_file: Path
) -> None:
    file_id = yaml.safe_load(gains_file.read_text())["/**"]["ros__parameters"]["gain_set"]["id"]
    gain_sets: list[GainSet] = []
    listener = ros.node("gain_set_listener")
    listener.create_subscription(GainSet, GAIN_SET_TOPIC, gain_sets.append, latched_qos())
    ros.spin_until(lambda: bool(gain_sets), what="the latched GainSet")
    assert gain_sets[-1].design_id == file_id == controller.design_id
    assert gain_sets[-1].id == controller.design.id != file_id  # the flown id covers the trims
