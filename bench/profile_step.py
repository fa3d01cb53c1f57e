"""Where one lockstep step goes: µs per step by part, in-process and in the three processes.

1. In-process (no DDS), median of timed repeats on the default scenario (``separation-nonlinear``,
   1 kHz, the default 4 RK4 substeps), across the separation window:
   * physics: one nonlinear step, all substeps (``Simulation``'s compiled plant);
   * the rest of ``Simulation.step`` (state, disturbance and event records);
   * message building: VehicleState (raw CDR, the simulator node's own encoder) and
     AeroDisturbance (its builder), the ElevatorCommand (the controller node's ``_on_state`` on
     the state's raw CDR: decode, guards, encode; run on a stand-in node whose publishers do
     nothing, minus ``decide`` and the status share) and ControllerStatus (``_publish_status``);
   * the supervisor's ``decide`` (the default design, as the controller node flies it).
2. The processes: one recorded lockstep run of ``scenario --duration-s 5`` sampled by py-spy
   (``--subprocesses --idle --nonblocking``), every sample of a process's loop classified by its
   stack: physics, simulator records, control law, message building, publish, take
   (deserialise), wait (in the wait set), executor overhead (the rest of ``spin_once``, or of
   the hot loop: ``HotLoop`` in fairsep_common.ros.executors, its housekeeping included), recorder
   take+write, and the recorder's writer thread waiting. Printed as shares of the loop's samples
   and as µs per step (samples / rate / steps). The sampler slows the loop (its real-time factor is
   printed): read the shares, not the absolute numbers, for the processes.

No timed assertions. Run: ``source tools/env.sh && .venv/bin/python bench/profile_step.py``
(``--no-processes`` for part 1 only).
"""

from __future__ import annotations

import argparse
import collections
import inspect
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import numpy as np
import rclpy.executors

from fairsep_common.integrity import PhaseGuard, SourceGuard
from fairsep_common.ros.provenance import HeldMessages
from fairsep_common.ros.topics import SEPARATION_TOPIC, STATE_TOPIC
from fairsep_control.controller_node import ControllerNode
from fairsep_control.core.design_source import synthesise_named_design
from fairsep_sim.core.scenario import load_scenario
from fairsep_sim.core.simulation import Simulation, StepOutput, closed_loop_supervisor
from fairsep_sim.simulator_messages import disturbance_msg, state_cdr

HERE = Path(__file__).resolve().parent
SCENARIO_EXE = (
    HERE.parent / "ros2_ws" / "install" / "fairsep_bringup" / "lib" / "fairsep_bringup" / "scenario"
)
WINDOW_STEPS = 400  # t0 - 0.1 s .. t0 + 0.3 s: the loads, the bolt pulse, the switch


def median_us(function: Callable[[int], object], repeats: int) -> float:
    """Median over repeats of the mean µs per call of function(k), k over the window."""
    samples = []
    for _ in range(repeats):
        started = time.perf_counter()
        for k in range(WINDOW_STEPS):
            function(k)
        samples.append((time.perf_counter() - started) / WINDOW_STEPS * 1e6)
    return statistics.median(samples)


