"""Trim schedule and fixed trims bound by the gain set id.

Over real DDS: a controller flying the shipped schedule publishes a GainSet that carries the
schedule and whose id covers it, and answers a state about the scheduled operating point of the
state's (Mach, q); an edited schedule file, or fixed trims that do not hash to their ``trim_id``,
are refused at start-up with one line naming the file / parameter and the field (exit 2).
"""

from __future__ import annotations

import subprocess
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from rclpy.parameter import Parameter

from fairsep_common.design import flown_about
from fairsep_common.gains_file import load_gains_yaml
from fairsep_common.ros.parameters import ParameterError
from fairsep_common.ros.topics import (
    ELEVATOR_COMMAND_TOPIC,
    GAIN_SET_TOPIC,
    STATE_TOPIC,
    latched_qos,
    stream_qos,
)
from fairsep_common.trim_schedule import OperatingPoints, TrimScheduleError, load_trim_schedule
from fairsep_control.controller_node import ControllerNode
from fairsep_msgs.msg import ElevatorCommand, GainSet, VehicleState
from ros_harness import INSTALL_DIR, RosTestEnv

CONTROLLER = INSTALL_DIR / "fairsep_control" / "lib" / "fairsep_control" / "controller"
SHIPPED = (
    Path(__file__).resolve().parents[2]
    / "ros2_ws/src/fairsep_common/fairsep_common/data/trim_schedules/default.yaml"
)


def _controller(ros: RosTestEnv, gains_file: Path, *extra: Parameter[Any]) -> ControllerNode:
    return ros.adopt(
        ControllerNode(
            context=ros.context,
            parameter_overrides=[
                Parameter("gains_file", value=str(gains_file)),
                Parameter("simulator_node", value=""),
                *extra,
            ],
        )
    )


def test_the_schedule_is_flown_published_and_covered_by_the_id(
    ros: RosTestEnv, gains_file: Path
) -> None:
    controller = _controller(ros, gains_file, Parameter("trim_schedule", value="default"))
    design = load_gains_yaml(str(gains_file))
    schedule = load_trim_schedule("default")
    expected_id = flown_about(design, schedule, "test").id
    assert controller.design.id == expected_id != design.id

    node = ros.node("probe")
    gain_sets: list[GainSet] = []
    node.create_subscription(GainSet, GAIN_SET_TOPIC, gain_sets.append, latched_qos())
    commands: list[ElevatorCommand] = []
    node.create_subscription(ElevatorCommand, ELEVATOR_COMMAND_TOPIC, commands.append, stream_qos())
    publisher = node.create_publisher(VehicleState, STATE_TOPIC, stream_qos())
    ros.spin_until(lambda: bool(gain_sets), what="the latched GainSet")
    published = gain_sets[-1]
    assert published.id == expected_id
    np.testing.assert_array_equal(published.trim_mach, schedule.mach_grid)
    np.testing.assert_array_equal(
        published.trim_dynamic_pressure, schedule.dynamic_pressure_grid_pa
    )
    rebuilt = OperatingPoints.from_message_fields(
        list(published.x_trim),
        list(published.u_trim),
        list(published.trim_mach),
        list(published.trim_dynamic_pressure),
        n_modes=2,
    ).with_mode_names(design.mode_names, "GainSet")
    assert rebuilt.law_mapping() == schedule.law_mapping()

    ros.wait_for_publisher_match(publisher)
    state = VehicleState()
    state.step = 1
    state.alpha = 0.06
    state.mach = 5.37
    state.dynamic_pressure = 95_600.0
    publisher.publish(state)
    ros.spin_until(lambda: bool(commands), what="a command")
    x0, u0 = schedule.at(1, state.mach, state.dynamic_pressure)
    K = design.gain(1)
    expected = u0 + float(K[0, 0] * (0.0 - x0[0]) + K[0, 1] * (0.06 - x0[1]))
    assert commands[-1].delta_e_unsaturated == pytest.approx(expected, abs=1e-15)
    fixed_u0 = float(schedule.u0_rad[0, 5, 8])  # the node at Mach 5.6, q0: not what is flown
    assert abs(u0 - fixed_u0) > 1e-4


def _tampered(tmp_path: Path, edit: str) -> Path:
    data = yaml.safe_load(SHIPPED.read_text(encoding="utf-8"))
    body = data["trim_schedule"]
    if edit == "value":
        body["modes"][1]["delta_e_rad"][3][4] += 1e-5
    elif edit == "grid":
        body["dynamic_pressure_pa"][0] -= 1.0
    else:
        body["modes"] = body["modes"][::-1]
    path = tmp_path / f"tampered-{edit}.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    return path


@pytest.mark.parametrize("edit", ["value", "grid", "swapped"])
def test_a_tampered_schedule_is_refused(
    ros: RosTestEnv, gains_file: Path, tmp_path: Path, edit: str
) -> None:
    path = _tampered(tmp_path, edit)
    with pytest.raises(TrimScheduleError, match="field id") as raised:
        _controller(ros, gains_file, Parameter("trim_schedule", value=str(path)))
    assert str(path) in str(raised.value)


def test_the_executable_refuses_a_tampered_schedule_with_exit_2(
    gains_file: Path, tmp_path: Path
) -> None:
    path = _tampered(tmp_path, "value")
    result = subprocess.run(
        [
            str(CONTROLLER),
            "--ros-args",
            "-p",
            f"gains_file:={gains_file}",
            "-p",
            f"trim_schedule:={path}",
        ],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert result.returncode == 2, result.stdout + result.stderr
    lines = [line for line in result.stderr.splitlines() if str(path) in line]
    assert len(lines) == 1 and "field id" in lines[0], result.stderr


def test_fixed_trims_are_bound_by_their_id(ros: RosTestEnv, gains_file: Path) -> None:
    design = load_gains_yaml(str(gains_file))
    x_trim, u_trim = [0.0, 0.0618, 0.0, 0.0295], [-0.0578, -0.0037]
    points = OperatingPoints.fixed(x_trim, u_trim, 2, mode_names=design.mode_names)
    fixed = _controller(
        ros,
        gains_file,
        Parameter("x_trim", value=x_trim),
        Parameter("u_trim_rad", value=u_trim),
        Parameter("trim_id", value=points.id),
    )
    assert fixed.design.id == flown_about(design, points, "test").id
    assert not fixed.supervisor.scheduled
    moved = [0.0, 0.0618, 0.0, 0.0296]
    with pytest.raises(ParameterError, match="parameter 'trim_id'"):
        _controller(
            ros,
            gains_file,
            Parameter("x_trim", value=moved),
            Parameter("u_trim_rad", value=u_trim),
            Parameter("trim_id", value=points.id),
        )
