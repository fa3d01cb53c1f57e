"""Run the benches under bench/ with short settings and write docs/benchmarks.md from their output.

``make bench`` runs this. Each bench runs as its own process with the settings in ``BENCHES``
(chosen so that the whole set takes about ten minutes on a 2-core machine); its ``RESULT`` lines
are collected into one table and its own output is copied into the page below the host it ran
on (CPU model, cores, load average before and after, vCPU share, Python and numpy versions).
``--soak`` adds bench/soak.py (600 s of sim time by default, ``--soak-sim-s`` to shorten it).

Run: ``source tools/env.sh && python tools/bench_report.py [--only loop,realtime] [--soak]``.
"""

from __future__ import annotations

import argparse
import datetime
import os
import platform
import re
import subprocess
import sys
import time
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BENCH = ROOT / "bench"
sys.path.insert(0, str(BENCH))

from hostcheck import cpu_model, cpu_share, work_ms  # noqa: E402

RESULT = re.compile(r"^RESULT (\S+)(.*)$")
PROGRESS = re.compile(r"\r|\x1b\[")  # progress bars and terminal control


@dataclass(frozen=True)
class Bench:
    """One bench: its script under bench/, the short settings and what it measures."""

    name: str
    args: tuple[str, ...]
    what: str


@dataclass
class Outcome:
    """What one bench printed and how it ended."""

    bench: Bench
    returncode: int
    wall_s: float
    load_before: float
    load_after: float
    lines: list[str] = field(default_factory=list)


RECORDING_READERS = "none,remote-besteffort-keepall,inproc-besteffort-keepall"
BENCHES: tuple[Bench, ...] = (
    Bench(
        "synthesis",
        ("--solves", "10"),
        "LMI synthesis per theorem: cold build + solve, warm re-solve on the compiled path, "
        "against Clarabel's own solve time (target: warm / solver <= 3)",
    ),
    Bench(
        "physics_error",
        ("--repeats", "5"),
        "RK4 substeps of the nonlinear 40 s separation run against RK4 x 64, and the cost of "
        "one step",
    ),
    Bench(
        "profile_step",
        ("--no-processes", "--repeats", "5"),
        "where one lockstep step goes, in-process: physics, records, messages, the law [us]",
    ),
    Bench(
        "montecarlo",
        ("--runs", "40"),
        "dispersed nonlinear 40 s runs per minute in one process and on 1 and 2 Dask workers "
        "(target: 2 workers >= 1,000 runs/min)",
    ),
    Bench(
        "analysis",
        ("--duration-s", "40", "--repeat", "3"),
        "`analyze` with its figures against rosbags merely reading the same 40 s bag (the "
        "bench's default, the bag of its target; target: ratio <= 1.5)",
    ),
    Bench(
        "loop",
        ("--duration-s", "10", "--repeats", "2"),
        "lockstep steps/s of both layouts with and without the recorder, against a ping-pong "
        "ceiling measured in the same run, 10 s runs (the bench's default: the two flow-control "
        "waits of a recorded run are a smaller share of it; target: ratio >= 0.85, recording "
        "cost <= 10 %)",
    ),
    Bench(
        "realtime",
        ("--duration-s", "10", "--layout", "composed"),
        "one recorded `--mode realtime` run at 1 kHz: pacing, fresh steps, round trip "
        "(target: rtf 1.00 +- 0.01, fresh >= 0.995)",
    ),
    Bench(
        "recording",
        ("--steps", "2000", "--repeats", "2", "--work-us", "50", "--candidates", RECORDING_READERS),
        "what one more reader of the per-step topics costs their publisher (no RESULT line)",
    ),
)


def soak_bench(sim_s: float) -> Bench:
    """bench/soak.py: a long recorded lockstep run; samples lost and memory growth."""
    return Bench(
        "soak",
        ("--sim-s", f"{sim_s:g}"),
        f"{sim_s:g} s of sim time at 1 kHz, recorded: samples lost and RSS growth of the three "
        "processes (targets: 0 and <= 5 MB)",
    )


def _version(package: str) -> str:
    try:
        return metadata.version(package)
    except metadata.PackageNotFoundError:
        return "not installed"


def run_bench(bench: Bench, timeout_s: float) -> Outcome:
    """Run one bench to its end (or its timeout) and keep its output lines."""
    command = [sys.executable, str(BENCH / f"{bench.name}.py"), *bench.args]
    print(f"bench: {bench.name} {' '.join(bench.args)}", flush=True)
    load_before = os.getloadavg()[0]
    started = time.monotonic()
    try:
        done = subprocess.run(
            command, cwd=ROOT, capture_output=True, text=True, timeout=timeout_s, check=False
        )
        returncode, stdout, stderr = done.returncode, done.stdout, done.stderr
    except subprocess.TimeoutExpired as expired:
        returncode = -1
        stdout = expired.stdout.decode() if isinstance(expired.stdout, bytes) else ""
        stderr = f"timed out after {timeout_s:g} s"
    outcome = Outcome(bench, returncode, time.monotonic() - started, load_before, 0.0)
    outcome.load_after = os.getloadavg()[0]
    for line in stdout.splitlines():
        if PROGRESS.search(line) or line.startswith(("{", "[")):
            continue  # progress bars and the benches' JSON dumps
        outcome.lines.append(line.rstrip())
    if returncode != 0:
        outcome.lines += [f"(exit {returncode})", *stderr.strip().splitlines()[-5:]]
    for line in outcome.lines:
        if line.startswith("RESULT"):
            print(f"  {line}", flush=True)
    print(f"  {outcome.wall_s:.0f} s, exit {returncode}", flush=True)
    return outcome


