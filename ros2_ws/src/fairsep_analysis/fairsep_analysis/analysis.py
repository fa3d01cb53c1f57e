"""Metrics of a recorded flight and the Lyapunov certificate checked along it (ROS-free).

Input: a :class:`~fairsep_common.bag.reader.FlightLog`. Output: an :class:`Analysis`, whose
``metrics`` mapping is JSON-ready (SI units, unit suffixes in the keys) and whose ``series``
hold the step-aligned arrays the figures draw.

Phases (from the recorded SeparationEvents): ``pre`` = t < t0 (BOLT_FIRED), ``separation`` =
t0 <= t <= t4 (LATERAL_PUSH_DONE), ``post`` = t > t4. The gain switch is located from the events
(the first state at or after the event of the phase the controller's status first reports the
without-fairing mode in), not from the first recorded command in the new mode. Per phase:
holds, states without a recorded command, controller restarts (a drop of
``ControllerStatus.states_answered``) and refused messages; the lockstep counters are
reconstructed over restarts (each controller instance counts from zero), and the recorder's
``unseen`` counts (commands it never received) are reported with them.

Certificate. With the recorded GainSet (K_j, P, decay rate 2d, operating points x0_j), V(x) =
(x - x0_j)^T P (x - x0_j) with j the mode of the command that answered the state. The design
guarantees V(t) <= V(t_s) exp(-2d (t - t_s)) while the loop is the certified linear one, so the
bound is checked on *disturbance-free stretches*: maximal runs of steps where the recorded
separation loads (coefficient increments, moment, bolt torque) are zero, the command is neither
saturated nor a hold, and the mode and plant configuration do not change; t_s is the first step
of each stretch. The uncertainty F(t) of Delta A = D F E counts as a disturbance when it is
outside ||F||_2 <= 1 or the gain set does not certify robust decay (passed ``robust_lyapunov*``
checks); with such checks any ||F||_2 <= 1 is covered by the certificate
(``uncertainty_as_disturbance`` makes every F != 0 a disturbance instead). A step violates the
bound when V > bound (1 + rel_tol) + v_floor.

Mismatch windows (docs/mismatch.md). A mismatch window is a maximal run of steps where the
command's mode j differs from the recorded plant configuration i (VehicleState.configuration);
it ends at the first matched state. The GainSet's mismatch certificate gives beta_ij, the
certified growth rate of V while plant i flies gains K_j, and the window's bound is
exp(beta_ij tau) for its length tau. Per window: V before (first mismatched state) and after
(first matched state) about x0_j, ``v_growth`` = V_after / V_before, ``bound``; ``within_bound``
checks V(t) <= V(t_s) exp(beta_ij (t - t_s)) on the window's disturbance-free steps (t_s the first
of each run of them; the whole window when it is disturbance-free; None when no two consecutive
steps are disturbance-free, i.e. nothing could be compared); ``disturbed`` says whether
separation loads act during it (then v_growth includes their effect and is not compared);
``longer_than_tau_max`` flags a window longer than the pair's tau_max = ln(factor) / beta_ij.
Mismatched steps are not decay-checked (the certificate claims growth at most beta_ij there).

ISS (docs/mismatch.md, "Input-to-state bound"; :mod:`fairsep_analysis.iss`). Beside both
disturbance-free bounds, their input-to-state form with the recorded inputs g = g_w + g_x0 (the
loads' state rates from AeroDisturbance.state_rate_*, the flown operating point's drift
-dx0/dt): ``certificate.iss`` on matched stretches where loads are allowed (r = -2d),
``certificate.iss.on_decay_stretches`` on the decay check's own stretches (drift only), and per
mismatch window (r = beta_ij) ``iss_bound`` / ``within_iss_bound``. A disturbed window's
``within_bound`` is its ISS verdict (``within_bound_basis`` "iss").
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from fairsep_analysis.iss import EPS_GRID_1_S, interval_inputs, iss_bound
from fairsep_common.bag.reader import FlightLog
from fairsep_common.errors import FairsepError
from fairsep_common.phases import PHASE_NAMES, SeparationPhase
from fairsep_common.settling import SETTLING_BAND, settling_time
from fairsep_common.trim_schedule import OperatingPoints

__all__ = [
    "PHASE_NAMES",
    "Analysis",
    "AnalysisError",
    "AnalysisOptions",
    "analyze_flight",
]

#: The command topic's name as the recorder stores it (fairsep_common.ros.topics, ROS-free here).
ELEVATOR_COMMAND_TOPIC_NAME = "/fairsep/elevator_cmd"
BOLT_FIRED = SeparationPhase.BOLT_FIRED
LATERAL_PUSH_DONE = SeparationPhase.LATERAL_PUSH_DONE

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]


class AnalysisError(FairsepError):
    """A flight that cannot be analysed (e.g. nothing to analyse in it)."""


@dataclass(frozen=True)
class AnalysisOptions:
    """Tolerances of the analysis.

    Attributes:
        settling_band: settling band as a fraction of the peak deviation (0.02 = 2 %).
        decay_rel_tol: relative slack of the decay bound (floating point) [-].
        decay_v_floor: absolute slack of the decay bound; V below it is numerically
            meaningless [-].
        uncertainty_as_disturbance: treat every F(t) != 0 as a disturbance.
        max_listed_violations: violation intervals listed in full (the count is always exact).
    """

    settling_band: float = SETTLING_BAND
    decay_rel_tol: float = 1e-9
    decay_v_floor: float = 1e-20
    uncertainty_as_disturbance: bool = False
    max_listed_violations: int = 1000


@dataclass
class Analysis:
    """The result: JSON-ready metrics plus step-aligned series for the figures."""

    metrics: dict[str, Any]
    series: dict[str, Any] = field(default_factory=dict)


def _nan_to_none(value: float) -> float | None:
    return None if not math.isfinite(value) else float(value)


def _peak(values: FloatArray, mask: BoolArray) -> float | None:
    selected = values[mask & np.isfinite(values)]
    return float(np.max(np.abs(selected))) if selected.size else None


def _align(
    state_step: NDArray[np.int64], steps: NDArray[np.int64]
) -> tuple[NDArray[np.int64], BoolArray]:
    """For each state step: index into ``steps`` of the same step, and whether it exists."""
    if not steps.size:
        return np.zeros(state_step.size, dtype=np.int64), np.zeros(state_step.size, dtype=bool)
    order = np.argsort(steps, kind="stable")
    sorted_steps = steps[order]
    position = np.clip(np.searchsorted(sorted_steps, state_step), 0, steps.size - 1)
    found = sorted_steps[position] == state_step
    return order[position], found


def _align_held(
    state_step: NDArray[np.int64], steps: NDArray[np.int64]
) -> tuple[NDArray[np.int64], BoolArray]:
    """For each state step: index of the newest message at or before it, and whether one exists.

    For streams published on change (the AeroDisturbance: when a value changes, plus a low-rate
    keep-alive): the message in force at a step is the last one published up to that step.
    """
    if not steps.size:
        return np.zeros(state_step.size, dtype=np.int64), np.zeros(state_step.size, dtype=bool)
    order = np.argsort(steps, kind="stable")
    sorted_steps = steps[order]
    position = np.searchsorted(sorted_steps, state_step, side="right") - 1
    found = position >= 0
    return order[np.clip(position, 0, None)], found


def _pick(values: NDArray[Any], index: NDArray[np.int64], found: BoolArray, fill: Any) -> Any:
    """values[index] where found, else fill (also when values is empty)."""
    if not values.size or not found.any():
        return np.full(index.size, fill)
    return np.where(found, values[index], fill)


def _ratio(v: FloatArray, bound: FloatArray, floor: float) -> FloatArray:
    """V / bound where the bound is above the V floor (nan elsewhere: the ratio is meaningless)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(bound > floor, v / bound, np.nan)


