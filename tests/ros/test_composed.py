"""The composed layout (fairsep_bringup.composed_flight) on real DDS, against the processes one.

Simulator and controller in one ``flight`` process, stepped by one fused hot loop; the recorder a
process of its own. The lockstep flight must be the processes layout's flight, byte for byte;
recording, analysis, realtime, Ctrl-C and refusals of bad input must work as there.
"""

from __future__ import annotations

import os
import re
import signal
import subprocess
from pathlib import Path

import numpy as np
import pytest
import yaml

from fairsep_common.bag.reader import read_flight
from fairsep_common.exit_codes import EXIT_INCOMPLETE, EXIT_INVALID_INPUT
from fairsep_common.ros.topics import ELEVATOR_COMMAND_TOPIC, STATE_TOPIC
from ros_harness import (
    INSTALL_DIR,
    SCENARIO,
    cdr_by_topic,
    fly_nonlinear_lockstep,
    fly_scenario,
    interrupt_when_flying,
    step_of,
)

pytestmark = pytest.mark.ros

FLIGHT = INSTALL_DIR / "fairsep_bringup" / "lib" / "fairsep_bringup" / "flight"
ANALYZE = INSTALL_DIR / "fairsep_analysis" / "lib" / "fairsep_analysis" / "analyze"
LINEAR = "paper-3.2-linear-uncertain"
LOG = re.compile(r"^\[(DEBUG|INFO|WARN|ERROR|FATAL)\] ")


def test_composed_lockstep_flies_the_processes_flight_bit_for_bit(
    tmp_path: Path, nonlinear_lockstep_run: Path
) -> None:
    """Same scenario, same gains: raw CDR of every state and command equal across layouts; the
    processes flight is the session's ``nonlinear_lockstep_run``."""
    topics = (STATE_TOPIC, ELEVATOR_COMMAND_TOPIC)
    processes = nonlinear_lockstep_run
    composed = fly_nonlinear_lockstep(tmp_path / "c", "composed")
    expected, flown = cdr_by_topic(processes, topics), cdr_by_topic(composed, topics)
    for topic in topics:
        assert [step_of(cdr) for cdr in flown[topic]] == list(range(601)), topic
        assert len(expected[topic]) == len(flown[topic]), topic
        pairs = zip(expected[topic], flown[topic], strict=True)
        differing = [k for k, (a, b) in enumerate(pairs) if a != b]
        assert differing == [], f"{topic}: {len(differing)} differ, first at step {differing[:1]}"
    log = read_flight(composed / "bag")
    assert set(np.unique(log.command_mode)) == {1, 2}  # a flight through the switch
    # One process, one participant, yet every endpoint keeps its own publisher GID: the guards
    # paired each topic with its own writer of the other node.
    assert (composed / "logs" / "flight.log").is_file()
    assert not (composed / "logs" / "simulator.log").exists()
    text = (composed / "logs" / "flight.log").read_text()
    pairings = dict(re.findall(r"(/fairsep/\w+): paired with /\w+ \(([0-9a-f]+)\)", text))
    assert set(pairings) == {
        "/fairsep/state",
        "/fairsep/separation",
        "/fairsep/elevator_cmd",
        "/fairsep/controller_status",
    }
    assert len(set(pairings.values())) == 4, pairings
    assert "composed layout" in text


def test_composed_run_is_recorded_and_analysed(tmp_path: Path, gains_file: Path) -> None:
    """Every state and command of a 4 s run is in the bag: the composed loop outruns the
    recorder, whose last samples once left with the flight process (a 40 s run lost 454
    commands) before it waited for the readers' acknowledgements."""
    run = fly_scenario(
        tmp_path, LINEAR, 4.0, 2.0, "--gains", str(gains_file), "--layout", "composed"
    )
    log = read_flight(run / "bag")
    assert log.state_step.tolist() == list(range(4001))
    assert log.command_step.tolist() == list(range(4001))
    # The flight waits (bounded) for every reader's acknowledgement before it exits; the bag
    # above is what that wait is for. Its outcome is not asserted, only that it was logged: a
    # recorder SIGKILLed by an earlier test in this domain stays a reader until its lease
    # ends, so the wait can time out with everything delivered.
    flight_log = (run / "logs" / "flight.log").read_text()
    assert re.search(
        r"(acknowledged or recorded|not acknowledged by every reader) after", flight_log
    )
    recorder_log = (run / "logs" / "recorder.log").read_text()
    assert "lost=0 missed=0 unseen=0 bag=" in recorder_log
    summary = yaml.safe_load((run / "summary.json").read_text())
    assert summary["completed"] is True and summary["missed_steps"] == 0
    assert summary["real_time_factor"] > 0.0
    assert summary["loop"]["fresh_share"] == 1.0
    params = yaml.safe_load((run / "flight.yaml").read_text())
    assert set(params) == {"simulator", "controller"}
    assert "gain_set" in params["controller"]["ros__parameters"]
    analyzed = subprocess.run(
        [str(ANALYZE), str(run), "--no-figures"],
        capture_output=True,
        text=True,
        timeout=180,
        check=False,
    )
    assert analyzed.returncode == 0, analyzed.stdout[-2000:] + analyzed.stderr[-2000:]


