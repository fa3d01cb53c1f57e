"""`replay`: fly a recorded flight again with a controller under test (SIL replay).

Republishes a bag's VehicleState and SeparationEvent messages (the recorded CDR bytes, unchanged)
and /clock with their recorded sim time, in the simulator's order: separation events of the step
(then, in ``fast`` pace, a wait for the controller's ControllerStatus acknowledging the phase),
/clock, state. Paces:

- ``fast`` (default): as fast as the controller answers: the state of step k+1 is sent once the
  ElevatorCommand of step k arrived (or ``answer_timeout_s`` passed; counted), so nothing is
  dropped and the switch step is the recorded one.
- ``recorded``: at the recorded sim-time pace (wall clock, ``rate`` times real time); answers are
  collected, not awaited.

The controller is whatever listens (start it with ``use_sim_time:=true``,
``simulator_node:=replay`` and the recorded operating points), or ``--controller GAINS``
starts the installed ``controller`` with the gains file (``default`` = the default design) and
the recorded GainSet's x_trim, u_trim and u_limit.
``--diff`` compares the new commands with the recorded ones per step and writes
``diff.json`` and ``diff.md`` (default: ``RUN/replay/``).

Only the loop's own messages are replayed and compared (the genuine record,
:mod:`fairsep_analysis.record_checks`: one state per step, the simulator's separation events,
the controller's GainSet); what else the bag holds is logged.

Exit status: 0 = replayed (whatever the difference), 2 = bad input (one line on stderr),
3 = no controller answered, 4 = replayed, but the record is disputed (foreign messages the
comparison depends on; one line on stderr names them).
"""

from __future__ import annotations

import argparse
import json
import math
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
import rclpy
from rclpy.executors import Executor, ExternalShutdownException
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.utilities import remove_ros_args
from rosgraph_msgs.msg import Clock

from fairsep_analysis.analyze_cli import resolve_run
from fairsep_analysis.command_diff import NewCommand, diff_commands, format_diff
from fairsep_analysis.record_checks import genuine_record
from fairsep_common.bag.reader import SEPARATION_TYPE, STATE_TYPE, FlightLog, read_flight
from fairsep_common.cli_args import MAX_WAIT_S, positive, real
from fairsep_common.errors import FairsepError
from fairsep_common.exit_codes import (
    EXIT_INCOMPLETE,
    EXIT_INTERRUPTED,
    EXIT_INVALID_INPUT,
    EXIT_REFUSED,
)
from fairsep_common.ros.executors import make_executor
from fairsep_common.ros.parameters import (
    ParameterError,
    declare,
    descriptor,
    init_or_refuse,
    refuse_unknown_parameters,
)
from fairsep_common.ros.stamps import time_msg
from fairsep_common.ros.topics import (
    CLOCK_TOPIC,
    CONTROLLER_STATUS_TOPIC,
    ELEVATOR_COMMAND_TOPIC,
    GAIN_SET_TOPIC,
    SEPARATION_TOPIC,
    STATE_TOPIC,
    clock_qos,
    latched_qos,
    separation_qos,
    stream_qos,
)
from fairsep_common.trim_schedule import OperatingPoints, schedule_file_text
from fairsep_msgs.msg import (
    ControllerStatus,
    ElevatorCommand,
    GainSet,
    SeparationEvent,
    VehicleState,
)

PACES = ("fast", "recorded")
EXIT_NO_ANSWER = EXIT_REFUSED

BAG = descriptor("run directory (with bag/) or bag directory to replay")
PACE = descriptor(
    "fast: as fast as the controller answers; recorded: at the recorded sim-time pace",
    constraints="fast or recorded",
)
RATE = descriptor("recorded pace: times real time", constraints="> 0")
ANSWER_TIMEOUT = descriptor("fast pace: wall time to wait for each step's command [s]")
HANDSHAKE_TIMEOUT = descriptor("fast pace: wall time to wait for a phase acknowledgement [s]")
DISCOVERY_TIMEOUT = descriptor("wall time to wait for a controller before giving up [s]")
SETTLE = descriptor("settle time after the controller is discovered [s]")


