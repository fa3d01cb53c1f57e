"""Who the simulator waits for before the first step: the loop's topics a recorder must hear.

The run starts once the controller is discovered (a subscriber of the state, a publisher of the
command) and, with ``wait_for_subscriber_node``, once that node (the recorder's subscriber node)
subscribes to every topic of the loop, so the bag holds the run from its first step.
"""

from __future__ import annotations

from rclpy.node import Node, NodeNameNonExistentError

from fairsep_common.ros.topics import (
    AERO_DISTURBANCE_TOPIC,
    CLOCK_TOPIC,
    CONTROLLER_STATUS_TOPIC,
    DIAGNOSTICS_TOPIC,
    ELEVATOR_COMMAND_TOPIC,
    GAIN_SET_TOPIC,
    RECORD_BATCH_TOPIC,
    SEPARATION_TOPIC,
    SIMULATOR_STATUS_TOPIC,
    STATE_TOPIC,
)
from fairsep_sim.simulator_parameters import SimulatorParameters

__all__ = ["BATCHED_TOPICS", "LOOP_TOPICS", "missing_controller_message", "subscribes_to_loop"]

#: Topics a recorder must subscribe to before the run starts (``wait_for_subscriber_node``).
LOOP_TOPICS = frozenset(
    {
        STATE_TOPIC,
        AERO_DISTURBANCE_TOPIC,
        SEPARATION_TOPIC,
        CLOCK_TOPIC,
        ELEVATOR_COMMAND_TOPIC,
        CONTROLLER_STATUS_TOPIC,
        GAIN_SET_TOPIC,
        DIAGNOSTICS_TOPIC,
    }
)

#: Loop topics a recorder takes from the record batches (RECORD_BATCH_TOPIC) instead.
BATCHED_TOPICS = frozenset(
    {
        STATE_TOPIC,
        AERO_DISTURBANCE_TOPIC,
        CLOCK_TOPIC,
        ELEVATOR_COMMAND_TOPIC,
        CONTROLLER_STATUS_TOPIC,
    }
)


def subscribes_to_loop(node: Node, node_name: str) -> bool:
    """True once ``node_name`` (``[namespace/]name``) subscribes to every topic of the loop
    (the per-step ones, or the record batches that carry them).

    Seen through ``node``'s view of the ROS graph; False while ``node_name`` is undiscovered.
    """
    namespace = "/"
    if "/" in node_name.strip("/"):
        namespace, node_name = node_name.rsplit("/", 1)
    try:
        topics = {
            name
            for name, _types in node.get_subscriber_names_and_types_by_node(
                node_name.strip("/"), namespace or "/"
            )
        }
    except NodeNameNonExistentError:  # the node has not been discovered yet
        return False
    if RECORD_BATCH_TOPIC in topics:
        return topics >= LOOP_TOPICS - BATCHED_TOPICS
    return topics >= LOOP_TOPICS


def missing_controller_message(
    parameters: SimulatorParameters, state_subscribers: int, status_subscribers: int
) -> str:
    """Why the run gave up waiting for its peers after ``discovery_timeout_s`` (one line)."""
    return (
        f"no controller after {parameters.discovery_timeout_s:g} s: need a subscriber on"
        f" {STATE_TOPIC} (have {state_subscribers},"
        f" need {parameters.min_state_subscribers}) and a publisher on"
        f" {ELEVATOR_COMMAND_TOPIC}"
        + (
            f"; and {parameters.min_status_subscribers} subscriber(s) on"
            f" {SIMULATOR_STATUS_TOPIC} (have {status_subscribers})"
            if parameters.min_status_subscribers
            else ""
        )
    )
