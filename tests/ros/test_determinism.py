"""Lockstep is deterministic: two recorded runs give bit-identical states and commands.

Two real runs of the installed ``scenario`` (simulator, controller, recorder as processes over
Fast DDS) across the separation, the first the session's ``nonlinear_lockstep_run`` (the
envelope-robust design with its integrator, about the trim schedule); the
serialized CDR bytes of every /fairsep/state and /fairsep/elevator_cmd message of the two bags
must be equal, in order. Nothing is excluded: the header stamps of both topics are sim time (the
simulator's step times), not wall time.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from fairsep_common.bag.reader import read_flight
from fairsep_common.ros.topics import ELEVATOR_COMMAND_TOPIC, STATE_TOPIC
from ros_harness import NONLINEAR_LOCKSTEP, cdr_by_topic, fly_nonlinear_lockstep, step_of


def test_two_lockstep_runs_give_bit_identical_states_and_commands(
    tmp_path: Path, nonlinear_lockstep_run: Path
) -> None:
    topics = (STATE_TOPIC, ELEVATOR_COMMAND_TOPIC)
    first_run = nonlinear_lockstep_run
    first = cdr_by_topic(first_run, topics)
    second_run = fly_nonlinear_lockstep(tmp_path / "b", "processes")
    second = cdr_by_topic(second_run, topics)
    n_steps = round(NONLINEAR_LOCKSTEP[1] * 1000.0)
    for topic in topics:
        assert [step_of(cdr) for cdr in first[topic]] == list(range(n_steps + 1)), topic
        assert len(second[topic]) == len(first[topic]), topic
        pairs = zip(first[topic], second[topic], strict=True)
        differing = [k for k, (a, b) in enumerate(pairs) if a != b]
        assert differing == [], f"{topic}: {len(differing)} differ, first at step {differing[:1]}"
    # What was compared is a flight through the separation: both modes flown, the rate moved.
    log = read_flight(first_run / "bag")
    assert set(np.unique(log.command_mode)) == {1, 2}
    assert np.ptp(log.omega_z_rad_s) > 0.0
