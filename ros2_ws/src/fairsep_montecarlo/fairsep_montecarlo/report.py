"""The campaign report a person reads: ``report.md`` with its PNGs.

Per metric: histogram and empirical CDF with the requirement line; the worst requirement ratio
(metric / limit, > 1 fails) against each dispersed parameter; a sensitivity ranking (Spearman
rank correlation of each dispersed parameter with each required metric, ranked by its largest
|rho|; a failed run or a non-finite metric, e.g. never settled, ranks as the worst value,
+inf, never dropped); the list of worst runs (failed first).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from fairsep_montecarlo.campaign import Campaign
from fairsep_montecarlo.results import CampaignTable, worst_case_values, worst_runs

__all__ = ["sensitivity", "write_report"]

FloatArray = npt.NDArray[np.float64]
WORST_LISTED = 10


def pyplot() -> Any:
    import matplotlib  # noqa: PLC0415

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: PLC0415

    return plt


def sensitivity(table: CampaignTable) -> list[dict[str, Any]]:
    """Spearman rho of every dispersed parameter with every required metric (and worst ratio).

    Returns rows ``{parameter, rho: {metric: rho}, max_abs_rho}`` ranked by ``max_abs_rho``.
    A run that failed or has a non-finite metric counts as +inf in that metric's ranks (tied
    last), as :func:`fairsep_montecarlo.results.worst_case_values` gives it.
    """
    from scipy import stats  # noqa: PLC0415

    targets: dict[str, FloatArray] = {
        r.metric: table.metrics[r.metric] for r in table.requirements if r.metric in table.metrics
    }
    if table.requirements:
        targets["worst_ratio"] = table.worst_ratio
    if not targets:
        targets = dict(list(table.metrics.items())[:1])
    rows: list[dict[str, Any]] = []
    for name, values in table.values.items():
        rho: dict[str, float] = {}
        for metric, column in targets.items():
            keep = np.isfinite(values)
            ranks = stats.rankdata(worst_case_values(table, column)[keep])  # inf: tied last
            if np.count_nonzero(keep) < 3 or np.ptp(values[keep]) == 0 or np.ptp(ranks) == 0:
                rho[metric] = math.nan
                continue
            rho[metric] = float(stats.spearmanr(values[keep], ranks).statistic)
        finite = [abs(v) for v in rho.values() if math.isfinite(v)]
        rows.append({"parameter": name, "rho": rho, "max_abs_rho": max(finite, default=math.nan)})
    rows.sort(
        key=lambda row: -float(row["max_abs_rho"]) if math.isfinite(row["max_abs_rho"]) else 1.0
    )
    return rows


def _metric_figure(
    out_dir: Path, name: str, column: FloatArray, limit: float | None, unit: str
) -> str | None:
    finite = column[np.isfinite(column)]
    if finite.size == 0:
        return None
    plt = pyplot()
    figure, (hist, ecdf) = plt.subplots(1, 2, figsize=(9.0, 3.4))
    hist.hist(finite, bins=min(60, max(10, int(math.sqrt(finite.size)))), color="#4477aa")
    hist.set_xlabel(f"{name} [{unit}]")
    hist.set_ylabel("runs")
    ordered = np.sort(finite)
    # over all the runs given: the inf / undefined ones keep the curve below 1
    ecdf.step(ordered, np.arange(1, ordered.size + 1) / column.size, where="post", color="#4477aa")
    ecdf.set_xlabel(f"{name} [{unit}]")
    ecdf.set_ylabel("fraction of runs <= x")
    ecdf.set_ylim(0.0, 1.02)
    if limit is not None:
        for axis in (hist, ecdf):
            axis.axvline(limit, color="#cc3311", linestyle="--", label=f"requirement {limit:g}")
        ecdf.legend(loc="lower right", fontsize=8)
    for axis in (hist, ecdf):
        axis.grid(alpha=0.3)
    infinite = column.size - finite.size
    shown = f"{finite.size} runs" + (
        f", {infinite} more inf or undefined (not drawn)" if infinite else ""
    )
    figure.suptitle(f"{name}: {shown}", fontsize=10)
    figure.tight_layout()
    file = f"metric_{name}.png"
    figure.savefig(out_dir / file, dpi=90)
    plt.close(figure)
    return file


def _scatter_figure(out_dir: Path, table: CampaignTable, units: dict[str, str]) -> str | None:
    if not table.values:
        return None
    if table.requirements:
        y, label = table.worst_ratio, "worst metric / limit"
    else:
        name, y = next(iter(table.metrics.items()))
        label = name
    names = list(table.values)
    columns = min(4, len(names))
    rows = math.ceil(len(names) / columns)
    plt = pyplot()
    figure, axes = plt.subplots(rows, columns, figsize=(3.2 * columns, 2.6 * rows), squeeze=False)
    finite = np.isfinite(y)
    for axis, name in zip(axes.flat, names, strict=False):
        x = table.values[name]
        axis.scatter(x[finite], y[finite], s=4, alpha=0.5, color="#4477aa")
        if (~finite).any():  # failed, or a metric undefined (never settled): drawn at the top
            top = float(np.nanmax(y[finite])) * 1.05 if finite.any() else 1.0
            axis.scatter(
                x[~finite],
                np.full(np.count_nonzero(~finite), top),
                s=10,
                marker="x",
                color="#cc3311",
                label="failed or undefined (inf)",
            )
            if axis is axes.flat[0]:
                axis.legend(fontsize=6, loc="lower right")
        if table.requirements:
            axis.axhline(1.0, color="#cc3311", linestyle="--", linewidth=0.8)
        axis.set_xlabel(f"{name} [{units.get(name, '')}]", fontsize=7)
        axis.set_ylabel(label, fontsize=7)
        axis.tick_params(labelsize=6)
        axis.grid(alpha=0.3)
    for axis in list(axes.flat)[len(names) :]:
        axis.set_visible(False)
    figure.tight_layout()
    file = "worst_vs_parameters.png"
    figure.savefig(out_dir / file, dpi=90)
    plt.close(figure)
    return file


def _sensitivity_figure(out_dir: Path, ranking: list[dict[str, Any]]) -> str | None:
    shown = [row for row in ranking if math.isfinite(row["max_abs_rho"])]
    if not shown:
        return None
    plt = pyplot()
    metrics = list(shown[0]["rho"])
    figure, axis = plt.subplots(figsize=(8.0, 0.35 * len(shown) * len(metrics) ** 0.5 + 1.5))
    height = 0.8 / len(metrics)
    positions = np.arange(len(shown))[::-1]
    for k, metric in enumerate(metrics):
        values = [row["rho"][metric] for row in shown]
        axis.barh(positions + k * height, values, height=height, label=metric)
    axis.set_yticks(positions + 0.4 - height / 2)
    axis.set_yticklabels([row["parameter"] for row in shown], fontsize=7)
    axis.axvline(0.0, color="black", linewidth=0.6)
    axis.set_xlim(-1.0, 1.0)
    axis.set_xlabel("Spearman rank correlation")
    axis.legend(fontsize=7, loc="lower right")
    axis.grid(alpha=0.3, axis="x")
    figure.tight_layout()
    file = "sensitivity.png"
    figure.savefig(out_dir / file, dpi=90)
    plt.close(figure)
    return file


def _fmt(value: Any) -> str:
    if value is None:
        return "–"
    if isinstance(value, float):
        if not math.isfinite(value):
            return "–" if math.isnan(value) else ("inf" if value > 0 else "-inf")
        return f"{value:.4g}"
    return str(value)


def write_report(
    out_dir: Path,
    campaign: Campaign,
    table: CampaignTable,
    summary: dict[str, Any],
    *,
    metric_units: dict[str, str],
    parameter_units: dict[str, str],
) -> Path:
    """Write ``report.md`` and its PNGs into ``out_dir``; return the report's path."""
    limits = {r.metric: r.max for r in table.requirements}
    lines = [
        f"# Monte Carlo campaign `{campaign.name}`",
        "",
        campaign.description.strip() or "",
        "",
        f"- {table.n_runs} runs, master seed {campaign.master_seed}, scenario"
        f" `{campaign.case.scenario}` ({campaign.case.model}),"
        f" design `{summary.get('design_id', '')[:12]}`",
        f"- flown in {summary['elapsed_s']:.1f} s on {summary.get('workers', '?')} Dask worker(s)"
        f" ({_fmt(summary.get('runs_per_minute'))} runs/min, batches of {campaign.batch_size})",
        f"- failed runs (raised): {summary['failed_runs']}",
        f"- **pass rate {summary['pass_rate']:.4f}** ({summary['passed_runs']}/{table.n_runs});"
        f" {summary['pass_rate_bound']}: **{summary['pass_rate_lower_bound_95']:.4f}**",
        "",
        "## Requirements",
        "",
        "| metric | limit | unit | passed | pass rate | 95 % lower bound |",
        "|---|---|---|---|---|---|",
    ]
    for requirement in summary["requirements"]:
        lines.append(
            f"| {requirement['metric']} | {requirement['max']:g} | {requirement['unit']} |"
            f" {requirement['passed']} | {requirement['pass_rate']:.4f} |"
            f" {requirement['pass_rate_lower_bound_95']:.4f} |"
        )
    lines += [
        "",
        "## Dispersions",
        "",
        "| parameter | unit | distribution |",
        "|---|---|---|",
    ]
    for dispersion in campaign.dispersions:
        lines.append(
            f"| {dispersion.parameter} | {parameter_units.get(dispersion.parameter, '')} |"
            f" {dispersion.describe()} |"
        )
    lines += [
        "",
        "## Metrics",
        "",
        "Quantiles over all runs; a failed run or an undefined value (e.g. never settled)"
        " counts as inf (the last column says how many).",
        "",
        "| metric | unit | P50 | P95 | P99 | max | max in run | inf runs |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for name, entry in summary["metrics"].items():
        lines.append(
            f"| {name} | {entry['unit']} | {_fmt(entry['p50'])} | {_fmt(entry['p95'])} |"
            f" {_fmt(entry['p99'])} | {_fmt(entry['max'])} | {_fmt(entry['max_run'])} |"
            f" {entry.get('infinite_runs', 0)} |"
        )
    lines.append("")
    flown = ~table.failed
    for name, column in table.metrics.items():
        shown = column[flown & np.isfinite(column)]
        if name not in limits and (shown.size == 0 or np.ptp(shown) == 0):
            continue  # a constant metric without a requirement says nothing as a histogram
        file = _metric_figure(
            out_dir, name, column[flown], limits.get(name), metric_units.get(name, "")
        )
        if file:
            lines += [f"![{name}]({file})", ""]
    ranking = sensitivity(table)
    if ranking:
        lines += ["## Worst metric against each dispersed parameter", ""]
        scatter = _scatter_figure(out_dir, table, parameter_units)
        if scatter:
            lines += [f"![worst metric vs parameters]({scatter})", ""]
        metrics = list(ranking[0]["rho"])
        lines += [
            "## Sensitivity ranking (Spearman rank correlation)",
            "",
            "| rank | parameter | " + " | ".join(metrics) + " |",
            "|---|---|" + "---|" * len(metrics),
        ]
        for rank, row in enumerate(ranking, 1):
            lines.append(
                f"| {rank} | {row['parameter']} | "
                + " | ".join(_fmt(row["rho"][m]) for m in metrics)
                + " |"
            )
        lines.append("")
        figure = _sensitivity_figure(out_dir, ranking)
        if figure:
            lines += [f"![sensitivity]({figure})", ""]
    worst = worst_runs(table, WORST_LISTED)
    shown_metrics = [r.metric for r in table.requirements] or list(table.metrics)[:3]
    lines += [
        "## Worst runs",
        "",
        "Re-fly them through the ROS processes with `montecarlo refly DIR --worst K`;"
        " one alone with `montecarlo rerun DIR --run N`.",
        "",
        "| run | seed | worst ratio | " + " | ".join(shown_metrics) + " | error |",
        "|---|---|---|" + "---|" * len(shown_metrics) + "---|",
    ]
    ratio = table.worst_ratio
    for run in worst:
        k = int(np.nonzero(table.runs == run)[0][0])
        lines.append(
            f"| {run} | {int(table.seeds[k])} | {_fmt(float(ratio[k]))} | "
            + " | ".join(
                _fmt(float(table.metrics[m][k])) if m in table.metrics else "–"
                for m in shown_metrics
            )
            + f" | {table.errors[k] or ''} |"
        )
    lines.append("")
    path = out_dir / "report.md"
    path.write_text("\n".join(lines), encoding="utf-8")
    return path
