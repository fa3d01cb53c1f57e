"""`scenario`: fly one scenario end to end as ROS 2 processes and summarise the run.

Starts the recorder, the controller and the simulator exactly as ``ros2 run`` would (executables
found through the ament index, parameters passed with ``--ros-args``): ``--layout processes``
(default) runs simulator and controller as two processes, ``--layout composed`` hosts both in one
``flight`` process (fairsep_bringup.flight; docs/ros.md, "Layouts") with one params file keyed by
node name (``flight.yaml`` in the run directory). It talks to them only through
ROS (the recorder's and the simulator's latched run status topics, exit codes), shows a progress
bar from the simulator's status (sim time, real-time factor), stops everything cleanly (Ctrl-C
included: the recorder always closes its bag) and writes::

    runs/<UTC timestamp>-<scenario>/
        bag/            rosbag2 directory, MCAP storage
        logs/           each process's output
        flight.yaml     --layout composed: the params file of the flight process
        summary.json    peaks before/after the switch, switch time, steps, late/missed steps
        summary.txt     the same, for people
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import math
import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import IO

import rclpy
from ament_index_python.packages import PackageNotFoundError, get_package_prefix
from diagnostic_msgs.msg import DiagnosticArray
from rclpy._rclpy_pybind11 import RCLError
from rclpy.context import Context
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from fairsep_bringup.recorder_node import subscriber_node_name
from fairsep_common.bag.latency import state_command_latency
from fairsep_common.bag.reader import FlightLogError, format_summary, read_flight, summarise
from fairsep_common.bounded import BoundedInputError, regular_file, ros_domain_id
from fairsep_common.cli_args import MAX_WAIT_S, integer, positive, real
from fairsep_common.errors import FairsepError, GainFileError
from fairsep_common.exit_codes import (
    EXIT_FAILED,
    EXIT_INCOMPLETE,
    EXIT_INTERRUPTED,
    EXIT_INVALID_INPUT,
    EXIT_REFUSED,
)
from fairsep_common.gains_file import load_gains_yaml
from fairsep_common.ros.topics import (
    CONTROLLER_STATUS_TOPIC,
    DIAGNOSTICS_TOPIC,
    ELEVATOR_COMMAND_TOPIC,
    GAIN_SET_TOPIC,
    RECORDER_STATUS_TOPIC,
    SIMULATOR_STATUS_TOPIC,
    run_status_qos,
)
from fairsep_common.yaml_files import read_yaml
from fairsep_control.core.requests import load_design_request
from fairsep_sim.core.scenario import MAX_DURATION_S, load_scenario
from fairsep_sim.core.simulation import Simulation

#: Topics the controller publishes: the recorder must match them before the run starts.
CONTROLLER_TOPICS = {
    ELEVATOR_COMMAND_TOPIC,
    CONTROLLER_STATUS_TOPIC,
    GAIN_SET_TOPIC,
    DIAGNOSTICS_TOPIC,
}
#: The recorder's (hidden) node that owns its subscriptions.
RECORDER_SUBSCRIBER_NODE = subscriber_node_name("recorder")

#: Highest control rate a run may ask for [Hz] (the loop manages ~1-2 kHz; more is a typo).
MAX_CONTROL_RATE_HZ = 100_000.0
#: Where simulator and controller run: two processes, or composed in one (``flight``).
LAYOUTS = ("processes", "composed")
#: Children whose exit code is the run's (the simulator's codes, docs/ros.md).
SIMULATOR_CHILDREN = ("simulator", "flight")


class ScenarioRunError(RuntimeError):
    """A process of the run failed or the run could not be set up."""


def executable(package: str, name: str) -> Path:
    """Locate ``lib/<package>/<name>`` through the ament index, as ``ros2 run`` does."""
    try:
        prefix = Path(get_package_prefix(package))
    except PackageNotFoundError:
        raise ScenarioRunError(
            f"package {package!r} is not in the ament index (AMENT_PREFIX_PATH); source"
            " ros2_ws/install/setup.bash or run 'make setup'"
        ) from None
    path = prefix / "lib" / package / name
    if not os.access(path, os.X_OK):
        raise ScenarioRunError(f"{path}: executable {name!r} of {package!r} not found")
    return path


def ros_args(node_params: dict[str, object]) -> list[str]:
    """``--ros-args -p name:=value ...`` for the given parameters (YAML-typed values)."""
    args = ["--ros-args"]
    for name, value in node_params.items():
        if isinstance(value, bool):
            text = "true" if value else "false"
        elif isinstance(value, list | tuple) and value and all(isinstance(v, str) for v in value):
            text = "[" + ",".join("'" + v.replace("'", "''") + "'" for v in value) + "]"
        elif isinstance(value, list | tuple):
            text = "[" + ",".join(repr(float(v)) for v in value) + "]"
        elif isinstance(value, float | int):
            text = repr(value)
        else:  # a YAML single-quoted string: empty strings and 'true'/'1' stay strings
            text = "'" + str(value).replace("'", "''") + "'"
        args += ["-p", f"{name}:={text}"]
    return args


@dataclass
class Child:
    """A running node process and where its output goes."""

    name: str
    process: subprocess.Popen[bytes]
    log: IO[bytes]
    log_path: Path


class RunMonitor:
    """Follows the run over ROS: the recorder's and the simulator's latched status topics.

    A node of its own (own Context, spun in a daemon thread) subscribes to
    ``RECORDER_STATUS_TOPIC`` (which topics the recorder has matched) and
    ``SIMULATOR_STATUS_TOPIC`` (step, sim time, real-time factor, done).
    """

    def __init__(self) -> None:
        self._context = Context()
        rclpy.init(context=self._context, signal_handler_options=SignalHandlerOptions.NO)
        self._node = Node("_scenario_monitor", context=self._context, enable_rosout=False)
        self._changed = threading.Condition()
        self.matched: set[str] = set()
        self.simulator: dict[str, str] = {}
        self._node.create_subscription(
            DiagnosticArray, RECORDER_STATUS_TOPIC, self._on_recorder, run_status_qos()
        )
        self._node.create_subscription(
            DiagnosticArray, SIMULATOR_STATUS_TOPIC, self._on_simulator, run_status_qos()
        )
        self._executor = SingleThreadedExecutor(context=self._context)
        self._executor.add_node(self._node)
        self._thread = threading.Thread(target=self._spin, name="scenario-monitor", daemon=True)
        self._thread.start()

    def _spin(self) -> None:
        try:
            while self._context.ok():
                self._executor.spin_once(timeout_sec=0.1)
        except (ExternalShutdownException, RCLError):
            pass

    @staticmethod
    def _values(message: DiagnosticArray) -> dict[str, str]:
        return {kv.key: kv.value for status in message.status for kv in status.values}

    def _on_recorder(self, message: DiagnosticArray) -> None:
        matched = self._values(message).get("matched", "")
        with self._changed:
            self.matched = {topic for topic in matched.split(",") if topic}
            self._changed.notify_all()

    def _on_simulator(self, message: DiagnosticArray) -> None:
        with self._changed:
            self.simulator = self._values(message)
            self._changed.notify_all()

    def wait_for_matches(self, topics: set[str], timeout_s: float, child: Child) -> set[str]:
        """Wait until the recorder reports every topic matched (or timeout / its exit)."""
        deadline = time.monotonic() + timeout_s
        with _interrupts_deferred(), self._changed:
            while not topics <= self.matched and not _SIGNALS["pending"]:
                remaining = deadline - time.monotonic()
                if remaining <= 0.0 or child.process.poll() is not None:
                    break
                self._changed.wait(min(remaining, 0.1))
            return topics - self.matched

    def wait_for_status(self, timeout_s: float, after: dict[str, str] | None) -> dict[str, str]:
        """The simulator's newest status, waiting up to ``timeout_s`` for one newer than after."""
        deadline = time.monotonic() + timeout_s
        with _interrupts_deferred(), self._changed:
            while (
                self.simulator == (after or {})
                and time.monotonic() < deadline
                and not _SIGNALS["pending"]
            ):
                self._changed.wait(max(0.0, min(deadline - time.monotonic(), 0.1)))
            return dict(self.simulator)

    def close(self) -> None:
        """Stop spinning and shut the monitor's context down."""
        if self._context.ok():
            self._context.try_shutdown()
        self._thread.join(2.0)
        self._executor.shutdown()
        self._node.destroy_node()


