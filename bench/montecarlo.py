"""Monte Carlo physics throughput: dispersed nonlinear 40 s runs per minute.

Flies dispersed ``separation-nonlinear`` runs (40 s at 1 kHz, the certified ``default`` design
flown as the controller node flies it) through ``fairsep_montecarlo.batch_flight.fly_batch`` (the
compiled batch kernel, metrics online), timed

1. in this process (one core);
2. on a Dask ``distributed.LocalCluster`` of 1 and of 2 single-threaded worker processes, the
   runs sent as tasks of ``--batch-size`` runs (values in, metrics out), after a warm-up task
   per worker (numba's on-disk cache is loaded there, not timed).

The campaign substeps: RK4 x ``--substeps`` per 1 ms period (default 2). The error study
(bench/physics_error.py, docs/physics.md) puts RK4 x 2 at 1.4e-7 rad/s in omega_z and 8e-8
rad/s on the 0.244 rad/s separation peak against RK4 x 64, seven orders below what a campaign
requirement resolves; this bench also flies the same dispersed runs at 2, 4 and 8 substeps and
prints the largest metric differences. The simulator node keeps 4 (its commands unchanged).

Ends with the 1- vs 2-worker speed-up and ``RESULT montecarlo ratio=<2-worker nonlinear runs per
minute / 1000> target=1``. No timed assertions; the machine is shared: say how loaded it was.

Run: ``source tools/env.sh && .venv/bin/python bench/montecarlo.py``.
"""

from __future__ import annotations

import argparse
import math
import os
import time
from typing import Any

import numpy as np

from fairsep_common.design import Design
from fairsep_control.core.design_source import synthesise_named_design
from fairsep_montecarlo.batch_case import BatchCase, BatchResult
from fairsep_montecarlo.batch_flight import fly_batch

SCENARIO = "separation-nonlinear"
COMPARED_METRICS = ("peak_omega_z_rad_s", "peak_alpha_dev_rad", "time_saturated_s")


def dispersions(n_runs: int, seed: int) -> dict[str, np.ndarray]:
    """A campaign-like set of dispersed values (every run different)."""
    rng = np.random.default_rng(seed)
    return {
        "separation_time_s": rng.uniform(19.5, 20.5, n_runs),
        "disturbance.scale": rng.normal(1.0, 0.15, n_runs),
        "disturbance.phase_delay_s.clear_of_body": rng.uniform(-0.02, 0.02, n_runs),
        "mass.with_fairing.mass_factor": rng.normal(1.0, 0.02, n_runs),
        "inertia.without_fairing.inertia_zz_factor": rng.normal(1.0, 0.05, n_runs),
        "aero.without_fairing.cm_alpha_factor": rng.normal(1.0, 0.1, n_runs),
        "flight.mach": rng.uniform(5.4, 5.8, n_runs),
        "actuator.time_constant_s": rng.uniform(0.015, 0.025, n_runs),
        "sensor.omega_z.noise_rad_s": np.full(n_runs, 1e-3),
        "sensor.noise_seed": np.arange(n_runs, dtype=float) + seed * 1_000_000,
        "controller.switch_delay_s": rng.uniform(0.0, 0.01, n_runs),
    }


def fly_task(case: BatchCase, values: dict[str, np.ndarray]) -> tuple[BatchResult, float]:
    """One Dask task: a batch of runs (values in, metrics out) and its CPU seconds."""
    started = time.process_time()
    result = fly_batch(case, values)
    return result, time.process_time() - started


def warm(case: BatchCase) -> int:
    """Compile / load the kernels in a worker (one 0.1 s run)."""
    short = BatchCase(case.scenario, case.design, duration_s=0.1, substeps=case.substeps)
    fly_batch(short, {}, n_runs=1)
    return os.getpid()


def time_cluster(
    case: BatchCase, n_workers: int, n_runs: int, batch_size: int
) -> tuple[float, float]:
    """(runs per minute, runs per CPU-minute of the tasks) on a LocalCluster of n workers."""
    import distributed  # noqa: PLC0415

    dask: Any = distributed
    with (
        dask.LocalCluster(
            n_workers=n_workers,
            threads_per_worker=1,
            processes=True,
            dashboard_address=":0",
            silence_logs=40,
        ) as cluster,
        dask.Client(cluster) as client,
    ):
        client.run(warm, case)
        values = dispersions(n_runs, seed=7)
        started = time.perf_counter()
        futures = [
            client.submit(
                fly_task,
                case,
                {name: column[start : start + batch_size] for name, column in values.items()},
                pure=False,
            )
            for start in range(0, n_runs, batch_size)
        ]
        answers: list[tuple[BatchResult, float]] = client.gather(futures)
        elapsed = time.perf_counter() - started
    failed = sum(error is not None for result, _ in answers for error in result.errors)
    flown = sum(result.n_runs for result, _ in answers)
    cpu_s = sum(cpu for _, cpu in answers)
    print(
        f"  {n_workers} worker(s): {flown} runs ({failed} failed) in {elapsed:.2f} s ="
        f" {60.0 * flown / elapsed:.0f} runs/min; task CPU {cpu_s:.2f} s ="
        f" {60.0 * flown / cpu_s:.0f} runs per CPU-minute"
    )
    return 60.0 * flown / elapsed, 60.0 * flown / cpu_s


