"""Nonlinear longitudinal model (eq. 8-9 corrected), vehicle data, trim."""

from __future__ import annotations

import itertools
import math
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from fairsep_sim.core.atmosphere import gravity_m_s2
from fairsep_sim.core.calibration import calibrate, stale_terms
from fairsep_sim.core.errors import ModelError, TrimError, VehicleError
from fairsep_sim.core.longitudinal import (
    IDX_ALTITUDE,
    IDX_DOWNRANGE,
    IDX_FLIGHT_PATH,
    IDX_OMEGA_Z,
    IDX_PITCH,
    IDX_SPEED,
    LONGITUDINAL_STATE,
    AeroIncrements,
    LongitudinalModel,
)
from fairsep_sim.core.trim import trim
from fairsep_sim.core.vehicle import POLYNOMIAL_TERMS, VehicleData, load_vehicle

CONFIGS = ("with_fairing", "without_fairing")
TRIM_MACH = 5.6
TRIM_ALTITUDE_M = 21_000.0


def raw_vehicle_yaml() -> dict[str, Any]:
    text = resources.files("fairsep_sim").joinpath("data", "vehicle", "default.yaml").read_text()
    data: dict[str, Any] = yaml.safe_load(text)
    return data


@pytest.fixture(scope="module")
def vehicle() -> VehicleData:
    return load_vehicle()


@pytest.fixture(scope="module", params=["exponential", "us76"])
def model(request: pytest.FixtureRequest, vehicle: VehicleData) -> LongitudinalModel:
    return LongitudinalModel(vehicle, vehicle.atmosphere(request.param))


def state(
    speed: float = 1650.0,
    gamma: float = 0.0,
    pitch: float = 0.05,
    omega: float = 0.0,
    altitude: float = 21_000.0,
) -> np.ndarray:
    x = np.zeros(len(LONGITUDINAL_STATE))
    x[[IDX_SPEED, IDX_FLIGHT_PATH, IDX_PITCH, IDX_OMEGA_Z, IDX_ALTITUDE, IDX_DOWNRANGE]] = (
        speed,
        gamma,
        pitch,
        omega,
        altitude,
        123.0,
    )
    return x


def polynomial(
    terms: dict[str, float], alpha: float, delta: float, mach: float, wb: float
) -> float:
    """The eq. 9 polynomial evaluated independently of the implementation."""
    monomials = {
        "constant": 1.0,
        "alpha": alpha,
        "delta": delta,
        "mach": mach,
        "alpha2": alpha**2,
        "delta2": delta**2,
        "alpha_delta": alpha * delta,
        "mach_alpha": mach * alpha,
        "mach_delta": mach * delta,
        "mach2": mach**2,
        "omega_bar": wb,
    }
    return sum(value * monomials[name] for name, value in terms.items())


def test_state_order_is_the_contract() -> None:
    assert LONGITUDINAL_STATE == (
        "speed_m_s",
        "flight_path_angle_rad",
        "pitch_rad",
        "omega_z_rad_s",
        "altitude_m",
        "downrange_m",
    )


def test_vehicle_file_is_loaded_as_written(vehicle: VehicleData) -> None:
    raw = raw_vehicle_yaml()
    diameter = raw["geometry"]["reference_diameter_m"]
    for name in CONFIGS:
        config = vehicle.configuration(name)
        entry = raw["configurations"][name]
        assert config.mass_kg == entry["mass_kg"]
        assert config.inertia_zz_kg_m2 == entry["inertia_zz_kg_m2"]
        assert config.cg_x_m == entry["cg_x_m"]
        assert config.reference_area_m2 == pytest.approx(math.pi * diameter**2 / 4)
        assert config.reference_length_m == raw["geometry"]["reference_length_m"]
        for coefficient in ("c_d", "c_l", "c_mz"):
            expected = dict(entry["aero"].get(coefficient, {}))
            expected.update(raw["calibrated"][name].get(coefficient, {}))
            got = getattr(config.aero, coefficient).terms()
            assert got == {k: v for k, v in expected.items() if v != 0.0}
    assert vehicle.configuration_names == CONFIGS