class ReplayError(RuntimeError):
    """Bad replay input (the message names it)."""


#: The replay node's name: a controller replayed against must trust it (``simulator_node``).
REPLAY_NODE_NAME = "replay"


class ReplayNode(Node):
    """Publishes a recorded flight; see the module docstring."""

    def __init__(self, **node_options: Any) -> None:
        super().__init__(REPLAY_NODE_NAME, **node_options)
        self.bag_path = str(declare(self, "bag", "", BAG))
        self.pace = str(declare(self, "pace", "fast", PACE))
        self.rate = float(declare(self, "rate", 1.0, RATE))
        self.answer_timeout_s = float(declare(self, "answer_timeout_s", 1.0, ANSWER_TIMEOUT))
        self.handshake_timeout_s = float(
            declare(self, "handshake_timeout_s", 1.0, HANDSHAKE_TIMEOUT)
        )
        self.discovery_timeout_s = float(
            declare(self, "discovery_timeout_s", 30.0, DISCOVERY_TIMEOUT)
        )
        self.settle_s = float(declare(self, "settle_s", 0.5, SETTLE))
        refuse_unknown_parameters(self)
        if self.pace not in PACES:
            raise ReplayError(f"parameter 'pace' must be one of {PACES}, got {self.pace!r}")
        for name, value in (
            ("rate", self.rate),
            ("answer_timeout_s", self.answer_timeout_s),
            ("handshake_timeout_s", self.handshake_timeout_s),
            ("discovery_timeout_s", self.discovery_timeout_s),
        ):
            if not (math.isfinite(value) and 0.0 < value <= MAX_WAIT_S):
                raise ReplayError(
                    f"parameter '{name}' must be finite, > 0 and <= {MAX_WAIT_S:g}, got {value}"
                )
        if not (math.isfinite(self.settle_s) and 0.0 <= self.settle_s <= MAX_WAIT_S):
            raise ReplayError(f"parameter 'settle_s' must be in [0, {MAX_WAIT_S:g}] s")
        if not self.bag_path:
            raise ReplayError("no bag given (argument BAG or parameter 'bag')")
        bag_dir, _, _ = resolve_run(Path(self.bag_path))
        try:
            self.log: FlightLog = read_flight(bag_dir, keep_raw=True)
        except FairsepError as error:
            raise ReplayError(str(error)) from None
        if self.log.partial:
            self.get_logger().warning(f"partial bag: {self.log.partial_reason}")
        # Only the loop's own messages are replayed (fairsep_analysis.record_checks); what else
        # the bag holds is named, and a disputed record ends the replay non-zero.
        self.record = genuine_record(self.log)
        self.log = self.record.log
        for finding in self.record.findings:
            self.get_logger().warning(f"record: {finding.text}")
        genuine_events = set(self.log.separation_events)
        steps, first = np.unique(self.log.state_step, return_index=True)
        self.steps = steps
        raw_states = self.log.raw_messages[STATE_TYPE]
        self.state_raws = [raw_states[int(i)] for i in first]
        self.state_t_s = self.log.state_t_s[first]
        # Phases and stamps as the flight reader decoded them, beside the bytes republished.
        stamped = [
            (t_s, phase, raw)
            for (phase, t_s), raw in zip(
                self.log.separation_messages, self.log.raw_messages[SEPARATION_TYPE], strict=True
            )
        ]
        stamped.sort(key=lambda e: (e[0], e[1]))
        self.events: list[tuple[float, int, bytes]] = []
        seen: set[int] = set()
        for t_s, phase, raw in stamped:  # one event per phase (the latched history repeats)
            if phase not in seen and (phase, t_s) in genuine_events:
                seen.add(phase)
                self.events.append((t_s, phase, raw))

        self.separation_pub = self.create_publisher(
            SeparationEvent, SEPARATION_TOPIC, separation_qos()
        )
        self.state_pub = self.create_publisher(VehicleState, STATE_TOPIC, stream_qos())
        self.clock_pub = self.create_publisher(Clock, CLOCK_TOPIC, clock_qos())
        self.answers: dict[int, NewCommand] = {}
        self.acknowledged_phase = 0
        self.gain_set_ids: list[str] = []
        self.create_subscription(
            ElevatorCommand, ELEVATOR_COMMAND_TOPIC, self._on_command, stream_qos(1000)
        )
        self.create_subscription(
            ControllerStatus, CONTROLLER_STATUS_TOPIC, self._on_status, stream_qos(1000)
        )
        self.create_subscription(
            GainSet, GAIN_SET_TOPIC, lambda m: self.gain_set_ids.append(m.id), latched_qos()
        )
        self.answer_timeouts = 0
        self.handshake_timeouts = 0

    # --- callbacks ----------------------------------------------------------------------------
    def _on_command(self, command: ElevatorCommand) -> None:
        self.answers.setdefault(
            int(command.step), NewCommand(float(command.delta_e), int(command.mode), command.hold)
        )

    def _on_status(self, status: ControllerStatus) -> None:
        self.acknowledged_phase = max(self.acknowledged_phase, int(status.separation_phase))

    # --- the replay ---------------------------------------------------------------------------
    def _spin_until(self, executor: Executor, done: Any, timeout_s: float) -> bool:
        deadline = time.monotonic() + timeout_s
        while not done():
            remaining = deadline - time.monotonic()
            if remaining <= 0.0:
                return False
            executor.spin_once(timeout_sec=min(0.01, remaining))
        return True

    def wait_for_controller(self, executor: Executor) -> bool:
        """Wait until a controller subscribes to the state and publishes commands."""
        ready = self._spin_until(
            executor,
            lambda: (
                self.state_pub.get_subscription_count() >= 1
                and self.count_publishers(ELEVATOR_COMMAND_TOPIC) >= 1
            ),
            self.discovery_timeout_s,
        )
        if ready:
            self._spin_until(executor, lambda: False, self.settle_s)
        return ready

    def run(self, executor: Executor) -> None:
        """Publish every recorded step (see the module docstring)."""
        event_index = 0
        wall_start = time.monotonic()
        t_first = float(self.state_t_s[0])
        previous_t = -math.inf
        for index, step in enumerate(self.steps):
            t_s = float(self.state_t_s[index])
            pending = 0
            while event_index < len(self.events) and self.events[event_index][0] <= t_s + 1e-12:
                event_t, phase, raw = self.events[event_index]
                if event_t > previous_t - 1e-12 or index == 0:
                    self.separation_pub.publish(raw)
                    pending = max(pending, phase)
                event_index += 1
            if (
                pending
                and self.pace == "fast"
                and not self._spin_until(
                    executor,
                    lambda p=pending: self.acknowledged_phase >= p,
                    self.handshake_timeout_s,
                )
            ):
                self.handshake_timeouts += 1
            if self.pace == "recorded":
                due = wall_start + (t_s - t_first) / self.rate
                self._spin_until(executor, lambda: False, max(0.0, due - time.monotonic()))
            self.clock_pub.publish(Clock(clock=time_msg(t_s)))
            self.state_pub.publish(self.state_raws[index])
            previous_t = t_s
            if self.pace == "fast" and not self._spin_until(
                executor, lambda k=int(step): k in self.answers, self.answer_timeout_s
            ):
                self.answer_timeouts += 1
        last = int(self.steps[-1])
        self._spin_until(executor, lambda: last in self.answers, self.answer_timeout_s)

    def diff(self, tolerance_rad: float) -> dict[str, Any]:
        """The per-step comparison of new and recorded commands."""
        log = self.log
        steps, first = np.unique(log.command_step, return_index=True)
        replayed = np.isin(steps, self.steps)  # a command whose state is not in the bag
        steps, first = steps[replayed], first[replayed]  # cannot be asked for again
        t_of = dict(zip(self.steps.tolist(), self.state_t_s.tolist(), strict=True))
        t_s = np.array([t_of[int(k)] for k in steps])
        result = diff_commands(
            steps,
            t_s,
            log.command_delta_e_rad[first],
            log.command_mode[first],
            self.answers,
            tolerance_rad=tolerance_rad,
        )
        result["states_replayed"] = int(self.steps.size)
        result["recorded_commands_without_recorded_state"] = int(np.count_nonzero(~replayed))
        result["bag"] = str(log.bag_dir)
        result["pace"] = self.pace
        result["recorded_gain_set_id"] = log.gain_sets[-1].id if log.gain_sets else None
        result["new_gain_set_id"] = self.gain_set_ids[-1] if self.gain_set_ids else None
        result["record"] = self.record.report()
        result["answer_timeouts"] = self.answer_timeouts
        result["handshake_timeouts"] = self.handshake_timeouts
        return result


