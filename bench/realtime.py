"""Real time that holds: one recorded ``--mode realtime`` run at 1 kHz, its pacing and freshness.

Flies ``scenario --mode realtime`` (``--layout processes``: simulator, controller, recorder as
processes; ``--layout composed``: simulator and controller in one flight process, the recorder
in another; 60 s of sim time by default, separation at half time) and reads the run's
``summary.json``:

* ``rtf``: the simulator's real-time factor (sim time / wall time of the loop), target 1.00 ± 0.01;
* ``fresh``: share of the steps flown with the command computed from their own state (the rest
  were flown with the previous command: late), target >= 0.995;
* (``--realtime-priority N``: simulator and controller under SCHED_FIFO at N; default 0,
  normal scheduling: see docs/ros.md, "Realtime")
* ``p99_ms``: 99th percentile of the round trip in the simulator (state published -> its
  command received), which must stay under one control period for a step to be fresh; the
  state->command latency from the bag's publish stamps is printed beside it.

Ends with ``RESULT realtime fresh=<share> rtf=<x> p99_ms=<y>``. A bench, not a timed test: the
figures depend on the machine's load, which is printed.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from hostcheck import cpu_share, work_ms

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
SCENARIO = ROOT / "ros2_ws" / "install" / "fairsep_bringup" / "lib" / "fairsep_bringup" / "scenario"
GAINS = ROOT / "runs" / "gains" / "default.yaml"


def main() -> int:
    """Fly the run and print the figures."""
    cli = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    cli.add_argument("--duration-s", type=float, default=60.0, help="sim time of the run")
    cli.add_argument("--control-rate-hz", type=float, default=1000.0)
    cli.add_argument("--scenario", default="separation-nonlinear")
    cli.add_argument("--no-record", action="store_true", help="without the recorder")
    cli.add_argument(
        "--layout",
        choices=("processes", "composed"),
        default="processes",
        help="scenario --layout: simulator and controller as two processes, or in one",
    )
    cli.add_argument(
        "--realtime-priority",
        type=int,
        default=0,
        help="SCHED_FIFO priority of simulator and controller (scenario --realtime-priority;"
        " 0 = normal scheduling)",
    )
    cli.add_argument("--domain-id", type=int, default=10 + os.getpid() % 90)
    cli.add_argument("--runs-dir", type=Path, help="keep the run here (default: a temporary one)")
    args = cli.parse_args()
    load_before = os.getloadavg()
    share_before, work_before = cpu_share(), work_ms()
    with tempfile.TemporaryDirectory(prefix="fairsep-realtime-") as scratch:
        tmp = str(args.runs_dir or scratch)
        command = [
            str(SCENARIO), "--scenario", args.scenario, "--mode", "realtime",
            "--duration-s", str(args.duration_s), "--separation-time-s", str(args.duration_s / 2),
            "--control-rate-hz", str(args.control_rate_hz), "--runs-dir", tmp,
            "--progress-period-s", "100", "--domain-id", str(args.domain_id),
            "--realtime-priority", str(args.realtime_priority), "--layout", args.layout,
        ]  # fmt: skip
        if GAINS.is_file():
            command += ["--gains", str(GAINS)]
        started = time.monotonic()
        result = subprocess.run(command, capture_output=True, text=True, check=False)
        wall_s = time.monotonic() - started
        if result.returncode != 0:
            print(result.stdout[-2000:], result.stderr[-2000:], file=sys.stderr)
            return result.returncode
        if args.no_record:
            print("realtime.py: --no-record writes no summary.json; see the simulator log")
            return 0
        summary_path = max(Path(tmp).glob("*/summary.json"), key=lambda p: p.stat().st_mtime)
        summary = json.loads(summary_path.read_text())
    loop = summary["loop"]
    trip = loop["round_trip_ms"]
    latency = summary["state_to_command_latency_ms"]
    load_after = os.getloadavg()
    share_after, work_after = cpu_share(), work_ms()
    print(
        f"machine: {time.strftime('%Y-%m-%d %H:%M')} UTC, load average {load_before[0]:.2f} before,"
        f" {load_after[0]:.2f} after ({os.cpu_count()} CPUs); scenario {args.scenario},"
        f" {args.duration_s:g} s at {args.control_rate_hz:g} Hz, layout {args.layout}, recorded,"
        f" realtime priority"
        f" {args.realtime_priority}; {wall_s:.1f} s wall"
    )
    print(
        f"vCPU share of a busy loop {share_before:.2f} before, {share_after:.2f} after"
        " (CPU time / wall time; below 1 the host took the vCPU away); fixed workload"
        f" {work_before:.1f} ms before, {work_after:.1f} ms after (CPU time; higher: a slower"
        " vCPU)"
    )
    steps = trip["steps"]
    print(
        f"steps answered {steps}; late (previous command) {loop['late_steps']};"
        f" states published > half a period behind schedule {loop['states_behind_schedule']}"
        f" (worst {loop['max_behind_schedule_ms']:.3f} ms), schedule moved on by"
        f" {loop['schedule_slipped_ms']:.1f} ms"
    )
    print(
        f"round trip in the simulator: p50 {trip['p50']:.3f} ms, p99 {trip['p99']:.3f} ms,"
        f" max {trip['max']:.3f} ms; state->command (bag): p50 {latency['p50_ms']:.3f} ms,"
        f" p99 {latency['p99_ms']:.3f} ms, max {latency['max_ms']:.3f} ms"
    )
    print(
        f"separation peak |omega_z| after the switch:"
        f" {summary['after_switch']['peak_abs_omega_z_rad_s']:.6f} rad/s"
    )
    print(
        f"RESULT realtime fresh={loop['fresh_share']:.4f} rtf={summary['real_time_factor']:.4f}"
        f" p99_ms={trip['p99']:.3f} layout={args.layout}"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
