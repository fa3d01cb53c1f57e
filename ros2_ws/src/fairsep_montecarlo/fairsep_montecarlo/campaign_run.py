"""A campaign from start to end: resolve the design, fly every run on Dask, write the results.

The output directory's layout is :mod:`fairsep_montecarlo.campaign_output`'s; the runs are flown
in batches by :mod:`fairsep_montecarlo.batch_execution`.
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from fairsep_montecarlo.batch_execution import (
    NOISE_SEED,
    error_text,
    execute,
    fly_dispersed_batch,
    merge_outcomes,
    noise_seeds,
)
from fairsep_montecarlo.campaign import Campaign, CampaignError
from fairsep_montecarlo.campaign_output import (
    GAINS_FILE,
    SUMMARY_FILE,
    TABLE_FILE,
    CampaignOutput,
    load_output,
    prepare_output_dir,
    resolve_design,
)
from fairsep_montecarlo.results import (
    CampaignTable,
    summarise,
    worst_runs,
    write_summary,
    write_table,
)
from fairsep_montecarlo.sampling import run_seeds, sample_run, sample_runs

__all__ = [
    "batch_case",
    "check_seed",
    "rerun",
    "run_campaign",
    "same_to_rounding",
]

#: Runs listed in the report's worst-runs table.
WORST_LISTED = 10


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
    gains = prepare_output_dir(campaign, out_dir, design)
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
