"""Short-period linearisation at trim reproduces the paper's section-3.2 A_j, B_j."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.linalg import expm

from fairsep_common.plant import load_plant
from fairsep_sim.core import linearize as linearize_module
from fairsep_sim.core.longitudinal import IDX_FLIGHT_PATH, IDX_OMEGA_Z, IDX_PITCH, LongitudinalModel
from fairsep_sim.core.trim import trim
from fairsep_sim.core.vehicle import VehicleData, load_vehicle

CONFIGS = ("with_fairing", "without_fairing")


def paper_targets() -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Section-3.2 matrices from the single source of truth (fairsep_common's plant preset)."""
    plant = load_plant("paper-3.2")
    assert plant.state_order == ("omega_z", "alpha")
    return {m.name: (m.A, m.B) for m in plant.modes}


def relative_errors(got: np.ndarray, target: np.ndarray) -> np.ndarray:
    """Entry-wise relative error; a zero target entry is scaled by the matrix's largest entry."""
    scale = np.where(target != 0.0, np.abs(target), np.max(np.abs(target)))
    return np.asarray(np.abs(got - target) / scale)


@pytest.fixture(scope="module")
def vehicle() -> VehicleData:
    return load_vehicle()


@pytest.fixture(scope="module", params=["exponential", "us76"])
def model(request: pytest.FixtureRequest, vehicle: VehicleData) -> LongitudinalModel:
    return LongitudinalModel(vehicle, vehicle.atmosphere(request.param))


@pytest.mark.parametrize("name", CONFIGS)
def test_linearisation_reproduces_section_3_2_within_1_percent(
    model: LongitudinalModel, name: str
) -> None:
    A_target, B_target = paper_targets()[name]
    result = linearize_module.linearize(model, name, 5.6, 21_000.0)
    assert result.state_order == ("omega_z", "alpha")
    assert result.A.shape == (2, 2)
    assert result.B.shape == (2, 1)
    assert np.max(relative_errors(result.A, A_target)) < 0.01
    assert np.max(relative_errors(result.B, B_target)) < 0.01
    # Much tighter in fact: the calibration is exact up to finite-difference round-off.
    assert np.max(relative_errors(result.A, A_target)) < 1e-9
    assert np.max(relative_errors(result.B, B_target)) < 1e-9


@pytest.mark.parametrize("name", CONFIGS)
def test_linearisation_has_the_short_period_structure(model: LongitudinalModel, name: str) -> None:
    result = linearize_module.linearize(model, name, 5.6, 21_000.0)
    assert result.A[1, 0] == pytest.approx(1.0, abs=1e-9)  # dalpha/dt = omega_z - theta_dot
    assert result.A[0, 1] < 0.0  # statically stable, as the 3.2 variant
    assert result.B[0, 0] < 0.0  # positive delta_e pitches nose down


@pytest.mark.parametrize("name", CONFIGS)
def test_numerical_linearisation_matches_the_analytic_partials(
    model: LongitudinalModel, name: str
) -> None:
    """Central differences agree with a1..a5 computed from the polynomial partials at trim."""
    result = linearize_module.linearize(model, name, 6.2, 27_000.0)
    point = result.trim
    config = model.vehicle.configuration(name)
    q_s = point.dynamic_pressure_pa * config.reference_area_m2
    ell, v, m, j = (
        config.reference_length_m,
        point.speed_m_s,
        config.mass_kg,
        config.inertia_zz_kg_m2,
    )
    args = (point.alpha_rad, point.delta_e_rad, point.mach)
    c_l, c_m = config.aero.c_l, config.aero.c_mz
    expected_A = np.array(
        [
            [q_s * ell**2 * c_m.omega_bar / (j * v), q_s * ell * c_m.d_alpha(*args) / j],
            [1.0, -q_s * c_l.d_alpha(*args) / (m * v)],
        ]
    )
    expected_B = np.array(
        [[q_s * ell * c_m.d_delta(*args) / j], [-q_s * c_l.d_delta(*args) / (m * v)]]
    )
    np.testing.assert_allclose(result.A, expected_A, rtol=1e-8, atol=1e-10)
    np.testing.assert_allclose(result.B, expected_B, rtol=1e-8, atol=1e-10)


