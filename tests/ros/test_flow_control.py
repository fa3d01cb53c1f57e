"""Flow control between a lockstep loop and its recorder, over real DDS (docs/ros.md).

The recorder is stopped (SIGSTOP) for STALL_S in the middle of a composed lockstep run. With
flow control (the default) the loop waits for its progress and the bag holds every state and
command; without it (``recorder_window_steps:=0``) the loop flies on: a per-message recorder
(best-effort subscriptions) misses what the middleware could not buffer, what flow control
exists to prevent, while the batch path (reliable) rides out a stall of a window's steps on its own.
"""

from __future__ import annotations

import os
import re
import signal
import subprocess
import time
from pathlib import Path
from typing import Any

import pytest
import yaml
from rosgraph_msgs.msg import Clock

from fairsep_common.bag.reader import read_flight
from fairsep_common.exit_codes import EXIT_INCOMPLETE
from fairsep_common.ros.topics import (
    RECORDER_PROGRESS_TOPIC,
    STATE_TOPIC,
    recorder_progress_qos,
    stream_qos,
)
from fairsep_msgs.msg import VehicleState
from fairsep_sim.simulator_node import Phase
from ros_harness import (
    SCENARIO,
    RosTestEnv,
    descendants,
    interrupt_when_flying,
)

pytestmark = pytest.mark.ros

LINEAR = "paper-3.2-linear-uncertain"
DURATION_S = 10.0
STEPS = 10_000  # at the default 1 kHz
#: Below 1 s: Fast DDS's shared-memory transport gives up on a port whose listener has not
#: answered for ``healthy_check_timeout_ms`` (1000 by default), and a stopped recorder process
#: stops its listener thread too: a 1.5 s stall once lost the ~100 steps in flight even with
#: flow control (counted, "lost before receipt").
STALL_S = 0.6
#: Without flow control, the stall lasts as long as the loop takes to fly this many steps (at
#: the run's own speed, at most STALL_S): the default window's, what flow control lets into
#: flight. A fixed 0.6 s put 8,400 steps in flight at 14,000 steps/s and lost 1,580 states from
#: the batches (2026-12-24; at 2,500 steps/s it was 1,500 steps, and nothing was lost). Holding
#: the loop back then is what flow control is for.
UNCONTROLLED_STALL_STEPS = 2000
RATE = re.compile(r"real-time factor ([0-9.]+)")
#: Flow-control window of the stall test [steps]: about 0.1 s of the loop, far less than the stall.
STALL_WINDOW_STEPS = 100
TOTAL = re.compile(r"total: received=(\d+) written=(\d+) lost=(\d+) missed=(\d+) unseen=(\d+)")


def recorder_of(scenario_pid: int) -> int:
    """The pid of the recorder ``scenario`` started."""
    for pid in descendants(scenario_pid):
        try:
            argv = Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0")
        except OSError:
            continue
        if any(part.endswith(b"/recorder") for part in argv):
            return pid
    raise AssertionError("scenario started no recorder")


def flight_argv(
    runs: Path, gains_file: Path, *extra: str, duration_s: float = DURATION_S
) -> list[str]:
    """``scenario``'s command line for a composed lockstep run of the linear scenario."""
    return [
        str(SCENARIO), "--scenario", LINEAR, "--duration-s", str(duration_s),
        "--separation-time-s", "5", "--runs-dir", str(runs), "--gains", str(gains_file),
        "--progress-period-s", "0.2", "--layout", "composed", *extra,
    ]  # fmt: skip


def steps_per_second(process: subprocess.Popen[str]) -> float:
    """The loop's speed from ``scenario``'s next progress line (real-time factor x 1 kHz)."""
    assert process.stdout is not None
    for line in process.stdout:
        match = RATE.search(line)
        if match:
            return float(match[1]) * STEPS / DURATION_S
    raise AssertionError(f"scenario ended before its second progress line (exit {process.wait()})")


