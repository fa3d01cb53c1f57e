"""Campaign runs on Dask: same table in-process and on two workers, reruns, failed runs kept."""

from __future__ import annotations

import json
import math
import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import distributed
import numpy as np
import pyarrow.parquet as pq
import pytest

from fairsep_montecarlo.batch_execution import (
    BatchOutcome,
    fly_dispersed_batch,
    merge_outcomes,
    run_batches,
)
from fairsep_montecarlo.campaign import Campaign, parse_campaign
from fairsep_montecarlo.campaign_run import batch_case, rerun, run_campaign, same_to_rounding
from fairsep_montecarlo.results import CampaignTable, clopper_pearson_lower, read_table
from fairsep_montecarlo.sampling import run_seeds

DASK: Any = distributed  # partly typed: its calls are untyped
Client = DASK.Client
LocalCluster = DASK.LocalCluster
GAINS = str(Path(__file__).parent / "data" / "gains_default.yaml")


def _campaign(runs: int = 6, **dispersions: Any) -> Campaign:
    return parse_campaign(
        {
            "name": "unit",
            "runs": runs,
            "master_seed": 11,
            "batch_size": 2,
            "case": {"scenario": "separation-nonlinear", "gains": GAINS, "duration_s": 0.4},
            "dispersions": {
                "separation_time_s": {"distribution": "uniform", "low": 0.1, "high": 0.2},
                "disturbance.scale": {
                    "distribution": "truncated_normal",
                    "mean": 1.0,
                    "std": 0.3,
                    "low": 0.2,
                    "high": 1.8,
                },
                "sensor.omega_z.noise_rad_s": {"distribution": "uniform", "low": 0, "high": 1e-3},
                **dispersions,
            },
            "requirements": {"peak_omega_z_rad_s": {"max": 0.2}},
        },
        "unit.yaml",
    )


@pytest.fixture(scope="module")
def in_process() -> Iterator[Any]:
    client = Client(processes=False, n_workers=1, threads_per_worker=1, dashboard_address=":0")
    yield client
    client.close()


def _same_table(a: CampaignTable, b: CampaignTable) -> None:
    assert np.array_equal(a.runs, b.runs) and np.array_equal(a.seeds, b.seeds)
    assert a.values.keys() == b.values.keys() and a.metrics.keys() == b.metrics.keys()
    for name in a.values:
        assert np.array_equal(a.values[name], b.values[name]), name
    for name in a.metrics:
        assert np.array_equal(a.metrics[name], b.metrics[name], equal_nan=True), name
    assert a.errors == b.errors


@pytest.mark.slow
def test_in_process_and_two_worker_clusters_give_the_same_table(
    tmp_path: Path, in_process: Any
) -> None:
    campaign = _campaign()
    local = run_campaign(campaign, tmp_path / "a", client=in_process, progress=False)
    with (
        LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0"
        ) as cluster,
        Client(cluster) as client,
    ):
        two = run_campaign(campaign, tmp_path / "b", client=client, progress=False)
        workers = {name for name in client.scheduler_info()["workers"]}
    assert len(workers) == 2
    _same_table(
        read_table(tmp_path / "a" / "runs.parquet"), read_table(tmp_path / "b" / "runs.parquet")
    )
    _same_table(local.table, two.table)
    assert local.table.n_runs == 6 and not local.table.failed.any()
    # the dispersions act: a different seed per run gives different peaks
    assert np.unique(local.table.metrics["peak_omega_z_rad_s"]).size == 6
    for name in ("runs.parquet", "summary.json", "report.md", "metric_peak_omega_z_rad_s.png"):
        assert (tmp_path / "a" / name).is_file(), name
    summary = json.loads((tmp_path / "a" / "summary.json").read_text())
    passed = int(np.count_nonzero(local.table.passed))
    assert summary["passed_runs"] == passed
    assert summary["pass_rate_lower_bound_95"] == pytest.approx(clopper_pearson_lower(passed, 6))
    peak = local.table.metrics["peak_omega_z_rad_s"]
    assert summary["metrics"]["peak_omega_z_rad_s"]["max"] == pytest.approx(float(np.max(peak)))
    # empirical quantiles (a value some run had; an inf run would count as inf)
    p50 = float(np.percentile(peak, 50, method="inverted_cdf"))
    assert summary["metrics"]["peak_omega_z_rad_s"]["p50"] == p50


