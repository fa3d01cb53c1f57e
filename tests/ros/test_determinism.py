"""Lockstep is deterministic: two recorded runs give bit-identical states and commands.

Two real runs of the installed ``scenario`` (simulator, controller, recorder as processes over
Fast DDS) across the separation; the serialized CDR bytes of every /fairsep/state and
/fairsep/elevator_cmd message of the two bags must be equal, in order. Nothing is excluded: the
header stamps of both topics are sim time (the simulator's step times), not wall time.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from mcap.reader import make_reader

from fairsep_common.bag.reader import read_flight
from fairsep_common.ros.topics import ELEVATOR_COMMAND_TOPIC, STATE_TOPIC
from ros_harness import fly_scenario

SCENARIO = "separation-nonlinear"
DURATION_S = 0.6
SEPARATION_S = 0.2  # bolt at 0.2 s: the handshake, the switch and the loads are in the run


def cdr_by_topic(run_dir: Path, topics: tuple[str, ...]) -> dict[str, list[bytes]]:
    """The serialized messages of ``topics`` in the run's bag, in log order."""
    (mcap_path,) = sorted((run_dir / "bag").glob("*.mcap"))
    found: dict[str, list[bytes]] = {topic: [] for topic in topics}
    with mcap_path.open("rb") as stream:
        for _schema, channel, message in make_reader(stream).iter_messages(topics=list(topics)):
            found[channel.topic].append(bytes(message.data))
    return found


def step_of(cdr: bytes) -> int:
    """The ``step`` field after a std_msgs/Header (stamp, frame_id) in little-endian CDR."""
    offset = 4 + 8  # encapsulation header, stamp (int32 sec, uint32 nanosec)
    length = int.from_bytes(cdr[offset : offset + 4], "little")
    offset += 4 + length
    offset += -(offset - 4) % 8  # uint64 aligned to 8 from the start of the payload
    return int.from_bytes(cdr[offset : offset + 8], "little")


def test_two_lockstep_runs_give_bit_identical_states_and_commands(tmp_path: Path) -> None:
    topics = (STATE_TOPIC, ELEVATOR_COMMAND_TOPIC)
    first_run = fly_scenario(tmp_path / "a", SCENARIO, DURATION_S, SEPARATION_S)
    first = cdr_by_topic(first_run, topics)
    second = cdr_by_topic(fly_scenario(tmp_path / "b", SCENARIO, DURATION_S, SEPARATION_S), topics)
    n_steps = round(DURATION_S * 1000.0)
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
