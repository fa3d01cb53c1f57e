"""Scenario files: loading and strict validation.

A scenario is a YAML file, shipped as package data in ``fairsep_sim/data/scenarios/<name>.yaml``
(and installed to ``share/fairsep_sim/scenarios``) or given as a path. It names the model
(linear switched plant or nonlinear longitudinal model), the flight condition, the initial
perturbation, the timing, the separation sequence file (``data/separation/<name>.yaml``: timeline
and disturbance), the actuator file (``data/actuators/<name>.yaml``) and, for linear plants, the
uncertainty profile F(t).

Every key is checked: an unknown key, a missing key, a wrong type or a value out of range raises
:class:`ScenarioError` whose message names the file and the dotted key.
"""

from __future__ import annotations

import importlib.resources
import itertools
import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
import numpy.typing as npt

from fairsep_common.bounded import quote
from fairsep_common.errors import PlantError
from fairsep_common.phases import SeparationPhase
from fairsep_common.plant import SwitchedPlant, load_plant
from fairsep_common.yaml_files import parse_yaml, read_yaml
from fairsep_sim.core.actuator import ElevatorActuator
from fairsep_sim.core.errors import FairsepSimError
from fairsep_sim.core.separation import (
    DisturbanceProfile,
    IncrementHistory,
    SeparationSequence,
    SeparationTimeline,
)
from fairsep_sim.core.uncertainty import (
    ConstantFactor,
    RandomPiecewiseConstantFactor,
    ScriptedFactor,
    UncertaintyProfile,
    spectral_norm,
)

__all__ = [
    "DEFAULT_SCENARIO",
    "MAX_DURATION_S",
    "SCENARIO_NAMES",
    "FlightCondition",
    "Scenario",
    "ScenarioError",
    "UncertaintySpec",
    "list_scenarios",
    "load_scenario",
    "read_data_file",
]

FloatArray = npt.NDArray[np.float64]
PACKAGE = "fairsep_sim"
DEFAULT_SCENARIO = "separation-nonlinear"
#: Longest flight a scenario, the simulator or ``scenario --duration-s`` may ask for [s of sim
#: time]: an hour at 1 kHz is 3.6 M steps (a bag of about 1 GB); longer is a typo, not a flight.
MAX_DURATION_S = 3600.0
SCENARIO_NAMES = ("paper-3.1-linear", "paper-3.2-linear-uncertain", "separation-nonlinear")
#: State order the simulator's linear model flies (and reports as VehicleState omega_z, alpha).
SIMULATOR_STATE_ORDER = ("omega_z", "alpha")
PHASE_NAMES = {phase.name.lower(): phase for phase in SeparationPhase}
UNCERTAINTY_PROFILES = ("none", "constant", "vertex", "random", "scripted")
_MISSING: Any = object()


class ScenarioError(FairsepSimError):
    """A scenario file is invalid; the message names the file and the offending key."""


@dataclass(frozen=True)
class FlightCondition:
    """Trim flight condition: Mach number and altitude (m)."""

    mach: float
    altitude_m: float


@dataclass(frozen=True)
class UncertaintySpec:
    """F(t) profile as written in the scenario; built into a profile by :meth:`build`.

    Attributes:
        profile: ``none``, ``constant``, ``vertex``, ``random`` or ``scripted``.
        value: F for ``constant`` (p x q), or None.
        sign: +1 or -1 for ``vertex`` (F = sign * I).
        seed: generator seed for ``random``.
        hold_time_s: redraw interval for ``random``.
        segments: ``scripted``: (phase, F) pairs, F in force from that phase's start on.
    """

    profile: str
    value: FloatArray | None = None
    sign: float = 1.0
    seed: int = 0
    hold_time_s: float = 0.1
    segments: tuple[tuple[SeparationPhase, FloatArray], ...] = ()

    def build(
        self, shape: tuple[int, int], sequence: SeparationSequence, duration_s: float
    ) -> UncertaintyProfile | None:
        """The profile for an uncertainty of shape (p, q) on this sequence; None for ``none``."""
        if self.profile == "none" or shape == (0, 0):
            return None
        if self.profile == "constant":
            assert self.value is not None
            return ConstantFactor(value=self.value, shape=shape)
        if self.profile == "vertex":
            return ConstantFactor(value=self.sign * np.eye(*shape), shape=shape)
        if self.profile == "random":
            return RandomPiecewiseConstantFactor.create(
                shape, self.seed, self.hold_time_s, duration_s
            )
        starts = sequence.phase_start_times_s()
        times = tuple(
            -math.inf if phase == SeparationPhase.ARMED else starts[int(phase) - 1]
            for phase, _ in self.segments
        )
        return ScriptedFactor(
            times_s=times,
            values=tuple(value for _, value in self.segments),
            initial=np.zeros(shape),
            shape=shape,
        )