def test_fairing_adds_mass_inertia_and_moves_cg_forward(vehicle: VehicleData) -> None:
    with_f, without = vehicle.configuration(CONFIGS[0]), vehicle.configuration(CONFIGS[1])
    assert with_f.mass_kg > without.mass_kg
    assert with_f.inertia_zz_kg_m2 > without.inertia_zz_kg_m2
    assert without.cg_x_m - with_f.cg_x_m == pytest.approx(0.15)


def test_stored_calibration_is_up_to_date(vehicle: VehicleData) -> None:
    _, fresh, iterations = calibrate(vehicle)
    assert iterations < 20
    assert stale_terms(vehicle, fresh, rtol=1e-12) == []


def test_derivatives_follow_eq8_term_by_term(
    model: LongitudinalModel, vehicle: VehicleData
) -> None:
    x = state(speed=1700.0, gamma=0.03, pitch=0.08, omega=0.02, altitude=22_500.0)
    delta = -0.02
    rates = model.derivatives(x, delta, "without_fairing")
    config = vehicle.configuration("without_fairing")
    raw = raw_vehicle_yaml()
    terms = {
        c: {**raw["configurations"]["without_fairing"]["aero"].get(c, {})}
        | raw["calibrated"]["without_fairing"].get(c, {})
        for c in ("c_d", "c_l", "c_mz")
    }
    air = model.atmosphere.properties(22_500.0)
    alpha = 0.08 - 0.03
    mach = 1700.0 / air.speed_of_sound_m_s
    q = 0.5 * air.density_kg_m3 * 1700.0**2
    wb = 0.02 * config.reference_length_m / 1700.0
    c_l = polynomial(terms["c_l"], alpha, delta, mach, wb)
    c_d = polynomial(terms["c_d"], alpha, delta, mach, wb)
    c_m = polynomial(terms["c_mz"], alpha, delta, mach, wb)
    s, ell, m, j = config.reference_area_m2, config.reference_length_m, config.mass_kg, 942.0
    g = gravity_m_s2(22_500.0)
    assert config.inertia_zz_kg_m2 == j
    expected = [
        (-q * s * c_d - m * g * math.sin(0.03)) / m,
        (q * s * c_l - m * g * math.cos(0.03)) / (m * 1700.0),
        0.02,
        q * s * ell * c_m / j,
        1700.0 * math.sin(0.03),
        1700.0 * math.cos(0.03),
    ]
    np.testing.assert_allclose(rates, expected, rtol=1e-12, atol=1e-15)
    assert model.alpha(x) == pytest.approx(alpha)
    assert model.mach(x) == pytest.approx(mach)
    assert model.dynamic_pressure(x) == pytest.approx(q)


def test_increments_and_extra_moment_enter_linearly(
    model: LongitudinalModel, vehicle: VehicleData
) -> None:
    x = state()
    config = vehicle.configuration("with_fairing")
    q_s = model.dynamic_pressure(x) * config.reference_area_m2
    base = model.derivatives(x, 0.01, "with_fairing")
    bumped = model.derivatives(
        x,
        0.01,
        "with_fairing",
        AeroIncrements(delta_c_l=0.1, delta_c_d=0.02, delta_c_mz=-0.03),
        extra_moment_nm=500.0,
    )
    diff = bumped - base
    assert diff[IDX_SPEED] == pytest.approx(-q_s * 0.02 / config.mass_kg)
    assert diff[IDX_FLIGHT_PATH] == pytest.approx(q_s * 0.1 / (config.mass_kg * 1650.0))
    assert diff[IDX_OMEGA_Z] == pytest.approx(
        (q_s * config.reference_length_m * -0.03 + 500.0) / config.inertia_zz_kg_m2
    )
    assert diff[IDX_PITCH] == diff[IDX_ALTITUDE] == diff[IDX_DOWNRANGE] == 0.0


def test_elevator_sign_convention(model: LongitudinalModel) -> None:
    """Positive delta_e: nose down (C_mz^delta < 0) and, without fairing, more lift."""
    x = state()
    for name in CONFIGS:
        up = model.derivatives(x, 0.01, name)
        down = model.derivatives(x, -0.01, name)
        assert up[IDX_OMEGA_Z] < down[IDX_OMEGA_Z]
    up = model.derivatives(x, 0.01, "without_fairing")
    down = model.derivatives(x, -0.01, "without_fairing")
    assert up[IDX_FLIGHT_PATH] > down[IDX_FLIGHT_PATH]


