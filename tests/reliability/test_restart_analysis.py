"""What ``analyze`` makes of a controller restart, on a synthetic flight.

The record of a restart: the controller's counters start again from zero, commands of the new
controller are missing from the bag (the recorder's ``unseen``), and the first recorded command
in the new mode comes late. An analysis that ignores this reports ``missed_steps`` of the last
status only and places the switch at the first recorded command in the new mode.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from fairsep_analysis.analysis import analyze_flight
from fairsep_common.bag.reader import FlightLog

DT_S = 0.01
STEPS = 100
SWITCH_STEP = 50  # BOLT_FIRED at 0.5 s; the controller switches on it
UNRECORDED = range(50, 70)  # commands the recorder never received (restarted controller)


def _restarted_flight() -> FlightLog:
    step = np.arange(STEPS, dtype=np.int64)
    t = step * DT_S
    configuration = np.where(step < SWITCH_STEP, 1, 2).astype(np.int64)
    # Commands 50..69 are not in the bag (the recorder's unseen: answered by the controller,
    # never received), so the first recorded command in mode 2 is the one of step 70.
    recorded = np.array([k for k in range(STEPS) if k not in UNRECORDED], dtype=np.int64)
    mode = np.where(recorded < SWITCH_STEP, 1, 2).astype(np.int64)
    # Statuses: instance 1 at steps 0, 10, ..., 50 (missed_steps to 3), then a restart at step
    # 60: instance 2 counts states_answered and missed_steps from zero again (to 2).
    status_step = np.array([0, 10, 20, 30, 40, 50, 60, 70, 80, 90], dtype=np.int64)
    states_answered = np.array([1, 11, 21, 31, 41, 51, 1, 11, 21, 31], dtype=np.int64)
    missed = np.array([0, 1, 1, 2, 3, 3, 0, 1, 2, 2], dtype=np.int64)
    status_mode = np.where(status_step < SWITCH_STEP, 1, 2).astype(np.int64)
    status_phase = np.where(status_step < SWITCH_STEP, 0, 5).astype(np.int64)
    status_phase[5] = 1  # the status of the switch names the phase it switched on
    zeros = np.zeros(status_step.size, dtype=np.int64)
    events = [(0, 0.0), (1, 0.5), (2, 0.51), (3, 0.62), (4, 0.72), (5, 0.74)]
    return FlightLog(
        bag_dir=Path("synthetic"),
        state_t_s=t.astype(np.float64),
        state_step=step,
        omega_z_rad_s=np.full(STEPS, 1e-3),
        alpha_rad=np.full(STEPS, 1e-3),
        delta_e_rad=np.zeros(STEPS),
        configuration=configuration,
        command_t_s=(recorded * DT_S).astype(np.float64),
        command_step=recorded,
        command_delta_e_rad=np.zeros(recorded.size),
        command_unsaturated_rad=np.zeros(recorded.size),
        command_mode=mode,
        command_hold=np.zeros(recorded.size, dtype=bool),
        disturbance_t_s=np.zeros(0),
        delta_c_mz=np.zeros(0),
        moment_z_nm=np.zeros(0),
        bolt_torque_nm=np.zeros(0),
        separation_events=events,
        status_t_s=(status_step * DT_S).astype(np.float64),
        status_mode=status_mode,
        status_lyapunov=np.zeros(status_step.size),
        status_saturated=np.zeros(status_step.size, dtype=bool),
        status_late_steps=zeros,
        status_missed_steps=missed,
        status_rejected_states=zeros,
        status_switch_count=(status_step >= SWITCH_STEP).astype(np.int64),
        status_separation_phase=status_phase,
        status_states_answered=states_answered,
        status_refused=zeros,
        recorder_unseen={"/fairsep/elevator_cmd": len(UNRECORDED)},
    )


def test_the_switch_is_located_from_the_events_not_the_first_recorded_command() -> None:
    log = _restarted_flight()
    assert float(log.command_t_s[np.argmax(log.command_mode == 2)]) == pytest.approx(0.7)
    separation = analyze_flight(log).metrics["separation"]
    assert separation["switch_time_s"] == pytest.approx(SWITCH_STEP * DT_S)
    assert separation["switch_step"] == SWITCH_STEP
    assert log.switch_time_s == pytest.approx(SWITCH_STEP * DT_S)


def test_counters_are_reconstructed_over_the_restart_and_the_restart_is_reported() -> None:
    metrics = analyze_flight(_restarted_flight()).metrics
    lockstep = metrics["lockstep"]
    assert lockstep["missed_steps"] == 3 + 2  # not the last status' 2, nor the maximum 3
    assert lockstep["controller_restarts"] == 1
    assert lockstep["commands_not_recorded"] == len(UNRECORDED)
    phases = metrics["phases"]
    assert phases["separation"]["controller_restarts"] == 1  # at 0.6 s, inside t0 .. t4
    assert phases["pre"]["controller_restarts"] == phases["post"]["controller_restarts"] == 0
    assert sum(phase["missed_steps"] for phase in phases.values()) == 5
    assert sum(phase["states_without_command"] for phase in phases.values()) == 20
