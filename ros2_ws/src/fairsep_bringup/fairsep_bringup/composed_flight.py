"""`flight`: the simulator and the controller composed in one process, stepped by one hot loop.

The composed layout (docs/ros.md, "Layouts"), ROS 2's answer to loop speed (component
containers): the unchanged :class:`~fairsep_sim.simulator_node.SimulatorNode` and
:class:`~fairsep_control.controller_node.ControllerNode`, two real rclpy nodes in one Context (one
DDS participant). Every topic of the design is still published over DDS: the recorder and any
other process see the same topics, types, QoS and publisher identities (one GID per endpoint) as
in the processes layout.

One fused hot loop steps both (:meth:`SimulatorNode.run_once` with the controller's hot
subscriptions as ``peers``): the simulator publishes the state; Fast DDS delivers it to the
controller's reader inside ``publish`` (intra-participant delivery is synchronous), so the next
take finds it and runs the controller's callback, which publishes the command; the simulator's
command subscription, taken next in the same pass, finds that and flies the step. When nothing is
pending (a message not there yet) the loop waits in a real wait set on all of those
subscriptions, never spins. Housekeeping (parameter services, timers, /clock, QoS events) of both
nodes is served by one executor: every 20 ms in realtime, as in each process of the other
layout, every 100 ms in lockstep (``LOCKSTEP_HOUSEKEEPING_PERIOD_S``).

Parameters: one params file keyed by node name (``simulator:`` / ``controller:``), e.g.::

    flight --ros-args --params-file flight.yaml

A ``-p name:=value`` reaches both nodes (rcl's global rule) and is refused by the node that does
not declare it; ``-p simulator:name:=value`` reaches one. Exit codes are the simulator's
(docs/ros.md): 0 flown, 2 bad parameter, scenario or gains (one line), 3 refused (no peers,
another simulation, a foreign command source), 4 the controller departed, 130 interrupted.
"""

from __future__ import annotations

import sys
import time

import rclpy
from rclpy.executors import ExternalShutdownException

from fairsep_common.errors import FairsepError
from fairsep_common.exit_codes import EXIT_INTERRUPTED, EXIT_INVALID_INPUT, EXIT_OK
from fairsep_common.ros.executors import (
    HotLoop,
    make_executor,
    pin_threads,
    request_realtime_priority,
)
from fairsep_common.ros.parameters import ParameterError, init_or_refuse
from fairsep_common.ros.parameters import params_files as params_files_in
from fairsep_control.controller_node import ControllerNode
from fairsep_sim.simulator_node import FINAL_DELIVERY_S, Phase, SimulatorNode

__all__ = ["LOCKSTEP_HOUSEKEEPING_PERIOD_S", "bad_input_line", "deliver", "fly", "main"]

#: Wall time between two housekeeping spins of a lockstep flight [s]. Housekeeping serves only
#: parameter services, timers (progress, command timeout, departure), /clock and QoS events;
#: each spin rebuilds rclpy's wait set over both nodes' entities (~0.5 ms), which at the
#: default 20 ms cost ~10 % of the composed loop. A lockstep step waits for nothing on a clock,
#: so 10 Hz is enough; realtime keeps the default (its schedule relies on it).
LOCKSTEP_HOUSEKEEPING_PERIOD_S = 0.1


def bad_input_line(node_name: str, error: BaseException) -> str:
    """The one line printed for a refused parameter, scenario or gain set of ``node_name``."""
    message = str(error)
    for prefix in (f"{node_name}: ", f"{node_name}:"):
        message = message.removeprefix(prefix)
    return f"flight: {node_name}: {message}"


def main(args: list[str] | None = None) -> None:
    """Fly the scenario with both nodes in this process; exit codes as the simulator's."""
    try:
        init_or_refuse(args)
    except ParameterError as error:
        print(f"flight: {error}", file=sys.stderr)
        sys.exit(EXIT_INVALID_INPUT)
    simulator: SimulatorNode | None = None
    controller: ControllerNode | None = None
    code = EXIT_OK
    try:
        building = "simulator"
        try:
            simulator = SimulatorNode()
            building = "controller"
            controller = ControllerNode(
                params_files=params_files_in(sys.argv if args is None else args)
            )
        except (ValueError, OSError, FairsepError) as error:  # bad parameters, scenario, gains
            # Only while building: an error in flight is a failure (traceback, exit 1), not input.
            print(bad_input_line(building, error), file=sys.stderr)
            code = EXIT_INVALID_INPUT
        else:
            code = fly(simulator, controller)
    except (KeyboardInterrupt, ExternalShutdownException):
        done = simulator is not None and simulator.phase is Phase.DONE
        code = simulator.exit_code if done and simulator is not None else EXIT_INTERRUPTED
    finally:
        for node in (controller, simulator):
            if node is not None:
                node.destroy_node()
        rclpy.try_shutdown()
    sys.exit(code)


def fly(simulator: SimulatorNode, controller: ControllerNode) -> int:
    """Step both nodes in one hot loop until the simulator is done; its exit code."""
    executor = make_executor()
    executor.add_node(simulator)
    executor.add_node(controller)
    if simulator.mode == "lockstep":
        loop = HotLoop(simulator, executor, LOCKSTEP_HOUSEKEEPING_PERIOD_S)
    else:
        loop = HotLoop(simulator, executor)
    # One process: the CPUs either node names (both: their union) hold all of its threads.
    cpus = tuple(sorted(set(simulator.parameters.cpu_affinity) | set(controller.cpu_affinity)))
    if cpus:
        simulator.get_logger().info(pin_threads(cpus))
    priority = max(
        simulator.realtime_priority if simulator.mode == "realtime" else 0,
        controller.realtime_priority,
    )
    if priority:
        simulator.get_logger().info(request_realtime_priority(priority))
    peers = controller.hot_subscriptions
    simulator.get_logger().info(
        "composed layout: simulator and controller in one process, one hot loop"
    )
    while rclpy.ok() and simulator.phase is not Phase.DONE:
        simulator.run_once(loop, peers)
    deliver(simulator, controller)
    return simulator.exit_code


def deliver(simulator: SimulatorNode, controller: ControllerNode) -> bool:
    """Before exiting: wait (bounded) until every reader acknowledged every sample of both nodes.

    The composed loop outruns a remote reader (the recorder): at the end of a run it can be
    hundreds of samples behind. In the processes layout the controller's process lives on until
    ``scenario`` stops it; here both nodes' writers leave with this process, so it waits up to
    the simulator's ``FINAL_DELIVERY_S`` for all of them (a vanished reader holds the wait until
    then; the simulator's wait is a short grace once the recorder announced the last state).
    Logs the outcome; True if everything was acknowledged (the simulator's: or recorded).
    """
    started = time.monotonic()
    acked = simulator.wait_for_delivery(FINAL_DELIVERY_S)
    remaining = max(started + FINAL_DELIVERY_S - time.monotonic(), 0.5)
    acked = controller.wait_for_delivery(remaining) and acked
    waited = time.monotonic() - started
    logger = simulator.get_logger()
    if acked:
        logger.info(f"every sample acknowledged or recorded after {waited:.2f} s")
    else:
        logger.warning(f"samples not acknowledged by every reader after {waited:.2f} s")
    return acked


if __name__ == "__main__":
    main()
