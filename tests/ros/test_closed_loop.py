"""The closed loop on real DDS: in one process, across processes, late joiners, the watchdog."""

from __future__ import annotations

import math
import os
import signal
import subprocess
import sys
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.publisher import Publisher

from fairsep_common.bag.reader import read_flight
from fairsep_common.exit_codes import EXIT_INCOMPLETE
from fairsep_common.ros.stamps import stamp_seconds
from fairsep_common.ros.topics import (
    CONTROLLER_STATUS_TOPIC,
    DIAGNOSTICS_TOPIC,
    ELEVATOR_COMMAND_TOPIC,
    GAIN_SET_TOPIC,
    SEPARATION_TOPIC,
    SIMULATOR_STATUS_TOPIC,
    STATE_TOPIC,
    latched_qos,
    run_status_qos,
    stream_qos,
)
from fairsep_control.controller_node import ControllerNode
from fairsep_msgs.msg import (
    ControllerStatus,
    ElevatorCommand,
    GainSet,
    SeparationEvent,
    VehicleState,
)
from fairsep_sim.simulator_node import Phase, SimulatorNode
from ros_harness import (
    INSTALL_DIR,
    LINEAR_LOCKSTEP,
    SCENARIO,
    RosTestEnv,
    fly_scenario,
    interrupt_when_flying,
    peer_process,
)

PEERS = Path(__file__).resolve().parent / "peers"
CONTROLLER = INSTALL_DIR / "fairsep_control" / "lib" / "fairsep_control" / "controller"
SIMULATOR = INSTALL_DIR / "fairsep_sim" / "lib" / "fairsep_sim" / "simulator"
ANALYZE = INSTALL_DIR / "fairsep_analysis" / "lib" / "fairsep_analysis" / "analyze"
LINEAR = "paper-3.2-linear-uncertain"


def expected_command(gain_set: GainSet, mode: int, omega_z: float, alpha: float) -> float:
    """sat(u0_j + K_j (x - x0_j)) from nothing but the GainSet message."""
    n, m = gain_set.n_states, gain_set.n_inputs
    K = np.asarray(gain_set.gains).reshape(-1, m, n)[mode - 1]
    x_trim = np.asarray(gain_set.x_trim).reshape(-1, n)
    u_trim = np.asarray(gain_set.u_trim).reshape(-1, m)
    x0 = x_trim[min(mode, len(x_trim)) - 1]
    u0 = u_trim[min(mode, len(u_trim)) - 1]
    u = float((u0 + K @ (np.array([omega_z, alpha]) - x0))[0])
    return float(min(max(u, -gain_set.u_limit), gain_set.u_limit))


def stamp_s(msg: Any) -> float:
    return stamp_seconds(msg.header.stamp)


def test_loop_in_one_process_switches_at_separation(ros: RosTestEnv, gains_file: Path) -> None:
    controller, simulator = ros.loop_nodes(gains_file, LINEAR, 0.6, 0.3)  # and the probe below
    for node in (controller, simulator):
        ros.adopt(node)
    probe = ros.node("probe")
    states: dict[int, VehicleState] = {}
    commands: dict[int, ElevatorCommand] = {}
    gain_sets: list[GainSet] = []
    events: list[SeparationEvent] = []
    probe.create_subscription(
        VehicleState, STATE_TOPIC, lambda m: states.setdefault(m.step, m), stream_qos(1000)
    )
    probe.create_subscription(
        ElevatorCommand,
        ELEVATOR_COMMAND_TOPIC,
        lambda m: commands.setdefault(m.step, m),
        stream_qos(1000),
    )
    probe.create_subscription(GainSet, GAIN_SET_TOPIC, gain_sets.append, latched_qos())
    probe.create_subscription(SeparationEvent, SEPARATION_TOPIC, events.append, latched_qos(6))
    ros.spin_until(lambda: simulator.phase is Phase.DONE, timeout_s=120.0, what="the run to end")
    ros.spin_until(lambda: len(commands) == len(states), timeout_s=10.0, what="the last command")

    n_steps = simulator.sim.n_steps
    assert sorted(states) == list(range(n_steps + 1))
    assert simulator.stats.missed_commands == 0 and simulator.stats.handshake_timeouts == 0
    assert gain_sets and gain_sets[-1].id == controller.design.id
    bolt = [e for e in events if e.phase == SeparationEvent.BOLT_FIRED]
    assert len(bolt) == 1
    t0 = stamp_s(bolt[0])
    assert t0 == pytest.approx(0.3)
    for step, command in commands.items():
        state = states[step]
        assert command.header.stamp == state.header.stamp
        expected_mode = 2 if stamp_s(state) >= t0 - 1e-9 else 1
        assert command.mode == expected_mode, f"step {step} at {stamp_s(state):.4f} s"
        expected = expected_command(gain_sets[-1], command.mode, state.omega_z, state.alpha)
        assert command.delta_e == pytest.approx(expected, rel=1e-12, abs=1e-15)
    assert controller.supervisor.switch_count == 1


