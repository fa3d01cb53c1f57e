"""The record tells the truth: time and status only from the peers, floods, holds, I/O errors.

Over real DDS where the attack is on the wire; each test fails on code without the defence:

- a forged /clock jumping ahead makes the controller hold no state as stale, and a forged
  recorder progress does not move the simulator's flow control;
- a forged simulator status and a forged ControllerStatus change neither the summary's
  real-time factor and loop counters nor its rejected states, and the summary names them;
- a flood of forged states paced at FLOOD_RATE_HZ costs the lockstep loop no step;
- one realtime run under every attack at once (a forged GainSet, forged /clock jumps, floods of
  forged states and of forged separation events, the controller stopped for 1 s): the bag's
  states say which steps flew a held command (VehicleState.flown_command_step /
  flown_command_held), though late commands for those steps are in the bag too; the summary and
  ``analyze`` name every attack and report the genuine flight;
- a summary that cannot be written (a file size limit: the write fails as on a full disk) is
  one line and exit 1, with no partial summary left; an uncreatable run directory is one line.
"""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest
from rclpy.parameter import Parameter
from rclpy.serialization import deserialize_message
from rosgraph_msgs.msg import Clock

from fairsep_common.bag.metadata import read_metadata
from fairsep_common.bag.reader import read_flight, recorder_foreign
from fairsep_common.exit_codes import EXIT_FAILED, EXIT_INCOMPLETE, EXIT_INVALID_INPUT, EXIT_OK
from fairsep_common.ros.stamps import time_msg
from fairsep_common.ros.topics import (
    CLOCK_TOPIC,
    CONTROLLER_STATUS_TOPIC,
    ELEVATOR_COMMAND_TOPIC,
    GAIN_SET_TOPIC,
    RECORDER_PROGRESS_TOPIC,
    SEPARATION_TOPIC,
    SIMULATOR_STATUS_TOPIC,
    STATE_TOPIC,
    clock_qos,
    recorder_progress_qos,
    run_status_qos,
    stream_publisher_qos,
    stream_qos,
)
from fairsep_control.controller_node import ControllerNode
from fairsep_msgs.msg import ControllerStatus, ElevatorCommand, VehicleState
from fairsep_sim.simulator_messages import run_status_msg
from fairsep_sim.simulator_node import SimulatorNode
from ros_harness import (
    INSTALL_DIR,
    SCENARIO,
    RosTestEnv,
    cdr_by_topic,
    descendants,
    interrupt_when_flying,
    kill_session,
    start_interruptible,
)

LINEAR = "paper-3.2-linear-uncertain"
ANALYZE = INSTALL_DIR / "fairsep_analysis" / "lib" / "fairsep_analysis" / "analyze"


def scenario_argv(runs: Path, gains_file: Path, duration_s: float, *extra: str) -> list[str]:
    """``scenario``'s command line: the linear scenario, processes layout, separation at 1 s."""
    return [
        str(SCENARIO), "--scenario", LINEAR, "--duration-s", str(duration_s),
        "--separation-time-s", "1", "--runs-dir", str(runs), "--gains", str(gains_file),
        "--progress-period-s", "0.2", *extra,
    ]  # fmt: skip


def the_run(runs: Path) -> Path:
    (run,) = runs.iterdir()
    return run


def summary_of(run: Path) -> dict[str, Any]:
    summary: dict[str, Any] = json.loads((run / "summary.json").read_text())
    return summary


def child_of(scenario_pid: int, executable: bytes) -> int:
    """The pid of the node process ``scenario`` started from ``.../<executable>``."""
    for pid in descendants(scenario_pid):
        try:
            argv = Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0")
        except OSError:
            continue
        if any(part.endswith(b"/" + executable) for part in argv):
            return pid
    raise AssertionError(f"scenario started no {executable.decode()}")


