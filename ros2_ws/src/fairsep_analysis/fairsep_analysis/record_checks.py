"""The genuine record of a flight: the loop's own messages, and what else the bag holds (ROS-free).

The analysis uses only the controller's GainSet and ControllerStatus and the simulator's states,
separation events and clock. A recorder that knows the publishers keeps foreign messages off the
loop topics and says so (``custom_data`` ``fairsep.recorder.foreign``); these checks also hold
for a bag without that record (``ros2 bag record``, an older recorder, a bag written by hand):

- **GainSets**: every distinct one (id and content). More than one: the genuine one is the one
  the controller's statuses name most (``ControllerStatus.gain_set_id``), then the one whose V
  agrees with the controller's ``lyapunov_value`` at most statuses, then the first recorded (the
  controller latches its set when it starts).
- **States**: one per step. Repeats equal to the chosen state are re-deliveries (taken once, not
  a finding); differing states of one step are foreign: the genuine one is the candidate closest in
  (omega_z, alpha, delta_e) to the genuine state of the step before (of the step after, for the
  first). States off the flight's step/time grid (stamp not t_first + (step - step_first) dt
  within half a period) are foreign.
- **ControllerStatus**: a genuine status is stamped at a genuine state or separation event (or
  zero, before any state) and names the genuine GainSet (when the bag's definition has
  ``gain_set_id``); others are foreign. Of the statuses answering one state (same stamp,
  finite ``lyapunov_value``), the one counting most ``states_answered`` is the controller's. A
  status whose ``states_answered`` drops below the instance's running count and whose successor
  climbs back above it is out of sequence (a repaired or forged sample), not a restart.
- **Separation events**: a phase recorded with more than one stamp: the genuine one is where the
  simulator's states enter the phase (``VehicleState.separation_phase``), else the latest
  (events are latched; a forged early one is what moves t0).
- **/clock**: the simulator's clock stays within the states' time span (up to 1 s past the last
  state); a message outside it is foreign (arrival order is not publication order after a
  repaired loss, so a step back inside the span is not judged).
- **V**: V recomputed from the genuine states disagreeing with the controller's own
  ``lyapunov_value`` (:mod:`.lyapunov_series`) is a finding of the decay check.

Each finding says whether the verdict depends on it (``disputes_verdict``: the figures would
differ, or the bag cannot tell which message was genuine); ``analyze`` exits non-zero then.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from fairsep_common.bag.reader import STATE_TYPE, FlightLog

__all__ = ["Finding", "GenuineRecord", "genuine_record", "out_of_sequence_statuses"]

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]
BoolArray = NDArray[np.bool_]

#: FlightLog arrays with one row per state / per ControllerStatus (subset together).
STATE_COLUMNS = (
    "state_t_s",
    "state_step",
    "omega_z_rad_s",
    "alpha_rad",
    "delta_e_rad",
    "configuration",
    "state_mach",
    "state_dynamic_pressure_pa",
    "state_flown_command_step",
    "state_flown_command_held",
    "state_publish_ns",
    "state_separation_phase",
)
STATUS_COLUMNS = (
    "status_t_s",
    "status_mode",
    "status_lyapunov",
    "status_saturated",
    "status_late_steps",
    "status_missed_steps",
    "status_rejected_states",
    "status_switch_count",
    "status_separation_phase",
    "status_states_answered",
    "status_refused",
    "status_gain_set_id",
    "status_integrator_state",
)


@dataclass(frozen=True)
class Finding:
    """One thing the bag holds besides the loop's own messages."""

    key: str
    count: int
    text: str
    disputes_verdict: bool

    def as_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


@dataclass
class GenuineRecord:
    """The genuine subset of a flight log, the GainSet chosen, and the findings."""

    log: FlightLog
    gain_set: Any
    findings: list[Finding] = field(default_factory=list)
    details: dict[str, Any] = field(default_factory=dict)

    def report(self) -> dict[str, Any]:
        """JSON-ready: ``genuine`` (nothing found), ``disputed`` (a finding the verdict depends
        on), the findings and the details (counts, ids)."""
        return {
            "genuine": not self.findings,
            "disputed": any(f.disputes_verdict for f in self.findings),
            "findings": [f.as_dict() for f in self.findings],
            **self.details,
        }


def _subset(log: FlightLog, names: tuple[str, ...], keep: BoolArray) -> dict[str, Any]:
    changes: dict[str, Any] = {}
    for name in names:
        values = getattr(log, name, None)
        if isinstance(values, np.ndarray) and values.shape[:1] == keep.shape:
            changes[name] = values[keep]
    return changes


