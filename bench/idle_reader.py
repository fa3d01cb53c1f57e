"""A remote reader of the per-step topics that takes nothing: what one more reader costs the loop.

Subscribes /fairsep/state, /fairsep/elevator_cmd and /clock (raw, best-effort, keep-last 1) in
a process of its own and never takes a message, so all it costs the publishers is the
middleware's delivery of every sample to one more process. Start it, then a run without the
recorder in the same ROS domain, and compare that run's wall time with one without it
(an idle reader slows the composed loop about as much as the recorder does)::

    python bench/idle_reader.py 60 &
    scenario --layout composed --no-record --duration-s 20 --gains runs/gains/default.yaml

``python bench/idle_reader.py SECONDS [take]``: ``take`` takes and counts every message instead
(keep-all), i.e. a recorder without the bag.
"""

from __future__ import annotations

import sys
import time
from typing import Any

import rclpy
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock

from fairsep_common.ros.topics import CLOCK_TOPIC, ELEVATOR_COMMAND_TOPIC, STATE_TOPIC
from fairsep_msgs.msg import ElevatorCommand, VehicleState


def main() -> None:
    """Subscribe, then sleep (or take) for the given seconds; print what was taken."""
    seconds = float(sys.argv[1])
    take = len(sys.argv) > 2 and sys.argv[2] == "take"
    rclpy.init()
    node = rclpy.create_node("idle_reader")
    qos = QoSProfile(
        depth=1,
        reliability=ReliabilityPolicy.BEST_EFFORT,
        history=HistoryPolicy.KEEP_ALL if take else HistoryPolicy.KEEP_LAST,
    )
    subscriptions = [
        node.create_subscription(kind, name, lambda _data: None, qos, raw=True)
        for kind, name in (
            (VehicleState, STATE_TOPIC),
            (ElevatorCommand, ELEVATOR_COMMAND_TOPIC),
            (Clock, CLOCK_TOPIC),
        )
    ]
    taken = 0
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        time.sleep(0.01)
        if take:
            for subscription in subscriptions:
                while True:
                    with subscription.handle:
                        # None when nothing is pending (the stub's return type omits it)
                        got: tuple[Any, Any] | None = subscription.handle.take_message(
                            subscription.msg_type, True
                        )
                    if got is None:
                        break
                    taken += 1
    print(f"taken {taken}", flush=True)
    node.destroy_node()
    rclpy.try_shutdown()


if __name__ == "__main__":
    main()
