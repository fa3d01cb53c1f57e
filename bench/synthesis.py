"""LMI synthesis speed: the warm (compiled DPP) path against Clarabel's own solve time.

For every theorem, in this one run:

1. cold: build the cvxpy problem, compile it (affine parameter -> Clarabel data map) and solve
   once, wall time;
2. warm: re-solve with new parameter values and nothing rebuilt -- a (d, r) sweep for the pole
   region theorems, a sweep over flight conditions (dynamic pressure scaling of A_j, B_j, the gain
   scheduling use) for theorems 1 and 3 -- median wall time per solve, from setting the values
   to having W and Z_j;
3. solver: Clarabel's own reported solve time, median over the same warm runs;
4. for reference, cvxpy's own DPP re-solve (``Problem.solve`` with parameters) per solve.

Ends with ``RESULT synthesis ratio=<warm/solver, worst theorem> target=3``.
Run: ``PYTHONPATH=ros2_ws/src/fairsep_control .venv/bin/python bench/synthesis.py``.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import time
from dataclasses import replace
from importlib import metadata
from typing import Any, cast

import numpy as np
from hostcheck import cpu_model

from fairsep_common.design import Disk
from fairsep_common.plant import SwitchedPlant, load_plant
from fairsep_control.core.synthesis import SynthesisProblem

CASES: list[tuple[str, str, Disk | None]] = [
    ("1", "paper-3.1", None),
    ("2", "paper-3.1", Disk(0.5, 2.0)),
    ("3", "paper-3.2", None),
    ("4", "paper-3.2", Disk(0.5, 2.0)),
    ("4-corrected", "paper-3.2", Disk(0.5, 2.0)),
]


def scaled_plant(plant: SwitchedPlant, factor: float) -> SwitchedPlant:
    """The plant at another dynamic pressure: aerodynamic rows scale with q (a1..a5 ~ q)."""
    modes = []
    for mode in plant.modes:
        A = mode.A.copy()
        A[0, :] *= factor
        A[1, 1] *= factor
        modes.append(replace(mode, A=A, B=mode.B * factor))
    return replace(plant, modes=tuple(modes))


def run_case(theorem: str, plant_name: str, disk: Disk | None, solves: int) -> dict[str, float]:
    """Cold, warm and solver times of one theorem (seconds)."""
    plant = load_plant(plant_name)
    start = time.perf_counter()
    problem = SynthesisProblem(plant, theorem)
    first = problem.solve(disk=disk, beta=disk.d if disk and problem.has_beta else 0.0)
    cold = time.perf_counter() - start
    feasible = first.W is not None  # theorem 4 as printed is infeasible; its solves still count
    warm: list[float] = []
    solver: list[float] = []
    values: list[tuple[SwitchedPlant | None, Disk | None]] = []
    for k in range(solves):
        if disk is not None:
            values.append((None, Disk(disk.d * (0.8 + 0.4 * (k % 5) / 4), disk.r + 0.1 * k)))
        else:
            values.append((scaled_plant(plant, 0.8 + 0.4 * k / max(solves - 1, 1)), None))
    for new_plant, new_disk in values:
        begin = time.perf_counter()
        result = problem.solve(
            plant=new_plant,
            disk=new_disk,
            beta=new_disk.d if new_disk and problem.has_beta else 0.0,
        )
        warm.append(time.perf_counter() - begin)
        solver.append(result.solve_time_s)
    # cvxpy's own DPP re-solve of the same problem, for reference.
    cvxpy_times = []
    for _ in range(min(solves, 10)):
        begin = time.perf_counter()
        cast(Any, problem.problem).solve(solver="CLARABEL")
        cvxpy_times.append(time.perf_counter() - begin)
    return {
        "cold": cold,
        "compile": problem.compile_time_s,
        "warm": statistics.median(warm),
        "solver": statistics.median(solver),
        "cvxpy": statistics.median(cvxpy_times),
        "feasible": float(feasible),
    }


def main() -> None:
    """Print the table and the RESULT line."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--solves", type=int, default=40, help="warm solves per theorem")
    args = parser.parse_args()
    print(
        f"# {time.strftime('%Y-%m-%d %H:%M %Z')}, host {platform.node()}, {cpu_model()} "
        f"x{os.cpu_count()}, Python {platform.python_version()}, numpy {np.__version__}, "
        f"clarabel {metadata.version('clarabel')}, cvxpy {metadata.version('cvxpy')}"
    )
    print(
        f"{'theorem':<12} {'cold ms':>8} {'compile ms':>10} {'warm ms':>8} {'solver ms':>9} "
        f"{'warm/solver':>11} {'cvxpy ms':>9}"
    )
    worst = ("", 0.0)
    for theorem, plant_name, disk in CASES:
        t = run_case(theorem, plant_name, disk, args.solves)
        ratio = t["warm"] / t["solver"]
        if ratio > worst[1]:
            worst = (theorem, ratio)
        print(
            f"{theorem:<12} {1e3 * t['cold']:8.1f} {1e3 * t['compile']:10.1f} "
            f"{1e3 * t['warm']:8.3f} {1e3 * t['solver']:9.3f} {ratio:11.2f} "
            f"{1e3 * t['cvxpy']:9.3f}  {'' if t['feasible'] else '(infeasible)'}"
        )
    print(f"worst theorem: {worst[0]}")
    print(f"RESULT synthesis ratio={worst[1]:.2f} target=3")


if __name__ == "__main__":
    main()
