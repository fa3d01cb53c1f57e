"""Atmosphere models: the paper's exponential density law (eq. 9) and US Standard Atmosphere 1976.

Both models answer :meth:`properties` with an :class:`AtmosphereState` in SI units. Altitudes
are geometric (metres above mean sea level).

The US76 implementation evaluates the standard's own defining formulas (NOAA/NASA/USAF, "U.S.
Standard Atmosphere, 1976", sections 1.2-1.3) for the seven layers from sea level to 86 km
geometric altitude (84.852 km geopotential; the first layer's law also covers -5 km to 0): a
linear temperature profile in geopotential altitude per layer, hydrostatic pressure (the power
law for a layer with a lapse rate, the exponential law for an isothermal layer), the ideal-gas
density and the ideal-gas speed of sound. Layer base pressures are computed from sea level by
the same formulas, not taken from tables.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

from fairsep_sim.core.errors import AtmosphereError

__all__ = [
    "EARTH_RADIUS_M",
    "GAS_CONSTANT_AIR_J_KG_K",
    "HEAT_CAPACITY_RATIO",
    "STANDARD_GRAVITY_M_S2",
    "Atmosphere",
    "AtmosphereState",
    "ExponentialAtmosphere",
    "StandardAtmosphere1976",
    "geopotential_altitude_m",
    "gravity_m_s2",
]

# Constants of the US Standard Atmosphere 1976 (table 2 of the standard).
STANDARD_GRAVITY_M_S2 = 9.80665
"""g0 of the standard, m/s^2."""
EARTH_RADIUS_M = 6_356_766.0
"""r0, the effective Earth radius of the standard used for geopotential altitude, m."""
_UNIVERSAL_GAS_CONSTANT_J_KMOL_K = 8314.32
_MOLAR_MASS_AIR_KG_KMOL = 28.9644
GAS_CONSTANT_AIR_J_KG_K = _UNIVERSAL_GAS_CONSTANT_J_KMOL_K / _MOLAR_MASS_AIR_KG_KMOL
"""Specific gas constant of air R* / M0, J/(kg K) (about 287.053)."""
HEAT_CAPACITY_RATIO = 1.4
"""gamma of air used by the standard for the speed of sound."""
_SEA_LEVEL_TEMPERATURE_K = 288.15
_SEA_LEVEL_PRESSURE_PA = 101_325.0

# Layer bases (geopotential m) and lapse rates (K per geopotential m), table 4 of the standard.
_LAYER_BASES_M = (0.0, 11_000.0, 20_000.0, 32_000.0, 47_000.0, 51_000.0, 71_000.0)
_LAYER_LAPSE_K_M = (-6.5e-3, 0.0, 1.0e-3, 2.8e-3, 0.0, -2.8e-3, -2.0e-3)
_TOP_GEOMETRIC_M = 86_000.0
_BOTTOM_GEOMETRIC_M = -5_000.0


@dataclass(frozen=True)
class AtmosphereState:
    """Thermodynamic state of the air at one altitude (SI units)."""

    temperature_k: float
    pressure_pa: float
    density_kg_m3: float
    speed_of_sound_m_s: float


class Atmosphere(Protocol):
    """What the longitudinal model needs from an atmosphere model."""

    def properties(self, altitude_m: float) -> AtmosphereState:
        """Air state at a geometric altitude (m)."""
        ...


def geopotential_altitude_m(altitude_m: float) -> float:
    """Geopotential altitude (m') of a geometric altitude, US76 eq. 18: H = r0 h / (r0 + h)."""
    return EARTH_RADIUS_M * altitude_m / (EARTH_RADIUS_M + altitude_m)


def gravity_m_s2(altitude_m: float) -> float:
    """Inverse-square gravity of the standard, g = g0 (r0 / (r0 + h))^2 (US76 eq. 17)."""
    ratio = EARTH_RADIUS_M / (EARTH_RADIUS_M + altitude_m)
    return STANDARD_GRAVITY_M_S2 * ratio * ratio


def _speed_of_sound_m_s(temperature_k: float) -> float:
    return math.sqrt(HEAT_CAPACITY_RATIO * GAS_CONSTANT_AIR_J_KG_K * temperature_k)


def _check_altitude(altitude_m: float, low_m: float, high_m: float, model: str) -> None:
    if not math.isfinite(altitude_m) or not low_m <= altitude_m <= high_m:
        raise AtmosphereError(
            f"altitude_m = {altitude_m!r} is outside the {model} range [{low_m:g}, {high_m:g}] m"
        )


class StandardAtmosphere1976:
    """US Standard Atmosphere 1976 from -5 km to 86 km geometric altitude."""

    def __init__(self) -> None:
        """Precompute each layer's base temperature and pressure (US76 eq. 23, 33)."""
        temperatures = [_SEA_LEVEL_TEMPERATURE_K]
        pressures = [_SEA_LEVEL_PRESSURE_PA]
        for index in range(len(_LAYER_BASES_M) - 1):
            thickness_m = _LAYER_BASES_M[index + 1] - _LAYER_BASES_M[index]
            temperature_k, pressure_pa = self._layer_state(
                index, temperatures[index], pressures[index], thickness_m
            )
            temperatures.append(temperature_k)
            pressures.append(pressure_pa)
        self._base_temperatures_k = tuple(temperatures)
        self._base_pressures_pa = tuple(pressures)

    @staticmethod
    def _layer_state(
        index: int, base_temperature_k: float, base_pressure_pa: float, above_base_m: float
    ) -> tuple[float, float]:
        """Temperature and pressure a geopotential distance above a layer base (US76 eq. 23, 33)."""
        lapse_k_m = _LAYER_LAPSE_K_M[index]
        exponent_scale = STANDARD_GRAVITY_M_S2 / GAS_CONSTANT_AIR_J_KG_K
        if lapse_k_m == 0.0:
            temperature_k = base_temperature_k
            pressure_pa = base_pressure_pa * math.exp(
                -exponent_scale * above_base_m / base_temperature_k
            )
        else:
            temperature_k = base_temperature_k + lapse_k_m * above_base_m
            pressure_pa = base_pressure_pa * (base_temperature_k / temperature_k) ** (
                exponent_scale / lapse_k_m
            )
        return temperature_k, pressure_pa

    def properties(self, altitude_m: float) -> AtmosphereState:
        """Air state at a geometric altitude (m).

        Raises:
            AtmosphereError: if the altitude is not finite or outside [-5 km, 86 km].
        """
        _check_altitude(
            altitude_m, _BOTTOM_GEOMETRIC_M, _TOP_GEOMETRIC_M, "US Standard Atmosphere 1976"
        )
        geopotential_m = geopotential_altitude_m(altitude_m)
        index = 0
        while index + 1 < len(_LAYER_BASES_M) and geopotential_m >= _LAYER_BASES_M[index + 1]:
            index += 1
        temperature_k, pressure_pa = self._layer_state(
            index,
            self._base_temperatures_k[index],
            self._base_pressures_pa[index],
            geopotential_m - _LAYER_BASES_M[index],
        )
        density_kg_m3 = pressure_pa / (GAS_CONSTANT_AIR_J_KG_K * temperature_k)
        return AtmosphereState(
            temperature_k=temperature_k,
            pressure_pa=pressure_pa,
            density_kg_m3=density_kg_m3,
            speed_of_sound_m_s=_speed_of_sound_m_s(temperature_k),
        )


class ExponentialAtmosphere:
    """The paper's density law rho = rho0 exp(-(H - H0) / Hs) (eq. 9), isothermal otherwise.

    Only the density follows the exponential law. Temperature (hence speed of sound) is held at
    ``temperature_k`` at every altitude and the pressure is the ideal-gas rho R T; by default the
    temperature is the US76 value at ``h0_m``, so that at H0 this model and US76 agree in density,
    temperature and speed of sound when rho0 is the US76 density at H0.
    """

    def __init__(
        self,
        rho0_kg_m3: float,
        h0_m: float,
        scale_height_m: float,
        temperature_k: float | None = None,
        altitude_range_m: tuple[float, float] = (-5_000.0, 120_000.0),
    ) -> None:
        """Validate and store the law's parameters.

        Args:
            rho0_kg_m3: density at ``h0_m``.
            h0_m: reference geometric altitude H0.
            scale_height_m: Hs (1/Hs is the paper's density attenuation rate).
            temperature_k: isothermal temperature; None takes US76 at ``h0_m``.
            altitude_range_m: altitudes this instance accepts.

        Raises:
            AtmosphereError: on a non-positive or non-finite parameter.
        """
        for name, value in (
            ("rho0_kg_m3", rho0_kg_m3),
            ("scale_height_m", scale_height_m),
        ):
            if not math.isfinite(value) or value <= 0.0:
                raise AtmosphereError(f"{name} = {value!r} must be finite and > 0")
        if not math.isfinite(h0_m):
            raise AtmosphereError(f"h0_m = {h0_m!r} must be finite")
        if temperature_k is None:
            temperature_k = StandardAtmosphere1976().properties(h0_m).temperature_k
        if not math.isfinite(temperature_k) or temperature_k <= 0.0:
            raise AtmosphereError(f"temperature_k = {temperature_k!r} must be finite and > 0")
        low_m, high_m = altitude_range_m
        if not (math.isfinite(low_m) and math.isfinite(high_m) and low_m < high_m):
            raise AtmosphereError(f"altitude_range_m = {altitude_range_m!r} is not a range")
        self.rho0_kg_m3 = float(rho0_kg_m3)
        self.h0_m = float(h0_m)
        self.scale_height_m = float(scale_height_m)
        self.temperature_k = float(temperature_k)
        self.altitude_range_m = (float(low_m), float(high_m))
        self._speed_of_sound_m_s = _speed_of_sound_m_s(self.temperature_k)

    @classmethod
    def anchored_to_standard(cls, h0_m: float, scale_height_m: float) -> ExponentialAtmosphere:
        """The exponential law with rho0 and temperature taken from US76 at ``h0_m``."""
        anchor = StandardAtmosphere1976().properties(h0_m)
        return cls(anchor.density_kg_m3, h0_m, scale_height_m, anchor.temperature_k)

    def properties(self, altitude_m: float) -> AtmosphereState:
        """Air state at a geometric altitude (m), eq. 9 density.

        Raises:
            AtmosphereError: if the altitude is not finite or outside ``altitude_range_m``.
        """
        _check_altitude(altitude_m, *self.altitude_range_m, "exponential atmosphere")
        density_kg_m3 = self.rho0_kg_m3 * math.exp(-(altitude_m - self.h0_m) / self.scale_height_m)
        return AtmosphereState(
            temperature_k=self.temperature_k,
            pressure_pa=density_kg_m3 * GAS_CONSTANT_AIR_J_KG_K * self.temperature_k,
            density_kg_m3=density_kg_m3,
            speed_of_sound_m_s=self._speed_of_sound_m_s,
        )