def answered(commands: list[ElevatorCommand], count: int) -> Callable[[], bool]:
    """A predicate: ``count`` commands have arrived."""
    return lambda: len(commands) >= count


# --- time only from the simulator -----------------------------------------------------------


def test_a_forged_clock_does_not_make_the_controller_hold_stale_states(
    ros: RosTestEnv, gains_file: Path
) -> None:
    """A second /clock publisher jumping 1000 s ahead: rclpy's time source believed it, and
    every state was 'stale' (held)."""
    controller = ros.adopt(
        ControllerNode(
            context=ros.context,
            parameter_overrides=[
                Parameter("gains_file", value=str(gains_file)),
                Parameter("use_sim_time", value=True),
            ],
        )
    )
    simulator = ros.node("simulator")
    commands: list[ElevatorCommand] = []
    simulator.create_subscription(
        ElevatorCommand, ELEVATOR_COMMAND_TOPIC, commands.append, stream_qos(100)
    )
    state_pub = simulator.create_publisher(VehicleState, STATE_TOPIC, stream_qos())
    clock_pub = simulator.create_publisher(Clock, CLOCK_TOPIC, clock_qos())
    forged = ros.node("forger").create_publisher(Clock, CLOCK_TOPIC, clock_qos())
    for publisher in (state_pub, clock_pub, forged):
        ros.wait_for_publisher_match(publisher)
    ros.spin_until(lambda: simulator.count_publishers(ELEVATOR_COMMAND_TOPIC) >= 1)
    steps = 15
    for step in range(steps):
        t_s = 0.001 * step
        clock_pub.publish(Clock(clock=time_msg(t_s)))
        forged.publish(Clock(clock=time_msg(t_s + 1000.0)))
        ros.spin_for(0.05)  # the controller takes both ticks before the state
        state = VehicleState(step=step, alpha=0.01, configuration=1)
        state.header.stamp = time_msg(t_s)
        state_pub.publish(state)
        ros.spin_until(answered(commands, step + 1), what=f"the command of step {step}")
    assert [c.step for c in commands if c.hold] == []
    assert controller.sim_time is not None and controller.sim_time.guard.foreign >= 1


def test_flow_control_believes_only_the_recorders_progress(ros: RosTestEnv) -> None:
    """A forged recorder progress 100 s ahead would let a lockstep loop run past the bag."""
    simulator = ros.adopt(
        SimulatorNode(
            context=ros.context,
            parameter_overrides=[
                Parameter("scenario", value=LINEAR),
                Parameter("duration_s", value=2.0),
                Parameter("separation_time_s", value=1.0),
            ],
        )
    )
    honest = ros.node("recorder").create_publisher(
        Clock, RECORDER_PROGRESS_TOPIC, recorder_progress_qos()
    )
    forged = ros.node("intruder").create_publisher(
        Clock, RECORDER_PROGRESS_TOPIC, recorder_progress_qos()
    )
    for publisher in (honest, forged):
        ros.wait_for_publisher_match(publisher)
    ros.spin_until(
        lambda: simulator.count_publishers(RECORDER_PROGRESS_TOPIC) >= 2, what="both publishers"
    )
    for _ in range(20):  # best effort, keep-last 1: some are superseded before they are taken
        honest.publish(Clock(clock=time_msg(0.1)))
        ros.spin_for(0.02)
        forged.publish(Clock(clock=time_msg(100.0)))
        ros.spin_for(0.02)
    assert simulator.flow.progress_s == pytest.approx(0.1)
    assert simulator.progress_guard.foreign >= 1


# --- run status only from the run's own processes -------------------------------------------


