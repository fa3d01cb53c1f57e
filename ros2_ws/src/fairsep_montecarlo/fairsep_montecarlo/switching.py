"""Switching stress: random switching sequences on the linear plants.

No separation physics: each run is a random sequence of configurations (the first drawn at
random, then alternating) with dwell times drawn uniformly from ``dwell_s``, flown on the linear
switched plant x' = (A_j + D_j F E_j) x + B_j u, u = K_j x, by its exact discretisation
x_{k+1} = expm((A_j + D_j F E_j + B_j K_j) h) x_k at step h, for two designs on the same
sequence:

* ``flight``: the campaign's certified design (one common Lyapunov function for both
  configurations, the paper's Theorem 2/4: bounded under *arbitrary* switching);
* ``comparator``: per-configuration pole placement (``scipy.signal.place_poles`` on each
  (A_j, B_j) with the campaign's poles): each configuration alone is stable, nothing is said about
  switching between them.

Per run and design: ``max_growth`` = max_k ||x_k|| / ||x_0||, ``final_growth`` = ||x_N|| /
||x_0||; a run is bounded when max_growth <= ``bounded_growth`` (a requirement per design, so
the summary's per-requirement pass rates are the bounded fractions). The paper's central claim,
made measurable.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from fairsep_common.design import Design
from fairsep_common.gains_file import load_gains_yaml
from fairsep_common.plant import SwitchedPlant, load_plant
from fairsep_montecarlo.campaign import Campaign, CampaignError, Requirement, SwitchingStressSpec
from fairsep_montecarlo.results import CampaignTable

__all__ = [
    "DESIGNS",
    "SwitchingCase",
    "comparator_gains",
    "fly_switching_batch",
    "rerun_switching",
    "run_switching_campaign",
]

FloatArray = npt.NDArray[np.float64]
DESIGNS = ("flight", "comparator")
SWITCHING_METRICS = (
    "flight.max_growth",
    "flight.final_growth",
    "comparator.max_growth",
    "comparator.final_growth",
    "switches",
    "mean_dwell_s",
)
SWITCHING_UNITS = {name: "1" for name in SWITCHING_METRICS} | {"mean_dwell_s": "s"}
#: What each run draws (its dispersed "values" columns).
FACTOR = "uncertainty.factor"
FIRST_MODE = "first_mode"


@dataclass(frozen=True)
class SwitchingCase:
    """What every run of a switching-stress batch shares (picklable)."""

    plant: SwitchedPlant
    gains: dict[str, tuple[FloatArray, ...]]
    spec: SwitchingStressSpec


def comparator_gains(plant: SwitchedPlant, spec: SwitchingStressSpec) -> tuple[FloatArray, ...]:
    """Per-configuration pole placement: K_j with eig(A_j + B_j K_j) = the campaign's poles.

    Raises:
        CampaignError: a mode has no poles, or place_poles cannot place them.
    """
    from scipy.signal import place_poles  # noqa: PLC0415

    gains = []
    for mode in plant.modes:
        poles = spec.comparator_poles.get(mode.name)
        if poles is None:
            raise CampaignError(
                f"switching_stress.comparator_poles: no poles for configuration {mode.name!r}"
                f" (the plant's: {', '.join(plant.mode_names)})"
            )
        try:
            placed = place_poles(mode.A, mode.B, np.array(poles))
        except ValueError as error:
            raise CampaignError(
                f"switching_stress.comparator_poles.{mode.name}: place_poles: {error}"
            ) from None
        gains.append(-np.real(np.asarray(placed.gain_matrix, dtype=complex)))  # u = K x
    return tuple(gains)


def make_case(campaign: Campaign, design: Design) -> SwitchingCase:
    """The shared case: plant (the spec's, else the design's), flight and comparator gains."""
    spec = campaign.switching
    assert spec is not None
    plant_name = spec.plant or design.plant
    try:
        plant = load_plant(plant_name)
    except Exception as error:
        raise CampaignError(f"{campaign.source}: switching_stress.plant: {error}") from None
    if len(spec.initial_state) != plant.n_states:
        raise CampaignError(
            f"{campaign.source}: switching_stress.initial_state: {plant.n_states} values needed"
        )
    missing = [name for name in plant.mode_names if name not in design.gains]
    if missing:
        raise CampaignError(
            f"{campaign.source}: the design has no gains for configuration(s) {missing}"
        )
    flight = tuple(np.asarray(design.gains[name], dtype=float) for name in plant.mode_names)
    return SwitchingCase(
        plant, {"flight": flight, "comparator": comparator_gains(plant, spec)}, spec
    )


def _draws(spec: SwitchingStressSpec, seed: int) -> tuple[npt.NDArray[np.int64], float, int]:
    """A run's mode per step (0-based), its constant uncertainty factor and its first mode."""
    rng = np.random.default_rng(np.random.SeedSequence(int(seed)))
    n_steps = round(spec.duration_s / spec.step_s)
    factor = float(rng.uniform(-1.0, 1.0)) if spec.uncertainty else 0.0
    first = int(rng.integers(0, 2))
    modes = np.empty(n_steps, dtype=np.int64)
    k, mode = 0, first
    low, high = spec.dwell_s
    while k < n_steps:
        dwell = max(1, round(float(rng.uniform(low, high)) / spec.step_s))
        modes[k : k + dwell] = mode
        k += dwell
        mode = 1 - mode
    return modes, factor, first