def _grid_outliers(t: FloatArray, step: IntArray) -> BoolArray:
    """States whose stamp is off t_first + (step - step_first) dt by half a period or more."""
    outlier = np.zeros(t.size, dtype=bool)
    if t.size < 3:
        return outlier
    # the period from the bulk of the states: median stamp per step over consecutive steps
    order = np.argsort(step, kind="stable")
    ds, dt_ = np.diff(step[order]), np.diff(t[order])
    usable = ds > 0
    if not usable.any():
        return outlier
    period = float(np.median(dt_[usable] / ds[usable]))
    if not (math.isfinite(period) and period > 0):
        return outlier
    offset = t - step * period
    reference = float(np.median(offset))
    return np.abs(offset - reference) >= 0.5 * period


def _choose_states(log: FlightLog) -> tuple[BoolArray, dict[str, int]]:
    """Which state records are genuine (module docstring); counts of what was set aside."""
    n = log.state_step.size
    off_grid = _grid_outliers(log.state_t_s, log.state_step)
    values = np.stack(
        [log.state_t_s, log.omega_z_rad_s, log.alpha_rad, log.delta_e_rad, log.configuration],
        axis=1,
    ).astype(np.float64)
    order = np.argsort(log.state_step, kind="stable")
    order = order[~off_grid[order]]
    steps = log.state_step[order]
    _, first, count = np.unique(steps, return_index=True, return_counts=True)
    chosen = order[first].copy()  # per step: index into the log
    # steps whose records differ (byte-identical re-deliveries have the same values)
    differing = np.zeros(first.size, dtype=bool)
    several = np.nonzero(count > 1)[0]
    for position in several:
        members = order[first[position] : first[position] + count[position]]
        differing[position] = bool(np.any(values[members] != values[members[0]]))
    conflicting = np.nonzero(differing)[0]
    single = ~differing
    motion = values[:, 1:4]  # omega_z, alpha, delta_e
    for position in conflicting:
        members = order[first[position] : first[position] + count[position]]
        reference = None
        if position > 0:
            reference = motion[chosen[position - 1]]
        else:
            later = np.nonzero(single[1:])[0]
            if later.size:
                reference = motion[chosen[1 + later[0]]]
        if reference is not None:
            distance = np.nansum((motion[members] - reference) ** 2, axis=1)
            chosen[position] = members[int(np.argmin(distance))]
    keep = np.zeros(n, dtype=bool)
    keep[chosen] = True
    # a record equal to its step's chosen one is a re-delivery; any other is foreign
    step_of = np.full(n, -1, dtype=np.int64)
    step_of[order] = np.repeat(np.arange(first.size), count)
    same = np.zeros(n, dtype=bool)
    on_grid = step_of >= 0
    same[on_grid] = np.all(values[on_grid] == values[chosen[step_of[on_grid]]], axis=1)
    repeated = ~keep & same
    foreign = ~keep & ~same
    return keep, {
        "state_records": int(n),
        "states_repeated": int(np.count_nonzero(repeated)),
        "states_off_the_step_grid": int(np.count_nonzero(off_grid)),
        "steps_with_conflicting_states": int(conflicting.size),
        "states_set_aside": int(np.count_nonzero(foreign)),
    }


def _gain_set_key(gain_set: Any) -> tuple[Any, ...]:
    def floats(name: str) -> tuple[float, ...]:
        return tuple(float(v) for v in np.asarray(getattr(gain_set, name, []), dtype=float))

    return (
        str(gain_set.id),
        floats("p"),
        floats("gains"),
        floats("x_trim"),
        floats("u_trim"),
        float(gain_set.decay_rate),
        float(gain_set.u_limit),
    )


def _choose_gain_set(
    log: FlightLog, v_agreement: Callable[[FlightLog, Any], float]
) -> tuple[Any, list[Any], dict[str, int]]:
    """The genuine GainSet (module docstring), the distinct ones, statuses naming each id."""
    distinct: dict[tuple[Any, ...], Any] = {}
    for gain_set in log.gain_sets:
        distinct.setdefault(_gain_set_key(gain_set), gain_set)
    sets = list(distinct.values())
    named: dict[str, int] = {}
    for name in log.status_gain_set_id.tolist() if log.status_gain_set_id.size else []:
        if name:
            named[str(name)] = named.get(str(name), 0) + 1
    if len(sets) <= 1:
        return (sets[0] if sets else None), sets, named
    disagreeing = [v_agreement(log, gain_set) for gain_set in sets]
    best = min(
        range(len(sets)),
        key=lambda i: (-named.get(str(sets[i].id), 0), disagreeing[i], i),
    )
    return sets[best], sets, named


