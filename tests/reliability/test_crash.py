"""A crashed controller ends a recorded lockstep run.

Within the configurable ``--departure-timeout-s`` the run ends with one message, exit
code 4 (incomplete), and the recorder still finishes the bag (readable, not partial).
"""

from __future__ import annotations

import os
import signal
import subprocess
import time
from pathlib import Path

from fairsep_common.bag.reader import read_flight
from fairsep_common.exit_codes import EXIT_INCOMPLETE
from ros_harness import SCENARIO

LINEAR = "paper-3.2-linear-uncertain"


def _child(parent: int, name: str) -> int | None:
    """PID of ``parent``'s child process running the executable ``name`` (None: not yet)."""
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            ppid = int(stat.read_text().rsplit(")", 1)[1].split()[1])
            argv = (stat.parent / "cmdline").read_bytes().split(b"\0")
        except (OSError, IndexError, ValueError):
            continue
        if ppid == parent and any(Path(a.decode(errors="replace")).name == name for a in argv[:2]):
            return int(stat.parent.name)
    return None


def test_killed_controller_ends_the_recorded_run_with_one_message_and_a_finished_bag(
    tmp_path: Path,
) -> None:
    departure_timeout_s = 2.0
    scenario = subprocess.Popen(
        [
            str(SCENARIO),
            "--scenario",
            LINEAR,
            "--duration-s",
            "60",
            "--separation-time-s",
            "30",
            "--runs-dir",
            str(tmp_path),
            "--departure-timeout-s",
            str(departure_timeout_s),
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    try:
        deadline = time.monotonic() + 120.0
        flying = False
        while not flying and time.monotonic() < deadline and scenario.poll() is None:
            time.sleep(0.2)
            logs = list(tmp_path.glob("*/logs/simulator.log"))
            flying = bool(logs) and "peers discovered; starting" in logs[0].read_text()
        assert flying, "the run did not start"
        time.sleep(1.0)  # a few hundred steps into the run
        controller = _child(scenario.pid, "controller")
        assert controller is not None
        os.kill(controller, signal.SIGKILL)  # a crash: no chance to say goodbye
        output, _ = scenario.communicate(timeout=120.0)
    finally:
        if scenario.poll() is None:
            scenario.kill()
            scenario.wait()
    assert scenario.returncode == EXIT_INCOMPLETE, output
    (run,) = tmp_path.iterdir()
    simulator_log = (run / "logs" / "simulator.log").read_text()
    assert simulator_log.count("the controller has departed") == 1, simulator_log[-2000:]
    assert (run / "bag" / "metadata.yaml").is_file()  # the recorder finished the bag
    log = read_flight(run / "bag")
    assert not log.partial, log.partial_reason
    assert 0 < log.state_step.size < 60_001
