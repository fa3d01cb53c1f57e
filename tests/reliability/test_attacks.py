"""Attacks on the loop over real DDS: each is refused, survived or recorded.

Each test reproduces one attack and asserts the behaviour the fix gives;
each of them fails on code without the defence it tests.

- 2: a forged SeparationEvent does not switch the controller; forged states are not answered; a
  second command source ends a lockstep run with a clear error.
- 3: a controller (re)started after the separation flies the without-fairing gains from its
  first answer (the phase travels with each state); the recorder counts the commands it never
  received from a restarted publisher.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml
from rclpy.duration import Duration
from rclpy.parameter import Parameter

from fairsep_bringup.recorder_node import RecorderNode
from fairsep_common.exit_codes import EXIT_OK, EXIT_REFUSED
from fairsep_common.ros.topics import (
    CONTROLLER_STATUS_TOPIC,
    ELEVATOR_COMMAND_TOPIC,
    SEPARATION_TOPIC,
    STATE_TOPIC,
    separation_qos,
    stream_publisher_qos,
    stream_qos,
)
from fairsep_control.controller_node import ControllerNode
from fairsep_msgs.msg import ControllerStatus, ElevatorCommand, SeparationEvent, VehicleState
from fairsep_sim.simulator_node import Phase, SimulatorNode
from ros_harness import RosTestEnv

LINEAR = "paper-3.2-linear-uncertain"
WITH = ElevatorCommand.MODE_WITH_FAIRING
WITHOUT = ElevatorCommand.MODE_WITHOUT_FAIRING


def _refused(controller: ControllerNode, guard: str) -> int:
    """Messages the controller's guard refused as foreign (0 where there is no such guard)."""
    return int(getattr(getattr(controller, guard, None), "foreign", 0))


class _Loop:
    """An in-process controller and a stand-in simulator node named ``simulator``."""

    def __init__(self, ros: RosTestEnv, gains_file: Path) -> None:
        self.ros = ros
        self.controller = ros.adopt(
            ControllerNode(
                context=ros.context,
                parameter_overrides=[Parameter("gains_file", value=str(gains_file))],
            )
        )
        self.simulator = ros.node("simulator")
        self.commands: list[ElevatorCommand] = []
        self.statuses: list[ControllerStatus] = []
        self.simulator.create_subscription(
            ElevatorCommand, ELEVATOR_COMMAND_TOPIC, self.commands.append, stream_qos(100)
        )
        self.simulator.create_subscription(
            ControllerStatus, CONTROLLER_STATUS_TOPIC, self.statuses.append, stream_qos(100)
        )
        self.state_pub = self.simulator.create_publisher(VehicleState, STATE_TOPIC, stream_qos())
        ros.wait_for_publisher_match(self.state_pub)
        ros.spin_until(lambda: self.simulator.count_publishers(ELEVATOR_COMMAND_TOPIC) >= 1)

    def answer(self, publisher: Any, state: VehicleState) -> ElevatorCommand:
        """Publish ``state`` and return the controller's command for its step."""
        count = len(self.commands)
        publisher.publish(state)
        self.ros.spin_until(
            lambda: any(c.step == state.step for c in self.commands[count:]),
            what=f"the command of step {state.step}",
        )
        return next(c for c in self.commands[count:] if c.step == state.step)


def _state(step: int, alpha_rad: float = 0.01, configuration: int = 1, phase: int = 0) -> Any:
    state = VehicleState(step=step, alpha=alpha_rad, configuration=configuration)
    # Set only where the field exists, so that a run against code without it fails on the
    # attack itself, not on the missing field.
    if "separation_phase" in VehicleState.get_fields_and_field_types():
        state.separation_phase = phase
    return state