def test_forged_run_and_controller_status_do_not_change_the_summary(
    ros: RosTestEnv, gains_file: Path, tmp_path: Path
) -> None:
    """A forged simulator status made the summary say real-time factor 9.99 and 0 missed
    steps; a forged ControllerStatus (stamped after the flight) made it say 'rejected states'
    of its own."""
    intruder = ros.node("intruder")
    run_status = intruder.create_publisher(
        type(run_status_msg("simulator", "", {})), SIMULATOR_STATUS_TOPIC, run_status_qos()
    )
    controller_status = intruder.create_publisher(
        ControllerStatus, CONTROLLER_STATUS_TOPIC, stream_publisher_qos()
    )
    forged_values = {
        "step": "2000", "n_steps": "2000", "sim_time_s": "2.0", "real_time_factor": "9.99",
        "done": "true", "mode": "lockstep", "missed_commands": "7", "late_commands": "0",
        "fresh_share": "1.0",
    }  # fmt: skip
    forged_status = ControllerStatus(rejected_states=23, states_answered=10**6)
    forged_status.header.stamp = time_msg(1.0e5)

    def forge() -> None:
        run_status.publish(run_status_msg("simulator", "done", forged_values))
        controller_status.publish(forged_status)

    intruder.create_timer(0.05, forge)
    # 10 s of sim time, so that the recorder lives long enough to discover the intruder and
    # count it: a 2 s run lasted 0.3 s on a fast host, and one recorder (3.4 s from start to
    # close) never listed the intruder's publisher.
    process = start_interruptible(scenario_argv(tmp_path, gains_file, 10.0))
    try:
        ros.spin_until(lambda: process.poll() is not None, 240.0, "the end of the run")
        stdout, stderr = process.communicate(timeout=10)
    finally:
        kill_session(process)
    assert process.returncode == EXIT_OK, stdout[-2000:] + stderr[-2000:]
    run = the_run(tmp_path)
    summary = summary_of(run)
    # The simulator's own figure, as it logged it (a fast host flies this run at more than 5).
    logged = re.search(
        r"done: .*\(real-time factor ([0-9.]+)\)", (run / "logs" / "simulator.log").read_text()
    )
    assert logged is not None
    assert abs(summary["real_time_factor"] - float(logged[1])) <= 0.005, summary
    assert summary["real_time_factor"] != 9.99
    assert summary["loop"]["missed_steps"] != 7
    assert summary["rejected_states"] == 0
    foreign = summary["foreign_sources"]
    assert foreign[SIMULATOR_STATUS_TOPIC]["messages"] >= 1, foreign
    # The forged statuses never reach the bag's loop topic: the recorder counted them apart.
    counted = recorder_foreign(read_metadata(run / "bag")["custom_data"]) or {}
    assert sum(counted.get(CONTROLLER_STATUS_TOPIC, {}).values()) >= 1, counted
    assert f"FOREIGN: {SIMULATOR_STATUS_TOPIC}" in (run / "summary.txt").read_text()


# --- floods ---------------------------------------------------------------------------------

HERE = Path(__file__).resolve().parent
#: The flood rate the lockstep loop is guaranteed against (docs/ros.md, "Floods") [messages/s].
FLOOD_RATE_HZ = 10_000


def flood_report(output: str) -> dict[str, tuple[int, int, int]]:
    """flood_peer's report: topic -> (sent, failed publishes, rate achieved [1/s])."""
    return {
        m[4]: (int(m[1]), int(m[2]), int(m[3]))
        for m in re.finditer(r"^SENT (\d+) FAILED (\d+) RATE (\d+) (\S+)$", output, re.M)
    }


def start_flood(*specs: str) -> subprocess.Popen[str]:
    """flood_peer flooding ``specs`` (TOPIC@RATE) once the flight is under way, until SIGTERM."""
    flood = subprocess.Popen(
        [sys.executable, str(HERE / "flood_peer.py"), "600", *specs],
        stdout=subprocess.PIPE,
        text=True,
    )
    assert flood.stdout is not None and flood.stdout.readline().strip() == "WAITING"
    return flood


