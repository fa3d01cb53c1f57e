"""A campaign's results: the per-run table (Parquet), the summary (JSON) and the worst runs.

Table ``runs.parquet``: one row per run, ordered by run index: ``run``, ``seed`` (uint64),
every dispersed value (column = the parameter's dotted name, SI unit), every metric (column =
the metric name), ``error`` (null, or the message of a run that failed), ``failed``, one
``pass.<metric>`` per requirement, ``passed`` (all requirements met and the run did not fail)
and ``worst_ratio`` (the largest metric / limit over the requirements; > 1 fails; infinite for a
failed run or a non-finite metric).

Summary: pass rate with the one-sided 95 % Clopper–Pearson lower bound (the exact binomial bound
``Beta(0.05; k, n - k + 1)``: with 95 % confidence the true pass probability is at least it),
the same per requirement, and P50/P95/P99/max of every metric over all runs, a failed run or an
undefined or infinite value (e.g. never settled) counted as +inf (:func:`worst_case_values`), so
such runs move the quantiles up instead of vanishing; ``infinite_runs`` counts them. The
quantiles are empirical (numpy's ``inverted_cdf``: always a value some run had). Infinite
values are written ``"inf"`` in ``summary.json``, undefined ones null.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from fairsep_montecarlo.campaign import Campaign, Requirement

__all__ = [
    "CampaignTable",
    "clopper_pearson_lower",
    "read_table",
    "summarise",
    "worst_case_values",
    "worst_runs",
    "write_summary",
    "write_table",
]

FloatArray = npt.NDArray[np.float64]
CONFIDENCE = 0.95
PERCENTILES = (50.0, 95.0, 99.0)


@dataclass(frozen=True)
class CampaignTable:
    """The per-run table in memory: columns by name (numpy arrays; errors as a list)."""

    runs: npt.NDArray[np.int64]
    seeds: npt.NDArray[np.uint64]
    values: dict[str, FloatArray]
    metrics: dict[str, FloatArray]
    errors: list[str | None]
    requirements: tuple[Requirement, ...]

    @property
    def n_runs(self) -> int:
        """Number of runs."""
        return int(self.runs.size)

    @property
    def failed(self) -> npt.NDArray[np.bool_]:
        """Runs that raised (an error message instead of metrics)."""
        return np.array([error is not None for error in self.errors], dtype=bool)

    def passes(self, requirement: Requirement) -> npt.NDArray[np.bool_]:
        """Whether each run meets one requirement (a failed run or NaN metric does not)."""
        metric = self.metrics.get(requirement.metric, np.full(self.n_runs, np.nan))
        with np.errstate(invalid="ignore"):
            ok = np.isfinite(metric) & (metric <= requirement.max)
        return np.asarray(ok & ~self.failed, dtype=bool)

    @property
    def passed(self) -> npt.NDArray[np.bool_]:
        """Runs that met every requirement and did not fail."""
        ok = ~self.failed
        for requirement in self.requirements:
            ok &= self.passes(requirement)
        return np.asarray(ok, dtype=bool)

    @property
    def worst_ratio(self) -> FloatArray:
        """Per run: the largest metric / limit over the requirements (inf if failed or NaN)."""
        ratio = np.zeros(self.n_runs)
        for requirement in self.requirements:
            metric = self.metrics.get(requirement.metric, np.full(self.n_runs, np.nan))
            limit = requirement.max if requirement.max != 0.0 else 1.0
            with np.errstate(invalid="ignore", divide="ignore"):
                this = np.where(np.isfinite(metric), metric / limit, np.inf)
            ratio = np.maximum(ratio, this)
        return np.where(self.failed, np.inf, ratio)

    @property
    def finite_ratio(self) -> FloatArray:
        """Per run: the largest *finite* metric / limit (ranks runs that share an inf ratio)."""
        ratio = np.full(self.n_runs, -np.inf)
        for requirement in self.requirements:
            metric = self.metrics.get(requirement.metric, np.full(self.n_runs, np.nan))
            limit = requirement.max if requirement.max != 0.0 else 1.0
            with np.errstate(invalid="ignore", divide="ignore"):
                this = np.where(np.isfinite(metric), metric / limit, -np.inf)
            ratio = np.maximum(ratio, this)
        return ratio

    def row(self, run: int) -> dict[str, Any]:
        """One run's row as plain Python values."""
        k = int(np.nonzero(self.runs == run)[0][0])
        row: dict[str, Any] = {"run": int(self.runs[k]), "seed": int(self.seeds[k])}
        row.update({name: float(column[k]) for name, column in self.values.items()})
        row.update({name: float(column[k]) for name, column in self.metrics.items()})
        row["error"] = self.errors[k]
        return row