def fly_with_a_stalled_recorder(
    runs: Path, gains_file: Path, *extra: str, exit_code: int = 0, steps: int | None = None
) -> Path:
    """A composed lockstep run whose recorder stops for STALL_S once the run is flying (with
    ``steps``: for as long as the loop takes to fly that many, at most STALL_S); ``scenario``
    must exit with ``exit_code``."""

    def stall(process: subprocess.Popen[str]) -> None:
        stall_s = STALL_S if steps is None else min(STALL_S, steps / steps_per_second(process))
        recorder = recorder_of(process.pid)
        os.kill(recorder, signal.SIGSTOP)
        time.sleep(stall_s)
        os.kill(recorder, signal.SIGCONT)

    code, stdout, stderr = interrupt_when_flying(flight_argv(runs, gains_file, *extra), stall)
    assert code == exit_code, stdout[-2000:] + stderr[-2000:]
    (run,) = runs.iterdir()
    return run


def recorder_totals(run: Path) -> dict[str, int]:
    (match,) = TOTAL.findall((run / "logs" / "recorder.log").read_text())
    return dict(
        zip(("received", "written", "lost", "missed", "unseen"), map(int, match), strict=True)
    )


TOPIC_LINE = re.compile(
    r"\]: (/[\w/]+): received=(\d+) written=(\d+) lost=(\d+) missed=(\d+) unseen=(\d+)"
)


def recorder_topic_counts(run: Path) -> dict[str, dict[str, int]]:
    """The recorder's closing per-topic line of each topic: received, written, lost, ..."""
    names = ("received", "written", "lost", "missed", "unseen")
    return {
        topic: dict(zip(names, map(int, values), strict=True))
        for topic, *values in TOPIC_LINE.findall((run / "logs" / "recorder.log").read_text())
    }


def loop_of(run: Path) -> dict[str, Any]:
    summary = yaml.safe_load((run / "summary.json").read_text())
    assert summary["completed"] is True
    loop: dict[str, Any] = summary["loop"]
    return loop


def test_a_stalled_recorder_holds_the_loop_back_and_misses_nothing(
    tmp_path: Path, gains_file: Path
) -> None:
    # A window the stall outlasts: the default (2000 steps) holds more than a 0.6 s stall of a
    # 1-2 k steps/s loop, which then never has to wait (and loses nothing either).
    run = fly_with_a_stalled_recorder(
        tmp_path, gains_file, "--simulator-param", f"recorder_window_steps:={STALL_WINDOW_STEPS}"
    )
    loop = loop_of(run)
    assert loop["flow_control"] is True
    # Waits: at the start (no progress heard yet), for the stall, and (usually) after the last
    # step; the wall-time bound below is what shows the stall was waited out.
    assert loop["recorder_waits"] >= 2 and loop["recorder_timeouts"] == 0
    # The loop stood still for (nearly) the whole stall, not for one poll period.
    assert loop["recorder_wait_ms"] >= 0.6e3 * STALL_S, loop
    log = read_flight(run / "bag")
    assert log.state_step.tolist() == list(range(STEPS + 1))
    assert log.command_step.tolist() == list(range(STEPS + 1))
    totals = recorder_totals(run)
    assert totals["lost"] == totals["missed"] == totals["unseen"] == 0, totals
    window = f"flow control: at most {STALL_WINDOW_STEPS} steps ahead"
    assert window in (run / "logs" / "flight.log").read_text()


def test_without_flow_control_the_same_stall_loses_samples_per_message(
    tmp_path: Path, gains_file: Path
) -> None:
    """The per-message path (best-effort subscriptions) loses what the stall left undelivered;
    scenario says the bag is incomplete (exit 4) and by how much."""
    run = fly_with_a_stalled_recorder(
        tmp_path, gains_file, "--simulator-param", "recorder_window_steps:=0",
        "--recorder-param", "stream_source:=messages", exit_code=EXIT_INCOMPLETE,
    )  # fmt: skip
    loop = loop_of(run)
    assert loop["flow_control"] is False and loop["recorder_waits"] == 0
    totals = recorder_totals(run)
    assert totals["unseen"] > 0, totals
    states = read_flight(run / "bag").state_step.size
    assert states < STEPS + 1
    summary = yaml.safe_load((run / "summary.json").read_text())
    assert summary["states_not_recorded"] == STEPS + 1 - states


