"""Separation phases of a flight: their windows, the gain switch, per-phase metrics and counters.

Phases (from the recorded SeparationEvents): ``pre`` = t < t0 (BOLT_FIRED), ``separation`` =
t0 <= t <= t4 (LATERAL_PUSH_DONE), ``post`` = t > t4. The gain switch is located from the events
(the first state at or after the event of the phase the controller's status first reports the
without-fairing mode in), not from the first recorded command in the new mode. Per phase:
holds, steps the simulator flew on a held command (its states say so, when the bag has
VehicleState.flown_command_held), states without a recorded command, controller restarts (a drop of
``ControllerStatus.states_answered``) and refused messages; the lockstep counters are
reconstructed over restarts (each controller instance counts from zero), and the recorder's
``unseen`` counts (commands it never received) are reported with them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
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
from fairsep_analysis.reductions import nan_to_none
from fairsep_common.bag.reader import FlightLog
from fairsep_common.phases import SeparationPhase
from fairsep_common.settling import settling_time

__all__ = [
    "SeparationTiming",
    "phase_counters",
    "phase_metrics",
    "separation_and_switch",
    "settling",
]

BOLT_FIRED = SeparationPhase.BOLT_FIRED
LATERAL_PUSH_DONE = SeparationPhase.LATERAL_PUSH_DONE


@dataclass(frozen=True)
class SeparationTiming:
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


def separation_and_switch(
    log: FlightLog, states: AlignedStates, commands: AlignedCommands, gains: dict[str, Any] | None
) -> SeparationTiming:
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
    return SeparationTiming(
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


def _restart_segments(states_answered: NDArray[np.int64]) -> NDArray[np.int64]:
    """Per ControllerStatus, which controller instance sent it (0, 1, ...).

    A controller's ``states_answered`` only grows; a drop means a new (restarted) controller,
    whose counters start again from zero. Bags without the counter have zeros: one instance.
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


def phase_counters(log: FlightLog, switch: SeparationTiming) -> dict[str, dict[str, int]]:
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


def _peak(values: FloatArray, mask: BoolArray) -> float | None:
    selected = values[mask & np.isfinite(values)]
    return float(np.max(np.abs(selected))) if selected.size else None


def phase_metrics(  # noqa: PLR0917 - the aligned streams of one flight
    states: AlignedStates,
    commands: AlignedCommands,
    disturbances: AlignedDisturbances,
    saturated: BoolArray,
    switch: SeparationTiming,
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
            "start_s": nan_to_none(float(t[mask][0])) if count else None,
            "end_s": nan_to_none(float(t[mask][-1])) if count else None,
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
            "steps_flown_on_held_command": int(np.count_nonzero(commands.held & mask)),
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


def settling(
    states: AlignedStates, switch: SeparationTiming, phases: dict[str, Any], band: float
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
