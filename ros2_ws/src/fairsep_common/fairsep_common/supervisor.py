"""ROS-free switching supervisor: mode selection from separation phases, watchdog, trim offset.

The controller node (and so the replay), the ROS-free closed-loop simulation
(``fairsep_sim.core.simulation.simulate_closed_loop``, and so the Monte Carlo reference path), the
disturbance calibration and the tests all use this one object. Per state it decides

    u = sat(u0_c + K_j z),   z = [x - x0_c, xi],   j = 1 before the trigger phase, 2 from it on,

by :func:`fairsep_common.control_law.decide`, the law's one home (the batch simulator runs the
same function compiled), where (x0_c, u0_c) is the operating point of the configuration c the
airframe is in (the state's ``configuration``; the mode when a caller gives none), the point the
linear design is flown about (:class:`fairsep_common.trim_schedule.OperatingPoints`: fixed, zero
for the linear scenarios and the paper's trim point per configuration; or scheduled,
interpolated bilinearly at the state's Mach number and dynamic pressure from the nonlinear
model's trim tables), sat clips to +/- u_limit, and xi is the integral of alpha - alpha0_c of a
design with integral action (none for two states), kept here between states with the law's
anti-windup and bumpless reset (fairsep_common.control_law).
A state that is non-finite, out of range or stale (:func:`fairsep_common.control_law.state_fault`)
is not fed to the law: the supervisor returns a *hold* (the last good command, or u0 if there was
none) and says why.

:meth:`SwitchingSupervisor.decide_batch` is the same decision for N runs that share one separation
history: the same mode, operating points, law and watchdog per run.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from fairsep_common.control_law import (
    ACCEPTED,
    ALPHA_OUT_OF_RANGE,
    NON_FINITE_CONDITION,
    NON_FINITE_STATE,
    OMEGA_OUT_OF_RANGE,
    STALE_STATE,
    command,
    decide,
    saturate,
    state_fault,
)
from fairsep_common.phases import (
    DEFAULT_TRIGGER_PHASE,
    MODE_WITH_FAIRING,
    MODE_WITHOUT_FAIRING,
    SeparationPhase,
)
from fairsep_common.trim_schedule import OperatingPoints, TrimScheduleError

ARMED = SeparationPhase.ARMED
LATERAL_PUSH_DONE = SeparationPhase.LATERAL_PUSH_DONE

#: The controller node's default saturation of the absolute elevator command (its parameter
#: ``u_limit_rad``) [rad]; the ROS-free simulations fly the same.
DEFAULT_U_LIMIT_RAD = math.radians(20.0)


class FeedbackLaw(Protocol):
    """The gains K_j, V = z^T P z and the integrator data of a law (fairsep_common.feedback)."""

    integrator_period_s: float
    p_integral_row: NDArray[np.float64]

    @property
    def has_integrator(self) -> bool: ...

    def gain(self, mode_index: int) -> NDArray[np.float64]: ...

    def lyapunov(self, x: NDArray[np.float64]) -> float: ...


class SupervisorError(ValueError):
    """Invalid supervisor configuration."""


@dataclass(frozen=True)
class WatchdogLimits:
    """Validity limits for incoming states.

    Attributes:
        max_abs_omega_z_rad_s: states with a larger |omega_z| are rejected [rad/s].
        max_abs_alpha_rad: states with a larger |alpha| are rejected [rad].
        stale_limit_s: a state older than this against the current time is rejected [s].
    """

    max_abs_omega_z_rad_s: float = 3.0
    max_abs_alpha_rad: float = 0.6
    stale_limit_s: float = 0.05

    def __post_init__(self) -> None:
        for name in ("max_abs_omega_z_rad_s", "max_abs_alpha_rad", "stale_limit_s"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0.0):
                raise SupervisorError(f"watchdog limit {name} must be finite and > 0, got {value}")


@dataclass(frozen=True)
class Decision:
    """The supervisor's answer to one state."""

    delta_e_rad: float
    delta_e_unsaturated_rad: float
    mode: int
    saturated: bool
    hold: bool
    reason: str
    lyapunov_value: float
    switched: bool
    integrator_state: tuple[float, ...] = ()
    """xi used for this command [rad s] (before this step's update); empty without one."""


