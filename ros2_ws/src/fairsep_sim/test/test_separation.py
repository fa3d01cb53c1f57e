"""Separation sequence: phase times, configuration change, disturbance shapes (paper 2.1)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from fairsep_common.phases import DEFAULT_TRIGGER_PHASE, SeparationPhase
from fairsep_sim.core.scenario import load_scenario
from fairsep_sim.core.simulation import Simulation, simulate_closed_loop


def _profile_samples() -> tuple[np.ndarray, dict[str, np.ndarray]]:
    disturbance = load_scenario("separation-nonlinear").disturbance
    assert disturbance is not None
    tau = np.arange(0.0, 0.3001, 0.001)
    values = [disturbance.values(float(t)) for t in tau]
    return tau, {
        name: np.array([getattr(v, name) for v in values])
        for name in ("delta_c_l", "delta_c_d", "delta_c_y", "delta_c_mz", "bolt_torque_nm")
    }


def test_force_coefficients_spike_between_40_and_70_ms() -> None:
    tau, samples = _profile_samples()
    for name in ("delta_c_l", "delta_c_d", "delta_c_y"):
        history = samples[name]
        peak = float(np.max(history))
        assert peak > 0.0
        assert 0.040 <= tau[int(np.argmax(history))] <= 0.070, name
        # Outside the spike the increment stays well below the peak.
        assert np.all(history[(tau < 0.030) | (tau > 0.090)] < 0.5 * peak), name
        assert np.all(history[tau > 0.240] == 0.0)


def test_pitching_moment_positive_first_then_sharply_negative_until_clear() -> None:
    tau, samples = _profile_samples()
    c_mz = samples["delta_c_mz"]
    first_negative = tau[np.argmax(c_mz < 0.0)]
    assert np.max(c_mz[tau < first_negative]) > 0.0  # starts positive
    assert 0.040 < first_negative < 0.070
    # Most negative while the fairing is being pulled out, before it is clear (t2 = 0.12 s).
    assert 0.060 <= tau[int(np.argmin(c_mz))] <= 0.120
    assert abs(np.min(c_mz)) > 1.5 * np.max(c_mz)  # the negative excursion dominates
    # Stays negative until the safe distance (t3 = 0.22 s), zero after the CFD window.
    assert np.all(c_mz[(tau > first_negative) & (tau < 0.22)] < 0.0)
    assert np.all(c_mz[tau >= 0.24] == 0.0)


def test_bolt_torque_is_a_short_pulse_at_t0() -> None:
    tau, samples = _profile_samples()
    torque = samples["bolt_torque_nm"]
    assert torque[0] == 0.0
    assert np.max(torque) > 0.0
    assert np.all(torque[tau >= 0.010] == 0.0)


def test_phases_and_configuration_change_at_scheduled_times() -> None:
    scenario = load_scenario("separation-nonlinear")
    sim = Simulation(scenario, separation_time_s=0.5, duration_s=1.0)
    result = sim.run(lambda o: sim.operating_point.delta_e_rad)
    starts = {e.phase: e.t_s for e in result.events}
    expected = {
        SeparationPhase.ARMED: 0.0,
        SeparationPhase.BOLT_FIRED: 0.5,
        SeparationPhase.FORWARD_PUSH: 0.502,
        SeparationPhase.CLEAR_OF_BODY: 0.62,
        SeparationPhase.SAFE_DISTANCE: 0.72,
        SeparationPhase.LATERAL_PUSH_DONE: 0.80,
    }
    assert set(starts) == {int(p) for p in expected}
    for phase, t in expected.items():
        assert math.isclose(starts[int(phase)], t, abs_tol=1e-12)
    # Nonlinear scenario: configuration 1 -> 2 when the fairing is clear of the body.
    switch = int(np.argmax(result.configuration == 2))
    assert math.isclose(result.t_s[switch], 0.62, abs_tol=1e-9)
    assert np.all(result.configuration[:switch] == 1)
    assert np.all(result.configuration[switch:] == 2)
    clear = next(e for e in result.events if e.phase == SeparationPhase.CLEAR_OF_BODY)
    assert clear.relative_position_x_m > 0.0
    assert math.isclose(clear.time_since_bolt_s, 0.12, abs_tol=1e-9)


def test_linear_scenario_switches_at_t0() -> None:
    sim = Simulation(load_scenario("paper-3.1-linear"), duration_s=20.01)
    result = sim.run(lambda o: 0.0)
    switch = int(np.argmax(result.configuration == 2))
    assert math.isclose(result.t_s[switch], 20.0, abs_tol=1e-9)


def test_calibrated_magnitudes_give_14_deg_s_with_the_paper_disk_design() -> None:
    # The magnitudes in data/separation/paper-2.1.yaml are calibrated by
    # tools/calibrate_disturbance.py against the paper-theorem design paper-3.2-disk about the
    # fixed operating point per configuration, under the controller node's law; this fails when
    # they go stale (the loads before that calibration peak at 5.958 deg/s here).
    requests = pytest.importorskip("fairsep_control.core.requests")
    synthesis = pytest.importorskip("fairsep_control.core.synthesis")
    assert requests.PAPER_DISK_DESIGN == "paper-3.2-disk"
    design = synthesis.synthesize_request(synthesis.paper_disk_design_request())
    assert design.status == "certified"
    scenario = load_scenario("separation-nonlinear")
    duration_s = scenario.separation_time_s + 1.0
    fixed = Simulation(scenario, duration_s=duration_s).controller_trim(fixed=True)
    # The controller node's supervisor: saturation, trigger phase DEFAULT_TRIGGER_PHASE.
    result = simulate_closed_loop(
        scenario, design, DEFAULT_TRIGGER_PHASE, duration_s=duration_s, operating_points=fixed
    )
    after = result.t_s >= scenario.separation_time_s
    peak_deg_s = math.degrees(float(np.max(np.abs(result.omega_z_rad_s[after]))))
    assert peak_deg_s == pytest.approx(14.0, abs=0.02), "rerun tools/calibrate_disturbance.py"
    source = (
        Path(__file__).parents[4]
        / "ros2_ws/src/fairsep_sim/fairsep_sim/data/separation/paper-2.1.yaml"
    ).read_text()
    assert "calibrated by tools/calibrate_disturbance.py" in source
    assert "anchor design 'paper-3.2-disk'" in source
    assert "about the fixed operating point per configuration" in source
