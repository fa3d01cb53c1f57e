"""The plant a run flies: the compiled models of :mod:`fairsep_sim.core.compiled_plant`, set up.

:class:`NonlinearPlant` and :class:`LinearPlant` gather a run's constants once (configuration
rows, the scalars of :data:`~fairsep_sim.core.compiled_plant.SCALARS`, the increment histories)
and step one control period with the compiled step. :class:`fairsep_sim.core.simulation.
Simulation` flies them; the batch path (:mod:`fairsep_sim.core.batch_kernel`) flies the same
arrays with the same compiled step, many runs per call.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any, Final

import numpy as np
import numpy.typing as npt

from fairsep_common.plant import SwitchedPlant
from fairsep_sim.core.actuator import ElevatorActuator
from fairsep_sim.core.atmosphere import Atmosphere, ExponentialAtmosphere
from fairsep_sim.core.compiled_plant import (
    BAD_SPEED,
    CONSTANTS_WIDTH,
    MAX_KNOTS,
    OK,
    ROW_WIDTH,
    SCALARS,
    FloatMatrix,
    advance_run,
    constants_views,
    state_flight_condition,
)
from fairsep_sim.core.errors import FairsepSimError, ModelError
from fairsep_sim.core.longitudinal import LONGITUDINAL_STATE, LongitudinalModel
from fairsep_sim.core.separation import TIME_TOLERANCE_S, IncrementHistory, SeparationSequence
from fairsep_sim.core.uncertainty import ConstantFactor, UncertaintyProfile
from fairsep_sim.core.vehicle import POLYNOMIAL_TERMS, VehicleData

__all__ = ["LINEAR_ROW", "LinearPlant", "NonlinearPlant", "plant_supports"]

FloatArray = npt.NDArray[np.float64]

LINEAR_ROW: Final = 9
"""Used width of a linear configuration row: (a11, a12, a21, a22, b1, b2, 1/J_z, -q S/(m V),
q S L); the row is zero-padded to ROW_WIDTH."""


_NONLINEAR_SIZE: Final = len(LONGITUDINAL_STATE) + 1
"""Size of the nonlinear plant's augmented state [the LONGITUDINAL_STATE, delta_e]."""


def plant_supports(atmosphere: Atmosphere) -> bool:
    """True if the compiled nonlinear plant covers this atmosphere (the exponential law, eq. 9)."""
    return isinstance(atmosphere, ExponentialAtmosphere)


class _PlantArrays:
    """The per-run arrays both plants carry: separation loads, actuator and timing."""

    configurations: FloatArray
    """(2, ROW_WIDTH): the configuration rows of modes 1 and 2."""
    scalars: FloatArray
    """(len(SCALARS),): the run's scalars in SCALARS order."""
    knots: FloatMatrix
    """(3, MAX_KNOTS): knot offsets of the C_L, C_D, C_mz histories, zero-padded."""
    shapes: FloatMatrix
    """(3, MAX_KNOTS): their normalised shapes."""
    peaks: FloatArray
    """(3,): their peaks."""

    def __init__(
        self,
        sequence: SeparationSequence,
        actuator: ElevatorActuator,
        substep_s: float,
        substeps: int,
    ) -> None:
        self.substeps = int(substeps)
        disturbance = sequence.disturbance
        scalars = {
            "substep_s": substep_s,
            "time_constant_s": actuator.time_constant_s,
            "position_limit_rad": actuator.position_limit_rad,
            "rate_limit_rad_s": actuator.rate_limit_rad_s,
            "switch_time_s": sequence.switch_time_s,
            "bolt_time_s": sequence.bolt_time_s,
            "window_end_s": sequence.bolt_time_s,
            "bolt_duration_s": 1.0,
            "tolerance_s": TIME_TOLERANCE_S,
        }
        histories: tuple[IncrementHistory, ...] = ()
        if disturbance is not None:
            scalars["has_disturbance"] = 1.0
            scalars["window_end_s"] = sequence.bolt_time_s + disturbance.end_offset_s
            scalars["bolt_peak_nm"] = disturbance.bolt_torque_peak_nm
            scalars["bolt_duration_s"] = disturbance.bolt_pulse_duration_s
            histories = (disturbance.c_l, disturbance.c_d, disturbance.c_mz)
        self._named = scalars
        longest = max((len(h.knot_offsets_s) for h in histories), default=2)
        if longest > MAX_KNOTS:
            raise ModelError(
                f"an increment history has {longest} knots; the compiled plant takes at most "
                f"{MAX_KNOTS}"
            )
        self.constants = np.zeros(CONSTANTS_WIDTH, dtype=np.float64)
        """(CONSTANTS_WIDTH,): the run's constants in one vector, what a step reads besides the
        configuration rows; :attr:`scalars`, :attr:`knots`, :attr:`shapes` and :attr:`peaks` are
        views of it."""
        self.scalars, self.knots, self.shapes, self.peaks, self._counts = constants_views(
            self.constants
        )
        self._counts[:] = 2.0
        for row, history in enumerate(histories):
            count = len(history.knot_offsets_s)
            self.knots[row, :count] = history.knot_offsets_s
            self.shapes[row, :count] = history.shape
            self._counts[row] = count
            self.peaks[row] = history.peak
        self._set_scalars()

    @property
    def counts(self) -> npt.NDArray[np.int64]:
        """(3,): the C_L, C_D, C_mz histories' numbers of knots (a new array)."""
        return self._counts.astype(np.int64)

    def _set_scalars(self, **values: float) -> None:
        """Write the named scalars (and any given here) into :attr:`scalars`."""
        self._named.update(values)
        for index, name in enumerate(SCALARS):
            self.scalars[index] = self._named.get(name, 0.0)


