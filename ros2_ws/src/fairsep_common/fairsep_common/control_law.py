"""The switching law u = sat(u0_c + K_j z) with integral action and its watchdog hold (eq. 15).

The one home of the law, written as plain scalar Python so that numba can compile the same
source for the batch simulator (``numba.njit(...)(control_law.decide)`` in
fairsep_sim.core.batch_kernel) while the controller node runs it uncompiled (this module imports
neither numba nor numpy). :class:`fairsep_common.supervisor.SwitchingSupervisor` (the node,
replay, the ROS-free simulations) and :class:`fairsep_common.feedback.SwitchingStateFeedback`
call these functions; the batch kernel calls their compiled form, so every path does the same
floating-point operations in the same order.

The state is x = [omega_z rad/s, alpha rad], the input the elevator command [rad]. The law flies

    z = [omega_z - omega0_c, alpha - alpha0_c, xi],   u_unsat = u0_c + K_j z,   u = sat(u_unsat),

where j is the gain mode (switched on the separation event) and (x0_c, u0_c) the operating point
of the configuration c the *airframe* is in (VehicleState.configuration), so the trim follows
the vehicle and the gain switch alone does not move it. A design with two states has no xi (K_j
has two entries); one with three (``state_order`` ending in the integral state) integrates

    xi_{k+1} = xi_k + T (alpha_k - alpha0_c),   T the design's control period (its gains file),

under the rule :data:`INTEGRATOR_RULE`:

- *conditional integration* (anti-windup, :func:`integrate`): xi is not updated on a watchdog
  hold, nor when the command is saturated and the update K_xi T (alpha - alpha0_c) would drive
  u_unsat further past the limit it is clipped at;
- *bumpless transfer with V(z+) <= V(z-)* (:func:`reset_integrator`): at the first accepted
  state after the gain mode or the configuration changed, xi is reset to the value that keeps
  the command continuous (the new law gives the old law's saturated command at this state),
  clamped into the interval of xi for which V(dx, xi) <= V(dx, xi-) about the point now in
  force (:func:`lyapunov_interval`). V = z^T P z is a convex quadratic in xi, minimal at
  xi_min = -P_xi,dx dx / P_xixi, so the interval runs from xi- to its mirror 2 xi_min - xi-:
  the reset never raises the certificate's V.

A state is *rejected* (:func:`state_fault` not :data:`ACCEPTED`) when it is non-finite, outside
the watchdog's range, stale (older than its limit; only a node has a clock), or when a trim
schedule is flown and the flight condition (Mach, q) is non-finite. A rejected state is not fed
to the law: the command *holds* the run's last command from an accepted state, or u0_c if there
was none (:func:`held_command`), and xi is kept.

The compiled callers need every function here to call only the others (which they register with
numba) and ``math``: keep it so.
"""

from __future__ import annotations

import math
from typing import Any

__all__ = [
    "ACCEPTED",
    "ALPHA_OUT_OF_RANGE",
    "INTEGRATOR_RULE",
    "NON_FINITE_CONDITION",
    "NON_FINITE_STATE",
    "OMEGA_OUT_OF_RANGE",
    "STALE_STATE",
    "command",
    "decide",
    "feedback",
    "held_command",
    "integrate",
    "lyapunov_interval",
    "reset_integrator",
    "saturate",
    "state_fault",
]

#: The anti-windup and reset rule of the integrator (module docstring), named in the gains file
#: and on the GainSet; a gains file naming another rule is refused.
INTEGRATOR_RULE = "conditional-integration/bumpless-reset-v-clamped"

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


def command(  # noqa: PLR0917 (numba calls are positional)
    omega_z_rad_s: float,
    alpha_rad: float,
    x0_omega_z_rad_s: float,
    x0_alpha_rad: float,
    u0_rad: float,
    gain_row: Any,
    integrator: float,
) -> float:
    """u0_c + K_j z before saturation, z = [omega_z - omega0, alpha - alpha0, xi] [rad].

    Args:
        omega_z_rad_s: the state's pitch rate [rad/s].
        alpha_rad: its angle of attack [rad].
        x0_omega_z_rad_s: the operating point's pitch rate [rad/s].
        x0_alpha_rad: the operating point's angle of attack [rad].
        u0_rad: the operating point's elevator [rad].
        gain_row: K_j (omega_z and alpha gains, and the integral's when it has three entries).
        integrator: xi [rad s] (read only for three gains).
    """
    u: float = gain_row[0] * (omega_z_rad_s - x0_omega_z_rad_s) + gain_row[1] * (
        alpha_rad - x0_alpha_rad
    )
    if len(gain_row) > 2:
        u = u + gain_row[2] * integrator
    return u + u0_rad


def lyapunov_interval(
    integrator_before: float, d_omega_z: float, d_alpha: float, p_integral_row: Any
) -> tuple[float, float]:
    """The interval of xi with V(dx, xi) <= V(dx, xi-), V = z^T P z (module docstring).

    V(dx, xi) = dx^T P_xx dx + 2 xi P_xi,dx dx + P_xixi xi^2 is convex in xi with its minimum at
    xi_min = -P_xi,dx dx / P_xixi; the interval is [min, max] of xi- and 2 xi_min - xi-.

    Args:
        integrator_before: xi- [rad s].
        d_omega_z: omega_z - omega0 about the point now in force [rad/s].
        d_alpha: alpha - alpha0 about it [rad].
        p_integral_row: the integral's row of P, [P_xi,omega, P_xi,alpha, P_xixi] (P_xixi > 0).
    """
    centre = -(p_integral_row[0] * d_omega_z + p_integral_row[1] * d_alpha) / p_integral_row[2]
    mirror = 2.0 * centre - integrator_before
    return min(integrator_before, mirror), max(integrator_before, mirror)


