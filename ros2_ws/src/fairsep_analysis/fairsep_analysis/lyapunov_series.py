"""V along a recorded flight, as the controller computes it, and its agreement with the controller.

V = z^T P z with the recorded GainSet's P (n x n) and z the state about the operating point
flown: z = [omega_z - omega0, alpha - alpha0, xi] where xi are the augmented states after
omega_z, alpha in ``state_order`` (the alpha integral of an integral-action design; none for
2-state designs). The operating point (x0, u0) is the airframe configuration's
(VehicleState.configuration) for augmented designs; for 2-state designs it is the answering
command's mode's or the configuration's, whichever agrees with the controller's own
``ControllerStatus.lyapunov_value`` (they differ only in mismatch windows; the mode's when
nothing tells them apart). Scheduled points at each state's (Mach, q).

xi: ``ControllerStatus.integrator_state`` is the xi used for the command of the state the status
answers (before that step's update). Between statuses it is continued by the law's integration
xi_{k+1} = xi_k + T (alpha_k - alpha0_k) (T = ``GainSet.integrator_period``, else the step's
period) from the last status at or before k (zero before the first), so V is exact at every
status and reconstructed between them (an anti-windup clamp or reset between two statuses is
not reproduced: the next status corrects it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from fairsep_analysis.alignment import AlignedCommands, AlignedStates, FloatArray
from fairsep_common.bag.reader import FlightLog

__all__ = [
    "V_AGREEMENT_REL_TOL",
    "FlownV",
    "controller_agreement",
    "flown_v",
    "v_disagreement_text",
]

#: Relative difference from the controller's lyapunov_value beyond which V disagrees [-]
#: (same state, same P, same operating point: floating-point rounding is ~1e-15).
V_AGREEMENT_REL_TOL = 1e-6
#: Absolute slack of that comparison: V below it is rounding [-].
V_AGREEMENT_ABS_TOL = 1e-15


@dataclass(frozen=True)
class FlownV:
    """V along the flight and what it was computed from."""

    v: FloatArray
    #: z per state (n_steps, n).
    z: FloatArray
    #: The operating state flown per state (n_steps, n): omega0, alpha0, then zeros.
    x0: FloatArray
    #: "mode" or "configuration": whose operating point z is about.
    basis: str
    #: The agreement with the controller's lyapunov_value (:func:`controller_agreement`).
    agreement: dict[str, Any]


def _operating_points(
    states: AlignedStates, index: NDArray[np.int64], gains: dict[str, Any]
) -> FloatArray:
    """(omega0, alpha0) per state of the 1-based mode/configuration ``index`` (scheduled: at
    the state's Mach and q)."""
    x_trim = gains["x_trim"]
    index = np.clip(index, 1, None)
    points = gains.get("points")
    if points is not None:
        x0 = points.at_each(index, states.mach, states.dynamic_pressure_pa)[0]
    else:
        x0 = x_trim[np.minimum(index, len(x_trim)) - 1]
    return np.asarray(x0, dtype=np.float64).reshape(index.size, -1)[:, :2]


def _status_rows(log: FlightLog, t: FloatArray) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """(state index, status index) of every status stamped exactly at a state's stamp."""
    if not log.status_t_s.size or not t.size:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    status_ns = np.round(log.status_t_s * 1e9).astype(np.int64)
    state_ns = np.round(t * 1e9).astype(np.int64)
    position = np.clip(np.searchsorted(state_ns, status_ns), 0, state_ns.size - 1)
    match = state_ns[position] == status_ns
    return position[match].astype(np.int64), np.nonzero(match)[0].astype(np.int64)


def _augmented_states(
    log: FlightLog,
    states: AlignedStates,
    alpha0: FloatArray,
    n_augmented: int,
    integrator_period_s: float,
) -> FloatArray:
    """xi per state (module docstring): the recorded value at statuses, integrated between."""
    n_steps = states.n_steps
    xi = np.zeros((n_steps, n_augmented))
    if not n_augmented:
        return xi
    recorded = log.status_integrator_state
    state_rows, status_rows = _status_rows(log, states.t)
    if recorded.ndim == 2 and recorded.shape[1] >= n_augmented and status_rows.size:
        # statuses of an answered state (a separation event's has no command: V is NaN, xi empty)
        keep = np.isfinite(recorded[status_rows, :n_augmented]).all(axis=1)
        keep &= np.isfinite(log.status_lyapunov[status_rows])
        state_rows, status_rows = state_rows[keep], status_rows[keep]
    else:
        state_rows = status_rows = np.zeros(0, dtype=np.int64)
    # increments xi_{k+1} - xi_k = T (alpha_k - alpha0_k), the first column (alpha integral);
    # T the GainSet's integrator period, else the step's own period
    increment = np.zeros(n_steps)
    period = np.diff(states.t) if not integrator_period_s > 0 else integrator_period_s
    increment[1:] = period * (states.alpha[:-1] - alpha0[:-1])
    integral = np.cumsum(increment)
    anchor_value = np.zeros(n_steps)
    anchor_integral = np.zeros(n_steps)
    anchor_at = np.full(n_steps, -1, dtype=np.int64)
    if state_rows.size:
        # the last status at or before each state anchors it (a later status of one state wins)
        anchor_at[state_rows] = np.arange(state_rows.size)
        anchor_at = np.maximum.accumulate(anchor_at)
        anchored = anchor_at >= 0
        rows = state_rows[anchor_at[anchored]]
        anchor_value[anchored] = recorded[status_rows[anchor_at[anchored]], 0]
        anchor_integral[anchored] = integral[rows]
    xi[:, 0] = anchor_value + integral - anchor_integral
    if n_augmented > 1 and state_rows.size:  # further augmented states: held between statuses
        anchored = anchor_at >= 0
        xi[anchored, 1:] = recorded[status_rows[anchor_at[anchored]], 1:n_augmented]
    return xi


def controller_agreement(log: FlightLog, t: FloatArray, v: FloatArray) -> dict[str, Any]:
    """V against the controller's own lyapunov_value at every status stamped at a state.

    Returns:
        ``compared`` statuses, ``disagreeing`` ones (beyond :data:`V_AGREEMENT_REL_TOL`),
        ``max_rel_diff`` (None when nothing was compared).
    """
    state_rows, status_rows = _status_rows(log, t)
    theirs = log.status_lyapunov[status_rows] if log.status_lyapunov.size else np.zeros(0)
    ours = v[state_rows]
    valid = np.isfinite(theirs) & np.isfinite(ours)
    ours, theirs = ours[valid], theirs[valid]
    if not ours.size:
        return {"compared": 0, "disagreeing": 0, "max_rel_diff": None}
    diff = np.abs(ours - theirs)
    rel = diff / np.maximum(np.abs(theirs), 1e-300)
    bad = diff > V_AGREEMENT_REL_TOL * np.abs(theirs) + V_AGREEMENT_ABS_TOL
    return {
        "compared": int(ours.size),
        "disagreeing": int(np.count_nonzero(bad)),
        "max_rel_diff": float(np.max(rel)),
    }


def flown_v(
    log: FlightLog, states: AlignedStates, commands: AlignedCommands, gains: dict[str, Any]
) -> FlownV:
    """V along the flight (module docstring) and its agreement with the controller."""
    n = int(gains["n"])
    n_augmented = max(n - 2, 0)
    by_mode = np.where(commands.has_command, commands.mode, 1).astype(np.int64)
    bases = ["configuration"] if n_augmented else ["mode", "configuration"]
    best: FlownV | None = None
    for basis in bases:
        index = states.configuration if basis == "configuration" else by_mode
        x0_2 = _operating_points(states, np.asarray(index, dtype=np.int64), gains)
        x0 = np.zeros((states.n_steps, n))
        x0[:, :2] = x0_2
        z = np.stack([states.omega, states.alpha], axis=1) - x0_2
        if n_augmented:
            period = float(gains.get("integrator_period_s", 0.0))
            xi = _augmented_states(log, states, x0_2[:, 1], n_augmented, period)
            z = np.concatenate([z, xi], axis=1)
        v = np.einsum("ki,ij,kj->k", z, gains["P"], z)
        candidate = FlownV(v, z, x0, basis, controller_agreement(log, states.t, v))
        if best is None or candidate.agreement["disagreeing"] < best.agreement["disagreeing"]:
            best = candidate
        if not best.agreement["disagreeing"]:
            break
    assert best is not None
    return best


def v_disagreement_text(agreement: dict[str, Any]) -> str:
    """One line naming a disagreement of V with the controller ("" when there is none)."""
    if not agreement.get("disagreeing"):
        return ""
    worst = agreement.get("max_rel_diff")
    return (
        f"V recomputed from the states disagrees with the controller's lyapunov_value at"
        f" {agreement['disagreeing']} of {agreement['compared']} statuses (max relative"
        f" difference {worst:.3g})"
        if worst is not None and math.isfinite(worst)
        else f"V disagrees with the controller's lyapunov_value at {agreement['disagreeing']}"
        " statuses"
    )