@dataclass(frozen=True)
class Scenario:
    """A validated scenario (SI units and radians).

    Attributes:
        name: scenario name.
        description: one line for humans.
        source: the file it was read from.
        model: ``linear`` or ``nonlinear``.
        plant: linear switched plant (linear model only).
        vehicle: vehicle data spec for ``vehicle.load_vehicle`` (geometry, mass, inertia,
            atmosphere; the nonlinear model's data, the linear model's load scaling).
        flight_condition: trim Mach and altitude.
        initial_omega_z_rad_s: initial pitch-rate perturbation from trim.
        initial_alpha_rad: initial angle-of-attack perturbation from trim.
        separation_time_s: t0, bolt time.
        duration_s: run length.
        timeline: separation phase offsets and fairing kinematics.
        disturbance: separation disturbance histories, None when disabled.
        switch_phase: phase at which the configuration changes 1 -> 2.
        uncertainty: F(t) profile specification.
        actuator: elevator actuator.
        trim_schedule: the trim schedule the controller flies (a fairsep_common preset name or
            a file, fairsep_common.trim_schedule), or None for fixed operating points (the
            trim at ``flight_condition``; zero for the linear model).
        design: the design flown when none is named (``scenario --design``), e.g. the
            paper-theorem design made for a linear scenario's plant; None: the stack's default.
    """

    name: str
    description: str
    source: str
    model: Literal["linear", "nonlinear"]
    plant: SwitchedPlant | None
    vehicle: str
    flight_condition: FlightCondition
    initial_omega_z_rad_s: float
    initial_alpha_rad: float
    separation_time_s: float
    duration_s: float
    timeline: SeparationTimeline
    disturbance: DisturbanceProfile | None
    switch_phase: SeparationPhase
    uncertainty: UncertaintySpec
    actuator: ElevatorActuator
    trim_schedule: str | None = None
    design: str | None = None

    def sequence(self, separation_time_s: float | None = None) -> SeparationSequence:
        """The separation sequence placed at t0 (default: the scenario's separation time)."""
        return SeparationSequence(
            bolt_time_s=self.separation_time_s if separation_time_s is None else separation_time_s,
            timeline=self.timeline,
            disturbance=self.disturbance,
            switch_phase=self.switch_phase,
        )