def run_scenario(runs: Path, *extra: str, duration_s: float = 0.5) -> Path:
    """Fly LINEAR through the installed ``scenario`` executable; return the run directory."""
    return fly_scenario(runs, LINEAR, duration_s, duration_s / 2, *extra)


def test_cross_process_runs_are_recorded_deterministic_and_certified(
    tmp_path: Path, gains_file: Path, linear_lockstep_run: Path
) -> None:
    """Two runs of ``LINEAR_LOCKSTEP``, the first the session's ``linear_lockstep_run``."""
    first = linear_lockstep_run
    second = fly_scenario(tmp_path / "b", *LINEAR_LOCKSTEP, "--gains", str(gains_file))
    logs = [read_flight(run / "bag") for run in (first, second)]
    for log in logs:
        assert log.state_step.tolist() == list(range(501))
        assert log.command_step.tolist() == list(range(501))
    # identical state sequences, bit for bit
    for name in ("state_t_s", "omega_z_rad_s", "alpha_rad", "delta_e_rad", "command_delta_e_rad"):
        assert np.array_equal(getattr(logs[0], name), getattr(logs[1], name)), name
    log = logs[0]
    gain_set = log.gain_sets[-1]
    t0 = log.event_time_s(SeparationEvent.BOLT_FIRED)
    assert t0 == pytest.approx(0.25)
    assert log.switch_time_s == pytest.approx(t0)
    for k in range(log.state_step.size):
        mode = int(log.command_mode[k])
        assert mode == (2 if log.state_t_s[k] >= t0 - 1e-9 else 1)
        expected = expected_command(gain_set, mode, log.omega_z_rad_s[k], log.alpha_rad[k])
        assert log.command_delta_e_rad[k] == pytest.approx(expected, rel=1e-12, abs=1e-15)
    # scenario's --cpu-affinity auto: simulator and controller on a CPU each (given two)
    cpus = sorted(os.sched_getaffinity(0))
    for name, index in (("simulator", 0), ("controller", 1)):
        text = (first / "logs" / f"{name}.log").read_text()
        if len(cpus) >= 2:
            assert f"thread(s) pinned to CPU {cpus[index]}\n" in text, text
        else:
            assert "CPU affinity:" not in text, text
    summary = yaml.safe_load((first / "summary.json").read_text())
    assert summary["states"] == 501
    assert summary["missed_steps"] == 0
    assert summary["after_switch"]["peak_abs_omega_z_rad_s"] > 0.0


def _controller_and_probe(
    ros: RosTestEnv, gains_file: Path, *overrides: Parameter[Any]
) -> tuple[
    ControllerNode, Node, list[ControllerStatus], list[ElevatorCommand], Publisher[VehicleState]
]:
    """An in-process controller flying ``gains_file`` and a probe node that records its status
    and commands and publishes states to it."""
    controller = ControllerNode(
        context=ros.context,
        parameter_overrides=[
            Parameter("gains_file", value=str(gains_file)),
            # probes stand in for the simulator: trust the first publisher heard on each topic
            Parameter("simulator_node", value=""),
            *overrides,
        ],
    )
    ros.adopt(controller)
    probe = ros.node("probe")
    statuses: list[ControllerStatus] = []
    commands: list[ElevatorCommand] = []
    probe.create_subscription(
        ControllerStatus, CONTROLLER_STATUS_TOPIC, statuses.append, stream_qos(100)
    )
    probe.create_subscription(
        ElevatorCommand, ELEVATOR_COMMAND_TOPIC, commands.append, stream_qos()
    )
    state_pub = probe.create_publisher(VehicleState, STATE_TOPIC, stream_qos())
    return controller, probe, statuses, commands, state_pub