def load_note(start: tuple[float, float, float], end: tuple[float, float, float]) -> str:
    """One sentence on how busy the machine was, from the load averages at the start and end."""
    cores = os.cpu_count() or 1
    worst = max(start[0], end[0])
    if worst <= 0.5 * cores:
        return f"The machine was quiet (1-min load average at most {worst:.1f} on {cores} cores)."
    return (
        f"**The machine was busy**: 1-min load average up to {worst:.1f} on {cores} cores,"
        " i.e. other work ran beside the benches and took CPU from them. Absolute figures"
        " (steps/s, runs/min, wall times) are low and noisy, single-repeat ratios too;"
        " regenerate the page on a quiet machine for reference figures."
    )


def render(
    outcomes: list[Outcome], host: dict[str, str], note: str, command: str, total_s: float
) -> str:
    """The benchmarks page."""
    out = [
        "# Benchmarks",
        "",
        "Measured figures of the stack, written by `make bench` (tools/bench_report.py) from the",
        "benches' own output; regenerate the page rather than edit it. Each bench lives in",
        "`bench/` and documents its method in its docstring; the short settings below trade",
        "precision for a run of about ten minutes. Every ratio is against a baseline measured in",
        "the same run, so a loaded machine lowers the absolute figures more than the ratios. The",
        "loop figures depend on the host's load; lockstep results (states, commands, peaks) do",
        "not.",
        "",
        "## Host",
        "",
        "| | |",
        "|---|---|",
        *(f"| {key} | {value} |" for key, value in host.items()),
        f"| command | `{command}` ({total_s / 60:.1f} min) |",
        "",
        note,
        "",
        "The load average counts runnable tasks (above the core count: others waited for a CPU).",
        "The vCPU share is CPU time / wall time of a busy loop (below 1: the hypervisor ran",
        "something else); the fixed workload is CPU time of a fixed pure-Python loop (higher: a",
        "slower vCPU), bench/hostcheck.py.",
        "",
        "## Results",
        "",
        "| bench | RESULT | wall [s] | load before / after |",
        "|---|---|---|---|",
    ]
    for outcome in outcomes:
        results = [line for line in outcome.lines if RESULT.match(line)]
        summary = "<br>".join(f"`{line[len('RESULT ') :]}`" for line in results) or (
            "–" if outcome.returncode == 0 else f"failed (exit {outcome.returncode})"
        )
        out.append(
            f"| [{outcome.bench.name}](#{outcome.bench.name}) | {summary} | "
            f"{outcome.wall_s:.0f} | {outcome.load_before:.2f} / {outcome.load_after:.2f} |"
        )
    for outcome in outcomes:
        bench = outcome.bench
        out += [
            "",
            f"## {bench.name}",
            "",
            f"{bench.what[0].upper()}{bench.what[1:]}. `python bench/{bench.name}.py"
            f" {' '.join(bench.args)}`:",
            "",
            "```",
            *outcome.lines,
            "```",
        ]
    return "\n".join(out) + "\n"


def main() -> int:
    """Run the benches, write the page, print where it is."""
    cli = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    cli.add_argument("--out", type=Path, default=ROOT / "docs" / "benchmarks.md")
    cli.add_argument("--only", help="comma-separated bench names (default: all but soak)")
    cli.add_argument("--soak", action="store_true", help="also bench/soak.py")
    cli.add_argument("--soak-sim-s", type=float, default=600.0, help="sim time of the soak [s]")
    cli.add_argument("--timeout-s", type=float, default=900.0, help="per bench (soak: + sim time)")
    args = cli.parse_args()
    benches = list(BENCHES)
    if args.soak:
        benches.append(soak_bench(args.soak_sim_s))
    if args.only:
        wanted = set(args.only.split(","))
        unknown = wanted - {bench.name for bench in [*BENCHES, soak_bench(0)]}
        if unknown:
            print(f"bench_report: unknown bench {', '.join(sorted(unknown))}", file=sys.stderr)
            return 2
        benches = [
            bench for bench in [*BENCHES, soak_bench(args.soak_sim_s)] if bench.name in wanted
        ]
    started = time.monotonic()
    load = os.getloadavg()
    share, work = cpu_share(), work_ms()
    outcomes = []
    for bench in benches:
        timeout = args.timeout_s + (2 * args.soak_sim_s if bench.name == "soak" else 0.0)
        outcomes.append(run_bench(bench, timeout))
    total_s = time.monotonic() - started
    load_end = os.getloadavg()
    host = {
        "date": datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M UTC"),
        "CPU": f"{cpu_model()}, {os.cpu_count()} logical cores",
        "load average (1/5/15 min) at the start": " / ".join(f"{x:.2f}" for x in load),
        "load average (1/5/15 min) at the end": " / ".join(f"{x:.2f}" for x in load_end),
        "vCPU share, fixed workload at the start": f"{share:.2f}, {work:.1f} ms",
        "software": (
            f"Python {platform.python_version()}, numpy {_version('numpy')}, "
            f"numba {_version('numba')}, cvxpy {_version('cvxpy')}, "
            f"clarabel {_version('clarabel')}, {platform.system()} {platform.release()}"
        ),
    }
    command = "make bench" + (
        " BENCH_ARGS='" + " ".join(sys.argv[1:]) + "'" if sys.argv[1:] else ""
    )
    args.out.write_text(
        render(outcomes, host, load_note(load, load_end), command, total_s), encoding="utf-8"
    )
    print(f"bench: {len(outcomes)} benches in {total_s / 60:.1f} min -> {args.out}")
    return 0 if all(outcome.returncode == 0 for outcome in outcomes) else 1


if __name__ == "__main__":
    sys.exit(main())
