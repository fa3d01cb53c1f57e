"""The airframe envelope of a campaign: linearisations at the corners of its dispersion box.

A campaign disperses, among others, the parameters that change the airframe: mass, inertia, CG
and aerodynamic factors of each configuration, and the flight condition (Mach, altitude). Their
ranges span a box; :func:`build_envelope` trims the nonlinear model of the dispersed vehicle at
every corner of that box (each at its own trim, fairsep_sim.core.trim) and linearises it there
(fairsep_sim.core.linearize, state [omega_z, alpha], input delta_e), per configuration and over
the parameters that configuration depends on (its own vehicle parameters and the flight
condition). It also linearises ``interior_samples`` seeded points drawn uniformly inside the box,
so that the certificate can re-check the interior with numpy alone (the linearisation is not
affine in the parameters: a box corner is not necessarily a corner of the set of (A, B)).

The result is one plain YAML document (``format: fairsep-envelope/1``), read by
fairsep_control.core.envelope and kept with the design as package data
(``fairsep_control/data/envelopes/<name>.yaml``). It also records the actuator time-constant
range and the control period, which the loop margins use.

Run::

    python -m fairsep_montecarlo.envelope --campaign envelope-3000 \\
        --out ros2_ws/src/fairsep_control/fairsep_control/data/envelopes/envelope-3000.yaml

A box may also be given directly (``--box NAME LOW HIGH``, repeatable; with ``--scenario``),
for a design request that has no campaign.

Range of a dispersion: ``uniform`` and ``truncated_normal`` give their [low, high]; ``normal``
gives mean +- :data:`NORMAL_SIGMAS` std (recorded in the file).
"""

from __future__ import annotations

import argparse
import itertools
import math
import sys
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, Final

import numpy as np
import yaml

from fairsep_common.errors import FairsepError
from fairsep_common.exit_codes import EXIT_INVALID_INPUT, EXIT_OK
from fairsep_montecarlo.campaign import Campaign, load_campaign
from fairsep_montecarlo.dispersions import dispersed_vehicle
from fairsep_sim.core.linearize import INPUT_ORDER, SHORT_PERIOD_STATE, linearize
from fairsep_sim.core.longitudinal import LongitudinalModel
from fairsep_sim.core.scenario import load_scenario
from fairsep_sim.core.vehicle import VehicleData, load_vehicle

__all__ = [
    "ENVELOPE_FORMAT",
    "FLIGHT_PARAMETERS",
    "NORMAL_SIGMAS",
    "EnvelopeBuildError",
    "airframe_box",
    "build_envelope",
    "linearise_dispersed",
    "main",
]

ENVELOPE_FORMAT: Final = "fairsep-envelope/1"
#: Flight-condition parameters (every configuration depends on them).
FLIGHT_PARAMETERS: Final = ("flight.mach", "flight.altitude_m")
#: Vehicle-parameter prefixes; ``<prefix>.<configuration>.*`` belongs to that configuration.
VEHICLE_PREFIXES: Final = ("mass", "inertia", "cg", "aero")
#: Half-width of a ``normal`` dispersion's range, in standard deviations.
NORMAL_SIGMAS: Final = 3.0
#: Interior linearisations per configuration (the certificate needs at least 1,000).
DEFAULT_INTERIOR_SAMPLES: Final = 1000
DEFAULT_SEED: Final = 20261223
#: Significant digits of the written matrices (the certificate's margins are far larger).
DIGITS: Final = 12


class EnvelopeBuildError(FairsepError):
    """The envelope cannot be built (bad box, a corner without trim); the message names it."""


def _is_airframe(name: str) -> bool:
    return name in FLIGHT_PARAMETERS or name.split(".", 1)[0] in VEHICLE_PREFIXES


def airframe_box(campaign: Campaign) -> dict[str, tuple[float, float]]:
    """The [low, high] range of every dispersed parameter that changes the airframe [SI]."""
    box: dict[str, tuple[float, float]] = {}
    for dispersion in campaign.dispersions:
        if not _is_airframe(dispersion.parameter):
            continue
        if dispersion.distribution == "normal":
            half = NORMAL_SIGMAS * dispersion.std
            box[dispersion.parameter] = (dispersion.mean - half, dispersion.mean + half)
        else:
            box[dispersion.parameter] = (dispersion.low, dispersion.high)
    return box


def _configuration_parameters(box: Mapping[str, Any], configuration: str) -> list[str]:
    """The box parameters that change one configuration, in a fixed order."""
    own = [
        name
        for name in sorted(box)
        if name.split(".", 1)[0] in VEHICLE_PREFIXES and name.split(".")[1] == configuration
    ]
    return own + [name for name in FLIGHT_PARAMETERS if name in box]


