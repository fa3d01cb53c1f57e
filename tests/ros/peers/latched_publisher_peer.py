"""Peer process: publishes every separation phase on the latched topic, then idles.

Prints ``PUBLISHED <n>`` after the last publish; the test subscribes only after that line.
"""

from __future__ import annotations

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node

from fairsep_common.ros.topics import SEPARATION_TOPIC, separation_qos
from fairsep_msgs.msg import SeparationEvent

PHASES = (
    SeparationEvent.ARMED,
    SeparationEvent.BOLT_FIRED,
    SeparationEvent.FORWARD_PUSH,
    SeparationEvent.CLEAR_OF_BODY,
    SeparationEvent.SAFE_DISTANCE,
    SeparationEvent.LATERAL_PUSH_DONE,
)


def main() -> None:
    """Publish all phases with transient-local durability and keep serving them."""
    rclpy.init()
    node = Node("fairsep_latched_peer")
    publisher = node.create_publisher(SeparationEvent, SEPARATION_TOPIC, separation_qos())
    for index, phase in enumerate(PHASES):
        event = SeparationEvent()
        event.header.stamp.sec = 20
        event.header.stamp.nanosec = index * 10_000_000
        event.phase = phase
        event.time_since_bolt = -1.0 if phase == SeparationEvent.ARMED else 0.01 * index
        event.relative_position_x = 0.5 * index
        publisher.publish(event)
    print(f"PUBLISHED {len(PHASES)}", flush=True)
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == "__main__":
    main()