def _max_or_none(values: FloatArray) -> float | None:
    finite = values[np.isfinite(values)]
    return float(np.max(finite)) if finite.size else None


def _settling_time(
    t: FloatArray, deviation: FloatArray, t_from: float, band: float
) -> tuple[float | None, float | None]:
    """(settling time after t_from, peak |deviation|) by fairsep_common.settling (None: undefined).

    None when nothing is recorded after t_from or the last sample is still outside the band.
    """
    settled, peak = settling_time(t, deviation, t_from, band)
    return (
        None if math.isnan(settled) else float(settled),
        None if math.isnan(peak) else float(peak),
    )


def _gain_set_arrays(gain_set: Any) -> dict[str, Any]:
    n = int(gain_set.n_states)
    m = int(gain_set.n_inputs)
    trim_mach = [float(v) for v in getattr(gain_set, "trim_mach", [])]
    points = None
    if trim_mach:  # a trim schedule was flown: V about the scheduled point (the one flown)
        points = OperatingPoints.from_message_fields(
            list(gain_set.x_trim),
            list(gain_set.u_trim),
            trim_mach,
            [float(v) for v in getattr(gain_set, "trim_dynamic_pressure", [])],
            n_modes=len(gain_set.mode_names),
            n_states=n,
            where="recorded GainSet",
        )
        x_trim, u_trim = points.fixed_rows()  # first node: replaced per state below
        u_trim = u_trim.reshape(-1, m)
    else:
        x_trim = np.asarray(gain_set.x_trim, dtype=float).reshape(-1, n) if n else np.zeros((1, 0))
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
        "x_trim": x_trim if x_trim.size else np.zeros((1, n)),
        "u_trim": u_trim if u_trim.size else np.zeros((1, m)),
        "points": points,
        "decay_rate": float(gain_set.decay_rate),
        "u_limit": float(gain_set.u_limit),
        "robust_decay": robust_ok,
    }


def _restart_segments(states_answered: NDArray[np.int64]) -> NDArray[np.int64]:
    """Per ControllerStatus, which controller instance sent it (0, 1, ...).

    A controller's ``states_answered`` only grows; a drop means a new (restarted) controller,
    whose counters start again from zero. Bags from before issue 14 have zeros: one instance.
    """
    if not states_answered.size:
        return np.zeros(0, dtype=np.int64)
    drops = np.diff(states_answered.astype(np.int64), prepend=0) < 0
    return np.cumsum(drops).astype(np.int64)


def _counter_increments(
    status_t: FloatArray,
    counter: NDArray[np.int64],
    mask_of: dict[str, tuple[float, float]],
    segments: NDArray[np.int64] | None = None,
) -> dict[str, int]:
    """Increments of a cumulative ControllerStatus counter inside each phase window.

    Reconstructed across restarts: each controller instance (``segments``) counts from zero.
    """
    if not counter.size:
        return dict.fromkeys(mask_of, 0)
    if segments is None or segments.size != counter.size:
        segments = np.zeros(counter.size, dtype=np.int64)
    increments = np.zeros(counter.size, dtype=np.int64)
    for segment in np.unique(segments):
        inside_segment = segments == segment
        running = np.maximum.accumulate(counter[inside_segment].astype(np.int64))
        increments[inside_segment] = np.diff(running, prepend=0)
    result = {}
    for name, (start, end) in mask_of.items():
        inside = (status_t >= start) & (status_t <= end)
        result[name] = int(np.sum(increments[inside]))
    return result


