"""How fast the host lets this VM run: two readings printed by the loop benches beside the load.

On a shared VM the host can take a vCPU away (steal time) or run it slower (its caches and
memory bandwidth shared with other guests) without the guest's load average showing either,
and every loop figure then drops: the same 40 s `make run` took 17.5 s of wall time at 06:54
and 64 s at 08:03 on 2026-12-17, with 52 s of CPU time in the second. So a slow figure can be
told from a slow host:

- :func:`cpu_share`: CPU time / wall time of a busy loop (1.00: it ran the whole time; 0.7: the
  host ran something else for 30 % of it);
- :func:`work_ms`: CPU time of a fixed pure-Python workload (higher: a slower vCPU).
"""

from __future__ import annotations

import platform
import time
from pathlib import Path


def cpu_share(duration_s: float = 0.5) -> float:
    """CPU time / wall time of a pure-Python busy loop of ``duration_s`` wall time (0..1)."""
    wall_start, cpu_start = time.perf_counter(), time.process_time()
    deadline = wall_start + duration_s
    while time.perf_counter() < deadline:
        sum(range(1000))
    return (time.process_time() - cpu_start) / (time.perf_counter() - wall_start)


def work_ms(repeats: int = 3) -> float:
    """CPU time of a fixed pure-Python workload [ms], the best of ``repeats``."""
    best = float("inf")
    for _ in range(repeats):
        start = time.process_time()
        total = 0
        for i in range(200_000):
            total += i * i
        best = min(best, time.process_time() - start)
    return 1e3 * best


def cpu_model() -> str:
    """The CPU's model name from /proc/cpuinfo (Linux), else platform.processor()."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()
