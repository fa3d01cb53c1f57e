"""The loop-timing readers: the step of a serialized state/command, the held disturbance."""

from __future__ import annotations

import numpy as np
import pytest
from rclpy.serialization import serialize_message

from fairsep_analysis.alignment import align_held
from fairsep_common.bag.latency import header_step
from fairsep_msgs.msg import ElevatorCommand, VehicleState


@pytest.mark.parametrize("frame_id", ["", "body", "a-longer-frame-id"])
@pytest.mark.parametrize("step", [0, 7, 40_000, 2**40 + 3])
def test_header_step_reads_the_step_after_any_frame_id(frame_id: str, step: int) -> None:
    for message in (VehicleState(), ElevatorCommand()):
        message.header.frame_id = frame_id
        message.header.stamp.sec, message.header.stamp.nanosec = 12, 345
        message.step = step
        assert header_step(serialize_message(message)) == step


def test_disturbance_in_force_is_the_newest_at_or_before_the_step() -> None:
    published = np.array([0, 100, 101, 150], dtype=np.int64)  # on change + keep-alive
    states = np.arange(-1, 160, dtype=np.int64)
    index, found = align_held(states, published)
    assert not found[0]  # step -1: nothing published yet
    expected = np.searchsorted(published, states[1:], side="right") - 1
    assert np.array_equal(index[1:], expected)
    assert found[1:].all()
    assert index[states == 100][0] == 1 and index[states == 149][0] == 2