def _recorded_trim_parameters(gain_set: Any) -> dict[str, object]:
    """The controller parameters that fly the recorded operating points again.

    Fixed points go back as x_trim / u_trim_rad; a recorded trim schedule (GainSet trim_mach /
    trim_dynamic_pressure non-empty) is written as a schedule file in a temporary directory and
    named by ``trim_schedule``. Either way the new controller's gain set id covers the same
    values, so it equals the recorded one for the same design.
    """
    mach = [float(v) for v in getattr(gain_set, "trim_mach", [])]
    q = [float(v) for v in getattr(gain_set, "trim_dynamic_pressure", [])]
    if not mach:
        return {
            "x_trim": [float(v) for v in gain_set.x_trim],
            "u_trim_rad": [float(v) for v in gain_set.u_trim],
        }
    points = OperatingPoints.from_message_fields(
        list(gain_set.x_trim),
        list(gain_set.u_trim),
        mach,
        q,
        n_modes=len(gain_set.mode_names),
        # the points are in the airframe's states: the integrator (if any) has none
        n_states=int(gain_set.n_states) - (1 if getattr(gain_set, "integrator_state", "") else 0),
        where="recorded GainSet",
    ).with_mode_names(tuple(gain_set.mode_names), "recorded GainSet")
    path = Path(tempfile.mkdtemp(prefix="fairsep-replay-")) / "trim_schedule.yaml"
    path.write_text(schedule_file_text(points, "the recorded GainSet's trim schedule"), "utf-8")
    return {"trim_schedule": str(path)}


