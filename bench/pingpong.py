"""Bare rclpy ping-pong: the ceiling for a lockstep loop on this machine, per layout.

Two processes (the ceiling of ``--layout processes``): ``python bench/pingpong.py echo`` answers
every std_msgs/Float64 on /bench/ping on /bench/pong; ``python bench/pingpong.py ping N`` (in
another process) sends N pings, one at a time, and prints ``ROUNDTRIPS_PER_S <value>``. Reliable,
keep-last depth 1, default SingleThreadedExecutor, as in ../shared/ROS_ENV.md.

One process (the ceiling of ``--layout composed``): ``python bench/pingpong.py inproc N`` runs
two nodes in one Context (one DDS participant) ping-ponging the same messages in one thread the
way the composed hot loop does: publish, then take the peer's subscription (Fast DDS delivers
inside ``publish``), falling back to a wait set when nothing is there; prints
``ROUNDTRIPS_PER_S <value> WAITS <count>``.
"""

from __future__ import annotations

import sys
import time
from typing import Any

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


def inproc(count: int) -> None:
    """Two nodes in one process, one thread: ``count`` take-based round trips; print the rate."""
    from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy  # noqa: PLC0415

    rclpy.init()
    first, second = Node("bench_ping"), Node("bench_echo")
    ping_pub = first.create_publisher(Float64, "/bench/ping", QOS)
    pong_pub = second.create_publisher(Float64, "/bench/pong", QOS)
    ping_sub = second.create_subscription(Float64, "/bench/ping", lambda _m: None, QOS)
    pong_sub = first.create_subscription(Float64, "/bench/pong", lambda _m: None, QOS)
    context = first.context.handle
    assert context is not None
    with context:
        wait_set = _rclpy.WaitSet(1, 0, 0, 0, 0, 0, context)
    waits = [0]

    def take(subscription: Any) -> Any:
        with subscription.handle:
            taken = subscription.handle.take_message(subscription.msg_type, False)
        if taken is not None:
            return taken[0]
        waits[0] += 1
        wait_set.clear_entities()
        with subscription.handle:
            wait_set.add_subscription(subscription.handle)
            wait_set.wait(1_000_000_000)
            taken = subscription.handle.take_message(subscription.msg_type, False)
        return taken[0] if taken is not None else None

    executor = SingleThreadedExecutor()
    executor.add_node(first)
    executor.add_node(second)
    deadline = time.monotonic() + 30.0
    while (
        ping_pub.get_subscription_count() < 1 or pong_pub.get_subscription_count() < 1
    ) and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.05)
    message = Float64()
    start = time.perf_counter()
    for k in range(count):
        message.data = float(k)
        ping_pub.publish(message)
        echoed = take(ping_sub)
        if echoed is not None:
            pong_pub.publish(echoed)
        take(pong_sub)
    elapsed = time.perf_counter() - start
    print(f"ROUNDTRIPS_PER_S {count / elapsed:.1f} WAITS {waits[0]}", flush=True)
    rclpy.try_shutdown()


if __name__ == "__main__":
    if sys.argv[1] == "echo":
        echo()
    elif sys.argv[1] == "inproc":
        inproc(int(sys.argv[2]))
    else:
        ping(int(sys.argv[2]))
