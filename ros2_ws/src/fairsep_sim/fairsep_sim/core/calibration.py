"""Calibration: solve the coefficient derivatives so the model reproduces the paper's A_j, B_j.

For each configuration j, with the trim point's dynamic pressure q, speed V, Mach M and the
configuration's m, J_z, S, L, the short-period linearisation (:mod:`fairsep_sim.core.linearize`)
of the model has (PAPER_NOTES, "Nonlinear longitudinal model")::

    a1 = -q S L^2 dC_mz/d(omega_bar) / (J_z V)     a2 = -q S L dC_mz/dalpha / J_z
    a3 = -q S L dC_mz/ddelta_e / J_z               a4 =  q S dC_L/dalpha / (m V)
    a5 =  q S dC_L/ddelta_e / (m V)

where the partial derivatives are those of the full eq. 9 polynomials at the trim (alpha*,
delta_e*, M): the solved base term plus the assumed higher-order terms' contribution
(e.g. dC_L/dalpha = C_L^alpha + 2 C_L^alpha2 alpha* + C_L^{alpha delta} delta_e* +
C_L^{Ma alpha} M). The trim itself depends on the solved terms, so the solve is a fixed-point
iteration: trim, back out the five base terms from the five target derivatives, repeat until the
terms stop changing (a few iterations; the higher-order terms are small). The targets are read
from the plant preset named in the vehicle file (``paper-3.2``, loaded with
:func:`fairsep_common.plant.load_plant`), never typed here.

The development tool ``tools/calibrate_vehicle.py --write`` (repository root) regenerates the
``calibrated:`` block of ``data/vehicle/default.yaml`` with :func:`calibrate` and
:func:`render_calibrated_block`; ``--check`` exits 1 if the stored block is stale.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from fairsep_common.errors import PlantError
from fairsep_common.plant import load_plant
from fairsep_sim.core.errors import FairsepSimError
from fairsep_sim.core.longitudinal import LongitudinalModel
from fairsep_sim.core.trim import trim
from fairsep_sim.core.vehicle import VehicleData

__all__ = [
    "CalibrationError",
    "PlantTarget",
    "calibrate",
    "load_targets",
    "render_calibrated_block",
    "replace_calibrated_block",
    "stale_terms",
]

_BEGIN = "# BEGIN calibrated"
_END = "# END calibrated"
_MAX_ITERATIONS = 100
_RELATIVE_TOLERANCE = 1.0e-14

Calibrated = dict[str, dict[str, dict[str, float]]]


class CalibrationError(FairsepSimError):
    """Targets that the model structure cannot reproduce, or a calibration that does not settle."""


@dataclass(frozen=True)
class PlantTarget:
    """One mode of a target linear plant: A (2 x 2), B (2 x 1), state [omega_z, alpha]."""

    name: str
    A: NDArray[np.float64]
    B: NDArray[np.float64]

    @property
    def a(self) -> tuple[float, float, float, float, float]:
        """(a1, a2, a3, a4, a5) of A = [[-a1, -a2], [1, -a4]], B = [[-a3], [-a5]]."""
        return (
            -float(self.A[0, 0]),
            -float(self.A[0, 1]),
            -float(self.B[0, 0]),
            -float(self.A[1, 1]),
            -float(self.B[1, 0]),
        )


def load_targets(preset: str) -> dict[str, PlantTarget]:
    """Target A_j, B_j per mode name from a plant preset (e.g. ``paper-3.2``).

    Raises:
        CalibrationError: if the plant cannot be loaded, is not [omega_z, alpha], or not of the
            short-period shape (A(2,1) = 1, one input).
    """
    try:
        plant = load_plant(preset)
    except PlantError as error:
        raise CalibrationError(f"calibration targets: {error}") from None
    if list(plant.state_order) != ["omega_z", "alpha"]:
        raise CalibrationError(f"{preset}: state_order must be [omega_z, alpha]")
    targets: dict[str, PlantTarget] = {}
    for mode in plant.modes:
        A, B = mode.A, mode.B
        if A.shape != (2, 2) or B.shape != (2, 1):
            raise CalibrationError(f"{preset}.{mode.name}: A must be 2 x 2 and B 2 x 1")
        if A[1, 0] != 1.0:
            raise CalibrationError(
                f"{preset}.{mode.name}: A(2,1) = {A[1, 0]} but the model gives "
                "dalpha/dt = omega_z - theta_dot, i.e. A(2,1) = 1"
            )
        targets[mode.name] = PlantTarget(name=mode.name, A=A, B=B)
    return targets


def _solve_step(
    vehicle: VehicleData, configuration: str, target: PlantTarget, model: LongitudinalModel
) -> dict[str, dict[str, float]]:
    """New base terms from one trim of the current vehicle (see the module docstring)."""
    point = trim(model, configuration, vehicle.trim_mach, vehicle.trim_altitude_m)
    config = vehicle.configuration(configuration)
    a1, a2, a3, a4, a5 = target.a
    q_s = point.dynamic_pressure_pa * config.reference_area_m2
    length_m = config.reference_length_m
    speed_m_s = point.speed_m_s
    mass_kg = config.mass_kg
    inertia_kg_m2 = config.inertia_zz_kg_m2
    # Required local derivatives at trim.
    c_l_alpha = a4 * mass_kg * speed_m_s / q_s
    c_l_delta = a5 * mass_kg * speed_m_s / q_s
    c_m_alpha = -a2 * inertia_kg_m2 / (q_s * length_m)
    c_m_delta = -a3 * inertia_kg_m2 / (q_s * length_m)
    c_m_omega_bar = -a1 * inertia_kg_m2 * speed_m_s / (q_s * length_m * length_m)
    alpha, delta, mach = point.alpha_rad, point.delta_e_rad, point.mach
    c_l, c_mz = config.aero.c_l, config.aero.c_mz
    return {
        "c_l": {
            "alpha": c_l_alpha - (c_l.d_alpha(alpha, delta, mach) - c_l.alpha),
            "delta": c_l_delta - (c_l.d_delta(alpha, delta, mach) - c_l.delta),
        },
        "c_mz": {
            "alpha": c_m_alpha - (c_mz.d_alpha(alpha, delta, mach) - c_mz.alpha),
            "delta": c_m_delta - (c_mz.d_delta(alpha, delta, mach) - c_mz.delta),
            "omega_bar": c_m_omega_bar,
        },
    }


def _expected_terms(vehicle: VehicleData) -> None:
    expected = {"c_l": ("alpha", "delta"), "c_mz": ("alpha", "delta", "omega_bar")}
    if dict(vehicle.calibrated_terms) != expected:
        raise CalibrationError(
            f"calibration.terms must be {expected} (the five derivatives a1..a5 determine)"
        )


def calibrate(
    vehicle: VehicleData, targets: Mapping[str, PlantTarget] | None = None
) -> tuple[VehicleData, Calibrated, int]:
    """Solve the calibrated terms of every configuration.

    Args:
        vehicle: vehicle with its assumed terms (its current calibrated terms are the start).
        targets: per configuration; default: the preset named by ``vehicle.calibration_targets``.

    Returns:
        (calibrated vehicle, ``{config: {coefficient: {term: value}}}``, iterations used).

    Raises:
        CalibrationError: missing targets, wrong calibration terms, or no convergence.
    """
    _expected_terms(vehicle)
    if targets is None:
        targets = load_targets(vehicle.calibration_targets)
    missing = [name for name in vehicle.configuration_names if name not in targets]
    if missing:
        raise CalibrationError(f"no target plant mode for configuration(s) {missing}")
    atmosphere = vehicle.atmosphere()
    # Seed with the required derivatives alone (higher-order terms ignored), so the first trim
    # is already near the answer whatever the stored block holds.
    current: Calibrated = {
        name: _seed(vehicle, name, targets[name]) for name in vehicle.configuration_names
    }
    for iteration in range(1, _MAX_ITERATIONS + 1):
        trial = vehicle.with_calibrated(current)
        model = LongitudinalModel(trial, atmosphere)
        updated: Calibrated = {
            name: _solve_step(trial, name, targets[name], model)
            for name in vehicle.configuration_names
        }
        change = max(
            abs(updated[name][coefficient][term] - current[name][coefficient][term])
            / max(abs(updated[name][coefficient][term]), 1.0e-300)
            for name in updated
            for coefficient in updated[name]
            for term in updated[name][coefficient]
            if updated[name][coefficient][term] != 0.0 or current[name][coefficient][term] != 0.0
        )
        current = updated
        if change <= _RELATIVE_TOLERANCE:
            return vehicle.with_calibrated(current), current, iteration
    raise CalibrationError(f"calibration did not settle in {_MAX_ITERATIONS} iterations")


def _seed(
    vehicle: VehicleData, configuration: str, target: PlantTarget
) -> dict[str, dict[str, float]]:
    """First guess: the required derivatives at the trim-point dynamic pressure and speed."""
    config = vehicle.configuration(configuration)
    air = vehicle.atmosphere().properties(vehicle.trim_altitude_m)
    speed_m_s = vehicle.trim_mach * air.speed_of_sound_m_s
    q_s = 0.5 * air.density_kg_m3 * speed_m_s * speed_m_s * config.reference_area_m2
    a1, a2, a3, a4, a5 = target.a
    length_m = config.reference_length_m
    return {
        "c_l": {
            "alpha": a4 * config.mass_kg * speed_m_s / q_s,
            "delta": a5 * config.mass_kg * speed_m_s / q_s,
        },
        "c_mz": {
            "alpha": -a2 * config.inertia_zz_kg_m2 / (q_s * length_m),
            "delta": -a3 * config.inertia_zz_kg_m2 / (q_s * length_m),
            "omega_bar": -a1 * config.inertia_zz_kg_m2 * speed_m_s / (q_s * length_m**2),
        },
    }


def render_calibrated_block(vehicle: VehicleData, calibrated: Calibrated) -> str:
    """The generated YAML block (between the BEGIN/END markers, both included)."""
    lines = [
        f"{_BEGIN}: generated by `tools/calibrate_vehicle.py --write`; do not edit.",
        f"# Solved so that the short-period linearisation at trim (Mach {vehicle.trim_mach:g}, "
        f"{vehicle.trim_altitude_m:g} m,",
        f"# {vehicle.atmosphere_model} atmosphere) reproduces the A_j, B_j of plant preset "
        f"'{vehicle.calibration_targets}'",
        "# (fairsep_common/data/plants); method: fairsep_sim/core/calibration.py and",
        "# docs/physics.md.",
        "calibrated:",
    ]
    for name, coefficients in calibrated.items():
        lines.append(f"  {name}:")
        for coefficient, terms in coefficients.items():
            body = ", ".join(f"{term}: {value + 0.0!r}" for term, value in terms.items())
            lines.append(f"    {coefficient}: {{{body}}}")
    lines.append(_END)
    return "\n".join(lines) + "\n"


def replace_calibrated_block(text: str, block: str, where: str) -> str:
    """``text`` (a vehicle YAML) with its BEGIN/END calibrated block replaced by ``block``.

    Raises:
        CalibrationError: when the text has no such block (``where`` names the file).
    """
    start = text.find(_BEGIN)
    end = text.find(_END)
    if start < 0 or end < start:
        raise CalibrationError(f"{where}: no '{_BEGIN}' ... '{_END}' block to replace")
    end = text.index("\n", end) + 1 if "\n" in text[end:] else len(text)
    return text[:start] + block + text[end:]


def _stored(vehicle: VehicleData) -> Calibrated:
    raw = vehicle.raw.get("calibrated", {})
    return {
        str(name): {
            str(coefficient): {str(term): float(value) for term, value in terms.items()}
            for coefficient, terms in coefficients.items()
        }
        for name, coefficients in raw.items()
    }


def stale_terms(vehicle: VehicleData, calibrated: Calibrated, rtol: float = 1.0e-12) -> list[str]:
    """Terms whose stored value differs from a fresh solve by more than ``rtol`` (relative)."""
    stored = _stored(vehicle)
    stale = []
    for name, coefficients in calibrated.items():
        for coefficient, terms in coefficients.items():
            for term, value in terms.items():
                old = stored.get(name, {}).get(coefficient, {}).get(term)
                if old is None or not math.isclose(old, value, rel_tol=rtol, abs_tol=1.0e-300):
                    stale.append(f"{name}.{coefficient}.{term}")
    return stale
