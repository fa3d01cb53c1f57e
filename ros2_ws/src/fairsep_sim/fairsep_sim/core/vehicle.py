"""Vehicle data: mass properties, geometry and polynomial aerodynamic coefficients (eq. 9).

The paper gives no vehicle data, so every number in ``data/vehicle/default.yaml`` is OUR
assumption (see docs/physics.md, "Vehicle and aerodynamics"), except the five coefficient
derivatives per configuration in the file's generated ``calibrated:`` block, which
:mod:`fairsep_sim.core.calibration` solves from the paper's section-3.2 plant.

Each aerodynamic coefficient is a polynomial in angle of attack alpha (rad), elevator deflection
delta_e (rad), Mach number and, for the pitching moment, the non-dimensional pitch rate
omega_bar = omega_z L / V (the pitch-damping term eq. 9 lacks; see PAPER_NOTES). Term names:

=============  ==================  =============  ==================
name           monomial            name           monomial
=============  ==================  =============  ==================
constant       1                   alpha_delta    alpha * delta_e
alpha          alpha               mach_alpha     Ma * alpha
delta          delta_e             mach_delta     Ma * delta_e
mach           Ma                  mach2          Ma^2
alpha2         alpha^2             delta2         delta_e^2
omega_bar      omega_z L / V
=============  ==================  =============  ==================
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from importlib import resources
from pathlib import Path
from typing import Any

from fairsep_common.bounded import quote
from fairsep_common.yaml_files import parse_yaml, read_text
from fairsep_sim.core.atmosphere import (
    Atmosphere,
    ExponentialAtmosphere,
    StandardAtmosphere1976,
)
from fairsep_sim.core.errors import VehicleError

__all__ = [
    "ATMOSPHERE_MODELS",
    "CONFIGURATION_NAMES",
    "POLYNOMIAL_TERMS",
    "AeroCoefficients",
    "AeroPolynomial",
    "ConfigurationData",
    "Envelope",
    "VehicleData",
    "load_vehicle",
]

POLYNOMIAL_TERMS = (
    "constant",
    "alpha",
    "delta",
    "mach",
    "alpha2",
    "delta2",
    "alpha_delta",
    "mach_alpha",
    "mach_delta",
    "mach2",
    "omega_bar",
)
"""Allowed monomials of an aerodynamic coefficient polynomial, in storage order."""

CONFIGURATION_NAMES = ("with_fairing", "without_fairing")
"""Configurations of the default vehicle: subsystem 1 and 2 of the paper."""

ATMOSPHERE_MODELS = ("exponential", "us76")
"""Atmosphere models a vehicle file can name: eq. 9's exponential law, or US Standard 1976."""

_COEFFICIENTS = ("c_d", "c_l", "c_mz")


@dataclass(frozen=True)
class AeroPolynomial:
    """One aerodynamic coefficient as a polynomial (eq. 9 plus pitch damping).

    Attributes:
        constant ... omega_bar: the coefficient of each monomial (see the module table); alpha
            and delta_e in rad, omega_bar dimensionless.
    """

    constant: float = 0.0
    alpha: float = 0.0
    delta: float = 0.0
    mach: float = 0.0
    alpha2: float = 0.0
    delta2: float = 0.0
    alpha_delta: float = 0.0
    mach_alpha: float = 0.0
    mach_delta: float = 0.0
    mach2: float = 0.0
    omega_bar: float = 0.0

    @classmethod
    def from_terms(cls, terms: Mapping[str, Any], where: str) -> AeroPolynomial:
        """Build from a ``{term name: coefficient}`` mapping.

        Raises:
            VehicleError: on an unknown term name or a non-finite coefficient (names ``where``).
        """
        values: dict[str, float] = {}
        for name, value in terms.items():
            if name not in POLYNOMIAL_TERMS:
                raise VehicleError(
                    f"{where}: unknown polynomial term {name!r}; "
                    f"allowed: {', '.join(POLYNOMIAL_TERMS)}"
                )
            values[str(name)] = _finite(value, f"{where}.{name}")
        return cls(**values)

    def terms(self) -> dict[str, float]:
        """The non-zero terms as ``{name: coefficient}``, in storage order."""
        return {
            name: getattr(self, name) for name in POLYNOMIAL_TERMS if getattr(self, name) != 0.0
        }

    def value(self, alpha_rad: float, delta_e_rad: float, mach: float, omega_bar: float) -> float:
        """The coefficient at one flight condition (eq. 9)."""
        return (
            self.constant
            + self.alpha * alpha_rad
            + self.delta * delta_e_rad
            + self.mach * mach
            + self.alpha2 * alpha_rad * alpha_rad
            + self.delta2 * delta_e_rad * delta_e_rad
            + self.alpha_delta * alpha_rad * delta_e_rad
            + self.mach_alpha * mach * alpha_rad
            + self.mach_delta * mach * delta_e_rad
            + self.mach2 * mach * mach
            + self.omega_bar * omega_bar
        )

    def d_alpha(self, alpha_rad: float, delta_e_rad: float, mach: float) -> float:
        """Partial derivative with respect to alpha (per rad) at a flight condition."""
        return (
            self.alpha
            + 2.0 * self.alpha2 * alpha_rad
            + self.alpha_delta * delta_e_rad
            + self.mach_alpha * mach
        )

    def d_delta(self, alpha_rad: float, delta_e_rad: float, mach: float) -> float:
        """Partial derivative with respect to delta_e (per rad) at a flight condition."""
        return (
            self.delta
            + 2.0 * self.delta2 * delta_e_rad
            + self.alpha_delta * alpha_rad
            + self.mach_delta * mach
        )


