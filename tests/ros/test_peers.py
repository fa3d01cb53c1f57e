"""Peers that find each other: separate processes pair whatever the order of discovery.

A publisher's data arrives before the graph names its node (rclpy then lists it as
``_NODE_NAMESPACE_UNKNOWN_/_NODE_NAME_UNKNOWN_``); the guards hold judgement on such a publisher
for the discovery grace instead of refusing it. Two flows that exercise the race every time:

- the README's manual flow, ``controller``, ``recorder`` and ``simulator`` started together as
  separate processes (no start delay), ten runs in a row;
- a controller crashing (SIGKILL) and restarted after the separation, four times.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Iterator, Sequence
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager
from pathlib import Path

import yaml

from fairsep_common.exit_codes import EXIT_OK
from fairsep_common.ros.topics import ELEVATOR_COMMAND_TOPIC, STATE_TOPIC
from ros_harness import INSTALL_DIR, kill_session

CONTROLLER = INSTALL_DIR / "fairsep_control" / "lib" / "fairsep_control" / "controller"
RECORDER = INSTALL_DIR / "fairsep_bringup" / "lib" / "fairsep_bringup" / "recorder"
SIMULATOR = INSTALL_DIR / "fairsep_sim" / "lib" / "fairsep_sim" / "simulator"
LINEAR = "paper-3.2-linear-uncertain"
#: What a guard logs when it refuses (or a run ends on) a peer it should have paired with.
#: Domains of the manual-flow runs: 201..232, unused by the harness (1..200).
DOMAIN_BASE, DOMAIN_SPAN = 201, 32
REPAIRED = "re-paired (peer restarted) with /controller"
REFUSALS = ("refused foreign", "a second source", "has departed", "no controller after")


class _Process:
    """A node process whose output (stdout + stderr) is collected by a thread."""

    def __init__(self, argv: Sequence[str], domain_id: int | None = None) -> None:
        env = dict(os.environ)
        if domain_id is not None:
            env["ROS_DOMAIN_ID"] = str(domain_id)
        self.process = subprocess.Popen(
            [sys.executable, *argv],
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
            start_new_session=True,
            env=env,
        )
        self.lines: list[str] = []
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()

    def _read(self) -> None:
        assert self.process.stdout is not None
        for line in self.process.stdout:
            self.lines.append(line)

    @property
    def output(self) -> str:
        return "".join(self.lines)

    def wait_for(self, text: str, timeout_s: float = 30.0, count: int = 1) -> None:
        """Wait until ``count`` lines of the output contain ``text``."""
        deadline = time.monotonic() + timeout_s
        while sum(text in line for line in self.lines) < count:
            assert self.process.poll() is None, (
                f"exited ({self.process.returncode}) before {text!r}:\n{self.output[-3000:]}"
            )
            assert time.monotonic() < deadline, (
                f"no {text!r} x {count} in {timeout_s} s:\n{self.output[-3000:]}"
            )
            time.sleep(0.02)

    def stop(self, signum: int | None = signal.SIGINT, timeout_s: float = 10.0) -> int:
        """Send ``signum`` (None: none, it was sent) and reap; SIGKILL after ``timeout_s``."""
        if self.process.poll() is None:
            if signum is not None:
                self.process.send_signal(signum)
            try:
                self.process.wait(timeout=timeout_s)
            except subprocess.TimeoutExpired:
                kill_session(self.process)
        self._reader.join(timeout=5.0)
        return self.process.returncode


@contextmanager
def _started(argv: Sequence[str], domain_id: int | None = None) -> Iterator[_Process]:
    node = _Process(argv, domain_id)
    try:
        yield node
    finally:
        kill_session(node.process)


def _controller_argv(gains_file: Path) -> list[str]:
    return [
        str(CONTROLLER),
        "--ros-args",
        "--params-file",
        str(gains_file),
        "-p",
        "use_sim_time:=true",
    ]


def _manual_flow(
    gains_file: Path, bag_dir: Path, domain_id: int | None = None
) -> tuple[int, int, int, str]:
    """One run of the README's flow; (simulator, controller, recorder exit codes, output)."""
    with (
        _started(_controller_argv(gains_file), domain_id) as controller,
        _started(
            [
                str(RECORDER),
                "--ros-args",
                "-p",
                f"output_dir:={bag_dir}",
                "-p",
                "use_sim_time:=true",
            ],
            domain_id,
        ) as recorder,
        _started(
            [
                str(SIMULATOR),
                "--ros-args",
                "-p",
                f"scenario:={LINEAR}",
                "-p",
                "min_state_subscribers:=2",
                "-p",
                "duration_s:=0.2",
                "-p",
                "separation_time_s:=0.1",
            ],
            domain_id,
        ) as simulator,
    ):
        simulator_code = simulator.process.wait(timeout=60.0)
        for node in (controller, recorder):  # both stopped at once (a Ctrl-C each)
            node.process.send_signal(signal.SIGINT)
        controller_code = controller.stop(None)
        recorder_code = recorder.stop(None)
        simulator.stop()
        output = "\n".join(
            f"--- {name}\n{node.output}"
            for name, node in (("simulator", simulator), ("controller", controller))
        )
    return simulator_code, controller_code, recorder_code, output


