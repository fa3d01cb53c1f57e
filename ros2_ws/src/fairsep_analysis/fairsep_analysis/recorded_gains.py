"""The recorded GainSet as arrays: P, the operating points, the decay and mismatch rates."""

from __future__ import annotations

from typing import Any

import numpy as np

from fairsep_analysis.alignment import AlignedStates
from fairsep_common.trim_schedule import OperatingPoints

__all__ = ["gain_set_arrays", "scheduled_settling_references"]


def gain_set_arrays(gain_set: Any) -> dict[str, Any]:
    """P, K, the operating points, decay and mismatch rates of a recorded GainSet (SI)."""
    n = int(gain_set.n_states)
    m = int(gain_set.n_inputs)
    n_modes = max(len(gain_set.mode_names), 1)
    trim_mach = [float(v) for v in getattr(gain_set, "trim_mach", [])]
    trim_q = [float(v) for v in getattr(gain_set, "trim_dynamic_pressure", [])]
    cells = n_modes * max(len(trim_mach), 1) * max(len(trim_q), 1)
    # operating states: n values per cell, or (omega_z, alpha) only for an augmented design
    size = len(gain_set.x_trim)
    width = 2 if n > 2 and size in {2, 2 * cells} else n
    points = None
    if trim_mach:  # a trim schedule was flown: V about the scheduled point (the one flown)
        points = OperatingPoints.from_message_fields(
            list(gain_set.x_trim),
            list(gain_set.u_trim),
            trim_mach,
            trim_q,
            n_modes=len(gain_set.mode_names),
            n_states=width,
            where="recorded GainSet",
        )
        x_trim, u_trim = points.fixed_rows()  # first node: replaced per state below
        u_trim = u_trim.reshape(-1, m)
    else:
        x_trim = (
            np.asarray(gain_set.x_trim, dtype=float).reshape(-1, width)
            if width
            else np.zeros((1, 0))
        )
        u_trim = np.asarray(gain_set.u_trim, dtype=float).reshape(-1, m) if m else np.zeros((1, 0))
    P = np.asarray(gain_set.p, dtype=float).reshape(n, n)
    checks = list(getattr(gain_set, "check_names", []))
    passed = list(getattr(gain_set, "check_passed", []))
    robust = [name for name in checks if name.startswith("robust_lyapunov")]
    robust_ok = bool(robust) and all(
        ok for name, ok in zip(checks, passed, strict=False) if name.startswith("robust_lyapunov")
    )
    plant_modes = [int(v) for v in getattr(gain_set, "mismatch_plant_modes", [])]
    gain_modes = [int(v) for v in getattr(gain_set, "mismatch_gain_modes", [])]
    rates = [float(v) for v in getattr(gain_set, "mismatch_growth_rates", [])]
    return {
        "mismatch_rates": dict(
            zip(zip(plant_modes, gain_modes, strict=False), rates, strict=False)
        ),
        "mismatch_factor": float(getattr(gain_set, "mismatch_window_factor", 0.0)),
        "n": n,
        "m": m,
        "P": P,
        "x_trim": x_trim if x_trim.size else np.zeros((1, width)),
        "u_trim": u_trim if u_trim.size else np.zeros((1, m)),
        "points": points,
        "decay_rate": float(gain_set.decay_rate),
        # T of the integral state's update xi_{k+1} = xi_k + T (alpha_k - alpha0) [s] (0: none)
        "integrator_period_s": float(getattr(gain_set, "integrator_period", 0.0)),
        "u_limit": float(gain_set.u_limit),
        "robust_decay": robust_ok,
    }


def scheduled_settling_references(gains: dict[str, Any], states: AlignedStates) -> None:
    """The settling references of a scheduled flight into ``gains["x_trim"]``.

    Mode 1's operating point at the first state, each later mode's at the last state (where the
    settling is judged). Nothing changes when no trim schedule was flown or no state recorded.
    """
    points = gains["points"]
    if points is None or not states.n_steps:
        return
    first = points.at(1, float(states.mach[0]), float(states.dynamic_pressure_pa[0]))[0]
    last = [
        points.at(j, float(states.mach[-1]), float(states.dynamic_pressure_pa[-1]))[0]
        for j in range(2, points.n_modes + 1)
    ]
    gains["x_trim"] = np.array([first, *last])