@dataclass(frozen=True)
class AeroCoefficients:
    """Drag, lift and pitching-moment polynomials of one configuration (eq. 8-9).

    C_mz is about the configuration's own centre of gravity, positive nose-up; C_L and C_D are
    on the reference area S, C_mz on S and the reference length L.
    """

    c_d: AeroPolynomial
    c_l: AeroPolynomial
    c_mz: AeroPolynomial


@dataclass(frozen=True)
class ConfigurationData:
    """Mass properties, geometry and aerodynamics of one configuration."""

    name: str
    mass_kg: float
    inertia_zz_kg_m2: float
    cg_x_m: float
    """Centre of gravity, metres aft of the nose."""
    reference_area_m2: float
    reference_length_m: float
    aero: AeroCoefficients


@dataclass(frozen=True)
class Envelope:
    """Where the model's data is claimed valid: trim and linearisation refuse anything else."""

    mach_range: tuple[float, float]
    altitude_range_m: tuple[float, float]
    alpha_limit_rad: float
    delta_e_limit_rad: float


@dataclass(frozen=True)
class VehicleData:
    """A vehicle file: configurations, envelope, atmosphere settings and calibration record."""

    name: str
    source: str
    configurations: Mapping[str, ConfigurationData]
    envelope: Envelope
    trim_mach: float
    """Mach number of the reference trim point (the paper's section 3: 5.6)."""
    trim_altitude_m: float
    """Altitude of the reference trim point (the paper's section 3: 21 km)."""
    atmosphere_model: str
    """Default atmosphere model, one of ATMOSPHERE_MODELS."""
    exponential_h0_m: float
    exponential_scale_height_m: float
    calibration_targets: str
    """The plant preset the calibrated terms reproduce (e.g. ``paper-3.2``)."""
    calibrated_terms: Mapping[str, tuple[str, ...]]
    """Which terms of which coefficient the calibration solves, e.g. ``{"c_mz": ("alpha",)}``."""
    raw: Mapping[str, Any] = field(repr=False, compare=False, default_factory=dict)

    @property
    def configuration_names(self) -> tuple[str, ...]:
        """Configuration names in file order (mode index = position + 1)."""
        return tuple(self.configurations)

    def configuration(self, name: str) -> ConfigurationData:
        """The data of one configuration.

        Raises:
            VehicleError: for an unknown name.
        """
        try:
            return self.configurations[name]
        except KeyError:
            raise VehicleError(
                f"unknown configuration {name!r}; vehicle {self.name!r} has "
                f"{', '.join(self.configurations)}"
            ) from None

    def atmosphere(self, model: str | None = None) -> Atmosphere:
        """An atmosphere instance: ``exponential`` (eq. 9, anchored to US76 at H0) or ``us76``.

        Raises:
            VehicleError: for an unknown model name.
        """
        chosen = self.atmosphere_model if model is None else model
        if chosen == "exponential":
            return ExponentialAtmosphere.anchored_to_standard(
                self.exponential_h0_m, self.exponential_scale_height_m
            )
        if chosen == "us76":
            return StandardAtmosphere1976()
        raise VehicleError(
            f"unknown atmosphere model {chosen!r}; choose one of {', '.join(ATMOSPHERE_MODELS)}"
        )

    def with_calibrated(
        self, calibrated: Mapping[str, Mapping[str, Mapping[str, float]]]
    ) -> VehicleData:
        """A copy whose calibrated terms are replaced by ``calibrated[config][coeff][term]``."""
        configurations = dict(self.configurations)
        for config_name, coefficients in calibrated.items():
            config = self.configuration(config_name)
            aero = config.aero
            for coefficient, terms in coefficients.items():
                allowed = self.calibrated_terms.get(coefficient, ())
                for term in terms:
                    if term not in allowed:
                        raise VehicleError(
                            f"{config_name}.{coefficient}.{term} is not a calibrated term"
                        )
                polynomial = replace(getattr(aero, coefficient), **dict(terms))
                aero = replace(aero, **{coefficient: polynomial})
            configurations[config_name] = replace(config, aero=aero)
        return replace(self, configurations=configurations)