def flight_params(
    simulator_params: dict[str, object],
    controller_params: dict[str, object],
    gains: str | None,
) -> dict[str, object]:
    """The params file of the composed ``flight`` process: one section per node name.

    A gains file (filed under ``/**`` by ``synthesize``) is moved under ``controller``: in one
    process a ``/**`` section would reach the simulator too, which refuses ``gain_set.*``. Its
    floats are written back with the shortest round-trip repr (bit for bit the same numbers).

    Raises:
        ScenarioRunError: the gains file cannot be read or holds no ``gain_set`` section.
    """
    controller: dict[str, object] = {}
    if gains:
        try:
            document = read_yaml(Path(gains), GainFileError, "gains file")
        except GainFileError as error:
            raise ScenarioRunError(str(error)) from None
        for section in document.values() if isinstance(document, dict) else ():
            parameters = section.get("ros__parameters") if isinstance(section, dict) else None
            if isinstance(parameters, dict) and "gain_set" in parameters:
                controller["gain_set"] = parameters["gain_set"]
                break
        else:
            raise ScenarioRunError(f"gains file {gains}: field gain_set missing")
    controller.update(controller_params)
    return {
        "simulator": {"ros__parameters": dict(simulator_params)},
        "controller": {"ros__parameters": controller},
    }


