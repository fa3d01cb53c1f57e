"""`scenario`: fly one scenario end to end as ROS 2 processes and summarise the run.

Starts the recorder, the controller and the simulator exactly as ``ros2 run`` would (executables
found through the ament index, parameters passed with ``--ros-args``): ``--layout processes``
(default) runs simulator and controller as two processes, ``--layout composed`` hosts both in one
``flight`` process (fairsep_bringup.composed_flight; docs/ros.md, "Layouts") with one params file
keyed by node name (``flight.yaml`` in the run directory). It talks to them only through ROS
(the recorder's and the simulator's latched run status topics, exit codes), shows a progress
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
import os
import signal
import sys
from dataclasses import dataclass
from pathlib import Path

from fairsep_bringup.deferred_interrupts import raise_interrupt
from fairsep_bringup.node_processes import (
    Child,
    ScenarioRunError,
    executable,
    log_tail,
    ros_args,
    start,
    stop,
)
from fairsep_bringup.recorder_node import subscriber_node_name
from fairsep_bringup.run_monitor import RunMonitor, follow_simulator
from fairsep_bringup.run_parameters import (
    CPU_AFFINITY_CHOICES,
    controller_parameters,
    controller_trim_parameters,
    design_plant_mismatch,
    flight_params,
    simulator_parameters,
    write_flight_params,
)
from fairsep_bringup.run_summary import FlightOutcome, summarise_run
from fairsep_common.bounded import BoundedInputError, regular_file, ros_domain_id
from fairsep_common.cli_args import MAX_WAIT_S, integer, positive, real
from fairsep_common.errors import FairsepError
from fairsep_common.exit_codes import (
    EXIT_FAILED,
    EXIT_INCOMPLETE,
    EXIT_INTERRUPTED,
    EXIT_INVALID_INPUT,
    EXIT_REFUSED,
)
from fairsep_common.ros.topics import (
    CONTROLLER_STATUS_TOPIC,
    DIAGNOSTICS_TOPIC,
    ELEVATOR_COMMAND_TOPIC,
    GAIN_SET_TOPIC,
)
from fairsep_sim.core.scenario import MAX_DURATION_S, load_scenario
from fairsep_sim.core.simulation import Simulation

__all__ = ["main", "run_scenario"]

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
#: The nodes each child process hosts (the run's own publishers: fairsep_bringup.run_sources).
CHILD_NODES = {
    "recorder": ("recorder", RECORDER_SUBSCRIBER_NODE),
    "controller": ("controller",),
    "simulator": ("simulator",),
    "flight": ("simulator", "controller"),
}


@dataclass(frozen=True)
class RunPlan:
    """A run to fly: its scenario, its directory and each node's parameters."""

    scenario_name: str
    planned_steps: int
    run_dir: Path
    simulator_params: dict[str, object]
    controller_params: dict[str, object]

    @property
    def log_dir(self) -> Path:
        """Each process's output (``<name>.log``)."""
        return self.run_dir / "logs"

    @property
    def bag_dir(self) -> Path:
        """The recorder's rosbag2 directory."""
        return self.run_dir / "bag"


def run_scenario(args: argparse.Namespace) -> int:
    """Fly the scenario; return the process exit code."""
    plan = plan_run(args)
    if isinstance(plan, int):
        return plan
    outcome = fly(args, plan)
    if args.no_record or not plan.bag_dir.exists():
        return outcome.code
    return summarise_run(plan.run_dir, plan.scenario_name, args.mode, plan.planned_steps, outcome)


