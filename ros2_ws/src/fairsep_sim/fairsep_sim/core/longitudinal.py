"""Nonlinear longitudinal equations of motion (eq. 8 with the corrections in PAPER_NOTES).

State ``x`` in the order of :data:`LONGITUDINAL_STATE` (SI units, radians)::

    m dV/dt        = -X - m g sin(theta)               (eq. 8, unpowered)
    m V dtheta/dt  =  Y - m g cos(theta)               (missing from eq. 8; added)
    dvartheta/dt   =  omega_z                          (eq. 8 misprints it as d omega_z / dt)
    J_z domega_z/dt = M_z + extra moment               (eq. 8)
    dH/dt          =  V sin(theta)
    dx/dt          =  V cos(theta)                     (downrange)

with alpha = vartheta - theta (eq. 8's "theta = theta + alpha" read as vartheta = theta + alpha),
X = q S C_D, Y = q S C_L, M_z = q S L C_mz, q = rho V^2 / 2, Mach = V / a(H) and the eq. 9
polynomials (plus pitch damping through omega_bar = omega_z L / V) of the chosen configuration.
Flat, non-rotating Earth; gravity g(H) = g0 (r0 / (r0 + H))^2. Drag acts along the velocity,
lift normal to it; no thrust (the vehicle coasts through the separation).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Final

import numpy as np
from numpy.typing import NDArray

from fairsep_sim.core.atmosphere import Atmosphere, gravity_m_s2
from fairsep_sim.core.errors import FairsepSimError, ModelError
from fairsep_sim.core.vehicle import AeroPolynomial, ConfigurationData, VehicleData

__all__ = [
    "IDX_ALTITUDE",
    "IDX_DOWNRANGE",
    "IDX_FLIGHT_PATH",
    "IDX_OMEGA_Z",
    "IDX_PITCH",
    "IDX_SPEED",
    "LONGITUDINAL_STATE",
    "NO_INCREMENTS",
    "AeroIncrements",
    "AeroState",
    "LongitudinalModel",
]

LONGITUDINAL_STATE: Final = (
    "speed_m_s",
    "flight_path_angle_rad",
    "pitch_rad",
    "omega_z_rad_s",
    "altitude_m",
    "downrange_m",
)
"""Order of the nonlinear state vector."""

IDX_SPEED: Final = 0
IDX_FLIGHT_PATH: Final = 1
IDX_PITCH: Final = 2
IDX_OMEGA_Z: Final = 3
IDX_ALTITUDE: Final = 4
IDX_DOWNRANGE: Final = 5


@dataclass(frozen=True)
class AeroIncrements:
    """Additive coefficient increments (the separation's flow-field disturbance, section 2.1)."""

    delta_c_l: float = 0.0
    delta_c_d: float = 0.0
    delta_c_mz: float = 0.0


NO_INCREMENTS: Final = AeroIncrements()
"""No disturbance: the default of :meth:`LongitudinalModel.derivatives`."""


@dataclass(frozen=True)
class AeroState:
    """Derived flight condition and aerodynamic coefficients at one state (for logging)."""

    alpha_rad: float
    mach: float
    dynamic_pressure_pa: float
    density_kg_m3: float
    speed_of_sound_m_s: float
    c_l: float
    c_d: float
    c_mz: float


@dataclass(frozen=True)
class _Compiled:
    """Per-configuration constants of the right-hand side, gathered once."""

    mass_kg: float
    inertia_zz_kg_m2: float
    area_m2: float
    length_m: float
    c_d: AeroPolynomial
    c_l: AeroPolynomial
    c_mz: AeroPolynomial


class LongitudinalModel:
    """Right-hand side of the nonlinear longitudinal model; pure, no hidden state."""

    def __init__(self, vehicle: VehicleData, atmosphere: Atmosphere) -> None:
        """Bind a vehicle and an atmosphere.

        Args:
            vehicle: mass properties and coefficients per configuration.
            atmosphere: density and speed of sound as functions of altitude.
        """
        self.vehicle = vehicle
        self.atmosphere = atmosphere
        self._compiled = {
            name: self._compile(vehicle.configuration(name)) for name in vehicle.configuration_names
        }

    @staticmethod
    def _compile(config: ConfigurationData) -> _Compiled:
        return _Compiled(
            mass_kg=config.mass_kg,
            inertia_zz_kg_m2=config.inertia_zz_kg_m2,
            area_m2=config.reference_area_m2,
            length_m=config.reference_length_m,
            c_d=config.aero.c_d,
            c_l=config.aero.c_l,
            c_mz=config.aero.c_mz,
        )

    def _config(self, configuration: str) -> _Compiled:
        try:
            return self._compiled[configuration]
        except KeyError:
            raise ModelError(
                f"unknown configuration {configuration!r}; "
                f"choose one of {', '.join(self._compiled)}"
            ) from None

    def configuration(self, name: str) -> ConfigurationData:
        """The vehicle data of one configuration.

        Raises:
            ModelError: for an unknown configuration name.
        """
        self._config(name)
        return self.vehicle.configuration(name)

    @staticmethod
    def _check_state(x: NDArray[np.float64]) -> tuple[float, float, float, float, float]:
        if x.shape != (len(LONGITUDINAL_STATE),):
            raise ModelError(
                f"state x has shape {x.shape}; expected ({len(LONGITUDINAL_STATE)},) in the order "
                f"{', '.join(LONGITUDINAL_STATE)}"
            )
        speed_m_s = float(x[IDX_SPEED])
        if not speed_m_s > 0.0 or not math.isfinite(speed_m_s):
            raise ModelError(f"speed_m_s = {speed_m_s!r} must be finite and > 0")
        return (
            speed_m_s,
            float(x[IDX_FLIGHT_PATH]),
            float(x[IDX_PITCH]),
            float(x[IDX_OMEGA_Z]),
            float(x[IDX_ALTITUDE]),
        )

    def derivatives(
        self,
        x: NDArray[np.float64],
        delta_e_rad: float,
        configuration: str,
        increments: AeroIncrements = NO_INCREMENTS,
        extra_moment_nm: float = 0.0,
    ) -> NDArray[np.float64]:
        """Time derivative of the state (eq. 8 corrected, eq. 9 coefficients).

        Args:
            x: state in the order of LONGITUDINAL_STATE.
            delta_e_rad: elevator deflection (positive: lift up, nose down).
            configuration: ``with_fairing`` or ``without_fairing`` (or the vehicle's names).
            increments: coefficient increments added to C_L, C_D, C_mz.
            extra_moment_nm: an additional pitching moment about the CG (e.g. bolt torque), N m.

        Returns:
            dx/dt, same order as ``x``.

        Raises:
            ModelError: unknown configuration, bad state shape, non-positive speed, non-finite
                delta_e, or an altitude outside the atmosphere's range.
        """
        config = self._config(configuration)
        speed_m_s, gamma_rad, pitch_rad, omega_rad_s, altitude_m = self._check_state(x)
        if not math.isfinite(delta_e_rad):
            raise ModelError(f"delta_e_rad = {delta_e_rad!r} must be finite")
        try:
            air = self.atmosphere.properties(altitude_m)
        except FairsepSimError as error:
            raise ModelError(str(error)) from None
        alpha_rad = pitch_rad - gamma_rad
        mach = speed_m_s / air.speed_of_sound_m_s
        q_pa = 0.5 * air.density_kg_m3 * speed_m_s * speed_m_s
        omega_bar = omega_rad_s * config.length_m / speed_m_s
        c_l = config.c_l.value(alpha_rad, delta_e_rad, mach, omega_bar) + increments.delta_c_l
        c_d = config.c_d.value(alpha_rad, delta_e_rad, mach, omega_bar) + increments.delta_c_d
        c_mz = config.c_mz.value(alpha_rad, delta_e_rad, mach, omega_bar) + increments.delta_c_mz
        q_s = q_pa * config.area_m2
        g_m_s2 = gravity_m_s2(altitude_m)
        sin_gamma = math.sin(gamma_rad)
        cos_gamma = math.cos(gamma_rad)
        return np.array(
            (
                -q_s * c_d / config.mass_kg - g_m_s2 * sin_gamma,
                (q_s * c_l / config.mass_kg - g_m_s2 * cos_gamma) / speed_m_s,
                omega_rad_s,
                (q_s * config.length_m * c_mz + extra_moment_nm) / config.inertia_zz_kg_m2,
                speed_m_s * sin_gamma,
                speed_m_s * cos_gamma,
            ),
            dtype=np.float64,
        )

    def alpha(self, x: NDArray[np.float64]) -> float:
        """Angle of attack alpha = vartheta - theta (rad)."""
        return float(x[IDX_PITCH] - x[IDX_FLIGHT_PATH])

    def _air(self, x: NDArray[np.float64]) -> tuple[float, float, float]:
        speed_m_s, _, _, _, altitude_m = self._check_state(x)
        try:
            air = self.atmosphere.properties(altitude_m)
        except FairsepSimError as error:
            raise ModelError(str(error)) from None
        return speed_m_s, air.density_kg_m3, air.speed_of_sound_m_s

    def mach(self, x: NDArray[np.float64]) -> float:
        """Mach number V / a(H)."""
        speed_m_s, _, speed_of_sound_m_s = self._air(x)
        return speed_m_s / speed_of_sound_m_s

    def dynamic_pressure(self, x: NDArray[np.float64]) -> float:
        """Dynamic pressure q = rho V^2 / 2 (Pa)."""
        speed_m_s, density_kg_m3, _ = self._air(x)
        return 0.5 * density_kg_m3 * speed_m_s * speed_m_s

    def flight_condition(self, x: NDArray[np.float64]) -> tuple[float, float, float]:
        """(alpha rad, Mach, q Pa) at a state: :meth:`alpha`, :meth:`mach` and
        :meth:`dynamic_pressure` with one atmosphere look-up (same formulas, same bits)."""
        speed_m_s, density_kg_m3, speed_of_sound_m_s = self._air(x)
        return (
            self.alpha(x),
            speed_m_s / speed_of_sound_m_s,
            0.5 * density_kg_m3 * speed_m_s * speed_m_s,
        )

    def aero_state(
        self,
        x: NDArray[np.float64],
        delta_e_rad: float,
        configuration: str,
        increments: AeroIncrements = NO_INCREMENTS,
    ) -> AeroState:
        """Flight condition and total coefficients at a state (same formulas as derivatives)."""
        config = self._config(configuration)
        speed_m_s, density_kg_m3, speed_of_sound_m_s = self._air(x)
        alpha_rad = self.alpha(x)
        mach = speed_m_s / speed_of_sound_m_s
        omega_bar = float(x[IDX_OMEGA_Z]) * config.length_m / speed_m_s
        return AeroState(
            alpha_rad=alpha_rad,
            mach=mach,
            dynamic_pressure_pa=0.5 * density_kg_m3 * speed_m_s * speed_m_s,
            density_kg_m3=density_kg_m3,
            speed_of_sound_m_s=speed_of_sound_m_s,
            c_l=config.c_l.value(alpha_rad, delta_e_rad, mach, omega_bar) + increments.delta_c_l,
            c_d=config.c_d.value(alpha_rad, delta_e_rad, mach, omega_bar) + increments.delta_c_d,
            c_mz=config.c_mz.value(alpha_rad, delta_e_rad, mach, omega_bar) + increments.delta_c_mz,
        )