def test_without_flow_control_the_batches_ride_out_the_same_stall(
    tmp_path: Path, gains_file: Path
) -> None:
    """The batch path (reliable, ~50 deliveries/s) keeps the stall's samples in the publishers'
    histories: nothing is lost even without flow control, for a stall of as many steps as the
    default window lets into flight (longer ones need flow control)."""
    run = fly_with_a_stalled_recorder(
        tmp_path,
        gains_file,
        "--simulator-param",
        "recorder_window_steps:=0",
        steps=UNCONTROLLED_STALL_STEPS,
    )
    assert loop_of(run)["flow_control"] is False
    log = read_flight(run / "bag")
    assert log.state_step.tolist() == list(range(STEPS + 1))
    assert log.command_step.tolist() == list(range(STEPS + 1))
    # The per-step streams come in batches: none of their samples is lost. (/diagnostics, a
    # best-effort 1 Hz topic read per message, may lose one in the stall without flow control.)
    for topic, counts in recorder_topic_counts(run).items():
        if topic != "/diagnostics":
            assert counts["lost"] == counts["missed"] == counts["unseen"] == 0, (topic, counts)


def test_a_recorder_that_leaves_mid_run_releases_the_loop_at_once(
    tmp_path: Path, gains_file: Path
) -> None:
    """Stopped cleanly (SIGINT) mid-run, the recorder leaves the graph: the loop's next wait
    gives up on it at once instead of after ``recorder_timeout_s`` (5 s).

    40 s of flight: the loop must still be flying when the recorder, which goes on taking (and
    announcing) while it finishes its bag, has left (a 10 s run once ended first on a fast host).
    """
    code, stdout, stderr = interrupt_when_flying(
        flight_argv(tmp_path, gains_file, duration_s=40.0),
        lambda process: os.kill(recorder_of(process.pid), signal.SIGINT),
    )
    # The bag ends where the recorder left: scenario says so, exit 4.
    assert code == EXIT_INCOMPLETE, stdout[-2000:] + stderr[-2000:]
    assert "states flown" in stderr
    (run,) = tmp_path.iterdir()
    loop = loop_of(run)
    assert loop["recorder_timeouts"] == 1, (loop, stdout[-2000:] + stderr[-2000:])
    assert loop["recorder_wait_ms"] < 2.5e3, loop  # the timeout is 5 s
    assert "the recorder left the graph" in (run / "logs" / "flight.log").read_text()


def test_the_run_ends_only_once_the_recorder_has_the_last_state(
    ros: RosTestEnv, gains_file: Path
) -> None:
    """After the last step the loop waits for the recorder to announce the last state (so
    ``scenario`` never stops a recorder that still has states in flight), then ends.

    In one process: the controller, the simulator, and a stand-in recorder that announces every
    state it receives but the last, until the test lets it.
    """
    controller, simulator = ros.loop_nodes(gains_file, LINEAR, 0.3, 0.15)  # and the stand-in
    recorder = ros.node("recorder")  # the node whose progress the simulator trusts
    progress = recorder.create_publisher(Clock, RECORDER_PROGRESS_TOPIC, recorder_progress_qos())
    last_step = simulator.sim.n_steps
    held: list[VehicleState] = []

    def announce(state: VehicleState) -> None:
        if state.step == last_step:
            held.append(state)
        else:
            progress.publish(Clock(clock=state.header.stamp))

    recorder.create_subscription(VehicleState, STATE_TOPIC, announce, stream_qos(1000))
    ros.wait_for_publisher_match(progress)  # flow control is on only if seen at the start
    for node in (controller, simulator):
        ros.adopt(node)
    ros.spin_until(
        lambda: simulator.sim.done and simulator.phase is Phase.AWAITING_RECORDER,
        timeout_s=120.0,
        what="the last command, and the loop waiting for the recorder",
    )
    assert simulator.flow.active is True and held
    waited_from = time.monotonic()
    ros.spin_for(0.5)
    assert simulator.phase is Phase.AWAITING_RECORDER  # still: nothing else ends the wait
    released_at = time.monotonic()
    progress.publish(Clock(clock=held[0].header.stamp))
    ros.spin_until(lambda: simulator.phase is Phase.DONE, timeout_s=10.0, what="the run's end")
    assert simulator.exit_code == 0 and simulator.flow.timeouts == 0
    # The final wait began before waited_from and ended after released_at: it is counted.
    assert simulator.flow.wait_s >= released_at - waited_from