def _transition(case: SwitchingCase, gains: tuple[FloatArray, ...], factor: float) -> FloatArray:
    """expm(A_cl_j h) per mode: shape (modes, n, n)."""
    from scipy.linalg import expm  # noqa: PLC0415

    out = []
    for mode, K in zip(case.plant.modes, gains, strict=True):
        A = mode.A
        if mode.is_uncertain and factor != 0.0:
            p, q = mode.uncertainty_shape
            A = mode.state_matrix(factor * np.eye(p, q))
        out.append(expm((A + mode.B @ K) * case.spec.step_s))
    return np.array(out)


def fly_switching(
    case: SwitchingCase, seeds: list[int] | tuple[int, ...], trace_every: int = 0
) -> tuple[dict[str, FloatArray], dict[str, FloatArray], dict[str, list[FloatArray]]]:
    """Fly runs: (values per run, metrics per run, ||x|| traces if trace_every > 0)."""
    n = len(seeds)
    draws = [_draws(case.spec, seed) for seed in seeds]
    modes = np.array([d[0] for d in draws])
    values = {
        FACTOR: np.array([d[1] for d in draws]),
        FIRST_MODE: np.array([float(d[2]) for d in draws]),
    }
    switches = np.count_nonzero(np.diff(modes, axis=1), axis=1).astype(float)
    metrics: dict[str, FloatArray] = {
        "switches": switches,
        "mean_dwell_s": case.spec.duration_s / (switches + 1.0),
    }
    traces: dict[str, list[FloatArray]] = {}
    x0 = np.array(case.spec.initial_state, dtype=float)
    norm0 = float(np.linalg.norm(x0))
    rows = np.arange(n)
    for design in DESIGNS:
        phi = np.array([_transition(case, case.gains[design], d[1]) for d in draws])
        x = np.tile(x0, (n, 1))
        peak = np.ones(n)
        trace: list[FloatArray] = []
        with np.errstate(over="ignore", invalid="ignore"):
            for k in range(modes.shape[1]):
                x = np.einsum("rij,rj->ri", phi[rows, modes[:, k]], x)
                norm = np.linalg.norm(x, axis=1) / norm0
                peak = np.fmax(peak, norm)
                if trace_every and k % trace_every == 0:
                    trace.append(norm)
        metrics[f"{design}.max_growth"] = np.where(np.isfinite(peak), peak, np.inf)
        final = np.linalg.norm(x, axis=1) / norm0
        metrics[f"{design}.final_growth"] = np.where(np.isfinite(final), final, np.inf)
        if trace_every:
            traces[design] = list(np.array(trace).T)
    return values, metrics, traces


def fly_switching_batch(
    case: SwitchingCase, indices: tuple[int, ...], seeds: tuple[int, ...]
) -> Any:
    """The Dask task of a switching-stress campaign (seeds in, metrics out)."""
    from fairsep_montecarlo.batch_execution import (  # noqa: PLC0415
        BatchOutcome,
        error_text,
        worker_name,
    )

    try:
        values, metrics, _ = fly_switching(case, list(seeds))
        errors: tuple[str | None, ...] = tuple(None for _ in indices)
    except Exception as error:
        values, metrics = {}, {}
        errors = tuple(error_text(error) for _ in indices)
    return BatchOutcome(tuple(indices), tuple(seeds), values, metrics, errors, worker_name())


