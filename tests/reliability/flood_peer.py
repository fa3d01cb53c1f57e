"""Peer process for attack tests: publishes forged messages on loop topics, paced or flat out.

``flood_peer.py SECONDS TOPIC[@RATE] ...``: a node named ``intruder`` publishes, with each
topic's own QoS, for SECONDS after the first of its publishers matched (or until SIGTERM):

- ``/fairsep/state``: VehicleState (step 10**9, alpha 0.5, configuration 1);
- ``/fairsep/separation``: SeparationEvent BOLT_FIRED stamped FORGED_T0_S (latched QoS);
- ``/fairsep/gain_set``: GainSet ``FORGED_GAIN_SET_ID`` with P = 0 (latched);
- ``/clock``: Clock jumping to 1e6 s and on;
- any other topic: ElevatorCommand (step 10**9).

RATE (messages/s) 0, the default, publishes as fast as it can (one such topic at most); a
positive RATE is held in bursts of BURST_S (a Python publisher cannot sleep between single
messages at 20 k/s), so a flood means the same on a fast and a slow machine; bursts it fell
behind by are made up for at most CATCH_UP_S. ``once`` publishes one message (a latched fact).

Prints ``WAITING`` once up, ``READY`` when it starts and, at the end, one line per topic
``SENT <n> FAILED <m> RATE <r> <topic>`` (``r``: the rate achieved, messages/s). A publish that
fails (a reliable writer whose readers do not keep up times out: ``RCLError: Failed to
publish``) is counted in FAILED and the flood goes on, as a hostile flooder would.

It joins only once the flight is under way, after the simulator's state of step 10 (a flood
during a run: a simulator that finds another state publisher at start-up refuses to fly).
"""

from __future__ import annotations

import signal
import sys
import time
from dataclasses import dataclass
from typing import Any

import rclpy
from rclpy._rclpy_pybind11 import RCLError
from rclpy.node import Node
from rclpy.serialization import serialize_message
from rclpy.signals import SignalHandlerOptions
from rosgraph_msgs.msg import Clock

from fairsep_common.ros.stamps import time_msg
from fairsep_common.ros.topics import (
    CLOCK_TOPIC,
    GAIN_SET_TOPIC,
    SEPARATION_TOPIC,
    STATE_TOPIC,
    clock_qos,
    latched_qos,
    loop_reader_qos,
    separation_qos,
    stream_publisher_qos,
)
from fairsep_msgs.msg import ElevatorCommand, GainSet, SeparationEvent, VehicleState

#: Length of one paced burst [s]: 100 messages at 20 k/s.
BURST_S = 0.005
#: How far a paced flood makes up bursts it fell behind by [s] (a sleep that overslept).
CATCH_UP_S = 0.05
#: Stamp of the forged BOLT_FIRED events [s].
FORGED_T0_S = 0.51
FORGED_GAIN_SET_ID = "f0f0f0f0f0f0f0f0"


@dataclass
class Flood:
    """One topic's forged messages and what was sent."""

    topic: str
    publisher: Any
    messages: list[bytes]
    rate_hz: float | None  # None: once
    sent: int = 0
    failed: int = 0

    def burst(self) -> int:
        """Messages per burst."""
        if self.rate_hz is None:
            return 1 if self.sent + self.failed == 0 else 0
        return max(1, round(self.rate_hz * BURST_S)) if self.rate_hz > 0 else 1000

    def publish(self, count: int) -> None:
        for _ in range(count):
            data = self.messages[(self.sent + self.failed) % len(self.messages)]
            try:
                self.publisher.publish(data)
                self.sent += 1
            except RCLError:  # the writer's readers did not keep up: flood on
                self.failed += 1


def forged(node: Node, topic: str) -> tuple[Any, list[bytes]]:
    """A publisher of ``topic`` with its QoS and the serialized forged messages it cycles."""
    if topic == STATE_TOPIC:
        kind, qos = VehicleState, stream_publisher_qos()
        messages = [VehicleState(step=10**9, alpha=0.5, configuration=1)]
    elif topic == SEPARATION_TOPIC:
        kind, qos = SeparationEvent, separation_qos()
        event = SeparationEvent(phase=SeparationEvent.BOLT_FIRED)
        event.header.stamp = time_msg(FORGED_T0_S)
        messages = [event]
    elif topic == GAIN_SET_TOPIC:
        kind, qos = GainSet, latched_qos()
        messages = [
            GainSet(id=FORGED_GAIN_SET_ID, n_states=2, n_inputs=1, p=[0.0] * 4, gains=[0.0] * 4)
        ]
    elif topic == CLOCK_TOPIC:
        kind, qos = Clock, clock_qos()
        messages = [Clock(clock=time_msg(1.0e6 + k)) for k in range(100)]
    else:
        kind, qos = ElevatorCommand, stream_publisher_qos()
        messages = [ElevatorCommand(step=10**9)]
    return node.create_publisher(kind, topic, qos), [serialize_message(m) for m in messages]


def main() -> None:
    seconds = float(sys.argv[1])
    stopped: list[int] = []
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)  # SIGTERM ends the flood
    signal.signal(signal.SIGTERM, lambda signum, _frame: stopped.append(signum))
    node = Node("intruder")
    flying: list[int] = []
    watch = node.create_subscription(
        VehicleState, STATE_TOPIC, lambda state: flying.append(state.step), loop_reader_qos()
    )
    print("WAITING", flush=True)  # up: the test starts the flight now
    while (not flying or max(flying) < 10) and not stopped:  # the genuine flight first
        rclpy.spin_once(node, timeout_sec=0.05)
    node.destroy_subscription(watch)
    floods = []
    for spec in sys.argv[2:]:
        topic, _, rate = spec.partition("@")
        publisher, messages = forged(node, topic)
        floods.append(
            Flood(topic, publisher, messages, None if rate == "once" else float(rate or 0))
        )
    while not stopped and not any(f.publisher.get_subscription_count() for f in floods):
        time.sleep(0.05)
    print("READY", flush=True)
    paced = all(f.rate_hz is None or f.rate_hz > 0 for f in floods)
    start = time.monotonic()
    end = start + seconds
    next_burst = start
    while not stopped and time.monotonic() < end:
        for flood in floods:
            flood.publish(flood.burst())
        if paced:
            next_burst += BURST_S
            pause = next_burst - time.monotonic()
            if pause > 0:
                time.sleep(pause)
            elif pause < -CATCH_UP_S:  # descheduled: what is longer behind is not made up
                next_burst = time.monotonic() - CATCH_UP_S
    elapsed = max(time.monotonic() - start, 1e-9)
    for flood in floods:
        print(
            f"SENT {flood.sent} FAILED {flood.failed} RATE {flood.sent / elapsed:.0f}"
            f" {flood.topic}",
            flush=True,
        )
    node.destroy_node()
    rclpy.try_shutdown()


if __name__ == "__main__":
    main()
