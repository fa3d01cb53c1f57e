"""Speed of ``analyze`` against rosbags merely reading and deserialising the same bag.

1. Flies a run with the installed stack (default: ``separation-nonlinear``, 40 s at 1 kHz, t0 at
   20 s) through the ``scenario`` executable;
2. ``read``: a fresh Python process opens the bag with rosbags' ``AnyReader`` and deserialises
   every message of every topic (``reader.deserialize``), nothing else;
3. ``analyze``: a fresh process runs the installed ``analyze`` on the same run: read, metrics,
   V(x) and the decay check, metrics.json, report.md **and the five PNG figures** (what a user
   waits for); ``analyze --no-figures`` is timed too, for reference.

Each is run ``--repeat`` times (median wall time; interpreter start-up and imports included on
both sides). Ends with ``RESULT analysis ratio=<analyze / read> target=1.5``.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from hostcheck import cpu_model

HERE = Path(__file__).resolve().parent
INSTALL = HERE.parent / "ros2_ws" / "install"
SCENARIO = INSTALL / "fairsep_bringup" / "lib" / "fairsep_bringup" / "scenario"
ANALYZE = INSTALL / "fairsep_analysis" / "lib" / "fairsep_analysis" / "analyze"

READ_ONLY = """
import sys
from pathlib import Path
from rosbags.highlevel import AnyReader
counts = {}
with AnyReader([Path(sys.argv[1])]) as reader:
    for connection, _, raw in reader.messages():
        reader.deserialize(raw, connection.msgtype)
        counts[connection.topic] = counts.get(connection.topic, 0) + 1
print(sum(counts.values()), " ".join(f"{t}={n}" for t, n in sorted(counts.items())))
"""


def fly(runs: Path, scenario: str, duration_s: float) -> Path:
    """Fly the scenario; return the run directory."""
    result = subprocess.run(
        [str(SCENARIO), "--scenario", scenario, "--duration-s", str(duration_s),
         "--separation-time-s", str(duration_s / 2), "--runs-dir", str(runs),
         "--progress-period-s", "10"],
        capture_output=True, text=True, timeout=1800, check=False,
    )  # fmt: skip
    if result.returncode != 0:
        raise RuntimeError(f"scenario failed: {result.stderr[-2000:]}")
    (line,) = [x for x in result.stdout.splitlines() if x.startswith("run: ")]
    return Path(line.split(": ", 1)[1])


def wall(argv: list[str]) -> tuple[float, str]:
    """Wall time of one process [s] and its stdout."""
    started = time.perf_counter()
    result = subprocess.run(argv, capture_output=True, text=True, timeout=600, check=False)
    elapsed = time.perf_counter() - started
    if result.returncode != 0:
        raise RuntimeError(f"{argv[0]} failed ({result.returncode}): {result.stderr[-2000:]}")
    return elapsed, result.stdout


def main() -> None:
    """Run the benchmark and print the RESULT line."""
    cli = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    cli.add_argument("--scenario", default="separation-nonlinear")
    cli.add_argument("--duration-s", type=float, default=40.0)
    cli.add_argument("--repeat", type=int, default=3)
    cli.add_argument("--run", type=Path, help="analyse this existing run instead of flying one")
    args = cli.parse_args()
    with tempfile.TemporaryDirectory(prefix="fairsep-bench-") as scratch:
        run = args.run or fly(Path(scratch), args.scenario, args.duration_s)
        bag = run / "bag"
        size_mb = sum(p.stat().st_size for p in bag.iterdir()) / 1e6
        read_s, analyze_s, bare_s = [], [], []
        messages = ""
        out = Path(scratch) / "report"
        for _ in range(args.repeat):  # interleaved, so drifts hit both alike
            elapsed, messages = wall([sys.executable, "-c", READ_ONLY, str(bag)])
            read_s.append(elapsed)
            analyze_s.append(wall([str(ANALYZE), str(run), "--out", str(out), "--quiet"])[0])
            bare_s.append(
                wall([str(ANALYZE), str(run), "--out", str(out), "--quiet", "--no-figures"])[0]
            )
    read = statistics.median(read_s)
    full = statistics.median(analyze_s)
    bare = statistics.median(bare_s)
    print(
        f"# {time.strftime('%Y-%m-%d %H:%M %Z')}, host {platform.node()}, {cpu_model()}"
        f" x{os.cpu_count()}, Python {platform.python_version()}"
    )
    print(
        f"bag: {args.scenario if args.run is None else run}, {messages.split()[0]} messages,"
        f" {size_mb:.1f} MB; median of {args.repeat}, wall time per fresh process"
    )
    print(f"# topics: {' '.join(messages.split()[1:])}")
    print(f"rosbags read + deserialise all  {read:7.2f} s")
    print(f"analyze (with figures)          {full:7.2f} s   ratio {full / read:.2f}")
    print(f"analyze --no-figures            {bare:7.2f} s   ratio {bare / read:.2f}")
    print(f"RESULT analysis ratio={full / read:.2f} target=1.5")


if __name__ == "__main__":
    main()
