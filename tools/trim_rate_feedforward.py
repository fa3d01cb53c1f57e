"""STUDY (not shipped): trim-rate feedforward omega_z0 = d alpha0/dt + d gamma/dt.

The supervisor flies u = sat(u0_j + K_j (x - x0_j)) about the trim schedule's operating point,
a level trim with omega_z0 = 0 (docs/trim-schedule.md). On ``separation-nonlinear`` the
vehicle decelerates and its scheduled alpha0 rises, so the proportional law lags the moving
point (docs/mismatch.md, "Decay-bound violations"). This script flies the scenario ROS-free
twice, with the shipped supervisor and with a study subclass whose operating point carries the
pitch rate of the moving trim,

    omega_z0(t_k) = (alpha0_j(M_k, q_k) - alpha0_j(M_k-1, q_k-1)) / T + (gamma_k - gamma_k-1) / T,

a backward difference of the scheduled alpha0 of the answering mode at the recorded (Mach, q)
and of the flight-path angle (what an inertial navigation system gives the flight computer),
and prints per law: the steady lag of alpha behind alpha0 after the transient, V's floor,
the decay-bound check on disturbance-free stretches (as ``analyze``: loads zero, not saturated,
mode = configuration, V = dx^T P dx about the point flown, bound V(t_s) exp(-2d (t - t_s))), the
separation peak. The supervisor, feedback law, schedule and batch kernel are NOT changed.

Usage (from the repository root)::

    source tools/env.sh && .venv/bin/python tools/trim_rate_feedforward.py [--json]
"""

from __future__ import annotations

import argparse
import json
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

from fairsep_common.design import Design
from fairsep_common.feedback import SwitchingStateFeedback
from fairsep_common.supervisor import DEFAULT_U_LIMIT_RAD, SwitchingSupervisor
from fairsep_sim.core.scenario import load_scenario
from fairsep_sim.core.simulation import RunResult, Simulation, StepOutput

FloatArray = npt.NDArray[np.float64]
Arrays = dict[str, npt.NDArray[Any]]
SCENARIO = "separation-nonlinear"
REL_TOL = 1e-9  # analyze's AnalysisOptions.decay_rel_tol
V_FLOOR = 1e-20  # analyze's AnalysisOptions.decay_v_floor


@dataclass
class TrimRateSupervisor(SwitchingSupervisor):
    """The shipped supervisor with omega_z0 of the operating point set from outside (study)."""

    omega_z0_rad_s: float = 0.0
    flown_x0: list[FloatArray] = field(default_factory=list)

    def operating_point(
        self, mode: int, mach: float = math.nan, dynamic_pressure_pa: float = math.nan
    ) -> tuple[FloatArray, float]:
        """The scheduled (x0_j, u0_j) with x0_j's pitch rate replaced by ``omega_z0_rad_s``."""
        x0, u0 = super().operating_point(mode, mach, dynamic_pressure_pa)
        x0 = np.array(x0, dtype=np.float64)
        x0[0] = self.omega_z0_rad_s
        return x0, u0


def default_design() -> Design:
    """The project's default design as the controller node resolves it."""
    from fairsep_control.core.design_source import resolve_design  # noqa: PLC0415

    design, _ = resolve_design({}, "", "default")
    return design


def fly(design: Design, feedforward: bool) -> tuple[RunResult, Arrays]:
    """Fly the scenario; return the run and per state the point flown, mode and saturation."""
    scenario = load_scenario(SCENARIO)
    simulation = Simulation(scenario)
    points = simulation.controller_trim()
    supervisor = TrimRateSupervisor(
        law=SwitchingStateFeedback(design, None),
        operating_points=points,
        u_limit_rad=DEFAULT_U_LIMIT_RAD,
    )
    flown: list[FloatArray] = []
    modes: list[int] = []
    saturated: list[bool] = []
    previous: list[StepOutput] = []

    def controller(output: StepOutput) -> float:
        for event in output.events:
            supervisor.on_separation_phase(event.phase)
        state = output.state
        mode = supervisor.mode
        rate = 0.0
        if feedforward and previous:
            last = previous[-1].state
            dt = output.t_s - previous[-1].t_s
            a_now = points.at(mode, state.mach, state.dynamic_pressure_pa)[0][1]
            a_then = points.at(mode, last.mach, last.dynamic_pressure_pa)[0][1]
            rate = (a_now - a_then) / dt
            rate += (state.flight_path_angle_rad - last.flight_path_angle_rad) / dt
        supervisor.omega_z0_rad_s = rate
        x = np.array([state.omega_z_rad_s, state.alpha_rad], dtype=float)
        decision = supervisor.decide(
            x,
            output.step,
            output.t_s,
            mach=state.mach,
            dynamic_pressure_pa=state.dynamic_pressure_pa,
        )
        flown.append(supervisor.operating_point(mode, state.mach, state.dynamic_pressure_pa)[0])
        modes.append(decision.mode)
        saturated.append(decision.saturated)
        previous[:] = [output]
        return decision.delta_e_rad

    run = simulation.run(controller)
    # the last state has no command: its point as the last one's (mode unchanged at the end)
    flown.append(flown[-1])
    modes.append(modes[-1])
    saturated.append(False)
    return run, {
        "x0": np.array(flown),
        "mode": np.array(modes, dtype=np.int64),
        "saturated": np.array(saturated, dtype=bool),
    }