def stop_flood(flood: subprocess.Popen[str]) -> dict[str, tuple[int, int, int]]:
    """End the flood; its report (:func:`flood_report`)."""
    flood.send_signal(signal.SIGTERM)
    try:
        return flood_report(flood.communicate(timeout=30)[0])
    finally:
        flood.kill()
        flood.wait()


def test_a_flood_of_forged_states_costs_the_lockstep_loop_no_step(
    gains_file: Path, tmp_path: Path
) -> None:
    """Forged states at FLOOD_RATE_HZ (paced) through a 4 s lockstep run: the controller's
    10-deep reader lost the simulator's state of hundreds of steps (each then missed after the
    0.5 s command timeout), and refusing one cost a graph query while the flooder was unnamed.

    Count-based (load-robust): every step is flown with its own command, none missed, and the
    controller refused the flood.
    """
    flood = start_flood(f"{STATE_TOPIC}@{FLOOD_RATE_HZ}")
    try:
        run = subprocess.run(
            scenario_argv(tmp_path, gains_file, 4.0),
            capture_output=True,
            text=True,
            timeout=300,
            check=False,
        )
    finally:
        report = stop_flood(flood)
    assert run.returncode == EXIT_OK, run.stdout[-2000:] + run.stderr[-2000:]
    summary = summary_of(the_run(tmp_path))
    loop = summary["loop"]
    sent, failed, rate = report[STATE_TOPIC]
    print(
        f"flood: {sent} forged states at {rate}/s ({failed} publishes failed); real-time"
        f" factor {summary['real_time_factor']:.2f}"
    )
    assert loop["missed_steps"] == 0, loop
    assert loop["fresh_share"] == 1.0, loop
    status = read_flight(the_run(tmp_path) / "bag").last_status
    assert status is not None and status.refused_foreign >= 1000, status
    # It was a flood, through the whole flight (which, at the run's real-time factor, lasted
    # 4 s / rtf of wall time; the flooder ran from before the scenario started to after it).
    flight_wall_s = 4.0 / summary["real_time_factor"]
    assert rate >= FLOOD_RATE_HZ // 2 and sent >= rate * flight_wall_s, (report, flight_wall_s)


# --- holds on the record and I/O errors -----------------------------------------------------

STOP_S = 1.0
RATE_HZ = 200.0
#: The hostile run's attacks, all at once (flood_peer): forged states, forged BOLT_FIRED
#: events (stamped 0.51 s, the genuine one is at 1 s), /clock jumps, one GainSet. Paced below
#: FLOOD_RATE_HZ (the rate guarantee is the lockstep test's): here each attack must be named and
#: kept out of the figures. Most held steps are the stopped controller's: after SIGCONT it
#: answers its backlog of stale states with holds (400-950 held of 1001 states measured at
#: FLOOD_RATE_HZ, 500-630 at these rates).
HOSTILE_FLOODS = (
    f"{STATE_TOPIC}@{FLOOD_RATE_HZ // 5}",
    f"{SEPARATION_TOPIC}@{FLOOD_RATE_HZ // 10}",
    f"{CLOCK_TOPIC}@200",
    f"{GAIN_SET_TOPIC}@once",
)


@dataclass
class HostileRun:
    """The hostile run's directory, scenario output and the flood's report."""

    run: Path
    stdout: str
    report: dict[str, tuple[int, int, int]]


