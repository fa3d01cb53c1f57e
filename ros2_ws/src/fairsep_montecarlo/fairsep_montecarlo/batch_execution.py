"""Fly a campaign's runs on Dask: tasks are batches of runs (seeds in, metrics out).

The driver sends each task a batch's run indices and seeds plus what all runs share; the worker
samples the batch's dispersed values from the seeds (``sampling.sample_runs``), flies them with
``fairsep_montecarlo.batch_flight.fly_batch`` and returns one array per metric and one error (or
None) per run — never trajectories, so a task's payload is a few kB. A batch whose worker dies
is re-run elsewhere (``retries``); a run that raises is recorded failed with its message: if
``fly_batch`` itself raises, the batch is flown run by run with ``fly_one`` so only the failing
runs fail. Results are ordered by run index, so the table does not depend on the cluster.
"""

from __future__ import annotations

import os
import sys
import traceback
from collections.abc import Callable, Iterator, Mapping, Sequence
from concurrent.futures import CancelledError
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from fairsep_montecarlo.campaign import Dispersion
from fairsep_montecarlo.sampling import sample_runs

__all__ = [
    "BatchOutcome",
    "MergedRuns",
    "dask_client",
    "error_text",
    "execute",
    "fly_dispersed_batch",
    "merge_outcomes",
    "run_batches",
]

FloatArray = npt.NDArray[np.float64]
#: The sensor-noise seed parameter (fairsep_montecarlo.dispersion_parameters): set from each run's
#: seed.
NOISE_SEED = "sensor.noise_seed"
#: How often Dask re-runs a batch whose task raised or whose worker died.
TASK_RETRIES = 2


@dataclass(frozen=True)
class BatchOutcome:
    """What one task returns: per-run values, metrics and errors of its batch."""

    indices: tuple[int, ...]
    seeds: tuple[int, ...]
    values: dict[str, FloatArray]
    metrics: dict[str, FloatArray]
    errors: tuple[str | None, ...]
    worker: str


@dataclass(frozen=True)
class MergedRuns:
    """Every run of a campaign, ordered by run index."""

    indices: npt.NDArray[np.int64]
    seeds: npt.NDArray[np.uint64]
    values: dict[str, FloatArray]
    metrics: dict[str, FloatArray]
    errors: list[str | None]


def noise_seeds(seeds: Sequence[int] | npt.NDArray[np.uint64]) -> FloatArray:
    """Each run's sensor-noise seed: its run seed modulo 2**53 (exact as a float)."""
    return np.array([float(int(seed) % (1 << 53)) for seed in seeds], dtype=np.float64)


def error_text(error: BaseException) -> str:
    """How a failed run's error is recorded: fly_batch's message for a RunError, else typed."""
    from fairsep_montecarlo.dispersion_errors import RunError  # noqa: PLC0415

    if isinstance(error, RunError):
        return str(error)
    return f"{type(error).__name__}: {error}".strip()


def fly_dispersed_batch(
    case: Any, dispersions: tuple[Dispersion, ...], indices: tuple[int, ...], seeds: tuple[int, ...]
) -> BatchOutcome:
    """The Dask task of a dispersion campaign: sample from the seeds, fly the batch.

    Args:
        case: the ``BatchCase`` all runs share.
        dispersions: the campaign's dispersions.
        indices: run indices of the batch.
        seeds: their 64-bit run seeds.
    """
    from fairsep_montecarlo.batch_flight import fly_batch  # noqa: PLC0415
    from fairsep_montecarlo.reference_flight import fly_one  # noqa: PLC0415

    values = sample_runs(dispersions, seeds)
    flown = dict(values)
    flown[NOISE_SEED] = noise_seeds(seeds)
    try:
        result = fly_batch(case, flown, n_runs=len(indices))
        metrics = {
            name: np.asarray(column, dtype=np.float64) for name, column in result.metrics.items()
        }
        errors = tuple(result.errors)
    except Exception:  # one bad run must not take its batch with it: fly them one by one
        rows: list[dict[str, float]] = []
        run_errors: list[str | None] = []
        for k in range(len(indices)):
            try:
                rows.append(fly_one(case, {name: float(v[k]) for name, v in flown.items()}))
                run_errors.append(None)
            except Exception as error:
                rows.append({})
                run_errors.append(error_text(error))
        names = sorted({name for row in rows for name in row})
        metrics = {
            name: np.array([row.get(name, np.nan) for row in rows], dtype=np.float64)
            for name in names
        }
        errors = tuple(run_errors)
    return BatchOutcome(tuple(indices), tuple(seeds), values, metrics, errors, worker_name())