def test_forged_separation_event_does_not_switch_the_controller(
    ros: RosTestEnv, gains_file: Path
) -> None:
    """Finding 2: one forged phase-5 event switched to the without-fairing gains for good."""
    loop = _Loop(ros, gains_file)
    assert loop.answer(loop.state_pub, _state(0)).mode == WITH
    attacker = ros.node("attacker")
    forged = attacker.create_publisher(SeparationEvent, SEPARATION_TOPIC, separation_qos())
    ros.wait_for_publisher_match(forged)
    forged.publish(SeparationEvent(phase=SeparationEvent.LATERAL_PUSH_DONE))
    controller = loop.controller
    ros.spin_until(
        lambda: (
            controller.supervisor.separation_phase == SeparationEvent.LATERAL_PUSH_DONE
            or _refused(controller, "separation_guard") >= 1
        ),
        what="the forged event to be taken or refused",
    )
    assert loop.answer(loop.state_pub, _state(1)).mode == WITH
    assert controller.supervisor.separation_phase == SeparationEvent.ARMED
    loop.answer(loop.state_pub, _state(10))  # a periodic ControllerStatus (every 10 steps)
    ros.spin_until(lambda: loop.statuses[-1].states_answered == 3, what="the status of step 10")
    assert loop.statuses[-1].refused_foreign == 1  # counted in ControllerStatus


def test_forged_state_one_step_ahead_is_not_answered(ros: RosTestEnv, gains_file: Path) -> None:
    """Finding 2: forged states one step ahead were answered on 95 % of steps."""
    loop = _Loop(ros, gains_file)
    loop.answer(loop.state_pub, _state(0))
    attacker = ros.node("attacker")
    forged = attacker.create_publisher(VehicleState, STATE_TOPIC, stream_publisher_qos())
    ros.wait_for_publisher_match(forged, count=1)
    forged.publish(_state(1, alpha_rad=0.4))
    assert forged.wait_for_all_acked(
        Duration(seconds=5)
    )  # in the controller's reader before state 1
    loop.answer(loop.state_pub, _state(1))
    loop.answer(loop.state_pub, _state(2))  # every earlier sample was served by now
    assert [c.step for c in loop.commands] == [0, 1, 2]  # the forged step 1 got no answer
    assert loop.controller.state_guard.foreign == 1
    loop.answer(loop.state_pub, _state(10))  # a periodic ControllerStatus (every 10 steps)
    ros.spin_until(lambda: loop.statuses[-1].states_answered == 4, what="the status of step 10")
    assert loop.statuses[-1].refused_foreign == 1


def test_second_command_source_ends_the_lockstep_run(ros: RosTestEnv, gains_file: Path) -> None:
    """Finding 2: a second command publisher won the lockstep race on >= 654 of 932 steps."""
    controller = ControllerNode(
        context=ros.context, parameter_overrides=[Parameter("gains_file", value=str(gains_file))]
    )
    ros.adopt(controller)
    simulator = ros.adopt(
        SimulatorNode(
            context=ros.context,
            parameter_overrides=[
                Parameter("scenario", value=LINEAR),
                Parameter("duration_s", value=2.0),
                Parameter("separation_time_s", value=1.0),  # inside the run (validated)
                Parameter("min_state_subscribers", value=2),
            ],
        )
    )
    attacker = ros.node("attacker")
    command_pub = attacker.create_publisher(
        ElevatorCommand, ELEVATOR_COMMAND_TOPIC, stream_publisher_qos()
    )

    def hijack(state: VehicleState) -> None:
        if state.step >= 100:  # the run is paired with the controller by then
            command_pub.publish(ElevatorCommand(step=state.step, delta_e=0.3))

    attacker.create_subscription(VehicleState, STATE_TOPIC, hijack, stream_qos())
    ros.spin_until(lambda: simulator.phase is Phase.DONE, 60.0, "the end of the run")
    assert simulator.exit_code == EXIT_REFUSED
    assert simulator.current is not None
    assert 100 <= simulator.current.step < simulator.sim.n_steps
    assert simulator.command_guard.foreign >= 1
    assert simulator.last_command_rad != 0.3  # the forged command was never flown