def in_process(scenario_name: str, repeats: int) -> None:
    """Part 1: the ROS-free parts of a step and message building, timed in this process."""
    scenario = load_scenario(scenario_name)
    t0 = scenario.separation_time_s
    first = round((t0 - 0.1) * 1000.0)
    sim = Simulation(scenario)
    plant = sim.plant
    z = sim.initial_state
    command = float(z[6])

    def physics(k: int) -> object:
        return plant.advance(z, (first + k) * sim.control_period_s, command)

    def whole_step(k: int) -> object:
        sim._step = first + k
        sim._z = z
        return sim.step(command)

    physics_us = median_us(physics, repeats)
    step_us = median_us(whole_step, repeats)

    # Outputs across the window, for message building and the control law.
    outputs: list[StepOutput] = []
    sim.reset()
    sim._step, sim._z = first, z.copy()
    for _ in range(WINDOW_STEPS):
        outputs.append(sim.step(command))
    from fairsep_common.ros.stamps import stamp_parts, time_msg  # noqa: PLC0415

    stamps = [time_msg(o.t_s) for o in outputs]
    parts = [stamp_parts(o.t_s) for o in outputs]
    phases = [int(sim.sequence.phase_at(o.t_s)) for o in outputs]
    state_us = median_us(lambda k: state_cdr(outputs[k], *parts[k], phases[k]), repeats)
    disturbance_us = median_us(lambda k: disturbance_msg(outputs[k], stamps[k]), repeats)
    design = synthesise_named_design("default")
    supervisor = closed_loop_supervisor(sim, design)
    for event in (e for o in outputs for e in o.events):
        supervisor.on_separation_phase(event.phase)
    states = [np.array([o.state.omega_z_rad_s, o.state.alpha_rad]) for o in outputs]
    decide_us = median_us(
        lambda k: supervisor.decide(
            states[k],
            outputs[k].step,
            outputs[k].t_s,
            mach=outputs[k].state.mach,
            dynamic_pressure_pa=outputs[k].state.dynamic_pressure_pa,
            configuration=int(outputs[k].state.configuration),  # as _on_state passes it
        ),
        repeats,
    )
    node = stand_in_controller(supervisor, design.id)
    messages = [state_cdr(o, *p, phase) for o, p, phase in zip(outputs, parts, phases, strict=True)]
    # One publisher, no sequence numbers (the same state is answered repeatedly): the guards'
    # identity and phase checks run, the sequence check does not.
    info = {"publisher_gid": {"data": b"\x01" * 16}, "publication_sequence_number": None}

    def on_state(k: int) -> None:
        if k == 0:  # each pass flies the window's phases again: a fresh guard (no regression)
            node.phases = PhaseGuard()
        ControllerNode._on_state(node, messages[k], info)  # type: ignore[arg-type]

    on_state_us = median_us(on_state, repeats)
    answered = node.states_answered
    if answered != repeats * WINDOW_STEPS:  # a refused state would time a shorter path
        raise SystemExit(f"profile_step: {answered} of {repeats * WINDOW_STEPS} states answered")
    status_us = median_us(
        lambda k: ControllerNode._publish_status(node, stamps[k], False, 1.0),  # type: ignore[arg-type]
        repeats,
    )
    status_share = 1.0 / node.status_period_steps
    command_us = on_state_us - decide_us - status_share * status_us

    print(f"in-process, {scenario_name}, 1 kHz, {sim.substeps} RK4 substeps, median of {repeats}")
    rows = [
        ("physics: nonlinear step, all substeps (compiled plant)", physics_us),
        ("Simulation.step besides physics (records, events)", step_us - physics_us),
        ("message: VehicleState raw CDR (simulator node encoder)", state_us),
        ("message: AeroDisturbance (simulator node builder)", disturbance_us),
        ("message: ElevatorCommand (controller _on_state - decide)", command_us),
        (f"message: ControllerStatus (1 in {node.status_period_steps} steps)", status_us),
        ("control law: SwitchingSupervisor.decide", decide_us),
    ]
    for name, value in rows:
        print(f"  {name:<58} {value:8.1f} us")


class _NullPublisher:
    def publish(self, _message: object) -> None:
        """Drop the message (publishing is measured in the processes)."""