def write_flight_params(path: Path, document: dict[str, object]) -> None:
    """Write the composed layout's params file (YAML)."""
    import yaml  # noqa: PLC0415

    header = "# fairsep scenario --layout composed: parameters of the flight process, per node.\n"
    path.write_text(header + yaml.safe_dump(document, sort_keys=False, width=100))


def start(name: str, argv: list[str], log_dir: Path) -> Child:
    """Start a node process; its output goes to ``log_dir/<name>.log``."""
    log_path = log_dir / f"{name}.log"
    log = log_path.open("wb")
    process = subprocess.Popen(
        argv,
        stdout=log,
        stderr=subprocess.STDOUT,
        start_new_session=True,  # our Ctrl-C is forwarded deliberately, in order
    )
    return Child(name, process, log, log_path)


def stop(child: Child, timeout_s: float = 20.0) -> int:
    """SIGINT (clean shutdown), then SIGTERM, then SIGKILL; return the exit code."""
    for sig, wait_s in ((signal.SIGINT, timeout_s), (signal.SIGTERM, 5.0), (signal.SIGKILL, 5.0)):
        if child.process.poll() is not None:
            break
        child.process.send_signal(sig)
        try:
            child.process.wait(timeout=wait_s)
        except subprocess.TimeoutExpired:
            continue
    code = child.process.wait()
    child.log.close()
    return code


def progress_bar(fraction: float, width: int = 30) -> str:
    """A text progress bar."""
    filled = max(0, min(width, round(fraction * width)))
    return "[" + "#" * filled + "-" * (width - filled) + "]"


def follow_simulator(
    child: Child, monitor: RunMonitor, interactive: bool
) -> tuple[float, dict[str, str]]:
    """Draw progress from the simulator's status until it exits.

    Returns its final real-time factor (NaN when it ended without reporting ``done``) and its
    last status values (with ``done``: the loop figures, see :func:`loop_figures`).
    """
    status: dict[str, str] = {}
    while True:
        exited = child.process.poll() is not None
        newer = monitor.wait_for_status(2.0 if exited else 0.5, status)
        if newer != status and newer:
            status = newer
            fraction = int(status["step"]) / max(int(status["n_steps"]), 1)
            text = (
                f"{progress_bar(fraction)} sim t = {float(status['sim_time_s']):7.3f} s"
                f"  real-time factor {float(status['real_time_factor']):.2f}"
            )
            print("\r" + text if interactive else text, end="" if interactive else "\n", flush=True)
        if exited and (status.get("done") == "true" or newer == status):
            break
    if interactive:
        print()
    done = status.get("done") == "true"
    return (float(status["real_time_factor"]) if done else math.nan), status


