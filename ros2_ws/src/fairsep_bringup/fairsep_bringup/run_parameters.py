"""What ``scenario`` passes each node of a run: the controller's trims and design, the params file
of the composed layout, and the check that the design belongs to the scenario's plant."""

from __future__ import annotations

import argparse
import os
from collections.abc import Iterable
from pathlib import Path

from fairsep_bringup.node_processes import ScenarioRunError
from fairsep_common.errors import FairsepError, GainFileError
from fairsep_common.gains_file import load_gains_yaml
from fairsep_common.yaml_files import read_yaml
from fairsep_control.core.requests import load_named_request
from fairsep_sim.core.simulation import Simulation
from fairsep_sim.simulator_parameters import PER_MESSAGE_RECORDER_WINDOW_STEPS

__all__ = [
    "CPU_AFFINITY_CHOICES",
    "controller_parameters",
    "controller_trim_parameters",
    "design_plant_mismatch",
    "flight_params",
    "loop_cpu_affinity",
    "simulator_parameters",
    "write_flight_params",
]


#: ``scenario --cpu-affinity``: auto pins the processes layout's loop nodes, none pins nothing.
CPU_AFFINITY_CHOICES = ("auto", "none")


def loop_cpu_affinity(choice: str, layout: str, allowed: Iterable[int]) -> dict[str, list[int]]:
    """The ``cpu_affinity`` parameter of each loop node, by node name (absent: not pinned).

    ``auto`` in the processes layout, with at least two CPUs in ``allowed`` (the CPUs scenario may
    run on): the simulator on the first, the controller on the second, so that each process
    keeps its CPU (and its caches) through the lockstep ping-pong; the recorder is not pinned.
    ``none``, the composed layout (one process) or a single CPU: nothing pinned. Measured in
    docs/ros.md, "CPU affinity".
    """
    cpus = sorted(allowed)
    if choice != "auto" or layout != "processes" or len(cpus) < 2:
        return {}
    return {"simulator": [cpus[0]], "controller": [cpus[1]]}


def _cpu_affinity(args: argparse.Namespace, node: str) -> dict[str, object]:
    """``{"cpu_affinity": [...]}`` for ``node`` under ``args.cpu_affinity``, or ``{}``."""
    allowed = os.sched_getaffinity(0) if hasattr(os, "sched_getaffinity") else set()
    cpus = loop_cpu_affinity(args.cpu_affinity, args.layout, allowed).get(node)
    return {"cpu_affinity": cpus} if cpus else {}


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
            design_plant = load_named_request(args.design).plant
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


def controller_parameters(
    args: argparse.Namespace, trim_parameters: dict[str, object]
) -> dict[str, object]:
    """The controller node's parameters: sim time, the scenario's trims, the design, overrides."""
    parameters: dict[str, object] = {
        "use_sim_time": True,
        **trim_parameters,
        "design": args.design,
    }
    if args.mode == "realtime" and args.realtime_priority:
        parameters["realtime_priority"] = int(args.realtime_priority)
    parameters.update(_cpu_affinity(args, "controller"))
    parameters.update(args.controller_param)
    return parameters


def simulator_parameters(
    args: argparse.Namespace, probe: Simulation, recorder_node: str
) -> dict[str, object]:
    """The simulator node's parameters; with a recorder, it waits for ``recorder_node``."""
    parameters: dict[str, object] = {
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
        "wait_for_subscriber_node": "" if args.no_record else recorder_node,
        "start_delay_s": 0.0 if args.no_record else 0.5,
        "progress_period_s": float(args.progress_period_s),
        "departure_timeout_s": float(args.departure_timeout_s),
    }
    if args.mode == "realtime" and args.realtime_priority:
        parameters["realtime_priority"] = int(args.realtime_priority)
    parameters.update(_cpu_affinity(args, "simulator"))
    if dict(args.recorder_param).get("stream_source") == "messages":
        parameters["recorder_window_steps"] = PER_MESSAGE_RECORDER_WINDOW_STEPS
    parameters.update(args.simulator_param)
    return parameters
