"""Provenance on the record, over real DDS: the bag holds only the owners' loop messages.

- A forged GainSet (latched, from a node other than the controller) is kept out of
  ``/fairsep/gain_set``: written to ``/fairsep/record/foreign/gain_set`` and counted in the bag's
  ``fairsep.recorder.foreign``; the flight reader sees the genuine set only.
- A flood of forged states during a lockstep run: the bag's states are the simulator's, one per
  step; the flood is counted, and what counting it costs the recorder is bounded
  (FOREIGN_TAKES_PER_ROUND takes per poll round of the flooded topic); flat out, it costs the
  loop at most MAX_MISSED_SHARE of its steps.
- A record batch from a node that owns no loop topic is refused and its entries counted.
- A forged /clock (1e6 s) moves no log time: the recorder's sim time is the simulator's.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
import time
from pathlib import Path

import pytest
from builtin_interfaces.msg import Time
from mcap.reader import make_reader
from rclpy.parameter import Parameter
from rclpy.serialization import serialize_message
from rosgraph_msgs.msg import Clock

from fairsep_bringup.recorder_node import FOREIGN_TAKES_PER_ROUND, RecorderNode
from fairsep_common.bag.metadata import read_metadata
from fairsep_common.bag.reader import read_flight, recorder_foreign
from fairsep_common.ros.record_batch import RecordBatchPublisher
from fairsep_common.ros.topics import (
    CLOCK_TOPIC,
    ELEVATOR_COMMAND_TOPIC,
    GAIN_SET_TOPIC,
    SEPARATION_TOPIC,
    STATE_TOPIC,
    clock_qos,
    latched_qos,
    separation_qos,
)
from fairsep_msgs.msg import GainSet, SeparationEvent
from ros_harness import SCENARIO, RosTestEnv

pytestmark = pytest.mark.ros

LINEAR = "paper-3.2-linear-uncertain"
HERE = Path(__file__).resolve().parent
POLL_PERIOD_S = 0.01  # the recorder's default poll_period_s
#: The share of steps a flat-out flood of forged states may cost a lockstep run.
MAX_MISSED_SHARE = 0.05


def recorder(ros: RosTestEnv, bag: Path) -> RecorderNode:
    return ros.adopt(
        RecorderNode(
            context=ros.context,
            parameter_overrides=[
                Parameter("output_dir", value=str(bag)),
                Parameter("use_sim_time", value=True),
            ],
        )
    )


def test_a_forged_gain_set_is_kept_apart_and_counted(ros: RosTestEnv, tmp_path: Path) -> None:
    genuine = ros.node("controller").create_publisher(GainSet, GAIN_SET_TOPIC, latched_qos())
    forged = ros.node("intruder").create_publisher(GainSet, GAIN_SET_TOPIC, latched_qos())
    genuine.publish(GainSet(id="genuine", n_states=2, n_inputs=1))
    forged.publish(GainSet(id="forged", n_states=2, n_inputs=1))
    bag = tmp_path / "bag"
    node = recorder(ros, bag)
    ros.spin_until(
        lambda: node.received_total >= 1 and bool(node._foreign),
        timeout_s=20.0,
        what="the genuine gain set recorded and the forged one counted",
    )
    node.finish()
    foreign = recorder_foreign(read_metadata(bag)["custom_data"])
    assert foreign is not None and list(foreign) == [GAIN_SET_TOPIC]
    ((who, count),) = foreign[GAIN_SET_TOPIC].items()
    assert who.startswith("/intruder ") and count == 1
    counts = {
        e["topic_metadata"]["name"]: e["message_count"]
        for e in read_metadata(bag)["topics_with_message_count"]
    }
    assert counts[GAIN_SET_TOPIC] == 1 and counts["/fairsep/record/foreign/gain_set"] == 1


def test_a_batch_from_a_node_that_owns_nothing_is_refused(ros: RosTestEnv, tmp_path: Path) -> None:
    bag = tmp_path / "bag"
    node = recorder(ros, bag)
    batcher = RecordBatchPublisher(ros.node("intruder"), (STATE_TOPIC,))
    ros.spin_until(
        lambda: batcher.publisher.get_subscription_count() > 0, what="the recorder's batches"
    )
    batcher.flush()
    for step in range(5):
        batcher.add(0, step, time.time_ns(), b"\x00\x01\x00\x00" + bytes(100))
    batcher.flush()
    ros.spin_until(lambda: bool(node._foreign), timeout_s=20.0, what="the batch judged")
    node.finish()
    foreign = recorder_foreign(read_metadata(bag)["custom_data"])
    assert foreign is not None
    ((who, count),) = foreign[STATE_TOPIC].items()
    assert who.startswith("/intruder ") and count == 5
    assert node._recorded[STATE_TOPIC].received == 0


def test_a_flood_of_forged_states_never_reaches_the_bag_and_costs_a_bounded_share(
    tmp_path: Path, gains_file: Path
) -> None:
    duration_s = 6.0
    flood = subprocess.Popen(
        [sys.executable, str(HERE / "flood_peer.py"), "4.0", STATE_TOPIC],  # flat out
        stdout=subprocess.PIPE,
        text=True,
    )
    try:
        assert flood.stdout is not None and flood.stdout.readline().strip() == "WAITING"
        argv = [
            str(SCENARIO), "--scenario", LINEAR, "--duration-s", str(duration_s),
            "--separation-time-s", "3", "--runs-dir", str(tmp_path), "--gains",
            str(gains_file), "--layout", "composed", "--progress-period-s", "1",
        ]  # fmt: skip
        run = subprocess.run(
            argv,
            capture_output=True,
            text=True,
            timeout=300,
            check=False,
        )
        sent_line = flood.communicate(timeout=60)[0]
    finally:
        flood.kill()
        flood.wait()
    assert "SENT" in sent_line, sent_line
    (run_dir,) = tmp_path.iterdir()
    log = read_flight(run_dir / "bag")
    assert log.state_step.tolist() == list(range(int(duration_s * 1000) + 1))  # the simulator's
    foreign = recorder_foreign(read_metadata(run_dir / "bag")["custom_data"])
    assert foreign is not None and sum(foreign.get(STATE_TOPIC, {}).values()) > 0, foreign
    recorder_log = (run_dir / "logs" / "recorder.log").read_text()
    taken = int(re.findall(r"(\d+) taken to count them", recorder_log)[0])
    stamps = [float(t) for t in re.findall(r"^\[\w+\] \[([0-9.]+)\]", recorder_log, re.M)]
    rounds = (stamps[-1] - stamps[0]) / POLL_PERIOD_S + 10  # at most one per poll period
    report = re.search(r"SENT (\d+) FAILED (\d+)", sent_line)
    assert report is not None, sent_line
    sent, failed = int(report[1]), int(report[2])
    print(f"flood: {sent} forged states sent, {failed} publishes failed; {taken} taken")
    # The bound: the recorder takes at most FOREIGN_TAKES_PER_ROUND messages per round from
    # the flooded topic (the rest is dropped by the middleware and counted from sequence
    # numbers), whatever the flood's rate.
    assert taken <= FOREIGN_TAKES_PER_ROUND * rounds, (taken, rounds)
    assert sum(foreign[STATE_TOPIC].values()) >= taken // 2  # counted, not only taken
    assert sent > 0
    assert run.returncode in (0, 1), run.stdout[-2000:] + run.stderr[-2000:]
    # Flat out, the flood is faster than the guaranteed rate (docs/ros.md "Floods"): steps may
    # be missed, a bounded share of them (measured 0.03-0.8 %; a 10-deep reader missed 12 %).
    loop = json.loads((run_dir / "summary.json").read_text())["loop"]
    print(f"missed {loop['missed_steps']} of {int(duration_s * 1000)} steps")
    assert loop["missed_steps"] <= MAX_MISSED_SHARE * duration_s * 1000, loop


def test_batched_samples_sent_before_the_recorder_listened_are_counted_unseen(
    ros: RosTestEnv, tmp_path: Path
) -> None:
    """A (re)started controller answers states before the recorder matched its batch writer:
    the first batch's ``topic_first`` says how many of its commands the bag never got."""
    batches = RecordBatchPublisher(ros.node("controller"), (ELEVATOR_COMMAND_TOPIC,))
    for step in range(101):  # no recorder yet: dropped, but counted
        batches.add(0, step, time.time_ns(), b"\x00\x01\x00\x00" + bytes(48))
    batches.flush()
    bag = tmp_path / "bag"
    node = recorder(ros, bag)
    ros.wait_for_publisher_match(batches.publisher)
    batches.flush()  # a recorder listens: samples are kept from now on
    for step in range(101, 111):
        batches.add(0, step, time.time_ns(), b"\x00\x01\x00\x00" + bytes(48))
    batches.flush()
    ros.spin_until(lambda: node.received_total >= 10, what="the recorded commands")
    node.finish()
    custom = read_metadata(bag)["custom_data"]
    assert custom["fairsep.recorder.unseen"] == f"{ELEVATOR_COMMAND_TOPIC}=101"