def loop_figures(status: dict[str, str]) -> dict[str, object]:
    """The simulator's loop figures from its final status (docs/ros.md, "Realtime").

    ``round_trip_ms``: wall time in the simulator from publishing a step's state to receiving
    that step's command; ``fresh_share``: share of the steps flown with the command computed
    from their own state; ``late_steps`` (realtime: flown with the previous command) and
    ``missed_steps`` (lockstep: command timed out) as the simulator counted them;
    ``recorder_waits`` / ``recorder_wait_ms`` / ``recorder_timeouts``: how often the lockstep
    loop waited for a recorder a window behind (``flow_control``; after the last step, for the
    last state), the wall time that cost, and waits given up.
    """

    def number(key: str) -> float:
        try:
            return float(status[key])
        except (KeyError, ValueError):
            return math.nan

    def count(key: str) -> int | None:
        value = status.get(key)
        return int(value) if value is not None and value.isdigit() else None

    return {
        "mode": status.get("mode"),
        "fresh_share": number("fresh_share"),
        "late_steps": count("late_commands"),
        "missed_steps": count("missed_commands"),
        "handshake_timeouts": count("handshake_timeouts"),
        "round_trip_ms": {
            "p50": 1e3 * number("latency_p50_s"),
            "p99": 1e3 * number("latency_p99_s"),
            "max": 1e3 * number("latency_max_s"),
            "steps": count("latency_answered"),
        },
        "states_behind_schedule": count("behind_schedule"),
        "max_behind_schedule_ms": 1e3 * number("max_behind_schedule_s"),
        "schedule_slipped_ms": 1e3 * number("schedule_slipped_s"),
        "disturbance_messages": count("disturbance_messages"),
        "flow_control": status.get("flow_control") == "true",
        "recorder_waits": count("recorder_waits"),
        "recorder_wait_ms": 1e3 * number("recorder_wait_s"),
        "recorder_timeouts": count("recorder_timeouts"),
    }


def log_tail(child: Child, lines: int = 5) -> str:
    """The last lines of a child's log (to show a person why it failed)."""
    text = child.log_path.read_text(encoding="utf-8", errors="replace").splitlines()
    return "\n".join(f"  {line}" for line in text[-lines:])


def _base_plant(name: str) -> str:
    """Preset name of a plant spec: 'paper-3.2-nominal' -> 'paper-3.2', 'x/p.yaml' -> 'p'."""
    base = Path(name).name
    for suffix in (".yaml", ".yml"):
        base = base.removesuffix(suffix)
    return base.removesuffix("-nominal")


def design_plant_mismatch(args: argparse.Namespace, scenario_plant: str | None) -> str:
    """Why the gains do not belong to a linear scenario's plant ("" if they do, or not linear).

    The nonlinear scenario is calibrated to paper-3.2, so any design made for paper-3.2 fits it;
    a linear scenario flies exactly one preset, and gains designed for another (e.g. the default
    paper-3.2 design on the statically unstable paper-3.1 airframe) would diverge.
    """
    if scenario_plant is None:
        return ""
    try:
        if args.gains:
            design_plant, source = load_gains_yaml(args.gains).plant, f"gains {args.gains}"
        else:
            design_plant = load_design_request(args.design).plant
            source = f"design {args.design!r}"
    except FairsepError as error:
        return str(error)
    if _base_plant(design_plant) == _base_plant(scenario_plant):
        return ""
    return (
        f"the scenario flies plant {scenario_plant} but {source} was made for {design_plant};"
        " choose a design for that plant (e.g. --design paper-3.1 for paper-3.1-linear)"
    )