def start_controller(log: FlightLog, gains: str) -> subprocess.Popen[str]:
    """Start the installed controller with the recorded operating points and ``gains``."""
    from fairsep_bringup.node_processes import executable, ros_args  # noqa: PLC0415 - ament index

    gain_set = log.gain_sets[-1] if log.gain_sets else None
    # The replay node stands in for the simulator: the controller trusts its publishers.
    params: dict[str, object] = {"use_sim_time": True, "simulator_node": REPLAY_NODE_NAME}
    if gain_set is not None:
        params.update(_recorded_trim_parameters(gain_set))
        params["u_limit_rad"] = float(gain_set.u_limit)
    argv = [str(executable("fairsep_control", "controller"))]
    if gains != "default":
        if not Path(gains).is_file():
            raise ReplayError(f"--controller {gains}: no such gains file")
        argv += ["--ros-args", "--params-file", str(Path(gains).resolve())]
        argv += ros_args(params)[1:]
    else:
        argv += ros_args(params)
    return subprocess.Popen(
        argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, start_new_session=True
    )


def stop_process(process: subprocess.Popen[str]) -> None:
    """SIGINT, then SIGKILL; always reaped."""
    if process.poll() is None:
        process.send_signal(signal.SIGINT)
        try:
            process.wait(timeout=10.0)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


