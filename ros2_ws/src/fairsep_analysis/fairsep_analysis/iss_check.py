"""The input-to-state form of the certificate's bounds checked along a recorded flight.

docs/mismatch.md, "Input-to-state bound"; the bound itself is :mod:`fairsep_analysis.iss`'s.
Beside both disturbance-free bounds, their input-to-state form with the recorded inputs
g = g_w + g_x0 (the loads' state rates from AeroDisturbance.state_rate_*, the flown operating
point's drift -dx0/dt): ``certificate.iss`` on matched stretches where loads are allowed
(r = -2d), ``certificate.iss.on_decay_stretches`` on the decay check's own stretches (drift
only), and per mismatch window (r = beta_ij) ``iss_bound`` / ``within_iss_bound``. A disturbed
window's ``within_bound`` is its ISS verdict (``within_bound_basis`` "iss").
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from fairsep_analysis.alignment import AlignedStates, BoolArray, FloatArray
from fairsep_analysis.iss import EPS_GRID_1_S, interval_inputs, iss_bound
from fairsep_analysis.options import AnalysisOptions
from fairsep_analysis.reductions import bound_ratio, max_or_none, violation_intervals

__all__ = ["IssInputs", "iss_check", "iss_on_interval"]


@dataclass(frozen=True)
class IssInputs:
    """What the ISS bound needs per step: x0 flown, V about it, g_w, where the model applies."""

    x0: FloatArray
    v: FloatArray
    load_rates: FloatArray
    ok: BoolArray
    loads_zero: BoolArray
    P: FloatArray

    def run(
        self, t: FloatArray, first: int, last: int, rate_1_s: float
    ) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
        """The ISS bound on steps first..last, with the eps attaining it and |g_w|_P, |g_x0|_P."""
        idx = slice(first, last + 1)
        g_start, g_end, drift = interval_inputs(t[idx], self.load_rates[idx], self.x0[idx], self.P)
        bound, eps = iss_bound(t[idx], float(self.v[first]), g_start, g_end, rate_1_s)
        loads = self.load_rates[idx]
        load_norm = np.sqrt(np.einsum("ki,ij,kj->k", loads, self.P, loads))
        drift_norm = np.sqrt(np.einsum("ki,ij,kj->k", drift, self.P, drift))
        return bound, eps, load_norm, drift_norm


def iss_check(  # noqa: PLR0917 - the aligned streams of one flight
    states: AlignedStates,
    mode: NDArray[np.int64],
    iss: IssInputs,
    free: BoolArray,
    start: BoolArray,
    rate_1_s: float,
    options: AnalysisOptions,
) -> tuple[FloatArray, BoolArray, dict[str, Any]]:
    """The ISS form of the decay bound on matched stretches (the module docstring)."""
    t, n_steps, v = states.t, states.n_steps, iss.v
    v_floor = options.decay_v_floor
    series = np.full(n_steps, np.nan)
    stretches: list[dict[str, Any]] = []
    starts = np.nonzero(start)[0]
    for number, first in enumerate(starts):
        last = int(first)
        while last + 1 < n_steps and free[last + 1] and not start[last + 1]:
            last += 1
        bound, eps, load_norm, drift_norm = iss.run(t, int(first), last, rate_1_s)
        series[first : last + 1] = bound
        members = slice(int(first), last + 1)
        bad = v[members] > bound * (1.0 + options.decay_rel_tol) + v_floor
        stretches.append(
            {
                "stretch": number,
                "start_s": float(t[first]),
                "end_s": float(t[last]),
                "steps": last - int(first) + 1,
                "mode": int(mode[first]),
                "configuration": int(states.configuration[first]),
                "loaded_steps": int(np.count_nonzero(~iss.loads_zero[members])),
                "v_start": float(v[first]),
                "v_end": float(v[last]),
                "iss_bound_end": float(bound[-1]),
                "eps_at_end_1_s": float(eps[-1]),
                "violating_steps": int(np.count_nonzero(bad)),
                "max_ratio_v_to_iss_bound": max_or_none(bound_ratio(v[members], bound, v_floor)),
                "peak_load_input_p_norm": float(np.max(load_norm)) if load_norm.size else 0.0,
                "peak_drift_input_p_norm": float(np.max(drift_norm)) if drift_norm.size else 0.0,
            }
        )
    violation = free & (v > series * (1.0 + options.decay_rel_tol) + v_floor)
    violations = violation_intervals(t, start, v, series, violation, v_floor=v_floor)
    for entry in violations:
        entry["max_ratio_v_to_iss_bound"] = entry.pop("max_ratio_v_to_bound")
    certificate: dict[str, Any] = {
        "form": "V(t) <= min_eps [exp((r + eps)(t - t_s)) V(t_s)"
        " + (1/eps) int_{t_s}^{t} exp((r + eps)(t - s)) g(s)^T P g(s) ds], g = g_w + g_x0",
        "rate_1_s": rate_1_s,
        "eps_grid_1_s": list(EPS_GRID_1_S),
        "drift_input": "g_x0 = -dx0/dt of the operating point flown, forward difference per period",
        "checked_steps": int(np.count_nonzero(free)),
        "loaded_steps": int(np.count_nonzero(free & ~iss.loads_zero)),
        "stretches": stretches,
        "violating_steps": int(np.count_nonzero(violation)),
        "violation_count": len(violations),
        "violations": violations[: options.max_listed_violations],
        "violations_listed": min(len(violations), options.max_listed_violations),
        "max_ratio_v_to_iss_bound": max(
            (v["max_ratio_v_to_iss_bound"] or 0.0 for v in violations), default=None
        ),
        "max_excess": max((float(v["max_excess"]) for v in violations), default=None),
        "bound_holds": not violations,
    }
    return series, violation, certificate


def iss_on_interval(  # noqa: PLR0917 - one interval of the decay check and both bounds
    t: FloatArray,
    interval: dict[str, Any],
    v: FloatArray,
    iss_series: FloatArray,
    iss_violation: BoolArray,
    v_floor: float,
) -> dict[str, Any]:
    """The ISS bound over one violating interval of the disturbance-free decay check."""
    members = (t >= interval["start_s"]) & (t <= interval["end_s"]) & np.isfinite(iss_series)
    excess = v[members] - iss_series[members]
    ratios = bound_ratio(v[members], iss_series[members], v_floor)
    return {
        "start_s": interval["start_s"],
        "end_s": interval["end_s"],
        "steps": interval["steps"],
        "iss_checked_steps": int(np.count_nonzero(members)),
        "iss_violating_steps": int(np.count_nonzero(iss_violation & members)),
        "max_ratio_v_to_iss_bound": max_or_none(ratios),
        "max_excess_over_iss_bound": float(np.max(excess)) if excess.size else None,
        "iss_bound_holds": not bool(np.any(iss_violation & members)),
    }