def controller_trim_parameters(simulation: Simulation) -> dict[str, object]:
    """The controller's operating-point parameters for a scenario (one source of truth).

    The scenario's trim schedule by name (the controller loads and verifies the file), or the
    fixed per-mode points with their id (``trim_id``), so an edited value is refused.

    Raises:
        SimulationError: the scenario's schedule cannot be loaded.
    """
    points = simulation.controller_trim()
    if simulation.scenario.trim_schedule is not None:
        return {"trim_schedule": simulation.scenario.trim_schedule}
    x_trim, u_trim = points.fixed_rows()
    return {
        "x_trim": [float(v) for v in x_trim.ravel()],
        "u_trim_rad": [float(v) for v in u_trim],
        "trim_id": points.id,
    }


def run_scenario(args: argparse.Namespace) -> int:
    """Fly the scenario; return the process exit code."""
    try:
        scenario = load_scenario(args.scenario)
        probe = Simulation(
            scenario,
            control_rate_hz=args.control_rate_hz,
            substeps=args.substeps,
            separation_time_s=args.separation_time_s,
            duration_s=args.duration_s,
        )
    except FairsepError as error:
        print(f"scenario: {error}", file=sys.stderr)
        return EXIT_INVALID_INPUT
    if probe.separation_time_s >= probe.duration_s:
        print(
            f"scenario: --separation-time-s {probe.separation_time_s:g} must lie inside the run"
            f" (duration {probe.duration_s:g} s): no separation would be flown",
            file=sys.stderr,
        )
        return EXIT_INVALID_INPUT
    try:
        trim_parameters = controller_trim_parameters(probe)
    except FairsepError as error:
        print(f"scenario: {error}", file=sys.stderr)
        return EXIT_INVALID_INPUT
    if mismatch := design_plant_mismatch(args, scenario.plant.name if scenario.plant else None):
        print(f"scenario: {mismatch}", file=sys.stderr)
        return EXIT_INVALID_INPUT
    stamp = dt.datetime.now(dt.UTC).strftime("%Y%m%dT%H%M%SZ")
    run_dir = Path(args.runs_dir) / f"{stamp}-{scenario.name}"
    log_dir = run_dir / "logs"
    log_dir.mkdir(parents=True, exist_ok=False)
    bag_dir = run_dir / "bag"

    composed = args.layout == "composed"
    if composed:
        flight = executable("fairsep_bringup", "flight")
    else:
        simulator = executable("fairsep_sim", "simulator")
        controller = executable("fairsep_control", "controller")
    recorder = executable("fairsep_bringup", "recorder")
    controller_params: dict[str, object] = {
        "use_sim_time": True,
        **trim_parameters,
        "design": args.design,
    }
    if args.mode == "realtime" and args.realtime_priority:
        controller_params["realtime_priority"] = int(args.realtime_priority)
    controller_params.update(args.controller_param)
    controller_argv: list[str] = []
    if not composed:
        controller_argv = [str(controller)]
        if args.gains:
            controller_argv += ["--ros-args", "--params-file", str(Path(args.gains).resolve())]
            controller_argv += ros_args(controller_params)[1:]
        else:
            controller_argv += ros_args(controller_params)
    simulator_params: dict[str, object] = {
        "scenario": args.scenario,
        "mode": args.mode,
        "control_rate_hz": float(args.control_rate_hz),
        "substeps": int(args.substeps),
        "duration_s": float(probe.duration_s),
        "separation_time_s": float(probe.separation_time_s),
        "min_state_subscribers": 1 if args.no_record else 2,
        # The monitor (follow_simulator) must be matched before step 0: a short fast run once
        # ended before it had discovered the simulator, and scenario saw no status at all.
        "min_status_subscribers": 1,
        "wait_for_subscriber_node": "" if args.no_record else RECORDER_SUBSCRIBER_NODE,
        "start_delay_s": 0.0 if args.no_record else 0.5,
        "progress_period_s": float(args.progress_period_s),
        "departure_timeout_s": float(args.departure_timeout_s),
    }
    if args.mode == "realtime" and args.realtime_priority:
        simulator_params["realtime_priority"] = int(args.realtime_priority)
    simulator_params.update(args.simulator_param)
    children: list[Child] = []
    interrupted = False
    code = 0
    sim_code: int | None = None
    final_rtf = math.nan
    final_status: dict[str, str] = {}
    monitor = RunMonitor()
    try:
        if not args.no_record:
            recorder_child = start(
                "recorder",
                [
                    str(recorder),
                    *ros_args(
                        {"output_dir": str(bag_dir), "use_sim_time": True}
                        | dict(args.recorder_param)
                    ),
                ],
                log_dir,
            )
            children.append(recorder_child)
        if composed:
            # One process, one DDS participant: the simulator waits for the recorder's
            # subscriptions (wait_for_subscriber_node) and for its own writers to match them;
            # the controller's writers live in the same participant and match with them.
            params_path = run_dir / "flight.yaml"
            write_flight_params(
                params_path, flight_params(simulator_params, controller_params, args.gains)
            )
            argv = [str(flight), "--ros-args", "--params-file", str(params_path)]
            sim = start("flight", argv, log_dir)
        else:
            children.append(start("controller", controller_argv, log_dir))
        if not args.no_record and not composed:
            # The recorder must have matched the controller's publishers before step 0: DDS
            # discovery between two processes that start together can take a few seconds.
            missing = monitor.wait_for_matches(
                CONTROLLER_TOPICS, args.discovery_timeout_s, recorder_child
            )
            if missing:
                raise ScenarioRunError(
                    f"the recorder did not match {sorted(missing)} within"
                    f" {args.discovery_timeout_s:g} s (logs: {log_dir})"
                )
        if not composed:
            sim = start("simulator", [str(simulator), *ros_args(simulator_params)], log_dir)
        children.append(sim)
        print(f"fairsep: flying {scenario.name} ({probe.n_steps} steps) -> {run_dir}", flush=True)
        final_rtf, final_status = follow_simulator(sim, monitor, interactive=sys.stdout.isatty())
        sim_code = sim.process.wait()
        if sim_code != 0:
            print(
                f"scenario: {sim.name} exited with code {sim_code}"
                f" (log: {log_dir}/{sim.name}.log)"
                f"\n{log_tail(sim)}",
                file=sys.stderr,
            )
            # Refused (3) and incomplete (4) mean the same for the run; anything else: failed.
            code = sim_code if sim_code in (EXIT_REFUSED, EXIT_INCOMPLETE) else EXIT_FAILED
    except KeyboardInterrupt:
        interrupted = True
        print("\nscenario: interrupted; stopping nodes and closing the bag", file=sys.stderr)
        code = EXIT_INTERRUPTED
    except ScenarioRunError as error:
        print(f"scenario: {error}", file=sys.stderr)
        code = EXIT_INVALID_INPUT
    finally:
        for child in reversed(children):  # simulator, controller, recorder last
            exit_code = stop(child)
            if (
                exit_code not in (0, -signal.SIGINT)
                and child.name not in SIMULATOR_CHILDREN
                and not interrupted
            ):
                print(
                    f"scenario: {child.name} exited with code {exit_code}"
                    f" (log: {log_dir}/{child.name}.log)",
                    file=sys.stderr,
                )
                code = code or EXIT_FAILED
        monitor.close()
    if args.no_record or not bag_dir.exists():
        return code
    try:
        summary = summarise(read_flight(bag_dir))
    except FlightLogError as error:
        print(f"scenario: {error}", file=sys.stderr)
        return code or EXIT_FAILED
    summary["scenario"] = scenario.name
    summary["real_time_factor"] = final_rtf if not interrupted else math.nan
    summary["loop"] = loop_figures(final_status)
    summary["state_to_command_latency_ms"] = state_command_latency(bag_dir)
    summary["partial"] = interrupted
    # What `analyze` judges a cut-short flight by: the steps planned and whether all were flown.
    summary["planned_steps"] = int(probe.n_steps)
    summary["completed"] = not interrupted and sim_code == 0 and math.isfinite(final_rtf)
    # A completed flight whose bag lacks states (a recorder that stopped or fell behind) is not
    # a complete record: say so and exit as for a cut-short run (analyze judges it the same way).
    flown_states = int(probe.n_steps) + 1  # steps 0..n
    summary["states_not_recorded"] = (
        max(flown_states - summary["states"], 0) if summary["completed"] else None
    )
    if summary["states_not_recorded"]:
        print(
            f"scenario: the bag holds {summary['states']} of the {flown_states} states flown"
            f" (log: {log_dir}/recorder.log)",
            file=sys.stderr,
        )
        code = code or EXIT_INCOMPLETE
    (run_dir / "summary.json").write_text(json.dumps(summary, indent=2, allow_nan=True) + "\n")
    loop = summary["loop"]
    latency = summary["state_to_command_latency_ms"]
    text = (
        format_summary(summary)
        + f"\nreal-time factor {summary['real_time_factor']:.2f} ({args.mode}),"
        + f" steps flown with their own command {100 * loop['fresh_share']:.2f} %"
        + f"\nstate->command latency (bag publish stamps) p50 {latency['p50_ms']:.3f} ms,"
        + f" p99 {latency['p99_ms']:.3f} ms, max {latency['max_ms']:.3f} ms;"
        + f" round trip in the simulator p50 {loop['round_trip_ms']['p50']:.3f} ms,"
        + f" p99 {loop['round_trip_ms']['p99']:.3f} ms, max {loop['round_trip_ms']['max']:.3f} ms\n"
    )
    (run_dir / "summary.txt").write_text(text)
    print(text, end="")
    print(f"run: {run_dir}")
    return code