def stand_in_controller(supervisor: Any, design_id: str) -> SimpleNamespace:
    """An object carrying what ControllerNode._on_state reads, with do-nothing publishers."""
    node = SimpleNamespace(
        supervisor=supervisor,
        design=SimpleNamespace(id=design_id),
        command_pub=_NullPublisher(),
        status_pub=_NullPublisher(),
        diagnostics_pub=_NullPublisher(),
        # the recorder's batch: appending is measured in the processes
        record_batch=SimpleNamespace(
            active=False, add=lambda *_a: None, maybe_flush=lambda *_a: None
        ),
        status_period_steps=10,
        diagnostic_period_steps=1000,
        states_answered=0,
        configuration=0,
        _limits_changed=False,
        last_stamp_parts=(0, 0),
        _last_reason="",
        sim_time=None,  # no /clock: staleness is not judged (as without use_sim_time)
        get_logger=lambda: SimpleNamespace(warning=lambda _text: None, info=lambda _text: None),
        state_guard=SourceGuard(STATE_TOPIC, "", lambda _gid: None),
        separation_guard=SourceGuard(SEPARATION_TOPIC, "", lambda _gid: None),
        phases=PhaseGuard(),
    )
    # Nothing is held (the first publisher is trusted at once): no retry timer is ever made.
    node.state_held = HeldMessages(node, lambda *a: None)  # type: ignore[arg-type]
    node.separation_held = HeldMessages(node, lambda *a: None)  # type: ignore[arg-type]
    node._publish_status = lambda *a: ControllerNode._publish_status(node, *a)  # type: ignore[arg-type]
    node._publish_diagnostics = lambda *a: ControllerNode._publish_diagnostics(node, *a)  # type: ignore[arg-type]
    node._refused = lambda *a: ControllerNode._refused(node, *a)  # type: ignore[arg-type]
    node._refused_foreign = lambda: ControllerNode._refused_foreign(node)  # type: ignore[arg-type]
    return node


# --- part 2: the processes under py-spy -------------------------------------------------------
def _wait_lines() -> set[int]:
    """Lines of rclpy's Executor._wait_for_ready_callbacks that block in the wait set."""
    source, first = inspect.getsourcelines(rclpy.executors.Executor._wait_for_ready_callbacks)
    return {
        first + i for i, line in enumerate(source) if "wait_set.wait(" in line or ".wait(" in line
    }


CATEGORIES = (
    "physics",
    "simulator records",
    "control law",
    "message building",
    "publish",
    "take (deserialise)",
    "wait",
    "executor overhead",
    "recorder take+write",
    "other",
)
WRITER = ("writer thread: take+write", "writer thread: waiting")


def classify(frames: list[str], wait_lines: set[int]) -> str | None:
    """Category of one stack (root first); None outside the loop (start-up, shutdown)."""
    text = ";".join(frames)
    if "BackgroundBagWriter._run" in text:
        return WRITER[1] if frames[-1].startswith("Condition.wait") else WRITER[0]
    if not re.search(r"spin_once|HotLoop\.|run_once", text):
        return None
    if "fairsep_sim/core/plants.py" in text or "fairsep_sim/core/compiled_plant.py" in text:
        return "physics"
    if "Simulation." in text:
        return "simulator records"
    if "fairsep_common/supervisor.py" in text or "fairsep_common/feedback.py" in text:
        return "control law"
    if "Publisher.publish" in text:
        return "publish"
    if re.search(r"RecorderNode\.(?!main)|fairsep_common/bag/", text):
        return "recorder take+write"
    if frames[-1].startswith("HotLoop.wait ("):
        return "wait"  # in the hot loop's wait set
    if re.search(r"Executor\._take_subscription \(", text) or frames[-1].startswith(
        "HotLoop.take_pending ("
    ):
        return "take (deserialise)"
    if re.search(r"_msg \(|fairsep_msgs/msg/|(Simulator|Controller)Node\.(?!run_once)", text):
        return "message building"  # and the callbacks' own bookkeeping
    match = re.match(r"Executor\._wait_for_ready_callbacks \(rclpy/executors\.py:(\d+)", frames[-1])
    if match and int(match[1]) in wait_lines:
        return "wait"
    if "rclpy/" in text or "HotLoop." in text:
        return "executor overhead"
    return "other"


def unprofiled_step_us(scenario_name: str, duration_s: float, domain_id: int) -> float:
    """Wall µs per step of the same recorded run without the sampler."""
    with tempfile.TemporaryDirectory(prefix="fairsep-profile-") as tmp:
        steps, wall_s = _run([], scenario_name, duration_s, domain_id, Path(tmp))
    return wall_s / steps * 1e6


