"""STUDY (not shipped): how much of the separation peak the controller's early trim switch makes.

The law ``make run`` flies switches gains *and* operating point at the trigger (BOLT_FIRED, t0)
while the airframe stays in configuration 1 until CLEAR_OF_BODY (t2 = t0 + 0.12 s), so at t0 the
command steps by (u0_2 - u0_1) - K_2 (x0_2 - x0_1) on an airframe trimmed at the old point
(docs/mismatch.md, "The early trim switch's share of the separation peak"). This script flies
``separation-nonlinear`` ROS-free (fairsep_sim ``Simulation``, the trim schedule the controller
carries, the controller node's saturation) to t0 + 3 s under a study law

    u = sat(u0_o + K_g [x - x0_o; z]),    z = int (alpha - alpha0_o) dt (3-state designs only),

whose gain mode g and operating-point mode o switch separately, at t0 or at t2 (z is carried
through the switch and frozen while the command saturates). With both at t0 it is the shipped
law (checked against ``simulate_closed_loop`` for the default design). It prints the peak
|omega_z| after t0 with the calibrated loads and with the loads off, per design and switching
choice, and with ``--calibrate`` the load scale for which the point-follows-the-airframe law
peaks at the calibration target (14 deg/s, tools/calibrate_disturbance.py). The supervisor,
control law and batch kernel are NOT changed.

Usage (from the repository root)::

    source tools/env.sh && .venv/bin/python tools/kick_study.py \\
        [--design default --design envelope-robust ...] [--calibrate] [--json]
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
from typing import Any

import numpy as np
import numpy.typing as npt

from fairsep_common.design import Design
from fairsep_common.phases import SeparationPhase
from fairsep_common.supervisor import DEFAULT_U_LIMIT_RAD
from fairsep_sim.core.scenario import load_scenario
from fairsep_sim.core.simulation import Simulation, StepOutput, simulate_closed_loop

FloatArray = npt.NDArray[np.float64]
SCENARIO = "separation-nonlinear"
T0 = int(SeparationPhase.BOLT_FIRED)
T2 = int(SeparationPhase.CLEAR_OF_BODY)
WINDOW_S = 3.0
#: (label, gain phase, operating-point phase)
CHOICES = (
    ("gains t0, point t0 (flown now)", T0, T0),
    ("gains t0, point t2 (point follows the airframe)", T0, T2),
    ("gains t2, point t0", T2, T0),
    ("gains t2, point t2 (trigger t2)", T2, T2),
)


def certified_design(name: str) -> Design:
    """A named design of either formulation, synthesised and certified."""
    from fairsep_common.errors import FairsepError  # noqa: PLC0415
    from fairsep_control.core.design_source import synthesise_named_design  # noqa: PLC0415

    try:
        return synthesise_named_design(name)
    except FairsepError as error:  # not certified, or a malformed request
        raise SystemExit(f"kick_study: design {name!r}: {error}") from None


def fly(
    design: Design, gain_phase: int, point_phase: int, scale: float, fixed: bool = False
) -> dict[str, float]:
    """Peak |omega_z| after t0 [deg/s] and its time under the study law (module docstring)."""
    scenario = load_scenario(SCENARIO)
    assert scenario.disturbance is not None
    scenario = dataclasses.replace(scenario, disturbance=scenario.disturbance.scaled(scale))
    t0 = scenario.separation_time_s
    simulation = Simulation(scenario, duration_s=t0 + WINDOW_S)
    points = simulation.controller_trim(fixed=fixed)
    period = simulation.control_period_s
    gains = [np.asarray(design.gain(j), dtype=np.float64).reshape(-1) for j in (1, 2)]
    integral = gains[0].size == 3
    memory = {"phase": 0.0, "z": 0.0}

    def law(output: StepOutput) -> float:
        for event in output.events:
            memory["phase"] = max(memory["phase"], float(event.phase))
        state = output.state
        gain_mode = 2 if memory["phase"] >= gain_phase else 1
        point_mode = 2 if memory["phase"] >= point_phase else 1
        x0, u0 = points.at(point_mode, state.mach, state.dynamic_pressure_pa)
        dx = [state.omega_z_rad_s - float(x0[0]), state.alpha_rad - float(x0[1])]
        if integral:
            dx.append(memory["z"])
        u_unsaturated = float(u0) + float(np.dot(gains[gain_mode - 1], dx))
        u = max(-DEFAULT_U_LIMIT_RAD, min(DEFAULT_U_LIMIT_RAD, u_unsaturated))
        if integral and u == u_unsaturated:
            memory["z"] += dx[1] * period
        return u

    run = simulation.run(law)
    after = run.t_s >= t0
    k = int(np.argmax(np.abs(run.omega_z_rad_s) * after))
    return {
        "peak_deg_s": math.degrees(abs(float(run.omega_z_rad_s[k]))),
        "t_peak_after_t0_s": float(run.t_s[k] - t0),
    }


def calibration_scale(design: Design, fixed: bool, target_deg_s: float) -> float:
    """Load scale for which the point-follows-the-airframe law peaks at the target (secant)."""
    s0, p0 = 1.0, fly(design, T0, T2, 1.0, fixed)["peak_deg_s"]
    s1 = 2.0
    p1 = fly(design, T0, T2, s1, fixed)["peak_deg_s"]
    for _ in range(12):
        if abs(p1 - target_deg_s) <= 1e-4 * target_deg_s:
            break
        s0, p0, s1 = s1, p1, s1 + (target_deg_s - p1) * (s1 - s0) / (p1 - p0)
        p1 = fly(design, T0, T2, s1, fixed)["peak_deg_s"]
    return s1


def main() -> int:
    """Fly every design and switching choice; print (or dump) the peaks."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--design", action="append", help="named design (repeatable)")
    parser.add_argument("--calibrate", action="store_true", help="also the load scale for 14")
    parser.add_argument("--target-deg-s", type=float, default=14.0)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    names = args.design or ["default", "envelope-robust"]
    results: dict[str, Any] = {}
    scenario = load_scenario(SCENARIO)
    for name in names:
        design = certified_design(name)
        entry: dict[str, Any] = {}
        if design.gain(1).size == 2:
            shipped = simulate_closed_loop(
                scenario, design, duration_s=scenario.separation_time_s + WINDOW_S
            )
            after = shipped.t_s >= scenario.separation_time_s
            entry["shipped_law_peak_deg_s"] = math.degrees(
                float(np.max(np.abs(shipped.omega_z_rad_s[after])))
            )
        for label, gain_phase, point_phase in CHOICES:
            entry[label] = {
                "loads": fly(design, gain_phase, point_phase, 1.0),
                "loads_off": fly(design, gain_phase, point_phase, 0.0),
            }
        entry["fixed point: gains t0, point t0"] = fly(design, T0, T0, 1.0, fixed=True)
        entry["fixed point: gains t0, point t2"] = fly(design, T0, T2, 1.0, fixed=True)
        if args.calibrate:
            for fixed in (True, False):
                scale = calibration_scale(design, fixed, args.target_deg_s)
                entry[f"calibration ({'fixed point' if fixed else 'trim schedule'})"] = {
                    "scale": scale,
                    "flown_now_peak_deg_s": fly(design, T0, T0, scale, fixed)["peak_deg_s"],
                }
        results[name] = entry
        if not args.json:
            print(f"{name}:")
            for key, value in entry.items():
                print(f"  {key}: {value}")
    if args.json:
        print(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
