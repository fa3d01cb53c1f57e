"""Measure the controller's trigger phase: gains switched at t0 (BOLT_FIRED) or later.

The airframe changes configuration at CLEAR_OF_BODY (t2) while the controller switches gains
and trim at its ``trigger_phase``. Switching at t0 flies the pair A_1 + B_1 K_2 for t2 - t0;
switching at t3 or t4 flies the mirror pair A_2 + B_2 K_1 after t2; switching at t2 has no
mismatch window. This script flies the default scenario (``separation-nonlinear``, the project's
certified default design, the controller node's law: ``simulate_closed_loop``) once per trigger
phase and prints, per run: the peak |omega_z| after t0, the 2 % settling times of omega_z and of
alpha - alpha_trim after t0 (the band relative to the peak, as ``analyze`` defines it), the
mismatch window (steps whose gains are not the plant's configuration) with V = dx^T P dx about
the flown mode's operating point at its start and end, its growth and the certified bound
e^(beta tau) of that pair, and the peak V over [t0, t0 + 1 s].

Usage (from the repository root)::

    source tools/env.sh && .venv/bin/python tools/trigger_study.py [--json]
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from typing import Any

import numpy as np

from fairsep_common.design import Design
from fairsep_common.phases import SeparationPhase
from fairsep_sim.core.scenario import load_scenario
from fairsep_sim.core.simulation import RunResult, Simulation, simulate_closed_loop

SCENARIO = "separation-nonlinear"
PHASES = (
    SeparationPhase.BOLT_FIRED,
    SeparationPhase.FORWARD_PUSH,
    SeparationPhase.CLEAR_OF_BODY,
    SeparationPhase.SAFE_DISTANCE,
    SeparationPhase.LATERAL_PUSH_DONE,
)
BAND = 0.02


def default_design() -> Design:
    """The project's certified default design (synthesised as the scenario runner does)."""
    from fairsep_control.core.synthesis import (  # noqa: PLC0415 - solver only here
        paper_disk_design_request,
        synthesize_request,
    )

    design = synthesize_request(paper_disk_design_request())
    if design.status != "certified":
        raise SystemExit(f"trigger_study: default design is {design.status}")
    return design


def settling(t: np.ndarray, deviation: np.ndarray, t0: float) -> float | None:
    """2 % settling time after t0 with the band relative to the peak (``analyze``'s rule)."""
    after = t >= t0
    values, times = np.abs(deviation[after]), t[after]
    peak = float(np.max(values))
    outside = np.nonzero(values > BAND * peak)[0]
    if outside.size == 0:
        return 0.0
    if outside[-1] == values.size - 1:
        return None
    return float(times[outside[-1] + 1] - t0)


def study(design: Design, phase: SeparationPhase) -> dict[str, Any]:
    """One run with the given trigger phase, reduced to the figures the docs quote."""
    scenario = load_scenario(SCENARIO)
    points = Simulation(scenario).controller_trim()  # the operating points flown (the schedule)
    result: RunResult = simulate_closed_loop(scenario, design, switch_phase=int(phase))
    t = result.t_s
    t0 = float(scenario.separation_time_s)
    phase_at_state = result.phase
    mode = np.where(phase_at_state >= int(phase), 2, 1)  # the gains that answered each state
    mismatched = mode != result.configuration
    x = np.stack([result.omega_z_rad_s, result.alpha_rad], axis=1)
    x0 = np.array(
        [
            points.at(int(j), float(m), float(q))[0]
            for j, m, q in zip(mode, result.mach, result.dynamic_pressure_pa, strict=True)
        ]
    )
    dx = x - x0
    if design.P is None:
        raise SystemExit("trigger_study: the design has no Lyapunov matrix P")
    v = np.einsum("ki,ij,kj->k", dx, design.P, dx)
    after = t >= t0
    entry: dict[str, Any] = {
        "trigger_phase": phase.name,
        "peak_omega_z_deg_s": math.degrees(float(np.max(np.abs(result.omega_z_rad_s[after])))),
        "settling_omega_z_s": settling(t, result.omega_z_rad_s, t0),
        "settling_alpha_s": settling(t, result.alpha_rad - x0[:, 1], t0),
        "peak_v_first_second": float(np.max(v[after & (t <= t0 + 1.0)])),
        "mismatch_window": None,
    }
    steps = np.nonzero(mismatched)[0]
    if steps.size:
        first, last = int(steps[0]), int(steps[-1])
        end = min(last + 1, t.size - 1)
        i, j = int(result.configuration[first]), int(mode[first])
        rate = None
        if design.mismatch is not None:
            rate = next(
                (
                    p.growth_rate
                    for p in design.mismatch.pairs
                    if (p.plant_mode, p.gain_mode) == (i, j)
                ),
                None,
            )
        duration = float(t[end] - t[first])
        entry["mismatch_window"] = {
            "start_s": float(t[first]),
            "duration_s": duration,
            "plant_mode": i,
            "gain_mode": j,
            "v_before": float(v[first]),
            "v_after": float(v[end]),
            "v_growth": float(v[end] / v[first]) if v[first] > 0.0 else None,
            "growth_rate_1_s": rate,
            "bound": math.exp(rate * duration) if rate is not None else None,
        }
    return entry


def main(argv: list[str] | None = None) -> int:
    """Fly every trigger phase; print a table (or JSON)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print the results as JSON")
    args = parser.parse_args(argv)
    design = default_design()
    rows = [study(design, phase) for phase in PHASES]
    if args.json:
        print(json.dumps(rows, indent=2))
        return 0
    print(f"scenario {SCENARIO}, design {design.id[:12]}, 2 % settling after t0")
    header = (
        "trigger            peak(deg/s) settle_w(s) settle_a(s)  window(s) pair  V growth  bound"
    )
    print(header)
    for row in rows:
        window = row["mismatch_window"]
        pair = f"{window['plant_mode']}/{window['gain_mode']}" if window else "-"
        cells = (
            f"{row['trigger_phase']:<18} {row['peak_omega_z_deg_s']:11.3f} "
            f"{_num(row['settling_omega_z_s'])} {_num(row['settling_alpha_s'])} "
            f"{_num(window['duration_s'] if window else None)} {pair:>4} "
            f"{_num(window['v_growth'] if window else None)} "
            f"{_num(window['bound'] if window else None)}"
        )
        print(cells)
    return 0


def _num(value: float | None) -> str:
    return f"{value:10.3f}" if value is not None else f"{'-':>10}"


if __name__ == "__main__":
    sys.exit(main())