@dataclass(frozen=True, eq=False)
class BatchDecision:
    """The supervisor's answer to the states of N runs (arrays have one entry per run)."""

    delta_e_rad: NDArray[np.float64]
    delta_e_unsaturated_rad: NDArray[np.float64]
    mode: int
    saturated: NDArray[np.bool_]
    hold: NDArray[np.bool_]
    switched: bool
    last_good_u_rad: NDArray[np.float64]
    """Each run's last command from an accepted state (nan: none yet); pass it to the next step."""
    integrator: NDArray[np.float64]
    """Each run's xi for the next step [rad s] (zeros without one); pass it to the next step."""
    flown: NDArray[np.int64]
    """Each run's (mode, configuration) last flown (N x 2; 0: none); pass it to the next step."""


@dataclass
class SwitchingSupervisor:
    """Mode switching on the separation phase plus the watchdog (see module docstring).

    Args:
        law: the certified feedback law.
        x_trim: fixed operating points x0_j [rad/s, rad], one row per mode (a single row is
            used for every mode); None with ``operating_points``.
        u_trim_rad: fixed operating points u0_j [rad], one per mode (a single value for all).
        operating_points: the operating points (fixed or scheduled in Mach and q) instead of
            ``x_trim`` / ``u_trim_rad``.
        u_limit_rad: saturation of the absolute command [rad]; None for no limit.
        trigger_phase: first separation phase that selects mode 2 (default BOLT_FIRED = t0).
        limits: watchdog limits.
    """

    law: FeedbackLaw
    x_trim: NDArray[np.float64] | None = None
    u_trim_rad: NDArray[np.float64] | float = 0.0
    operating_points: OperatingPoints | None = None
    u_limit_rad: float | None = None
    trigger_phase: int = DEFAULT_TRIGGER_PHASE
    limits: WatchdogLimits = field(default_factory=WatchdogLimits)
    mode: int = MODE_WITH_FAIRING
    separation_phase: int = ARMED
    switch_count: int = 0
    last_switch_time_s: float = 0.0
    rejected_states: int = 0
    missed_steps: int = 0
    late_steps: int = 0
    _pending_switch: bool = False
    _last_step: int | None = None
    _last_good_u: float = math.nan
    _integrator: float = 0.0
    _flown: tuple[int, int] = (0, 0)

    def __post_init__(self) -> None:
        if not ARMED < self.trigger_phase <= LATERAL_PUSH_DONE:
            raise SupervisorError(
                f"trigger_phase must be a separation phase 1..5 (BOLT_FIRED..LATERAL_PUSH_DONE),"
                f" got {self.trigger_phase}"
            )
        if self.operating_points is None:
            x_trim = np.atleast_2d(
                np.asarray(0.0 if self.x_trim is None else self.x_trim, dtype=float)
            )
            u_trim = np.atleast_1d(np.asarray(self.u_trim_rad, dtype=float)).reshape(-1)
            if not (np.all(np.isfinite(x_trim)) and np.all(np.isfinite(u_trim))):
                raise SupervisorError("operating points (x_trim, u_trim) must be finite")
            if len(x_trim) != len(u_trim) and 1 not in (len(x_trim), len(u_trim)):
                raise SupervisorError(f"{len(x_trim)} x_trim rows but {len(u_trim)} u_trim values")
            n_modes = max(len(x_trim), len(u_trim))
            try:
                self.operating_points = OperatingPoints.fixed(
                    x_trim, u_trim, n_modes, x_trim.shape[1]
                )
            except TrimScheduleError as error:
                raise SupervisorError(str(error)) from None
        elif self.x_trim is not None:
            raise SupervisorError("give either x_trim / u_trim_rad or operating_points, not both")
        self._points: OperatingPoints = self.operating_points
        self._u_trim = np.asarray(self._points.u0_rad).reshape(-1)
        self.check_u_limit(self.u_limit_rad)

    def check_u_limit(self, u_limit_rad: float | None) -> None:
        """Raise SupervisorError unless ``u_limit_rad`` is a usable saturation for this trim.

        Args:
            u_limit_rad: saturation of the absolute command [rad], or None for no limit.
        """
        if u_limit_rad is not None and not (math.isfinite(u_limit_rad) and u_limit_rad > 0.0):
            raise SupervisorError(f"u_limit_rad must be finite and > 0, got {u_limit_rad}")
        if u_limit_rad is not None and np.any(np.abs(self._u_trim) >= u_limit_rad):
            raise SupervisorError(
                f"trim elevator {self._u_trim} rad is outside the limit +/- {u_limit_rad:.4g} rad"
            )

    def retune(self, u_limit_rad: float | None, limits: WatchdogLimits) -> None:
        """Change the saturation and the watchdog limits in flight (validated as at construction).

        Takes effect at the next state answered; the mode, counters and held command are kept.

        Raises:
            SupervisorError: the new limit is not finite and positive, or inside the trim.
        """
        self.check_u_limit(u_limit_rad)
        self.u_limit_rad = u_limit_rad
        self.limits = limits

    @property
    def scheduled(self) -> bool:
        """True when the operating points follow the flight condition (Mach, q)."""
        return self._points.scheduled

    def operating_point(
        self, mode: int, mach: float = math.nan, dynamic_pressure_pa: float = math.nan
    ) -> tuple[NDArray[np.float64], float]:
        """(x0_j, u0_j) of the 1-based mode j at (Mach, q [Pa]) (fixed points ignore both)."""
        return self._points.at(mode, mach, dynamic_pressure_pa)

    def on_separation_phase(self, phase: int) -> bool:
        """Record a separation phase; return True if it selects a new mode.

        Phases may arrive more than once (latched history) and in any order; only the highest
        phase seen counts. The switch takes effect at the next state answered.
        """
        self.separation_phase = max(self.separation_phase, phase)
        wanted = MODE_WITHOUT_FAIRING if self.separation_phase >= self.trigger_phase else self.mode
        if wanted != self.mode:
            self.mode = wanted
            self._pending_switch = True
            return True
        return False

    def _reason(self, fault: int, x: NDArray[np.float64], age_s: float | None) -> str:
        """Why the watchdog rejected a state (``fault`` of control_law.state_fault), for humans."""
        limits = self.limits
        if fault == NON_FINITE_STATE:
            return "non-finite state"
        if fault == NON_FINITE_CONDITION:
            return "non-finite flight condition (mach, dynamic_pressure) for the trim schedule"
        if fault == OMEGA_OUT_OF_RANGE:
            return (
                f"|omega_z| = {abs(x[0]):.3g} rad/s exceeds"
                f" {limits.max_abs_omega_z_rad_s:.3g} rad/s"
            )
        if fault == ALPHA_OUT_OF_RANGE:
            return f"|alpha| = {abs(x[1]):.3g} rad exceeds {limits.max_abs_alpha_rad:.3g} rad"
        if fault == STALE_STATE:
            return f"stale state: {age_s:.3g} s old (limit {limits.stale_limit_s:.3g} s)"
        return ""

    def _fault(self, x: NDArray[np.float64], age_s: float | None, mach: float, q_pa: float) -> int:
        """control_law.state_fault of one state under this supervisor's watchdog."""
        if x.shape != (2,):
            raise SupervisorError(f"a state is [omega_z, alpha], got shape {x.shape}")
        limits = self.limits
        return state_fault(
            float(x[0]),
            float(x[1]),
            mach,
            q_pa,
            self._points.scheduled,
            limits.max_abs_omega_z_rad_s,
            limits.max_abs_alpha_rad,
            math.nan if age_s is None else age_s,
            limits.stale_limit_s,
        )

    def _count_step(self, step: int, stamp_s: float, age_s: float | None) -> bool:
        """Bookkeeping of one answered step (missed, late, pending switch); True if it switched."""
        if self._last_step is not None and step > self._last_step + 1:
            self.missed_steps += step - self._last_step - 1
        if self._last_step is None or step > self._last_step:
            self._last_step = step
        if age_s is not None and age_s > 0.5 * self.limits.stale_limit_s:
            self.late_steps += 1
        if self._pending_switch:
            self._pending_switch = False
            self.switch_count += 1
            self.last_switch_time_s = stamp_s
            return True
        return False

    @property
    def integrator(self) -> float:
        """xi for the next state [rad s] (0 without an integrator)."""
        return self._integrator

    def _configuration(self, configuration: int) -> int:
        """The configuration whose operating point is flown: the state's, or the mode's (0)."""
        return configuration if 1 <= configuration <= self._points.n_modes else self.mode

    def decide(
        self,
        x: NDArray[np.float64],
        step: int,
        stamp_s: float,
        age_s: float | None = None,
        *,
        mach: float = math.nan,
        dynamic_pressure_pa: float = math.nan,
        configuration: int = 0,
    ) -> Decision:
        """Answer one state.

        Args:
            x: state [omega_z rad/s, alpha rad].
            step: the state's lockstep counter (gaps are counted as missed steps).
            stamp_s: the state's time stamp [s] (recorded as the switch time).
            age_s: current time minus the stamp [s], or None if no clock is known.
            mach: the state's Mach number (read by a trim schedule only).
            dynamic_pressure_pa: the state's dynamic pressure [Pa] (read by a schedule only).
            configuration: the airframe's configuration (VehicleState.configuration, 1-based)
                whose operating point is flown; 0: unknown, the mode's.
        """
        x = np.asarray(x, dtype=float).reshape(-1)
        switched = self._count_step(step, stamp_s, age_s)
        fault = self._fault(x, age_s, mach, dynamic_pressure_pa)
        c = self._configuration(configuration)
        u, u_unsat, xi, xi_next, x0 = self._decide(
            x, c, mach, dynamic_pressure_pa, fault, self._last_good_u, self._integrator, self._flown
        )
        integrator_state = (xi,) if self.law.has_integrator else ()
        if fault:
            self.rejected_states += 1
            reason = self._reason(fault, x, age_s)
            return Decision(
                u, u_unsat, self.mode, False, True, reason, math.nan, switched, integrator_state
            )
        self._last_good_u = u
        self._integrator = xi_next
        self._flown = (self.mode, c)
        z = np.append(x - x0, xi) if self.law.has_integrator else x - x0
        return Decision(
            u,
            u_unsat,
            self.mode,
            u != u_unsat,
            False,
            "",
            self.law.lyapunov(z),
            switched,
            integrator_state,
        )

    def _decide(  # noqa: PLR0917 (the law's inputs)
        self,
        x: NDArray[np.float64],
        configuration: int,
        mach: float,
        q_pa: float,
        fault: int,
        last_good_u_rad: float,
        integrator: float,
        flown: tuple[int, int],
    ) -> tuple[float, float, float, float, NDArray[np.float64]]:
        """control_law.decide of one state in the current mode about ``configuration``'s point.

        With an integrator, the first accepted state after the (mode, configuration) pair last
        flown (``flown``; 0: none) changed hands the old law's saturated command at this state to
        the law's bumpless reset.

        Returns:
            (u, u unsaturated) [rad], xi used and xi next [rad s], and the point x0_c flown.
        """
        law = self.law
        limit = math.inf if self.u_limit_rad is None else self.u_limit_rad
        x0, u0 = self.operating_point(configuration, mach, q_pa)
        omega, alpha = float(x[0]), float(x[1])
        transfer = math.nan
        if (
            law.has_integrator
            and fault == ACCEPTED
            and flown[0] != 0
            and flown != (self.mode, configuration)
        ):
            x0_before, u0_before = self.operating_point(flown[1], mach, q_pa)
            transfer = saturate(
                command(
                    omega,
                    alpha,
                    float(x0_before[0]),
                    float(x0_before[1]),
                    u0_before,
                    law.gain(flown[0])[0],
                    integrator,
                ),
                limit,
            )
        u, u_unsat, xi, xi_next = decide(
            omega,
            alpha,
            float(x0[0]),
            float(x0[1]),
            u0,
            law.gain(self.mode)[0],
            limit,
            fault,
            last_good_u_rad,
            integrator,
            transfer,
            law.p_integral_row,
            law.integrator_period_s,
        )
        return float(u), float(u_unsat), float(xi), float(xi_next), x0

    def decide_batch(
        self,
        x: NDArray[np.float64],
        step: int,
        stamp_s: float,
        last_good_u_rad: NDArray[np.float64] | None = None,
        *,
        mach: NDArray[np.float64] | None = None,
        dynamic_pressure_pa: NDArray[np.float64] | None = None,
        configuration: NDArray[np.int64] | None = None,
        previous: BatchDecision | None = None,
    ) -> BatchDecision:
        """Answer the states of N runs that share this supervisor's separation history.

        :meth:`decide` for every row at once: the same mode, u = sat(u0_c + K_j z) by the law
        per row (equal to the per-state value to the last bit), the same range
        checks (a batch has no clock, so no staleness), and a rejected row holds its run's last
        good command (u0_j if it has none). Step bookkeeping counts the step once;
        ``rejected_states`` counts rows.

        Args:
            x: states (N, n) [omega_z rad/s, alpha rad].
            step: the states' common lockstep counter.
            stamp_s: their common time stamp [s].
            last_good_u_rad: the previous answer's ``last_good_u_rad`` (N,) [rad]; None before the
                first step.
            mach: the states' Mach numbers (N,) (a trim schedule needs them; fixed points not).
            dynamic_pressure_pa: the states' dynamic pressures (N,) [Pa] (likewise).
            configuration: the airframes' configurations (N,) (None: the mode's, as decide).
            previous: the previous answer (its integrators and pairs flown); None: the first.

        Returns:
            The per-run commands and flags.
        """
        states = np.asarray(x, dtype=float)
        switched = self._count_step(step, stamp_s, None)
        n_runs = len(states)
        if self._points.scheduled and (mach is None or dynamic_pressure_pa is None):
            raise SupervisorError("a trim schedule needs the states' mach and dynamic pressure")
        machs = np.full(n_runs, math.nan) if mach is None else np.asarray(mach, dtype=float)
        pressures = (
            np.full(n_runs, math.nan)
            if dynamic_pressure_pa is None
            else np.asarray(dynamic_pressure_pa, dtype=float)
        )
        last = (
            np.full(n_runs, math.nan)
            if last_good_u_rad is None
            else np.array(last_good_u_rad, dtype=float)
        )
        configurations = (
            np.zeros(n_runs, dtype=np.int64)
            if configuration is None
            else np.asarray(configuration, dtype=np.int64)
        )
        integrator = np.zeros(n_runs) if previous is None else previous.integrator.copy()
        flown = np.zeros((n_runs, 2), dtype=np.int64) if previous is None else previous.flown.copy()
        u = np.empty(n_runs)
        u_unsat = np.empty(n_runs)
        hold = np.zeros(n_runs, dtype=bool)
        for run in range(n_runs):
            m, q = float(machs[run]), float(pressures[run])
            fault = self._fault(states[run], None, m, q)
            c = self._configuration(int(configurations[run]))
            pair = (int(flown[run, 0]), int(flown[run, 1]))
            u[run], u_unsat[run], _, xi_next, _ = self._decide(
                states[run], c, m, q, fault, float(last[run]), float(integrator[run]), pair
            )
            hold[run] = fault != 0
            if not fault:
                last[run] = u[run]
                integrator[run] = xi_next
                flown[run] = (self.mode, c)
        self.rejected_states += int(np.count_nonzero(hold))
        return BatchDecision(
            delta_e_rad=u,
            delta_e_unsaturated_rad=u_unsat,
            mode=self.mode,
            saturated=~hold & (u != u_unsat),
            hold=hold,
            switched=switched,
            last_good_u_rad=last,
            integrator=integrator,
            flown=flown,
        )