def plan_run(args: argparse.Namespace) -> RunPlan | int:
    """Check the scenario and design, make the run directory; or the exit code of a refusal."""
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
    if args.design is None:
        args.design = scenario.design or "default"
    try:
        trim_parameters = controller_trim_parameters(probe)
    except FairsepError as error:
        print(f"scenario: {error}", file=sys.stderr)
        return EXIT_INVALID_INPUT
    if mismatch := design_plant_mismatch(args, scenario.plant.name if scenario.plant else None):
        print(f"scenario: {mismatch}", file=sys.stderr)
        return EXIT_INVALID_INPUT
    stamp = dt.datetime.now(dt.UTC).strftime("%Y%m%dT%H%M%SZ")
    plan = RunPlan(
        scenario_name=scenario.name,
        planned_steps=int(probe.n_steps),
        run_dir=Path(args.runs_dir) / f"{stamp}-{scenario.name}",
        simulator_params=simulator_parameters(args, probe, RECORDER_SUBSCRIBER_NODE),
        controller_params=controller_parameters(args, trim_parameters),
    )
    try:
        plan.log_dir.mkdir(parents=True, exist_ok=False)
    except OSError as error:
        print(
            f"scenario: cannot create the run directory {plan.run_dir}: {error.strerror or error}",
            file=sys.stderr,
        )
        return EXIT_INVALID_INPUT
    return plan


def fly(args: argparse.Namespace, plan: RunPlan) -> FlightOutcome:
    """Start the nodes, follow the flight to its end, stop every node (recorder last)."""
    executables = node_executables(args.layout == "composed")
    outcome = FlightOutcome()
    children: list[Child] = []
    monitor = RunMonitor()
    try:
        sim = start_nodes(args, plan, executables, monitor, children)
        print(
            f"fairsep: flying {plan.scenario_name} ({plan.planned_steps} steps) -> {plan.run_dir}",
            flush=True,
        )
        outcome.real_time_factor, outcome.final_status = follow_simulator(
            sim, monitor, interactive=sys.stdout.isatty()
        )
        outcome.sim_code = sim.process.wait()
        if outcome.sim_code != 0:
            print(
                f"scenario: {sim.name} exited with code {outcome.sim_code}"
                f" (log: {plan.log_dir}/{sim.name}.log)"
                f"\n{log_tail(sim)}",
                file=sys.stderr,
            )
            # Refused (3) and incomplete (4) mean the same for the run; anything else: failed.
            refused = outcome.sim_code in (EXIT_REFUSED, EXIT_INCOMPLETE)
            outcome.code = outcome.sim_code if refused else EXIT_FAILED
    except KeyboardInterrupt:
        outcome.interrupted = True
        print("\nscenario: interrupted; stopping nodes and closing the bag", file=sys.stderr)
        outcome.code = EXIT_INTERRUPTED
    except ScenarioRunError as error:
        print(f"scenario: {error}", file=sys.stderr)
        outcome.code = EXIT_INVALID_INPUT
    finally:
        stop_nodes(children, outcome, plan.log_dir)
        monitor.close()
    outcome.foreign_sources = monitor.sources.report()
    return outcome


def node_executables(composed: bool) -> dict[str, Path]:
    """The run's executables by process name (``flight`` composed; else simulator, controller).

    Raises:
        ScenarioRunError: one is not in the ament index.
    """
    found: dict[str, Path] = {}
    if composed:
        found["flight"] = executable("fairsep_bringup", "flight")
    else:
        found["simulator"] = executable("fairsep_sim", "simulator")
        found["controller"] = executable("fairsep_control", "controller")
    found["recorder"] = executable("fairsep_bringup", "recorder")
    return found