@dataclass(frozen=True)
class _States:
    """The recorded states, each step once (the first record of a step), sorted by step."""

    t: FloatArray
    step: NDArray[np.int64]
    omega: FloatArray
    alpha: FloatArray
    delta_e: FloatArray
    configuration: NDArray[np.int64]
    n_steps: int
    dt: float
    duplicate_states: int
    mach: FloatArray = field(default_factory=lambda: np.zeros(0))
    dynamic_pressure_pa: FloatArray = field(default_factory=lambda: np.zeros(0))


@dataclass(frozen=True)
class _Commands:
    """The ElevatorCommand answering each state (fill values where none was recorded)."""

    has_command: BoolArray
    mode: NDArray[np.int64]
    command: FloatArray
    unsaturated: FloatArray
    hold: BoolArray
    stamp_mismatch: int


@dataclass(frozen=True)
class _Disturbances:
    """The separation loads and the uncertainty norm ||F||_2 at each state (nan if unrecorded)."""

    delta_c_l: FloatArray
    delta_c_d: FloatArray
    delta_c_y: FloatArray
    delta_c_mz: FloatArray
    moment_z: FloatArray
    bolt: FloatArray
    f_norm: FloatArray
    #: The loads' direct state rates g_w = (d omega_z', d alpha') per state (nan: unknown).
    rate_omega: FloatArray = field(default_factory=lambda: np.zeros(0))
    rate_alpha: FloatArray = field(default_factory=lambda: np.zeros(0))
    rates_recorded: bool = False

    def loads_zero(self) -> BoolArray:
        """Where every separation load (coefficient increments, moment, bolt torque) is zero."""
        zero: BoolArray = (
            (self.delta_c_l == 0)
            & (self.delta_c_d == 0)
            & (self.delta_c_y == 0)
            & (self.delta_c_mz == 0)
            & (self.moment_z == 0)
            & (self.bolt == 0)
        )
        return zero


@dataclass(frozen=True)
class _Switch:
    """Separation times (t0, t4), phase windows and masks, the gain switch and the references."""

    t0: float
    t4: float
    windows: dict[str, tuple[float, float]]
    masks: dict[str, BoolArray]
    switch_time: float
    switch_step: int | None
    config_time: float
    final_mode: int
    alpha_ref: float
    first_alpha_ref: float


@dataclass(frozen=True)
class _Lyapunov:
    """V(x) along the flight, its decay bound on disturbance-free stretches, the violations."""

    certificate: dict[str, Any]
    v: FloatArray
    bound: FloatArray
    violation: BoolArray
    mismatch_windows: list[dict[str, Any]] = field(default_factory=list)
    #: The ISS bound (module docstring) where it was evaluated (nan elsewhere), its violations.
    iss_bound: FloatArray = field(default_factory=lambda: np.zeros(0))
    iss_violation: BoolArray = field(default_factory=lambda: np.zeros(0, dtype=bool))
    #: The ISS bound on the decay check's own stretches (drift input only; nan elsewhere).
    iss_drift_bound: FloatArray = field(default_factory=lambda: np.zeros(0))

    @classmethod
    def not_evaluated(cls, n_steps: int) -> _Lyapunov:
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


def _align_states(log: FlightLog) -> _States:
    """Step 1: one state per step (first record), sorted; the median control period."""
    steps_unique, first_index = np.unique(log.state_step, return_index=True)
    state_index = first_index  # sorted by step
    t = log.state_t_s[state_index]
    step = log.state_step[state_index]
    n_steps = int(step.size)
    return _States(
        t=t,
        step=step,
        omega=log.omega_z_rad_s[state_index],
        alpha=log.alpha_rad[state_index],
        delta_e=log.delta_e_rad[state_index],
        configuration=log.configuration[state_index],
        n_steps=n_steps,
        dt=float(np.median(np.diff(t))) if n_steps > 1 else math.nan,
        duplicate_states=int(log.state_step.size - steps_unique.size),
        mach=log.state_mach[state_index] if log.state_mach.size else np.full(n_steps, np.nan),
        dynamic_pressure_pa=(
            log.state_dynamic_pressure_pa[state_index]
            if log.state_dynamic_pressure_pa.size
            else np.full(n_steps, np.nan)
        ),
    )


def _align_commands(log: FlightLog, states: _States) -> _Commands:
    """Step 2: the command of each state's step; stamps that differ from the state's."""
    command_at, has_command = _align(states.step, log.command_step)
    command_t = _pick(log.command_t_s, command_at, has_command, np.nan)
    return _Commands(
        has_command=has_command,
        mode=_pick(log.command_mode, command_at, has_command, 0).astype(np.int64),
        command=_pick(log.command_delta_e_rad, command_at, has_command, np.nan),
        unsaturated=_pick(log.command_unsaturated_rad, command_at, has_command, np.nan),
        hold=_pick(log.command_hold, command_at, has_command, False).astype(bool),
        stamp_mismatch=int(np.count_nonzero(has_command & (np.abs(command_t - states.t) > 1e-9))),
    )


