"""`scenario --controller-param/--simulator-param/--recorder-param NAME:=VALUE`: parsed as YAML,
bad ones refused."""

from __future__ import annotations

import argparse
from types import SimpleNamespace

import pytest

from fairsep_bringup.node_processes import ros_args
from fairsep_bringup.run_parameters import (
    controller_parameters,
    loop_cpu_affinity,
    simulator_parameters,
)
from fairsep_bringup.scenario_cli import node_parameter, parser
from fairsep_common.bounded import MAX_YAML_SEQUENCE
from fairsep_sim.simulator_parameters import (
    DEFAULT_RECORDER_WINDOW_STEPS,
    PER_MESSAGE_RECORDER_WINDOW_STEPS,
)


def test_node_parameters_are_parsed_as_yaml() -> None:
    assert node_parameter("trigger_phase:=2") == ("trigger_phase", 2)
    assert node_parameter("x_trim:=[0.0, 0.06]") == ("x_trim", [0.0, 0.06])
    assert node_parameter("u_limit_rad:=0.3") == ("u_limit_rad", 0.3)
    assert node_parameter("design:=paper-3.1") == ("design", "paper-3.1")
    args = parser().parse_args(
        ["--controller-param", "trigger_phase:=3", "--simulator-param", "substeps:=2"]
    )
    assert dict(args.controller_param) == {"trigger_phase": 3}
    assert dict(args.simulator_param) == {"substeps": 2}


@pytest.mark.parametrize("text", ["trigger_phase=2", ":=2", "x:=[1, 2"])
def test_a_malformed_node_parameter_is_refused(text: str) -> None:
    with pytest.raises(argparse.ArgumentTypeError):
        node_parameter(text)


def test_a_node_parameter_is_read_through_the_bounded_loader() -> None:
    # A list longer than any fairsep list and an alias bomb: both refused, by their size.
    long_list = "x_trim:=[" + ", ".join(["0"] * (MAX_YAML_SEQUENCE + 1)) + "]"
    with pytest.raises(argparse.ArgumentTypeError, match="no fairsep list is longer"):
        node_parameter(long_list)
    bomb = (
        "a:={"
        + ", ".join(
            ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
            + [f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 10)}]" for i in range(1, 8)]
        )
        + "}"
    )
    with pytest.raises(argparse.ArgumentTypeError, match="expands to more than"):
        node_parameter(bomb)


def test_recorder_parameters_reach_its_command_line() -> None:
    args = parser().parse_args(
        [
            "--recorder-param",
            "stream_reliability:=reliable",
            "--recorder-param",
            "extra_topics:=[/diagnostics, /clock]",
        ]
    )
    assert dict(args.recorder_param) == {
        "stream_reliability": "reliable",
        "extra_topics": ["/diagnostics", "/clock"],
    }
    # a list of strings stays strings (a list of numbers is floats, as before)
    assert ros_args(dict(args.recorder_param)) == [
        "--ros-args",
        "-p",
        "stream_reliability:='reliable'",
        "-p",
        "extra_topics:=['/diagnostics','/clock']",
    ]
    assert ros_args({"x_trim": [0, 0.5]}) == ["--ros-args", "-p", "x_trim:=[0.0,0.5]"]
    # a list of integers stays integers (an INTEGER_ARRAY parameter refuses doubles)
    assert ros_args({"cpu_affinity": [0, 1]}) == ["--ros-args", "-p", "cpu_affinity:=[0,1]"]


@pytest.mark.parametrize(
    ("extra", "window"),
    [
        ([], None),  # the simulator's own default (the batch path's window)
        (["--recorder-param", "stream_source:=messages"], PER_MESSAGE_RECORDER_WINDOW_STEPS),
        (
            [
                *("--recorder-param", "stream_source:=messages"),
                *("--simulator-param", "recorder_window_steps:=7"),
            ],
            7,
        ),
    ],
)
def test_a_per_message_recorder_gets_the_shorter_flow_control_window(
    extra: list[str], window: int | None
) -> None:
    args = parser().parse_args(["--duration-s", "2", "--separation-time-s", "1", *extra])
    probe = SimpleNamespace(duration_s=2.0, separation_time_s=1.0)
    parameters = simulator_parameters(args, probe, "recorder")  # type: ignore[arg-type]
    assert parameters.get("recorder_window_steps") == window
    assert PER_MESSAGE_RECORDER_WINDOW_STEPS < DEFAULT_RECORDER_WINDOW_STEPS


def test_auto_pins_the_processes_layouts_simulator_and_controller_to_a_cpu_each() -> None:
    assert loop_cpu_affinity("auto", "processes", {3, 1, 2}) == {
        "simulator": [1],
        "controller": [2],
    }
    assert loop_cpu_affinity("none", "processes", {0, 1}) == {}
    assert loop_cpu_affinity("auto", "composed", {0, 1}) == {}
    assert loop_cpu_affinity("auto", "processes", {5}) == {}  # one CPU: nothing to separate


@pytest.mark.parametrize(
    ("extra", "simulator_cpus", "controller_cpus"),
    [
        ([], [0], [1]),
        (["--cpu-affinity", "none"], None, None),
        (["--layout", "composed"], None, None),
        (["--simulator-param", "cpu_affinity:=[1]"], [1], [1]),  # by hand: the user's wins
    ],
)
def test_the_cpu_affinity_reaches_the_loop_nodes_parameters(
    extra: list[str],
    simulator_cpus: list[int] | None,
    controller_cpus: list[int] | None,
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.setattr("os.sched_getaffinity", lambda _pid: {0, 1})
    args = parser().parse_args(["--duration-s", "2", "--separation-time-s", "1", *extra])
    probe = SimpleNamespace(duration_s=2.0, separation_time_s=1.0)
    simulator = simulator_parameters(args, probe, "recorder")  # type: ignore[arg-type]
    controller = controller_parameters(args, {})
    assert simulator.get("cpu_affinity") == simulator_cpus
    assert controller.get("cpu_affinity") == controller_cpus