@pytest.fixture(scope="module")
def hostile_run(gains_file: Path, tmp_path_factory: pytest.TempPathFactory) -> HostileRun:
    """One realtime run (200 Hz, separation at 1 s) under every attack at once: a forged
    GainSet (latched, mid-run), forged /clock jumps, a paced flood of forged states and of
    forged separation events (HOSTILE_FLOODS), and the controller stopped (SIGSTOP) for
    STOP_S once flying. Realtime, so that the stopped controller makes the simulator fly held
    commands (lockstep would wait for it) and the floods cost no flow-control pauses."""
    runs = tmp_path_factory.mktemp("hostile")

    def stop(process: subprocess.Popen[str]) -> None:
        controller = child_of(process.pid, b"controller")
        time.sleep(0.5)
        os.kill(controller, signal.SIGSTOP)
        time.sleep(STOP_S)
        os.kill(controller, signal.SIGCONT)

    argv = scenario_argv(runs, gains_file, 5.0, "--mode", "realtime", "--control-rate-hz", "200")
    flood = start_flood(*HOSTILE_FLOODS)
    try:
        code, stdout, stderr = interrupt_when_flying(argv, stop)
    finally:
        report = stop_flood(flood)
    assert code == EXIT_OK, stdout[-2000:] + stderr[-2000:]
    print(f"hostile flood: {report}")
    return HostileRun(the_run(runs), stdout, report)


def longest_run(flags: list[bool]) -> int:
    best = current = 0
    for flag in flags:
        current = current + 1 if flag else 0
        best = max(best, current)
    return best


def test_the_states_say_which_steps_flew_a_held_command(hostile_run: HostileRun) -> None:
    """With the controller stopped, the simulator flew hundreds of steps on the held command,
    and the bag held the controller's late commands for some of them as if each was flown."""
    topics = cdr_by_topic(hostile_run.run, (STATE_TOPIC, ELEVATOR_COMMAND_TOPIC))
    states = [deserialize_message(data, VehicleState) for data in topics[STATE_TOPIC]]
    held = [state.flown_command_held for state in states]
    print(f"held: {sum(held)} of {len(states)} states, longest stretch {longest_run(held)}")
    assert longest_run(held) >= 0.7 * STOP_S * RATE_HZ, longest_run(held)
    for state in states[1:]:  # the first state ends no interval
        flown = (state.step, state.flown_command_step)
        if state.flown_command_held:  # an older command, or none yet (0: the initial elevator)
            assert state.flown_command_step < state.step - 1 or flown[1] == 0, flown
        else:
            assert state.flown_command_step == state.step - 1, flown
    commanded = {
        deserialize_message(data, ElevatorCommand).step for data in topics[ELEVATOR_COMMAND_TOPIC]
    }
    late = [s.step for s in states if s.flown_command_held and s.step - 1 in commanded]
    assert late, "no late command recorded for a held step"


