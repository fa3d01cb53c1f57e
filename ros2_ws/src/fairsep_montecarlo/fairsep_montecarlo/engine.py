"""A campaign from start to end: resolve the design, fly every run on Dask, write the results.

Output directory (``campaigns/<UTC>-<name>/`` by default)::

    campaign.yaml   the campaign as flown (``runs`` as overridden by --runs)
    gains.yaml      the design every run flies (a ``synthesize`` gains file: refly feeds it to
                    the controller node)
    runs.parquet    one row per run (results.py)
    summary.json    pass rate + Clopper-Pearson bound, P50/P95/P99/max per metric
    report.md       + PNGs (report.py)
"""

from __future__ import annotations

import datetime as dt
import math
import time
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from fairsep_common.design import Design
from fairsep_common.gains_file import write_gains_yaml
from fairsep_montecarlo.campaign import Campaign, CampaignError, parse_campaign
from fairsep_montecarlo.results import (
    CampaignTable,
    read_table,
    summarise,
    worst_runs,
    write_summary,
    write_table,
)
from fairsep_montecarlo.runner import (
    NOISE_SEED,
    error_text,
    execute,
    fly_dispersed_batch,
    merge_outcomes,
    noise_seeds,
)
from fairsep_montecarlo.sampling import run_seeds, sample_run, sample_runs

__all__ = [
    "CAMPAIGN_FILE",
    "GAINS_FILE",
    "CampaignOutput",
    "batch_case",
    "default_out_dir",
    "load_output",
    "rerun",
    "resolve_design",
    "run_campaign",
]

CAMPAIGN_FILE = "campaign.yaml"
GAINS_FILE = "gains.yaml"
TABLE_FILE = "runs.parquet"
SUMMARY_FILE = "summary.json"
REPORT_FILE = "report.md"
#: Runs listed in the report's worst-runs table.
WORST_LISTED = 10


@dataclass(frozen=True)
class CampaignOutput:
    """What a finished campaign wrote."""

    out_dir: Path
    table: CampaignTable
    summary: dict[str, Any]


def default_out_dir(campaign: Campaign, root: Path = Path("campaigns")) -> Path:
    """``campaigns/<UTC stamp>-<name>``."""
    stamp = dt.datetime.now(dt.UTC).strftime("%Y%m%dT%H%M%SZ")
    return root / f"{stamp}-{campaign.name}"


def resolve_design(campaign: Campaign) -> Design:
    """The certified design the campaign flies, re-checked as the controller node does.

    Raises:
        CampaignError: the gains file or the named design cannot be used (names the key).
    """
    from fairsep_common.errors import FairsepError  # noqa: PLC0415
    from fairsep_control.core.design_source import resolve_design as node_design  # noqa: PLC0415

    case = campaign.case
    try:
        design, _ = node_design({}, case.gains or "", case.design or "default")
    except FairsepError as error:
        key = "case.gains" if case.gains else "case.design"
        raise CampaignError(f"{campaign.source}: {key}: {error}") from None
    return design


def batch_case(campaign: Campaign, gains_path: Path) -> Any:
    """The ``fairsep_montecarlo.batch_case.BatchCase`` of a campaign flying the given gains file."""
    from fairsep_montecarlo.batch_case import BatchCase  # noqa: PLC0415

    case = campaign.case
    options: dict[str, Any] = {}
    if case.u_limit_rad is not None:
        options["u_limit_rad"] = case.u_limit_rad
    return BatchCase(
        scenario=case.scenario,
        design=str(gains_path.resolve()),
        model=case.model,  # type: ignore[arg-type]
        duration_s=case.duration_s,
        control_rate_hz=case.control_rate_hz,
        substeps=case.substeps,
        **options,
    )


def metric_units() -> dict[str, str]:
    """Unit of every metric (from mcphys's METRICS table)."""
    from fairsep_montecarlo.run_metrics import METRICS  # noqa: PLC0415

    return {name: spec.unit for name, spec in METRICS.items()}


def parameter_units() -> dict[str, str]:
    """Unit of every dispersable parameter (from mcphys's PARAMETERS table)."""
    from fairsep_montecarlo.dispersion_parameters import PARAMETERS  # noqa: PLC0415

    return {name: spec.unit for name, spec in PARAMETERS.items()}


def _prepare_dir(campaign: Campaign, out_dir: Path, design: Design) -> Path:
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise CampaignError(f"--out {out_dir}: cannot create it: {error}") from None
    if (out_dir / TABLE_FILE).exists():
        raise CampaignError(f"--out {out_dir}: holds a campaign already ({TABLE_FILE})")
    raw = dict(campaign.raw)
    case = dict(raw.get("case") or {})
    if campaign.case.gains is not None:
        case["gains"] = campaign.case.gains  # absolute: the copy is read from out_dir
    scenario = Path(campaign.case.scenario).expanduser()
    if scenario.suffix in (".yaml", ".yml") and scenario.is_file():
        case["scenario"] = str(scenario.resolve())
    if case:
        raw["case"] = case
    (out_dir / CAMPAIGN_FILE).write_text(yaml.safe_dump(raw, sort_keys=False), encoding="utf-8")
    gains = out_dir / GAINS_FILE
    write_gains_yaml(design, gains)
    return gains


