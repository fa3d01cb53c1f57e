"""Lockstep loop speed of both layouts, each against its own ping-pong ceiling, all in this run.

Processes layout (simulator and controller as two processes, ``scenario --layout processes``):
1. ceiling: bench/pingpong.py, two processes, reliable depth-1 std_msgs/Float64 round trips/s;
2. the lockstep loop without the recorder (``--no-record``), in steps/s;
3. the same with the recorder taking the per-step streams from the nodes' record batches (the
   default, ``stream_source:=batch``);
4. the same with the recorder subscribed to every per-step topic, one delivery per sample (the
   per-message path, ``stream_source:=messages``).

Composed layout (both nodes in one ``flight`` process, ``scenario --layout composed``):
5. ceiling: bench/pingpong.py inproc, two nodes in one process, the same messages, take-based
   in one thread as the composed hot loop is;
6., 7. and 8. the lockstep loop without the recorder, with it (batches), with it (per message).

Ends with RESULT lines: per layout the loop with the (default) recorder over its own ceiling,
and the recording cost (1 - with/without, batches) against its target::

    RESULT loop ratio=<processes, recorded / two-process ceiling> target=0.85 layout=processes
    RESULT loop_composed ratio=<composed, recorded / in-process ceiling> target=0.85 layout=composed
    RESULT recording_cost ratio=<processes> target=0.10 layout=processes
    RESULT recording_cost_composed ratio=<composed> target=0.10 layout=composed

and prints both paths' recording cost. Steps/s of a run = simulated steps / wall time of the
loop, as the simulator reports it (real-time factor x control rate).
"""

from __future__ import annotations

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

from hostcheck import cpu_share, work_ms

HERE = Path(__file__).resolve().parent
SCENARIO = (
    HERE.parent / "ros2_ws" / "install" / "fairsep_bringup" / "lib" / "fairsep_bringup" / "scenario"
)


#: Recorder parameters of the per-message path (one subscription and delivery per sample).
PER_MESSAGE = ("--recorder-param", "stream_source:=messages")


def inproc_ceiling(round_trips: int) -> float:
    """Round trips/s of the bare ping-pong between two nodes of one process, one thread."""
    out = subprocess.run(
        [sys.executable, str(HERE / "pingpong.py"), "inproc", str(round_trips)],
        capture_output=True,
        text=True,
        check=True,
        timeout=300,
    ).stdout
    match = re.search(r"ROUNDTRIPS_PER_S ([0-9.]+)", out)
    if not match:
        raise RuntimeError(f"in-process ping-pong printed no rate: {out!r}")
    return float(match[1])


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