def _finite(value: Any, where: str, positive: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise VehicleError(f"{where} = {quote(value)} must be a number")
    number = float(value)
    if not math.isfinite(number) or (positive and number <= 0.0):
        raise VehicleError(
            f"{where} = {quote(value)} must be finite{' and > 0' if positive else ''}"
        )
    return number


def _mapping(data: Any, where: str) -> Mapping[str, Any]:
    if not isinstance(data, Mapping):
        raise VehicleError(f"{where} must be a mapping")
    return data


def _key(data: Mapping[str, Any], key: str, where: str) -> Any:
    if key not in data:
        raise VehicleError(f"{where}: missing key {key!r}")
    return data[key]


def _range(value: Any, where: str) -> tuple[float, float]:
    if not isinstance(value, list | tuple) or len(value) != 2:
        raise VehicleError(f"{where} must be [low, high]")
    low, high = _finite(value[0], f"{where}[0]"), _finite(value[1], f"{where}[1]")
    if not low < high:
        raise VehicleError(f"{where} = {quote(value)} must have low < high")
    return low, high


def _resolve(spec: str) -> tuple[str, Path | None]:
    """Return the YAML text and path of a vehicle spec (package data name or file path)."""
    if re.fullmatch(r"[A-Za-z0-9_-]+", spec):
        resource = resources.files("fairsep_sim").joinpath("data", "vehicle", f"{spec}.yaml")
        if resource.is_file():
            return resource.read_text(encoding="utf-8"), None
    path = Path(spec)
    if path.exists():
        return read_text(path, "vehicle YAML", VehicleError), path
    raise VehicleError(f"vehicle {spec!r} is neither a packaged vehicle name nor a YAML file")


def load_vehicle(spec: str = "default") -> VehicleData:
    """Load vehicle data from package data (``data/vehicle/<spec>.yaml``) or a YAML path.

    The configuration coefficients are the hand-written (assumed) terms plus the terms in the
    generated ``calibrated:`` block; a term may appear in only one of the two.

    Raises:
        VehicleError: naming the file and the key for any missing, unknown or invalid entry.
    """
    text, path = _resolve(spec)
    where = str(path) if path is not None else f"vehicle '{spec}'"
    data = parse_yaml(text, where, VehicleError)
    try:
        return _parse(_mapping(data, where), where)
    except VehicleError as error:
        message = str(error)
        if not message.startswith(where):
            message = f"{where}: {message}"
        raise VehicleError(message) from None


def _parse(data: Mapping[str, Any], where: str) -> VehicleData:
    geometry = _mapping(_key(data, "geometry", where), "geometry")
    length_m = _finite(
        _key(geometry, "reference_length_m", "geometry"), "geometry.reference_length_m", True
    )
    diameter_m = _finite(
        _key(geometry, "reference_diameter_m", "geometry"), "geometry.reference_diameter_m", True
    )
    area_m2 = math.pi * diameter_m * diameter_m / 4.0

    atmosphere = _mapping(_key(data, "atmosphere", where), "atmosphere")
    atmosphere_model = str(_key(atmosphere, "model", "atmosphere"))
    if atmosphere_model not in ATMOSPHERE_MODELS:
        raise VehicleError(
            f"atmosphere.model = {atmosphere_model!r}; choose one of {', '.join(ATMOSPHERE_MODELS)}"
        )
    h0_m = _finite(_key(atmosphere, "h0_m", "atmosphere"), "atmosphere.h0_m")
    scale_height_m = _finite(
        _key(atmosphere, "scale_height_m", "atmosphere"), "atmosphere.scale_height_m", True
    )

    trim_point = _mapping(_key(data, "trim_point", where), "trim_point")
    trim_mach = _finite(_key(trim_point, "mach", "trim_point"), "trim_point.mach", True)
    trim_altitude_m = _finite(_key(trim_point, "altitude_m", "trim_point"), "trim_point.altitude_m")

    envelope_data = _mapping(_key(data, "envelope", where), "envelope")
    envelope = Envelope(
        mach_range=_range(_key(envelope_data, "mach", "envelope"), "envelope.mach"),
        altitude_range_m=_range(
            _key(envelope_data, "altitude_m", "envelope"), "envelope.altitude_m"
        ),
        alpha_limit_rad=math.radians(
            _finite(
                _key(envelope_data, "alpha_limit_deg", "envelope"), "envelope.alpha_limit_deg", True
            )
        ),
        delta_e_limit_rad=math.radians(
            _finite(
                _key(envelope_data, "delta_e_limit_deg", "envelope"),
                "envelope.delta_e_limit_deg",
                True,
            )
        ),
    )

    calibration = _mapping(_key(data, "calibration", where), "calibration")
    targets = str(_key(calibration, "targets", "calibration"))
    terms_data = _mapping(_key(calibration, "terms", "calibration"), "calibration.terms")
    calibrated_terms: dict[str, tuple[str, ...]] = {}
    for coefficient, names in terms_data.items():
        if coefficient not in _COEFFICIENTS:
            raise VehicleError(f"calibration.terms: unknown coefficient {coefficient!r}")
        if not isinstance(names, list) or not all(name in POLYNOMIAL_TERMS for name in names):
            raise VehicleError(f"calibration.terms.{coefficient} must list polynomial term names")
        calibrated_terms[str(coefficient)] = tuple(str(name) for name in names)

    calibrated = data.get("calibrated")
    if calibrated is None:
        raise VehicleError(
            "missing the generated 'calibrated:' block; run "
            "'tools/calibrate_vehicle.py --write' (development tool)"
        )
    calibrated = _mapping(calibrated, "calibrated")

    configurations_data = _mapping(_key(data, "configurations", where), "configurations")
    if not configurations_data:
        raise VehicleError("configurations must not be empty")
    configurations: dict[str, ConfigurationData] = {}
    for name, config_entry in configurations_data.items():
        at = f"configurations.{name}"
        config_data = _mapping(config_entry, at)
        aero_data = _mapping(_key(config_data, "aero", at), f"{at}.aero")
        generated = _mapping(_key(calibrated, name, "calibrated"), f"calibrated.{name}")
        polynomials: dict[str, AeroPolynomial] = {}
        for coefficient in _COEFFICIENTS:
            hand = dict(_mapping(aero_data.get(coefficient, {}), f"{at}.aero.{coefficient}"))
            solved = _mapping(generated.get(coefficient, {}), f"calibrated.{name}.{coefficient}")
            expected = set(calibrated_terms.get(coefficient, ()))
            if set(solved) != expected:
                raise VehicleError(
                    f"calibrated.{name}.{coefficient} has terms {sorted(solved)}, "
                    f"calibration.terms says {sorted(expected)}; rerun the calibration"
                )
            for term in solved:
                if term in hand:
                    raise VehicleError(
                        f"{at}.aero.{coefficient}.{term} is a calibrated term; remove it there"
                    )
                hand[term] = solved[term]
            polynomials[coefficient] = AeroPolynomial.from_terms(hand, f"{at}.aero.{coefficient}")
        configurations[str(name)] = ConfigurationData(
            name=str(name),
            mass_kg=_finite(_key(config_data, "mass_kg", at), f"{at}.mass_kg", True),
            inertia_zz_kg_m2=_finite(
                _key(config_data, "inertia_zz_kg_m2", at), f"{at}.inertia_zz_kg_m2", True
            ),
            cg_x_m=_finite(_key(config_data, "cg_x_m", at), f"{at}.cg_x_m"),
            reference_area_m2=area_m2,
            reference_length_m=length_m,
            aero=AeroCoefficients(
                c_d=polynomials["c_d"], c_l=polynomials["c_l"], c_mz=polynomials["c_mz"]
            ),
        )
    for name in calibrated:
        if name not in configurations:
            raise VehicleError(f"calibrated.{name}: no such configuration")

    return VehicleData(
        name=str(data.get("name", where)),
        source=str(data.get("source", "")),
        configurations=configurations,
        envelope=envelope,
        trim_mach=trim_mach,
        trim_altitude_m=trim_altitude_m,
        atmosphere_model=atmosphere_model,
        exponential_h0_m=h0_m,
        exponential_scale_height_m=scale_height_m,
        calibration_targets=targets,
        calibrated_terms=calibrated_terms,
        raw=data,
    )