def test_late_controller_takes_mode_from_latched_separation(
    ros: RosTestEnv, gains_file: Path
) -> None:
    with peer_process([str(PEERS / "latched_publisher_peer.py")], "latched peer") as peer:
        peer.wait_for_line("PUBLISHED", timeout_s=20.0)
        controller, _probe, statuses, commands, state_pub = _controller_and_probe(ros, gains_file)
        ros.spin_until(
            lambda: controller.supervisor.separation_phase == SeparationEvent.LATERAL_PUSH_DONE,
            what="latched phases",
        )
        ros.wait_for_publisher_match(state_pub)
        state = VehicleState(step=7, omega_z=0.01, alpha=0.0)
        state_pub.publish(state)
        ros.spin_until(lambda: bool(commands), what="a command")
    assert commands[0].mode == ElevatorCommand.MODE_WITHOUT_FAIRING
    assert commands[0].step == 7
    assert statuses and statuses[-1].active_mode == ElevatorCommand.MODE_WITHOUT_FAIRING


def test_nan_state_gives_hold_and_diagnostic(ros: RosTestEnv, gains_file: Path) -> None:
    controller = ControllerNode(
        context=ros.context,
        parameter_overrides=[
            Parameter("gains_file", value=str(gains_file)),
            # probes stand in for the simulator: trust the first publisher heard on each topic
            Parameter("simulator_node", value=""),
        ],
    )
    ros.adopt(controller)
    probe = ros.node("probe")
    commands: list[ElevatorCommand] = []
    diagnostics: list[DiagnosticArray] = []
    probe.create_subscription(
        ElevatorCommand, ELEVATOR_COMMAND_TOPIC, commands.append, stream_qos()
    )
    probe.create_subscription(DiagnosticArray, DIAGNOSTICS_TOPIC, diagnostics.append, stream_qos())
    state_pub = probe.create_publisher(VehicleState, STATE_TOPIC, stream_qos())
    ros.wait_for_publisher_match(state_pub)
    ros.spin_until(
        lambda: (
            probe.count_subscribers(DIAGNOSTICS_TOPIC) >= 1
            and probe.count_publishers(DIAGNOSTICS_TOPIC) >= 1
        ),
        what="diagnostics endpoints",
    )
    state_pub.publish(VehicleState(step=0, omega_z=0.02, alpha=0.01))
    ros.spin_until(lambda: len(commands) == 1, what="first command")
    good = commands[0]
    assert not good.hold and good.delta_e != 0.0
    state_pub.publish(VehicleState(step=1, omega_z=math.nan, alpha=0.01))
    ros.spin_until(lambda: len(commands) == 2, what="hold command")
    held = commands[1]
    assert held.hold
    assert held.delta_e == good.delta_e  # the last good command is held
    ros.spin_until(
        lambda: any(d.status[0].level == DiagnosticStatus.ERROR for d in diagnostics),
        what="an ERROR diagnostic",
    )
    error = next(d for d in diagnostics if d.status[0].level == DiagnosticStatus.ERROR)
    assert "non-finite" in error.status[0].message
    assert controller.supervisor.rejected_states == 1
    state_pub.publish(VehicleState(step=2, omega_z=0.02, alpha=0.01))
    ros.spin_until(lambda: len(commands) == 3, what="recovery command")
    assert not commands[2].hold
    ros.spin_until(
        lambda: diagnostics[-1].status[0].level == DiagnosticStatus.OK, what="diagnostic back to OK"
    )