def test_same_inputs_give_bit_identical_outputs(vehicle: VehicleData) -> None:
    x = state(gamma=0.01, pitch=0.07, omega=0.01)
    first = LongitudinalModel(vehicle, vehicle.atmosphere()).derivatives(x, 0.003, CONFIGS[0])
    second_model = LongitudinalModel(load_vehicle(), load_vehicle().atmosphere())
    second = second_model.derivatives(x.copy(), 0.003, CONFIGS[0])
    assert first.tobytes() == second.tobytes()
    assert second_model.derivatives(x, 0.003, CONFIGS[0]).tobytes() == first.tobytes()


def test_no_nan_and_bounded_coefficients_in_the_envelope(model: LongitudinalModel) -> None:
    """+-10 deg alpha, +-20 deg delta_e, +-30 deg/s pitch rate, Mach 4-8, 15-40 km."""
    alphas = np.radians(np.linspace(-10.0, 10.0, 9))
    deltas = np.radians(np.linspace(-20.0, 20.0, 5))
    omegas = np.radians([-30.0, 0.0, 30.0])
    machs = (4.0, 5.6, 8.0)
    altitudes = (15_000.0, 21_000.0, 40_000.0)
    for name, alpha, delta, omega, mach, altitude in itertools.product(
        CONFIGS, alphas, deltas, omegas, machs, altitudes
    ):
        speed = mach * model.atmosphere.properties(altitude).speed_of_sound_m_s
        x = state(speed=speed, gamma=0.0, pitch=float(alpha), omega=float(omega), altitude=altitude)
        rates = model.derivatives(x, float(delta), name)
        assert np.all(np.isfinite(rates))
        aero = model.aero_state(x, float(delta), name)
        assert abs(aero.c_l) < 5.0
        assert 0.0 < aero.c_d < 1.0
        assert abs(aero.c_mz) < 1.0


@pytest.mark.parametrize("name", CONFIGS)
def test_trim_balances_moment_and_lift(model: LongitudinalModel, name: str) -> None:
    point = trim(model, name, TRIM_MACH, TRIM_ALTITUDE_M)
    rates = model.derivatives(point.x, point.delta_e_rad, name)
    config = model.vehicle.configuration(name)
    q_s_l = point.dynamic_pressure_pa * config.reference_area_m2 * config.reference_length_m
    assert abs(rates[IDX_OMEGA_Z] * config.inertia_zz_kg_m2 / q_s_l) < 1e-12  # C_mz
    assert abs(rates[IDX_FLIGHT_PATH] * point.speed_m_s / gravity_m_s2(21_000.0)) < 1e-12
    assert rates[IDX_SPEED] == point.speed_rate_m_s2 < 0.0  # unpowered: drag not balanced
    assert point.x[IDX_FLIGHT_PATH] == 0.0
    assert point.x[IDX_OMEGA_Z] == 0.0
    assert point.x[IDX_PITCH] == point.alpha_rad
    assert point.speed_m_s == pytest.approx(
        TRIM_MACH * model.atmosphere.properties(21_000.0).speed_of_sound_m_s
    )
    assert point.mach == TRIM_MACH
    # Physically sensible: small positive alpha, elevator well inside its range, static
    # stability about the trim point.
    assert 0.0 < math.degrees(point.alpha_rad) < 5.0
    assert abs(math.degrees(point.delta_e_rad)) < 5.0
    assert config.aero.c_mz.d_alpha(point.alpha_rad, point.delta_e_rad, point.mach) < 0.0
    with pytest.raises(ValueError, match="read-only"):
        point.x[0] = 0.0


def test_trim_is_deterministic(model: LongitudinalModel) -> None:
    first = trim(model, CONFIGS[1], TRIM_MACH, TRIM_ALTITUDE_M)
    second = trim(model, CONFIGS[1], TRIM_MACH, TRIM_ALTITUDE_M)
    assert first.x.tobytes() == second.x.tobytes()
    assert (first.alpha_rad, first.delta_e_rad) == (second.alpha_rad, second.delta_e_rad)


def test_higher_order_terms_are_small_at_trim(model: LongitudinalModel) -> None:
    """The assumed terms change each calibrated derivative by at most ~10 % at trim."""
    for name in CONFIGS:
        point = trim(model, name, TRIM_MACH, TRIM_ALTITUDE_M)
        aero = model.vehicle.configuration(name).aero
        args = (point.alpha_rad, point.delta_e_rad, point.mach)
        for poly in (aero.c_l, aero.c_mz):
            total = poly.d_alpha(*args)
            assert abs(total - poly.alpha) <= 0.101 * abs(total)
            total = poly.d_delta(*args)
            assert abs(total - poly.delta) <= 0.101 * abs(total) + 1e-15


