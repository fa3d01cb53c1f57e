"""A Monte Carlo batch case: what all runs share, loaded once, and the runs' own simulations.

A :class:`BatchCase` names the scenario, the design and the run settings; :func:`prepare_case`
loads it once per process (scenario, vehicle, design, the controller's nominal operating points).
The dispersed runs of a case are flown two ways, to round-off equal (tested):
fairsep_montecarlo.reference_flight (each run step by step under the controller node's own
supervisor) and fairsep_montecarlo.batch_flight (many runs in one compiled loop).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

from fairsep_common.design import Design
from fairsep_common.errors import FairsepError
from fairsep_common.feedback import SwitchingStateFeedback
from fairsep_common.gains_file import load_gains_yaml
from fairsep_common.phases import DEFAULT_TRIGGER_PHASE
from fairsep_common.supervisor import DEFAULT_U_LIMIT_RAD, SwitchingSupervisor
from fairsep_common.trim_schedule import OperatingPoints
from fairsep_montecarlo.dispersion_errors import DispersionError, RunError
from fairsep_montecarlo.dispersion_parameters import PARAMETERS, Model
from fairsep_montecarlo.dispersions import VEHICLE_PREFIXES, dispersed_scenario, dispersed_vehicle
from fairsep_sim.core.scenario import Scenario, load_scenario
from fairsep_sim.core.simulation import Simulation
from fairsep_sim.core.vehicle import VehicleData, load_vehicle

__all__ = [
    "BatchCase",
    "BatchResult",
    "PreparedCase",
    "case_supervisor",
    "check_values",
    "controller_trim_parameters",
    "dispersed_simulation",
    "nominal_values",
    "prepare_case",
    "value_columns",
]

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True)
class BatchCase:
    """What all runs of a batch share (picklable: names and paths, loaded where flown).

    Attributes:
        scenario: scenario name or YAML path (fairsep_sim.core.scenario.load_scenario).
        design: gains file path (a ``synthesize`` output, fairsep_common.gains_file), or a
            :class:`fairsep_common.design.Design` (a shipped design resolved by the caller:
            fairsep_sim cannot synthesise).
        model: "nonlinear" or "linear"; must be the scenario's (None: the scenario's).
        duration_s: run length (None: the scenario's).
        control_rate_hz: control (and step) rate.
        substeps: RK4 steps per control period.
        trigger_phase: the supervisor's trigger phase (the controller node's default).
        u_limit_rad: the supervisor's saturation of the absolute command (the node's default).
    """

    scenario: str
    design: str | Design
    model: Model | None = None
    duration_s: float | None = None
    control_rate_hz: float = 1000.0
    substeps: int = 4
    trigger_phase: int = DEFAULT_TRIGGER_PHASE
    u_limit_rad: float = DEFAULT_U_LIMIT_RAD


@dataclass(frozen=True, eq=False)
class BatchResult:
    """Metrics of n runs: ``metrics[name][i]`` of run i; ``errors[i]`` its failure or None."""

    metrics: dict[str, FloatArray]
    errors: list[str | None]

    @property
    def n_runs(self) -> int:
        """Number of runs."""
        return len(self.errors)


@dataclass(frozen=True, eq=False)
class PreparedCase:
    """A case loaded once per process: scenario, vehicle, law, nominal controller trims."""

    case: BatchCase
    scenario: Scenario
    vehicle: VehicleData
    design: Design
    x_trim: FloatArray
    u_trim: FloatArray
    points: OperatingPoints
    duration_s: float
    cache: dict[Any, Any] = field(default_factory=dict)


_PREPARED_CASES: dict[int, tuple[BatchCase, PreparedCase]] = {}


def _case_simulation(
    case: BatchCase, scenario: Scenario, vehicle: VehicleData, duration_s: float | None
) -> Simulation:
    """A Simulation of the case's rate and substeps (raises the simulator's FairsepError)."""
    return Simulation(
        scenario,
        control_rate_hz=case.control_rate_hz,
        substeps=case.substeps,
        duration_s=duration_s,
        vehicle=vehicle,
    )


def prepare_case(case: BatchCase) -> PreparedCase:
    """The case loaded (scenario, vehicle, design, nominal trims), once per process.

    Raises:
        DispersionError: the case cannot be loaded or is inconsistent.
    """
    key = id(case)
    hit = _PREPARED_CASES.get(key)
    if hit is not None and hit[0] is case:
        return hit[1]
    for cached_case, prepared in _PREPARED_CASES.values():
        if cached_case == case:
            return prepared
    try:
        scenario = load_scenario(case.scenario)
        design = case.design if isinstance(case.design, Design) else load_gains_yaml(case.design)
        vehicle = load_vehicle(scenario.vehicle)
    except FairsepError as error:
        raise DispersionError(str(error)) from None
    if case.model is not None and case.model != scenario.model:
        raise DispersionError(
            f"case model {case.model!r} but scenario {scenario.name!r} is {scenario.model}"
        )
    if case.substeps < 1 or not math.isfinite(case.control_rate_hz) or case.control_rate_hz <= 0:
        raise DispersionError("substeps must be >= 1 and control_rate_hz finite and > 0")
    try:
        nominal = _case_simulation(case, scenario, vehicle, case.duration_s)
    except FairsepError as error:
        raise DispersionError(str(error)) from None
    x_trim, u_trim = nominal.controller_operating_points()
    try:
        points = nominal.controller_trim()
    except FairsepError as error:
        raise DispersionError(str(error)) from None
    prepared = PreparedCase(
        case=case,
        scenario=scenario,
        vehicle=vehicle,
        design=design,
        x_trim=x_trim,
        u_trim=u_trim,
        points=points,
        duration_s=nominal.duration_s,
    )
    if len(_PREPARED_CASES) > 8:
        _PREPARED_CASES.clear()
    _PREPARED_CASES[key] = (case, prepared)
    return prepared


def _scenario_nominals(scenario: Scenario, vehicle: VehicleData) -> dict[str, float]:
    actuator = scenario.actuator
    nominal: dict[str, float] = {
        "separation_time_s": scenario.separation_time_s,
        "flight.mach": scenario.flight_condition.mach,
        "flight.altitude_m": scenario.flight_condition.altitude_m,
        "initial.omega_z_rad_s": scenario.initial_omega_z_rad_s,
        "initial.alpha_rad": scenario.initial_alpha_rad,
        "actuator.time_constant_s": actuator.time_constant_s,
        "actuator.rate_limit_rad_s": actuator.rate_limit_rad_s,
        "actuator.position_limit_rad": actuator.position_limit_rad,
    }
    if scenario.model == "linear":
        spec = scenario.uncertainty
        if spec.profile == "constant" and spec.value is not None:
            nominal["uncertainty.factor"] = float(spec.value.flat[0])
        elif spec.profile == "vertex":
            nominal["uncertainty.factor"] = spec.sign
        elif spec.profile == "none":
            nominal["uncertainty.factor"] = 0.0
    del vehicle
    return nominal


def nominal_values(case: BatchCase) -> dict[str, float]:
    """The nominal value of every parameter that applies to the case's model.

    Raises:
        DispersionError: the case cannot be loaded.
    """
    prepared = prepare_case(case)
    scenario = prepared.scenario
    from_scenario = _scenario_nominals(scenario, prepared.vehicle)
    out: dict[str, float] = {}
    for name, spec in PARAMETERS.items():
        if scenario.model not in spec.models:
            continue
        if name in from_scenario:
            out[name] = from_scenario[name]
        elif name == "controller.trigger_phase":
            out[name] = float(case.trigger_phase)
        elif spec.nominal in ("0", "1"):
            out[name] = float(spec.nominal)
    return out


def check_values(case: BatchCase, names: Sequence[str]) -> None:
    """Refuse parameter names that are unknown or do not apply to the case's model.

    Raises:
        DispersionError: naming the first bad parameter.
    """
    model = prepare_case(case).scenario.model
    for name in names:
        spec = PARAMETERS.get(name)
        if spec is None:
            raise DispersionError(f"unknown dispersion parameter {name!r}")
        if model not in spec.models:
            raise DispersionError(
                f"parameter {name!r} applies to the {'/'.join(spec.models)} model, the case"
                f" flies the {model} one"
            )


def dispersed_simulation(prepared: PreparedCase, values: Mapping[str, float]) -> Simulation:
    """The run's own Simulation: the case's scenario and vehicle with ``values`` applied.

    Raises:
        RunError: the dispersed run cannot be set up (e.g. no trim).
    """
    case = prepared.case
    scenario = dispersed_scenario(prepared.scenario, values)
    vehicle = (
        dispersed_vehicle(prepared.vehicle, values)
        if any(name.startswith(VEHICLE_PREFIXES) for name in values)
        else prepared.vehicle
    )
    try:
        return _case_simulation(case, scenario, vehicle, prepared.duration_s)
    except FairsepError as error:
        raise RunError(str(error)) from None


def controller_trim_parameters(prepared: PreparedCase) -> dict[str, Any]:
    """The controller node's operating-point parameters of the nominal case (as ``scenario``)."""
    if prepared.scenario.trim_schedule is not None:
        return {"trim_schedule": prepared.scenario.trim_schedule}
    x_trim, u_trim = prepared.points.fixed_rows()
    return {
        "x_trim": [float(v) for v in x_trim.ravel()],
        "u_trim_rad": [float(v) for v in u_trim],
        "trim_id": prepared.points.id,
    }


