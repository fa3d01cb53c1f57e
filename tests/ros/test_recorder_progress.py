"""The recorder's flow-control announcements, over real DDS (docs/ros.md, "Flow control").

A lockstep simulator that waits for the recorder sends no new states while it waits, so the
recorder must repeat its progress (every 0.1 s, not every poll round): a single lost
announcement would otherwise hold the loop until ``recorder_timeout_s``. A recorder that does
not record the state has nothing to announce and must not offer the topic at all: a simulator
that sees a publisher waits for it.
"""

from __future__ import annotations

import time
from pathlib import Path

import pytest
from rclpy.parameter import Parameter
from rclpy.serialization import serialize_message
from rosgraph_msgs.msg import Clock

from fairsep_bringup.recorder_node import PROGRESS_REPEAT_S, RecorderNode
from fairsep_common.ros.record_batch import RecordBatchPublisher
from fairsep_common.ros.topics import (
    RECORDER_PROGRESS_TOPIC,
    STATE_TOPIC,
    recorder_progress_qos,
    stream_qos,
)
from fairsep_msgs.msg import VehicleState
from ros_harness import RosTestEnv

pytestmark = pytest.mark.ros

STAMP = (1, 234_000_000)  # sim time of the one state published [s, ns]


def publishes_progress(recorder: RecorderNode) -> bool:
    """Whether the recorder's node offers the progress topic (its own graph entry, local)."""
    offered = recorder.get_publisher_names_and_types_by_node(recorder.get_name(), "/")
    return any(name == RECORDER_PROGRESS_TOPIC for name, _types in offered)


@pytest.mark.parametrize("stream_source", ["batch", "messages"])
def test_the_recorder_repeats_its_progress_while_no_new_state_comes(
    ros: RosTestEnv, tmp_path: Path, stream_source: str
) -> None:
    recorder = ros.adopt(
        RecorderNode(
            context=ros.context,
            parameter_overrides=[
                Parameter("output_dir", value=str(tmp_path / "bag")),
                Parameter("stream_source", value=stream_source),
            ],
        )
    )
    try:
        source = ros.node("simulator")  # the owner of the state (batches: only its are taken)
        heard: list[tuple[int, int]] = []
        source.create_subscription(
            Clock,
            RECORDER_PROGRESS_TOPIC,
            lambda message: heard.append((message.clock.sec, message.clock.nanosec)),
            recorder_progress_qos(),
        )
        state = VehicleState()
        state.header.stamp.sec, state.header.stamp.nanosec = STAMP
        if stream_source == "messages":
            state_pub = source.create_publisher(VehicleState, STATE_TOPIC, stream_qos())
            ros.wait_for_publisher_match(state_pub)  # the recorder discovered the topic
            state_pub.publish(state)
        else:
            batches = RecordBatchPublisher(source, (STATE_TOPIC,))
            ros.wait_for_publisher_match(batches.publisher)
            batches.flush()  # sees the recorder: keeps samples from now on
            stamp_ns = STAMP[0] * 1_000_000_000 + STAMP[1]
            batches.add(0, stamp_ns, time.time_ns(), serialize_message(state))
            batches.flush()
        ros.spin_until(lambda: bool(heard), what="the recorder's first progress")
        first = len(heard)
        quiet_s = 0.6  # no new state: ~60 poll rounds of 10 ms
        ros.spin_for(quiet_s)
        repeated = heard[first:]
        # Repeated every PROGRESS_REPEAT_S, not after every round (each one is a delivery to
        # the simulator's process).
        expected = quiet_s / PROGRESS_REPEAT_S
        assert expected - 2 <= len(repeated) <= expected + 2, heard
        assert set(heard) == {STAMP}
    finally:
        recorder.finish()


def test_a_recorder_that_does_not_record_the_state_offers_no_progress(
    ros: RosTestEnv, tmp_path: Path
) -> None:
    stateless = RecorderNode(
        context=ros.context,
        parameter_overrides=[
            Parameter("output_dir", value=str(tmp_path / "without_state")),
            Parameter("topics_regex", value="^/fairsep/elevator_cmd$"),
            Parameter("extra_topics", value=["/diagnostics"]),
        ],
    )
    try:
        assert not publishes_progress(stateless)
    finally:
        stateless.finish()
        stateless.destroy_node()
    recording = RecorderNode(
        context=ros.context,
        parameter_overrides=[Parameter("output_dir", value=str(tmp_path / "with_state"))],
    )
    try:
        assert publishes_progress(recording)
    finally:
        recording.finish()
        recording.destroy_node()