def _uncertainty_norms(log: FlightLog) -> FloatArray:
    """||F||_2 of each recorded Disturbance (max |F_ik| when the recorded shape is unusable)."""
    factor = log.uncertainty_factor
    if factor.size and log.uncertainty_rows.size:
        rows = int(np.max(log.uncertainty_rows))
        cols = int(np.max(log.uncertainty_cols))
        if rows * cols == factor.shape[1] and rows * cols:
            norms: FloatArray = np.linalg.norm(factor.reshape(-1, rows, cols), ord=2, axis=(1, 2))
            return norms
        return np.max(np.abs(factor), axis=1) if factor.shape[1] else np.zeros(0)
    return np.zeros(log.disturbance_step.size)


def _align_disturbances(log: FlightLog, states: _States) -> _Disturbances:
    """Step 3: the Disturbance in force at each state's step (nan before the first recorded).

    The simulator publishes the disturbance when it changes (and as a keep-alive), so the one in
    force at a step is the newest recorded at or before it.
    """
    disturbance_at, has_disturbance = _align_held(states.step, log.disturbance_step)

    def dist(values: FloatArray) -> FloatArray:
        picked: FloatArray = _pick(values, disturbance_at, has_disturbance, np.nan)
        return picked

    delta_c_l = dist(log.delta_c_l)
    delta_c_d = dist(log.delta_c_d)
    delta_c_y = dist(log.delta_c_y)
    delta_c_mz = dist(log.delta_c_mz)
    moment_z = dist(log.moment_z_nm)
    bolt = dist(log.bolt_torque_nm)
    f_norm_all = _uncertainty_norms(log)
    f_norm = (
        _pick(f_norm_all, disturbance_at, has_disturbance, np.nan)
        if f_norm_all.size
        else np.where(has_disturbance, 0.0, np.nan)
    )
    recorded = log.disturbance_state_rates_recorded
    if recorded:
        rate_omega = dist(log.disturbance_state_rate_omega_z)
        rate_alpha = dist(log.disturbance_state_rate_alpha)
    else:  # an older bag: the loads' rates are unknown (zero where no load acts)
        zero = (delta_c_l == 0) & (delta_c_mz == 0) & (bolt == 0)
        rate_omega = np.where(zero, 0.0, np.nan)
        rate_alpha = rate_omega.copy()
    return _Disturbances(
        delta_c_l,
        delta_c_d,
        delta_c_y,
        delta_c_mz,
        moment_z,
        bolt,
        f_norm,
        rate_omega=rate_omega,
        rate_alpha=rate_alpha,
        rates_recorded=recorded,
    )


def _saturated(commands: _Commands, u_limit: float) -> BoolArray:
    """Step 4: commands beyond the elevator limit, or clipped (and not a hold)."""
    has_command = commands.has_command
    saturated: BoolArray = has_command & (np.abs(commands.unsaturated) > u_limit)
    saturated |= has_command & (commands.command != commands.unsaturated) & ~commands.hold
    return saturated


def _separation_and_switch(
    log: FlightLog, states: _States, commands: _Commands, gains: dict[str, Any] | None
) -> _Switch:
    """Step 5: t0, t4, the phase windows and masks, the gain switch and the alpha references."""
    t = states.t
    mode, has_command = commands.mode, commands.has_command
    t0 = log.event_time_s(BOLT_FIRED)
    t4 = log.event_time_s(LATERAL_PUSH_DONE)
    inf = math.inf
    windows = {
        "pre": (-inf, t0 if math.isfinite(t0) else inf),
        "separation": (t0 if math.isfinite(t0) else inf, t4 if math.isfinite(t4) else inf),
        "post": (t4 if math.isfinite(t4) else inf, inf),
    }
    masks = {
        "pre": t < windows["pre"][1],
        "separation": (t >= windows["separation"][0]) & (t <= windows["separation"][1]),
        "post": t > windows["post"][0],
    }
    first_mode = int(mode[has_command][0]) if has_command.any() else 0
    switched = has_command & (mode != first_mode)
    configuration = states.configuration
    config_changed = configuration != configuration[0]
    final_mode = int(mode[has_command][-1]) if has_command.any() else 1
    # The switch located from the events (FlightLog.switch_time_s): the first state at or after
    # the SeparationEvent the controller switched on; the first command in a new mode otherwise.
    switch_time = float(t[np.argmax(switched)]) if switched.any() else math.nan
    switch_step = int(states.step[np.argmax(switched)]) if switched.any() else None
    from_events = log.switch_time_s
    at_or_after = t >= from_events - 1e-9 if math.isfinite(from_events) else np.zeros(0, bool)
    if at_or_after.any():
        switch_time = float(t[np.argmax(at_or_after)])
        switch_step = int(states.step[np.argmax(at_or_after)])
    return _Switch(
        t0=t0,
        t4=t4,
        windows=windows,
        masks=masks,
        switch_time=switch_time,
        switch_step=switch_step,
        config_time=float(t[np.argmax(config_changed)]) if config_changed.any() else math.nan,
        final_mode=final_mode,
        alpha_ref=(
            float(gains["x_trim"][min(final_mode, len(gains["x_trim"])) - 1][1]) if gains else 0.0
        ),
        first_alpha_ref=float(gains["x_trim"][0][1]) if gains else 0.0,
    )