class _Section:
    """A mapping being validated: typed getters that record which keys were read."""

    def __init__(self, data: Any, path: str, file: str) -> None:
        if not isinstance(data, Mapping):
            raise ScenarioError(
                f"{file}: key '{path or '<top level>'}' must be a mapping, "
                f"got {type(data).__name__}"
            )
        self.data = data
        self.path = path
        self.file = file
        self.used: set[str] = set()

    def _key(self, key: str) -> str:
        return f"{self.path}.{key}" if self.path else key

    def error(self, key: str, problem: str) -> ScenarioError:
        return ScenarioError(f"{self.file}: key '{self._key(key)}': {problem}")

    def has(self, key: str) -> bool:
        return key in self.data

    def raw(self, key: str, default: Any = _MISSING) -> Any:
        self.used.add(key)
        if key not in self.data:
            if default is _MISSING:
                raise self.error(key, "missing")
            return default
        return self.data[key]

    def number(
        self,
        key: str,
        *,
        minimum: float | None = None,
        maximum: float | None = None,
        positive: bool = False,
        default: Any = _MISSING,
    ) -> float:
        value = self.raw(key, default)
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.error(key, f"must be a number, got {quote(value)}")
        number = float(value)
        if not math.isfinite(number):
            raise self.error(key, f"must be finite, got {number}")
        if positive and number <= 0.0:
            raise self.error(key, f"must be > 0, got {number}")
        if minimum is not None and number < minimum:
            raise self.error(key, f"must be >= {minimum}, got {number}")
        if maximum is not None and number > maximum:
            raise self.error(key, f"must be <= {maximum}, got {number}")
        return number

    def integer(self, key: str, *, minimum: int = 0, default: Any = _MISSING) -> int:
        value = self.raw(key, default)
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.error(key, f"must be an integer, got {quote(value)}")
        if value < minimum:
            raise self.error(key, f"must be >= {minimum}, got {value}")
        return value

    def string(
        self, key: str, choices: tuple[str, ...] | None = None, default: Any = _MISSING
    ) -> str:
        if key not in self.data and default is not _MISSING:
            self.used.add(key)
            return str(default)
        value = self.raw(key)
        if not isinstance(value, str) or not value:
            raise self.error(key, f"must be a non-empty string, got {quote(value)}")
        if choices is not None and value not in choices:
            raise self.error(key, f"must be one of {', '.join(choices)}; got {quote(value)}")
        return value

    def boolean(self, key: str, default: Any = _MISSING) -> bool:
        value = self.raw(key, default)
        if not isinstance(value, bool):
            raise self.error(key, f"must be true or false, got {quote(value)}")
        return value

    def numbers(self, key: str, length: int | None = None) -> tuple[float, ...]:
        value = self.raw(key)
        if not isinstance(value, list) or not value:
            raise self.error(key, f"must be a non-empty list of numbers, got {quote(value)}")
        out: list[float] = []
        for item in value:
            if isinstance(item, bool) or not isinstance(item, int | float):
                raise self.error(key, f"must contain numbers only, got {quote(item)}")
            if not math.isfinite(float(item)):
                raise self.error(key, f"must contain finite numbers, got {quote(item)}")
            out.append(float(item))
        if length is not None and len(out) != length:
            raise self.error(key, f"must have {length} entries, got {len(out)}")
        return tuple(out)

    def matrix(self, key: str, shape: tuple[int, int] | None) -> FloatArray:
        value = self.raw(key)
        try:
            matrix = np.asarray(value, dtype=np.float64)
        except (TypeError, ValueError) as exc:
            raise self.error(key, f"must be a matrix (list of rows), got {quote(value)}") from exc
        if matrix.ndim != 2 or not np.all(np.isfinite(matrix)):
            raise self.error(key, f"must be a finite 2-D matrix (list of rows), got {quote(value)}")
        if shape is not None and matrix.shape != shape:
            raise self.error(key, f"must have shape {shape}, got {matrix.shape}")
        if spectral_norm(matrix) > 1.0 + 1e-12:
            raise self.error(key, f"must satisfy ||F||_2 <= 1, got {spectral_norm(matrix):.6g}")
        return matrix

    def section(self, key: str) -> _Section:
        return _Section(self.raw(key), self._key(key), self.file)

    def finish(self) -> None:
        unknown = sorted(str(k) for k in self.data if k not in self.used)
        if unknown:
            raise self.error(
                unknown[0], f"unknown key (allowed here: {', '.join(sorted(self.used))})"
            )


def _data_dir(kind: str) -> importlib.resources.abc.Traversable:
    return importlib.resources.files(PACKAGE) / "data" / kind


def list_scenarios() -> tuple[str, ...]:
    """Names of the scenarios shipped as package data."""
    return tuple(
        sorted(
            entry.name.removesuffix(".yaml")
            for entry in _data_dir("scenarios").iterdir()
            if entry.name.endswith(".yaml")
        )
    )