@pytest.mark.slow
def test_a_run_reflown_from_its_seed_matches_its_row(tmp_path: Path, in_process: Any) -> None:
    output = run_campaign(
        _campaign(runs=4), tmp_path, client=in_process, progress=False, report=False
    )
    for run in (0, 3):
        again = rerun(tmp_path, run)
        row = output.table.row(run)
        assert again.keys() >= row.keys()
        for name, value in row.items():  # up to rounding: the kernel and fly_one, an ulp apart
            assert same_to_rounding(value, again[name]), (name, value, again[name])


@pytest.mark.slow
def test_a_failing_run_is_reported_not_lost(tmp_path: Path, in_process: Any) -> None:
    # Mach 4.0-12: runs beyond the vehicle's envelope (Mach 4-8) cannot be trimmed and fail
    campaign = _campaign(
        runs=6, **{"flight.mach": {"distribution": "uniform", "low": 4.5, "high": 12.0}}
    )
    output = run_campaign(campaign, tmp_path, client=in_process, progress=False, report=True)
    table = read_table(tmp_path / "runs.parquet")
    mach = table.values["flight.mach"]
    assert table.n_runs == 6
    assert np.array_equal(table.failed, mach > 8.0), (mach, table.errors)
    assert table.failed.any() and not table.failed.all()
    for k in np.nonzero(table.failed)[0]:
        error = table.errors[k]
        assert error is not None and "mach" in error.lower(), error
        assert math.isnan(table.metrics["peak_omega_z_rad_s"][k])
    arrow = pq.read_table(tmp_path / "runs.parquet")
    assert arrow.column("passed").to_pylist() == list(table.passed)
    assert not any(np.asarray(arrow.column("passed").to_pylist())[table.failed])
    summary = output.summary
    assert summary["failed_runs"] == int(np.count_nonzero(table.failed))
    assert {f["run"] for f in summary["failures"]} == set(np.nonzero(table.failed)[0].tolist())
    failed_runs = set(np.nonzero(table.failed)[0].tolist())
    assert set(summary["worst_runs"][: len(failed_runs)]) == failed_runs  # failed rank worst
    assert "mach" in (tmp_path / "report.md").read_text().lower()


@pytest.mark.slow
def test_a_killed_workers_batch_is_retried(tmp_path: Path, in_process: Any) -> None:
    def killing_batch(
        case: Any, dispersions: Any, marker: str, indices: tuple[int, ...], seeds: tuple[int, ...]
    ) -> BatchOutcome:
        """The campaign task, but the first attempt at run 2's batch kills its worker process.

        (A local function: Dask ships it by value, the workers cannot import test modules.)
        """
        if 2 in indices and not os.path.exists(marker):
            Path(marker).touch()
            os._exit(1)  # the worker process dies mid-task, as with a SIGKILL or an OOM kill
        return fly_dispersed_batch(case, dispersions, indices, seeds)

    campaign = _campaign(runs=6)
    case = batch_case(campaign, Path(GAINS))
    seeds = run_seeds(campaign.master_seed, campaign.runs)
    marker = tmp_path / "killed"
    with (
        LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0"
        ) as cluster,
        Client(cluster) as client,
    ):
        outcomes = run_batches(
            client, killing_batch, (case, campaign.dispersions, str(marker)), seeds, 2,
            progress=False,
        )  # fmt: skip
    assert marker.exists()  # a worker was killed
    killed = merge_outcomes(outcomes, 6)
    reference = merge_outcomes(
        run_batches(in_process, fly_dispersed_batch, (case, campaign.dispersions), seeds, 2,
                    progress=False),
        6,
    )  # fmt: skip
    assert killed.errors == [None] * 6
    for name, column in reference.metrics.items():
        assert np.array_equal(killed.metrics[name], column, equal_nan=True), name
