"""The separation loads' state rates (AeroDisturbance.state_rate_*) against the plant's own rates.

The simulator reports, per step, what its loads add to d omega_z/dt and d alpha/dt at the state
of that step (the input g_w of the analysis' input-to-state bound, docs/mismatch.md). Checked
against the nonlinear model's right-hand side evaluated at the same state with and without the
recorded loads, and against the linear plant's w(t).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from fairsep_sim.core.longitudinal import (
    IDX_FLIGHT_PATH,
    IDX_OMEGA_Z,
    IDX_PITCH,
    NO_INCREMENTS,
    AeroIncrements,
    LongitudinalModel,
)
from fairsep_sim.core.scenario import load_scenario
from fairsep_sim.core.simulation import Simulation, StepOutput, load_state_rates
from fairsep_sim.core.vehicle import load_vehicle

SEPARATION_S = 0.05


def _outputs(scenario: str) -> tuple[Simulation, list[StepOutput]]:
    sim = Simulation(load_scenario(scenario), separation_time_s=SEPARATION_S, duration_s=0.35)
    command = sim.operating_point.delta_e_rad
    outputs = [sim.reset()]
    while not sim.done:
        outputs.append(sim.step(command))
    return sim, outputs


def test_nonlinear_load_rates_equal_the_model_with_minus_without_the_loads() -> None:
    sim, outputs = _outputs("separation-nonlinear")
    model = LongitudinalModel(sim.vehicle, sim.vehicle.atmosphere())
    names = sim.vehicle.configuration_names

    def loads(o: StepOutput) -> bool:
        d = o.disturbance
        return bool(d.delta_c_l or d.delta_c_mz or d.bolt_torque_nm)

    loaded = [o for o in outputs if loads(o)]
    assert len(loaded) > 200  # the whole 0.24 s load window at 1 kHz, bolt pulse included
    assert any(o.disturbance.bolt_torque_nm for o in loaded)
    for output in loaded:
        s, d = output.state, output.disturbance
        x = np.array(
            (
                s.speed_m_s,
                s.flight_path_angle_rad,
                s.pitch_rad,
                s.omega_z_rad_s,
                s.altitude_m,
                s.downrange_m,
            )
        )
        name = names[s.configuration - 1]
        increments = AeroIncrements(d.delta_c_l, d.delta_c_d, d.delta_c_mz)
        with_loads = model.derivatives(x, s.delta_e_rad, name, increments, d.bolt_torque_nm)
        without = model.derivatives(x, s.delta_e_rad, name, NO_INCREMENTS, 0.0)
        difference = with_loads - without
        omega_rate = difference[IDX_OMEGA_Z]
        alpha_rate = difference[IDX_PITCH] - difference[IDX_FLIGHT_PATH]
        scale_omega = abs(with_loads[IDX_OMEGA_Z]) + abs(without[IDX_OMEGA_Z])
        assert d.state_rate_omega_z_rad_s2 == pytest.approx(
            omega_rate, rel=1e-9, abs=1e-14 * scale_omega
        )
        assert d.state_rate_alpha_rad_s == pytest.approx(alpha_rate, rel=1e-7, abs=1e-15)
    peak = max(abs(o.disturbance.state_rate_omega_z_rad_s2) for o in loaded)
    assert peak > 0.1  # rad/s^2: the loads are felt, the test compares something
    quiet = [o for o in outputs if not loads(o)]
    assert quiet and all(
        o.disturbance.state_rate_omega_z_rad_s2 == 0.0 == o.disturbance.state_rate_alpha_rad_s
        for o in quiet
    )


def test_linear_load_rates_are_the_plants_disturbance_input() -> None:
    sim, outputs = _outputs("paper-3.2-linear-uncertain")
    vehicle = sim.vehicle
    op = sim.operating_point
    loaded = [o for o in outputs if o.disturbance.delta_c_mz]
    assert loaded
    for output in loaded:
        d = output.disturbance
        config = vehicle.configuration(vehicle.configuration_names[output.state.configuration - 1])
        q_s = op.dynamic_pressure_pa * config.reference_area_m2
        # The mapping of _LinearBackend: w = ((q S L dC_mz + M_bolt) / J_z, -q S dC_L / (m V)).
        w1 = (q_s * config.reference_length_m * d.delta_c_mz + d.bolt_torque_nm) / (
            config.inertia_zz_kg_m2
        )
        w2 = -q_s * d.delta_c_l / (config.mass_kg * op.speed_m_s)
        assert d.state_rate_omega_z_rad_s2 == pytest.approx(w1, rel=1e-12)
        assert d.state_rate_alpha_rad_s == pytest.approx(w2, rel=1e-12, abs=1e-18)


def test_load_state_rates_scale_with_each_load() -> None:
    vehicle = load_vehicle("default")
    config = vehicle.configuration(vehicle.configuration_names[0])
    base = load_state_rates(
        config, 1650.0, 1.0e5, delta_c_l=0.0, delta_c_mz=0.0, bolt_torque_nm=0.0
    )
    assert base == (0.0, 0.0)
    omega_rate, alpha_rate = load_state_rates(
        config, 1650.0, 1.0e5, delta_c_l=0.1, delta_c_mz=0.0, bolt_torque_nm=0.0
    )
    assert omega_rate == 0.0
    assert alpha_rate == pytest.approx(
        -1.0e5 * config.reference_area_m2 * 0.1 / (config.mass_kg * 1650.0)
    )
    omega_rate, _ = load_state_rates(
        config, 1650.0, 1.0e5, delta_c_l=0.0, delta_c_mz=0.0, bolt_torque_nm=1000.0
    )
    assert omega_rate == pytest.approx(1000.0 / config.inertia_zz_kg_m2)
    assert math.isfinite(omega_rate)