def test_composed_realtime_short_run(tmp_path: Path, gains_file: Path) -> None:
    """Also: the composed process runs on the CPUs its nodes name (both: their union)."""
    cpus = sorted(os.sched_getaffinity(0))
    run = fly_scenario(
        tmp_path, LINEAR, 0.5, 0.25, "--gains", str(gains_file), "--layout", "composed",
        "--mode", "realtime", "--controller-param", f"cpu_affinity:=[{cpus[-1]}]",
        "--simulator-param", f"cpu_affinity:=[{cpus[0]}]",
    )  # fmt: skip
    union = ", ".join(map(str, sorted({cpus[0], cpus[-1]})))
    assert f"thread(s) pinned to CPU {union}\n" in (run / "logs" / "flight.log").read_text()
    log = read_flight(run / "bag")
    assert log.state_step.tolist() == list(range(501))
    assert log.command_step.size > 0
    assert set(log.command_step.tolist()) <= set(log.state_step.tolist())
    summary = yaml.safe_load((run / "summary.json").read_text())
    assert summary["loop"]["mode"] == "realtime"
    assert summary["loop"]["round_trip_ms"]["steps"] > 0


def test_ctrl_c_stops_the_composed_flight_and_closes_the_bag(
    tmp_path: Path, gains_file: Path
) -> None:
    code, _, stderr = interrupt_when_flying(
        [
            str(SCENARIO), "--scenario", LINEAR, "--duration-s", "60", "--runs-dir",
            str(tmp_path), "--gains", str(gains_file), "--progress-period-s", "0.2",
            "--layout", "composed",
        ],
        lambda process: process.send_signal(signal.SIGINT),
        timeout_s=60,
    )  # fmt: skip
    assert code == 130, stderr
    (run,) = tmp_path.iterdir()
    assert (run / "bag" / "metadata.yaml").is_file()
    summary = yaml.safe_load((run / "summary.json").read_text())
    assert summary["partial"] is True and summary["completed"] is False
    assert 0 < summary["states"] < 60001
    log = read_flight(run / "bag")
    assert log.state_step.tolist() == list(range(log.state_step.size))
    for name in ("flight", "recorder"):
        assert (run / "logs" / f"{name}.log").is_file()
    analyzed = subprocess.run(
        [str(ANALYZE), str(run), "--no-figures"],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert analyzed.returncode == EXIT_INCOMPLETE, analyzed.stdout + analyzed.stderr


@pytest.mark.parametrize(
    ("document", "arguments", "expected"),
    [
        (None, ("-p", "u_limt_rad:=0.1"), "flight: simulator: unknown parameter(s) 'u_limt_rad'"),
        (
            {"simulator": {"ros__parameters": {"mode": "fast"}}},
            (),
            "flight: simulator: parameter 'mode' must be one of",
        ),
        (
            {"controller": {"ros__parameters": {"trigger_phase": 9}}},
            (),
            "flight: controller: parameter 'trigger_phase'",
        ),
        (
            {"controller": {"ros__parameters": {"u_limt_rad": 0.1}}},
            (),
            "flight: controller: unknown parameter(s) 'u_limt_rad' (did you mean 'u_limit_rad'?)",
        ),
        ("simulator: [unclosed", (), "flight: the ROS arguments were refused"),
    ],
)
def test_flight_refuses_bad_input_in_one_line(
    tmp_path: Path, document: object, arguments: tuple[str, ...], expected: str
) -> None:
    argv = [str(FLIGHT), "--ros-args", *arguments]
    if document is not None:
        path = tmp_path / "flight.yaml"
        text = document if isinstance(document, str) else yaml.safe_dump(document)
        path.write_text(text)
        argv += ["--params-file", str(path)]
    result = subprocess.run(argv, capture_output=True, text=True, timeout=120, check=False)
    assert result.returncode == EXIT_INVALID_INPUT, result.stdout[-2000:] + result.stderr
    # rclpy's log lines (a node built before the other refused) go to stderr too
    lines = [line for line in result.stderr.splitlines() if line.strip() and not LOG.match(line)]
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith(expected), lines[0]
    assert "Traceback" not in result.stdout + result.stderr


def test_the_raw_state_the_simulator_publishes_is_the_vehicle_state_of_its_step() -> None:
    # The simulator publishes each state as raw CDR (fairsep_common.ros.cdr): rclpy must read
    # from it exactly the VehicleState of that step, field by field, whatever the step (the
    # separation window included), and equal steps give equal bytes (zero padding).
    from rclpy.serialization import deserialize_message  # noqa: PLC0415

    from fairsep_common.ros.stamps import stamp_parts, time_msg  # noqa: PLC0415
    from fairsep_msgs.msg import VehicleState  # noqa: PLC0415
    from fairsep_sim.core.scenario import load_scenario  # noqa: PLC0415
    from fairsep_sim.core.simulation import Simulation  # noqa: PLC0415
    from fairsep_sim.simulator_messages import state_cdr  # noqa: PLC0415

    sim = Simulation(load_scenario("separation-nonlinear"), separation_time_s=0.05)
    outputs = [sim.reset()]
    outputs += [sim.step(0.01 * (k % 7 - 3)) for k in range(200)]
    assert {o.state.configuration for o in outputs} == {1, 2}
    for output in outputs:
        phase = output.step % 6
        raw = state_cdr(output, *stamp_parts(output.t_s), phase)
        state = output.state
        fresh = VehicleState()
        fresh.header.stamp = time_msg(output.t_s)
        fresh.header.frame_id = "body"
        fresh.step = output.step
        fresh.omega_z = state.omega_z_rad_s
        fresh.alpha = state.alpha_rad
        fresh.pitch = state.pitch_rad
        fresh.flight_path_angle = state.flight_path_angle_rad
        fresh.speed = state.speed_m_s
        fresh.altitude = state.altitude_m
        fresh.downrange = state.downrange_m
        fresh.mach = state.mach
        fresh.dynamic_pressure = state.dynamic_pressure_pa
        fresh.delta_e = state.delta_e_rad
        fresh.configuration = state.configuration
        fresh.separation_phase = phase
        assert deserialize_message(raw, VehicleState) == fresh
        assert state_cdr(output, *stamp_parts(output.t_s), phase) == raw