def _bind(compiled: Any, *args: Any) -> Callable[..., Any]:
    """A compiled function for these arguments' types, as its machine-code entry point.

    Calls it once (compiling, or loading numba's cache), then returns the compiled entry
    itself: a step then skips the dispatcher's type resolution. Every later call must pass the
    same types (float64 C-contiguous arrays, bools, floats, ints; :func:`_state` makes the one
    array a caller gives so).
    """
    compiled(*args)
    key = tuple(compiled.typeof_pyval(value) for value in args)
    entry: Callable[..., Any] = compiled.overloads[key].entry_point
    return entry


_FLOAT64: Final = np.dtype(np.float64)


def _state(z: FloatArray, size: int) -> FloatArray:
    """z as the compiled step takes it: float64, 1-d, C-contiguous, ``size`` long.

    Raises:
        ModelError: for a state of another length.
    """
    if (
        z.__class__ is np.ndarray
        and z.dtype is _FLOAT64
        and z.shape == (size,)
        and z.flags.c_contiguous
    ):
        return z
    state = np.ascontiguousarray(z, dtype=np.float64)
    if state.shape != (size,):
        raise ModelError(f"the state has shape {state.shape}; expected ({size},)")
    return state


class NonlinearPlant(_PlantArrays):
    """The nonlinear plant plus actuator over one control period, compiled.

    The compile (or the load of numba's on-disk cache) happens in the constructor, before
    step 0.
    """

    def __init__(
        self,
        model: LongitudinalModel,
        configuration_names: Sequence[str],
        sequence: SeparationSequence,
        *,
        actuator: ElevatorActuator,
        substep_s: float,
        substeps: int,
    ) -> None:
        """Resolve every constant of the right-hand side once, then compile.

        Args:
            model: the readable model; its vehicle and atmosphere are read here, never per step.
            configuration_names: the vehicle's configuration names, index j - 1 = configuration j.
            sequence: the separation sequence (switch time, bolt time, disturbance).
            actuator: the elevator actuator.
            substep_s: RK4 step h (s).
            substeps: RK4 steps per control period (>= 1).

        Raises:
            ModelError: for an atmosphere the plant does not cover (see :func:`plant_supports`)
                or a vehicle with other than two configurations.
        """
        atmosphere = model.atmosphere
        if not isinstance(atmosphere, ExponentialAtmosphere):
            raise ModelError(
                f"the compiled plant covers the exponential atmosphere only, not "
                f"{type(atmosphere).__name__}"
            )
        if len(configuration_names) != 2:
            raise ModelError(
                f"the compiled plant flies two configurations, got {len(configuration_names)}"
            )
        super().__init__(sequence, actuator, substep_s, substeps)
        self.model = model
        self.configurations = np.array(
            [_configuration_row(model, name) for name in configuration_names], dtype=np.float64
        )
        lowest_m, highest_m = atmosphere.altitude_range_m
        self._set_scalars(
            rho0_kg_m3=atmosphere.rho0_kg_m3,
            h0_m=atmosphere.h0_m,
            scale_height_m=atmosphere.scale_height_m,
            speed_of_sound_m_s=atmosphere.properties(atmosphere.h0_m).speed_of_sound_m_s,
            lowest_altitude_m=lowest_m,
            highest_altitude_m=highest_m,
        )
        probe = np.zeros(_NONLINEAR_SIZE, dtype=np.float64)
        probe[0] = 1.0  # V > 0; the rest need not be a flight condition
        probe[4] = atmosphere.h0_m
        out = np.empty(_NONLINEAR_SIZE, dtype=np.float64)
        # Compile (or load the cached machine code) now, not on the first step.
        self._compiled_step = _bind(
            advance_run,
            False,
            probe,
            0.0,
            0.0,
            self.substeps,
            self.configurations,
            self.constants,
            out,
        )
        self._compiled_condition = _bind(state_flight_condition, probe, self.constants)

    def advance(self, z: FloatArray, t_k_s: float, command_rad: float) -> FloatArray:
        """The augmented state one control period after t_k_s under a held command.

        Args:
            z: augmented state (7,) at t_k_s, float64.
            t_k_s: time of z (s).
            command_rad: elevator command held over the period (rad, finite).

        Returns:
            A new (7,) array.

        Raises:
            ModelError: if a stage leaves the model's domain, with the readable model's message.
        """
        out = np.empty(_NONLINEAR_SIZE, dtype=np.float64)
        status = self._compiled_step(
            False,
            _state(z, _NONLINEAR_SIZE),
            t_k_s,
            command_rad,
            self.substeps,
            self.configurations,
            self.constants,
            out,
        )
        if status != OK:
            raise self.error(status, float(out[0]))
        return out

    def flight_condition(self, z: FloatArray) -> tuple[float, float, float]:
        """(alpha rad, Mach, q Pa) of the augmented state z (7,), compiled: the bits of
        :meth:`LongitudinalModel.flight_condition` on ``z[:6]``.

        Raises:
            ModelError: where that raises (speed not finite and > 0, altitude outside the
                atmosphere), with its message.
        """
        status, alpha_rad, mach, q_pa = self._compiled_condition(
            _state(z, _NONLINEAR_SIZE), self.constants
        )
        if status != OK:
            return self.model.flight_condition(np.asarray(z, dtype=np.float64)[:6])  # raises
        return alpha_rad, mach, q_pa

    def error(self, status: int, value: float) -> ModelError:
        """The ModelError of a failed status, with :meth:`LongitudinalModel.derivatives`' text."""
        if status == BAD_SPEED:
            return ModelError(f"speed_m_s = {value!r} must be finite and > 0")
        try:
            self.model.atmosphere.properties(value)
        except FairsepSimError as error:
            return ModelError(str(error))
        return ModelError(f"altitude_m = {value!r} is outside the atmosphere")


