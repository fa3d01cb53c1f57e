"""A departed controller ends the run: clear error, exit code 4, one warning.

Two ways a controller leaves: its node goes away (no publisher on the command topic: noticed at
the first overdue command), or it stays on the graph but stops answering (noticed after
``departure_timeout_s``).
"""

from __future__ import annotations

import time
from pathlib import Path

from rclpy.parameter import Parameter

from fairsep_common.exit_codes import EXIT_INCOMPLETE
from fairsep_common.ros.topics import ELEVATOR_COMMAND_TOPIC, STATE_TOPIC, stream_qos
from fairsep_control.controller_node import ControllerNode
from fairsep_msgs.msg import ElevatorCommand, VehicleState
from fairsep_sim.simulator_node import Phase, SimulatorNode
from ros_harness import INSTALL_DIR, RosTestEnv, peer_process

SIMULATOR = INSTALL_DIR / "fairsep_sim" / "lib" / "fairsep_sim" / "simulator"
LINEAR = "paper-3.2-linear-uncertain"


def test_controller_that_leaves_the_graph_ends_the_run_at_once(
    ros: RosTestEnv, gains_file: Path
) -> None:
    controller = ControllerNode(
        context=ros.context, parameter_overrides=[Parameter("gains_file", value=str(gains_file))]
    )
    ros.executor.add_node(controller)
    simulator = ros.adopt(
        SimulatorNode(
            context=ros.context,
            parameter_overrides=[
                Parameter("scenario", value=LINEAR),
                Parameter("duration_s", value=30.0),
                Parameter("command_timeout_s", value=0.2),
                Parameter("departure_timeout_s", value=60.0),  # only the graph can tell
            ],
        )
    )
    ros.spin_until(
        lambda: simulator.current is not None and simulator.current.step >= 50,
        what="50 lockstep steps",
    )
    ros.executor.remove_node(controller)
    controller.destroy_node()
    left = time.monotonic()
    ros.spin_until(lambda: simulator.phase is Phase.DONE, 5.0, "the simulator to end the run")
    assert time.monotonic() - left < 5.0
    assert simulator.exit_code == EXIT_INCOMPLETE
    assert simulator.current is not None and simulator.current.step < simulator.sim.n_steps
    assert simulator.stats.missed_commands == 0  # ended at the first overdue command, not per step


def test_silent_controller_ends_the_run_within_departure_timeout_with_one_warning(
    ros: RosTestEnv,
) -> None:
    """The simulator executable against a controller that is on the graph but never answers."""
    silent = ros.node("silent_controller")
    states: list[VehicleState] = []
    silent.create_subscription(VehicleState, STATE_TOPIC, states.append, stream_qos())
    silent.create_publisher(ElevatorCommand, ELEVATOR_COMMAND_TOPIC, stream_qos())
    departure_timeout_s = 1.5
    argv = [
        str(SIMULATOR),
        "--ros-args",
        "-p",
        f"scenario:={LINEAR}",
        "-p",
        "command_timeout_s:=0.1",
        "-p",
        f"departure_timeout_s:={departure_timeout_s}",
    ]
    with peer_process(argv, "simulator", python=False) as simulator:
        ros.spin_until(lambda: bool(states), 30.0, "the first state")
        first_state = time.monotonic()
        deadline = first_state + departure_timeout_s + 5.0
        while simulator.process.poll() is None and time.monotonic() < deadline:
            ros.spin_for(0.1)
        ended_after_s = time.monotonic() - first_state
        code = simulator.process.wait(timeout=5.0)
        output = simulator.stdout.read()
    assert code == EXIT_INCOMPLETE, output
    assert departure_timeout_s - 0.3 <= ended_after_s < departure_timeout_s + 5.0, output
    assert output.count("no command for step") == 1, output  # one warning per episode
    assert "the controller has departed" in output, output
    assert len(states) > 1  # it went on (holding) until the timeout, then stopped