def _phase_counters(log: FlightLog, switch: _Switch) -> dict[str, dict[str, int]]:
    """Step 6: late/missed/rejected counter increments inside each phase window."""
    inf = math.inf
    windows = switch.windows
    status_windows = {
        "pre": (-inf, windows["pre"][1] - 1e-12),
        "separation": windows["separation"],
        "post": (windows["post"][0] + 1e-12, inf),
    }
    segments = _restart_segments(log.status_states_answered)
    restarts = np.diff(segments, prepend=0) if segments.size else segments
    return {
        "late": _counter_increments(
            log.status_t_s, log.status_late_steps, status_windows, segments
        ),
        "missed": _counter_increments(
            log.status_t_s, log.status_missed_steps, status_windows, segments
        ),
        "rejected": _counter_increments(
            log.status_t_s, log.status_rejected_states, status_windows, segments
        ),
        "refused": _counter_increments(
            log.status_t_s, log.status_refused, status_windows, segments
        ),
        "restarts": _counter_increments(
            log.status_t_s, np.cumsum(restarts).astype(np.int64), status_windows
        ),
    }


def _missing_before(step: NDArray[np.int64]) -> NDArray[np.int64]:
    """States missing from the bag before each recorded state."""
    gap_after: NDArray[np.int64] = np.diff(step, prepend=step[0]) - 1
    gap_after[0] = int(step[0])
    return gap_after


def _phase_metrics(  # noqa: PLR0917 - the aligned streams of one flight
    states: _States,
    commands: _Commands,
    disturbances: _Disturbances,
    saturated: BoolArray,
    switch: _Switch,
    counters: dict[str, dict[str, int]],
    gap_after: NDArray[np.int64],
) -> dict[str, Any]:
    """Step 7: per phase, peaks, saturation, holds, gaps, lockstep counters, loads."""
    t, dt = states.t, states.dt
    command, hold, has_command = commands.command, commands.hold, commands.has_command
    alpha_deviation = states.alpha - np.where(
        commands.mode == switch.final_mode, switch.alpha_ref, switch.first_alpha_ref
    )
    phases: dict[str, Any] = {}
    for name, mask in switch.masks.items():
        count = int(np.count_nonzero(mask))
        phases[name] = {
            "start_s": _nan_to_none(float(t[mask][0])) if count else None,
            "end_s": _nan_to_none(float(t[mask][-1])) if count else None,
            "steps": count,
            "peak_abs_omega_z_rad_s": _peak(states.omega, mask),
            "peak_abs_alpha_rad": _peak(states.alpha, mask),
            "peak_abs_alpha_deviation_rad": _peak(alpha_deviation, mask),
            "peak_abs_delta_e_rad": _peak(states.delta_e, mask),
            "peak_abs_delta_e_command_rad": _peak(command, mask),
            "time_in_saturation_s": float(np.count_nonzero(saturated & mask) * dt)
            if count and math.isfinite(dt)
            else 0.0,
            "saturated_steps": int(np.count_nonzero(saturated & mask)),
            "hold_steps": int(np.count_nonzero(hold & mask)),
            "states_without_command": int(np.count_nonzero(~has_command & mask)),
            "controller_restarts": counters["restarts"][name],
            "refused_messages": counters["refused"][name],
            "states_missing_from_bag": int(np.sum(gap_after[mask])),
            "late_steps": counters["late"][name],
            "missed_steps": counters["missed"][name],
            "rejected_states": counters["rejected"][name],
            "disturbance": {
                "peak_abs_delta_c_l": _peak(disturbances.delta_c_l, mask),
                "peak_abs_delta_c_d": _peak(disturbances.delta_c_d, mask),
                "peak_abs_delta_c_y": _peak(disturbances.delta_c_y, mask),
                "peak_abs_delta_c_mz": _peak(disturbances.delta_c_mz, mask),
                "peak_abs_moment_z_nm": _peak(disturbances.moment_z, mask),
                "peak_abs_bolt_torque_nm": _peak(disturbances.bolt, mask),
                "peak_uncertainty_norm": _peak(disturbances.f_norm, mask),
            },
        }
    return phases


def _settling(
    states: _States, switch: _Switch, phases: dict[str, Any], band: float
) -> tuple[float | None, float | None]:
    """Step 8: settling times (pre phase; after the switch) into ``phases``; the peaks after it."""
    t, omega, pre = states.t, states.omega, switch.masks["pre"]
    phases["pre"]["settling_time_s"] = (
        _settling_time(t[pre], omega[pre], float(t[0]), band)[0] if np.any(pre) else None
    )
    if math.isfinite(switch.switch_time):
        settle_omega, peak_omega = _settling_time(t, omega, switch.switch_time, band)
        settle_alpha, peak_alpha = _settling_time(
            t, states.alpha - switch.alpha_ref, switch.switch_time, band
        )
    else:
        settle_omega = settle_alpha = peak_omega = peak_alpha = None
    post = phases["post"]
    post["settling_time_s"] = settle_omega
    post["settling_time_omega_z_s"] = settle_omega
    post["settling_time_alpha_s"] = settle_alpha
    post["settling_reference_alpha_rad"] = switch.alpha_ref
    post["settling_band_fraction"] = band
    return peak_omega, peak_alpha


def _stretch_summaries(  # noqa: PLR0917 - the decay-bound arrays of one flight
    states: _States,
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
        ratio = _ratio(v[members], bound[members], v_floor)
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
                "max_ratio_v_to_bound": _max_or_none(ratio),
            }
        )
    return stretches


