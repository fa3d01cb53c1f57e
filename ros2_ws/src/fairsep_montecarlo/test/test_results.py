"""Campaign statistics: never-settled and failed runs count as +inf, bounds per requirement."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from fairsep_montecarlo.campaign import Campaign, Requirement, parse_campaign
from fairsep_montecarlo.report import sensitivity
from fairsep_montecarlo.results import (
    CampaignTable,
    clopper_pearson_lower,
    summarise,
    write_summary,
)

GAINS = str(Path(__file__).parent / "data" / "gains_default.yaml")
N = 20


def _campaign() -> Campaign:
    return parse_campaign(
        {
            "name": "unit",
            "runs": N,
            "master_seed": 3,
            "case": {"scenario": "separation-nonlinear", "gains": GAINS, "duration_s": 0.4},
            "dispersions": {"disturbance.scale": {"distribution": "uniform", "low": 0, "high": 2}},
            "requirements": {"settling_time_s": {"max": 5.0}, "peak_omega_z_rad_s": {"max": 1.0}},
        },
        "unit.yaml",
    )


def _table() -> CampaignTable:
    """Settling grows with the disturbance; the three largest never settle or fail."""
    scale = np.linspace(0.0, 2.0, N)
    settling = 0.1 + scale  # 0.1 .. 2.1 s, all within 5 s
    settling[-3] = math.inf  # never settled
    settling[-2] = math.nan  # undefined
    peak = 0.2 * scale
    errors: list[str | None] = [None] * N
    errors[-1] = "left the model"
    settling[-1] = peak[-1] = math.nan
    return CampaignTable(
        runs=np.arange(N, dtype=np.int64),
        seeds=np.arange(N, dtype=np.uint64),
        values={"disturbance.scale": scale},
        metrics={"settling_time_s": settling, "peak_omega_z_rad_s": peak},
        errors=errors,
        requirements=(Requirement("settling_time_s", 5.0), Requirement("peak_omega_z_rad_s", 1.0)),
    )


def test_never_settled_and_failed_runs_are_inf_in_the_quantiles(tmp_path: Path) -> None:
    table = _table()
    summary = summarise(table, _campaign(), 1.0, {"settling_time_s": "s"})
    settling = summary["metrics"]["settling_time_s"]
    assert settling["runs"] == N
    assert settling["infinite_runs"] == 3
    assert settling["max"] == math.inf
    assert settling["p95"] == math.inf  # 3 of 20 runs are inf: the 95th percentile is one
    assert settling["p50"] == 0.1 + np.linspace(0.0, 2.0, N)[9]  # a value a run had
    assert settling["max_run"] in {N - 3, N - 2, N - 1}
    write_summary(summary, tmp_path / "summary.json")
    written = json.loads((tmp_path / "summary.json").read_text())
    assert written["metrics"]["settling_time_s"]["p95"] == "inf"


def test_each_requirement_has_its_clopper_pearson_bound() -> None:
    summary = summarise(_table(), _campaign(), 1.0, {})
    by_metric = {r["metric"]: r for r in summary["requirements"]}
    assert by_metric["settling_time_s"]["passed"] == N - 3
    assert by_metric["settling_time_s"]["pass_rate_lower_bound_95"] == clopper_pearson_lower(
        N - 3, N
    )
    assert by_metric["peak_omega_z_rad_s"]["passed"] == N - 1  # only the failed run fails it
    assert (
        by_metric["peak_omega_z_rad_s"]["pass_rate_lower_bound_95"]
        > by_metric["settling_time_s"]["pass_rate_lower_bound_95"]
    )


def test_never_settled_and_failed_runs_rank_last_in_the_sensitivity() -> None:
    """The settled runs' times do not depend on the scale, the largest scales never settle or
    fail: counted as +inf the scale ranks as the cause; dropped, it would look unrelated."""
    table = _table()
    unrelated = np.tile([1.0, 3.0, 2.0, 4.0, 0.5], 4)[: N - 3]  # no trend with the scale
    assert abs(float(np.corrcoef(np.arange(N - 3), unrelated)[0, 1])) < 0.2
    metrics = dict(table.metrics)
    metrics["settling_time_s"] = np.concatenate([unrelated, table.metrics["settling_time_s"][-3:]])
    table = CampaignTable(
        table.runs, table.seeds, table.values, metrics, table.errors, table.requirements
    )
    ranking = sensitivity(table)
    assert ranking[0]["parameter"] == "disturbance.scale"
    assert ranking[0]["rho"]["settling_time_s"] > 0.35  # dropped, the 17 others give -0.02
