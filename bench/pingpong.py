"""Bare rclpy cross-process ping-pong: the ceiling for any lockstep loop on this machine.

``python bench/pingpong.py echo`` answers every std_msgs/Float64 on /bench/ping on /bench/pong;
``python bench/pingpong.py ping N`` (in another process) sends N pings, one at a time, and
prints ``ROUNDTRIPS_PER_S <value>``. Reliable, keep-last depth 1, default SingleThreadedExecutor,
as in ../shared/ROS_ENV.md.
"""

from __future__ import annotations

import sys
import time

import rclpy
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import Float64

QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1, reliability=ReliabilityPolicy.RELIABLE)


def echo() -> None:
    """Answer pings until terminated."""
    rclpy.init()
    node = Node("bench_echo")
    publisher = node.create_publisher(Float64, "/bench/pong", QOS)
    node.create_subscription(Float64, "/bench/ping", publisher.publish, QOS)
    print("READY", flush=True)
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        rclpy.try_shutdown()


def ping(count: int) -> None:
    """Send ``count`` pings one at a time; print the round-trip rate."""
    rclpy.init()
    node = Node("bench_ping")
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    publisher = node.create_publisher(Float64, "/bench/ping", QOS)
    received = [0]
    node.create_subscription(
        Float64, "/bench/pong", lambda _m: received.__setitem__(0, received[0] + 1), QOS
    )
    deadline = time.monotonic() + 30.0
    while (
        publisher.get_subscription_count() < 1 or node.count_publishers("/bench/pong") < 1
    ) and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.05)
    # warm-up until a pong comes back, then measure
    message = Float64()
    while received[0] == 0 and time.monotonic() < deadline:
        publisher.publish(message)
        executor.spin_once(timeout_sec=0.1)
    received[0] = 0
    start = time.perf_counter()
    for k in range(count):
        message.data = float(k)
        publisher.publish(message)
        target = k + 1
        while received[0] < target:
            executor.spin_once(timeout_sec=1.0)
    elapsed = time.perf_counter() - start
    print(f"ROUNDTRIPS_PER_S {count / elapsed:.1f}", flush=True)
    rclpy.try_shutdown()


if __name__ == "__main__":
    if sys.argv[1] == "echo":
        echo()
    else:
        ping(int(sys.argv[2]))