def _violation_intervals(
    t: FloatArray,
    start: BoolArray,
    v: FloatArray,
    bound: FloatArray,
    violation: BoolArray,
    *,
    v_floor: float,
) -> list[dict[str, Any]]:
    """Maximal runs of violating steps (split at stretch starts) with their worst excess."""
    starts = np.nonzero(start)[0]
    stretch_of = np.cumsum(start) - 1
    edges = np.diff(np.concatenate([[0], violation.astype(np.int8), [0]]))
    run_starts = np.nonzero(edges == 1)[0]
    run_ends = np.nonzero(edges == -1)[0] - 1
    # a violating run never spans two stretches: split runs at stretch starts
    split_starts: list[int] = []
    split_ends: list[int] = []
    for run_start, run_end in zip(run_starts, run_ends, strict=True):
        cuts = [int(s) for s in starts if run_start < s <= run_end]
        lows = [int(run_start), *cuts]
        for lo, hi in zip(lows, [*[c - 1 for c in cuts], int(run_end)], strict=True):
            split_starts.append(lo)
            split_ends.append(hi)
    violations: list[dict[str, Any]] = []
    for a, b in zip(split_starts, split_ends, strict=True):
        segment = slice(a, b + 1)
        excess = v[segment] - bound[segment]
        worst = a + int(np.argmax(excess))
        violations.append(
            {
                "stretch": int(stretch_of[a]),
                "start_s": float(t[a]),
                "end_s": float(t[b]),
                "steps": int(b - a + 1),
                "worst_time_s": float(t[worst]),
                "max_excess": float(excess[worst - a]),
                "max_ratio_v_to_bound": _max_or_none(_ratio(v[segment], bound[segment], v_floor)),
            }
        )
    return violations


def _controller_consistency(log: FlightLog, t: FloatArray, v: FloatArray) -> float | None:
    """Largest relative difference of V from the controller's recorded Lyapunov values."""
    recorded = log.status_lyapunov
    if not (recorded.size and log.status_t_s.size):
        return None
    status_at = np.searchsorted(log.status_t_s, t, side="right") - 1
    valid = (status_at >= 0) & np.isfinite(v)
    valid &= np.isfinite(recorded[np.maximum(status_at, 0)])
    valid &= np.abs(log.status_t_s[np.maximum(status_at, 0)] - t) < 1e-9
    if not np.any(valid):
        return None
    ours = v[valid]
    theirs = recorded[status_at[valid]]
    return float(np.max(np.abs(ours - theirs) / np.maximum(np.abs(theirs), 1e-300)))


def _decay_bound_check(  # noqa: PLR0917 - the aligned streams of one flight
    log: FlightLog,
    states: _States,
    commands: _Commands,
    disturbances: _Disturbances,
    saturated: BoolArray,
    gain_set: Any,
    gains: dict[str, Any],
    options: AnalysisOptions,
) -> _Lyapunov:
    """Step 9: V(x) and the bound V(t_s) exp(-2d (t - t_s)) on disturbance-free stretches."""
    t, step, n_steps = states.t, states.step, states.n_steps
    mode, has_command = commands.mode, commands.has_command
    configuration = states.configuration
    x_trim = gains["x_trim"]
    mode_index = np.clip(np.where(has_command, mode, 1), 1, None)
    x0 = x_trim[np.minimum(mode_index, len(x_trim)) - 1]
    points = gains.get("points")
    if points is not None:  # the scheduled operating point at each state's (Mach, q)
        x0 = np.array(
            [
                points.at(int(j), float(m), float(q))[0]
                for j, m, q in zip(mode_index, states.mach, states.dynamic_pressure_pa, strict=True)
            ]
        ).reshape(-1, x_trim.shape[1])
    dx = np.stack([states.omega, states.alpha], axis=1) - x0
    P = gains["P"]
    series_v = np.einsum("ki,ij,kj->k", dx, P, dx)
    loads_zero = disturbances.loads_zero()
    f_norm = disturbances.f_norm
    if options.uncertainty_as_disturbance or not gains["robust_decay"]:
        f_ok = f_norm == 0
    else:
        f_ok = f_norm <= 1.0 + 1e-12
    undisturbed = loads_zero & f_ok & has_command & ~saturated & ~commands.hold
    mismatched = _mismatched(commands, states)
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
    violations = _violation_intervals(t, start, series_v, bound, violation_mask, v_floor=v_floor)
    consistency = _controller_consistency(log, t, series_v)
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
        "max_rel_diff_vs_controller_lyapunov": consistency,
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
        & np.isfinite(series_v)
        & np.isfinite(disturbances.rate_omega)
        & np.isfinite(disturbances.rate_alpha)
    )
    load_rates = np.stack([disturbances.rate_omega, disturbances.rate_alpha], axis=1)
    iss = _Iss(x0=x0, v=series_v, load_rates=load_rates, ok=iss_ok, loads_zero=loads_zero, P=P)
    iss_free = iss_ok & ~mismatched
    iss_start = iss_free & (~np.concatenate([[False], iss_free[:-1]]) | change)
    iss_series, iss_violation, iss_certificate = _iss_check(
        states, mode, iss, iss_free, iss_start, -rate, options
    )
    iss_certificate["loads_input"] = (
        "AeroDisturbance.state_rate_omega_z / state_rate_alpha"
        if disturbances.rates_recorded
        else "not recorded (an older bag): steps under loads are not ISS-checked"
    )
    # The same ISS form on exactly the decay check's stretches (same t_s; loads are zero there,
    # so the input is the drift alone): what the moving operating point explains of V.
    drift_series, drift_violation, drift_certificate = _iss_check(
        states, mode, iss, free, start, -rate, options
    )
    drift_certificate["on_decay_violations"] = [
        _iss_on_interval(t, v, series_v, drift_series, drift_violation, v_floor) for v in violations
    ][: options.max_listed_violations]
    iss_certificate["on_decay_stretches"] = drift_certificate
    certificate["iss"] = iss_certificate
    windows = _mismatch_windows(
        states, commands, mismatched, undisturbed, gains, options, iss, iss_series, iss_violation
    )
    return _Lyapunov(
        certificate,
        series_v,
        bound,
        violation_mask,
        windows,
        iss_bound=iss_series,
        iss_violation=iss_violation,
        iss_drift_bound=drift_series,
    )