def _run(
    prefix: list[str], scenario_name: str, duration_s: float, domain_id: int, tmp: Path
) -> tuple[int, float]:
    """One recorded lockstep run of the scenario executable; (steps, loop wall time s)."""
    command = [
        *prefix, str(SCENARIO_EXE), "--scenario", scenario_name,
        "--duration-s", str(duration_s), "--separation-time-s", str(duration_s / 2),
        "--runs-dir", str(tmp / "runs"), "--progress-period-s", "100",
        "--domain-id", str(domain_id),
    ]  # fmt: skip
    result = subprocess.run(command, capture_output=True, text=True, timeout=900, check=False)
    if result.returncode != 0:
        raise SystemExit(f"profile_step: the run failed:\n{result.stderr[-2000:]}")
    log = next(tmp.glob("runs/*/logs/simulator.log")).read_text()
    done = re.search(r"done: (\d+) steps, sim [0-9.]+ s in ([0-9.]+) s wall", log)
    if not done:
        raise SystemExit(f"profile_step: the simulator log has no 'done' line:\n{log[-2000:]}")
    return int(done[1]), float(done[2])


def processes(
    scenario_name: str, duration_s: float, rate_hz: int, domain_id: int, keep_raw: Path | None
) -> None:
    """Part 2: one recorded lockstep run under py-spy, the breakdown per process."""
    py_spy = shutil.which("py-spy") or str(Path(sys.executable).parent / "py-spy")
    plain_us = unprofiled_step_us(scenario_name, duration_s, domain_id)
    with tempfile.TemporaryDirectory(prefix="fairsep-profile-") as tmp:
        raw = Path(tmp) / "raw.txt"
        sampler = [py_spy, "record", "--subprocesses", "--idle", "--nonblocking"]
        sampler += ["--rate", str(rate_hz), "--format", "raw", "--output", str(raw), "--"]
        steps, wall_s = _run(sampler, scenario_name, duration_s, domain_id, Path(tmp))
        if keep_raw is not None:
            shutil.copyfile(raw, keep_raw)
        counts: dict[str, collections.Counter[str]] = collections.defaultdict(collections.Counter)
        wait_lines = _wait_lines()
        for line in raw.read_text().splitlines():
            stack, _, number = line.rpartition(" ")
            frames = stack.split(";")
            names = [f for f in frames if f.startswith("process ")]
            found = re.search(r"lib/fairsep_\w+/(\w+)", names[-1]) if names else None
            if found is None:
                continue
            loop = [f for f in frames if not f.startswith(("process ", "thread "))]
            category = classify(loop, wait_lines) if loop else None
            if category is not None:
                counts[found[1]][category] += int(number)
    step_us = wall_s / steps * 1e6
    print(f"processes: the run unprofiled: {plain_us:.0f} us per step (wall)")
    print(
        f"processes: the same run {scenario_name}, {steps} steps in {wall_s:.1f} s "
        f"wall under py-spy at {rate_hz} Hz ({step_us:.0f} us per step, real-time factor "
        f"{steps / 1000.0 / wall_s:.2f}; the sampler slows the loop). Shares of each process's "
        "spin loop (waiting for peers included); us/step = share x wall time per step"
    )
    for process in ("simulator", "controller", "recorder"):
        counter = counts.get(process)
        if not counter:
            print(f"  {process}: no samples")
            continue
        for group in (CATEGORIES, WRITER):
            total = sum(counter.get(category, 0) for category in group)
            if total == 0:
                continue
            label = "spin loop" if group is CATEGORIES else "background writer thread"
            print(f"  {process}, {label} ({total} samples)")
            for category in group:
                share = counter.get(category, 0) / total
                if share > 0.0:
                    print(f"    {category:<26} {100 * share:5.1f} % {share * step_us:8.0f} us/step")


def main() -> int:
    """Print both parts."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="separation-nonlinear")
    parser.add_argument("--repeats", type=int, default=15)
    parser.add_argument("--duration-s", type=float, default=5.0, help="sim time of the run")
    parser.add_argument("--rate-hz", type=int, default=100, help="py-spy sampling rate")
    parser.add_argument("--no-processes", action="store_true", help="part 1 only")
    parser.add_argument("--keep-raw", type=Path, help="copy py-spy's raw stacks here")
    parser.add_argument(
        "--domain-id", type=int, default=10 + os.getpid() % 90, help="ROS domain of the run"
    )
    args = parser.parse_args()
    in_process(args.scenario, args.repeats)
    if not args.no_processes:
        processes(args.scenario, args.duration_s, args.rate_hz, args.domain_id, args.keep_raw)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