def run_campaign(
    campaign: Campaign,
    out_dir: Path,
    *,
    client: Any | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: bool = True,
    report: bool = True,
) -> CampaignOutput:
    """Fly a campaign and write its outputs; return them.

    Args:
        campaign: the validated campaign.
        out_dir: where to write (created).
        client: an existing ``distributed.Client`` (tests); else one is made from
            ``scheduler`` (tcp://host:port) or a LocalCluster of ``workers``.
        workers: local worker processes (default: one per core).
        scheduler: address of an existing Dask scheduler.
        progress: tqdm progress bar on stderr.
        report: write report.md and its PNGs.
    """
    if campaign.mode == "switching_stress":
        from fairsep_montecarlo.switching import run_switching_campaign  # noqa: PLC0415

        output: CampaignOutput = run_switching_campaign(
            campaign,
            out_dir,
            client=client,
            workers=workers,
            scheduler=scheduler,
            progress=progress,
            report=report,
        )
        return output
    design = resolve_design(campaign)
    gains = _prepare_dir(campaign, out_dir, design)
    case = batch_case(campaign, gains)
    seeds = run_seeds(campaign.master_seed, campaign.runs)
    started = time.perf_counter()
    outcomes, n_workers = execute(
        fly_dispersed_batch,
        (case, campaign.dispersions),
        seeds,
        campaign.batch_size,
        client=client,
        workers=workers,
        scheduler=scheduler,
        progress=progress,
    )
    elapsed = time.perf_counter() - started
    merged = merge_outcomes(outcomes, campaign.runs)
    table = CampaignTable(
        runs=merged.indices,
        seeds=merged.seeds,
        values=sample_runs(campaign.dispersions, merged.seeds),
        metrics=merged.metrics,
        errors=merged.errors,
        requirements=campaign.requirements,
    )
    write_table(table, out_dir / TABLE_FILE)
    summary = summarise(
        table,
        campaign,
        elapsed,
        metric_units(),
        {
            "workers": n_workers,
            "batch_size": campaign.batch_size,
            "design_id": design.id,
            "scenario": campaign.case.scenario,
            "model": campaign.case.model,
            "dispersions": {d.parameter: d.describe() for d in campaign.dispersions},
            "worst_runs": worst_runs(table, WORST_LISTED),
        },
    )
    write_summary(summary, out_dir / SUMMARY_FILE)
    if report:
        from fairsep_montecarlo.report import write_report  # noqa: PLC0415

        write_report(
            out_dir,
            campaign,
            table,
            summary,
            metric_units=metric_units(),
            parameter_units=parameter_units(),
        )
    return CampaignOutput(out_dir, table, summary)


def load_output(out_dir: Path) -> tuple[Campaign, CampaignTable]:
    """The campaign and table a finished campaign directory holds.

    Raises:
        CampaignError: the directory is not a finished campaign.
    """
    campaign_file, table_file = out_dir / CAMPAIGN_FILE, out_dir / TABLE_FILE
    if not campaign_file.is_file() or not table_file.is_file():
        raise CampaignError(
            f"{out_dir}: not a campaign directory (no {CAMPAIGN_FILE} / {TABLE_FILE})"
        )
    data = yaml.safe_load(campaign_file.read_text(encoding="utf-8"))
    campaign = parse_campaign(data, str(campaign_file), source_dir=out_dir)
    return campaign, read_table(table_file)


#: How far a rerun's metric may lie from its row: rounding only. The row comes from the compiled
#: batch kernel, the rerun from the one-run reference path; numpy's SIMD kernels round the two
#: differently by an ulp on some hosts (seen on AVX-512, 2026-12-21), a different run by far more.
RERUN_REL_TOL = 1e-12


def same_to_rounding(row_value: Any, rerun_value: Any) -> bool:
    """Whether a rerun's value is its row's (floats: within ``RERUN_REL_TOL``, NaN = NaN)."""
    if isinstance(row_value, float) and isinstance(rerun_value, float):
        if math.isnan(row_value) or math.isnan(rerun_value):
            return math.isnan(row_value) and math.isnan(rerun_value)
        return math.isclose(row_value, rerun_value, rel_tol=RERUN_REL_TOL, abs_tol=1e-15)
    return bool(row_value == rerun_value)


def rerun(out_dir: Path, run: int) -> dict[str, Any]:
    """Fly one run of a finished campaign again from its seed alone; its row as a mapping.

    The dispersed values are re-sampled from the saved seed (not read from the table), flown by
    the reference path ``fly_one``; the caller compares with the table's row.

    Raises:
        CampaignError: no such campaign directory or run.
    """
    campaign, table = load_output(out_dir)
    if run not in set(table.runs.tolist()):
        raise CampaignError(f"--run {run}: the campaign has runs 0..{table.n_runs - 1}")
    row = table.row(run)
    seed = int(row["seed"])
    if campaign.mode == "switching_stress":
        from fairsep_montecarlo.switching import rerun_switching  # noqa: PLC0415

        return rerun_switching(campaign, out_dir / GAINS_FILE, run, seed)
    from fairsep_montecarlo.reference_flight import fly_one  # noqa: PLC0415

    values = sample_run(campaign.dispersions, seed)
    case = batch_case(campaign, out_dir / GAINS_FILE)
    flown: Mapping[str, float] = {**values, NOISE_SEED: float(noise_seeds([seed])[0])}
    result: dict[str, Any] = {"run": run, "seed": seed, **values}
    try:
        result.update({name: float(v) for name, v in fly_one(case, flown).items()})
        result["error"] = None
    except Exception as error:
        result.update({name: float("nan") for name in table.metrics})
        result["error"] = error_text(error)
    return result


def check_seed(master_seed: int, run: int, seed: int) -> bool:
    """Whether ``seed`` is run ``run``'s seed under ``master_seed``."""
    return int(run_seeds(master_seed, run + 1)[run]) == seed