def test_controller_started_after_the_separation_flies_the_right_gains_at_once(
    ros: RosTestEnv, gains_file: Path
) -> None:
    """Finding 3: a restarted controller answered states before the latched history arrived
    and flew the with-fairing gains on the without-fairing plant for 2-14 steps. The phase now
    travels with every state, so not even the latched history is needed."""
    loop = _Loop(ros, gains_file)  # no SeparationEvent is ever published here
    command = loop.answer(
        loop.state_pub, _state(20_500, configuration=2, phase=SeparationEvent.LATERAL_PUSH_DONE)
    )
    assert command.mode == WITHOUT
    assert not command.hold


def test_restart_after_separation_never_answers_with_the_old_gains(
    ros: RosTestEnv, gains_file: Path
) -> None:
    """Finding 3 with the real simulator: the controller is replaced after the separation."""
    parameters = [Parameter("gains_file", value=str(gains_file))]
    first = ros.adopt(ControllerNode(context=ros.context, parameter_overrides=parameters))
    simulator = ros.adopt(
        SimulatorNode(
            context=ros.context,
            parameter_overrides=[
                Parameter("scenario", value=LINEAR),
                Parameter("duration_s", value=1.0),
                Parameter("separation_time_s", value=0.2),
                Parameter("min_state_subscribers", value=2),
            ],
        )
    )
    probe = ros.node("probe")
    commands: list[ElevatorCommand] = []
    probe.create_subscription(
        ElevatorCommand, ELEVATOR_COMMAND_TOPIC, commands.append, stream_qos(1000)
    )
    probe.create_subscription(VehicleState, STATE_TOPIC, lambda _m: None, stream_qos())
    ros.spin_until(
        lambda: simulator.current is not None and simulator.current.step >= 400,
        30.0,
        "400 steps (the separation is at step 200)",
    )
    ros.executor.remove_node(first)
    first.destroy_node()
    restarted_at = len(commands)
    second = ros.adopt(ControllerNode(context=ros.context, parameter_overrides=parameters))
    ros.spin_until(lambda: simulator.phase is Phase.DONE, 60.0, "the end of the run")
    after = commands[restarted_at:]
    assert after, "the restarted controller answered nothing"
    assert {c.mode for c in after} == {WITHOUT}
    assert second.supervisor.mode == WITHOUT
    assert simulator.exit_code == EXIT_OK  # the restarted controller was paired, not refused
    assert simulator.command_guard.pairings == 2


def test_recorder_counts_the_commands_it_never_received_from_a_restarted_publisher(
    ros: RosTestEnv, tmp_path: Path
) -> None:
    """Finding 3: 101 answered commands of a restarted controller were missing from the bag
    while the recorder reported lost=0."""
    controller = ros.node("controller")
    publisher = controller.create_publisher(
        ElevatorCommand, ELEVATOR_COMMAND_TOPIC, stream_publisher_qos()
    )
    for step in range(101):  # answered before the recorder matched this (new) writer
        publisher.publish(ElevatorCommand(step=step))
    bag_dir = tmp_path / "bag"
    recorder = ros.adopt(
        RecorderNode(
            context=ros.context,
            parameter_overrides=[
                Parameter("output_dir", value=str(bag_dir)),
                Parameter("stream_source", value="messages"),  # the per-message accounting
            ],
        )
    )
    ros.wait_for_publisher_match(publisher, count=1)
    for step in range(101, 111):
        publisher.publish(ElevatorCommand(step=step))
    ros.spin_until(lambda: recorder.received_total >= 10, what="the recorded commands")
    recorder.finish()
    metadata = yaml.safe_load((bag_dir / "metadata.yaml").read_text())
    custom = metadata["rosbag2_bagfile_information"]["custom_data"]
    assert custom["fairsep.recorder.unseen"] == f"{ELEVATOR_COMMAND_TOPIC}=101"