def loop_rate(
    duration_s: float,
    record: bool,
    scenario: str,
    runs_dir: Path,
    layout: str = "processes",
    *,
    extra: tuple[str, ...] = (),
) -> float:
    """Steps/s of the lockstep loop run through the ``scenario`` executable (``extra``: more
    of its arguments)."""
    command = [
        str(SCENARIO),
        "--layout",
        layout,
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
    command += extra
    if not record:
        command.append("--no-record")
    result = subprocess.run(command, capture_output=True, text=True, timeout=900, check=False)
    if result.returncode != 0:
        raise RuntimeError(f"scenario failed ({result.returncode}):\n{result.stderr[-2000:]}")
    log_name = "flight.log" if layout == "composed" else "simulator.log"
    logs = sorted(runs_dir.glob(f"*/logs/{log_name}"), key=lambda p: p.stat().st_mtime)
    text = logs[-1].read_text()
    match = re.search(r"done: (\d+) steps, sim [0-9.]+ s in ([0-9.]+) s wall", text)
    if not match:
        raise RuntimeError(f"simulator log has no 'done' line: {logs[-1]}")
    return int(match[1]) / float(match[2])


def paired_cost(runs_of: dict[str, list[float]], recorded: str, baseline: str) -> float:
    """1 - recorded / baseline steps/s of each repeat, the median over the repeats: less at the
    mercy of one lucky baseline run than the best-of ratio (the RESULT), which a host whose
    runs spread by tens of percent decides (docs/recording.md)."""
    pairs = zip(runs_of[recorded], runs_of[baseline], strict=True)
    return statistics.median(1.0 - rate / base for rate, base in pairs)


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
    cli.add_argument(
        "--scenario-arg",
        action="append",
        default=[],
        help="one more argument for every loop run's scenario (repeat it), e.g."
        " --scenario-arg=--recorder-param --scenario-arg=poll_period_s:=0.02",
    )
    args = cli.parse_args()
    extra = tuple(args.scenario_arg)
    os.environ["ROS_DOMAIN_ID"] = str(args.domain_id)  # ping-pong and scenario inherit it
    load_before = os.getloadavg()[0]
    share_before, work_before = cpu_share(), work_ms()
    with tempfile.TemporaryDirectory(prefix="fairsep-bench-") as tmp:
        runs = Path(tmp)
        measurements: dict[str, Callable[[], float]] = {
            "ceiling": lambda: ceiling(args.round_trips),
            "lockstep": lambda: loop_rate(
                args.duration_s, False, args.scenario, runs, "processes", extra=extra
            ),
            "lockstep_recorded": lambda: loop_rate(
                args.duration_s, True, args.scenario, runs, "processes", extra=extra
            ),
            "lockstep_recorded_messages": lambda: loop_rate(
                args.duration_s, True, args.scenario, runs, "processes", extra=extra + PER_MESSAGE
            ),
            "ceiling_inproc": lambda: inproc_ceiling(args.round_trips),
            "composed": lambda: loop_rate(
                args.duration_s, False, args.scenario, runs, "composed", extra=extra
            ),
            "composed_recorded": lambda: loop_rate(
                args.duration_s, True, args.scenario, runs, "composed", extra=extra
            ),
            "composed_recorded_messages": lambda: loop_rate(
                args.duration_s, True, args.scenario, runs, "composed", extra=extra + PER_MESSAGE
            ),
        }
        runs_of: dict[str, list[float]] = {name: [] for name in measurements}
        for _ in range(args.repeats):  # interleaved, so drift hits all eight alike
            for name, measure in measurements.items():
                runs_of[name].append(measure())
        results = {name: max(rates) for name, rates in runs_of.items()}
    print(
        f"machine: {time.strftime('%Y-%m-%d %H:%M')} UTC ({sys.platform}, {os.cpu_count()} CPUs,"
        f" load average {load_before:.2f} before, {os.getloadavg()[0]:.2f} after),"
        f" scenario {args.scenario}"
    )
    print(
        f"vCPU share of a busy loop {share_before:.2f} before, {cpu_share():.2f} after"
        " (CPU time / wall time; below 1 the host took the vCPU away: every figure drops);"
        f" fixed workload {work_before:.1f} ms before, {work_ms():.1f} ms after (CPU time;"
        " higher: a slower vCPU)"
    )
    print("layout processes (simulator, controller: two processes)")
    print(f"  ceiling (two-process ping-pong)  {results['ceiling']:9.1f} round trips/s")
    print(f"  lockstep, no recorder            {results['lockstep']:9.1f} steps/s")
    print(
        f"  lockstep, with recorder          {results['lockstep_recorded']:9.1f} steps/s (batches)"
    )
    print(
        f"  lockstep, with recorder          {results['lockstep_recorded_messages']:9.1f} steps/s"
        " (per message)"
    )
    cost = 1.0 - results["lockstep_recorded"] / results["lockstep"]
    cost_messages = 1.0 - results["lockstep_recorded_messages"] / results["lockstep"]
    print(f"  recording cost, batches          {100 * cost:9.1f} % (target <= 10 %)")
    print(f"  recording cost, per message      {100 * cost_messages:9.1f} %")
    print(
        "  recording cost, batches, median over the repeats of each repeat's own pair"
        f" {100 * paired_cost(runs_of, 'lockstep_recorded', 'lockstep'):.1f} %"
    )
    print("layout composed (simulator + controller in one flight process)")
    print(f"  ceiling (in-process ping-pong)   {results['ceiling_inproc']:9.1f} round trips/s")
    print(f"  lockstep, no recorder            {results['composed']:9.1f} steps/s")
    print(
        f"  lockstep, with recorder          {results['composed_recorded']:9.1f} steps/s (batches)"
    )
    print(
        f"  lockstep, with recorder          {results['composed_recorded_messages']:9.1f} steps/s"
        " (per message)"
    )
    cost_composed = 1.0 - results["composed_recorded"] / results["composed"]
    cost_composed_messages = 1.0 - results["composed_recorded_messages"] / results["composed"]
    print(f"  recording cost, batches          {100 * cost_composed:9.1f} % (target <= 10 %)")
    print(f"  recording cost, per message      {100 * cost_composed_messages:9.1f} %")
    print(
        "  recording cost, batches, median over the repeats of each repeat's own pair"
        f" {100 * paired_cost(runs_of, 'composed_recorded', 'composed'):.1f} %"
    )
    speedup = results["composed_recorded"] / results["lockstep_recorded"]
    print(f"composed / processes, recorded     {speedup:9.2f} x")
    print(json.dumps(results))
    ratio = results["lockstep_recorded"] / results["ceiling"]
    print(f"RESULT loop ratio={ratio:.3f} target=0.85 layout=processes")
    ratio_composed = results["composed_recorded"] / results["ceiling_inproc"]
    print(f"RESULT loop_composed ratio={ratio_composed:.3f} target=0.85 layout=composed")
    print(f"RESULT recording_cost ratio={cost:.3f} target=0.10 layout=processes")
    print(f"RESULT recording_cost_composed ratio={cost_composed:.3f} target=0.10 layout=composed")


if __name__ == "__main__":
    main()