def start_nodes(
    args: argparse.Namespace,
    plan: RunPlan,
    executables: dict[str, Path],
    monitor: RunMonitor,
    children: list[Child],
) -> Child:
    """Start recorder, controller and simulator (or flight) in order; the simulator's child.

    Every child started is appended to ``children`` (stopped in reverse order).

    Raises:
        ScenarioRunError: the recorder did not match the controller's topics in time.
    """
    log_dir = plan.log_dir
    recorder_child: Child | None = None
    if not args.no_record:
        recorder_params = {"output_dir": str(plan.bag_dir), "use_sim_time": True}
        recorder_argv = [
            str(executables["recorder"]),
            *ros_args(recorder_params | dict(args.recorder_param)),
        ]
        recorder_child = start("recorder", recorder_argv, log_dir)
        _adopt(recorder_child, monitor, children)
    if args.layout == "composed":
        # One process, one DDS participant: the simulator waits for the recorder's
        # subscriptions (wait_for_subscriber_node) and for its own writers to match them;
        # the controller's writers live in the same participant and match with them.
        params_path = plan.run_dir / "flight.yaml"
        write_flight_params(
            params_path, flight_params(plan.simulator_params, plan.controller_params, args.gains)
        )
        argv = [str(executables["flight"]), "--ros-args", "--params-file", str(params_path)]
        sim = start("flight", argv, log_dir)
        monitor.trust(sim, CHILD_NODES[sim.name])
    else:
        controller_argv = [str(executables["controller"])]
        if args.gains:
            controller_argv += ["--ros-args", "--params-file", str(Path(args.gains).resolve())]
            controller_argv += ros_args(plan.controller_params)[1:]
        else:
            controller_argv += ros_args(plan.controller_params)
        _adopt(start("controller", controller_argv, log_dir), monitor, children)
        if recorder_child is not None:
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
        simulator_argv = [str(executables["simulator"]), *ros_args(plan.simulator_params)]
        sim = start("simulator", simulator_argv, log_dir)
        monitor.trust(sim, CHILD_NODES[sim.name])
    children.append(sim)
    return sim


def _adopt(child: Child, monitor: RunMonitor, children: list[Child]) -> None:
    """A child started: stopped at the end, and its messages believed by the monitor."""
    children.append(child)
    monitor.trust(child, CHILD_NODES[child.name])


def stop_nodes(children: list[Child], outcome: FlightOutcome, log_dir: Path) -> None:
    """Stop the children in reverse order (recorder last); a failed node fails the run."""
    for child in reversed(children):  # simulator, controller, recorder last
        exit_code = stop(child)
        if (
            exit_code not in (0, -signal.SIGINT)
            and child.name not in SIMULATOR_CHILDREN
            and not outcome.interrupted
        ):
            print(
                f"scenario: {child.name} exited with code {exit_code}"
                f" (log: {log_dir}/{child.name}.log)",
                file=sys.stderr,
            )
            outcome.code = outcome.code or EXIT_FAILED


def node_parameter(text: str) -> tuple[str, object]:
    """``NAME:=VALUE`` (VALUE as YAML: 1.5, [0.1, 0.2], true, text) -> (name, value)."""
    from fairsep_common.bounded import BoundedInputError  # noqa: PLC0415
    from fairsep_common.yaml_files import parse_yaml  # noqa: PLC0415

    name, sep, value = text.partition(":=")
    if not sep or not name:
        raise argparse.ArgumentTypeError(f"{text!r}: expected NAME:=VALUE")
    try:
        parsed = parse_yaml(value, f"{name}:=VALUE", BoundedInputError)
    except BoundedInputError as error:
        raise argparse.ArgumentTypeError(f"{text!r}: VALUE is not bounded YAML ({error})") from None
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
        "--design",
        default=None,
        help="design to synthesise when --gains is absent (default: the scenario's own design,"
        " e.g. paper-3.2-disk for the paper's linear cases, else 'default')",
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
    cli.add_argument(
        "--cpu-affinity",
        choices=CPU_AFFINITY_CHOICES,
        default="auto",
        help="auto: in the processes layout, pin the simulator to the first CPU this process may"
        " use and the controller to the second (docs/ros.md, 'CPU affinity'); none: no pinning"
        " (--simulator-param / --controller-param cpu_affinity:=[N] pin by hand)",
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
    signal.signal(signal.SIGTERM, raise_interrupt)
    if signal.getsignal(signal.SIGINT) is not signal.SIG_IGN:  # keep an inherited "ignore"
        signal.signal(signal.SIGINT, raise_interrupt)
    sys.exit(run_scenario(args))


if __name__ == "__main__":
    main()