def write_table(table: CampaignTable, path: Path) -> None:
    """Write ``runs.parquet`` (pyarrow)."""
    import pyarrow as pa  # noqa: PLC0415
    import pyarrow.parquet as pq  # noqa: PLC0415

    columns: dict[str, Any] = {
        "run": pa.array(table.runs, pa.int64()),
        "seed": pa.array(table.seeds, pa.uint64()),
    }
    for name, column in table.values.items():
        columns[name] = pa.array(column, pa.float64())
    for name, column in table.metrics.items():
        columns[name] = pa.array(column, pa.float64())
    columns["error"] = pa.array(table.errors, pa.string())
    columns["failed"] = pa.array(table.failed, pa.bool_())
    for requirement in table.requirements:
        columns[f"pass.{requirement.metric}"] = pa.array(table.passes(requirement), pa.bool_())
    columns["passed"] = pa.array(table.passed, pa.bool_())
    columns["worst_ratio"] = pa.array(table.worst_ratio, pa.float64())
    metadata = {
        b"fairsep.value_columns": json.dumps(list(table.values)).encode(),
        b"fairsep.metric_columns": json.dumps(list(table.metrics)).encode(),
        b"fairsep.requirements": json.dumps(
            [{"metric": r.metric, "max": r.max} for r in table.requirements]
        ).encode(),
    }
    pq.write_table(pa.table(columns).replace_schema_metadata(metadata), path)


def read_table(path: Path) -> CampaignTable:
    """Read a ``runs.parquet`` written by :func:`write_table`."""
    import pyarrow.parquet as pq  # noqa: PLC0415

    arrow = pq.read_table(path)
    metadata = arrow.schema.metadata or {}
    value_names = json.loads(metadata.get(b"fairsep.value_columns", b"[]"))
    metric_names = json.loads(metadata.get(b"fairsep.metric_columns", b"[]"))
    requirements = tuple(
        Requirement(str(r["metric"]), float(r["max"]))
        for r in json.loads(metadata.get(b"fairsep.requirements", b"[]"))
    )

    def floats(name: str) -> FloatArray:
        return np.asarray(arrow.column(name).to_numpy(zero_copy_only=False), dtype=np.float64)

    return CampaignTable(
        runs=np.asarray(arrow.column("run").to_numpy(), dtype=np.int64),
        seeds=np.asarray(arrow.column("seed").to_numpy(), dtype=np.uint64),
        values={name: floats(name) for name in value_names},
        metrics={name: floats(name) for name in metric_names},
        errors=list(arrow.column("error").to_pylist()),
        requirements=requirements,
    )


def clopper_pearson_lower(successes: int, trials: int, confidence: float = CONFIDENCE) -> float:
    """One-sided Clopper–Pearson lower confidence bound on a binomial proportion."""
    from scipy import stats  # noqa: PLC0415

    if trials <= 0 or successes <= 0:
        return 0.0
    return float(stats.beta.ppf(1.0 - confidence, successes, trials - successes + 1))


def worst_case_values(table: CampaignTable, column: FloatArray) -> FloatArray:
    """A metric column with failed runs and non-finite values as +inf (worst, never dropped)."""
    bad = table.failed | ~np.isfinite(column)
    return np.where(bad, np.inf, column)


def _json_number(value: float) -> float | str | None:
    if math.isnan(value):
        return None
    if math.isinf(value):
        return "inf" if value > 0 else "-inf"
    return float(value)


