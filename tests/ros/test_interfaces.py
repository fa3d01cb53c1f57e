"""fairsep_msgs over real DDS between separate OS processes, and the latched separation topic."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import pytest

from fairsep_common.ros.topics import SEPARATION_TOPIC, separation_qos, stream_qos
from fairsep_msgs.msg import SeparationEvent
from message_samples import ALL_MESSAGE_TYPES, sample
from ros_harness import REPO_ROOT, RosTestEnv, peer_process

PEERS = Path(__file__).resolve().parent / "peers"
MSG_DIR = REPO_ROOT / "ros2_ws" / "src" / "fairsep_msgs" / "msg"


def test_sample_values_differ_from_defaults() -> None:
    """The round-trip test is only meaningful if every sampled field differs from its default."""
    for message_type in ALL_MESSAGE_TYPES:
        populated, default = sample(message_type), message_type()
        for name in message_type.get_fields_and_field_types():
            assert getattr(populated, name) != getattr(default, name), (message_type, name)
        assert sample(message_type, salt=1) != populated


def test_every_message_type_round_trips_between_processes(ros: RosTestEnv) -> None:
    node = ros.node("round_trip_tester")
    received: dict[str, list[Any]] = {t.__name__: [] for t in ALL_MESSAGE_TYPES}
    publishers = {}
    subscriptions = {}
    for message_type in ALL_MESSAGE_TYPES:
        name = message_type.__name__
        publishers[name] = node.create_publisher(
            message_type, f"/fairsep_test/{name}/ping", stream_qos()
        )
        subscriptions[name] = node.create_subscription(
            message_type, f"/fairsep_test/{name}/pong", received[name].append, stream_qos()
        )
    with peer_process([str(PEERS / "echo_peer.py")], "echo peer") as peer:
        peer.wait_for_line("READY", timeout_s=20.0)
        for name, publisher in publishers.items():
            ros.wait_for_publisher_match(publisher)
            ros.wait_for_subscription_match(node, subscriptions[name])
        sent = {t.__name__: [sample(t, salt) for salt in range(3)] for t in ALL_MESSAGE_TYPES}
        for name, messages in sent.items():
            for message in messages:
                publishers[name].publish(message)
        ros.spin_until(lambda: all(len(received[n]) == 3 for n in sent), what="all echoed messages")
    for name, messages in sent.items():
        assert received[name] == messages, name


def test_latched_separation_event_reaches_late_subscriber(ros: RosTestEnv) -> None:
    with peer_process([str(PEERS / "latched_publisher_peer.py")], "latched peer") as peer:
        count = int(peer.wait_for_line("PUBLISHED", timeout_s=20.0).split()[1])
        node = ros.node("late_subscriber")
        events: list[SeparationEvent] = []
        subscription = node.create_subscription(
            SeparationEvent, SEPARATION_TOPIC, events.append, separation_qos()
        )
        ros.wait_for_subscription_match(node, subscription)
        ros.spin_until(lambda: len(events) >= count, what=f"{count} latched separation events")
    assert [e.phase for e in events] == [
        SeparationEvent.ARMED,
        SeparationEvent.BOLT_FIRED,
        SeparationEvent.FORWARD_PUSH,
        SeparationEvent.CLEAR_OF_BODY,
        SeparationEvent.SAFE_DISTANCE,
        SeparationEvent.LATERAL_PUSH_DONE,
    ]
    assert events[3].relative_position_x == pytest.approx(1.5)


def test_volatile_subscriber_misses_latched_history(ros: RosTestEnv) -> None:
    """Control for the test above: without transient-local the late joiner gets nothing."""
    with peer_process([str(PEERS / "latched_publisher_peer.py")], "latched peer") as peer:
        peer.wait_for_line("PUBLISHED", timeout_s=20.0)
        node = ros.node("late_volatile_subscriber")
        events: list[SeparationEvent] = []
        subscription = node.create_subscription(
            SeparationEvent, SEPARATION_TOPIC, events.append, stream_qos()
        )
        ros.wait_for_subscription_match(node, subscription)
        ros.spin_for(1.0)
    assert events == []


FIELD_LINE = re.compile(
    r"^(?P<type>[A-Za-z0-9_/\[\]<=]+)\s+(?P<name>[A-Za-z_0-9]+)\s*(?P<rest>.*)$"
)


@pytest.mark.parametrize("msg_file", sorted(MSG_DIR.glob("*.msg")), ids=lambda p: p.stem)
def test_every_field_has_a_comment(msg_file: Path) -> None:
    """Every field (not constants) documents its meaning and unit in a trailing comment."""
    for line in msg_file.read_text().splitlines():
        stripped = line.strip()
        if not stripped or stripped.startswith("#"):
            continue
        match = FIELD_LINE.match(stripped)
        assert match, f"{msg_file.name}: cannot parse {line!r}"
        if match["rest"].startswith("="):
            continue  # a constant: its name is its documentation
        assert "#" in match["rest"], f"{msg_file.name}: field {match['name']} has no comment"