def worker_name() -> str:
    try:
        from distributed import get_worker  # noqa: PLC0415

        return str(get_worker().name)
    except (ImportError, ValueError):
        return f"pid-{os.getpid()}"


def merge_outcomes(outcomes: Sequence[BatchOutcome], n_runs: int) -> MergedRuns:
    """Concatenate batch outcomes into one table ordered by run index (NaN where missing)."""
    order = sorted(outcomes, key=lambda outcome: outcome.indices[0] if outcome.indices else 0)
    indices = np.array([i for o in order for i in o.indices], dtype=np.int64)
    if indices.size != n_runs or np.unique(indices).size != n_runs:
        raise RuntimeError(f"campaign lost runs: {indices.size} of {n_runs} returned")
    seeds = np.array([s for o in order for s in o.seeds], dtype=np.uint64)
    value_names = sorted({name for o in order for name in o.values})
    metric_names = sorted({name for o in order for name in o.metrics})

    def column(pick: Callable[[BatchOutcome], Mapping[str, FloatArray]], name: str) -> FloatArray:
        parts = [
            np.asarray(pick(o).get(name, np.full(len(o.indices), np.nan)), dtype=np.float64)
            for o in order
        ]
        return np.concatenate(parts) if parts else np.zeros(0)

    values = {name: column(lambda o: o.values, name) for name in value_names}
    metrics = {name: column(lambda o: o.metrics, name) for name in metric_names}
    errors = [e for o in order for e in o.errors]
    return MergedRuns(indices, seeds, values, metrics, errors)


@contextmanager
def dask_client(workers: int | None = None, scheduler: str | None = None) -> Iterator[Any]:
    """A Dask client: on ``scheduler`` (tcp://host:port) or a LocalCluster of ``workers``.

    The local cluster has one single-threaded worker process per core by default (the physics is
    compiled and holds the GIL), no dashboard, and is closed on exit.
    """
    import distributed  # noqa: PLC0415

    dask: Any = distributed  # partly typed: its calls are untyped
    if scheduler is not None:
        client = dask.Client(scheduler)
        try:
            yield client
        finally:
            client.close()
        return
    cluster = dask.LocalCluster(
        n_workers=workers or os.cpu_count() or 1,
        threads_per_worker=1,
        processes=True,
        dashboard_address=":0",
        silence_logs=40,
    )
    client = dask.Client(cluster)
    try:
        yield client
    finally:
        client.close()
        cluster.close()


def _failed_batch(
    batch: int, batch_size: int, seeds: npt.NDArray[np.uint64], error: BaseException
) -> BatchOutcome:
    """The outcome of a batch that failed even after its retries: every run keeps the error."""
    n_runs = int(seeds.size)
    indices = tuple(range(batch * batch_size, min((batch + 1) * batch_size, n_runs)))
    message = (
        "batch failed after retries: "
        + "".join(traceback.format_exception_only(type(error), error)).strip()
    )
    return BatchOutcome(
        indices, tuple(int(seeds[i]) for i in indices), {}, {}, tuple(message for _ in indices), ""
    )


