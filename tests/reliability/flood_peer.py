"""Peer process for flood tests: publishes forged messages on a loop topic as fast as it can.

``flood_peer.py TOPIC SECONDS``: a node named ``intruder`` publishes VehicleState (on
``/fairsep/state``) or ElevatorCommand (any other topic) with the loop topics' QoS, for SECONDS
after its first subscriber matched; prints ``WAITING`` once up, ``READY`` when it starts and
``SENT <n>`` at the end.
It joins only once the flight is under way, after the simulator's state of step 10 (a flood
during a run: a simulator that finds another state publisher at start-up refuses to fly).
"""

from __future__ import annotations

import sys
import time

import rclpy
from rclpy.node import Node
from rclpy.serialization import serialize_message

from fairsep_common.ros.topics import STATE_TOPIC, loop_reader_qos, stream_publisher_qos
from fairsep_msgs.msg import ElevatorCommand, VehicleState


def main() -> None:
    topic, seconds = sys.argv[1], float(sys.argv[2])
    rclpy.init()
    node = Node("intruder")
    message_type = VehicleState if topic == STATE_TOPIC else ElevatorCommand
    flying: list[int] = []
    watch = node.create_subscription(
        VehicleState, STATE_TOPIC, lambda state: flying.append(state.step), loop_reader_qos()
    )
    print("WAITING", flush=True)  # up: the test starts the flight now
    while not flying or max(flying) < 10:  # the genuine flight first
        rclpy.spin_once(node, timeout_sec=0.05)
    node.destroy_subscription(watch)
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