def node_parameter(text: str) -> tuple[str, object]:
    """``NAME:=VALUE`` (VALUE as YAML: 1.5, [0.1, 0.2], true, text) -> (name, value)."""
    import yaml  # noqa: PLC0415

    name, sep, value = text.partition(":=")
    if not sep or not name:
        raise argparse.ArgumentTypeError(f"{text!r}: expected NAME:=VALUE")
    try:
        parsed = yaml.safe_load(value)
    except yaml.YAMLError:
        raise argparse.ArgumentTypeError(f"{text!r}: VALUE is not YAML") from None
    return name, parsed if parsed is not None else ""


def parser() -> argparse.ArgumentParser:
    """Command-line interface."""
    cli = argparse.ArgumentParser(prog="scenario", description=__doc__.split("\n")[0])
    cli.add_argument(
        "--scenario", default="separation-nonlinear", help="scenario name or YAML file"
    )
    cli.add_argument(
        "--gains", help="gains YAML written by 'synthesize' (default: synthesise --design)"
    )
    cli.add_argument(
        "--design", default="default", help="design to synthesise when --gains is absent"
    )
    cli.add_argument("--mode", choices=("lockstep", "realtime"), default="lockstep")
    cli.add_argument(
        "--layout",
        choices=LAYOUTS,
        default="processes",
        help="processes: simulator and controller as two processes; composed: both in one"
        " 'flight' process, one hot loop (docs/ros.md, 'Layouts'; make run uses it)",
    )
    cli.add_argument(
        "--realtime-priority",
        type=int,
        default=0,
        choices=range(100),
        metavar="0..99",
        help="--mode realtime: run simulator and controller under SCHED_FIFO at this priority"
        " (docs/ros.md, 'Realtime'); 0 = normal scheduling",
    )
    cli.add_argument("--control-rate-hz", type=positive(MAX_CONTROL_RATE_HZ), default=1000.0)
    cli.add_argument("--substeps", type=integer(1, 10_000), default=4)
    cli.add_argument(
        "--duration-s",
        type=positive(MAX_DURATION_S),
        default=None,
        help=f"default: the scenario's; at most {MAX_DURATION_S:g} s (bounds the recording)",
    )
    cli.add_argument(
        "--separation-time-s",
        type=real(0.0),
        default=None,
        help="default: the scenario's; must lie inside the run (< the duration)",
    )
    cli.add_argument("--runs-dir", default="runs")
    cli.add_argument(
        "--controller-param",
        type=node_parameter,
        action="append",
        default=[],
        metavar="NAME:=VALUE",
        help="a controller node parameter, overriding the runner's (repeatable; montecarlo"
        " refly passes the nominal trims and trigger phase this way)",
    )
    cli.add_argument(
        "--simulator-param",
        type=node_parameter,
        action="append",
        default=[],
        metavar="NAME:=VALUE",
        help="a simulator node parameter, overriding the runner's (repeatable)",
    )
    cli.add_argument(
        "--recorder-param",
        type=node_parameter,
        action="append",
        default=[],
        metavar="NAME:=VALUE",
        help="a recorder node parameter, overriding the runner's (repeatable; e.g."
        " stream_reliability:=reliable)",
    )
    cli.add_argument("--progress-period-s", type=positive(MAX_WAIT_S), default=1.0)
    cli.add_argument("--no-record", action="store_true", help="do not start the recorder")
    cli.add_argument(
        "--departure-timeout-s",
        type=float,
        default=5.0,
        help="wall time without any command after which the simulator ends the run (exit 4)",
    )
    cli.add_argument(
        "--domain-id",
        type=integer(0, 232),
        default=None,
        help="ROS_DOMAIN_ID for the run's nodes (default: the environment's, else 0)",
    )
    cli.add_argument(
        "--discovery-timeout-s",
        type=positive(MAX_WAIT_S),
        default=30.0,
        help="wall time allowed for the nodes to discover each other",
    )
    return cli


