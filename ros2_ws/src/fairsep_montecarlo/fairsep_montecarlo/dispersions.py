"""How a dispersion enters a run: the dispersed vehicle, scenario and controller side.

Each ``values`` entry is a parameter's value (fairsep_montecarlo.dispersion_parameters), missing
= nominal:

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
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Final

import numpy as np

from fairsep_common.errors import FairsepError
from fairsep_montecarlo.dispersion_errors import RunError
from fairsep_montecarlo.dispersion_parameters import PHASE_DELAYS
from fairsep_sim.core.actuator import ElevatorActuator
from fairsep_sim.core.scenario import Scenario, UncertaintySpec
from fairsep_sim.core.separation import DisturbanceProfile, IncrementHistory, SeparationTimeline
from fairsep_sim.core.vehicle import (
    POLYNOMIAL_TERMS,
    AeroPolynomial,
    ConfigurationData,
    VehicleData,
)

__all__ = [
    "CONTROLLER_PREFIXES",
    "VEHICLE_PREFIXES",
    "ControllerDispersion",
    "controller_dispersion",
    "dispersed_scenario",
    "dispersed_vehicle",
]

#: Parameter-name prefixes that disperse the vehicle (the rest disperse the scenario or control).
VEHICLE_PREFIXES: Final = ("mass.", "inertia.", "cg.", "aero.")
#: Parameter-name prefixes that disperse only the controller side (not the plant).
CONTROLLER_PREFIXES: Final = ("sensor.", "controller.")


@dataclass(frozen=True)
class ControllerDispersion:
    """The controller side of a dispersed run: trigger, delay, sensor model (SI units)."""

    trigger_phase: int
    switch_delay_s: float
    noise_seed: int
    omega_bias_rad_s: float
    omega_noise_rad_s: float
    alpha_bias_rad: float
    alpha_noise_rad: float


def controller_dispersion(values: Mapping[str, float], trigger_phase: int) -> ControllerDispersion:
    """The controller side of ``values`` (``trigger_phase``: the case's, unless dispersed)."""
    get = values.get
    return ControllerDispersion(
        trigger_phase=int(get("controller.trigger_phase", trigger_phase)),
        switch_delay_s=get("controller.switch_delay_s", 0.0),
        noise_seed=int(get("sensor.noise_seed", 0.0)),
        omega_bias_rad_s=get("sensor.omega_z.bias_rad_s", 0.0),
        omega_noise_rad_s=get("sensor.omega_z.noise_rad_s", 0.0),
        alpha_bias_rad=get("sensor.alpha.bias_rad", 0.0),
        alpha_noise_rad=get("sensor.alpha.noise_rad", 0.0),
    )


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
