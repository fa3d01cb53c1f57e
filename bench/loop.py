"""Lockstep loop speed against the bare DDS ping-pong ceiling, all measured in this run.

1. ceiling: bench/pingpong.py, two processes, reliable depth-1 std_msgs/Float64 round trips/s;
2. the lockstep loop (simulator + controller processes, ``scenario --no-record``) in steps/s;
3. the same with the recorder.

Ends with ``RESULT loop ratio=<lockstep with recorder / ceiling> target=0.85`` and prints the
recording cost (1 - with/without). Steps/s of a run = simulated steps / wall time of the loop, as
the simulator reports it (real-time factor x control rate).
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
SCENARIO = (
    HERE.parent / "ros2_ws" / "install" / "fairsep_bringup" / "lib" / "fairsep_bringup" / "scenario"
)


def ceiling(round_trips: int) -> float:
    """Round trips/s of the bare ping-pong between two processes."""
    echo = subprocess.Popen(
        [sys.executable, str(HERE / "pingpong.py"), "echo"], stdout=subprocess.PIPE, text=True
    )
    try:
        assert echo.stdout is not None
        echo.stdout.readline()  # READY
        out = subprocess.run(
            [sys.executable, str(HERE / "pingpong.py"), "ping", str(round_trips)],
            capture_output=True,
            text=True,
            check=True,
            timeout=300,
        ).stdout
    finally:
        echo.terminate()
        echo.wait(timeout=10)
    match = re.search(r"ROUNDTRIPS_PER_S ([0-9.]+)", out)
    if not match:
        raise RuntimeError(f"ping-pong printed no rate: {out!r}")
    return float(match[1])


def loop_rate(duration_s: float, record: bool, scenario: str, runs_dir: Path) -> float:
    """Steps/s of the lockstep loop run through the ``scenario`` executable."""
    command = [
        str(SCENARIO),
        "--scenario",
        scenario,
        "--duration-s",
        str(duration_s),
        "--separation-time-s",
        str(duration_s / 2),
        "--runs-dir",
        str(runs_dir),
        "--progress-period-s",
        "100",
    ]
    if not record:
        command.append("--no-record")
    result = subprocess.run(command, capture_output=True, text=True, timeout=900, check=False)
    if result.returncode != 0:
        raise RuntimeError(f"scenario failed ({result.returncode}):\n{result.stderr[-2000:]}")
    logs = sorted(runs_dir.glob("*/logs/simulator.log"), key=lambda p: p.stat().st_mtime)
    text = logs[-1].read_text()
    match = re.search(r"done: (\d+) steps, sim [0-9.]+ s in ([0-9.]+) s wall", text)
    if not match:
        raise RuntimeError(f"simulator log has no 'done' line: {logs[-1]}")
    return int(match[1]) / float(match[2])


def main() -> None:
    """Measure and print the ratios."""
    cli = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    cli.add_argument("--duration-s", type=float, default=10.0, help="sim time per loop run")
    cli.add_argument("--round-trips", type=int, default=10000)
    cli.add_argument("--scenario", default="separation-nonlinear")
    cli.add_argument("--repeats", type=int, default=2, help="best of N for each measurement")
    cli.add_argument(
        "--domain-id", type=int, default=10 + os.getpid() % 90, help="ROS domain of the runs"
    )
    args = cli.parse_args()
    os.environ["ROS_DOMAIN_ID"] = str(args.domain_id)  # ping-pong and scenario inherit it
    load_before = os.getloadavg()[0]
    with tempfile.TemporaryDirectory(prefix="fairsep-bench-") as tmp:
        runs = Path(tmp)
        results: dict[str, float] = {"ceiling": 0.0, "lockstep": 0.0, "lockstep_recorded": 0.0}
        for _ in range(args.repeats):  # interleaved, so drift hits all three alike
            results["ceiling"] = max(results["ceiling"], ceiling(args.round_trips))
            results["lockstep"] = max(
                results["lockstep"], loop_rate(args.duration_s, False, args.scenario, runs)
            )
            results["lockstep_recorded"] = max(
                results["lockstep_recorded"], loop_rate(args.duration_s, True, args.scenario, runs)
            )
    print(
        f"machine: {time.strftime('%Y-%m-%d %H:%M')} UTC ({sys.platform}, {os.cpu_count()} CPUs,"
        f" load average {load_before:.2f} before, {os.getloadavg()[0]:.2f} after),"
        f" scenario {args.scenario}"
    )
    print(f"ceiling (bare ping-pong)      {results['ceiling']:9.1f} round trips/s")
    print(f"lockstep, no recorder         {results['lockstep']:9.1f} steps/s")
    print(f"lockstep, with recorder       {results['lockstep_recorded']:9.1f} steps/s")
    cost = 1.0 - results["lockstep_recorded"] / results["lockstep"]
    print(f"recording cost                {100 * cost:9.1f} % (target <= 10 %)")
    print(json.dumps(results))
    ratio = results["lockstep_recorded"] / results["ceiling"]
    print(f"RESULT loop ratio={ratio:.3f} target=0.85")


if __name__ == "__main__":
    main()
