"""The switching law u = sat(u0_j + K_j (x - x0_j)) with its watchdog hold (paper eq. 15).

The one home of the law, written as plain scalar Python so that numba can compile the same
source for the batch simulator (``numba.njit(...)(control_law.decide)`` in
fairsep_sim.core.batch_kernel) while the controller node runs it uncompiled (this module imports
neither numba nor numpy). :class:`fairsep_common.supervisor.SwitchingSupervisor` (the node,
replay, the ROS-free simulations) and :class:`fairsep_common.feedback.SwitchingStateFeedback`
call these functions; the batch kernel calls their compiled form, so every path does the same
floating-point operations in the same order.

The state is x = [omega_z rad/s, alpha rad], the input the elevator command [rad]. A state is
*rejected* (:func:`state_fault` not :data:`ACCEPTED`) when it is non-finite, outside the
watchdog's range, stale (older than its limit; only a node has a clock), or when a trim schedule
is flown and the flight condition (Mach, q) is non-finite. A rejected state is not fed to the law:
the command *holds* the run's last command from an accepted state, or u0_j if there was none
(:func:`held_command`).

The compiled callers need every function here to call only the others (which they register with
numba) and ``math``: keep it so.
"""

from __future__ import annotations

import math
from typing import Any

__all__ = [
    "ACCEPTED",
    "ALPHA_OUT_OF_RANGE",
    "NON_FINITE_CONDITION",
    "NON_FINITE_STATE",
    "OMEGA_OUT_OF_RANGE",
    "STALE_STATE",
    "decide",
    "feedback",
    "held_command",
    "saturate",
    "state_fault",
]

#: :func:`state_fault`: the state is fed to the law.
ACCEPTED = 0
#: omega_z or alpha is NaN or infinite.
NON_FINITE_STATE = 1
#: a trim schedule is flown and the state's Mach or dynamic pressure is non-finite.
NON_FINITE_CONDITION = 2
#: |omega_z| exceeds the watchdog's limit.
OMEGA_OUT_OF_RANGE = 3
#: |alpha| exceeds the watchdog's limit.
ALPHA_OUT_OF_RANGE = 4
#: the state is older than the watchdog's limit against the current time.
STALE_STATE = 5


def state_fault(  # noqa: PLR0917 (numba calls are positional)
    omega_z_rad_s: float,
    alpha_rad: float,
    mach: float,
    dynamic_pressure_pa: float,
    scheduled: bool,
    max_abs_omega_z_rad_s: float,
    max_abs_alpha_rad: float,
    age_s: float,
    stale_limit_s: float,
) -> int:
    """Why the watchdog rejects a state (the first reason, in the order of the codes), or 0.

    Args:
        omega_z_rad_s: the state's pitch rate [rad/s].
        alpha_rad: its angle of attack [rad].
        mach: its Mach number (read only when ``scheduled``).
        dynamic_pressure_pa: its dynamic pressure [Pa] (read only when ``scheduled``).
        scheduled: True when the operating points follow (Mach, q).
        max_abs_omega_z_rad_s: the watchdog's |omega_z| limit [rad/s].
        max_abs_alpha_rad: the watchdog's |alpha| limit [rad].
        age_s: current time minus the state's stamp [s] (NaN: no clock, never stale).
        stale_limit_s: the watchdog's age limit [s].
    """
    if not (math.isfinite(omega_z_rad_s) and math.isfinite(alpha_rad)):
        return NON_FINITE_STATE
    if scheduled and not (math.isfinite(mach) and math.isfinite(dynamic_pressure_pa)):
        return NON_FINITE_CONDITION
    if abs(omega_z_rad_s) > max_abs_omega_z_rad_s:
        return OMEGA_OUT_OF_RANGE
    if abs(alpha_rad) > max_abs_alpha_rad:
        return ALPHA_OUT_OF_RANGE
    if age_s > stale_limit_s:
        return STALE_STATE
    return ACCEPTED


def feedback(gain_row: Any, deviation: Any) -> float:
    """K_j (x - x0_j) for one input: K_j1 dx_1 + K_j2 dx_2 + ... summed in state order.

    Args:
        gain_row: one row of K_j (a sequence of n floats).
        deviation: x - x0_j (a sequence of n floats) [rad/s, rad].
    """
    u: float = gain_row[0] * deviation[0]
    for i in range(1, len(deviation)):
        u = u + gain_row[i] * deviation[i]
    return u


def saturate(u_rad: float, limit_rad: float) -> float:
    """u clipped to +/- limit [rad] (``math.inf``: no limit, u unchanged)."""
    return min(max(u_rad, -limit_rad), limit_rad)


def held_command(u0_rad: float, last_good_u_rad: float) -> float:
    """The command a rejected state holds: the last good one, or u0_j if there is none (NaN)."""
    return u0_rad if math.isnan(last_good_u_rad) else last_good_u_rad


def decide(  # noqa: PLR0917 (numba calls are positional)
    omega_z_rad_s: float,
    alpha_rad: float,
    x0_omega_z_rad_s: float,
    x0_alpha_rad: float,
    u0_rad: float,
    gain_row: Any,
    u_limit_rad: float,
    fault: int,
    last_good_u_rad: float,
) -> tuple[float, float]:
    """(u, u unsaturated) for one state: u = sat(u0_j + K_j (x - x0_j)), or the hold.

    Args:
        omega_z_rad_s: the state's pitch rate [rad/s].
        alpha_rad: its angle of attack [rad].
        x0_omega_z_rad_s: the operating point's pitch rate [rad/s].
        x0_alpha_rad: the operating point's angle of attack [rad].
        u0_rad: the operating point's elevator [rad].
        gain_row: K_j of the answering mode (omega_z and alpha gains).
        u_limit_rad: saturation of the absolute command [rad] (``math.inf``: none).
        fault: :func:`state_fault` of the state (anything but ACCEPTED holds).
        last_good_u_rad: the run's last command from an accepted state (NaN: none yet).

    Returns:
        The command and the command before saturation (both the held one for a hold).
    """
    if fault != ACCEPTED:
        held = held_command(u0_rad, last_good_u_rad)
        return held, held
    u_unsaturated = (
        feedback(gain_row, (omega_z_rad_s - x0_omega_z_rad_s, alpha_rad - x0_alpha_rad)) + u0_rad
    )
    return saturate(u_unsaturated, u_limit_rad), u_unsaturated