def read_data_file(spec: str, kind: str, referrer: str | None = None) -> tuple[Any, str]:
    """Read a packaged ``data/<kind>/<spec>.yaml`` or a path; return (data, file label).

    Args:
        spec: a packaged file's name (without ``.yaml``) or a file path.
        kind: the data folder (``scenarios``, ``actuators``, ``separation``).
        referrer: the file that names ``spec`` (a relative path is taken relative to it).

    Raises:
        ScenarioError: unknown name, unreadable or malformed file.
    """
    path = Path(spec)
    if spec.endswith((".yaml", ".yml")) or path.is_file():
        if not path.is_absolute() and referrer is not None and not path.is_file():
            path = Path(referrer).parent / path
        return read_yaml(path, ScenarioError, f"{kind.removesuffix('s')} file"), str(path)
    else:
        entry = _data_dir(kind) / f"{spec}.yaml"
        label = f"{PACKAGE}:data/{kind}/{spec}.yaml"
        if not entry.is_file():
            known = sorted(
                e.name.removesuffix(".yaml")
                for e in _data_dir(kind).iterdir()
                if e.name.endswith(".yaml")
            )
            where = f"{referrer}: " if referrer else ""
            raise ScenarioError(
                f"{where}unknown {kind} {spec!r}; known: {', '.join(known)} (or give a path)"
            )
        text = entry.read_text(encoding="utf-8")
    return parse_yaml(text, label, ScenarioError), label


def _degrees_or_radians(section: _Section, stem: str, unit_rad: str, unit_deg: str) -> float:
    """Read ``<stem>_<unit_rad>`` or ``<stem>_<unit_deg>`` (exactly one), return radians."""
    key_rad, key_deg = f"{stem}_{unit_rad}", f"{stem}_{unit_deg}"
    if section.has(key_rad) and section.has(key_deg):
        raise section.error(key_deg, f"give either {key_rad} or {key_deg}, not both")
    if section.has(key_deg):
        return math.radians(section.number(key_deg))
    if section.has(key_rad):
        return section.number(key_rad)
    raise section.error(key_rad, f"missing (or give {key_deg})")


def _load_actuator(spec: Any, referrer: str) -> ElevatorActuator:
    if isinstance(spec, str):
        data, label = read_data_file(spec, "actuators", referrer)
        section = _Section(data, "", label)
    else:
        section = _Section(spec, "actuator", referrer)
    section.string("description", default="")
    time_constant = section.number("time_constant_s", positive=True, maximum=1.0)
    position = _degrees_or_radians(section, "position_limit", "rad", "deg")
    rate = _degrees_or_radians(section, "rate_limit", "rad_s", "deg_s")
    if not 0.0 < position <= math.pi / 2:
        raise section.error("position_limit_deg", "must be in (0, 90] deg")
    if rate <= 0.0:
        raise section.error("rate_limit_deg_s", "must be > 0")
    section.finish()
    return ElevatorActuator(
        time_constant_s=time_constant, position_limit_rad=position, rate_limit_rad_s=rate
    )


def _load_history(section: _Section, key: str, knots: tuple[float, ...]) -> IncrementHistory:
    history = section.section(key)
    shape = history.numbers("shape", length=len(knots))
    peak = history.number("peak")
    largest = max(abs(s) for s in shape)
    if not math.isclose(largest, 1.0, rel_tol=0.0, abs_tol=1e-9):
        raise history.error("shape", f"must be normalised to max |value| = 1, got {largest}")
    history.finish()
    return IncrementHistory(knot_offsets_s=knots, shape=shape, peak=peak)