def main() -> int:
    """Time the batch physics in-process and on 1 and 2 Dask workers; print the RESULT line."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=80, help="runs per timed measurement")
    parser.add_argument("--batch-size", type=int, default=10, help="runs per Dask task")
    parser.add_argument("--substeps", type=int, default=2, help="RK4 substeps (campaign)")
    parser.add_argument("--design", default="default")
    args = parser.parse_args()

    design: Design = synthesise_named_design(args.design)
    if design.status != "certified":
        raise SystemExit(f"montecarlo: design {args.design!r} is {design.status}")
    load = os.getloadavg()
    print(
        f"{SCENARIO}: 40 s at 1 kHz, RK4 x {args.substeps}, design {args.design!r} "
        f"(id {design.id[:12]}); load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f} on "
        f"{os.cpu_count()} cores"
    )
    case = BatchCase(SCENARIO, design, substeps=args.substeps)
    warm(case)

    # Accuracy of the campaign substeps on the same dispersed runs.
    n_check = 20
    values = dispersions(n_check, seed=3)
    by_substeps = {
        substeps: fly_batch(BatchCase(SCENARIO, design, substeps=substeps), values)
        for substeps in (2, 4, 8)
    }
    for substeps in (2, 4):
        parts = []
        for name in COMPARED_METRICS:
            difference = by_substeps[substeps].metrics[name] - by_substeps[8].metrics[name]
            parts.append(f"{name} {np.nanmax(np.abs(difference)):.1e}")
        print(f"RK4 x {substeps} vs x 8, {n_check} dispersed runs, max |diff|: {', '.join(parts)}")

    # One process.
    values = dispersions(args.runs, seed=5)
    started = time.perf_counter()
    cpu_started = time.process_time()
    result = fly_batch(case, values)
    elapsed = time.perf_counter() - started
    cpu_s = time.process_time() - cpu_started
    one_process = 60.0 * result.n_runs / elapsed
    print(
        f"one process: {result.n_runs} runs in {elapsed:.2f} s = {one_process:.0f} runs/min"
        f" ({elapsed / (result.n_runs * 40_000) * 1e6:.2f} us per run-step; CPU"
        f" {cpu_s / (result.n_runs * 40_000) * 1e6:.2f} us per run-step ="
        f" {60.0 * result.n_runs / cpu_s:.0f} runs per CPU-minute)"
    )
    four = BatchCase(SCENARIO, design, substeps=4)
    warm(four)
    runs4 = max(args.runs // 4, 1)
    started = time.perf_counter()
    cpu_started = time.process_time()
    fly_batch(four, dispersions(runs4, seed=6))
    elapsed4 = time.perf_counter() - started
    cpu4 = time.process_time() - cpu_started
    print(
        f"one process, RK4 x 4 (the simulator's): {60.0 * runs4 / elapsed4:.0f} runs/min"
        f" ({elapsed4 / (runs4 * 40_000) * 1e6:.2f} us per run-step; CPU"
        f" {cpu4 / (runs4 * 40_000) * 1e6:.2f} us)"
    )

    print("Dask LocalCluster:")
    one_worker, _ = time_cluster(case, 1, args.runs // 2, args.batch_size)
    two_workers, two_cpu = time_cluster(case, 2, args.runs, args.batch_size)
    speedup = two_workers / one_worker
    load = os.getloadavg()
    print(f"2 workers vs 1 worker: {speedup:.2f}x (target 1.7x); load {load[0]:.2f}")
    print(
        f"CPU-bound estimate for 2 idle cores: {2.0 * two_cpu:.0f} runs/min (2 x the workers'"
        " runs per CPU-minute)"
    )
    ratio = two_workers / 1000.0
    print(f"RESULT montecarlo ratio={ratio:.3f} target=1")
    return 0 if math.isfinite(ratio) else 1


if __name__ == "__main__":
    raise SystemExit(main())
