"""Soak: a long lockstep run at 1 kHz with the recorder; nothing lost, memory flat.

Flies ``scenario`` (simulator, controller and recorder as three processes) for ``--sim-s`` of
sim time (default 600 s = 10 min, 600,000 steps) and samples each process's resident set size
(``/proc/<pid>/status`` VmRSS) every ``--sample-period-s`` of wall time. The growth is measured
from the first sample after the warm-up (``--warmup-fraction`` of the run's sim time, when the
imports, the numba kernels and the DDS history buffers are in place) to the last sample before
the run ends, summed over the three processes (a process whose RSS fell counts 0: a shrink
elsewhere does not hide a leak).

``lost`` counts everything that did not reach the bag: the recorder's ``lost`` (received, not
written), ``missed`` (reported lost by the middleware) and ``unseen`` (sequence gaps: published,
never received), plus state and command messages short of the number of steps flown.

Ends with ``RESULT soak lost=<n> rss_growth_mb=<x>`` (targets: 0 and <= 5 MB).
"""

from __future__ import annotations

import argparse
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
ROLES = ("simulator", "controller", "recorder")
TOTAL = re.compile(r"total: received=(\d+) written=(\d+) lost=(\d+) missed=(\d+) unseen=(\d+)")
PROGRESS = re.compile(r"t = +([0-9.]+) s +step (\d+)/(\d+)")


def _children(pid: int) -> dict[str, int]:
    """The scenario's child processes by role (their command line names the executable)."""
    found: dict[str, int] = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
            if int(fields[1]) != pid:
                continue
            child = int(stat.parent.name)
            argv = (stat.parent / "cmdline").read_bytes().split(b"\0")
        except (OSError, IndexError, ValueError):
            continue
        for role in ROLES:
            if any(Path(arg.decode(errors="replace")).name == role for arg in argv[:2]):
                found[role] = child
    return found


def _rss_kib(pid: int) -> int | None:
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    except OSError:
        return None
    return None


def _sim_time_s(run_root: Path) -> float:
    """Sim time of the newest progress line of the running simulator (0 before the first)."""
    logs = sorted(run_root.glob("*/logs/simulator.log"))
    if not logs:
        return 0.0
    matches = PROGRESS.findall(logs[-1].read_text(errors="replace"))
    return float(matches[-1][0]) if matches else 0.0


def soak(sim_s: float, scenario: str, sample_period_s: float, warmup_fraction: float) -> int:
    """Run the soak; print the per-process figures and the RESULT line; return an exit code."""
    with tempfile.TemporaryDirectory(prefix="fairsep-soak-") as tmp:
        runs = Path(tmp)
        command = [
            str(SCENARIO),
            "--scenario",
            scenario,
            "--duration-s",
            str(sim_s),
            "--separation-time-s",
            str(sim_s / 2),
            "--runs-dir",
            str(runs),
            "--progress-period-s",
            "2",
        ]
        started = time.monotonic()
        process = subprocess.Popen(
            command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True
        )
        baseline: dict[str, int] = {}
        last: dict[str, int] = {}
        pids: dict[str, int] = {}
        while process.poll() is None:
            time.sleep(sample_period_s)
            pids = pids if len(pids) == len(ROLES) else _children(process.pid)
            sample = {role: rss for role, pid in pids.items() if (rss := _rss_kib(pid))}
            if len(sample) < len(ROLES):
                continue
            if not baseline and _sim_time_s(runs) >= warmup_fraction * sim_s:
                baseline = dict(sample)
            if baseline:
                last = sample
        output = process.stdout.read() if process.stdout else ""
        wall_s = time.monotonic() - started
        logs = sorted(runs.glob("*/logs"))
        recorder_log = (logs[-1] / "recorder.log").read_text() if logs else ""
        totals = TOTAL.findall(recorder_log)
        counts = {
            topic: int(written)
            for topic, written in re.findall(
                r"(/fairsep/\S+): received=\d+ written=(\d+)", recorder_log
            )
        }
    if process.returncode != 0 or not totals or not baseline:
        print(output[-3000:])
        print(
            f"soak: scenario exit {process.returncode}; recorder total line found: "
            f"{bool(totals)}; RSS baseline taken: {bool(baseline)}",
            file=sys.stderr,
        )
        return 1
    _received, _written, lost, missed, unseen = (int(v) for v in totals[-1])
    steps = round(sim_s * 1000.0) + 1
    short = sum(
        max(steps - counts.get(topic, 0), 0)
        for topic in ("/fairsep/state", "/fairsep/elevator_cmd")
    )
    total_lost = lost + missed + unseen + short
    growth_kib = {role: last[role] - baseline[role] for role in ROLES}
    print(
        f"machine: {time.strftime('%Y-%m-%d %H:%M')} ({sys.platform}); scenario {scenario},"
        f" {sim_s:g} s sim at 1 kHz ({steps} steps) in {wall_s:.0f} s wall"
    )
    for role in ROLES:
        print(
            f"  {role:<10} RSS {baseline[role] / 1024:8.1f} MB after warm-up ->"
            f" {last[role] / 1024:8.1f} MB at the end ({growth_kib[role] / 1024:+.2f} MB)"
        )
    print(
        f"  recorder: lost={lost} missed={missed} unseen={unseen}; states/commands short of"
        f" the steps flown: {short}"
    )
    # A process that shrinks does not offset another that grows: only growth counts.
    growth_mb = sum(max(kib, 0) for kib in growth_kib.values()) / 1024
    print(f"RESULT soak lost={total_lost} rss_growth_mb={growth_mb:.2f}")
    return 0


def main() -> None:
    """Parse the options and run the soak."""
    cli = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    cli.add_argument("--sim-s", type=float, default=600.0, help="sim time to fly [s]")
    cli.add_argument("--scenario", default="paper-3.2-linear-uncertain")
    cli.add_argument("--sample-period-s", type=float, default=1.0, help="RSS sampling [s]")
    cli.add_argument(
        "--warmup-fraction", type=float, default=0.1, help="share of the run before the baseline"
    )
    args = cli.parse_args()
    if not (args.sim_s > 0 and 0.0 <= args.warmup_fraction < 1.0 and args.sample_period_s > 0):
        cli.error("--sim-s and --sample-period-s must be > 0, --warmup-fraction in [0, 1)")
    sys.exit(soak(args.sim_s, args.scenario, args.sample_period_s, args.warmup_fraction))


if __name__ == "__main__":
    main()
