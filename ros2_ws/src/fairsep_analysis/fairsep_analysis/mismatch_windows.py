"""Mismatch windows of a recorded flight against the GainSet's mismatch certificate.

docs/mismatch.md. A mismatch window is a maximal run of steps where the command's mode j
differs from the recorded plant configuration i (VehicleState.configuration); it ends at the
first matched state. The GainSet's mismatch certificate gives beta_ij, the certified growth
rate of V while plant i flies gains K_j, and the window's bound is exp(beta_ij tau) for its
length tau. Per window: V before (first mismatched state) and after (first matched state), V as
flown (:mod:`.lyapunov_series`), ``v_growth`` = V_after / V_before, ``bound``; ``within_bound``
checks V(t) <= V(t_s) exp(beta_ij (t - t_s)) on the window's disturbance-free steps (t_s the
first of each run of them; the whole window when it is disturbance-free; None when no two
consecutive steps are disturbance-free, i.e. nothing could be compared); ``disturbed`` says
whether separation loads act during it (then v_growth includes their effect and is not
compared); ``longer_than_tau_max`` flags a window longer than the pair's tau_max = ln(factor) /
beta_ij. Mismatched steps are not decay-checked (the certificate claims growth at most beta_ij
there). Each window's ISS bound (r = beta_ij) is :mod:`.iss_check`'s form.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from fairsep_analysis.alignment import AlignedCommands, AlignedStates, BoolArray, FloatArray
from fairsep_analysis.iss_check import IssInputs
from fairsep_analysis.options import AnalysisOptions
from fairsep_analysis.reductions import bound_ratio, max_or_none, nan_to_none

__all__ = ["mismatch_windows", "mismatched_steps"]


def mismatched_steps(commands: AlignedCommands, states: AlignedStates) -> BoolArray:
    """Steps answered with the gains of a mode other than the plant's configuration."""
    mismatched: BoolArray = (
        commands.has_command
        & (commands.mode > 0)
        & (states.configuration > 0)
        & (commands.mode != states.configuration)
    )
    return mismatched


def mismatch_windows(  # noqa: PLR0917 - the aligned streams of one flight
    states: AlignedStates,
    commands: AlignedCommands,
    mismatched: BoolArray,
    undisturbed: BoolArray,
    gains: dict[str, Any],
    options: AnalysisOptions,
    iss: IssInputs,
    iss_series: FloatArray,
    iss_violation: BoolArray,
) -> list[dict[str, Any]]:
    """Each mismatch window: extent, pair, V growth vs the certified bound (module docstring).

    Also the ISS bound of the window (r = beta_ij, the recorded inputs), written into
    ``iss_series`` / ``iss_violation`` for the window's mismatched steps.
    """
    t, n_steps = states.t, states.n_steps
    mode, configuration = commands.mode, states.configuration
    factor = gains["mismatch_factor"]
    windows: list[dict[str, Any]] = []
    k = 0
    while k < n_steps:
        if not mismatched[k]:
            k += 1
            continue
        first, i, j = k, int(configuration[k]), int(mode[k])
        while k < n_steps and mismatched[k] and configuration[k] == i and mode[k] == j:
            k += 1
        end = min(k, n_steps - 1)  # the first matched state (or the last state recorded)
        v = iss.v[first : end + 1]
        duration = float(t[end] - t[first])
        rate = gains["mismatch_rates"].get((i, j))
        free = undisturbed[first : end + 1] & np.isfinite(v)
        entry: dict[str, Any] = {
            "start_s": float(t[first]),
            "duration_s": duration,
            "steps": int(k - first),
            "plant_mode": i,
            "gain_mode": j,
            "v_before": float(v[0]),
            "v_after": float(v[-1]),
            "v_growth": float(v[-1] / v[0]) if v[0] > options.decay_v_floor else None,
            "disturbed": not bool(np.all(free)),
            "growth_rate_1_s": rate,
            "bound": None,
            "within_bound": None,
            "checked_steps": 0,
            "tau_max_s": None,
            "longer_than_tau_max": None,
            "ended": k < n_steps,
        }
        entry.update(
            iss_bound=None,
            iss_v_before=None,
            iss_v_after=None,
            iss_v_bound_after=None,
            iss_eps_at_end_1_s=None,
            within_iss_bound=None,
            iss_checked_steps=0,
            iss_max_ratio_v_to_bound=None,
            within_bound_basis=None,
        )
        if rate is not None:
            holds, checked = _growth_bound_holds(t[first : end + 1], v, free, rate, options)
            tau_max = math.log(factor) / rate if rate > 0.0 and factor > 1.0 else math.inf
            entry.update(
                bound=float(np.exp(rate * duration)),
                within_bound=holds if checked else None,
                checked_steps=checked,
                tau_max_s=nan_to_none(tau_max) if math.isfinite(tau_max) else None,
                longer_than_tau_max=duration > tau_max,
                within_bound_basis="disturbance_free" if checked else None,
            )
            if end > first and bool(np.all(iss.ok[first : end + 1])):
                _window_iss(entry, t, first, end, rate, iss, iss_series, iss_violation, options)
        windows.append(entry)
    return windows


def _growth_bound_holds(
    t: FloatArray, v: FloatArray, free: BoolArray, rate: float, options: AnalysisOptions
) -> tuple[bool, int]:
    """V(t) <= V(t_s) exp(rate (t - t_s)) on every run of free steps (t_s its first step).

    Returns:
        Whether it holds, and the steps compared (runs of one step compare nothing).
    """
    holds, checked, k = True, 0, 0
    while k < v.size:
        if not free[k]:
            k += 1
            continue
        first = k
        while k < v.size and free[k]:
            k += 1
        bound = v[first] * np.exp(rate * (t[first:k] - t[first]))
        excess = v[first:k] - (bound * (1.0 + options.decay_rel_tol) + options.decay_v_floor)
        holds = holds and bool(np.all(excess <= 0.0))
        checked += k - first if k - first > 1 else 0
    return holds, checked


def _window_iss(  # noqa: PLR0917 - one window and the flight's ISS arrays
    entry: dict[str, Any],
    t: FloatArray,
    first: int,
    end: int,
    rate: float,
    iss: IssInputs,
    iss_series: FloatArray,
    iss_violation: BoolArray,
    options: AnalysisOptions,
) -> None:
    """The window's ISS bound (r = beta_ij, recorded inputs), V about the x0 flown per step.

    A disturbed window's ``within_bound`` is its ISS verdict (``within_bound_basis`` "iss"): the
    certificate bounds the mismatch, the ISS form adds what the recorded loads can add; the
    disturbance-free ``bound`` stays reported beside it.
    """
    bound, eps, _, _ = iss.run(t, first, end, rate)
    v = iss.v[first : end + 1]
    v_floor = options.decay_v_floor
    bad = v > bound * (1.0 + options.decay_rel_tol) + v_floor
    iss_series[first:end] = bound[:-1]
    iss_violation[first:end] = bad[:-1]
    within = not bool(np.any(bad))
    entry.update(
        iss_bound=float(bound[-1] / v[0]) if v[0] > v_floor else None,
        iss_v_before=float(v[0]),
        iss_v_after=float(v[-1]),
        iss_v_bound_after=float(bound[-1]),
        iss_eps_at_end_1_s=float(eps[-1]),
        within_iss_bound=within,
        iss_checked_steps=int(v.size),
        iss_max_ratio_v_to_bound=max_or_none(bound_ratio(v, bound, v_floor)),
    )
    if entry["disturbed"]:
        entry.update(within_bound=within, within_bound_basis="iss")