def parser() -> argparse.ArgumentParser:
    """Command-line interface (ROS arguments after ``--ros-args`` are passed to rclpy)."""
    cli = argparse.ArgumentParser(prog="replay", description=__doc__.split("\n")[0])
    cli.add_argument("bag", nargs="?", help="run directory (with bag/) or bag directory")
    cli.add_argument("--pace", choices=PACES, help="fast (default) or recorded")
    cli.add_argument(
        "--rate", type=positive(1000.0), help="recorded pace: times real time (default 1)"
    )
    cli.add_argument("--diff", action="store_true", help="compare new and recorded commands")
    cli.add_argument("--tolerance-rad", type=real(0.0), default=1e-9, help="for --diff [rad]")
    cli.add_argument("--out", type=Path, help="--diff output directory (default RUN/replay)")
    cli.add_argument(
        "--controller",
        metavar="GAINS",
        help="start the installed controller with this gains file ('default': default design)",
    )
    return cli


def main(argv: list[str] | None = None) -> None:
    """Entry point of the ``replay`` executable."""
    all_args = sys.argv if argv is None else ["replay", *argv]
    args = parser().parse_args(remove_ros_args(all_args)[1:])
    overrides = []
    if args.bag:
        overrides.append(Parameter("bag", value=args.bag))
    if args.pace:
        overrides.append(Parameter("pace", value=args.pace))
    if args.rate is not None:
        overrides.append(Parameter("rate", value=float(args.rate)))
    try:
        init_or_refuse(all_args)
    except ParameterError as error:
        print(f"replay: {error}", file=sys.stderr)
        sys.exit(EXIT_INVALID_INPUT)
    node: ReplayNode | None = None
    controller: subprocess.Popen[str] | None = None
    code = 0
    try:
        node = ReplayNode(parameter_overrides=overrides)
        executor = make_executor()
        executor.add_node(node)
        if args.controller:
            controller = start_controller(node.log, args.controller)
        if not node.wait_for_controller(executor):
            print(
                f"replay: no controller within {node.discovery_timeout_s:g} s (need a subscriber"
                f" on {STATE_TOPIC} and a publisher on {ELEVATOR_COMMAND_TOPIC})",
                file=sys.stderr,
            )
            code = EXIT_NO_ANSWER
        else:
            started = time.monotonic()
            node.run(executor)
            print(
                f"replay: {node.steps.size} states in {time.monotonic() - started:.2f} s"
                f" ({node.pace}); {len(node.answers)} commands received,"
                f" {node.answer_timeouts} answer timeouts, {node.handshake_timeouts} handshake"
                " timeouts",
                flush=True,
            )
            if not node.answers:
                code = EXIT_NO_ANSWER
            elif node.record.report()["disputed"]:
                print(
                    "replay: disputed record: "
                    + "; ".join(f.text for f in node.record.findings if f.disputes_verdict),
                    file=sys.stderr,
                )
                code = EXIT_INCOMPLETE
            if args.diff:
                result = node.diff(args.tolerance_rad)
                _, report_dir, _ = resolve_run(Path(node.bag_path))
                out = args.out or report_dir.parent / "replay"
                out.mkdir(parents=True, exist_ok=True)
                (out / "diff.json").write_text(json.dumps(result, indent=2) + "\n")
                text = format_diff(result)
                (out / "diff.md").write_text(
                    f"# Replay diff\n\nBag: `{result['bag']}`; recorded gain set"
                    f" `{result['recorded_gain_set_id']}`, new `{result['new_gain_set_id']}`.\n\n"
                    f"{text}\n"
                )
                print(f"diff: {text}")
                print(f"diff report: {out / 'diff.json'}")
    except (KeyboardInterrupt, ExternalShutdownException):
        code = EXIT_INTERRUPTED
    except (ReplayError, FairsepError, ValueError, OSError) as error:
        print(f"replay: {error}", file=sys.stderr)
        code = EXIT_INVALID_INPUT
    finally:
        if controller is not None:
            stop_process(controller)
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    sys.exit(code)


__all__ = ["ReplayNode", "main"]

if __name__ == "__main__":
    main()