def _load_separation(
    spec: Any, referrer: str
) -> tuple[SeparationTimeline, DisturbanceProfile, str]:
    if isinstance(spec, str):
        data, label = read_data_file(spec, "separation", referrer)
        top = _Section(data, "", label)
    else:
        top = _Section(spec, "separation.sequence", referrer)
        label = referrer
    top.string("description", default="")
    timeline_section = top.section("timeline")
    offsets = [
        timeline_section.number(key, positive=True, maximum=10.0)
        for key in ("forward_push_s", "clear_of_body_s", "safe_distance_s", "lateral_push_done_s")
    ]
    for (earlier, later), key in zip(
        itertools.pairwise(offsets),
        ("clear_of_body_s", "safe_distance_s", "lateral_push_done_s"),
        strict=True,
    ):
        if later <= earlier:
            raise timeline_section.error(key, f"must be later than the previous phase ({earlier})")
    timeline = SeparationTimeline(
        forward_push_s=offsets[0],
        clear_of_body_s=offsets[1],
        safe_distance_s=offsets[2],
        lateral_push_done_s=offsets[3],
        forward_acceleration_m_s2=timeline_section.number(
            "forward_acceleration_m_s2", positive=True
        ),
        lateral_acceleration_m_s2=timeline_section.number(
            "lateral_acceleration_m_s2", positive=True
        ),
    )
    timeline_section.finish()
    disturbance_section = top.section("disturbance")
    knots = disturbance_section.numbers("knot_offsets_s")
    if len(knots) < 2 or knots[0] < 0.0 or any(b <= a for a, b in itertools.pairwise(knots)):
        raise disturbance_section.error(
            "knot_offsets_s", "must be >= 0 and strictly increasing, at least 2 entries"
        )
    bolt = disturbance_section.section("bolt_torque")
    disturbance = DisturbanceProfile(
        c_l=_load_history(disturbance_section, "delta_c_l", knots),
        c_d=_load_history(disturbance_section, "delta_c_d", knots),
        c_y=_load_history(disturbance_section, "delta_c_y", knots),
        c_mz=_load_history(disturbance_section, "delta_c_mz", knots),
        bolt_torque_peak_nm=bolt.number("peak_nm"),
        bolt_pulse_duration_s=bolt.number("pulse_duration_s", positive=True, maximum=1.0),
    )
    bolt.finish()
    disturbance_section.finish()
    top.finish()
    return timeline, disturbance, label


def _load_uncertainty(section: _Section | None, plant: SwitchedPlant | None) -> UncertaintySpec:
    if section is None:
        return UncertaintySpec(profile="none")
    profile = section.string("profile", UNCERTAINTY_PROFILES)
    shape = plant.uncertainty_shape if plant is not None else (0, 0)
    if profile != "none" and shape == (0, 0):
        raise section.error(
            "profile",
            f"{profile!r} needs a linear plant with D and E (uncertainty); "
            f"{'plant ' + plant.name if plant else 'the nonlinear model'} has none",
        )
    spec = UncertaintySpec(profile=profile)
    if profile == "constant":
        spec = UncertaintySpec(profile=profile, value=section.matrix("value", shape))
    elif profile == "vertex":
        sign = section.number("sign")
        if sign not in (-1.0, 1.0):
            raise section.error("sign", f"must be +1 or -1, got {sign}")
        spec = UncertaintySpec(profile=profile, sign=sign)
    elif profile == "random":
        spec = UncertaintySpec(
            profile=profile,
            seed=section.integer("seed"),
            hold_time_s=section.number("hold_time_s", positive=True),
        )
    elif profile == "scripted":
        raw_segments = section.raw("segments")
        if not isinstance(raw_segments, list) or not raw_segments:
            raise section.error("segments", "must be a non-empty list of {from_phase, value}")
        segments: list[tuple[SeparationPhase, FloatArray]] = []
        for index, raw in enumerate(raw_segments):
            segment = _Section(raw, f"{section.path}.segments[{index}]", section.file)
            phase = PHASE_NAMES[segment.string("from_phase", tuple(PHASE_NAMES))]
            if segments and phase <= segments[-1][0]:
                raise segment.error("from_phase", "phases must be strictly increasing")
            segments.append((phase, segment.matrix("value", shape)))
            segment.finish()
        spec = UncertaintySpec(profile=profile, segments=tuple(segments))
    section.finish()
    return spec