def test_trim_errors(model: LongitudinalModel) -> None:
    with pytest.raises(ModelError, match="mach"):
        trim(model, CONFIGS[0], 9.0, TRIM_ALTITUDE_M)
    with pytest.raises(ModelError, match="altitude_m"):
        trim(model, CONFIGS[0], TRIM_MACH, 50_000.0)
    with pytest.raises(ModelError, match="mach"):
        trim(model, CONFIGS[0], math.nan, TRIM_ALTITUDE_M)
    with pytest.raises(TrimError, match="no trim"):
        trim(model, CONFIGS[0], 4.0, 40_000.0)  # q too low to lift the vehicle
    with pytest.raises(ModelError, match="configuration"):
        trim(model, "no_such", TRIM_MACH, TRIM_ALTITUDE_M)


def test_derivatives_errors(model: LongitudinalModel) -> None:
    with pytest.raises(ModelError, match="configuration"):
        model.derivatives(state(), 0.0, "no_such")
    with pytest.raises(ModelError, match="shape"):
        model.derivatives(np.zeros(5), 0.0, CONFIGS[0])
    with pytest.raises(ModelError, match="speed_m_s"):
        model.derivatives(state(speed=0.0), 0.0, CONFIGS[0])
    with pytest.raises(ModelError, match="delta_e_rad"):
        model.derivatives(state(), math.nan, CONFIGS[0])
    with pytest.raises(ModelError, match="altitude_m"):
        model.derivatives(state(altitude=200_000.0), 0.0, CONFIGS[0])


def write_variant(tmp_path: Path, edit: Any) -> str:
    data = raw_vehicle_yaml()
    edit(data)
    path = tmp_path / "vehicle.yaml"
    path.write_text(yaml.safe_dump(data))
    return str(path)


def test_vehicle_loader_names_the_bad_key(tmp_path: Path) -> None:
    def unknown_term(data: dict[str, Any]) -> None:
        data["configurations"]["with_fairing"]["aero"]["c_l"]["alpha3"] = 1.0

    def missing_mass(data: dict[str, Any]) -> None:
        del data["configurations"]["without_fairing"]["mass_kg"]

    def duplicate(data: dict[str, Any]) -> None:
        data["configurations"]["with_fairing"]["aero"]["c_mz"]["alpha"] = -0.5

    def negative_inertia(data: dict[str, Any]) -> None:
        data["configurations"]["with_fairing"]["inertia_zz_kg_m2"] = -1.0

    def no_block(data: dict[str, Any]) -> None:
        del data["calibrated"]

    cases = [
        (unknown_term, "alpha3"),
        (missing_mass, "mass_kg"),
        (duplicate, "calibrated term"),
        (negative_inertia, "inertia_zz_kg_m2"),
        (no_block, "calibrated"),
    ]
    for edit, expected in cases:
        path = write_variant(tmp_path, edit)
        with pytest.raises(VehicleError, match=expected) as info:
            load_vehicle(path)
        assert str(path) in str(info.value)
    with pytest.raises(VehicleError, match="neither"):
        load_vehicle("no-such-vehicle")
    with pytest.raises(VehicleError, match="unknown configuration"):
        load_vehicle().configuration("nope")
    with pytest.raises(VehicleError, match="atmosphere"):
        load_vehicle().atmosphere("mars")


def test_polynomial_term_table_is_complete() -> None:
    assert len(set(POLYNOMIAL_TERMS)) == 11


def test_flight_condition_is_alpha_mach_and_q_bit_for_bit(model: LongitudinalModel) -> None:
    rng = np.random.default_rng(7)
    for _ in range(200):
        x = state(
            rng.uniform(1200.0, 2400.0),
            rng.uniform(-0.2, 0.2),
            rng.uniform(-0.3, 0.3),
            rng.uniform(-0.5, 0.5),
            rng.uniform(15e3, 40e3),
        )
        assert model.flight_condition(x) == (
            model.alpha(x),
            model.mach(x),
            model.dynamic_pressure(x),
        )