def _round(value: float) -> float:
    return float(f"{value:.{DIGITS}g}")


def _matrix(array: np.ndarray[Any, Any]) -> list[list[float]]:
    return [[_round(float(v)) for v in row] for row in np.atleast_2d(array)]


def linearise_dispersed(
    vehicle: VehicleData,
    configuration: str,
    values: Mapping[str, float],
    nominal_flight: tuple[float, float],
) -> dict[str, Any]:
    """A, B and trim of the dispersed vehicle at its own trim for the given parameter values.

    Args:
        vehicle: the undispersed vehicle.
        configuration: configuration name.
        values: airframe parameter -> value (SI; absent = nominal).
        nominal_flight: (Mach, altitude [m]) used when ``values`` has no flight condition.

    Returns:
        ``{values, trim, A, B}`` as written to the envelope file (A, B as nested lists).

    Raises:
        EnvelopeBuildError: no trim at this point.
    """
    mach = float(values.get("flight.mach", nominal_flight[0]))
    altitude = float(values.get("flight.altitude_m", nominal_flight[1]))
    dispersed = dispersed_vehicle(vehicle, dict(values))
    model = LongitudinalModel(dispersed, dispersed.atmosphere())
    try:
        result = linearize(model, configuration, mach, altitude)
    except FairsepError as error:
        where = ", ".join(f"{name}={value:g}" for name, value in values.items())
        raise EnvelopeBuildError(f"{configuration} at {where}: {error}") from None
    point = result.trim
    return {
        "values": {name: _round(float(value)) for name, value in values.items()},
        "trim": {
            "alpha_rad": _round(point.alpha_rad),
            "delta_e_rad": _round(point.delta_e_rad),
            "mach": _round(point.mach),
            "altitude_m": _round(point.altitude_m),
            "dynamic_pressure_pa": _round(point.dynamic_pressure_pa),
        },
        "A": _matrix(result.A),
        "B": _matrix(result.B),
    }


def build_envelope(  # noqa: PLR0917 - the envelope's inputs, as the CLI gives them
    name: str,
    scenario_spec: str,
    box: Mapping[str, tuple[float, float]],
    actuator_time_constant_s: tuple[float, float] | None = None,
    control_period_s: float = 1e-3,
    interior_samples: int = DEFAULT_INTERIOR_SAMPLES,
    seed: int = DEFAULT_SEED,
    source: str = "",
) -> dict[str, Any]:
    """The envelope document (module docstring): vertices and interior points per configuration.

    Args:
        name: envelope name (the file's ``name``).
        scenario_spec: scenario name or YAML (vehicle, flight condition, actuator).
        box: parameter -> (low, high), SI (only airframe parameters are used).
        actuator_time_constant_s: (min, max) elevator lag [s]; None: the scenario's, both ends.
        control_period_s: sample-and-hold period of the law [s].
        interior_samples: seeded uniform interior points per configuration.
        seed: seed of the interior points.
        source: where the box came from (recorded).

    Raises:
        EnvelopeBuildError: an empty or inverted range, or a point without trim.
    """
    scenario = load_scenario(scenario_spec)
    vehicle = load_vehicle(scenario.vehicle)
    nominal_flight = (scenario.flight_condition.mach, scenario.flight_condition.altitude_m)
    airframe = {key: value for key, value in box.items() if _is_airframe(key)}
    for key, (low, high) in airframe.items():
        if not (math.isfinite(low) and math.isfinite(high) and low <= high):
            raise EnvelopeBuildError(
                f"box {key}: range [{low}, {high}] must be finite, low <= high"
            )
    if actuator_time_constant_s is None:
        lag = scenario.actuator.time_constant_s
        actuator_time_constant_s = (lag, lag)
    rng = np.random.default_rng(seed)
    configurations: dict[str, Any] = {}
    for configuration in vehicle.configuration_names:
        names = _configuration_parameters(airframe, configuration)
        ranges = [airframe[key] for key in names]
        corners = list(itertools.product(*ranges)) if names else [()]
        vertices = [
            linearise_dispersed(
                vehicle, configuration, dict(zip(names, corner, strict=True)), nominal_flight
            )
            for corner in corners
        ]
        nominal = linearise_dispersed(vehicle, configuration, {}, nominal_flight)
        lows = np.array([r[0] for r in ranges])
        highs = np.array([r[1] for r in ranges])
        samples = [
            linearise_dispersed(
                vehicle,
                configuration,
                dict(
                    zip(
                        names,
                        (lows + (highs - lows) * rng.random(len(names))).tolist(),
                        strict=True,
                    )
                ),
                nominal_flight,
            )
            for _ in range(interior_samples)
        ]
        configurations[configuration] = {
            "parameters": names,
            "nominal": {key: nominal[key] for key in ("trim", "A", "B")},
            "vertices": vertices,
            "interior": {
                "seed": int(seed),
                "values": [[sample["values"][key] for key in names] for sample in samples],
                "A": [[v for row in sample["A"] for v in row] for sample in samples],
                "B": [[v for row in sample["B"] for v in row] for sample in samples],
            },
        }
    return {
        "format": ENVELOPE_FORMAT,
        "name": name,
        "description": (
            f"short-period linearisations of {scenario.name} (vehicle {scenario.vehicle}) at the"
            f" corners of the airframe dispersion box of {source or 'a design request'}, each at"
            f" its own trim, and {interior_samples} seeded interior points per configuration"
        ),
        "source": source,
        "scenario": scenario.name,
        "vehicle": scenario.vehicle,
        "state_order": list(SHORT_PERIOD_STATE),
        "input_order": list(INPUT_ORDER),
        "mode_names": list(vehicle.configuration_names),
        "box": {key: [float(low), float(high)] for key, (low, high) in sorted(airframe.items())},
        "normal_range_sigmas": NORMAL_SIGMAS,
        "actuator_time_constant_s": [float(v) for v in actuator_time_constant_s],
        "control_period_s": float(control_period_s),
        "configurations": configurations,
    }