@dataclass(frozen=True)
class _Iss:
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


def _iss_check(  # noqa: PLR0917 - the aligned streams of one flight
    states: _States,
    mode: NDArray[np.int64],
    iss: _Iss,
    free: BoolArray,
    start: BoolArray,
    rate_1_s: float,
    options: AnalysisOptions,
) -> tuple[FloatArray, BoolArray, dict[str, Any]]:
    """The ISS form of the decay bound on matched stretches (module docstring, "ISS")."""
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
                "max_ratio_v_to_iss_bound": _max_or_none(_ratio(v[members], bound, v_floor)),
                "peak_load_input_p_norm": float(np.max(load_norm)) if load_norm.size else 0.0,
                "peak_drift_input_p_norm": float(np.max(drift_norm)) if drift_norm.size else 0.0,
            }
        )
    violation = free & (v > series * (1.0 + options.decay_rel_tol) + v_floor)
    violations = _violation_intervals(t, start, v, series, violation, v_floor=v_floor)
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


def _iss_on_interval(  # noqa: PLR0917 - one interval of the decay check and both bounds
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
    return {
        "start_s": interval["start_s"],
        "end_s": interval["end_s"],
        "steps": interval["steps"],
        "iss_checked_steps": int(np.count_nonzero(members)),
        "iss_violating_steps": int(np.count_nonzero(iss_violation & members)),
        "max_ratio_v_to_iss_bound": _max_or_none(_ratio(v[members], iss_series[members], v_floor)),
        "max_excess_over_iss_bound": float(np.max(excess)) if excess.size else None,
        "iss_bound_holds": not bool(np.any(iss_violation & members)),
    }


def _mismatched(commands: _Commands, states: _States) -> BoolArray:
    """Steps answered with the gains of a mode other than the plant's configuration."""
    mismatched: BoolArray = (
        commands.has_command
        & (commands.mode > 0)
        & (states.configuration > 0)
        & (commands.mode != states.configuration)
    )
    return mismatched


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


def _mismatch_windows(  # noqa: PLR0917 - the aligned streams of one flight
    states: _States,
    commands: _Commands,
    mismatched: BoolArray,
    undisturbed: BoolArray,
    gains: dict[str, Any],
    options: AnalysisOptions,
    iss: _Iss,
    iss_series: FloatArray,
    iss_violation: BoolArray,
) -> list[dict[str, Any]]:
    """Each mismatch window: extent, pair, V growth vs the certified bound (module docstring).

    Also the ISS bound of the window (r = beta_ij, the recorded inputs), written into
    ``iss_series`` / ``iss_violation`` for the window's mismatched steps.
    """
    t, n_steps = states.t, states.n_steps
    mode, configuration = commands.mode, states.configuration
    x = np.stack([states.omega, states.alpha], axis=1)
    x_trim, P = gains["x_trim"], gains["P"]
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
        dx = x[first : end + 1] - x_trim[min(j, len(x_trim)) - 1]
        v = np.einsum("ki,ij,kj->k", dx, P, dx)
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
                tau_max_s=_nan_to_none(tau_max) if math.isfinite(tau_max) else None,
                longer_than_tau_max=duration > tau_max,
                within_bound_basis="disturbance_free" if checked else None,
            )
            if end > first and bool(np.all(iss.ok[first : end + 1])):
                _window_iss(entry, t, first, end, rate, iss, iss_series, iss_violation, options)
        windows.append(entry)
    return windows


def _window_iss(  # noqa: PLR0917 - one window and the flight's ISS arrays
    entry: dict[str, Any],
    t: FloatArray,
    first: int,
    end: int,
    rate: float,
    iss: _Iss,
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
        iss_max_ratio_v_to_bound=_max_or_none(_ratio(v, bound, v_floor)),
    )
    if entry["disturbed"]:
        entry.update(within_bound=within, within_bound_basis="iss")