def run_batches(
    client: Any,
    task: Callable[..., BatchOutcome],
    shared: tuple[Any, ...],
    seeds: npt.NDArray[np.uint64],
    batch_size: int,
    *,
    progress: bool = True,
    label: str = "runs",
) -> list[BatchOutcome]:
    """Submit one task per batch of runs and gather them, with a progress bar on stderr.

    Args:
        client: a ``distributed.Client``.
        task: the task function, called as ``task(*shared, indices, seeds)``.
        shared: what every batch gets (the case, the dispersions).
        seeds: every run's seed (run index = position).
        batch_size: runs per task.
        progress: draw the tqdm bar (runs/s and ETA) on stderr.
        label: the bar's description.
    """
    import distributed  # noqa: PLC0415
    from tqdm import tqdm  # noqa: PLC0415

    n_runs = int(seeds.size)
    scattered: list[Any] = client.scatter(list(shared), broadcast=True) if shared else []

    def submit(batch: int) -> Any:
        indices = tuple(range(batch * batch_size, min((batch + 1) * batch_size, n_runs)))
        batch_seeds = tuple(int(seeds[i]) for i in indices)
        return client.submit(
            task, *scattered, indices, batch_seeds, retries=TASK_RETRIES, pure=False
        )

    def rescatter_if_lost() -> None:
        """Scatter the shared inputs again if a dying worker took the last copy with it.

        The scheduler cannot recover scattered data ("lost dependencies"): a batch resubmitted
        on the old futures would be cancelled again at once.
        """
        if any(future.status != "finished" for future in scattered):
            scattered[:] = client.scatter(list(shared), broadcast=True)

    batch_of: dict[Any, int] = {}  # future key -> batch number
    resubmitted = [0] * ((n_runs + batch_size - 1) // batch_size)
    futures = [submit(batch) for batch in range(len(resubmitted))]
    for batch, future in enumerate(futures):
        batch_of[future.key] = batch
    outcomes: list[BatchOutcome] = []
    with tqdm(
        total=n_runs,
        unit="run",
        desc=label,
        file=sys.stderr,
        disable=not progress,
        dynamic_ncols=True,
        smoothing=0.1,
    ) as bar:
        as_completed: Any = distributed.as_completed
        pending = as_completed(futures)
        for future in pending:
            batch = batch_of.pop(future.key)
            try:
                outcome = future.result()
            except CancelledError as error:
                # A batch whose result (or whose scattered inputs) was lost with a dying
                # worker is cancelled by the scheduler rather than re-run: submit it again, on
                # inputs scattered again if they were lost, a bounded number of times; Dask's
                # own retries cover a task that raised or was killed.
                if resubmitted[batch] < TASK_RETRIES:
                    resubmitted[batch] += 1
                    rescatter_if_lost()
                    again = submit(batch)
                    batch_of[again.key] = batch
                    pending.add(again)
                    continue
                outcome = _failed_batch(batch, batch_size, seeds, error)
            except Exception as error:  # the batch failed even after its retries
                outcome = _failed_batch(batch, batch_size, seeds, error)
            outcomes.append(outcome)
            bar.update(len(outcome.indices))
    return outcomes


def execute(
    task: Callable[..., BatchOutcome],
    shared: tuple[Any, ...],
    seeds: npt.NDArray[np.uint64],
    batch_size: int,
    *,
    client: Any | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: bool = True,
    label: str = "runs",
) -> tuple[list[BatchOutcome], int]:
    """:func:`run_batches` on ``client``, else on a cluster of :func:`dask_client`; (outcomes,
    number of workers)."""
    if client is not None:
        n_workers = len(client.scheduler_info()["workers"])
        outcomes = run_batches(
            client, task, shared, seeds, batch_size, progress=progress, label=label
        )
        return outcomes, n_workers
    with dask_client(workers, scheduler) as own:
        n_workers = len(own.scheduler_info()["workers"])
        outcomes = run_batches(own, task, shared, seeds, batch_size, progress=progress, label=label)
    return outcomes, n_workers
