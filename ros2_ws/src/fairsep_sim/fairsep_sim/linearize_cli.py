"""``linearize``: trim the nonlinear model and print its short-period A, B (eq. 10-11).

Usage::

    ros2 run fairsep_sim linearize --config with_fairing [--mach 5.6] [--altitude-m 21000]
        [--atmosphere {exponential,us76}] [--json]

The matrices come from central differences of the nonlinear right-hand side at the trim point
(fairsep_sim.core.linearize); nothing is read from the paper's plant presets. State order
[omega_z, alpha], input delta_e, SI units and radians. Bad input prints one line on stderr and
exits with status 2.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from typing import Any, NoReturn

from fairsep_common.errors import FairsepError
from fairsep_sim.core.linearize import FROZEN_STATES, INPUT_ORDER, Linearization, linearize
from fairsep_sim.core.longitudinal import LongitudinalModel
from fairsep_sim.core.vehicle import ATMOSPHERE_MODELS, load_vehicle

__all__ = ["main"]

_PROG = "linearize"
EXIT_BAD_INPUT = 2


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line on stderr and exit status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: error: {message}\n")


def _parser(configurations: tuple[str, ...], mach: float, altitude_m: float) -> _Parser:
    parser = _Parser(prog=_PROG, description=__doc__.splitlines()[0] if __doc__ else None)
    parser.add_argument("--config", required=True, choices=configurations, help="configuration")
    parser.add_argument(
        "--mach", type=float, default=mach, help="trim Mach number (default: %(default)s)"
    )
    parser.add_argument(
        "--altitude-m",
        type=float,
        default=altitude_m,
        help="trim altitude in metres (default: %(default)s)",
    )
    parser.add_argument(
        "--atmosphere",
        choices=ATMOSPHERE_MODELS,
        default=None,
        help="atmosphere model (default: the vehicle file's, exponential)",
    )
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    return parser


def _report(result: Linearization, atmosphere: str) -> dict[str, Any]:
    point = result.trim
    return {
        "configuration": point.configuration,
        "mach": point.mach,
        "altitude_m": point.altitude_m,
        "atmosphere": atmosphere,
        "state_order": list(result.state_order),
        "input_order": list(INPUT_ORDER),
        "A": result.A.tolist(),
        "B": result.B.tolist(),
        "trim": {
            "alpha_rad": point.alpha_rad,
            "alpha_deg": math.degrees(point.alpha_rad),
            "delta_e_rad": point.delta_e_rad,
            "delta_e_deg": math.degrees(point.delta_e_rad),
            "speed_m_s": point.speed_m_s,
            "dynamic_pressure_pa": point.dynamic_pressure_pa,
            "speed_rate_m_s2": point.speed_rate_m_s2,
        },
        "method": "central differences of the nonlinear model at trim; frozen: "
        + ", ".join(FROZEN_STATES),
    }


def _text(report: dict[str, Any]) -> str:
    trim = report["trim"]
    lines = [
        f"configuration: {report['configuration']}",
        f"trim: Mach {report['mach']:g}, altitude {report['altitude_m']:g} m "
        f"({report['atmosphere']} atmosphere), V = {trim['speed_m_s']:.6g} m/s, "
        f"q = {trim['dynamic_pressure_pa']:.6g} Pa",
        f"      alpha = {trim['alpha_deg']:.6f} deg, delta_e = {trim['delta_e_deg']:.6f} deg, "
        f"dV/dt = {trim['speed_rate_m_s2']:.6g} m/s^2 (unpowered)",
        f"state_order: {json.dumps(report['state_order'])}",
        f"input_order: {json.dumps(report['input_order'])}",
        "A =",
        *(f"  [{', '.join(f'{value: .6f}' for value in row)}]" for row in report["A"]),
        "B =",
        *(f"  [{', '.join(f'{value: .6f}' for value in row)}]" for row in report["B"]),
        f"method: {report['method']}",
    ]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``ros2 run fairsep_sim linearize``; returns the exit status."""
    try:
        vehicle = load_vehicle()
    except FairsepError as error:
        print(f"{_PROG}: error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    args = _parser(
        vehicle.configuration_names, vehicle.trim_mach, vehicle.trim_altitude_m
    ).parse_args(argv)
    envelope = vehicle.envelope
    for name, value, (low, high) in (
        ("--mach", args.mach, envelope.mach_range),
        ("--altitude-m", args.altitude_m, envelope.altitude_range_m),
    ):
        if not math.isfinite(value):
            print(f"{_PROG}: error: {name} = {value!r} must be finite", file=sys.stderr)
            return EXIT_BAD_INPUT
        if not low <= value <= high:
            print(
                f"{_PROG}: error: {name} = {value:g} is outside the model's validity range "
                f"[{low:g}, {high:g}]",
                file=sys.stderr,
            )
            return EXIT_BAD_INPUT
    try:
        atmosphere_name = args.atmosphere or vehicle.atmosphere_model
        model = LongitudinalModel(vehicle, vehicle.atmosphere(atmosphere_name))
        result = linearize(model, args.config, args.mach, args.altitude_m)
    except FairsepError as error:
        print(f"{_PROG}: error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    report = _report(result, atmosphere_name)
    if args.json:
        sys.stdout.write(json.dumps(report, indent=2) + "\n")
    else:
        sys.stdout.write(_text(report))
    return 0


if __name__ == "__main__":
    sys.exit(main())
