"""Integrator error study: how many RK4 substeps the nonlinear separation run needs.

Flies the 40 s ``separation-nonlinear`` closed loop ROS-free
(``fairsep_sim.core.simulation.simulate_closed_loop``) under the project's certified default design
(fairsep_control ``default`` request, as tools/calibrate_disturbance.py builds it), flown as the
controller node flies it (the node's SwitchingSupervisor, trim per configuration, saturation,
trigger at BOLT_FIRED), once per candidate -- classical RK4 with 1, 2, 4 and 8 substeps per 1 ms
control period -- and once with 64 substeps as the reference. For each candidate it prints the
largest deviation from the reference over the whole run in omega_z (rad/s) and alpha (rad), the
deviation of the separation pitch-rate peak, and the cost of one physics step (all substeps, the
compiled plant, median of timed repeats of the step at the separation). No timed assertions.

Run: ``source tools/env.sh && .venv/bin/python bench/physics_error.py``.
"""

from __future__ import annotations

import argparse
import math
import statistics
import time

import numpy as np

from fairsep_control.core.design_source import synthesise_named_design
from fairsep_sim.core.scenario import Scenario, load_scenario
from fairsep_sim.core.simulation import RunResult, Simulation, simulate_closed_loop

CANDIDATES = (1, 2, 4, 8)
REFERENCE_SUBSTEPS = 64


def step_cost_us(scenario: Scenario, substeps: int, repeats: int) -> float:
    """Median µs of one physics step (the plant's advance, all substeps) across the separation."""
    sim = Simulation(scenario, substeps=substeps)
    plant = sim.plant
    z = sim.initial_state
    command = float(z[6])
    t0 = scenario.separation_time_s
    samples = []
    for _ in range(repeats):
        started = time.perf_counter()
        for k in range(300):  # t0 - 0.05 s .. t0 + 0.25 s: loads, bolt pulse, switch
            plant.advance(z, t0 - 0.05 + k * 1e-3, command)
        samples.append((time.perf_counter() - started) / 300 * 1e6)
    return statistics.median(samples)


def peak(result: RunResult, t0_s: float) -> float:
    """Signed omega_z of largest magnitude after t0 (rad/s)."""
    after = np.nonzero(result.t_s >= t0_s)[0]
    k = after[int(np.argmax(np.abs(result.omega_z_rad_s[after])))]
    return float(result.omega_z_rad_s[k])


def main() -> int:
    """Fly the reference and the candidates, print the table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="separation-nonlinear")
    parser.add_argument("--design", default="default")
    parser.add_argument("--repeats", type=int, default=20, help="timing repeats per candidate")
    args = parser.parse_args()

    scenario = load_scenario(args.scenario)
    design = synthesise_named_design(args.design)
    if design.status != "certified":
        raise SystemExit(f"physics_error: design {args.design!r} is {design.status}")
    t0 = scenario.separation_time_s
    print(
        f"scenario {scenario.name}, {scenario.duration_s:g} s at 1 kHz, design {args.design!r} "
        f"(id {design.id[:12]}), closed loop as the node flies it"
    )
    started = time.perf_counter()
    reference = simulate_closed_loop(scenario, design, substeps=REFERENCE_SUBSTEPS)
    print(
        f"reference: RK4 x {REFERENCE_SUBSTEPS} substeps ({time.perf_counter() - started:.1f} s "
        f"wall), separation peak {math.degrees(peak(reference, t0)):+.6f} deg/s"
    )
    print(
        f"{'substeps':>8} {'h [ms]':>7} {'max|d omega_z| rad/s':>21} {'max|d alpha| rad':>17} "
        f"{'d peak rad/s':>13} {'us/step':>8}"
    )
    for substeps in CANDIDATES:
        result = simulate_closed_loop(scenario, design, substeps=substeps)
        d_omega = float(np.max(np.abs(result.omega_z_rad_s - reference.omega_z_rad_s)))
        d_alpha = float(np.max(np.abs(result.alpha_rad - reference.alpha_rad)))
        d_peak = peak(result, t0) - peak(reference, t0)
        cost = step_cost_us(scenario, substeps, args.repeats)
        print(
            f"{substeps:>8} {1.0 / substeps:>7.4f} {d_omega:>21.3e} {d_alpha:>17.3e} "
            f"{d_peak:>+13.3e} {cost:>8.1f}"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