def test_status_reports_a_mode_that_disagrees_with_the_configuration(
    ros: RosTestEnv, gains_file: Path
) -> None:
    # Trigger phase LATERAL_PUSH_DONE: mode 1 while the states are in BOLT_FIRED, where either
    # configuration agrees with the phase (the phase travels with the state).
    _controller, probe, statuses, commands, state_pub = _controller_and_probe(
        ros, gains_file, Parameter("trigger_phase", value=SeparationEvent.LATERAL_PUSH_DONE)
    )
    ros.wait_for_publisher_match(state_pub)
    ros.spin_until(
        lambda: probe.count_publishers(CONTROLLER_STATUS_TOPIC) >= 1, what="status endpoint"
    )
    # Mode 1 throughout (no switch); the configuration goes 1, 2, 2, 1.
    for step, configuration in enumerate((1, 2, 2, 1)):
        state = VehicleState(step=step, omega_z=0.01, alpha=0.0, configuration=configuration)
        state.separation_phase = SeparationEvent.BOLT_FIRED if step else SeparationEvent.ARMED
        state.header.stamp.nanosec = 1_000_000 * step
        state_pub.publish(state)
        answered = step + 1
        ros.spin_until(lambda: len(commands) == answered, what=f"command {step}")  # noqa: B023

    def by_step() -> dict[int, ControllerStatus]:
        return {status.header.stamp.nanosec // 1_000_000: status for status in statuses}

    ros.spin_until(lambda: 3 in by_step(), what="the status of step 3")
    seen = by_step()
    assert all(status.active_mode == ElevatorCommand.MODE_WITH_FAIRING for status in statuses)
    # step 0: periodic; steps 1 and 3: the agreement changed; step 2 (unchanged) publishes none.
    assert set(seen) <= {0, 1, 3} and {1, 3} <= set(seen)
    assert seen[1].mode_mismatch and not seen[3].mode_mismatch
    assert 0 not in seen or not seen[0].mode_mismatch


def test_controller_refuses_tampered_gains(tmp_path: Path, gains_file: Path) -> None:
    document = yaml.safe_load(gains_file.read_text())
    gain_set = document["/**"]["ros__parameters"]["gain_set"]
    first_mode = gain_set["mode_names"][0]
    gain_set["K"][first_mode] = [-v for v in gain_set["K"][first_mode]]  # destabilising edit
    tampered = tmp_path / "tampered.yaml"
    tampered.write_text(yaml.safe_dump(document))
    for argv in (
        [str(CONTROLLER), "--ros-args", "-p", f"gains_file:={tampered}"],
        [str(CONTROLLER), "--ros-args", "--params-file", str(tampered)],
    ):
        result = subprocess.run(argv, capture_output=True, text=True, timeout=60, check=False)
        assert result.returncode == 2, result.stderr
        assert "does not match the contents" in result.stderr


def test_simulator_names_a_bad_scenario() -> None:
    result = subprocess.run(
        [str(SIMULATOR), "--ros-args", "-p", "scenario:=no-such-scenario"],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert result.returncode == 2
    assert "no-such-scenario" in result.stderr


@pytest.mark.parametrize("executable", [SIMULATOR, CONTROLLER], ids=["simulator", "controller"])
def test_a_cpu_the_machine_lacks_is_refused_by_name(executable: Path) -> None:
    absent = max(os.sched_getaffinity(0)) + 1
    result = subprocess.run(
        [str(executable), "--ros-args", "-p", f"cpu_affinity:=[{absent}]"],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert result.returncode == 2, result.stderr
    assert f"'cpu_affinity': CPU {absent} not available to this process" in result.stderr


def test_scenario_cli_refuses_missing_gains_file(tmp_path: Path) -> None:
    result = subprocess.run(
        [
            sys.executable,
            str(SCENARIO),
            "--gains",
            str(tmp_path / "missing.yaml"),
            "--runs-dir",
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert result.returncode == 2
    assert "missing.yaml" in result.stderr


def test_the_simulator_waits_for_its_status_subscriber_when_asked(
    ros: RosTestEnv, gains_file: Path
) -> None:
    """``min_status_subscribers`` (``scenario`` sets 1, its monitor): no step before it is met."""
    controller, simulator = ros.loop_nodes(
        gains_file, LINEAR, 0.2, 0.1, Parameter("min_status_subscribers", value=1),
        state_subscribers=1,
    )  # fmt: skip
    for node in (controller, simulator):
        ros.adopt(node)
    ros.spin_for(1.0)
    assert simulator.phase is Phase.WAITING_FOR_PEERS and simulator.current is None
    statuses: list[DiagnosticArray] = []
    ros.node("monitor").create_subscription(
        DiagnosticArray, SIMULATOR_STATUS_TOPIC, statuses.append, run_status_qos()
    )
    ros.spin_until(lambda: simulator.phase is Phase.DONE, timeout_s=60.0, what="the run")
    assert simulator.exit_code == 0

    def done_heard() -> bool:
        values = {kv.key: kv.value for m in statuses for st in m.status for kv in st.values}
        return values.get("done") == "true"

    ros.spin_until(done_heard, timeout_s=10.0, what="the final status")


def test_simulator_refuses_to_share_its_domain_with_another_simulation(ros: RosTestEnv) -> None:
    intruder = ros.node("other_simulator")
    intruder.create_publisher(VehicleState, STATE_TOPIC, stream_qos())
    simulator = SimulatorNode(
        context=ros.context, parameter_overrides=[Parameter("scenario", value=LINEAR)]
    )
    ros.adopt(simulator)
    ros.spin_until(lambda: simulator.phase is Phase.DONE, what="the simulator to refuse")
    assert simulator.exit_code == 3
    assert simulator.current is None  # it never published a state


def test_realtime_mode_flies_the_whole_run(tmp_path: Path, gains_file: Path) -> None:
    run = run_scenario(tmp_path, "--gains", str(gains_file), "--mode", "realtime")
    log = read_flight(run / "bag")
    assert log.state_step.tolist() == list(range(501))
    assert log.command_step.size > 0
    # paced by the wall clock: every recorded command answers a state the simulator published
    assert set(log.command_step.tolist()) <= set(log.state_step.tolist())


def test_ctrl_c_stops_every_node_and_closes_the_bag(tmp_path: Path, gains_file: Path) -> None:
    code, _, stderr = interrupt_when_flying(
        [
            str(SCENARIO),
            "--scenario",
            LINEAR,
            "--duration-s",
            "60",
            "--runs-dir",
            str(tmp_path),
            "--gains",
            str(gains_file),
            "--progress-period-s",
            "0.2",
        ],
        lambda process: process.send_signal(signal.SIGINT),
        timeout_s=60,
    )
    assert code == 130, stderr
    (run,) = tmp_path.iterdir()
    assert (run / "bag" / "metadata.yaml").is_file()  # the recorder finished its bag
    summary = yaml.safe_load((run / "summary.json").read_text())
    assert summary["partial"] is True
    assert 0 < summary["states"] < 60001
    log = read_flight(run / "bag")
    assert log.state_step.tolist() == list(range(log.state_step.size))
    for name in ("simulator", "controller", "recorder"):
        assert (run / "logs" / f"{name}.log").is_file()
    assert summary["completed"] is False and summary["planned_steps"] == 60000
    # analyze says the flight was cut short, in its summary line and with a non-zero exit
    analyzed = subprocess.run(
        [str(ANALYZE), str(run), "--no-figures"],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert analyzed.returncode == EXIT_INCOMPLETE, analyzed.stdout + analyzed.stderr
    (line,) = [text for text in analyzed.stdout.splitlines() if " states (INCOMPLETE" in text]
    assert "cut short: last state step" in line and "of 60000" in line


def test_a_longer_recorded_run_has_every_step(tmp_path: Path, gains_file: Path) -> None:
    """Every state and command of a 4 s run is in the bag (a lagging recorder once lost some)."""
    run = run_scenario(tmp_path, "--gains", str(gains_file), duration_s=4.0)
    log = read_flight(run / "bag")
    assert log.state_step.tolist() == list(range(4001))
    assert log.command_step.tolist() == list(range(4001))
    recorder_log = (run / "logs" / "recorder.log").read_text()
    assert "lost=0 missed=0 unseen=0 bag=" in recorder_log


def test_scenario_refuses_gains_made_for_another_plant(tmp_path: Path) -> None:
    result = subprocess.run(
        [
            *(str(SCENARIO), "--scenario", "paper-3.1-linear"),
            *("--design", "default", "--runs-dir", str(tmp_path)),
        ],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert result.returncode == 2
    assert (
        "made for envelope:envelope-3000" in result.stderr and "--design paper-3.1" in result.stderr
    )
    assert not any(tmp_path.iterdir())  # nothing was started


#: The envelope-robust design with integral action (fairsep_montecarlo's test data).
ROBUST_GAINS = (
    Path(__file__).resolve().parents[2]
    / "ros2_ws/src/fairsep_montecarlo/test/data/gains_envelope_robust.yaml"
)


def _at_least(received: list[Any], count: int) -> bool:
    return len(received) >= count


def test_the_controller_flies_the_integrator_as_the_supervisor_does(ros: RosTestEnv) -> None:
    from fairsep_common.feedback import SwitchingStateFeedback  # noqa: PLC0415
    from fairsep_common.gains_file import load_gains_yaml  # noqa: PLC0415
    from fairsep_common.supervisor import SwitchingSupervisor  # noqa: PLC0415

    x_trim, u_trim = [0.0, 0.06, 0.0, 0.03], [-0.05, -0.004]
    _controller, probe, statuses, commands, state_pub = _controller_and_probe(
        ros,
        ROBUST_GAINS,
        Parameter("x_trim", value=x_trim),
        Parameter("u_trim_rad", value=u_trim),
        Parameter("status_period_steps", value=1),
    )
    gain_sets: list[GainSet] = []
    probe.create_subscription(GainSet, GAIN_SET_TOPIC, gain_sets.append, latched_qos())
    ros.spin_until(lambda: bool(gain_sets), what="the latched GainSet")
    gain_set = gain_sets[-1]
    assert gain_set.n_states == 3 and gain_set.integrator_state == "alpha_integral"
    assert gain_set.integrator_period == 1e-3 and gain_set.integrator_rule
    assert gain_set.has_lmi_region and gain_set.region_decay == 1.0
    assert gain_set.envelope_id == "envelope-3000" and len(gain_set.envelope_sha256) == 64
    # the same states through the supervisor the replay's controller would build
    design = load_gains_yaml(ROBUST_GAINS)
    offline = SwitchingSupervisor(
        law=SwitchingStateFeedback(design, None),
        x_trim=np.reshape(x_trim, (2, 2)),
        u_trim_rad=np.array(u_trim),
        u_limit_rad=math.radians(20.0),
    )
    ros.wait_for_publisher_match(state_pub)
    expected = []
    for step in range(1, 31):
        configuration = 1 if step <= 20 else 2  # the airframe changes; the gains do not
        state = VehicleState(step=step, omega_z=0.01, alpha=0.07, configuration=configuration)
        state.separation_phase = 0 if configuration == 1 else SeparationEvent.CLEAR_OF_BODY
        if configuration == 2:
            offline.on_separation_phase(SeparationEvent.CLEAR_OF_BODY)
        expected.append(
            offline.decide(np.array([0.01, 0.07]), step, 0.0, configuration=configuration)
        )
        state_pub.publish(state)
        ros.spin_until(partial(_at_least, commands, step), what=f"the command of step {step}")
    ros.spin_until(lambda: len(statuses) >= 30, what="a status per state")
    by_step = [s for s in statuses if len(s.integrator_state) == 1]
    assert len(by_step) == 30
    assert [c.delta_e for c in commands] == [d.delta_e_rad for d in expected]
    assert [s.integrator_state[0] for s in by_step] == [d.integrator_state[0] for d in expected]
    assert [s.lyapunov_value for s in by_step] == [d.lyapunov_value for d in expected]
    assert by_step[0].integrator_state[0] == 0.0
    assert by_step[19].integrator_state[0] == pytest.approx(19 * 1e-3 * (0.07 - 0.06))
