"""ROS-free switching supervisor: mode selection from separation phases, watchdog, trim offset.

The controller node (and so the replay), the ROS-free closed-loop and batch simulations
(``fairsep_sim.core.simulation.simulate_closed_loop``, ``fairsep_sim.core.linear_batch``), the
disturbance calibration and the tests all use this one object, so the law that is flown is the
law that is analysed. Per state it decides

    u = sat(u0_j + K_j (x - x0_j)),   j = 1 before the trigger phase, 2 from it on,

where (x0_j, u0_j) is mode j's operating point the linear design is flown about
(:class:`fairsep_common.trim_schedule.OperatingPoints`: fixed, zero for the linear scenarios and
the paper's trim point per configuration; or scheduled, interpolated bilinearly at the state's
Mach number and dynamic pressure from the nonlinear model's trim tables; gains and trim switch
together, since the fairing's removal moves the trim) and sat clips to +/- u_limit. A state that is
non-finite, out of range or stale is not fed to the law: the supervisor returns a *hold* (the last
good command, or u0 if there was none) and says why.

:meth:`SwitchingSupervisor.decide_batch` is the same decision for N runs that share one separation
history (the batch simulator): the same mode, operating points, saturation and watchdog range
checks, vectorised over the runs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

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


class ControlOutputLike(Protocol):
    """What a feedback law returns for one state."""

    @property
    def u(self) -> NDArray[np.float64]: ...

    @property
    def u_unsaturated(self) -> NDArray[np.float64]: ...

    @property
    def saturated(self) -> bool: ...


class FeedbackLaw(Protocol):
    """u = sat(K_j x) and V = x^T P x (fairsep_common.feedback)."""

    def command(self, x: NDArray[np.float64], mode_index: int) -> ControlOutputLike: ...

    def unsaturated_commands(
        self, x: NDArray[np.float64], mode_index: int
    ) -> NDArray[np.float64]: ...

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
    _last_good_u: float | None = None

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

    def _check(self, x: NDArray[np.float64], age_s: float | None, mach: float, q_pa: float) -> str:
        if not all(map(math.isfinite, x.tolist())):  # np.all(np.isfinite(x)), without numpy
            return "non-finite state"
        if self._points.scheduled and not (math.isfinite(mach) and math.isfinite(q_pa)):
            return "non-finite flight condition (mach, dynamic_pressure) for the trim schedule"
        if abs(x[0]) > self.limits.max_abs_omega_z_rad_s:
            return (
                f"|omega_z| = {abs(x[0]):.3g} rad/s exceeds"
                f" {self.limits.max_abs_omega_z_rad_s:.3g} rad/s"
            )
        if abs(x[1]) > self.limits.max_abs_alpha_rad:
            return f"|alpha| = {abs(x[1]):.3g} rad exceeds {self.limits.max_abs_alpha_rad:.3g} rad"
        if age_s is not None and age_s > self.limits.stale_limit_s:
            return f"stale state: {age_s:.3g} s old (limit {self.limits.stale_limit_s:.3g} s)"
        return ""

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

    def decide(
        self,
        x: NDArray[np.float64],
        step: int,
        stamp_s: float,
        age_s: float | None = None,
        *,
        mach: float = math.nan,
        dynamic_pressure_pa: float = math.nan,
    ) -> Decision:
        """Answer one state.

        Args:
            x: state [omega_z rad/s, alpha rad].
            step: the state's lockstep counter (gaps are counted as missed steps).
            stamp_s: the state's time stamp [s] (recorded as the switch time).
            age_s: current time minus the stamp [s], or None if no clock is known.
            mach: the state's Mach number (read by a trim schedule only).
            dynamic_pressure_pa: the state's dynamic pressure [Pa] (read by a schedule only).
        """
        x = np.asarray(x, dtype=float).reshape(-1)
        switched = self._count_step(step, stamp_s, age_s)
        reason = self._check(x, age_s, mach, dynamic_pressure_pa)
        x0, u0 = self.operating_point(self.mode, mach, dynamic_pressure_pa)
        if reason:
            self.rejected_states += 1
            held = u0 if self._last_good_u is None else self._last_good_u
            return Decision(held, held, self.mode, False, True, reason, math.nan, switched)
        dx = x - x0
        u_unsat = float(self.law.command(dx, self.mode).u_unsaturated[0]) + u0
        u = u_unsat
        if self.u_limit_rad is not None:
            u = min(max(u_unsat, -self.u_limit_rad), self.u_limit_rad)
        self._last_good_u = u
        return Decision(
            u,
            u_unsat,
            self.mode,
            u != u_unsat,
            False,
            "",
            self.law.lyapunov(dx),
            switched,
        )

    def decide_batch(
        self,
        x: NDArray[np.float64],
        step: int,
        stamp_s: float,
        last_good_u_rad: NDArray[np.float64] | None = None,
        *,
        mach: NDArray[np.float64] | None = None,
        dynamic_pressure_pa: NDArray[np.float64] | None = None,
    ) -> BatchDecision:
        """Answer the states of N runs that share this supervisor's separation history.

        :meth:`decide` for every row at once: the same mode, u = sat(u0_j + K_j (x - x0_j)) by
        the law's vectorised form (equal to the per-state value to the last bit), the same range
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

        Returns:
            The per-run commands and flags.
        """
        states = np.asarray(x, dtype=float)
        switched = self._count_step(step, stamp_s, None)
        x0: NDArray[np.float64] | float
        u0: NDArray[np.float64] | float
        if self._points.scheduled:
            if mach is None or dynamic_pressure_pa is None:
                raise SupervisorError("a trim schedule needs the states' mach and dynamic pressure")
            rows = [
                self.operating_point(self.mode, float(m), float(q))
                for m, q in zip(mach, dynamic_pressure_pa, strict=True)
            ]
            x0 = np.array([row[0] for row in rows], dtype=float)
            u0 = np.array([row[1] for row in rows], dtype=float)
        else:
            x0, u0 = self.operating_point(self.mode)
        limits = self.limits
        with np.errstate(invalid="ignore", over="ignore"):
            good = (
                np.all(np.isfinite(states), axis=1)
                & (np.abs(states[:, 0]) <= limits.max_abs_omega_z_rad_s)
                & (np.abs(states[:, 1]) <= limits.max_abs_alpha_rad)
            )
            u_unsat = self.law.unsaturated_commands(states - x0, self.mode)[:, 0] + u0
            if self._points.scheduled:
                assert mach is not None and dynamic_pressure_pa is not None
                good &= np.isfinite(mach) & np.isfinite(dynamic_pressure_pa)
        u = u_unsat
        if self.u_limit_rad is not None:
            u = np.clip(u_unsat, -self.u_limit_rad, self.u_limit_rad)
        last = (
            np.full(len(states), math.nan)
            if last_good_u_rad is None
            else np.asarray(last_good_u_rad, dtype=float)
        )
        held = np.where(np.isnan(last), u0, last)
        self.rejected_states += int(np.count_nonzero(~good))
        return BatchDecision(
            delta_e_rad=np.where(good, u, held),
            delta_e_unsaturated_rad=np.where(good, u_unsat, held),
            mode=self.mode,
            saturated=good & (u != u_unsat),
            hold=~good,
            switched=switched,
            last_good_u_rad=np.where(good, u, last),
        )
