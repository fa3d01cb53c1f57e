"""How much of a vCPU this process gets: CPU time over wall time of a short busy loop.

On a shared VM the host can take a vCPU away (steal time) without the guest's load average
showing it, and every loop figure then drops. 1.00 means the busy loop ran the whole time; 0.7
means the host ran something else for 30 % of it. Printed by the loop benches beside the load
so that a slow figure can be told from a slow host.
"""

from __future__ import annotations

import time


def cpu_share(duration_s: float = 0.5) -> float:
    """CPU time / wall time of a pure-Python busy loop of ``duration_s`` wall time (0..1)."""
    wall_start, cpu_start = time.perf_counter(), time.process_time()
    deadline = wall_start + duration_s
    while time.perf_counter() < deadline:
        sum(range(1000))
    return (time.process_time() - cpu_start) / (time.perf_counter() - wall_start)