def case_supervisor(prepared: PreparedCase, trigger_phase: int) -> SwitchingSupervisor:
    """The controller node's supervisor of the case (nominal operating points, saturation).

    Raises:
        RunError: the supervisor refuses the configuration (e.g. the trigger phase).
    """
    try:
        return SwitchingSupervisor(
            law=SwitchingStateFeedback(prepared.design, None),
            operating_points=prepared.points,
            u_limit_rad=prepared.case.u_limit_rad,
            trigger_phase=trigger_phase,
        )
    except (FairsepError, ValueError) as error:
        raise RunError(f"supervisor: {error}") from None


def value_columns(
    values: Mapping[str, npt.ArrayLike], n_runs: int | None = None
) -> tuple[dict[str, FloatArray], int]:
    """``values`` as one float column per parameter, and the number of runs they hold.

    Args:
        values: one array of length n per dispersed parameter.
        n_runs: the number of runs when ``values`` is empty (all nominal); else its length.

    Raises:
        DispersionError: the columns have different lengths, or not ``n_runs``.
    """
    columns = {
        name: np.asarray(column, dtype=np.float64).reshape(-1) for name, column in values.items()
    }
    lengths = {column.size for column in columns.values()}
    if len(lengths) > 1:
        raise DispersionError(
            "every values array must have the same length, got "
            + ", ".join(f"{name} {column.size}" for name, column in columns.items())
        )
    n = lengths.pop() if lengths else 0
    if n_runs is not None:
        if columns and n != n_runs:
            raise DispersionError(f"values hold {n} runs, n_runs is {n_runs}")
        n = n_runs
    return columns, n