def summarise(
    table: CampaignTable,
    campaign: Campaign,
    elapsed_s: float,
    metric_units: dict[str, str],
    extra: dict[str, Any] | None = None,
) -> dict[str, Any]:
    """The campaign summary (``summary.json``)."""
    n = table.n_runs
    failed = table.failed
    passed = table.passed
    n_passed = int(np.count_nonzero(passed))
    metrics: dict[str, Any] = {}
    for name, column in table.metrics.items():
        worst = worst_case_values(table, column)
        entry: dict[str, Any] = {
            "unit": metric_units.get(name, ""),
            "runs": n,
            "infinite_runs": int(np.count_nonzero(np.isinf(worst))),
        }
        if n:
            for p in PERCENTILES:
                entry[f"p{p:g}"] = float(np.percentile(worst, p, method="inverted_cdf"))
            entry["max"] = float(np.max(worst))
            entry["max_run"] = int(table.runs[np.argmax(worst)])
        else:
            entry.update({f"p{p:g}": None for p in PERCENTILES} | {"max": None, "max_run": None})
        metrics[name] = entry
    requirements = []
    for requirement in table.requirements:
        ok = table.passes(requirement)
        k = int(np.count_nonzero(ok))
        requirements.append(
            {
                "metric": requirement.metric,
                "max": requirement.max,
                "unit": metric_units.get(requirement.metric, ""),
                "passed": k,
                "pass_rate": k / n if n else math.nan,
                "pass_rate_lower_bound_95": clopper_pearson_lower(k, n),
            }
        )
    summary: dict[str, Any] = {
        "campaign": campaign.name,
        "mode": campaign.mode,
        "source": campaign.source,
        "runs": n,
        "master_seed": campaign.master_seed,
        "failed_runs": int(np.count_nonzero(failed)),
        "passed_runs": n_passed,
        "pass_rate": n_passed / n if n else math.nan,
        "pass_rate_lower_bound_95": clopper_pearson_lower(n_passed, n),
        "pass_rate_bound": "one-sided 95 % Clopper-Pearson lower bound (scipy.stats.beta)",
        "requirements": requirements,
        "metrics": metrics,
        "elapsed_s": elapsed_s,
        "runs_per_minute": 60.0 * n / elapsed_s if elapsed_s > 0 else None,
        "failures": [
            {"run": int(table.runs[k]), "error": table.errors[k]}
            for k in np.nonzero(failed)[0][:50]
        ],
    }
    if extra:
        summary.update(extra)
    return summary


def write_summary(summary: dict[str, Any], path: Path) -> None:
    """Write ``summary.json`` (NaN written as null, +-inf as the strings "inf" and "-inf")."""

    def clean(value: Any) -> Any:
        if isinstance(value, float):
            return _json_number(value)
        if isinstance(value, dict):
            return {k: clean(v) for k, v in value.items()}
        if isinstance(value, list | tuple):
            return [clean(v) for v in value]
        return value

    path.write_text(json.dumps(clean(summary), indent=2) + "\n", encoding="utf-8")


def worst_runs(table: CampaignTable, k: int) -> list[int]:
    """Run indices of the ``k`` worst runs: failed first, then by worst metric / limit (ties:
    the largest finite metric / limit).

    Without requirements the ranking is by the first metric, largest first.
    """
    if table.requirements:
        # failed first, then by worst ratio (inf: a metric undefined, e.g. never settled), ties
        # broken by the largest finite ratio
        order = np.lexsort((-table.finite_ratio, -table.worst_ratio, ~table.failed))
    else:
        first = next(iter(table.metrics.values()), np.zeros(table.n_runs))
        key = np.where(table.failed | ~np.isfinite(first), np.inf, first)
        order = np.argsort(-key, kind="stable")
    return [int(table.runs[i]) for i in order[:k]]


def worst_table_rows(table: CampaignTable, runs: Sequence[int]) -> list[dict[str, Any]]:
    """The rows of the given runs (for the report's worst-runs list)."""
    return [table.row(run) for run in runs]
