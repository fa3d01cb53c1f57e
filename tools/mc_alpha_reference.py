"""Diagnose the example campaign's alpha and settling metrics: fixed trims vs the trim schedule.

Flies chosen runs of a dispersion campaign on the reference path (``fly_one``'s loop:
``Simulation`` under ``SwitchingSupervisor``, the campaign's seeds) twice: about the scenario's
trim schedule and about the paper's fixed operating points. Per run it prints what the
controller flies about (the scheduled alpha0 at t0, the fixed alpha0 of the metric), the peak
alpha deviation measured against both references (the nominal fixed trim: the metric as it was;
the flown scheduled point at each state: the metric as it is now), the steady offset of alpha
before t0 from each reference, and the 2 % omega_z settling time.

Usage (from the repository root)::

    source tools/env.sh && .venv/bin/python tools/mc_alpha_reference.py --runs 3,36,101 [--json]
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import sys
from typing import Any

import numpy as np
import numpy.typing as npt

from fairsep_common.settling import SETTLING_BAND, settling_time
from fairsep_montecarlo.batch_case import (
    BatchCase,
    case_supervisor,
    dispersed_simulation,
    prepare_case,
)
from fairsep_montecarlo.batch_execution import noise_seeds
from fairsep_montecarlo.campaign import load_campaign
from fairsep_montecarlo.campaign_output import resolve_design
from fairsep_montecarlo.dispersions import controller_dispersion
from fairsep_montecarlo.sampling import run_seeds, sample_runs
from fairsep_sim.core.batch_kernel import sensor_noise

NOISE_SEED = "sensor.noise_seed"


def trace(case: Any, values: dict[str, float], fixed: bool) -> dict[str, npt.NDArray[Any]]:
    """One run on fly_one's loop (no sensor model, no switch delay: the example has none)."""
    prepared = prepare_case(case)
    if fixed:
        x_trim, u_trim = prepared.x_trim, prepared.u_trim
        points = type(prepared.points).fixed(
            x_trim, u_trim, len(x_trim), mode_names=prepared.points.mode_names
        )
        prepared = dataclasses.replace(prepared, points=points)
    scheduled = prepare_case(case).points
    controller = controller_dispersion(values, case.trigger_phase)
    simulation = dispersed_simulation(prepared, values)
    supervisor = case_supervisor(prepared, controller.trigger_phase)
    n = simulation.n_steps
    columns: dict[str, npt.NDArray[Any]] = {
        name: np.empty(n + 1) for name in ("t", "omega", "alpha", "mach", "q", "a0s")
    }
    mode = np.empty(n + 1, dtype=np.int64)
    output = simulation.reset()
    while True:
        k = output.step
        for event in output.events:
            supervisor.on_separation_phase(event.phase)
        state = output.state
        mode[k] = supervisor.mode
        columns["t"][k] = output.t_s
        columns["omega"][k] = state.omega_z_rad_s
        columns["alpha"][k] = state.alpha_rad
        columns["mach"][k] = state.mach
        columns["q"][k] = state.dynamic_pressure_pa
        x0, _ = scheduled.at(supervisor.mode, state.mach, state.dynamic_pressure_pa)
        columns["a0s"][k] = x0[1]
        if simulation.done:
            break
        measured = np.array(
            (
                state.omega_z_rad_s
                + controller.omega_noise_rad_s * sensor_noise(controller.noise_seed, k, 0),
                state.alpha_rad
                + controller.alpha_noise_rad * sensor_noise(controller.noise_seed, k, 1),
            )
        )
        decision = supervisor.decide(
            measured, k, output.t_s, mach=state.mach, dynamic_pressure_pa=state.dynamic_pressure_pa
        )
        output = simulation.step(decision.delta_e_rad)
    columns["mode"] = mode
    columns["a0f"] = np.asarray(prepared.x_trim[:, 1])[mode - 1]
    columns["t0"] = np.array([simulation.separation_time_s])
    return columns


def summary(columns: dict[str, npt.NDArray[Any]]) -> dict[str, float]:
    """What the metrics see of one trace (radians, seconds)."""
    t, alpha, omega = columns["t"], columns["alpha"], columns["omega"]
    t0 = float(columns["t0"][0])
    after = t >= t0
    before = (t >= t0 - 1.0) & (t < t0)
    k0 = int(np.argmax(after))
    dev_fixed = alpha - columns["a0f"]
    dev_sched = alpha - columns["a0s"]
    switched = np.nonzero(columns["mode"][:-1] == 2)[0]
    t_switch = float(t[switched[0]]) if switched.size else math.nan
    return {
        "mach_t0": float(columns["mach"][k0]),
        "q_t0_pa": float(columns["q"][k0]),
        "alpha0_sched_t0": float(columns["a0s"][k0]),
        "alpha0_fixed": float(columns["a0f"][k0]),
        "offset_before_t0_fixed": float(np.mean(dev_fixed[before])),
        "offset_before_t0_sched": float(np.mean(dev_sched[before])),
        "peak_dev_fixed_ref": float(np.max(np.abs(dev_fixed[after]))),
        "peak_dev_sched_ref": float(np.max(np.abs(dev_sched[after]))),
        "peak_alpha_minus_pre_t0": float(np.max(np.abs(alpha[after] - np.mean(alpha[before])))),
        "settling_s": float(settling_time(t, omega, t_switch, SETTLING_BAND)[0]),
        "peak_omega": float(np.max(np.abs(omega[after]))),
        "alpha_before_t0": float(alpha[k0 - 1]),
        "alpha0_sched_before_t0": float(columns["a0s"][k0 - 1]),
        "q_before_t0_pa": float(columns["q"][k0 - 1]),
        "final_omega": float(omega[-1]),
        "alpha_rate_last_5_s": float((alpha[-1] - alpha[np.searchsorted(t, t[-1] - 5.0)]) / 5.0),
        "final_dev_fixed": float(dev_fixed[-1]),
        "final_dev_sched": float(dev_sched[-1]),
    }


def main(argv: list[str] | None = None) -> int:
    """Entry point."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--campaign", default="example")
    parser.add_argument("--runs", required=True, help="comma-separated run indices")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    campaign = load_campaign(args.campaign)
    design = resolve_design(campaign)
    case = BatchCase(
        scenario=campaign.case.scenario,
        design=design,
        duration_s=campaign.case.duration_s,
        control_rate_hz=campaign.case.control_rate_hz,
        substeps=campaign.case.substeps,
    )
    runs = [int(r) for r in args.runs.split(",")]
    seeds = run_seeds(campaign.master_seed, max(runs) + 1)
    rows = []
    for run in runs:
        values = {
            n: float(v[0]) for n, v in sample_runs(campaign.dispersions, [seeds[run]]).items()
        }
        values[NOISE_SEED] = float(noise_seeds([seeds[run]])[0])
        row: dict[str, Any] = {"run": run}
        for label, fixed in (("sched", False), ("fixed", True)):
            for key, value in summary(trace(case, values, fixed)).items():
                row[f"{label}.{key}"] = value
        rows.append(row)
        if not args.json:
            print(run, {k: round(v, 6) if isinstance(v, float) else v for k, v in row.items()})
            sys.stdout.flush()
    if args.json:
        print(json.dumps(rows, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
