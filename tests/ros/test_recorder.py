"""The recorder node over real DDS: what it records, the readers that open it, SIGKILL recovery."""

from __future__ import annotations

import array
import dataclasses
import os
import re
import signal
import subprocess
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from mcap.reader import make_reader
from mcap.records import Message
from mcap.stream_reader import StreamReader
from mcap_ros2.decoder import DecoderFactory
from rclpy.duration import Duration
from rclpy.publisher import Publisher
from rclpy.serialization import deserialize_message
from rosbags.highlevel import AnyReader
from rosbags.rosbag2 import Reader as Rosbag2Reader
from rosbags.typesys import Stores, get_typestore
from rosgraph_msgs.msg import Clock
from std_msgs.msg import String

from fairsep_common.bag.metadata import METADATA_FILE, find_mcap_file, read_metadata
from fairsep_common.bag.reader import format_summary, read_flight, summarise
from fairsep_common.bag.recovery import recover_bag
from fairsep_common.ros.topics import (
    CLOCK_TOPIC,
    DIAGNOSTICS_TOPIC,
    GAIN_SET_TOPIC,
    RECORDER_PROGRESS_TOPIC,
    SEPARATION_TOPIC,
    STATE_TOPIC,
    clock_qos,
    latched_qos,
    recorder_progress_qos,
    separation_qos,
    stream_qos,
)
from fairsep_msgs.msg import GainSet, SeparationEvent, VehicleState
from message_samples import sample
from ros_harness import Peer, RosTestEnv, peer_process

LATE_TOPIC = "/fairsep/test_late_topic"
#: Test publishers keep everything until acknowledged, so a slow recorder cannot be outrun.
DEEP = 5000


#: The per-message path, with no loop topic owners: the stand-in publishers here are recorded.
PER_MESSAGE = ("stream_source:=messages", "simulator_node:=''", "controller_node:=''")


def recorder_argv(bag: Path, *parameters: str) -> list[str]:
    argv = ["-m", "fairsep_bringup.recorder_node", "--ros-args", "-p", f"output_dir:={bag}"]
    parameters = (*PER_MESSAGE, *parameters)
    for parameter in parameters:
        argv += ["-p", parameter]
    return argv


@pytest.fixture(autouse=True)
def plain_log_lines(monkeypatch: pytest.MonkeyPatch) -> None:
    """The recorder's log lines without severity/time prefixes (peers inherit os.environ)."""
    monkeypatch.setenv("RCUTILS_CONSOLE_OUTPUT_FORMAT", "{message}")


def plain(value: Any) -> Any:
    """A message from rclpy, rosbags or mcap-ros2-support as nested dicts/lists, for equality."""
    if isinstance(value, bytes) and len(value) == 1:
        return value[0]  # a ROS ``byte``: bytes in rclpy, int elsewhere
    if isinstance(value, bool | int | float | str | bytes):
        return value
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, list | tuple | array.array):
        return [plain(item) for item in value]
    if hasattr(value, "get_fields_and_field_types"):
        return {name: plain(getattr(value, name)) for name in value.get_fields_and_field_types()}
    if dataclasses.is_dataclass(value):
        return {
            f.name: plain(getattr(value, f.name))
            for f in dataclasses.fields(value)
            if f.name != "__msgtype__" and not f.name.isupper()  # rosbags lists constants
        }
    if hasattr(value, "__slots__"):
        return {name: plain(getattr(value, name)) for name in value.__slots__}
    raise TypeError(f"cannot compare {type(value)}")