def reset_integrator(  # noqa: PLR0917 (numba calls are positional)
    u_target_rad: float,
    omega_z_rad_s: float,
    alpha_rad: float,
    x0_omega_z_rad_s: float,
    x0_alpha_rad: float,
    u0_rad: float,
    gain_row: Any,
    integrator_before: float,
    p_integral_row: Any,
) -> float:
    """xi after a gain or operating-point change: bumpless, clamped so that V does not rise.

    The xi with u0_c + K_j z = ``u_target_rad`` (the command stays continuous), clamped into
    :func:`lyapunov_interval` about the point now in force. Unchanged without an integral gain.

    Args:
        u_target_rad: the command to continue (the old law's, saturated, at this state) [rad].
        omega_z_rad_s, alpha_rad: the state [rad/s, rad].
        x0_omega_z_rad_s, x0_alpha_rad, u0_rad: the operating point now in force.
        gain_row: K_j now in force (three entries; two: no integrator, xi- returned).
        integrator_before: xi- [rad s].
        p_integral_row: the integral's row of P (:func:`lyapunov_interval`).
    """
    if len(gain_row) < 3 or gain_row[2] == 0.0:
        return integrator_before
    d_omega = omega_z_rad_s - x0_omega_z_rad_s
    d_alpha = alpha_rad - x0_alpha_rad
    proportional: float = gain_row[0] * d_omega + gain_row[1] * d_alpha
    bumpless: float = (u_target_rad - u0_rad - proportional) / gain_row[2]
    low, high = lyapunov_interval(integrator_before, d_omega, d_alpha, p_integral_row)
    return min(max(bumpless, low), high)


def integrate(  # noqa: PLR0917 (numba calls are positional)
    integrator: float,
    alpha_deviation_rad: float,
    period_s: float,
    u_unsaturated_rad: float,
    u_limit_rad: float,
    integral_gain: float,
) -> float:
    """xi_{k+1} = xi_k + T (alpha_k - alpha0_c), unless it would deepen the saturation.

    Conditional integration: when u_unsat is past +limit (-limit) and the update would move it
    further up (down), xi is kept.

    Args:
        integrator: xi_k [rad s].
        alpha_deviation_rad: alpha_k - alpha0_c [rad].
        period_s: T, the design's control period [s].
        u_unsaturated_rad: this step's u_unsat [rad].
        u_limit_rad: the saturation [rad] (``math.inf``: none).
        integral_gain: K_j's integral entry [rad / (rad s)].
    """
    increment = period_s * alpha_deviation_rad
    drive = integral_gain * increment
    if (u_unsaturated_rad > u_limit_rad and drive > 0.0) or (
        u_unsaturated_rad < -u_limit_rad and drive < 0.0
    ):
        return integrator
    return integrator + increment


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
    integrator: float,
    u_transfer_rad: float,
    p_integral_row: Any,
    period_s: float,
) -> tuple[float, float, float, float]:
    """One step of the law (module docstring): u = sat(u0_c + K_j z), or the hold; xi's update.

    Args:
        omega_z_rad_s: the state's pitch rate [rad/s].
        alpha_rad: its angle of attack [rad].
        x0_omega_z_rad_s: the airframe configuration's operating point, pitch rate [rad/s].
        x0_alpha_rad: its angle of attack [rad].
        u0_rad: its elevator [rad].
        gain_row: K_j of the answering mode (2 entries, or 3 with the integral's).
        u_limit_rad: saturation of the absolute command [rad] (``math.inf``: none).
        fault: :func:`state_fault` of the state (anything but ACCEPTED holds).
        last_good_u_rad: the run's last command from an accepted state (NaN: none yet).
        integrator: xi before this step [rad s] (0 without an integrator).
        u_transfer_rad: NaN, or (first accepted state after a gain or configuration change) the
            old law's saturated command at this state, continued by :func:`reset_integrator`.
        p_integral_row: the integral's row of P (read only with three gains and a transfer).
        period_s: T of the integrator [s] (read only with three gains).

    Returns:
        The command, the command before saturation (both the held one for a hold), xi used for
        this command (after a reset) and xi for the next step.
    """
    if fault != ACCEPTED:
        held = held_command(u0_rad, last_good_u_rad)
        return held, held, integrator, integrator
    xi = integrator
    if not math.isnan(u_transfer_rad):
        xi = reset_integrator(
            u_transfer_rad,
            omega_z_rad_s,
            alpha_rad,
            x0_omega_z_rad_s,
            x0_alpha_rad,
            u0_rad,
            gain_row,
            xi,
            p_integral_row,
        )
    u_unsaturated = command(
        omega_z_rad_s, alpha_rad, x0_omega_z_rad_s, x0_alpha_rad, u0_rad, gain_row, xi
    )
    u = saturate(u_unsaturated, u_limit_rad)
    xi_next = xi
    if len(gain_row) > 2:
        xi_next = integrate(
            xi, alpha_rad - x0_alpha_rad, period_s, u_unsaturated, u_limit_rad, gain_row[2]
        )
    return u, u_unsaturated, xi, xi_next
