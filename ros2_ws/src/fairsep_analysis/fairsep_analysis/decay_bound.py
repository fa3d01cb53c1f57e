"""The Lyapunov certificate's decay bound checked along a recorded flight.

With the recorded GainSet (K_j, P, decay rate 2d, operating points x0_j), V = z^T P z along the
flight as the controller computes it (:mod:`.lyapunov_series`: z about the operating point
flown, with the augmented states of an integral-action design). The design
guarantees V(t) <= V(t_s) exp(-2d (t - t_s)) while the loop is the certified linear one, so the
bound is checked on *disturbance-free stretches*: maximal runs of steps where the recorded
separation loads (coefficient increments, moment, bolt torque) are zero, the command is neither
saturated nor a hold nor flown late (the simulator flew a held command over the step), and the
mode and plant configuration do not change; t_s is the first step
of each stretch. The uncertainty F(t) of Delta A = D F E counts as a disturbance when it is
outside ||F||_2 <= 1 or the gain set does not certify robust decay (passed ``robust_lyapunov*``
checks); with such checks any ||F||_2 <= 1 is covered by the certificate
(``uncertainty_as_disturbance`` makes every F != 0 a disturbance instead). A step violates the
bound when V > bound (1 + rel_tol) + v_floor. Mismatched steps (:mod:`.mismatch_windows`) are
not decay-checked; the ISS form of the bound is :mod:`.iss_check`'s.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from fairsep_analysis.alignment import (
    AlignedCommands,
    AlignedDisturbances,
    AlignedStates,
    BoolArray,
    FloatArray,
)
from fairsep_analysis.iss_check import IssInputs, iss_check, iss_on_interval
from fairsep_analysis.lyapunov_series import V_AGREEMENT_REL_TOL, flown_v
from fairsep_analysis.mismatch_windows import mismatch_windows, mismatched_steps
from fairsep_analysis.options import AnalysisOptions
from fairsep_analysis.reductions import bound_ratio, max_or_none, violation_intervals
from fairsep_common.bag.reader import FlightLog

__all__ = ["LyapunovCheck", "decay_bound_check"]


@dataclass(frozen=True)
class LyapunovCheck:
    """V(x) along the flight, its decay bound on disturbance-free stretches, the violations."""

    certificate: dict[str, Any]
    v: FloatArray
    bound: FloatArray
    violation: BoolArray
    mismatch_windows: list[dict[str, Any]] = field(default_factory=list)
    #: The ISS bound (:mod:`.iss_check`) where it was evaluated (nan elsewhere), its violations.
    iss_bound: FloatArray = field(default_factory=lambda: np.zeros(0))
    iss_violation: BoolArray = field(default_factory=lambda: np.zeros(0, dtype=bool))
    #: The ISS bound on the decay check's own stretches (drift input only; nan elsewhere).
    iss_drift_bound: FloatArray = field(default_factory=lambda: np.zeros(0))

    @classmethod
    def not_evaluated(cls, n_steps: int) -> LyapunovCheck:
        """No GainSet recorded: nothing to check (nan series)."""
        return cls(
            {"evaluated": False, "reason": "no GainSet recorded"},
            np.full(n_steps, np.nan),
            np.full(n_steps, np.nan),
            np.zeros(n_steps, dtype=bool),
            iss_bound=np.full(n_steps, np.nan),
            iss_violation=np.zeros(n_steps, dtype=bool),
            iss_drift_bound=np.full(n_steps, np.nan),
        )


def decay_bound_check(  # noqa: PLR0917 - the aligned streams of one flight
    log: FlightLog,
    states: AlignedStates,
    commands: AlignedCommands,
    disturbances: AlignedDisturbances,
    saturated: BoolArray,
    gain_set: Any,
    gains: dict[str, Any],
    options: AnalysisOptions,
) -> LyapunovCheck:
    """Step 9: V(x) and the bound V(t_s) exp(-2d (t - t_s)) on disturbance-free stretches."""
    t, step, n_steps = states.t, states.step, states.n_steps
    mode, has_command = commands.mode, commands.has_command
    configuration = states.configuration
    flown = flown_v(log, states, commands, gains)
    x0, series_v = flown.x0, flown.v
    P = gains["P"]
    loads_zero = disturbances.loads_zero()
    f_norm = disturbances.f_norm
    if options.uncertainty_as_disturbance or not gains["robust_decay"]:
        f_ok = f_norm == 0
    else:
        f_ok = f_norm <= 1.0 + 1e-12
    undisturbed = loads_zero & f_ok & has_command & ~saturated & ~commands.hold & ~commands.held
    mismatched = mismatched_steps(commands, states)
    free = undisturbed & ~mismatched & np.isfinite(series_v)
    change = np.zeros(n_steps, dtype=bool)
    change[1:] = (mode[1:] != mode[:-1]) | (configuration[1:] != configuration[:-1])
    change[1:] |= np.diff(step) != 1  # a state missing from the bag breaks a stretch too
    previous_free = np.concatenate([[False], free[:-1]])
    start = free & (~previous_free | change)
    start_index = np.maximum.accumulate(np.where(start, np.arange(n_steps), 0))
    rate = gains["decay_rate"]
    t_s = t[start_index]
    v_s = series_v[start_index]
    bound = np.where(free, v_s * np.exp(-rate * (t - t_s)), np.nan)
    violation_mask = free & (
        series_v > bound * (1.0 + options.decay_rel_tol) + options.decay_v_floor
    )
    v_floor = options.decay_v_floor
    stretches = _stretch_summaries(
        states, mode, free, start, series_v, bound, violation_mask, v_floor
    )
    violations = violation_intervals(t, start, series_v, bound, violation_mask, v_floor=v_floor)
    certificate = {
        "evaluated": True,
        "gain_set_id": str(gain_set.id),
        "theorem": str(gain_set.theorem),
        "decay_rate_1_s": rate,
        "region_d_1_s": float(gain_set.region_d),
        "region_r_1_s": float(gain_set.region_r),
        "u_limit_rad": gains["u_limit"],
        "robust_decay_certified": gains["robust_decay"],
        "uncertainty_policy": "disturbance"
        if options.uncertainty_as_disturbance or not gains["robust_decay"]
        else "covered by the certificate (||F||_2 <= 1)",
        "rel_tol": options.decay_rel_tol,
        "v_floor": options.decay_v_floor,
        "v_max": float(np.nanmax(series_v)) if np.isfinite(series_v).any() else None,
        "max_rel_diff_vs_controller_lyapunov": flown.agreement["max_rel_diff"],
        "controller_lyapunov_agreement": {
            **flown.agreement,
            "rel_tol": V_AGREEMENT_REL_TOL,
            "operating_point_of": flown.basis,
            "agrees": not flown.agreement["disagreeing"],
        },
        "n_states": int(gains["n"]),
        "checked_steps": int(np.count_nonzero(free)),
        "stretches": stretches,
        "violating_steps": int(np.count_nonzero(violation_mask)),
        "violation_count": len(violations),
        "violations": violations[: options.max_listed_violations],
        "violations_listed": min(len(violations), options.max_listed_violations),
        "max_ratio_v_to_bound": max(
            (v["max_ratio_v_to_bound"] or 0.0 for v in violations), default=None
        ),
        "max_excess": max((float(v["max_excess"]) for v in violations), default=None),
        "bound_holds": not violations,
    }
    iss_ok = (
        f_ok
        & has_command
        & ~saturated
        & ~commands.hold
        & ~commands.held
        & np.isfinite(series_v)
        & np.isfinite(disturbances.rate_omega)
        & np.isfinite(disturbances.rate_alpha)
    )
    # the loads act on omega_z and alpha only (zero input to the augmented states)
    load_rates = np.zeros((n_steps, int(gains["n"])))
    load_rates[:, 0] = disturbances.rate_omega
    load_rates[:, 1] = disturbances.rate_alpha
    iss = IssInputs(x0=x0, v=series_v, load_rates=load_rates, ok=iss_ok, loads_zero=loads_zero, P=P)
    iss_free = iss_ok & ~mismatched
    iss_start = iss_free & (~np.concatenate([[False], iss_free[:-1]]) | change)
    iss_series, iss_violation, iss_certificate = iss_check(
        states, mode, iss, iss_free, iss_start, -rate, options
    )
    iss_certificate["loads_input"] = (
        "AeroDisturbance.state_rate_omega_z / state_rate_alpha"
        if disturbances.rates_recorded
        else "not recorded (an older bag): steps under loads are not ISS-checked"
    )
    drift_series, iss_certificate["on_decay_stretches"] = _iss_on_decay_stretches(
        states, mode, iss, (free, start), -rate, violations, options
    )
    certificate["iss"] = iss_certificate
    windows = mismatch_windows(
        states, commands, mismatched, undisturbed, gains, options, iss, iss_series, iss_violation
    )
    return LyapunovCheck(
        certificate,
        series_v,
        bound,
        violation_mask,
        windows,
        iss_bound=iss_series,
        iss_violation=iss_violation,
        iss_drift_bound=drift_series,
    )


def _iss_on_decay_stretches(  # noqa: PLR0917 - the decay check's stretches and violations
    states: AlignedStates,
    mode: NDArray[np.int64],
    iss: IssInputs,
    stretches: tuple[BoolArray, BoolArray],
    rate_1_s: float,
    violations: list[dict[str, Any]],
    options: AnalysisOptions,
) -> tuple[FloatArray, dict[str, Any]]:
    """The ISS form on exactly the decay check's stretches (``(free, start)``, the same t_s).

    Loads are zero there, so the input is the drift alone: what the moving operating point
    explains of V. Returns the bound's series and its certificate, with the ISS verdict over
    each of the decay check's violating intervals.
    """
    free, start = stretches
    series, violation, certificate = iss_check(states, mode, iss, free, start, rate_1_s, options)
    certificate["on_decay_violations"] = [
        iss_on_interval(states.t, v, iss.v, series, violation, options.decay_v_floor)
        for v in violations
    ][: options.max_listed_violations]
    return series, certificate


def _stretch_summaries(  # noqa: PLR0917 - the decay-bound arrays of one flight
    states: AlignedStates,
    mode: NDArray[np.int64],
    free: BoolArray,
    start: BoolArray,
    v: FloatArray,
    bound: FloatArray,
    violation: BoolArray,
    v_floor: float,
) -> list[dict[str, Any]]:
    """One entry per disturbance-free stretch: extent, mode, V at its ends, violations."""
    t, configuration = states.t, states.configuration
    stretches: list[dict[str, Any]] = []
    stretch_of = np.cumsum(start) - 1
    for number, first in enumerate(np.nonzero(start)[0]):
        members = np.nonzero(free & (stretch_of == number))[0]
        last = int(members[-1])
        bad = violation[members]
        ratios = bound_ratio(v[members], bound[members], v_floor)
        stretches.append(
            {
                "start_s": float(t[first]),
                "end_s": float(t[last]),
                "steps": int(members.size),
                "mode": int(mode[first]),
                "configuration": int(configuration[first]),
                "v_start": float(v[first]),
                "v_end": float(v[last]),
                "violating_steps": int(np.count_nonzero(bad)),
                "max_ratio_v_to_bound": max_or_none(ratios),
            }
        )
    return stretches