def test_a_forged_clock_moves_no_log_time_and_is_counted(ros: RosTestEnv, tmp_path: Path) -> None:
    """Forged /clock jumps (1e6 s) once made a bag whose metadata said it lasted 1e6 s: the
    recorder's sim time comes from the simulator's batches only."""
    bag = tmp_path / "bag"
    node = recorder(ros, bag)
    forged = ros.node("intruder").create_publisher(Clock, CLOCK_TOPIC, clock_qos())
    simulator = ros.node("simulator")
    batches = RecordBatchPublisher(simulator, (CLOCK_TOPIC,))
    separation = simulator.create_publisher(SeparationEvent, SEPARATION_TOPIC, separation_qos())
    ros.wait_for_publisher_match(batches.publisher)
    ros.wait_for_publisher_match(separation)
    ros.spin_until(lambda: node._foreign_present == {CLOCK_TOPIC}, timeout_s=20.0, what="seen")
    ros.wait_for_publisher_match(forged, count=1)
    batches.flush()
    for step in range(20):
        forged.publish(Clock(clock=Time(sec=1_000_000 + step)))
        clock = Clock(clock=Time(sec=0, nanosec=step * 1_000_000))
        batches.add(0, step * 1_000_000, time.time_ns(), serialize_message(clock))
        if step == 10:
            separation.publish(SeparationEvent(phase=1))
        ros.spin_for(0.005)
    batches.flush()
    ros.spin_until(
        lambda: node._recorded[CLOCK_TOPIC].received == 20 and bool(node._foreign),
        timeout_s=20.0,
        what="the genuine clock recorded and the forged one counted",
    )
    node.finish()
    info = read_metadata(bag)
    assert info["duration"]["nanoseconds"] < 1_000_000_000  # 19 ms of sim time, not 1e6 s
    foreign = recorder_foreign(info["custom_data"])
    assert foreign is not None and sum(foreign[CLOCK_TOPIC].values()) == 20
    (mcap_path,) = bag.glob("*.mcap")
    with mcap_path.open("rb") as stream:
        times = {
            channel.topic: message.log_time
            for _schema, channel, message in make_reader(stream).iter_messages()
        }
    assert 9_000_000 <= times[SEPARATION_TOPIC] <= 11_000_000  # dated by the genuine /clock
