"""Peer process for round-trip tests: echoes every fairsep message type back unchanged.

Subscribes to ``/fairsep_test/<Type>/ping`` and republishes each message on
``/fairsep_test/<Type>/pong``. Prints ``READY`` once its pong publishers have matched the
tester's subscriptions.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from fairsep_common.ros.topics import stream_qos
from message_samples import ALL_MESSAGE_TYPES


class EchoPeer(Node):
    """Echo node: one ping subscription and one pong publisher per message type."""

    def __init__(self) -> None:
        super().__init__("fairsep_echo_peer")
        self._keep: list[Any] = []
        self.pong_publishers: list[Any] = []
        for message_type in ALL_MESSAGE_TYPES:
            name = message_type.__name__
            publisher = self.create_publisher(
                message_type, f"/fairsep_test/{name}/pong", stream_qos()
            )
            self._keep.append(publisher)
            self.pong_publishers.append(publisher)
            self._keep.append(
                self.create_subscription(
                    message_type,
                    f"/fairsep_test/{name}/ping",
                    publisher.publish,
                    stream_qos(),
                )
            )


def main() -> None:
    """Run the echo peer until terminated."""
    rclpy.init()
    node = EchoPeer()
    # READY only once every pong publisher has matched the tester's subscription (writer-side
    # matching, not just graph discovery): an echo sent earlier would be lost.
    while not all(p.get_subscription_count() >= 1 for p in node.pong_publishers):
        rclpy.spin_once(node, timeout_sec=0.05)
    print("READY", flush=True)
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == "__main__":
    main()
