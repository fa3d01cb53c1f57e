"""fairsep_common.ros.provenance: graph owners (rclpy's placeholder is no owner) and held
messages judged again without blocking, on a real rclpy node."""

from __future__ import annotations

import os
import time
from collections.abc import Iterator
from types import SimpleNamespace
from typing import Any

import pytest
import rclpy
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node

from fairsep_common.integrity import UNNAMED, SourceGuard, Verdict
from fairsep_common.ros.provenance import HeldMessages, guard_message, publisher_owners

SIM = b"\x01" * 16
PLACEHOLDER = b"\x02" * 16


class _Graph:
    """A node stand-in whose graph lists one named and one not-yet-named publisher."""

    def get_publishers_info_by_topic(self, topic: str) -> list[Any]:
        return [
            SimpleNamespace(node_name="simulator", node_namespace="/", endpoint_gid=list(SIM)),
            SimpleNamespace(
                node_name="_NODE_NAME_UNKNOWN_",
                node_namespace="_NODE_NAMESPACE_UNKNOWN_",
                endpoint_gid=list(PLACEHOLDER),
            ),
        ]


def test_an_endpoint_under_rclpys_placeholder_name_has_no_owner_yet() -> None:
    owners = publisher_owners(_Graph(), "/fairsep/state")  # type: ignore[arg-type]
    assert owners == {SIM: "/simulator", PLACEHOLDER: UNNAMED}


@pytest.fixture
def node() -> Iterator[tuple[Node, SingleThreadedExecutor]]:
    context = Context()
    rclpy.init(context=context, domain_id=int(os.environ.get("ROS_DOMAIN_ID", "0")))
    created = Node("provenance_test", context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(created)
    try:
        yield created, executor
    finally:
        executor.remove_node(created)
        created.destroy_node()
        executor.shutdown(timeout_sec=1.0)
        rclpy.shutdown(context=context)


def test_pending_messages_are_held_and_replayed_in_order_once_the_graph_names_the_peer(
    node: tuple[Node, SingleThreadedExecutor],
) -> None:
    ros_node, executor = node
    graph: dict[bytes, str] = {SIM: UNNAMED}
    guard = SourceGuard("/fairsep/separation", "simulator", graph.get)
    used: list[int] = []
    logged: list[str] = []

    def callback(message: int, info: Any) -> None:
        check = guard_message(guard, info, logged.append, logged.append, held=held, message=message)
        if check.accepted:
            used.append(message)

    held = HeldMessages(ros_node, callback)
    started = time.monotonic()
    for sequence in range(1, 7):  # six latched phases, before the graph names the simulator
        callback(
            sequence, {"publisher_gid": {"data": SIM}, "publication_sequence_number": sequence}
        )
    assert time.monotonic() - started < 0.5  # judgement is held, nobody waits
    assert used == [] and len(held) == 6
    assert guard.pending <= 11  # each message once, plus one held one asked again per message
    executor.spin_once(timeout_sec=0.05)  # the retry timer: still unnamed
    assert used == [] and len(held) == 6
    graph[SIM] = "/simulator"
    deadline = time.monotonic() + 5.0
    while not used and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.05)
    assert used == [1, 2, 3, 4, 5, 6] and len(held) == 0
    assert guard.pairings == 1 and guard.foreign == guard.out_of_order == 0
    assert sum("holding" in line for line in logged) == 1


def test_without_held_messages_a_pending_message_is_dropped() -> None:
    guard = SourceGuard("/fairsep/state", "simulator", {SIM: UNNAMED}.get)
    info = {"publisher_gid": {"data": SIM}, "publication_sequence_number": 1}
    assert guard_message(guard, info, print, print).verdict is Verdict.PENDING