def requirements(spec: SwitchingStressSpec) -> tuple[Requirement, ...]:
    """Bounded: max growth <= bounded_growth, one requirement per design."""
    return tuple(Requirement(f"{design}.max_growth", spec.bounded_growth) for design in DESIGNS)


def run_switching_campaign(
    campaign: Campaign,
    out_dir: Path,
    *,
    client: Any | None,
    workers: int | None,
    scheduler: str | None,
    progress: bool,
    report: bool,
) -> Any:
    """Fly a switching-stress campaign on Dask and write table, summary and report."""
    from fairsep_montecarlo import campaign_output  # noqa: PLC0415
    from fairsep_montecarlo.batch_execution import execute, merge_outcomes  # noqa: PLC0415
    from fairsep_montecarlo.results import (  # noqa: PLC0415
        summarise,
        worst_runs,
        write_summary,
        write_table,
    )
    from fairsep_montecarlo.sampling import run_seeds  # noqa: PLC0415

    spec = campaign.switching
    assert spec is not None
    design = campaign_output.resolve_design(campaign)
    campaign_output.prepare_output_dir(campaign, out_dir, design)
    case = make_case(campaign, design)
    seeds = run_seeds(campaign.master_seed, campaign.runs)
    started = time.perf_counter()
    outcomes, n_workers = execute(
        fly_switching_batch,
        (case,),
        seeds,
        campaign.batch_size,
        client=client,
        workers=workers,
        scheduler=scheduler,
        progress=progress,
        label="switching runs",
    )
    elapsed = time.perf_counter() - started
    merged = merge_outcomes(outcomes, campaign.runs)
    table = CampaignTable(
        runs=merged.indices,
        seeds=merged.seeds,
        values=merged.values,
        metrics=merged.metrics,
        errors=merged.errors,
        requirements=requirements(spec),
    )
    write_table(table, out_dir / campaign_output.TABLE_FILE)
    bounded = {design: _bounded_summary(table, design, spec.bounded_growth) for design in DESIGNS}
    gains = {
        design: {
            name: case.gains[design][j].ravel().tolist()
            for j, name in enumerate(case.plant.mode_names)
        }
        for design in DESIGNS
    }
    summary = summarise(
        table,
        campaign,
        elapsed,
        SWITCHING_UNITS,
        {
            "workers": n_workers,
            "batch_size": campaign.batch_size,
            "design_id": design.id,
            "plant": spec.plant or design.plant,
            "dwell_s": list(spec.dwell_s),
            "bounded": bounded,
            "gains": gains,
            "comparator_poles": {
                m: [str(p) for p in poles] for m, poles in spec.comparator_poles.items()
            },
            "worst_runs": worst_runs(table, 10),
        },
    )
    write_summary(summary, out_dir / campaign_output.SUMMARY_FILE)
    if report:
        from fairsep_montecarlo.report import write_report  # noqa: PLC0415

        path = write_report(
            out_dir, campaign, table, summary, metric_units=SWITCHING_UNITS, parameter_units={}
        )
        _append_switching_section(path, out_dir, case, table, summary)
    return campaign_output.CampaignOutput(out_dir, table, summary)


def _bounded_summary(table: CampaignTable, design: str, limit: float) -> dict[str, Any]:
    from fairsep_montecarlo.results import clopper_pearson_lower  # noqa: PLC0415

    growth = table.metrics.get(f"{design}.max_growth", np.full(table.n_runs, np.inf))
    ok = np.isfinite(growth) & (growth <= limit) & ~table.failed
    k = int(np.count_nonzero(ok))
    final = table.metrics.get(f"{design}.final_growth", np.full(table.n_runs, np.nan))
    return {
        "bounded_runs": k,
        "bounded_fraction": k / table.n_runs if table.n_runs else float("nan"),
        "bounded_fraction_lower_bound_95": clopper_pearson_lower(k, table.n_runs),
        "max_growth": float(np.max(growth)) if growth.size else float("nan"),
        "median_final_growth": float(np.median(final)) if final.size else float("nan"),
    }


