"""Metrics of a recorded flight and the Lyapunov certificate checked along it (ROS-free).

Input: a :class:`~fairsep_common.bag.reader.FlightLog`. Output: an :class:`Analysis`, whose
``metrics`` mapping is JSON-ready (SI units, unit suffixes in the keys) and whose ``series``
hold the step-aligned arrays the figures draw.

The steps, one module each: the genuine record, the loop's own messages and what else the bag
holds (:mod:`fairsep_analysis.record_checks`); the streams aligned on the state steps
(:mod:`fairsep_analysis.alignment`); the recorded GainSet (:mod:`~fairsep_analysis.recorded_gains`);
the separation phases, the gain switch and the per-phase metrics, counters and settling times
(:mod:`~fairsep_analysis.phase_metrics`); the certificate's decay bound on disturbance-free
stretches (:mod:`~fairsep_analysis.decay_bound`), its input-to-state form
(:mod:`~fairsep_analysis.iss_check`) and the mismatch windows
(:mod:`~fairsep_analysis.mismatch_windows`); the summary (:mod:`~fairsep_analysis.summary`).
Each module's docstring states its definitions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from fairsep_analysis.alignment import (
    align_commands,
    align_disturbances,
    align_states,
    missing_before,
    saturated_commands,
)
from fairsep_analysis.decay_bound import LyapunovCheck, decay_bound_check
from fairsep_analysis.lyapunov_series import flown_v, v_disagreement_text
from fairsep_analysis.options import AnalysisOptions
from fairsep_analysis.phase_metrics import (
    phase_counters,
    phase_metrics,
    separation_and_switch,
    settling,
)
from fairsep_analysis.record_checks import Finding, genuine_record
from fairsep_analysis.recorded_gains import gain_set_arrays, scheduled_settling_references
from fairsep_analysis.summary import flight_summary
from fairsep_common.bag.reader import FlightLog
from fairsep_common.errors import FairsepError
from fairsep_common.phases import PHASE_NAMES

__all__ = [
    "PHASE_NAMES",
    "Analysis",
    "AnalysisError",
    "AnalysisOptions",
    "analyze_flight",
]


class AnalysisError(FairsepError):
    """A flight that cannot be analysed (e.g. nothing to analyse in it)."""


@dataclass
class Analysis:
    """The result: JSON-ready metrics plus step-aligned series for the figures."""

    metrics: dict[str, Any]
    series: dict[str, Any] = field(default_factory=dict)


def analyze_flight(log: FlightLog, options: AnalysisOptions | None = None) -> Analysis:
    """Compute the metrics of a flight and check the decay bound (the modules named above).

    Steps: the genuine record (foreign and duplicate messages set aside, ``metrics["record"]``);
    align the streams on the state steps (states, commands, disturbances); saturation;
    separation times, phase windows and the gain switch; lockstep counters per phase; per-phase
    metrics and settling times; V(x) and the decay-bound check; the summary.

    Raises:
        AnalysisError: the log holds no state.
    """
    options = options or AnalysisOptions()
    if not log.state_step.size:
        raise AnalysisError(f"{log.bag_dir}: no states to analyse")
    record = genuine_record(log, _statuses_disagreeing)
    log = record.log
    states = align_states(log)
    commands = align_commands(log, states)
    disturbances = align_disturbances(log, states)
    gain_set = record.gain_set
    gains = gain_set_arrays(gain_set) if gain_set is not None else None
    if gains is not None:
        scheduled_settling_references(gains, states)
    u_limit = gains["u_limit"] if gains and gains["u_limit"] > 0 else math.inf
    saturated = saturated_commands(commands, u_limit)
    switch = separation_and_switch(log, states, commands, gains)
    counters = phase_counters(log, switch)
    gap_after = missing_before(states.step)
    phases = phase_metrics(states, commands, disturbances, saturated, switch, counters, gap_after)
    peaks_after_switch = settling(states, switch, phases, options.settling_band)
    if gains is None or gain_set is None:
        lyapunov = LyapunovCheck.not_evaluated(states.n_steps)
    else:
        lyapunov = decay_bound_check(
            log, states, commands, disturbances, saturated, gain_set, gains, options
        )
    agreement = lyapunov.certificate.get("controller_lyapunov_agreement") or {}
    disagreement = v_disagreement_text(agreement)
    if disagreement:
        record.findings.append(
            Finding("v_disagreement", int(agreement["disagreeing"]), disagreement, True)
        )
    metrics = flight_summary(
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
    metrics["record"] = record.report()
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


def _statuses_disagreeing(log: FlightLog, gain_set: Any) -> float:
    """Statuses whose lyapunov_value disagrees with V about ``gain_set`` (inf: unusable set)."""
    try:
        gains = gain_set_arrays(gain_set)
        states = align_states(log)
        flown = flown_v(log, states, align_commands(log, states), gains)
    except Exception:  # a malformed (forged) GainSet: never the genuine one
        return math.inf
    return float(flown.agreement["disagreeing"])