def out_of_sequence_statuses(states_answered: IntArray) -> BoolArray:
    """Statuses whose ``states_answered`` drops and whose successor climbs back above the
    running count (module docstring): not a restart."""
    answered = states_answered.astype(np.int64)
    out = np.zeros(answered.size, dtype=bool)
    if answered.size < 2:
        return out
    running = np.maximum.accumulate(answered)
    previous_max = np.concatenate([[answered[0]], running[:-1]])
    drop = answered < previous_max
    successor = np.concatenate([answered[1:], [-1]])
    out = drop & (successor >= previous_max)
    return out


def _choose_statuses(
    log: FlightLog, genuine_id: str | None, allowed_ns: NDArray[np.int64]
) -> tuple[BoolArray, dict[str, int]]:
    n = log.status_t_s.size
    keep = np.ones(n, dtype=bool)
    if not n:
        return keep, {"status_records": 0, "statuses_set_aside": 0}
    stamp_ns = np.round(log.status_t_s * 1e9).astype(np.int64)
    on_grid = np.isin(stamp_ns, allowed_ns) | (stamp_ns == 0)
    ids = log.status_gain_set_id
    other_id = np.zeros(n, dtype=bool)
    if genuine_id is not None and ids.size == n:
        other_id = np.array([bool(i) and i != genuine_id for i in ids.tolist()], dtype=bool)
    keep = on_grid & ~other_id
    answered = log.status_states_answered
    # one answer per state: of the answered-state statuses sharing a stamp, the one counting
    # the most states answered (a second one claiming fewer is not the running controller's)
    duplicate = np.zeros(n, dtype=bool)
    if answered.size == n:
        answered_state = keep & np.isfinite(log.status_lyapunov)
        rows = np.nonzero(answered_state)[0]
        order = rows[np.lexsort((-answered[rows].astype(np.int64), stamp_ns[rows]))]
        repeated_stamp = np.concatenate([[False], stamp_ns[order][1:] == stamp_ns[order][:-1]])
        duplicate[order[repeated_stamp]] = True
    keep &= ~duplicate
    out_of_sequence = np.zeros(n, dtype=bool)
    if answered.size == n and np.any(answered):
        out_of_sequence[keep] = out_of_sequence_statuses(answered[keep])
    keep &= ~out_of_sequence
    return keep, {
        "status_records": int(n),
        "statuses_off_the_time_line": int(np.count_nonzero(~on_grid)),
        "statuses_naming_another_gain_set": int(np.count_nonzero(other_id & on_grid)),
        "statuses_out_of_sequence": int(np.count_nonzero(out_of_sequence)),
        "statuses_duplicating_an_answer": int(np.count_nonzero(duplicate)),
        "statuses_set_aside": int(np.count_nonzero(~keep)),
    }


def _choose_events(
    log: FlightLog, state_t: FloatArray, state_phase: IntArray
) -> tuple[list[tuple[int, float]], int]:
    """One stamp per separation phase (module docstring); phases that had several."""
    by_phase: dict[int, list[float]] = {}
    for phase, t in log.separation_events:
        by_phase.setdefault(int(phase), []).append(float(t))
    events: list[tuple[int, float]] = []
    conflicting = 0
    for phase, times in sorted(by_phase.items()):
        unique = sorted(set(times))
        if len(unique) > 1:
            conflicting += 1
            chosen = unique[-1]
            if state_phase.size == state_t.size and state_t.size:
                entered = np.nonzero(state_phase >= phase)[0]
                if entered.size:
                    distance = np.abs(np.asarray(unique) - float(state_t[entered[0]]))
                    chosen = unique[int(np.argmin(distance))]
            unique = [chosen]
        events.append((phase, unique[0]))
    return sorted(events, key=lambda e: (e[1], e[0])), conflicting


def _clock_outliers(log: FlightLog, state_t: FloatArray) -> int:
    clock = log.clock_t_s
    if not clock.size or not state_t.size:
        return 0
    end = float(np.max(state_t)) + 1.0
    # arrival order may differ from publication order (a reliable sample repaired after a
    # loss), so only values outside the flight's span tell a foreign clock
    return int(np.count_nonzero(~((clock >= 0.0) & (clock <= end))))