def test_a_hostile_run_is_summarised_and_analysed_as_the_genuine_flight(
    hostile_run: HostileRun, tmp_path: Path
) -> None:
    """Every attack is named in the summary and the analysis; the figures are the genuine
    flight's: its gain set, its separation time (a separation-event flood once made the
    summary say t0 = 0.51 s for a real 1 s), its peak; ``analyze`` exits 4 (refused messages)."""
    run = hostile_run.run
    controller_log = (run / "logs" / "controller.log").read_text()
    (genuine_id,) = re.findall(r"flying gain set (\w+)", controller_log)
    summary = summary_of(run)
    text = (run / "summary.txt").read_text()
    kept_off = summary["recorder_foreign"]
    for topic in (GAIN_SET_TOPIC, CLOCK_TOPIC, STATE_TOPIC, SEPARATION_TOPIC):
        assert sum(kept_off.get(topic, {}).values()) >= 1, (topic, kept_off)
        assert f"FOREIGN: {topic}: " in text, text
        assert all(who.startswith("/intruder ") for who in kept_off[topic]), kept_off
    held = summary["steps_flown_on_held_command"]
    assert held >= 0.7 * STOP_S * RATE_HZ, held
    assert f"HELD: {held} step(s)" in text, text
    assert summary["gain_set_id"] == genuine_id
    assert summary["bolt_fired_time_s"] == pytest.approx(1.0, abs=0.006), summary
    assert "separation t0 (BOLT_FIRED) at 1.0" in text, text
    assert "separation t0 (BOLT_FIRED) at 1.0" in hostile_run.stdout
    analyze = subprocess.run(
        [str(ANALYZE), str(run), "--out", str(tmp_path / "report"), "--no-figures"],
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    output = analyze.stdout + analyze.stderr
    assert analyze.returncode == EXIT_INCOMPLETE, output
    assert "message(s) refused" in output and f"{held} step(s) flown on a held command" in output
    metrics = json.loads((tmp_path / "report" / "metrics.json").read_text())
    (finding,) = [f for f in metrics["record"]["findings"] if f["key"] == "recorder_foreign"]
    for topic in (GAIN_SET_TOPIC, CLOCK_TOPIC, STATE_TOPIC, SEPARATION_TOPIC):
        assert f"{topic} /intruder " in finding["text"], finding
    assert metrics["lockstep"]["steps_flown_on_held_command"] == held
    assert metrics["lockstep"]["refused_messages"] >= 1000
    assert metrics["certificate"]["gain_set_id"] == genuine_id
    assert metrics["record"]["gain_set_ids"] == [genuine_id]
    assert metrics["separation"]["bolt_fired_time_s"] == pytest.approx(1.0, abs=0.006)
    peak = metrics["separation"]["peak_abs_omega_z_after_switch_rad_s"]
    assert peak == pytest.approx(summary["after_switch"]["peak_abs_omega_z_rad_s"])
    assert peak > math.radians(1.0)  # the separation transient, not a flood at rest
    log = read_flight(run / "bag")
    assert log.state_step.tolist() == sorted(set(log.state_step.tolist()))  # the simulator's


#: summarise_run under a file size limit of 200 bytes (a write fails as on a full disk).
SUMMARISE_LIMITED = """
import resource, signal, sys
from pathlib import Path
from fairsep_bringup.run_summary import FlightOutcome, summarise_run
signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
if sys.argv[2] == "limited":
    resource.setrlimit(resource.RLIMIT_FSIZE, (200, 200))
outcome = FlightOutcome(sim_code=0, real_time_factor=1.0)
sys.exit(summarise_run(Path(sys.argv[1]), "linear", "realtime", 1000, outcome))
"""


@pytest.fixture
def run_copy(hostile_run: HostileRun, tmp_path: Path) -> Iterator[Path]:
    """The stopped-controller run's bag in a fresh run directory with no summary."""
    run = tmp_path / "run"
    shutil.copytree(hostile_run.run / "bag", run / "bag")
    yield run


def test_a_summary_that_cannot_be_written_is_one_line_and_exit_1(run_copy: Path) -> None:
    def summarise(limit: str) -> subprocess.CompletedProcess[str]:
        return subprocess.run(
            [sys.executable, "-c", SUMMARISE_LIMITED, str(run_copy), limit],
            capture_output=True,
            text=True,
            timeout=120,
            check=False,
        )

    failed = summarise("limited")
    assert failed.returncode == EXIT_FAILED, failed.stderr[-2000:]
    assert "Traceback" not in failed.stderr
    (line,) = failed.stderr.strip().splitlines()
    assert line.startswith(f"scenario: cannot write the summary in {run_copy}"), line
    assert sorted(path.name for path in run_copy.iterdir()) == ["bag"]  # nothing half-written
    written = summarise("unlimited")
    assert written.returncode == EXIT_OK, written.stderr[-2000:]
    assert summary_of(run_copy)["states"] > 0
    assert sorted(path.name for path in run_copy.iterdir()) == [
        "bag",
        "summary.json",
        "summary.txt",
    ]


def test_an_uncreatable_run_directory_is_one_line(gains_file: Path, tmp_path: Path) -> None:
    blocker = tmp_path / "not-a-directory"
    blocker.write_text("")
    result = subprocess.run(
        scenario_argv(blocker / "runs", gains_file, 2.0),
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert result.returncode == EXIT_INVALID_INPUT, result.stderr[-2000:]
    (line,) = result.stderr.strip().splitlines()
    assert line.startswith("scenario: cannot create the run directory"), line
