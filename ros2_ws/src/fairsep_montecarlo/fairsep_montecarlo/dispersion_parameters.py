"""What a Monte Carlo campaign can disperse: the parameter catalogue, by stable dotted names.

Each :class:`ParameterSpec` says, in SI units, what the parameter is, how it enters the run
(fairsep_montecarlo.dispersions applies them), where its nominal value comes from, which model
it applies to, whether the ROS nodes can refly it and its allowed range. docs/montecarlo-physics.md
holds :func:`parameters_markdown`'s table (tested).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Final, Literal

from fairsep_montecarlo.dispersion_errors import RunError

__all__ = [
    "BOTH",
    "CONFIGURATIONS",
    "LINEAR",
    "MODELS",
    "NONLINEAR",
    "PARAMETERS",
    "PHASE_DELAYS",
    "Model",
    "ParameterSpec",
    "checked_values",
    "parameters_markdown",
]

Model = Literal["nonlinear", "linear"]
MODELS: Final = ("nonlinear", "linear")
BOTH: Final = MODELS
NONLINEAR: Final = ("nonlinear",)
LINEAR: Final = ("linear",)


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


def checked_values(values: Mapping[str, float]) -> dict[str, float]:
    """``values`` as floats, each checked against its parameter's range and integrality.

    Raises:
        RunError: naming the first value that is non-finite, out of range or not an integer.
    """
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