def _flight_summary(  # noqa: PLR0917 - the results of every step
    log: FlightLog,
    states: _States,
    commands: _Commands,
    switch: _Switch,
    peaks_after_switch: tuple[float | None, float | None],
    gap_after: NDArray[np.int64],
    phases: dict[str, Any],
    certificate: dict[str, Any],
    mismatch_windows: list[dict[str, Any]],
) -> dict[str, Any]:
    """Step 10: the JSON-ready metrics: run, separation and switch timing, lockstep, phases."""
    t, step, dt = states.t, states.step, states.dt
    t0, switch_time, config_time = switch.t0, switch.switch_time, switch.config_time
    has_command = commands.has_command
    t_end = float(t[-1])
    counted = log.last_status is not None or bool(log.status_t_s.size)  # statuses recorded
    events = {PHASE_NAMES.get(phase, str(phase)): time_s for phase, time_s in log.separation_events}
    peak_omega, peak_alpha = peaks_after_switch
    return {
        "bag": str(log.bag_dir),
        "partial": log.partial,
        "partial_reason": log.partial_reason,
        "states": states.n_steps,
        "duplicate_states": states.duplicate_states,
        "first_step": int(step[0]),
        "last_step": int(step[-1]),
        "start_s": float(t[0]),
        "end_s": t_end,
        "duration_s": float(t_end - t[0]),
        "control_period_s": _nan_to_none(dt),
        "message_counts": dict(log.message_counts),
        "separation": {
            "event_times_s": events,
            "bolt_fired_time_s": _nan_to_none(t0),
            "lateral_push_done_time_s": _nan_to_none(switch.t4),
            "switch_time_s": _nan_to_none(switch_time),
            "switch_step": switch.switch_step,
            "switch_delay_after_bolt_fired_s": _nan_to_none(switch_time - t0),
            "switch_delay_after_bolt_fired_steps": round((switch_time - t0) / dt)
            if math.isfinite((switch_time - t0) / dt)
            else None,
            "configuration_change_time_s": _nan_to_none(config_time),
            "switch_minus_configuration_change_s": _nan_to_none(switch_time - config_time),
            "peak_abs_omega_z_after_switch_rad_s": peak_omega,
            "peak_abs_alpha_deviation_after_switch_rad": peak_alpha,
        },
        "lockstep": {
            # Reconstructed over controller restarts (the last status alone restarts from 0).
            "late_steps": _total(phases, "late_steps") if counted else None,
            "missed_steps": _total(phases, "missed_steps") if counted else None,
            "rejected_states": _total(phases, "rejected_states") if counted else None,
            "controller_restarts": _total(phases, "controller_restarts"),
            "refused_messages": _total(phases, "refused_messages"),
            "commands_not_recorded": log.recorder_unseen.get(ELEVATOR_COMMAND_TOPIC_NAME, 0),
            "recorder_unseen": dict(log.recorder_unseen),
            "states_without_command": int(np.count_nonzero(~has_command)),
            "states_missing_from_bag": int(np.sum(gap_after)),
            "commands_without_recorded_state": int(
                np.count_nonzero(~np.isin(np.unique(log.command_step), step))
            ),
            "command_stamp_mismatches": commands.stamp_mismatch,
            "hold_steps": int(np.count_nonzero(commands.hold)),
        },
        "phases": phases,
        "certificate": certificate,
        "mismatch_windows": mismatch_windows,
    }


def _total(phases: dict[str, Any], key: str) -> int:
    """A per-phase count summed over the phases."""
    return int(sum(int(phase[key]) for phase in phases.values()))


def analyze_flight(log: FlightLog, options: AnalysisOptions | None = None) -> Analysis:
    """Compute the metrics of a flight and check the decay bound (see the module docstring).

    Steps: align the streams on the state steps (states, commands, disturbances); saturation;
    separation times, phase windows and the gain switch; lockstep counters per phase; per-phase
    metrics and settling times; V(x) and the decay-bound check; the summary.

    Raises:
        AnalysisError: the log holds no state.
    """
    options = options or AnalysisOptions()
    if not log.state_step.size:
        raise AnalysisError(f"{log.bag_dir}: no states to analyse")
    states = _align_states(log)
    commands = _align_commands(log, states)
    disturbances = _align_disturbances(log, states)
    gain_set = log.gain_sets[-1] if log.gain_sets else None
    gains = _gain_set_arrays(gain_set) if gain_set is not None else None
    if gains is not None and gains["points"] is not None and states.n_steps:
        # Settling references of a scheduled flight: mode 1's point at the first state, each
        # later mode's at the last state (where the settling is judged).
        points = gains["points"]
        first = points.at(1, float(states.mach[0]), float(states.dynamic_pressure_pa[0]))[0]
        last = [
            points.at(j, float(states.mach[-1]), float(states.dynamic_pressure_pa[-1]))[0]
            for j in range(2, points.n_modes + 1)
        ]
        gains["x_trim"] = np.array([first, *last])
    u_limit = gains["u_limit"] if gains and gains["u_limit"] > 0 else math.inf
    saturated = _saturated(commands, u_limit)
    switch = _separation_and_switch(log, states, commands, gains)
    counters = _phase_counters(log, switch)
    gap_after = _missing_before(states.step)
    phases = _phase_metrics(states, commands, disturbances, saturated, switch, counters, gap_after)
    peaks_after_switch = _settling(states, switch, phases, options.settling_band)
    if gains is None or gain_set is None:
        lyapunov = _Lyapunov.not_evaluated(states.n_steps)
    else:
        lyapunov = _decay_bound_check(
            log, states, commands, disturbances, saturated, gain_set, gains, options
        )
    metrics = _flight_summary(
        log,
        states,
        commands,
        switch,
        peaks_after_switch,
        gap_after,
        phases,
        lyapunov.certificate,
        lyapunov.mismatch_windows,
    )
    series = {
        "t_s": states.t,
        "step": states.step,
        "omega_z_rad_s": states.omega,
        "alpha_rad": states.alpha,
        "delta_e_rad": states.delta_e,
        "command_rad": commands.command,
        "mode": commands.mode,
        "configuration": states.configuration,
        "saturated": saturated,
        "delta_c_l": disturbances.delta_c_l,
        "delta_c_d": disturbances.delta_c_d,
        "delta_c_y": disturbances.delta_c_y,
        "delta_c_mz": disturbances.delta_c_mz,
        "lyapunov": lyapunov.v,
        "bound": lyapunov.bound,
        "violation": lyapunov.violation,
        "iss_bound": lyapunov.iss_bound,
        "iss_violation": lyapunov.iss_violation,
        "iss_drift_bound": lyapunov.iss_drift_bound,
        "events": list(log.separation_events),
        "switch_time_s": switch.switch_time,
        "u_limit_rad": u_limit,
        "alpha_reference_rad": switch.alpha_ref,
    }
    return Analysis(metrics=metrics, series=series)