def genuine_record(
    log: FlightLog, v_agreement: Callable[[FlightLog, Any], float] | None = None
) -> GenuineRecord:
    """The genuine subset of ``log`` and the findings (module docstring).

    Args:
        log: the flight as read.
        v_agreement: (genuine log, gain_set) -> statuses whose lyapunov_value disagrees with V
            about that set (to choose between GainSets; None: not used).
    """
    findings: list[Finding] = []
    details: dict[str, Any] = {}
    # states
    keep_states, state_counts = _choose_states(log)
    details["states"] = state_counts
    changes = _subset(log, STATE_COLUMNS, keep_states)
    if log.raw_messages.get(STATE_TYPE) and len(log.raw_messages[STATE_TYPE]) == keep_states.size:
        raws = dict(log.raw_messages)
        raws[STATE_TYPE] = [r for r, k in zip(raws[STATE_TYPE], keep_states, strict=True) if k]
        changes["raw_messages"] = raws
    genuine = dataclasses.replace(log, **changes)
    if state_counts["states_set_aside"]:
        findings.append(
            Finding(
                "foreign_states",
                state_counts["states_set_aside"],
                f"{state_counts['states_set_aside']} foreign state(s) in the bag"
                f" ({state_counts['steps_with_conflicting_states']} step(s) with differing"
                f" states, {state_counts['states_off_the_step_grid']} off the step/time grid);"
                " figures from the genuine state of each step",
                disputes_verdict=True,
            )
        )
    # separation events
    events, conflicting_phases = _choose_events(
        log, genuine.state_t_s, genuine.state_separation_phase
    )
    genuine.separation_events = events
    details["separation_phases_with_several_stamps"] = conflicting_phases
    if conflicting_phases:
        findings.append(
            Finding(
                "separation_events",
                conflicting_phases,
                f"{conflicting_phases} separation phase(s) recorded with several stamps"
                " (foreign SeparationEvents); times from the simulator's states",
                disputes_verdict=True,
            )
        )
    # gain sets
    chooser = v_agreement if v_agreement is not None else (lambda _log, _gain_set: 0.0)
    gain_set, sets, named = _choose_gain_set(genuine, chooser)
    ids = list(dict.fromkeys(str(g.id) for g in sets))
    details["gain_set_ids"] = ids
    details["gain_set_id"] = str(gain_set.id) if gain_set is not None else None
    details["statuses_naming_gain_set"] = named
    if len(sets) > 1:
        what = (
            f"{len(ids)} gain-set ids ({', '.join(ids)})"
            if len(ids) > 1
            else f"{len(sets)} differing GainSets with one id ({ids[0]})"
        )
        findings.append(
            Finding(
                "gain_sets",
                len(sets),
                f"{what} in the bag; the certificate is checked with {gain_set.id}, the one"
                " the controller flew (its statuses, its V)",
                disputes_verdict=True,
            )
        )
    genuine.gain_sets = [gain_set] if gain_set is not None else []
    # statuses
    allowed = np.round(np.concatenate([genuine.state_t_s, [t for _, t in events]]) * 1e9).astype(
        np.int64
    )
    keep_status, status_counts = _choose_statuses(
        genuine, str(gain_set.id) if gain_set is not None else None, allowed
    )
    details["statuses"] = status_counts
    if status_counts["statuses_set_aside"]:
        genuine = dataclasses.replace(genuine, **_subset(genuine, STATUS_COLUMNS, keep_status))
        if log.last_status is not None and not keep_status[-1:].all():
            genuine.last_status = None
        findings.append(
            Finding(
                "foreign_statuses",
                status_counts["statuses_set_aside"],
                f"{status_counts['statuses_set_aside']} ControllerStatus message(s) not the"
                f" controller's ({status_counts['statuses_off_the_time_line']} off the time"
                f" line, {status_counts['statuses_naming_another_gain_set']} naming another"
                f" gain set, {status_counts['statuses_out_of_sequence']} out of sequence,"
                f" {status_counts['statuses_duplicating_an_answer']} a second answer to one"
                " state);"
                " counters from the controller's own",
                disputes_verdict=status_counts["statuses_off_the_time_line"]
                + status_counts["statuses_naming_another_gain_set"]
                > 0,
            )
        )
    # clock
    clock_bad = _clock_outliers(log, genuine.state_t_s)
    details["clock_messages"] = int(log.clock_t_s.size)
    details["clock_messages_off_the_time_line"] = clock_bad
    if clock_bad:
        findings.append(
            Finding(
                "foreign_clock",
                clock_bad,
                f"{clock_bad} /clock message(s) off the simulator's time line (outside the"
                " flight); the analysis uses the states' stamps",
                disputes_verdict=True,
            )
        )
    # what the recorder kept off the loop topics
    foreign = {topic: dict(who) for topic, who in log.recorder_foreign.items()}
    details["recorder_foreign"] = foreign
    kept_off = sum(sum(who.values()) for who in foreign.values())
    if kept_off:
        findings.append(
            Finding(
                "recorder_foreign",
                kept_off,
                f"{kept_off} foreign message(s) the recorder kept off the loop topics: "
                + "; ".join(
                    f"{topic} "
                    + ", ".join(f"{who} x{count}" for who, count in sorted(publishers.items()))
                    for topic, publishers in sorted(foreign.items())
                ),
                disputes_verdict=False,
            )
        )
    return GenuineRecord(genuine, gain_set, findings, details)