def _configuration_row(model: LongitudinalModel, name: str) -> list[float]:
    """m, J_z, S, L, then the C_D, C_L, C_mz coefficients in POLYNOMIAL_TERMS order."""
    config = model.configuration(name)
    aero = config.aero
    row = [
        config.mass_kg,
        config.inertia_zz_kg_m2,
        config.reference_area_m2,
        config.reference_length_m,
    ]
    for polynomial in (aero.c_d, aero.c_l, aero.c_mz):
        row.extend(float(getattr(polynomial, term)) for term in POLYNOMIAL_TERMS)
    assert len(row) == ROW_WIDTH
    return row


class LinearPlant(_PlantArrays):
    """The linear switched plant plus actuator over one control period, compiled.

    A constant F (none, constant, vertex) flies whole periods in one call, with the rows of
    :attr:`configurations`; a time-varying F one substep per call, with the rows of F at the
    substep's start.
    """

    def __init__(
        self,
        plant: SwitchedPlant,
        vehicle: VehicleData,
        sequence: SeparationSequence,
        profile: UncertaintyProfile | None,
        *,
        speed_m_s: float,
        dynamic_pressure_pa: float,
        actuator: ElevatorActuator,
        substep_s: float,
        substeps: int,
    ) -> None:
        """Gather the mode matrices and the load scales at the operating point.

        Args:
            plant: the switched plant (2 states [omega_z, alpha], 1 input, 2 modes).
            vehicle: the vehicle whose configuration j - 1 is mode j (J_z, m, S, L).
            sequence: the separation sequence (switch time, bolt time, disturbance).
            profile: F(t), or None for no uncertainty.
            speed_m_s: operating speed V (s).
            dynamic_pressure_pa: operating dynamic pressure q (Pa).
            actuator: the elevator actuator.
            substep_s: RK4 step h (s).
            substeps: RK4 steps per control period (>= 1).

        Raises:
            ModelError: for a plant of other than 2 states, 1 input and 2 modes, or a vehicle
                with fewer configurations than modes.
        """
        if plant.n_states != 2 or plant.n_inputs != 1 or len(plant.modes) != 2:
            raise ModelError("the linear plant flies 2-state, 1-input plants of two modes")
        names = vehicle.configuration_names
        if len(names) < len(plant.modes):
            raise ModelError(
                f"vehicle {vehicle.name!r} has {len(names)} configurations, plant "
                f"{plant.name!r} {len(plant.modes)} modes"
            )
        super().__init__(sequence, actuator, substep_s, substeps)
        self.plant = plant
        self.profile = profile
        self._sequence = sequence
        self._substep_s = float(substep_s)
        self._loads: dict[int, tuple[float, float, float]] = {}
        for j in (1, 2):
            config = vehicle.configuration(names[j - 1])
            area, length = config.reference_area_m2, config.reference_length_m
            # omega_z_dot += (q S L dC_mz + M_bolt) / J_z ; alpha_dot += -q S dC_L / (m V)
            self._loads[j] = (
                1.0 / config.inertia_zz_kg_m2,
                -dynamic_pressure_pa * area / (config.mass_kg * speed_m_s),
                dynamic_pressure_pa * area * length,
            )
        self._rows: dict[tuple[int, bytes], FloatArray] = {}
        self._pairs: dict[tuple[int, bytes], FloatArray] = {}
        self.constant_factor = profile is None or isinstance(profile, ConstantFactor)
        """True if F does not change with time (whole periods per call)."""
        factor = self.factor(0.0)
        self.configurations = np.array([self._row(1, factor), self._row(2, factor)])
        self._compiled_step = _bind(  # compile (or load the cached machine code) now
            advance_run,
            True,
            np.zeros(3),
            0.0,
            0.0,
            1,
            self.configurations,
            self.constants,
            np.empty(3),
        )

    def factor(self, t_s: float) -> FloatArray | None:
        """F at t_s (None: no uncertainty)."""
        return None if self.profile is None else self.profile.factor(t_s)

    def _row(self, mode_index: int, factor: FloatArray | None) -> FloatArray:
        """(a11, a12, a21, a22, b1, b2, 1/J_z, -q S/(m V), q S L) of mode j at F, padded."""
        key = (mode_index, b"" if factor is None else factor.tobytes())
        row = self._rows.get(key)
        if row is None:
            mode = self.plant.mode(mode_index)
            a = mode.state_matrix(factor)
            row = np.zeros(ROW_WIDTH, dtype=np.float64)
            row[:LINEAR_ROW] = (
                float(a[0, 0]),
                float(a[0, 1]),
                float(a[1, 0]),
                float(a[1, 1]),
                float(mode.B[0, 0]),
                float(mode.B[1, 0]),
                *self._loads[mode_index],
            )
            self._rows[key] = row
        return row

    def _pair(self, mode_index: int, factor: FloatArray | None) -> FloatArray:
        """Mode j's row at F twice: one substep in that mode whatever the switch time."""
        key = (mode_index, b"" if factor is None else factor.tobytes())
        pair = self._pairs.get(key)
        if pair is None:
            row = self._row(mode_index, factor)
            pair = np.array([row, row])
            self._pairs[key] = pair
        return pair

    def _call(
        self, z: FloatArray, t_k_s: float, command_rad: float, rows: FloatArray, substeps: int
    ) -> FloatArray:
        out = np.empty(3, dtype=np.float64)
        self._compiled_step(True, z, t_k_s, command_rad, substeps, rows, self.constants, out)
        return out

    def advance(self, z: FloatArray, t_k_s: float, command_rad: float) -> FloatArray:
        """The state [omega_z, alpha, delta_e] one control period after t_k_s (a new array)."""
        z = _state(z, 3)
        if self.constant_factor:
            return self._call(z, t_k_s, command_rad, self.configurations, self.substeps)
        h = self._substep_s
        for i in range(self.substeps):
            t_a = t_k_s + i * h
            pair = self._pair(self._sequence.configuration_at(t_a), self.factor(t_a))
            z = self._call(z, t_a, command_rad, pair, 1)
        return z
