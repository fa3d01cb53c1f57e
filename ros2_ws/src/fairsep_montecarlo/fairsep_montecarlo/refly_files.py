"""Refly files: what makes the ROS simulator and controller fly one dispersed run again.

:func:`refly_parameters` writes a self-contained dispersed scenario file (and a dispersed vehicle
file when the vehicle is dispersed) and returns the simulator's and the controller's node
parameters for it; fairsep_montecarlo.refly flies the K worst runs of a campaign with them.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from fairsep_common.design import Design
from fairsep_common.gains_file import write_gains_yaml
from fairsep_common.phases import SeparationPhase
from fairsep_montecarlo.batch_case import (
    BatchCase,
    check_values,
    controller_trim_parameters,
    nominal_values,
    prepare_case,
)
from fairsep_montecarlo.dispersion_parameters import PARAMETERS, checked_values
from fairsep_montecarlo.dispersions import (
    VEHICLE_PREFIXES,
    controller_dispersion,
    dispersed_scenario,
    dispersed_vehicle,
)
from fairsep_sim.core.scenario import Scenario, read_data_file
from fairsep_sim.core.separation import IncrementHistory
from fairsep_sim.core.vehicle import POLYNOMIAL_TERMS, AeroPolynomial, VehicleData

__all__ = [
    "ReflyParameters",
    "not_reflyable",
    "refly_parameters",
    "scenario_document",
    "vehicle_document",
]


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
    prepared = prepare_case(case)
    check_values(case, list(values))
    dispersed = checked_values(values)
    directory.mkdir(parents=True, exist_ok=True)
    files: list[Path] = []
    scenario = dispersed_scenario(prepared.scenario, dispersed)
    vehicle_spec = prepared.scenario.vehicle
    if any(name.startswith(VEHICLE_PREFIXES) for name in dispersed):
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
    controller = controller_dispersion(dispersed, case.trigger_phase)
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
        **controller_trim_parameters(prepared),
    }
    return ReflyParameters(
        simulator=simulator_parameters,
        controller=controller_parameters,
        files=tuple(files),
        not_reflown=not_reflyable(case, dispersed),
    )