def _campaign_inputs(campaign: Campaign) -> tuple[tuple[float, float] | None, float]:
    lag: tuple[float, float] | None = None
    for dispersion in campaign.dispersions:
        if dispersion.parameter == "actuator.time_constant_s":
            if dispersion.distribution == "normal":
                half = NORMAL_SIGMAS * dispersion.std
                lag = (dispersion.mean - half, dispersion.mean + half)
            else:
                lag = (dispersion.low, dispersion.high)
    return lag, 1.0 / campaign.case.control_rate_hz


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m fairsep_montecarlo.envelope",
        description="Linearise the nonlinear model at the corners (and seeded interior points)"
        " of a campaign's airframe dispersion box; write the envelope YAML.",
    )
    parser.add_argument("--campaign", help="campaign name or YAML (its airframe dispersions)")
    parser.add_argument("--scenario", help="scenario (default: the campaign's)")
    parser.add_argument(
        "--box",
        nargs=3,
        action="append",
        metavar=("NAME", "LOW", "HIGH"),
        help="a parameter range (SI); overrides or adds to the campaign's",
    )
    parser.add_argument("--name", help="envelope name (default: the campaign's)")
    parser.add_argument("--interior-samples", type=int, default=DEFAULT_INTERIOR_SAMPLES)
    parser.add_argument("--seed", type=int, default=DEFAULT_SEED)
    parser.add_argument("--out", required=True, help="envelope YAML to write")
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point: build and write an envelope file; exit 2 with one line on bad input."""
    args = _parser().parse_args(argv)
    try:
        box: dict[str, tuple[float, float]] = {}
        lag: tuple[float, float] | None = None
        period = 1e-3
        scenario = args.scenario
        name = args.name
        source = "design request"
        if args.campaign:
            campaign = load_campaign(args.campaign)
            box = airframe_box(campaign)
            lag, period = _campaign_inputs(campaign)
            scenario = scenario or campaign.case.scenario
            name = name or campaign.name
            source = f"campaign {campaign.name}"
        for key, low, high in args.box or []:
            if not _is_airframe(key):
                raise EnvelopeBuildError(f"--box {key}: not an airframe parameter")
            box[key] = (float(low), float(high))
        if not scenario or not name:
            raise EnvelopeBuildError("give --campaign, or --scenario and --name")
        if args.interior_samples < 0:
            raise EnvelopeBuildError("--interior-samples must be >= 0")
        document = build_envelope(
            name, scenario, box, lag, period, args.interior_samples, args.seed, source
        )
    except (FairsepError, ValueError) as error:
        print(f"envelope: error: {error}", file=sys.stderr)
        return EXIT_INVALID_INPUT
    header = (
        "# Airframe envelope (docs/synthesis.md, 'Envelope-robust design'), written by\n"
        f"# python -m fairsep_montecarlo.envelope {' '.join(argv or sys.argv[1:])}\n"
        "# State [omega_z, alpha] (rad/s, rad), input delta_e (rad); interior A, B row-major.\n"
    )
    out = Path(args.out)
    out.write_text(
        header + yaml.safe_dump(document, sort_keys=False, default_flow_style=None, width=100),
        encoding="utf-8",
    )
    counts = ", ".join(
        f"{key}: {len(value['vertices'])} vertices, {len(value['interior']['A'])} interior"
        for key, value in document["configurations"].items()
    )
    print(f"envelope: wrote {out} ({counts})")
    return EXIT_OK


if __name__ == "__main__":
    sys.exit(main())
