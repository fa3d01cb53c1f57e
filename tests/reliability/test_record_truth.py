"""The record tells the truth: time and status only from the peers, floods, holds, I/O errors.

Over real DDS where the attack is on the wire; each test fails on code without the defence:

- a forged /clock jumping ahead makes the controller hold no state as stale, and a forged
  recorder progress does not move the simulator's flow control;
- a forged simulator status and a forged ControllerStatus change neither the summary's
  real-time factor and loop counters nor its rejected states, and the summary names them;
- a flood of forged states costs the lockstep loop no step;
- a controller stopped for 2 s in realtime mode: the bag's states say which steps flew a held
  command (VehicleState.flown_command_step / flown_command_held), though late commands for
  those steps are in the bag too;
- a summary that cannot be written (a file size limit: the write fails as on a full disk) is
  one line and exit 1, with no partial summary left; an uncreatable run directory is one line.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest
from rclpy.parameter import Parameter
from rclpy.serialization import deserialize_message
from rosgraph_msgs.msg import Clock

from fairsep_common.bag.metadata import read_metadata
from fairsep_common.bag.reader import read_flight, recorder_foreign
from fairsep_common.exit_codes import EXIT_FAILED, EXIT_INVALID_INPUT, EXIT_OK
from fairsep_common.ros.stamps import time_msg
from fairsep_common.ros.topics import (
    CLOCK_TOPIC,
    CONTROLLER_STATUS_TOPIC,
    ELEVATOR_COMMAND_TOPIC,
    RECORDER_PROGRESS_TOPIC,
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
    SCENARIO,
    RosTestEnv,
    cdr_by_topic,
    descendants,
    interrupt_when_flying,
    kill_session,
    start_interruptible,
)

LINEAR = "paper-3.2-linear-uncertain"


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
    process = start_interruptible(scenario_argv(tmp_path, gains_file, 2.0))
    try:
        ros.spin_until(lambda: process.poll() is not None, 240.0, "the end of the run")
        stdout, stderr = process.communicate(timeout=10)
    finally:
        kill_session(process)
    assert process.returncode == EXIT_OK, stdout[-2000:] + stderr[-2000:]
    run = the_run(tmp_path)
    summary = summary_of(run)
    assert summary["real_time_factor"] < 5.0, summary["real_time_factor"]
    assert summary["loop"]["missed_steps"] != 7
    assert summary["rejected_states"] == 0
    foreign = summary["foreign_sources"]
    assert foreign[SIMULATOR_STATUS_TOPIC]["messages"] >= 1, foreign
    # The forged statuses never reach the bag's loop topic: the recorder counted them apart.
    counted = recorder_foreign(read_metadata(run / "bag")["custom_data"]) or {}
    assert sum(counted.get(CONTROLLER_STATUS_TOPIC, {}).values()) >= 1, counted
    assert f"FOREIGN: {SIMULATOR_STATUS_TOPIC}" in (run / "summary.txt").read_text()


# --- floods ---------------------------------------------------------------------------------

#: A flood of forged states, as fast as one Python publisher goes; prints how many it sent.
FLOODER = """
import signal, sys, rclpy
from rclpy.node import Node
from fairsep_common.ros.topics import STATE_TOPIC, stream_publisher_qos
from fairsep_msgs.msg import VehicleState
rclpy.init()
publisher = Node("flooder").create_publisher(VehicleState, STATE_TOPIC, stream_publisher_qos())
state = VehicleState(step=10**9, alpha=0.5, configuration=1)
sent = 0
def report(*_):
    print(f"sent {sent}", flush=True)
    sys.exit(0)
signal.signal(signal.SIGTERM, report)
while True:
    publisher.publish(state)
    sent += 1
"""


def test_a_flood_of_forged_states_costs_the_lockstep_loop_no_step(
    gains_file: Path, tmp_path: Path
) -> None:
    """~20 k forged states/s: the controller's 10-deep reader lost the simulator's state of
    hundreds of steps (each then missed after the 0.5 s command timeout), and refusing one
    cost a graph query while the flooder was unnamed.

    Count-based (load-robust): every step is flown with its own command, none missed, and the
    controller refused the flood.
    """
    flooders: list[subprocess.Popen[str]] = []

    def flood(_process: subprocess.Popen[str]) -> None:  # once flying (the simulator refuses
        flooders.append(  # to start beside another publisher of states)
            subprocess.Popen([sys.executable, "-c", FLOODER], stdout=subprocess.PIPE, text=True)
        )

    try:
        code, stdout, stderr = interrupt_when_flying(  # 4 s: the flooder needs about a second
            scenario_argv(tmp_path, gains_file, 4.0),
            flood,  # to start, a 2 s run can be over
        )
    finally:
        for flooder in flooders:
            flooder.send_signal(signal.SIGTERM)
    flooded = flooders[0].communicate(timeout=30)[0].split() if flooders else []
    assert code == EXIT_OK, stdout[-2000:] + stderr[-2000:]
    run = the_run(tmp_path)
    summary = summary_of(run)
    loop = summary["loop"]
    sent = int(flooded[-1]) if flooded else 0
    print(f"flood: {sent} forged states; real-time factor {summary['real_time_factor']:.2f}")
    assert loop["missed_steps"] == 0, loop
    assert loop["fresh_share"] == 1.0, loop
    status = read_flight(run / "bag").last_status
    assert status is not None and status.refused_foreign >= 1000, status
    assert sent >= 10 * 2000  # it was a flood: ten forged states per step at least


# --- holds on the record and I/O errors -----------------------------------------------------

STOP_S = 2.0
RATE_HZ = 200.0


@pytest.fixture(scope="module")
def stopped_controller_run(gains_file: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A realtime run (200 Hz) whose controller is stopped (SIGSTOP) for STOP_S once flying."""
    runs = tmp_path_factory.mktemp("stopped")

    def stop(process: subprocess.Popen[str]) -> None:
        controller = child_of(process.pid, b"controller")
        time.sleep(0.5)
        os.kill(controller, signal.SIGSTOP)
        time.sleep(STOP_S)
        os.kill(controller, signal.SIGCONT)

    argv = scenario_argv(runs, gains_file, 5.0, "--mode", "realtime", "--control-rate-hz", "200")
    code, stdout, stderr = interrupt_when_flying(argv, stop)
    assert code == EXIT_OK, stdout[-2000:] + stderr[-2000:]
    return the_run(runs)


def longest_run(flags: list[bool]) -> int:
    best = current = 0
    for flag in flags:
        current = current + 1 if flag else 0
        best = max(best, current)
    return best


def test_the_states_say_which_steps_flew_a_held_command(stopped_controller_run: Path) -> None:
    """With the controller stopped, the simulator flew hundreds of steps on the held command,
    and the bag held the controller's late commands for some of them as if each was flown."""
    topics = cdr_by_topic(stopped_controller_run, (STATE_TOPIC, ELEVATOR_COMMAND_TOPIC))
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
def run_copy(stopped_controller_run: Path, tmp_path: Path) -> Iterator[Path]:
    """The stopped-controller run's bag in a fresh run directory with no summary."""
    run = tmp_path / "run"
    shutil.copytree(stopped_controller_run / "bag", run / "bag")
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