def decay_check(run: RunResult, extra: Arrays, design: Design) -> dict[str, Any]:
    """analyze's decay-bound check on the run's disturbance-free stretches (module docstring)."""
    assert design.P is not None
    t = run.t_s
    dx = np.stack([run.omega_z_rad_s, run.alpha_rad], axis=1) - extra["x0"]
    v = np.einsum("ki,ij,kj->k", dx, design.P, dx)
    loads_zero = (
        (run.delta_c_l == 0)
        & (run.delta_c_d == 0)
        & (run.delta_c_y == 0)
        & (run.delta_c_mz == 0)
        & (run.moment_z_nm == 0)
        & (run.bolt_torque_nm == 0)
    )
    mode = extra["mode"]
    free = loads_zero & ~extra["saturated"] & (mode == run.configuration) & np.isfinite(v)
    change = np.zeros(t.size, dtype=bool)
    change[1:] = (mode[1:] != mode[:-1]) | (run.configuration[1:] != run.configuration[:-1])
    previous_free = np.concatenate([[False], free[:-1]])
    start = free & (~previous_free | change)
    start_index = np.maximum.accumulate(np.where(start, np.arange(t.size), 0))
    bound = np.where(free, v[start_index] * np.exp(-design.decay_rate * (t - t[start_index])), 0.0)
    violation = free & (v > bound * (1.0 + REL_TOL) + V_FLOOR)
    edges = np.diff(np.concatenate([[0], violation.astype(np.int8), [0]]))
    intervals = []
    for a, b in zip(np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0] - 1, strict=True):
        segment = slice(int(a), int(b) + 1)
        positive = bound[segment] > 0
        ratio = v[segment][positive] / bound[segment][positive]
        intervals.append(
            {
                "from_s": float(t[a]),
                "to_s": float(t[b]),
                "steps": int(b - a + 1),
                "v_start_of_stretch": float(v[start_index[a]]),
                "stretch_start_s": float(t[start_index[a]]),
                "v_end": float(v[b]),
                "max_excess": float(np.max(v[segment] - bound[segment])),
                "max_ratio": float(np.max(ratio)) if ratio.size else None,
            }
        )
    return {"violating_steps": int(np.count_nonzero(violation)), "intervals": intervals, "v": v}


def summary(run: RunResult, extra: Arrays, design: Design) -> dict[str, Any]:
    """The study's figures of one run (SI units, radians)."""
    t = run.t_s
    points = Simulation(load_scenario(SCENARIO)).controller_trim()
    alpha0 = np.array(
        [
            points.at(int(j), float(m), float(q))[0][1]
            for j, m, q in zip(extra["mode"], run.mach, run.dynamic_pressure_pa, strict=True)
        ]
    )
    lag = run.alpha_rad - alpha0
    check = decay_check(run, extra, design)
    v = check.pop("v")
    t0 = 20.0
    after = t >= t0
    late = (t >= 25.0) & (t <= 40.0)
    pre = (t >= 5.0) & (t < 19.9)
    return {
        "peak_omega_z_deg_s": math.degrees(float(np.max(np.abs(run.omega_z_rad_s[after])))),
        "lag_5_19.9_s_rad": float(np.mean(lag[pre])),
        "lag_25_40_s_rad": float(np.mean(lag[late])),
        "lag_35_40_s_rad": float(np.mean(lag[t >= 35.0])),
        "omega_z_25_40_s_rad_s": float(np.mean(run.omega_z_rad_s[late])),
        "omega_z0_25_40_s_rad_s": float(np.mean(extra["x0"][late, 0])),
        "v_before_t0": float(v[np.searchsorted(t, 19.99)]),
        "v_floor_35_40_s": [float(np.min(v[t >= 35.0])), float(np.max(v[t >= 35.0]))],
        **check,
    }


def main(argv: list[str] | None = None) -> int:
    """Entry point."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    design = default_design()
    results = {}
    for label, feedforward in (("current law", False), ("trim-rate feedforward", True)):
        run, extra = fly(design, feedforward)
        results[label] = summary(run, extra, design)
    if args.json:
        print(json.dumps(results, indent=1))
        return 0
    for label, result in results.items():
        print(f"== {label}")
        for key, value in result.items():
            if key != "intervals":
                print(f"  {key}: {value}")
        for interval in result["intervals"]:
            print("  violated:", {k: f"{v:.4g}" for k, v in interval.items() if v is not None})
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