#: "deferring": the main thread is inside :func:`_interrupts_deferred`; "pending": a SIGINT or
#: SIGTERM arrived meanwhile. Plain flags, no locks: a signal handler must not wait on one the
#: interrupted main thread may hold.
_SIGNALS = {"deferring": False, "pending": False}


@contextmanager
def _interrupts_deferred() -> Iterator[None]:
    """Hold Ctrl-C/SIGTERM back while the main thread waits on a Condition, then raise it.

    A KeyboardInterrupt raised inside ``Condition.wait`` can land after the lock was released
    and before it is re-acquired; the ``with`` block then fails to release it ("cannot release
    un-acquired lock", exit 1 instead of 130). Inside this section the handler only sets
    a flag (the waits poll it every <= 0.1 s); the interrupt is raised once outside.
    """
    _SIGNALS["deferring"] = True
    try:
        yield
    finally:
        _SIGNALS["deferring"] = False
    if _SIGNALS["pending"]:
        _SIGNALS["pending"] = False
        raise KeyboardInterrupt


def _raise_interrupt(signum: int, frame: object) -> None:
    if _SIGNALS["deferring"]:
        _SIGNALS["pending"] = True
        return
    raise KeyboardInterrupt


def main(argv: list[str] | None = None) -> None:
    """Entry point of the ``scenario`` executable."""
    args = parser().parse_args(argv)
    if args.domain_id is not None:
        if not 0 <= args.domain_id <= 232:
            print(f"scenario: --domain-id {args.domain_id}: must be 0..232", file=sys.stderr)
            sys.exit(EXIT_INVALID_INPUT)
        os.environ["ROS_DOMAIN_ID"] = str(args.domain_id)  # inherited by the node processes
    try:  # before any run directory: a domain the middleware cannot open, a FIFO as gains
        ros_domain_id()
        if args.gains:
            regular_file(args.gains, "--gains")
    except BoundedInputError as error:
        print(f"scenario: {error}", file=sys.stderr)
        sys.exit(EXIT_INVALID_INPUT)
    # Ctrl-C reaches only us (children run in their own sessions); we stop them in order.
    signal.signal(signal.SIGTERM, _raise_interrupt)
    if signal.getsignal(signal.SIGINT) is not signal.SIG_IGN:  # keep an inherited "ignore"
        signal.signal(signal.SIGINT, _raise_interrupt)
    sys.exit(run_scenario(args))


__all__ = ["main", "run_scenario"]

if __name__ == "__main__":
    main()