def _append_switching_section(
    path: Path, out_dir: Path, case: SwitchingCase, table: CampaignTable, summary: dict[str, Any]
) -> None:
    """The verdict (which design stays bounded) and ||x(t)|| of the comparator's worst runs."""
    from fairsep_montecarlo.report import pyplot  # noqa: PLC0415

    spec = case.spec
    growth = table.metrics["comparator.max_growth"]
    worst = [int(i) for i in np.argsort(-np.where(np.isfinite(growth), growth, 1e300))[:5]]
    seeds = [int(table.seeds[i]) for i in worst]
    every = max(1, round(0.01 / spec.step_s))
    _, _, traces = fly_switching(case, seeds, trace_every=every)
    plt = pyplot()
    figure, axis = plt.subplots(figsize=(8.0, 3.6))
    t = np.arange(len(traces["flight"][0])) * every * spec.step_s
    for j, run in enumerate(worst):
        axis.semilogy(
            t,
            traces["comparator"][j],
            color="#cc3311",
            alpha=0.7,
            label="pole placement per mode" if j == 0 else None,
        )
        axis.semilogy(
            t,
            traces["flight"][j],
            color="#4477aa",
            alpha=0.7,
            label="flight design (common Lyapunov)" if j == 0 else None,
        )
        del run
    axis.axhline(
        spec.bounded_growth,
        color="black",
        linestyle="--",
        linewidth=0.8,
        label=f"bounded limit {spec.bounded_growth:g}",
    )
    axis.set_xlabel("t [s]")
    axis.set_ylabel("||x(t)|| / ||x0||")
    axis.set_title("the comparator's 5 worst switching sequences, both designs", fontsize=10)
    axis.legend(fontsize=8)
    axis.grid(alpha=0.3, which="both")
    figure.tight_layout()
    figure.savefig(out_dir / "switching_norms.png", dpi=90)
    plt.close(figure)
    lines = [
        "",
        "## Which design stays bounded",
        "",
        f"Random switching between {', '.join(case.plant.mode_names)} on the linear plant"
        f" `{summary['plant']}`, dwell uniform in [{spec.dwell_s[0]:g}, {spec.dwell_s[1]:g}] s,"
        f" {spec.duration_s:g} s per run, exact discretisation at {spec.step_s:g} s"
        + (", constant F in [-1, 1] per run" if spec.uncertainty else ", F = 0")
        + f". Bounded: max ||x(t)|| / ||x0|| <= {spec.bounded_growth:g}.",
        "",
        "| design | bounded runs | fraction | 95 % lower bound | max growth"
        " | median final growth |",
        "|---|---|---|---|---|---|",
    ]
    for design in DESIGNS:
        entry = summary["bounded"][design]
        lines.append(
            f"| {design} | {entry['bounded_runs']}/{table.n_runs} |"
            f" {entry['bounded_fraction']:.4f} | {entry['bounded_fraction_lower_bound_95']:.4f} |"
            f" {entry['max_growth']:.3g} | {entry['median_final_growth']:.3g} |"
        )
    lines += ["", "Gains (u = K x):", ""]
    for design in DESIGNS:
        for j, name in enumerate(case.plant.mode_names):
            eig = np.linalg.eigvals(
                case.plant.modes[j].A + case.plant.modes[j].B @ case.gains[design][j]
            )
            lines.append(
                f"- {design}, {name}: K ="
                f" {np.array2string(case.gains[design][j].ravel(), precision=4)},"
                f" closed-loop eigenvalues {np.array2string(eig, precision=3)}"
            )
    lines += ["", "![norms](switching_norms.png)", ""]
    with path.open("a", encoding="utf-8") as handle:
        handle.write("\n".join(lines))


def rerun_switching(campaign: Campaign, gains_path: Path, run: int, seed: int) -> dict[str, Any]:
    """One switching-stress run again from its seed (the same arithmetic as its batch)."""
    design = load_gains_yaml(gains_path)
    case = make_case(campaign, design)
    values, metrics, _ = fly_switching(case, [seed])
    row: dict[str, Any] = {"run": run, "seed": seed}
    row.update({name: float(column[0]) for name, column in values.items()})
    row.update({name: float(column[0]) for name, column in metrics.items()})
    row["error"] = None
    return row
