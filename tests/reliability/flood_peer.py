"""Peer process for flood tests: publishes forged messages on a loop topic as fast as it can.

``flood_peer.py TOPIC SECONDS``: a node named ``intruder`` publishes VehicleState (on
``/fairsep/state``) or ElevatorCommand (any other topic) with the loop topics' QoS, for SECONDS
after its first subscriber matched; prints ``READY`` when it starts and ``SENT <n>`` at the end.
"""

from __future__ import annotations

import sys
import time

import rclpy
from rclpy.node import Node
from rclpy.serialization import serialize_message

from fairsep_common.ros.topics import STATE_TOPIC, stream_publisher_qos
from fairsep_msgs.msg import ElevatorCommand, VehicleState


def main() -> None:
    topic, seconds = sys.argv[1], float(sys.argv[2])
    rclpy.init()
    node = Node("intruder")
    message_type = VehicleState if topic == STATE_TOPIC else ElevatorCommand
    publisher = node.create_publisher(message_type, topic, stream_publisher_qos())
    data = serialize_message(message_type(step=10**9))
    while publisher.get_subscription_count() == 0:
        time.sleep(0.05)
    print("READY", flush=True)
    sent = 0
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        publisher.publish(data)
        sent += 1
    print(f"SENT {sent}", flush=True)
    node.destroy_node()
    rclpy.try_shutdown()


if __name__ == "__main__":
    main()