def test_other_flight_conditions_give_other_matrices(model: LongitudinalModel) -> None:
    """linearize computes, it does not echo: a2 scales with dynamic pressure, roughly."""
    A_target, _ = paper_targets()["with_fairing"]
    here = linearize_module.linearize(model, "with_fairing", 5.6, 21_000.0)
    faster = linearize_module.linearize(model, "with_fairing", 7.0, 21_000.0)
    assert not np.allclose(faster.A, A_target, rtol=0.05)
    q_ratio = faster.trim.dynamic_pressure_pa / here.trim.dynamic_pressure_pa
    assert faster.A[0, 1] / here.A[0, 1] == pytest.approx(q_ratio, rel=0.15)


def test_finite_difference_steps_do_not_matter(
    model: LongitudinalModel, monkeypatch: pytest.MonkeyPatch
) -> None:
    reference = linearize_module.linearize(model, "without_fairing", 5.6, 21_000.0)
    for step in (1e-4, 1e-6):
        monkeypatch.setattr(linearize_module, "OMEGA_STEP_RAD_S", step)
        monkeypatch.setattr(linearize_module, "ALPHA_STEP_RAD", step)
        monkeypatch.setattr(linearize_module, "DELTA_STEP_RAD", step)
        other = linearize_module.linearize(model, "without_fairing", 5.6, 21_000.0)
        np.testing.assert_allclose(other.A, reference.A, rtol=1e-7, atol=1e-9)
        np.testing.assert_allclose(other.B, reference.B, rtol=1e-7, atol=1e-9)


def test_linearisation_is_bit_identical_on_repeat(vehicle: VehicleData) -> None:
    first = linearize_module.linearize(
        LongitudinalModel(vehicle, vehicle.atmosphere()), "with_fairing", 5.6, 21_000.0
    )
    second = linearize_module.linearize(
        LongitudinalModel(load_vehicle(), vehicle.atmosphere()), "with_fairing", 5.6, 21_000.0
    )
    assert first.A.tobytes() == second.A.tobytes()
    assert first.B.tobytes() == second.B.tobytes()


def rk4(model: LongitudinalModel, x: np.ndarray, delta: float, name: str, dt: float) -> np.ndarray:
    k1 = model.derivatives(x, delta, name)
    k2 = model.derivatives(x + 0.5 * dt * k1, delta, name)
    k3 = model.derivatives(x + 0.5 * dt * k2, delta, name)
    k4 = model.derivatives(x + dt * k3, delta, name)
    return x + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)


@pytest.mark.parametrize("name", CONFIGS)
def test_linear_model_predicts_the_full_nonlinear_short_period_response(
    vehicle: VehicleData, name: str
) -> None:
    """The paper's initial condition omega_z = 1 deg/s, 1 s of the free 6-state model."""
    model = LongitudinalModel(vehicle, vehicle.atmosphere())
    point = trim(model, name, 5.6, 21_000.0)
    result = linearize_module.linearize_at(model, point)
    dt, steps = 1e-3, 1000
    nominal = np.array(point.x)
    perturbed = np.array(point.x)
    perturbed[IDX_OMEGA_Z] += math.radians(1.0)
    z0 = np.array([math.radians(1.0), 0.0])
    worst = 0.0
    for k in range(1, steps + 1):
        nominal = rk4(model, nominal, point.delta_e_rad, name, dt)
        perturbed = rk4(model, perturbed, point.delta_e_rad, name, dt)
        if k % 100 == 0:
            difference = perturbed - nominal
            z_nonlinear = np.array(
                [
                    difference[IDX_OMEGA_Z],
                    difference[IDX_PITCH] - difference[IDX_FLIGHT_PATH],
                ]
            )
            z_linear = expm(result.A * k * dt) @ z0
            worst = max(worst, float(np.max(np.abs(z_nonlinear - z_linear) / np.abs(z0[0]))))
    assert worst < 0.02  # within 2 % of the initial pitch-rate disturbance
