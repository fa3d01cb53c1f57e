"""Dispersed closed-loop runs for Monte Carlo campaigns (issue 11): parameters, metrics, flying.

What a campaign varies and what it measures, by stable dotted names in SI units
(:data:`PARAMETERS`, :data:`METRICS`), and two ways to fly dispersed runs of one
:class:`BatchCase`:

* :func:`fly_one`, the reference path: one run through the simulator's own
  :class:`fairsep_sim.core.simulation.Simulation` under the controller node's own
  :class:`fairsep_common.supervisor.SwitchingSupervisor`, fed as
  :func:`fairsep_sim.core.simulation.simulate_closed_loop` feeds it (with no dispersion it *is*
  that closed loop), plus the sensor model and the switch delay;
* :func:`fly_batch`, the campaign path: many runs in one compiled loop
  (:mod:`fairsep_sim.core.batch_kernel`), metrics computed online, equal to :func:`fly_one` to
  round-off (tested).

How a dispersion enters (each ``values`` entry is the parameter's value, missing = nominal):

* the vehicle (mass, inertia, CG, aerodynamic factors of each configuration) and the flight
  condition change the *plant*: the run starts from the dispersed vehicle's own trim at the
  dispersed Mach and altitude. The *controller* keeps the nominal design's operating points
  (x0_j, u0_j of the undispersed scenario, what the scenario runner gives the controller node):
  it does not know the dispersion;
* a CG shift s (m, aft positive) moves the moment reference: C_mz += (s / L) C_L term by term
  (the normal force taken as the lift, small alpha);
* sensors: the state fed to the supervisor is x + bias + sigma n_k, n_k a standard normal drawn
  by :func:`fairsep_sim.core.batch_kernel.sensor_noise` from (``sensor.noise_seed``, step,
  channel); the metrics are of the true state;
* ``controller.switch_delay_s``: every separation phase reaches the supervisor at the first
  step at or after its start plus the delay (a late phase signal), so the mode switches late;
* phase timing: ``disturbance.phase_delay_s.<phase>`` moves a phase's start (and with it the
  configuration switch and the supervisor's trigger, if they are that phase); the increment
  histories stay on their knots after t0 (``disturbance.duration_factor`` stretches those).
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Final, Literal

import numpy as np
import numpy.typing as npt

from fairsep_common.design import Design
from fairsep_common.errors import FairsepError
from fairsep_common.feedback import SwitchingStateFeedback
from fairsep_common.gains_file import load_gains_yaml
from fairsep_common.phases import DEFAULT_TRIGGER_PHASE, MODE_WITHOUT_FAIRING, SeparationPhase
from fairsep_common.settling import SETTLING_BAND, settling_time
from fairsep_common.supervisor import DEFAULT_U_LIMIT_RAD, SwitchingSupervisor
from fairsep_common.trim_schedule import OperatingPoints
from fairsep_sim.core import batch_kernel
from fairsep_sim.core.actuator import ElevatorActuator
from fairsep_sim.core.batch_kernel import sensor_noise
from fairsep_sim.core.compiled_plant import MAX_KNOTS, ROW_WIDTH
from fairsep_sim.core.errors import FairsepSimError
from fairsep_sim.core.plants import NonlinearPlant
from fairsep_sim.core.scenario import Scenario, UncertaintySpec, load_scenario, read_data_file
from fairsep_sim.core.separation import (
    TIME_TOLERANCE_S,
    DisturbanceProfile,
    IncrementHistory,
    SeparationTimeline,
)
from fairsep_sim.core.simulation import Simulation
from fairsep_sim.core.vehicle import (
    POLYNOMIAL_TERMS,
    AeroPolynomial,
    ConfigurationData,
    VehicleData,
    load_vehicle,
)

__all__ = [
    "METRICS",
    "PARAMETERS",
    "BatchCase",
    "BatchResult",
    "DispersionError",
    "MetricSpec",
    "ParameterSpec",
    "ReflyParameters",
    "RunError",
    "check_values",
    "dispersed_scenario",
    "dispersed_vehicle",
    "fly_batch",
    "fly_batch_reference",
    "fly_one",
    "metrics_markdown",
    "nominal_values",
    "not_reflyable",
    "parameters_markdown",
    "refly_parameters",
    "scenario_document",
    "settling_time_s",
    "vehicle_document",
]

FloatArray = npt.NDArray[np.float64]
Model = Literal["nonlinear", "linear"]
MODELS: Final = ("nonlinear", "linear")
BOTH: Final = MODELS
NONLINEAR: Final = ("nonlinear",)
LINEAR: Final = ("linear",)


class DispersionError(FairsepSimError):
    """A batch case or a dispersion is invalid (unknown parameter, wrong model, bad shape)."""


class RunError(FairsepSimError):
    """One dispersed run failed (its values are outside the model, the state left the model)."""


# --- the tables ------------------------------------------------------------------------------
@dataclass(frozen=True)
class ParameterSpec:
    """One dispersable parameter.

    Attributes:
        name: stable dotted name (the key of ``values`` and of a campaign's dispersions).
        unit: SI unit ("1" for a dimensionless factor, "phase" for a phase number).
        description: what it is and how it enters the run.
        nominal: where its nominal value comes from (scenario key, vehicle file, constant).
        models: the models it applies to ("nonlinear", "linear").
        reflyable: True if the ROS simulator/controller can fly it (``refly_parameters``).
        integer: True if only integer values are meaningful (rounded values are refused).
        minimum: smallest allowed value (None: unbounded), checked per run.
        maximum: largest allowed value (None: unbounded), checked per run.
    """

    name: str
    unit: str
    description: str
    nominal: str
    models: tuple[str, ...] = BOTH
    reflyable: bool = True
    integer: bool = False
    minimum: float | None = None
    maximum: float | None = None


@dataclass(frozen=True)
class MetricSpec:
    """One per-run metric (every value is a float; NaN where undefined).

    Attributes:
        name: stable name (a key of ``BatchResult.metrics`` and of :func:`fly_one`'s answer).
        unit: SI unit ("1" for a count or flag).
        description: the definition.
    """

    name: str
    unit: str
    description: str


CONFIGURATIONS: Final = ("with_fairing", "without_fairing")
PHASE_DELAYS: Final = ("forward_push", "clear_of_body", "safe_distance", "lateral_push_done")
_AERO_FACTORS: Final = (
    ("cl_alpha_factor", "multiplies C_L's alpha term (lift-curve slope)"),
    ("cm_alpha_factor", "multiplies C_mz's alpha term (static stability)"),
    ("cm_delta_factor", "multiplies C_mz's delta term (elevator power)"),
    ("cm_damping_factor", "multiplies C_mz's omega_bar term (pitch damping)"),
    ("cd_factor", "multiplies every C_D term (drag)"),
)


def _parameter_table() -> dict[str, ParameterSpec]:
    specs: list[ParameterSpec] = [
        ParameterSpec(
            "separation_time_s",
            "s",
            "t0, the bolt time (the simulator's separation_time_s)",
            "scenario timing.separation_time_s",
            minimum=0.0,
        ),
        ParameterSpec(
            "disturbance.scale",
            "1",
            "multiplies every increment peak and the bolt torque (DisturbanceProfile.scaled)",
            "1",
            minimum=0.0,
        ),
        ParameterSpec(
            "disturbance.duration_factor",
            "1",
            "stretches the increment histories' knot offsets and the bolt pulse in time",
            "1",
            minimum=1e-3,
        ),
    ]
    for phase in PHASE_DELAYS:
        specs.append(
            ParameterSpec(
                f"disturbance.phase_delay_s.{phase}",
                "s",
                f"added to the {phase.upper()} phase's offset from t0 (the phases must stay in"
                " order); moves the configuration switch / the trigger if they are this phase",
                "0",
            )
        )
    specs += [
        ParameterSpec(
            "flight.mach",
            "1",
            "trim Mach number at separation",
            "scenario flight_condition.mach",
            minimum=0.1,
        ),
        ParameterSpec(
            "flight.altitude_m",
            "m",
            "trim altitude at separation",
            "scenario flight_condition.altitude_m",
            minimum=0.0,
        ),
        ParameterSpec(
            "initial.omega_z_rad_s",
            "rad/s",
            "initial pitch-rate perturbation from trim",
            "scenario initial_perturbation",
        ),
        ParameterSpec(
            "initial.alpha_rad",
            "rad",
            "initial angle-of-attack perturbation from trim",
            "scenario initial_perturbation",
        ),
        ParameterSpec(
            "actuator.time_constant_s",
            "s",
            "elevator first-order lag",
            "scenario actuator time_constant_s",
            minimum=1e-6,
        ),
        ParameterSpec(
            "actuator.rate_limit_rad_s",
            "rad/s",
            "elevator rate limit",
            "scenario actuator rate_limit",
            minimum=1e-9,
        ),
        ParameterSpec(
            "actuator.position_limit_rad",
            "rad",
            "elevator position limit",
            "scenario actuator position_limit",
            minimum=1e-9,
            maximum=math.pi / 2,
        ),
    ]
    for config in CONFIGURATIONS:
        specs += [
            ParameterSpec(
                f"mass.{config}.mass_factor",
                "1",
                f"multiplies the {config} mass (linear model: the load scaling only)",
                "1",
                minimum=1e-3,
            ),
            ParameterSpec(
                f"inertia.{config}.inertia_zz_factor",
                "1",
                f"multiplies the {config} pitch inertia J_z (linear model: the load scaling only)",
                "1",
                minimum=1e-3,
            ),
            ParameterSpec(
                f"cg.{config}.shift_m",
                "m",
                f"moves the {config} CG aft: C_mz += (shift / L) C_L",
                "0",
                models=NONLINEAR,
            ),
            ParameterSpec(
                f"aero.{config}.cm_bias",
                "1",
                f"added to the {config} C_mz constant",
                "0",
                models=NONLINEAR,
            ),
        ]
        for suffix, text in _AERO_FACTORS:
            specs.append(
                ParameterSpec(
                    f"aero.{config}.{suffix}", "1", f"{config}: {text}", "1", models=NONLINEAR
                )
            )
    specs += [
        ParameterSpec(
            "sensor.omega_z.noise_rad_s",
            "rad/s",
            "standard deviation of the white noise on the omega_z the controller is fed",
            "0",
            reflyable=False,
            minimum=0.0,
        ),
        ParameterSpec(
            "sensor.omega_z.bias_rad_s",
            "rad/s",
            "bias on the omega_z the controller is fed",
            "0",
            reflyable=False,
        ),
        ParameterSpec(
            "sensor.alpha.noise_rad",
            "rad",
            "standard deviation of the white noise on the alpha the controller is fed",
            "0",
            reflyable=False,
            minimum=0.0,
        ),
        ParameterSpec(
            "sensor.alpha.bias_rad",
            "rad",
            "bias on the alpha the controller is fed",
            "0",
            reflyable=False,
        ),
        ParameterSpec(
            "sensor.noise_seed",
            "1",
            "seed of the sensor noise (an integer; set it"
            " from the run's seed, it is not a dispersion)",
            "0",
            reflyable=False,
            integer=True,
            minimum=0.0,
            maximum=2.0**53,
        ),
        ParameterSpec(
            "controller.trigger_phase",
            "phase",
            "first separation phase that selects mode 2 (1 BOLT_FIRED .. 5 LATERAL_PUSH_DONE)",
            "the case's trigger_phase (the controller node's default, BOLT_FIRED)",
            integer=True,
            minimum=1.0,
            maximum=5.0,
        ),
        ParameterSpec(
            "controller.switch_delay_s",
            "s",
            "delay of every phase signal to the supervisor (the mode switches late)",
            "0",
            reflyable=False,
            minimum=0.0,
        ),
        ParameterSpec(
            "uncertainty.factor",
            "1",
            "constant F = factor I (p x q) for the whole"
            " run (paper eq. 10-13), replacing the scenario's F(t) profile",
            "the scenario's profile (constant/vertex: its value)",
            models=LINEAR,
            minimum=-1.0,
            maximum=1.0,
        ),
    ]
    return {spec.name: spec for spec in specs}


PARAMETERS: Final[Mapping[str, ParameterSpec]] = _parameter_table()
"""Every dispersable parameter by its stable dotted name."""

METRICS: Final[Mapping[str, MetricSpec]] = {
    spec.name: spec
    for spec in (
        MetricSpec("peak_omega_z_rad_s", "rad/s", "max |omega_z| over the states at t >= t0"),
        MetricSpec(
            "peak_alpha_dev_rad",
            "rad",
            "max |alpha - alpha0_j(M, q)| over the states at t >= t0, alpha0_j(M, q) the alpha"
            " of the operating point the controller flies about at that state: the mode answering"
            " it, at the state's own Mach and q (the nominal trim schedule interpolated; fixed"
            " points: the nominal fixed trim)",
        ),
        MetricSpec("peak_delta_e_rad", "rad", "max |delta_e| (elevator position) over t >= t0"),
        MetricSpec(
            "time_saturated_s",
            "s",
            "control period times the number of commands of the run clipped at u_limit",
        ),
        MetricSpec(
            "hold_steps",
            "1",
            "commands that were watchdog holds (state rejected: non-finite or out of range)",
        ),
        MetricSpec(
            "switch_time_s",
            "s",
            "time of the first state answered in mode 2 (NaN: never switched)",
        ),
        MetricSpec(
            "settling_time_s",
            "s",
            "2 % settling of omega_z after the switch, as fairsep_analysis (metrics.json"
            " phases.post.settling_time_s): the time after switch_time_s of the first state"
            " after the last one with |omega_z| > 0.02 max |omega_z| (max over t >= switch"
            " time); NaN if the last state is outside or the run never switched",
        ),
        MetricSpec(
            "settling_time_alpha_s",
            "s",
            "the same rule for alpha - alpha0_j(M, q) (states from the switch on, all answered in"
            " the final mode); fairsep_analysis's settling_time_alpha_s uses one reference alpha"
            " instead",
        ),
        MetricSpec("final_omega_z_rad_s", "rad/s", "omega_z at the last state"),
        MetricSpec(
            "final_alpha_dev_rad",
            "rad",
            "alpha - alpha0_j(M, q) at the last state (the final mode's point at its Mach and q)",
        ),
        MetricSpec(
            "diverged",
            "1",
            "1 if any state was rejected by the watchdog (hold_steps > 0), else 0",
        ),
    )
}
"""Per-run metrics by name."""


def parameters_markdown() -> str:
    """The PARAMETERS table in Markdown (docs/montecarlo-physics.md holds this text, tested)."""
    lines = [
        "| parameter | unit | models | refly | nominal | range | what |",
        "|---|---|---|---|---|---|---|",
    ]
    for spec in PARAMETERS.values():
        low = "" if spec.minimum is None else f"{spec.minimum:g}"
        high = "" if spec.maximum is None else f"{spec.maximum:g}"
        bounds = f"[{low}, {high}]" if low or high else ""
        lines.append(
            f"| `{spec.name}` | {spec.unit} | {', '.join(spec.models)} |"
            f" {'yes' if spec.reflyable else 'no'} | {spec.nominal} | {bounds} |"
            f" {spec.description}{' (integer)' if spec.integer else ''} |"
        )
    return "\n".join(lines) + "\n"


def metrics_markdown() -> str:
    """The METRICS table in Markdown (docs/montecarlo-physics.md holds this text, tested)."""
    lines = ["| metric | unit | definition |", "|---|---|---|"]
    lines += [f"| `{m.name}` | {m.unit} | {m.description} |" for m in METRICS.values()]
    return "\n".join(lines) + "\n"


# --- the case ----------------------------------------------------------------------------------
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
class _Prepared:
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


_PREPARED: dict[int, tuple[BatchCase, _Prepared]] = {}


def _prepare(case: BatchCase) -> _Prepared:
    key = id(case)
    hit = _PREPARED.get(key)
    if hit is not None and hit[0] is case:
        return hit[1]
    for cached_case, prepared in _PREPARED.values():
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
        nominal = Simulation(
            scenario,
            control_rate_hz=case.control_rate_hz,
            substeps=case.substeps,
            duration_s=case.duration_s,
            vehicle=vehicle,
        )
    except FairsepError as error:
        raise DispersionError(str(error)) from None
    x_trim, u_trim = nominal.controller_operating_points()
    try:
        points = nominal.controller_trim()
    except FairsepError as error:
        raise DispersionError(str(error)) from None
    prepared = _Prepared(
        case=case,
        scenario=scenario,
        vehicle=vehicle,
        design=design,
        x_trim=x_trim,
        u_trim=u_trim,
        points=points,
        duration_s=nominal.duration_s,
    )
    if len(_PREPARED) > 8:
        _PREPARED.clear()
    _PREPARED[key] = (case, prepared)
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
    prepared = _prepare(case)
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
    model = _prepare(case).scenario.model
    for name in names:
        spec = PARAMETERS.get(name)
        if spec is None:
            raise DispersionError(f"unknown dispersion parameter {name!r}")
        if model not in spec.models:
            raise DispersionError(
                f"parameter {name!r} applies to the {'/'.join(spec.models)} model, the case"
                f" flies the {model} one"
            )


# --- one dispersed run: the data -----------------------------------------------------------
@dataclass(frozen=True)
class _Controller:
    """The controller side of a dispersed run: trigger, delay, sensor model."""

    trigger_phase: int
    switch_delay_s: float
    noise_seed: int
    omega_bias_rad_s: float
    omega_noise_rad_s: float
    alpha_bias_rad: float
    alpha_noise_rad: float


def _checked(values: Mapping[str, float]) -> dict[str, float]:
    out: dict[str, float] = {}
    for name, raw in values.items():
        spec = PARAMETERS[name]
        value = float(raw)
        if not math.isfinite(value):
            raise RunError(f"{name} = {value!r} must be finite")
        if spec.minimum is not None and value < spec.minimum:
            raise RunError(f"{name} = {value:g} is below its minimum {spec.minimum:g}")
        if spec.maximum is not None and value > spec.maximum:
            raise RunError(f"{name} = {value:g} is above its maximum {spec.maximum:g}")
        if spec.integer and value != math.floor(value):
            raise RunError(f"{name} = {value!r} must be an integer")
        out[name] = value
    return out


def _scaled_polynomial(polynomial: AeroPolynomial, factor: float) -> AeroPolynomial:
    return AeroPolynomial(**{term: getattr(polynomial, term) * factor for term in POLYNOMIAL_TERMS})


def dispersed_vehicle(vehicle: VehicleData, values: Mapping[str, float]) -> VehicleData:
    """The vehicle with the mass, inertia, CG and aerodynamic dispersions of ``values`` applied.

    Parameters absent from ``values`` leave their term untouched (the same bits).
    """
    configurations: dict[str, ConfigurationData] = {}
    for name, config in vehicle.configurations.items():
        aero = config.aero
        c_d, c_l, c_mz = aero.c_d, aero.c_l, aero.c_mz
        get = values.get
        if (f := get(f"aero.{name}.cl_alpha_factor")) is not None:
            c_l = dataclasses.replace(c_l, alpha=c_l.alpha * f)
        if (f := get(f"aero.{name}.cm_alpha_factor")) is not None:
            c_mz = dataclasses.replace(c_mz, alpha=c_mz.alpha * f)
        if (f := get(f"aero.{name}.cm_delta_factor")) is not None:
            c_mz = dataclasses.replace(c_mz, delta=c_mz.delta * f)
        if (f := get(f"aero.{name}.cm_damping_factor")) is not None:
            c_mz = dataclasses.replace(c_mz, omega_bar=c_mz.omega_bar * f)
        if (f := get(f"aero.{name}.cd_factor")) is not None:
            c_d = _scaled_polynomial(c_d, f)
        if (bias := get(f"aero.{name}.cm_bias")) is not None:
            c_mz = dataclasses.replace(c_mz, constant=c_mz.constant + bias)
        cg_x_m = config.cg_x_m
        if (shift := get(f"cg.{name}.shift_m")) is not None:
            arm = shift / config.reference_length_m
            c_mz = AeroPolynomial(
                **{
                    term: getattr(c_mz, term) + arm * getattr(c_l, term)
                    for term in POLYNOMIAL_TERMS
                }
            )
            cg_x_m = cg_x_m + shift
        mass_kg = config.mass_kg
        if (f := get(f"mass.{name}.mass_factor")) is not None:
            mass_kg = mass_kg * f
        inertia = config.inertia_zz_kg_m2
        if (f := get(f"inertia.{name}.inertia_zz_factor")) is not None:
            inertia = inertia * f
        configurations[name] = dataclasses.replace(
            config,
            mass_kg=mass_kg,
            inertia_zz_kg_m2=inertia,
            cg_x_m=cg_x_m,
            aero=dataclasses.replace(aero, c_d=c_d, c_l=c_l, c_mz=c_mz),
        )
    return dataclasses.replace(vehicle, configurations=configurations)


def _stretched(history: IncrementHistory, factor: float) -> IncrementHistory:
    return IncrementHistory(
        tuple(offset * factor for offset in history.knot_offsets_s), history.shape, history.peak
    )


def dispersed_scenario(scenario: Scenario, values: Mapping[str, float]) -> Scenario:
    """The scenario with the timing, disturbance, flight, initial, actuator and F dispersions.

    Raises:
        RunError: the dispersed phases are out of order, or the actuator is invalid.
    """
    get = values.get
    changes: dict[str, Any] = {}
    if (t0 := get("separation_time_s")) is not None:
        changes["separation_time_s"] = t0
    timeline = scenario.timeline
    offsets = {
        "forward_push": timeline.forward_push_s,
        "clear_of_body": timeline.clear_of_body_s,
        "safe_distance": timeline.safe_distance_s,
        "lateral_push_done": timeline.lateral_push_done_s,
    }
    if any(f"disturbance.phase_delay_s.{phase}" in values for phase in PHASE_DELAYS):
        moved = {
            phase: offset + get(f"disturbance.phase_delay_s.{phase}", 0.0)
            for phase, offset in offsets.items()
        }
        order = [0.0, *moved.values()]
        if any(later <= earlier for earlier, later in itertools.pairwise(order)):
            raise RunError(
                "dispersed phase offsets from t0 must stay strictly increasing and > 0, got "
                + ", ".join(f"{phase} {offset:.6g} s" for phase, offset in moved.items())
            )
        changes["timeline"] = SeparationTimeline(
            forward_push_s=moved["forward_push"],
            clear_of_body_s=moved["clear_of_body"],
            safe_distance_s=moved["safe_distance"],
            lateral_push_done_s=moved["lateral_push_done"],
            forward_acceleration_m_s2=timeline.forward_acceleration_m_s2,
            lateral_acceleration_m_s2=timeline.lateral_acceleration_m_s2,
        )
    disturbance = scenario.disturbance
    if disturbance is not None:
        if (scale := get("disturbance.scale")) is not None:
            disturbance = disturbance.scaled(scale)
        if (stretch := get("disturbance.duration_factor")) is not None:
            disturbance = DisturbanceProfile(
                c_l=_stretched(disturbance.c_l, stretch),
                c_d=_stretched(disturbance.c_d, stretch),
                c_y=_stretched(disturbance.c_y, stretch),
                c_mz=_stretched(disturbance.c_mz, stretch),
                bolt_torque_peak_nm=disturbance.bolt_torque_peak_nm,
                bolt_pulse_duration_s=disturbance.bolt_pulse_duration_s * stretch,
            )
        changes["disturbance"] = disturbance
    condition = scenario.flight_condition
    if "flight.mach" in values or "flight.altitude_m" in values:
        changes["flight_condition"] = dataclasses.replace(
            condition,
            mach=get("flight.mach", condition.mach),
            altitude_m=get("flight.altitude_m", condition.altitude_m),
        )
    if (omega0 := get("initial.omega_z_rad_s")) is not None:
        changes["initial_omega_z_rad_s"] = omega0
    if (alpha0 := get("initial.alpha_rad")) is not None:
        changes["initial_alpha_rad"] = alpha0
    actuator = scenario.actuator
    if any(name.startswith("actuator.") for name in values):
        try:
            changes["actuator"] = ElevatorActuator(
                time_constant_s=get("actuator.time_constant_s", actuator.time_constant_s),
                position_limit_rad=get("actuator.position_limit_rad", actuator.position_limit_rad),
                rate_limit_rad_s=get("actuator.rate_limit_rad_s", actuator.rate_limit_rad_s),
            )
        except (ValueError, FairsepError) as error:
            raise RunError(f"actuator: {error}") from None
    if (factor := get("uncertainty.factor")) is not None:
        assert scenario.plant is not None
        shape = scenario.plant.uncertainty_shape
        changes["uncertainty"] = UncertaintySpec(
            profile="constant", value=factor * np.eye(shape[0], shape[1])
        )
    return dataclasses.replace(scenario, **changes) if changes else scenario


def _controller(case: BatchCase, values: Mapping[str, float]) -> _Controller:
    get = values.get
    return _Controller(
        trigger_phase=int(get("controller.trigger_phase", case.trigger_phase)),
        switch_delay_s=get("controller.switch_delay_s", 0.0),
        noise_seed=int(get("sensor.noise_seed", 0.0)),
        omega_bias_rad_s=get("sensor.omega_z.bias_rad_s", 0.0),
        omega_noise_rad_s=get("sensor.omega_z.noise_rad_s", 0.0),
        alpha_bias_rad=get("sensor.alpha.bias_rad", 0.0),
        alpha_noise_rad=get("sensor.alpha.noise_rad", 0.0),
    )


def _simulation(prepared: _Prepared, values: Mapping[str, float]) -> Simulation:
    case = prepared.case
    scenario = dispersed_scenario(prepared.scenario, values)
    vehicle_keys = ("mass.", "inertia.", "cg.", "aero.")
    vehicle = (
        dispersed_vehicle(prepared.vehicle, values)
        if any(name.startswith(vehicle_keys) for name in values)
        else prepared.vehicle
    )
    try:
        return Simulation(
            scenario,
            control_rate_hz=case.control_rate_hz,
            substeps=case.substeps,
            duration_s=prepared.duration_s,
            vehicle=vehicle,
        )
    except FairsepError as error:
        raise RunError(str(error)) from None


def _trim_parameters(prepared: _Prepared) -> dict[str, Any]:
    """The controller node's operating-point parameters of the nominal case (as ``scenario``)."""
    if prepared.scenario.trim_schedule is not None:
        return {"trim_schedule": prepared.scenario.trim_schedule}
    x_trim, u_trim = prepared.points.fixed_rows()
    return {
        "x_trim": [float(v) for v in x_trim.ravel()],
        "u_trim_rad": [float(v) for v in u_trim],
        "trim_id": prepared.points.id,
    }


def _supervisor(prepared: _Prepared, trigger_phase: int) -> SwitchingSupervisor:
    try:
        return SwitchingSupervisor(
            law=SwitchingStateFeedback(prepared.design, None),
            operating_points=prepared.points,
            u_limit_rad=prepared.case.u_limit_rad,
            trigger_phase=trigger_phase,
        )
    except (FairsepError, ValueError) as error:
        raise RunError(f"supervisor: {error}") from None


# --- metrics -----------------------------------------------------------------------------------
def settling_time_s(t_s: FloatArray, deviation: FloatArray, t_from_s: float) -> float:
    """fairsep_common.settling's 2 % settling time after t_from_s (NaN where it is undefined)."""
    return float(settling_time(t_s, deviation, t_from_s, SETTLING_BAND)[0])


def _metrics(  # noqa: PLR0917 (the aligned arrays of one run)
    t_s: FloatArray,
    omega: FloatArray,
    alpha: FloatArray,
    delta_e: FloatArray,
    mode: npt.NDArray[np.int64],
    saturated: npt.NDArray[np.bool_],
    hold: npt.NDArray[np.bool_],
    alpha0: FloatArray,
    t0_s: float,
    period_s: float,
) -> dict[str, float]:
    """The METRICS of one run from its states (k = 0..n) and decisions (k = 0..n-1).

    ``alpha0[k]`` is the alpha of the operating point flown about at state k (the answering
    mode's, at the state's Mach and q). The mode only rises, so from the switch on every state
    is answered in the final mode: ``alpha - alpha0`` there is the final mode's deviation.
    """
    after = t_s >= t0_s
    alpha_dev = alpha - alpha0
    switched = np.nonzero(mode[:-1] == MODE_WITHOUT_FAIRING)[0]
    switch_time = float(t_s[switched[0]]) if switched.size else math.nan
    final_dev = alpha_dev
    holds = int(np.count_nonzero(hold))
    return {
        "peak_omega_z_rad_s": float(np.max(np.abs(omega[after]))) if after.any() else math.nan,
        "peak_alpha_dev_rad": float(np.max(np.abs(alpha_dev[after]))) if after.any() else math.nan,
        "peak_delta_e_rad": float(np.max(np.abs(delta_e[after]))) if after.any() else math.nan,
        "time_saturated_s": int(np.count_nonzero(saturated)) * period_s,
        "hold_steps": float(holds),
        "switch_time_s": switch_time,
        "settling_time_s": settling_time_s(t_s, omega, switch_time) if switched.size else math.nan,
        "settling_time_alpha_s": settling_time_s(t_s, final_dev, switch_time)
        if switched.size
        else math.nan,
        "final_omega_z_rad_s": float(omega[-1]),
        "final_alpha_dev_rad": float(final_dev[-1]),
        "diverged": 1.0 if holds else 0.0,
    }


# --- the reference path ----------------------------------------------------------------------
def fly_one(case: BatchCase, values: Mapping[str, float]) -> dict[str, float]:
    """Fly one dispersed run on the reference path; return its METRICS.

    The simulator's :class:`Simulation` stepped under the controller node's
    :class:`SwitchingSupervisor` (nominal operating points, the case's saturation and trigger),
    each state's separation events delivered before the state is answered, as
    :func:`fairsep_sim.core.simulation.simulate_closed_loop` does (plus the switch delay and the
    sensor model of the module docstring).

    Raises:
        DispersionError: the case or a parameter name is invalid.
        RunError: this run fails (a value out of range, the state leaves the model).
    """
    prepared = _prepare(case)
    check_values(case, list(values))
    dispersed = _checked(values)
    controller = _controller(case, dispersed)
    simulation = _simulation(prepared, dispersed)
    supervisor = _supervisor(prepared, controller.trigger_phase)
    n = simulation.n_steps
    t = np.empty(n + 1)
    omega = np.empty(n + 1)
    alpha = np.empty(n + 1)
    delta_e = np.empty(n + 1)
    alpha0 = np.empty(n + 1)
    mode = np.empty(n + 1, dtype=np.int64)
    saturated = np.zeros(n, dtype=bool)
    hold = np.zeros(n, dtype=bool)
    pending: list[tuple[float, int]] = []
    delay = controller.switch_delay_s
    try:
        output = simulation.reset()
        while True:
            k = output.step
            pending.extend((event.t_s + delay, event.phase) for event in output.events)
            due = [phase for when, phase in pending if when <= output.t_s + TIME_TOLERANCE_S]
            pending = [
                (when, phase) for when, phase in pending if when > output.t_s + TIME_TOLERANCE_S
            ]
            for phase in due:
                supervisor.on_separation_phase(phase)
            state = output.state
            t[k] = output.t_s
            omega[k] = state.omega_z_rad_s
            alpha[k] = state.alpha_rad
            delta_e[k] = state.delta_e_rad
            mode[k] = supervisor.mode
            alpha0[k] = supervisor.operating_point(
                supervisor.mode, state.mach, state.dynamic_pressure_pa
            )[0][1]
            if simulation.done:
                break
            measured = np.array(
                (
                    state.omega_z_rad_s
                    + controller.omega_bias_rad_s
                    + controller.omega_noise_rad_s * sensor_noise(controller.noise_seed, k, 0),
                    state.alpha_rad
                    + controller.alpha_bias_rad
                    + controller.alpha_noise_rad * sensor_noise(controller.noise_seed, k, 1),
                ),
                dtype=float,
            )
            decision = supervisor.decide(
                measured,
                k,
                output.t_s,
                mach=state.mach,
                dynamic_pressure_pa=state.dynamic_pressure_pa,
            )
            saturated[k] = decision.saturated
            hold[k] = decision.hold
            output = simulation.step(decision.delta_e_rad)
    except FairsepError as error:
        raise RunError(f"at t = {simulation.t_s:.6g} s: {error}") from None
    return _metrics(
        t,
        omega,
        alpha,
        delta_e,
        mode,
        saturated,
        hold,
        alpha0,
        simulation.separation_time_s,
        simulation.control_period_s,
    )


def _columns(values: Mapping[str, npt.ArrayLike]) -> tuple[dict[str, FloatArray], int]:
    columns = {
        name: np.asarray(column, dtype=np.float64).reshape(-1) for name, column in values.items()
    }
    lengths = {column.size for column in columns.values()}
    if len(lengths) > 1:
        raise DispersionError(
            "every values array must have the same length, got "
            + ", ".join(f"{name} {column.size}" for name, column in columns.items())
        )
    return columns, (lengths.pop() if lengths else 0)


def fly_batch_reference(
    case: BatchCase, values: Mapping[str, npt.ArrayLike], n_runs: int | None = None
) -> BatchResult:
    """:func:`fly_batch` as a loop over :func:`fly_one` (the reference for the batch path)."""
    check_values(case, list(values))
    columns, n = _columns(values)
    if n_runs is not None:
        if columns and n != n_runs:
            raise DispersionError(f"values hold {n} runs, n_runs is {n_runs}")
        n = n_runs
    metrics = {name: np.full(n, math.nan) for name in METRICS}
    errors: list[str | None] = [None] * n
    for i in range(n):
        try:
            result = fly_one(case, {name: float(column[i]) for name, column in columns.items()})
        except RunError as error:
            errors[i] = str(error)
            continue
        for name, value in result.items():
            metrics[name][i] = value
    return BatchResult(metrics=metrics, errors=errors)


_CONTROLLER_ONLY: Final = ("sensor.", "controller.")


def trigger_step(
    phase_starts_s: Sequence[float],
    trigger_phase: int,
    switch_delay_s: float,
    period_s: float,
    n_steps: int,
) -> int:
    """The first step whose state the supervisor answers in mode 2 (n_steps + 1: never).

    As :func:`fly_one` delivers the phases: a phase starting at s is reported with the state of
    the first step k with s <= k T + tol (:meth:`Simulation.phase_changes_at_step`) and reaches
    the supervisor at the first step from then on with s + delay <= k T + tol.
    """
    best = n_steps + 1
    for phase in range(trigger_phase, len(phase_starts_s) + 1):
        start = phase_starts_s[phase - 1]
        reported = _first_step_at_or_after(start, period_s)
        delivered = max(reported, _first_step_at_or_after(start + switch_delay_s, period_s))
        if reported <= n_steps and delivered <= n_steps:
            best = min(best, delivered)
    return best


def _first_step_at_or_after(t_s: float, period_s: float) -> int:
    """The smallest k >= 0 with t_s <= k T + tol (the float expressions of the simulator)."""
    k = max(0, math.ceil((t_s - TIME_TOLERANCE_S) / period_s))
    while k > 0 and t_s <= (k - 1) * period_s + TIME_TOLERANCE_S:
        k -= 1
    while t_s > k * period_s + TIME_TOLERANCE_S:
        k += 1
    return k


@dataclass
class _BatchArrays:
    """The kernel inputs of the runs that set up (rows), in run order."""

    rows: list[int] = field(default_factory=list)
    x0: list[FloatArray] = field(default_factory=list)
    configurations: list[FloatArray] = field(default_factory=list)
    scalars: list[FloatArray] = field(default_factory=list)
    knots: list[FloatArray] = field(default_factory=list)
    shapes: list[FloatArray] = field(default_factory=list)
    counts: list[npt.NDArray[np.int64]] = field(default_factory=list)
    peaks: list[FloatArray] = field(default_factory=list)
    trigger: list[int] = field(default_factory=list)
    t0: list[float] = field(default_factory=list)
    sensor: list[tuple[float, float, float, float]] = field(default_factory=list)
    seeds: list[int] = field(default_factory=list)
    simulations: list[Simulation] = field(default_factory=list)


def _batch_supported(prepared: _Prepared, names: Sequence[str]) -> bool:
    """True if the compiled path covers the case (else fly_batch loops over fly_one)."""
    scenario = prepared.scenario
    if scenario.model == "linear":
        return "uncertainty.factor" in names or scenario.uncertainty.profile in (
            "none",
            "constant",
            "vertex",
        )
    simulation = prepared.cache.get(("simulation", ()))
    if simulation is None:
        simulation = _simulation(prepared, {})
        prepared.cache[("simulation", ())] = simulation
    return simulation.plant.knots.shape[1] <= MAX_KNOTS


def _set_up(prepared: _Prepared, dispersed: dict[str, float], arrays: _BatchArrays) -> None:
    """Append one run's kernel inputs (its Simulation cached by the plant-side values)."""
    key = (
        "simulation",
        tuple(sorted((n, v) for n, v in dispersed.items() if not n.startswith(_CONTROLLER_ONLY))),
    )
    simulation = prepared.cache.get(key)
    if simulation is None:
        simulation = _simulation(prepared, dispersed)
        if len(prepared.cache) > 256:
            prepared.cache.clear()
        prepared.cache[key] = simulation
    controller = _controller(prepared.case, dispersed)
    _supervisor(prepared, controller.trigger_phase)  # validates as fly_one does
    plant = simulation.plant
    arrays.x0.append(simulation.initial_state)
    arrays.configurations.append(plant.configurations)
    arrays.scalars.append(plant.scalars)
    arrays.knots.append(plant.knots)
    arrays.shapes.append(plant.shapes)
    arrays.counts.append(plant.counts)
    arrays.peaks.append(plant.peaks)
    arrays.trigger.append(
        trigger_step(
            simulation.sequence.phase_start_times_s(),
            controller.trigger_phase,
            controller.switch_delay_s,
            simulation.control_period_s,
            simulation.n_steps,
        )
    )
    arrays.t0.append(simulation.separation_time_s)
    arrays.sensor.append(
        (
            controller.omega_bias_rad_s,
            controller.omega_noise_rad_s,
            controller.alpha_bias_rad,
            controller.alpha_noise_rad,
        )
    )
    arrays.seeds.append(controller.noise_seed)
    arrays.simulations.append(simulation)


def _stack(parts: list[FloatArray], width: int) -> FloatArray:
    """Stack per-run arrays, zero-padding the last axis to ``width``."""
    out = np.zeros((len(parts), *parts[0].shape[:-1], width), dtype=parts[0].dtype)
    for i, part in enumerate(parts):
        out[i, ..., : part.shape[-1]] = part
    return out


def _failure_message(simulation: Simulation, code: int, value: float, step: int) -> str:
    plant = simulation.plant
    assert isinstance(plant, NonlinearPlant)
    return f"at t = {step * simulation.control_period_s:.6g} s: {plant.error(code, value)}"


def fly_batch(
    case: BatchCase, values: Mapping[str, npt.ArrayLike], n_runs: int | None = None
) -> BatchResult:
    """Fly n dispersed runs of a case in one compiled loop; per-run metrics and errors.

    The same runs as :func:`fly_one` (equal to round-off, tested): each run's plant constants
    are those of its own :class:`Simulation` (trim, kernel rows), flown by
    :mod:`fairsep_sim.core.batch_kernel` with the supervisor's law, metrics computed online. A
    linear case whose F(t) is not constant (random, scripted) loops over :func:`fly_one`.

    Args:
        case: what the runs share.
        values: one array of length n per dispersed parameter (missing = nominal).
        n_runs: the number of runs when ``values`` is empty (all nominal); else its length.

    Returns:
        Metrics (NaN for a failed run) and per-run error messages (None: flown).

    Raises:
        DispersionError: the case, a parameter name or the array lengths are invalid.
    """
    prepared = _prepare(case)
    check_values(case, list(values))
    columns, n = _columns(values)
    if n_runs is not None:
        if columns and n != n_runs:
            raise DispersionError(f"values hold {n} runs, n_runs is {n_runs}")
        n = n_runs
    if not _batch_supported(prepared, list(columns)):
        return fly_batch_reference(case, values, n_runs)
    metrics = {name: np.full(n, math.nan) for name in METRICS}
    errors: list[str | None] = [None] * n
    arrays = _BatchArrays()
    for i in range(n):
        try:
            dispersed = _checked({name: float(column[i]) for name, column in columns.items()})
            _set_up(prepared, dispersed, arrays)
        except RunError as error:
            errors[i] = str(error)
            continue
        arrays.rows.append(i)
    if not arrays.rows:
        return BatchResult(metrics=metrics, errors=errors)
    first = arrays.simulations[0]
    n_good = len(arrays.rows)
    out = np.full((n_good, len(batch_kernel.BATCH_METRICS)), math.nan)
    status = np.zeros(n_good, dtype=np.int64)
    fail_value = np.zeros(n_good)
    fail_step = np.zeros(n_good, dtype=np.int64)
    law = SwitchingStateFeedback(prepared.design, None)
    gains = np.array([law.gain(j)[0] for j in (1, 2)], dtype=np.float64)
    limits = _supervisor(prepared, case.trigger_phase).limits
    flyer = (
        batch_kernel.fly_linear_batch
        if prepared.scenario.model == "linear"
        else batch_kernel.fly_nonlinear_batch
    )
    flyer(
        x0=np.ascontiguousarray(np.array(arrays.x0, dtype=np.float64)),
        configurations=_stack(arrays.configurations, ROW_WIDTH),
        scalars=np.array(arrays.scalars, dtype=np.float64),
        knots=_stack(arrays.knots, MAX_KNOTS),
        shapes=_stack(arrays.shapes, MAX_KNOTS),
        counts=np.array(arrays.counts, dtype=np.int64),
        peaks=np.array(arrays.peaks, dtype=np.float64),
        substeps=int(first.substeps),
        period_s=float(first.control_period_s),
        n_steps=int(first.n_steps),
        trigger_step=np.array(arrays.trigger, dtype=np.int64),
        t0_s=np.array(arrays.t0, dtype=np.float64),
        sensor=np.array(arrays.sensor, dtype=np.float64).reshape(n_good, 4),
        seeds=np.array(arrays.seeds, dtype=np.int64),
        gains=gains,
        trim_mach=np.ascontiguousarray(prepared.points.mach_grid, dtype=np.float64),
        trim_q=np.ascontiguousarray(prepared.points.dynamic_pressure_grid_pa, dtype=np.float64),
        trim_x0=np.ascontiguousarray(prepared.points.x0, dtype=np.float64),
        trim_u0=np.ascontiguousarray(prepared.points.u0_rad, dtype=np.float64),
        u_limit=float(case.u_limit_rad),
        limits=np.array([limits.max_abs_omega_z_rad_s, limits.max_abs_alpha_rad]),
        metrics=out,
        status=status,
        fail_value=fail_value,
        fail_step=fail_step,
    )
    column = {name: index for index, name in enumerate(batch_kernel.BATCH_METRICS)}
    for good, i in enumerate(arrays.rows):
        if status[good] != 0:
            errors[i] = _failure_message(
                arrays.simulations[good],
                int(status[good]),
                float(fail_value[good]),
                int(fail_step[good]),
            )
            continue
        for name in METRICS:
            metrics[name][i] = out[good, column[name]]
    return BatchResult(metrics=metrics, errors=errors)


# --- refly on ROS ------------------------------------------------------------------------------
@dataclass(frozen=True)
class ReflyParameters:
    """What makes the ROS simulator and controller fly one dispersed run.

    Attributes:
        simulator: simulator node parameters (``scenario`` is the written dispersed scenario).
        controller: controller node parameters (nominal operating points, trigger, gains file).
        files: the files written (scenario, vehicle if dispersed, gains if the case held a
            Design).
        not_reflown: dispersed parameters the nodes cannot fly (``reflyable=False``) whose
            value differs from nominal: the refly flies them at nominal.
    """

    simulator: dict[str, Any]
    controller: dict[str, Any]
    files: tuple[Path, ...]
    not_reflown: tuple[str, ...]


def _polynomial_terms(polynomial: AeroPolynomial) -> dict[str, float]:
    return {term: float(getattr(polynomial, term)) for term in POLYNOMIAL_TERMS}


def vehicle_document(vehicle: VehicleData) -> dict[str, Any]:
    """A vehicle file for :func:`fairsep_sim.core.vehicle.load_vehicle` of this (dispersed) data.

    Every polynomial term is written in full under ``configurations`` (no calibrated block), so
    loading it gives the same numbers bit for bit.
    """
    document = {key: value for key, value in vehicle.raw.items() if key != "calibrated"}
    configurations: dict[str, Any] = {}
    for name, config in vehicle.configurations.items():
        configurations[name] = {
            "mass_kg": float(config.mass_kg),
            "inertia_zz_kg_m2": float(config.inertia_zz_kg_m2),
            "cg_x_m": float(config.cg_x_m),
            "aero": {
                "c_d": _polynomial_terms(config.aero.c_d),
                "c_l": _polynomial_terms(config.aero.c_l),
                "c_mz": _polynomial_terms(config.aero.c_mz),
            },
        }
    document["configurations"] = configurations
    document["calibration"] = {"targets": vehicle.calibration_targets, "terms": {}}
    document["calibrated"] = {name: {} for name in vehicle.configurations}
    return document


def _history_document(history: IncrementHistory) -> dict[str, Any]:
    return {"shape": [float(v) for v in history.shape], "peak": float(history.peak)}


def scenario_document(
    raw: Mapping[str, Any], scenario: Scenario, vehicle_spec: str, duration_s: float
) -> dict[str, Any]:
    """A self-contained scenario file (sequence and actuator inline) of a (dispersed) scenario.

    Args:
        raw: the original scenario file's document (its plant, description, uncertainty kept).
        scenario: the (dispersed) scenario whose values are written.
        vehicle_spec: the vehicle name or file path to write.
        duration_s: the run length to write.
    """
    document = dict(raw)
    timeline = scenario.timeline
    disturbance = scenario.disturbance
    if disturbance is None:  # the file format needs one; scenario.disturbance stays false
        knots: list[float] = [0.0, 1.0]
        zero = {"shape": [0.0, 1.0], "peak": 0.0}
        disturbance_doc: dict[str, Any] = {
            "knot_offsets_s": knots,
            "delta_c_l": zero,
            "delta_c_d": zero,
            "delta_c_y": zero,
            "delta_c_mz": zero,
            "bolt_torque": {"peak_nm": 0.0, "pulse_duration_s": 0.005},
        }
    else:
        disturbance_doc = {
            "knot_offsets_s": [float(v) for v in disturbance.c_l.knot_offsets_s],
            "delta_c_l": _history_document(disturbance.c_l),
            "delta_c_d": _history_document(disturbance.c_d),
            "delta_c_y": _history_document(disturbance.c_y),
            "delta_c_mz": _history_document(disturbance.c_mz),
            "bolt_torque": {
                "peak_nm": float(disturbance.bolt_torque_peak_nm),
                "pulse_duration_s": float(disturbance.bolt_pulse_duration_s),
            },
        }
    document.update(
        name=f"{scenario.name}-dispersed",
        vehicle=vehicle_spec,
        flight_condition={
            "mach": float(scenario.flight_condition.mach),
            "altitude_m": float(scenario.flight_condition.altitude_m),
        },
        initial_perturbation={
            "omega_z_rad_s": float(scenario.initial_omega_z_rad_s),
            "alpha_rad": float(scenario.initial_alpha_rad),
        },
        timing={
            "separation_time_s": float(scenario.separation_time_s),
            "duration_s": float(duration_s),
        },
        separation={
            "sequence": {
                "timeline": {
                    "forward_push_s": float(timeline.forward_push_s),
                    "clear_of_body_s": float(timeline.clear_of_body_s),
                    "safe_distance_s": float(timeline.safe_distance_s),
                    "lateral_push_done_s": float(timeline.lateral_push_done_s),
                    "forward_acceleration_m_s2": float(timeline.forward_acceleration_m_s2),
                    "lateral_acceleration_m_s2": float(timeline.lateral_acceleration_m_s2),
                },
                "disturbance": disturbance_doc,
            },
            "disturbance": scenario.disturbance is not None,
            "switch_phase": SeparationPhase(scenario.switch_phase).name.lower(),
        },
        actuator={
            "time_constant_s": float(scenario.actuator.time_constant_s),
            "position_limit_rad": float(scenario.actuator.position_limit_rad),
            "rate_limit_rad_s": float(scenario.actuator.rate_limit_rad_s),
        },
    )
    spec = scenario.uncertainty
    if spec.profile == "constant" and spec.value is not None:
        document["uncertainty"] = {
            "profile": "constant",
            "value": [[float(v) for v in row] for row in spec.value],
        }
    return document


def not_reflyable(case: BatchCase, values: Mapping[str, float]) -> tuple[str, ...]:
    """The dispersed parameters the ROS nodes cannot fly whose value differs from nominal."""
    nominal = nominal_values(case)
    return tuple(
        name
        for name, value in values.items()
        if not PARAMETERS[name].reflyable and float(value) != nominal.get(name, math.nan)
    )


def refly_parameters(
    case: BatchCase, values: Mapping[str, float], directory: Path
) -> ReflyParameters:
    """Write the dispersed run's files into ``directory``; the nodes' parameters to fly it.

    The simulator gets a self-contained dispersed scenario file (and a dispersed vehicle file
    when the vehicle is dispersed), the controller the nominal operating points (as the scenario
    runner computes them for the undispersed scenario), the trigger phase, the saturation and the
    gains file. Sensor noise/bias and the switch delay have no node parameter: see
    ``not_reflown``.

    Raises:
        DispersionError: bad case or parameter names.
        RunError: the dispersed values are invalid (as :func:`fly_one`).
    """
    import yaml  # noqa: PLC0415

    from fairsep_common.gains_file import write_gains_yaml  # noqa: PLC0415

    prepared = _prepare(case)
    check_values(case, list(values))
    dispersed = _checked(values)
    directory.mkdir(parents=True, exist_ok=True)
    files: list[Path] = []
    scenario = dispersed_scenario(prepared.scenario, dispersed)
    vehicle_spec = prepared.scenario.vehicle
    if any(name.startswith(("mass.", "inertia.", "cg.", "aero.")) for name in dispersed):
        vehicle_path = directory / "vehicle.yaml"
        vehicle_path.write_text(
            yaml.safe_dump(
                vehicle_document(dispersed_vehicle(prepared.vehicle, dispersed)), sort_keys=False
            ),
            encoding="utf-8",
        )
        files.append(vehicle_path)
        vehicle_spec = str(vehicle_path.resolve())
    scenario_path = directory / "scenario.yaml"
    scenario_path.write_text(
        yaml.safe_dump(
            scenario_document(
                read_data_file(case.scenario, "scenarios")[0],
                scenario,
                vehicle_spec,
                prepared.duration_s,
            ),
            sort_keys=False,
        ),
        encoding="utf-8",
    )
    files.append(scenario_path)
    if isinstance(case.design, Design):
        gains_path = directory / "gains.yaml"
        write_gains_yaml(case.design, gains_path)
        files.append(gains_path)
        gains_file = str(gains_path.resolve())
    else:
        gains_file = str(Path(case.design).resolve())
    controller = _controller(case, dispersed)
    simulator_parameters: dict[str, Any] = {
        "scenario": str(scenario_path.resolve()),
        "control_rate_hz": float(case.control_rate_hz),
        "substeps": int(case.substeps),
        "separation_time_s": float(scenario.separation_time_s),
        "duration_s": float(prepared.duration_s),
    }
    controller_parameters: dict[str, Any] = {
        "gains_file": gains_file,
        "trigger_phase": int(controller.trigger_phase),
        "u_limit_rad": float(case.u_limit_rad),
        **_trim_parameters(prepared),
    }
    return ReflyParameters(
        simulator=simulator_parameters,
        controller=controller_parameters,
        files=tuple(files),
        not_reflown=not_reflyable(case, dispersed),
    )