def test_the_readme_manual_flow_pairs_ten_runs_of_ten(gains_file: Path, tmp_path: Path) -> None:
    """Two runs at a time, each run in a domain of its own (above the harness' 1..200): a run
    mostly waits (process start-up, discovery), so the pair costs little more than one. (A
    domain per lane is not enough: whichever worker is free takes the next run.)"""
    first = DOMAIN_BASE + (2 * os.getpid()) % DOMAIN_SPAN
    domains = [DOMAIN_BASE + (first - DOMAIN_BASE + run) % DOMAIN_SPAN for run in range(10)]
    with ThreadPoolExecutor(max_workers=2) as pool:
        flown = list(
            pool.map(
                lambda run: _manual_flow(gains_file, tmp_path / f"flight{run}", domains[run]),
                range(10),
            )
        )
    failures = []
    for run, codes in enumerate(flown):
        bag_dir = tmp_path / f"flight{run}"
        output = codes[3]
        refused = [line for line in output.splitlines() if any(r in line for r in REFUSALS)]
        if codes[:3] != (EXIT_OK, EXIT_OK, EXIT_OK) or refused:
            failures.append(f"run {run}: exit codes {codes[:3]}; {refused[:3]}\n{output[-2000:]}")
            continue
        metadata = yaml.safe_load((bag_dir / "metadata.yaml").read_text())
        topics = {
            t["topic_metadata"]["name"]: t["message_count"]
            for t in metadata["rosbag2_bagfile_information"]["topics_with_message_count"]
        }
        # The simulator waits for the recorder's state subscription: every state is recorded.
        # (The recorder's match with the controller's writers is not waited for by anyone in
        # this flow: in a short flight it may record none of the commands.)
        if topics.get(STATE_TOPIC, 0) < 200:
            failures.append(f"run {run}: states recorded {topics}")
    assert not failures, f"{len(failures)} of 10 runs failed:\n" + "\n".join(failures)


def test_a_controller_restarted_four_times_after_the_separation_is_paired_every_time(
    gains_file: Path,
) -> None:
    """SIGKILL leaves the old endpoints listed (lease) and silent: the new one is re-paired."""
    simulator_argv = [
        str(SIMULATOR),
        "--ros-args",
        "-p",
        f"scenario:={LINEAR}",
        "-p",
        "duration_s:=120.0",
        "-p",
        "separation_time_s:=0.2",
        "-p",
        "command_timeout_s:=0.2",
        "-p",
        "departure_timeout_s:=60.0",  # a slow start-up under load is not what is tested here
    ]
    restarts = 4
    with _started(simulator_argv) as simulator:
        controller = _Process(_controller_argv(gains_file))
        try:
            simulator.wait_for(f"{ELEVATOR_COMMAND_TOPIC}: paired with /controller")
            for restart in range(1, restarts + 1):
                time.sleep(1.0)  # 1 s after the simulator (re-)paired with this controller
                os.kill(controller.process.pid, signal.SIGKILL)
                controller.process.wait()
                controller = _Process(_controller_argv(gains_file))
                simulator.wait_for(f"{ELEVATOR_COMMAND_TOPIC}: {REPAIRED}", count=restart)
            time.sleep(1.0)  # flying with the last controller
            assert simulator.process.poll() is None, simulator.output[-3000:]
        except AssertionError as error:
            raise AssertionError(f"{error}\n--- controller\n{controller.output[-2000:]}") from None
        finally:
            kill_session(controller.process)
        simulator.stop()
    refused = [line for line in simulator.output.splitlines() if any(r in line for r in REFUSALS)]
    assert not refused, simulator.output[-3000:]