def finish(recorder: Peer, *, sig: int = signal.SIGTERM, timeout_s: float = 30.0) -> list[str]:
    """Stop the recorder with ``sig``; return the rest of its output lines."""
    recorder.process.send_signal(sig)
    try:
        rest, _ = recorder.process.communicate(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        recorder.process.kill()
        rest, _ = recorder.process.communicate()
    return rest.splitlines()


def counts_from(lines: Sequence[str]) -> dict[str, dict[str, int]]:
    """``{topic or 'total': {received, written, lost, missed}}`` from the summary lines."""
    found: dict[str, dict[str, int]] = {}
    for line in lines:
        match = re.match(r"^(\S+): (received=\d+ written=\d+ lost=\d+ missed=\d+)", line)
        if match:
            found[match[1]] = {k: int(v) for k, v in re.findall(r"(\w+)=(\d+)", match[2])}
    return found


def wait_matched(recorder: Peer, topics: Sequence[str]) -> None:
    """Wait until the recorder logs ``matched <topic>`` for each topic (its side of the match).

    A best-effort reader drops what a writer sends before the reader's side has matched the
    writer (no repair), so the publishers' own match count is not enough before publishing.
    """
    pending = set(topics)
    while pending:
        line = recorder.wait_for_line("matched ", timeout_s=20.0)
        pending.discard(line.split()[1])


def subscriptions_of(
    ros: RosTestEnv, node: Any, topic: str, timeout_s: float = 10.0
) -> list[tuple[str, str]]:
    """(node name, reliability) of every subscription on ``topic``, once every owner is named.

    DDS discovers an endpoint before the node-name mapping (ros_discovery_info) reaches the
    graph cache; until then its node reads ``_NODE_NAME_UNKNOWN_``. Waits up to ``timeout_s``.
    """
    deadline = time.monotonic() + timeout_s
    while True:
        found = [
            (info.node_name, info.qos_profile.reliability.name)
            for info in node.get_subscriptions_info_by_topic(topic)
        ]
        if all(name != "_NODE_NAME_UNKNOWN_" for name, _ in found) or time.monotonic() > deadline:
            return found
        ros.spin_for(0.05)


def wait_acked(publishers: Sequence[Publisher[Any]]) -> None:
    for publisher in publishers:
        assert publisher.wait_for_all_acked(Duration(seconds=20)), publisher.topic_name


def stream_payloads(path: Path, topic: str) -> list[bytes]:
    """Payloads of ``topic`` readable from an MCAP file that may still be written or cut off."""
    channels: dict[int, str] = {}
    payloads: list[bytes] = []
    try:
        with path.open("rb") as stream:
            for record in StreamReader(stream, validate_crcs=True).records:
                if type(record).__name__ == "Channel":
                    channels[record.id] = record.topic  # type: ignore[attr-defined]
                elif isinstance(record, Message) and channels.get(record.channel_id) == topic:
                    payloads.append(record.data)
    except Exception:
        pass  # the end of what has reached the file so far
    return payloads


def read_with_rosbags(bag: Path) -> dict[str, list[Any]]:
    """Decode with rosbags; the fairsep types are registered from the bag's own schemas."""
    store = get_typestore(Stores.ROS2_KILTED)
    assert "fairsep_msgs/msg/VehicleState" not in store.types
    decoded: dict[str, list[Any]] = {}
    with AnyReader([bag], default_typestore=store) as reader:
        for connection, _, raw in reader.messages():
            message = reader.deserialize(raw, connection.msgtype)
            decoded.setdefault(connection.topic, []).append(plain(message))
    return decoded


def read_with_mcap(bag: Path) -> dict[str, list[Any]]:
    """Decode with mcap + mcap-ros2-support, purely from the schemas stored in the file."""
    decoded: dict[str, list[Any]] = {}
    with find_mcap_file(bag).open("rb") as stream:
        reader = make_reader(stream, decoder_factories=[DecoderFactory()])
        for _, channel, _, message in reader.iter_decoded_messages(log_time_order=False):
            decoded.setdefault(channel.topic, []).append(plain(message))
    return decoded


def test_records_known_latched_and_discovered_topics(ros: RosTestEnv, tmp_path: Path) -> None:
    """Every message of every topic, read back by two readers. Reliable streams, so the exact
    counts do not rest on best-effort timing (``wait_acked`` below then means received)."""
    node = ros.node("recorder_test_publisher")
    # Latched history that exists before the recorder starts.
    separation = node.create_publisher(SeparationEvent, SEPARATION_TOPIC, separation_qos())
    phases = []
    for phase in range(6):
        event = sample(SeparationEvent, salt=phase)
        event.phase = phase
        phases.append(event)
        separation.publish(event)
    gain_set = node.create_publisher(GainSet, GAIN_SET_TOPIC, latched_qos())
    gain_sets = [sample(GainSet, salt=k) for k in range(2)]
    for message in gain_sets:
        gain_set.publish(message)  # depth 1: only the second is latched
    state = node.create_publisher(VehicleState, STATE_TOPIC, stream_qos(DEEP))
    clock = node.create_publisher(Clock, CLOCK_TOPIC, clock_qos())
    diagnostics = node.create_publisher(DiagnosticArray, DIAGNOSTICS_TOPIC, stream_qos(DEEP))

    bag = tmp_path / "bag"
    with peer_process(recorder_argv(bag, "stream_reliability:=reliable"), "recorder") as recorder:
        recorder.wait_for_line("recording to", timeout_s=20.0)
        for publisher in (state, clock, diagnostics, separation, gain_set):
            ros.wait_for_publisher_match(publisher, timeout_s=20.0)
        # A topic that appears only after the recorder started: found by polling the graph.
        late = node.create_publisher(String, LATE_TOPIC, stream_qos(DEEP))
        ros.wait_for_publisher_match(late, timeout_s=20.0)

        states = [sample(VehicleState, salt=k) for k in range(400)]
        for k, message in enumerate(states):
            message.step = k
            state.publish(message)
            if k % 20 == 0:
                clock.publish(Clock(clock=message.header.stamp))
        lates = [String(data=f"late {k}") for k in range(5)]
        for message in lates:
            late.publish(message)
        arrays = [
            DiagnosticArray(
                status=[
                    DiagnosticStatus(
                        level=DiagnosticStatus.WARN,
                        name=f"fairsep {k}",
                        values=[KeyValue(key="k", value=str(k))],
                    )
                ]
            )
            for k in range(3)
        ]
        for message in arrays:
            diagnostics.publish(message)
        wait_acked([state, clock, diagnostics, late, separation, gain_set])
        lines = finish(recorder)
        assert recorder.process.returncode == 0, "\n".join(lines)

    counts = counts_from(lines)
    expected = {
        STATE_TOPIC: 400,
        CLOCK_TOPIC: 20,
        DIAGNOSTICS_TOPIC: 3,
        SEPARATION_TOPIC: 6,
        GAIN_SET_TOPIC: 1,
        LATE_TOPIC: 5,
    }
    for topic, count in expected.items():
        assert counts[topic] == {"received": count, "written": count, "lost": 0, "missed": 0}
    assert counts["total"]["received"] == counts["total"]["written"] == sum(expected.values())
    assert counts["total"]["lost"] == 0

    sent = {
        STATE_TOPIC: [plain(m) for m in states],
        SEPARATION_TOPIC: [plain(m) for m in phases],
        GAIN_SET_TOPIC: [plain(gain_sets[1])],
        LATE_TOPIC: [plain(m) for m in lates],
        DIAGNOSTICS_TOPIC: [plain(m) for m in arrays],
    }
    for reader in (read_with_rosbags, read_with_mcap):
        decoded = reader(bag)
        for topic, messages in sent.items():
            assert decoded[topic] == messages, (reader.__name__, topic)
        assert len(decoded[CLOCK_TOPIC]) == 20

    info = read_metadata(bag)
    assert info["version"] == 9 and info["storage_identifier"] == "mcap"
    assert info["message_count"] == sum(expected.values())
    by_topic = {t["topic_metadata"]["name"]: t for t in info["topics_with_message_count"]}
    for topic, count in expected.items():
        assert by_topic[topic]["message_count"] == count
        assert by_topic[topic]["topic_metadata"]["type_description_hash"].startswith("RIHS01_")
    assert by_topic[STATE_TOPIC]["topic_metadata"]["type"] == "fairsep_msgs/msg/VehicleState"
    offered = by_topic[SEPARATION_TOPIC]["topic_metadata"]["offered_qos_profiles"]
    assert [q["durability"] for q in offered] == ["transient_local"]  # the publisher's QoS
    with Rosbag2Reader(bag) as rosbag2_reader:  # rosbags' own metadata.yaml parser
        assert rosbag2_reader.message_count == sum(expected.values())


def test_sigkilled_recorder_leaves_a_recoverable_bag(ros: RosTestEnv, tmp_path: Path) -> None:
    node = ros.node("recorder_kill_publisher")
    state = node.create_publisher(VehicleState, STATE_TOPIC, stream_qos(DEEP))
    bag = tmp_path / "bag"
    # Reliable streams: the bursts below (1,000 states at once) would overrun a best-effort
    # reader's shared-memory queue (512 samples), and the test is about the recovered prefix.
    argv = recorder_argv(
        bag, "chunk_size_bytes:=8192", "flush_period_s:=0.2", "stream_reliability:=reliable"
    )
    states = [sample(VehicleState, salt=k) for k in range(2000)]
    for k, message in enumerate(states):
        message.step = k
    with peer_process(argv, "recorder") as recorder:
        recorder.wait_for_line("recording to", timeout_s=20.0)
        ros.wait_for_publisher_match(state, timeout_s=20.0)
        wait_matched(recorder, [STATE_TOPIC])
        for message in states[:1000]:
            state.publish(message)
        mcap_path = bag / f"{bag.name}_0.mcap"
        ros.spin_until(
            lambda: len(stream_payloads(mcap_path, STATE_TOPIC)) >= 1000,
            timeout_s=20.0,
            what="the first 1000 states flushed to the recorder's file",
        )
        for message in states[1000:1500]:
            state.publish(message)
        ros.spin_until(
            lambda: len(stream_payloads(mcap_path, STATE_TOPIC)) >= 1200,
            timeout_s=20.0,
            what="chunks of the second batch flushed",
        )
        for k, message in enumerate(states[1500:]):
            state.publish(message)
            if k == 250:
                recorder.process.send_signal(signal.SIGKILL)  # mid-stream, nothing finished
        assert recorder.process.wait(timeout=10) == -signal.SIGKILL

    assert not (bag / METADATA_FILE).exists()
    report = recover_bag(bag)
    assert report.rewritten and not report.was_complete
    recovered = [
        deserialize_message(data, VehicleState) for data in stream_payloads(mcap_path, STATE_TOPIC)
    ]
    assert 1200 <= len(recovered) <= 2000
    assert recovered == states[: len(recovered)]  # an exact prefix of what was published
    assert report.message_counts == {STATE_TOPIC: len(recovered)}
    # Readers that order by log time may swap messages received in the same nanosecond.
    expected = [plain(m) for m in recovered]
    for reader in (read_with_rosbags, read_with_mcap):
        assert sorted(reader(bag)[STATE_TOPIC], key=lambda m: m["step"]) == expected
    assert read_metadata(bag)["message_count"] == len(recovered)


def test_refuses_an_existing_non_empty_output_dir(tmp_path: Path) -> None:
    (tmp_path / "earlier_run.mcap").write_bytes(b"precious")
    with peer_process(recorder_argv(tmp_path), "recorder") as recorder:
        output, _ = recorder.process.communicate(timeout=30)
    assert recorder.process.returncode == 2
    assert "not empty" in output
    assert os.listdir(tmp_path) == ["earlier_run.mcap"]


def test_sim_time_stamps_messages_with_the_latest_clock(ros: RosTestEnv, tmp_path: Path) -> None:
    """With use_sim_time, log_time is the sim time of the last /clock received before.

    Reliable streams: an acknowledged sample is in the recorder's reader, so each /clock is
    there before the states published after it, and everything is there before SIGTERM. With
    best-effort readers (the default) ``wait_acked`` returns at once and orders nothing: in CI
    (fresh clone of 98806cf) the second /clock was missing from the bag.
    """
    node = ros.node("recorder_sim_time_publisher")
    clock = node.create_publisher(Clock, CLOCK_TOPIC, clock_qos())
    state = node.create_publisher(VehicleState, STATE_TOPIC, stream_qos(DEEP))
    bag = tmp_path / "bag"
    argv = recorder_argv(bag, "use_sim_time:=true", "stream_reliability:=reliable")
    with peer_process(argv, "recorder") as recorder:
        recorder.wait_for_line("recording to", timeout_s=20.0)
        for publisher in (clock, state):
            ros.wait_for_publisher_match(publisher, timeout_s=20.0)
        wait_matched(recorder, [CLOCK_TOPIC, STATE_TOPIC])
        for seconds in (5, 7):
            clock.publish(Clock(clock=Time(sec=seconds, nanosec=250)))
            wait_acked([clock])  # reliable: acknowledged = in the recorder's reader
            for k in range(10):
                state.publish(VehicleState(step=k))
            wait_acked([state])
        lines = finish(recorder)
        assert recorder.process.returncode == 0, "\n".join(lines)
    with find_mcap_file(bag).open("rb") as stream:
        reader = make_reader(stream)
        stamps = [
            (channel.topic, message.log_time)
            for _, channel, message in reader.iter_messages(log_time_order=False)
        ]
    first, second = 5_000_000_250, 7_000_000_250
    assert [t for topic, t in stamps if topic == CLOCK_TOPIC] == [first, second]
    assert [t for topic, t in stamps if topic == STATE_TOPIC] == [first] * 10 + [second] * 10


def test_streams_are_recorded_best_effort_and_what_was_never_received_is_counted(
    ros: RosTestEnv, tmp_path: Path
) -> None:
    """Volatile streams: best-effort subscriptions (latched topics stay reliable); samples
    published but never received show as ``unseen`` in the log, the bag and the summary."""
    node = ros.node("recorder_best_effort_publisher")
    state = node.create_publisher(VehicleState, STATE_TOPIC, stream_qos(DEEP))  # reliable
    separation = node.create_publisher(SeparationEvent, SEPARATION_TOPIC, separation_qos())
    separation.publish(SeparationEvent(phase=0))
    for k in range(7):  # before the recorder exists: published, never received
        state.publish(VehicleState(step=k))
    bag = tmp_path / "bag"
    argv = recorder_argv(bag, "use_sim_time:=true", "extra_topics:=['/diagnostics']")
    with peer_process(argv, "recorder") as recorder:
        recorder.wait_for_line("recording to", timeout_s=20.0)
        for publisher in (state, separation):
            ros.wait_for_publisher_match(publisher, timeout_s=20.0)
        wait_matched(recorder, [STATE_TOPIC, SEPARATION_TOPIC])
        qos = {
            topic: subscriptions_of(ros, node, topic) for topic in (STATE_TOPIC, SEPARATION_TOPIC)
        }
        sent = []
        for k in range(7, 307):
            message = VehicleState(step=k)
            message.header.stamp = Time(sec=k // 1000, nanosec=(k % 1000) * 1_000_000)
            sent.append(message)
            state.publish(message)
            if k % 50 == 0:
                ros.spin_for(0.02)  # a reader that keeps up (its shared-memory queue is finite)
        # Stopped only once it announces the last state (its flow-control progress): a fixed
        # wait before SIGTERM would race the best-effort delivery on a busy host.
        announced: list[int] = []
        node.create_subscription(
            Clock,
            RECORDER_PROGRESS_TOPIC,
            lambda m: announced.append(m.clock.sec * 1_000_000_000 + m.clock.nanosec),
            recorder_progress_qos(),
        )
        ros.spin_until(
            lambda: bool(announced) and announced[-1] == 306_000_000,
            timeout_s=20.0,
            what="the recorder's progress at the last state",
        )
        lines = finish(recorder)
        assert recorder.process.returncode == 0, "\n".join(lines)
    assert qos[STATE_TOPIC] == [("_recorder_subscriptions", "BEST_EFFORT")]
    assert qos[SEPARATION_TOPIC] == [("_recorder_subscriptions", "RELIABLE")]
    state_line = next(line for line in lines if line.startswith(f"{STATE_TOPIC}: received="))
    assert "received=300 written=300 lost=0 missed=0 unseen=7" in state_line
    assert any(line.startswith("total: ") and "unseen=7" in line for line in lines)
    custom = read_metadata(bag)["custom_data"]
    assert custom["fairsep.recorder.unseen"] == f"{STATE_TOPIC}=7"
    assert custom["fairsep.recorder.stream_reliability"] == "best_effort"
    log = read_flight(bag)
    assert log.state_step.tolist() == list(range(7, 307))
    assert log.recorder_unseen == {STATE_TOPIC: 7}
    summary = summarise(log)
    assert summary["recorder_unseen"] == {STATE_TOPIC: 7}
    assert summary["recorder_stream_reliability"] == "best_effort"
    assert (
        f"NOT RECORDED: 7 published message(s) the recorder never received (best_effort"
        f" streams): {STATE_TOPIC} 7" in format_summary(summary)
    )
    # Without /clock recorded, log_time is the sim time of the latest state (its stamp).
    with find_mcap_file(bag).open("rb") as stream:
        log_times = [
            message.log_time
            for _, channel, message in make_reader(stream).iter_messages(log_time_order=False)
            if channel.topic == STATE_TOPIC
        ]
    assert log_times == [k * 1_000_000 for k in range(7, 307)]


def test_streams_can_be_recorded_reliable(ros: RosTestEnv, tmp_path: Path) -> None:
    """``stream_reliability:=reliable`` subscribes the streams reliable; a bad value: exit 2."""
    node = ros.node("recorder_reliable_publisher")
    state = node.create_publisher(VehicleState, STATE_TOPIC, stream_qos(DEEP))
    bag = tmp_path / "bag"
    with peer_process(recorder_argv(bag, "stream_reliability:=reliable"), "recorder") as recorder:
        recorder.wait_for_line("recording to", timeout_s=20.0)
        ros.wait_for_publisher_match(state, timeout_s=20.0)
        for k in range(500):
            state.publish(VehicleState(step=k))
        wait_acked([state])  # reliable: acknowledged = received
        lines = finish(recorder)
        assert recorder.process.returncode == 0, "\n".join(lines)
    assert any(
        line.startswith(f"subscribed {STATE_TOPIC} ") and " reliable volatile keep_all" in line
        for line in lines
    )
    assert counts_from(lines)[STATE_TOPIC] == {
        "received": 500,
        "written": 500,
        "lost": 0,
        "missed": 0,
    }
    assert read_metadata(bag)["custom_data"]["fairsep.recorder.stream_reliability"] == "reliable"
    with peer_process(
        recorder_argv(tmp_path / "bad", "stream_reliability:=sometimes"), "recorder"
    ) as bad:
        output, _ = bad.process.communicate(timeout=30)
    assert bad.process.returncode == 2, output
    assert "stream_reliability 'sometimes'" in output


def test_with_sim_time_the_recorder_has_one_clock_reader(ros: RosTestEnv, tmp_path: Path) -> None:
    """Only the recording subscription reads /clock: the helper nodes' time sources (which the
    process-wide ``use_sim_time:=true`` turns on) would be two more readers per tick."""
    node = ros.node("recorder_clock_readers_probe")
    clock = node.create_publisher(Clock, CLOCK_TOPIC, clock_qos())
    with peer_process(recorder_argv(tmp_path / "bag", "use_sim_time:=true"), "recorder") as rec:
        rec.wait_for_line("recording to", timeout_s=20.0)
        ros.wait_for_publisher_match(clock, timeout_s=20.0)
        ros.spin_for(1.0)  # let every endpoint of the recorder's process be discovered
        readers = subscriptions_of(ros, node, CLOCK_TOPIC)
        lines = finish(rec)
        assert rec.process.returncode == 0, "\n".join(lines)
    assert readers == [("_recorder_subscriptions", "BEST_EFFORT")]
