"""Atmosphere models: US Standard Atmosphere 1976 and the paper's exponential law (eq. 9)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fairsep_sim.core.atmosphere import (
    ExponentialAtmosphere,
    StandardAtmosphere1976,
    gravity_m_s2,
)
from fairsep_sim.core.errors import AtmosphereError

# Defining constants of the standard (its table 2), restated here so the test's closed forms do
# not borrow the implementation's.
G0 = 9.80665
R_STAR = 8314.32  # J / (kmol K)
M0 = 28.9644  # kg / kmol
R_AIR = R_STAR / M0
R0 = 6_356_766.0
GAMMA = 1.4

US76 = StandardAtmosphere1976()


def us76_at_21_km_closed_form() -> tuple[float, float]:
    """T and p at 21 km geometric from the standard's layer formulas, written out by hand."""
    geopotential = R0 * 21_000.0 / (R0 + 21_000.0)
    t0, p0 = 288.15, 101_325.0
    t11 = t0 - 6.5e-3 * 11_000.0
    p11 = p0 * (t0 / t11) ** (G0 / (R_AIR * -6.5e-3))
    p20 = p11 * math.exp(-G0 * 9_000.0 / (R_AIR * t11))
    t = t11 + 1.0e-3 * (geopotential - 20_000.0)
    p = p20 * (t11 / t) ** (G0 / (R_AIR * 1.0e-3))
    return t, p


def test_us76_at_21_km_matches_the_standard_formula_and_the_notes() -> None:
    state = US76.properties(21_000.0)
    t_formula, p_formula = us76_at_21_km_closed_form()
    assert state.temperature_k == pytest.approx(t_formula, rel=1e-12)
    assert state.pressure_pa == pytest.approx(p_formula, rel=1e-12)
    assert state.density_kg_m3 == pytest.approx(p_formula / (R_AIR * t_formula), rel=1e-12)
    assert state.speed_of_sound_m_s == pytest.approx(
        math.sqrt(GAMMA * R_AIR * t_formula), rel=1e-12
    )
    # PAPER_NOTES values (rounded as printed there).
    assert state.temperature_k == pytest.approx(217.58, abs=0.005)
    assert state.pressure_pa == pytest.approx(4728.9, abs=0.05)
    assert state.density_kg_m3 == pytest.approx(0.075715, abs=5e-7)
    assert state.speed_of_sound_m_s == pytest.approx(295.70, abs=0.005)


def test_us76_sea_level_and_tabulated_layer_bases() -> None:
    sea = US76.properties(0.0)
    assert sea.temperature_k == 288.15
    assert sea.pressure_pa == 101_325.0
    assert sea.density_kg_m3 == pytest.approx(1.2250, abs=5e-5)
    assert sea.speed_of_sound_m_s == pytest.approx(340.294, abs=5e-4)
    # Base pressures printed in the standard's table 4 (geopotential km -> Pa), 5 digits.
    tabulated = {11: 22_632.0, 20: 5_474.9, 32: 868.02, 47: 110.91, 51: 66.939, 71: 3.9564}
    for geopotential_km, pressure_pa in tabulated.items():
        geopotential_m = geopotential_km * 1000.0
        geometric_m = R0 * geopotential_m / (R0 - geopotential_m)
        assert US76.properties(geometric_m).pressure_pa == pytest.approx(pressure_pa, rel=2e-4)


@pytest.mark.parametrize("altitude_m", [1_000.0, 15_000.0, 21_000.0, 30_000.0, 45_000.0, 60_000.0])
def test_us76_is_hydrostatic_and_ideal_gas(altitude_m: float) -> None:
    step = 1.0
    below, here, above = (US76.properties(altitude_m + k * step) for k in (-1, 0, 1))
    dp_dh = (above.pressure_pa - below.pressure_pa) / (2 * step)
    assert dp_dh == pytest.approx(-here.density_kg_m3 * gravity_m_s2(altitude_m), rel=1e-6)
    assert here.pressure_pa == pytest.approx(here.density_kg_m3 * R_AIR * here.temperature_k)


def test_us76_is_continuous_across_layer_boundaries() -> None:
    for geopotential_m in (11_000.0, 20_000.0, 32_000.0, 47_000.0, 51_000.0, 71_000.0):
        geometric_m = R0 * geopotential_m / (R0 - geopotential_m)
        low = US76.properties(geometric_m - 1e-6)
        high = US76.properties(geometric_m + 1e-6)
        assert low.temperature_k == pytest.approx(high.temperature_k, rel=1e-9)
        assert low.pressure_pa == pytest.approx(high.pressure_pa, rel=1e-9)


@pytest.mark.parametrize("altitude_m", [-5_001.0, 86_001.0, math.nan, math.inf])
def test_us76_refuses_altitudes_outside_its_range(altitude_m: float) -> None:
    with pytest.raises(AtmosphereError, match="altitude_m"):
        US76.properties(altitude_m)


def test_exponential_law_eq9() -> None:
    atmosphere = ExponentialAtmosphere(0.08, 20_000.0, 7_000.0, temperature_k=220.0)
    assert atmosphere.properties(20_000.0).density_kg_m3 == 0.08
    assert atmosphere.properties(27_000.0).density_kg_m3 == pytest.approx(0.08 / math.e)
    state = atmosphere.properties(33_000.0)
    assert state.temperature_k == 220.0
    assert state.speed_of_sound_m_s == pytest.approx(math.sqrt(GAMMA * R_AIR * 220.0))
    assert state.pressure_pa == pytest.approx(state.density_kg_m3 * R_AIR * 220.0)


def test_exponential_anchored_to_us76_agrees_at_21_km_and_within_2_percent_15_to_40_km() -> None:
    exponential = ExponentialAtmosphere.anchored_to_standard(21_000.0, 6_438.0)
    anchor = US76.properties(21_000.0)
    state = exponential.properties(21_000.0)
    assert state.density_kg_m3 == anchor.density_kg_m3
    assert state.temperature_k == anchor.temperature_k
    assert state.speed_of_sound_m_s == anchor.speed_of_sound_m_s
    assert state.pressure_pa == pytest.approx(anchor.pressure_pa, rel=1e-15)
    heights = np.linspace(15_000.0, 40_000.0, 101)
    errors = [
        exponential.properties(h).density_kg_m3 / US76.properties(h).density_kg_m3 - 1.0
        for h in heights
    ]
    assert max(abs(e) for e in errors) < 0.02


def test_exponential_default_temperature_is_us76_at_h0() -> None:
    atmosphere = ExponentialAtmosphere(0.075, 21_000.0, 6_438.0)
    assert atmosphere.temperature_k == US76.properties(21_000.0).temperature_k


@pytest.mark.parametrize(
    ("parameters", "name"),
    [
        ((0.0, 0.0, 1.0), "rho0_kg_m3"),
        ((1.0, 0.0, -1.0), "scale_height_m"),
        ((1.0, math.nan, 1.0), "h0_m"),
    ],
)
def test_exponential_refuses_bad_parameters(
    parameters: tuple[float, float, float], name: str
) -> None:
    with pytest.raises(AtmosphereError, match=name):
        ExponentialAtmosphere(*parameters)


def test_exponential_refuses_non_finite_altitude() -> None:
    atmosphere = ExponentialAtmosphere.anchored_to_standard(21_000.0, 6_438.0)
    with pytest.raises(AtmosphereError, match="altitude_m"):
        atmosphere.properties(math.nan)