def _load_simulator_plant(top: _Section) -> SwitchedPlant:
    """The scenario's ``plant`` (fairsep_common.plant rules) plus what the simulator needs.

    The simulator flies x = [omega_z, alpha], u = delta_e, two modes (with/without fairing) and
    one F(t) for both modes, so it also requires that state order, those sizes and one F shape.
    """
    plant_spec = top.string("plant")
    try:
        plant = load_plant(plant_spec)
        _ = plant.uncertainty_shape  # one F(t) drives every mode: PlantError if shapes differ
    except PlantError as exc:
        raise top.error("plant", str(exc)) from exc
    if plant.state_order != SIMULATOR_STATE_ORDER:
        raise top.error(
            "plant",
            f"plant {plant.name!r}: state_order must be {list(SIMULATOR_STATE_ORDER)},"
            f" got {list(plant.state_order)}",
        )
    if len(plant.modes) != 2 or plant.n_inputs != 1:
        raise top.error("plant", "must have two modes (with/without fairing) and one input")
    return plant


def load_scenario(spec: str = DEFAULT_SCENARIO) -> Scenario:
    """Load and validate a scenario by name (see :data:`SCENARIO_NAMES`) or YAML path.

    Raises:
        ScenarioError: naming the file and the key for any invalid, unknown or missing entry.
    """
    data, label = read_data_file(spec, "scenarios")
    top = _Section(data, "", label)
    name = top.string("name")
    description = top.string("description", default="")
    model = top.string("model", ("linear", "nonlinear"))
    plant: SwitchedPlant | None = None
    if model == "linear":
        plant = _load_simulator_plant(top)
    vehicle = top.string("vehicle")

    condition_section = top.section("flight_condition")
    condition = FlightCondition(
        mach=condition_section.number("mach", minimum=0.1, maximum=30.0),
        altitude_m=condition_section.number("altitude_m", minimum=0.0, maximum=80_000.0),
    )
    condition_section.finish()

    initial = top.section("initial_perturbation")
    omega_z0 = _degrees_or_radians(initial, "omega_z", "rad_s", "deg_s")
    alpha0 = _degrees_or_radians(initial, "alpha", "rad", "deg")
    if abs(alpha0) > math.radians(30.0):
        raise initial.error("alpha_deg", "must be within +-30 deg")
    initial.finish()

    timing = top.section("timing")
    duration = timing.number("duration_s", positive=True, maximum=MAX_DURATION_S)
    separation_time = timing.number("separation_time_s", minimum=0.0, maximum=duration)
    timing.finish()

    separation = top.section("separation")
    timeline, profile, _ = _load_separation(separation.raw("sequence"), label)
    with_disturbance = separation.boolean("disturbance")
    switch_phase = PHASE_NAMES[separation.string("switch_phase", tuple(PHASE_NAMES)[1:])]
    separation.finish()

    uncertainty = _load_uncertainty(
        top.section("uncertainty") if top.has("uncertainty") else None, plant
    )
    actuator = _load_actuator(top.raw("actuator"), label)
    trim_schedule = top.string("trim_schedule") if top.has("trim_schedule") else None
    if trim_schedule is not None and model == "linear":
        raise top.error("trim_schedule", "a trim schedule needs the nonlinear model")
    design = top.string("design") if top.has("design") else None
    top.finish()
    return Scenario(
        name=name,
        description=description,
        source=label,
        model="linear" if model == "linear" else "nonlinear",
        plant=plant,
        vehicle=vehicle,
        flight_condition=condition,
        initial_omega_z_rad_s=omega_z0,
        initial_alpha_rad=alpha0,
        separation_time_s=separation_time,
        duration_s=duration,
        timeline=timeline,
        disturbance=profile if with_disturbance else None,
        switch_phase=switch_phase,
        uncertainty=uncertainty,
        actuator=actuator,
        trim_schedule=trim_schedule,
        design=design,
    )
