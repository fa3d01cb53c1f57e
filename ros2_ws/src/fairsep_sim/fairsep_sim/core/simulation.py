"""Lock-step simulation: plant + elevator actuator + separation sequence, fixed-step RK4.

The simulator node calls :class:`Simulation` (``reset`` once, then ``step`` with the elevator
command once per control period). Inside a step the command is held (zero-order hold), passes
through the first-order actuator and the augmented state [plant state, delta_e] is integrated
with ``substeps`` classical RK4 steps. Piecewise-constant inputs (configuration, F(t)) are sampled
at each substep start; the continuous disturbance histories at every RK4 stage.

Two models, both the compiled plant of :mod:`fairsep_sim.core.compiled_plant` (the one the batch
over many runs flies too):
    * ``linear``: x = [omega_z, alpha], x_dot = (A_j + D_j F E_j) x + B_j delta_e + w(t)
      (paper eqs. 10-13, section 2.4), with the separation loads mapped into
      w = [(q S L dC_mz + M_bolt) / J_z, -q S dC_L / (m V)] at the trim condition
      (:func:`load_state_rates`). Speed, altitude, Mach and q are the trim condition's; theta
      stays at its trim value (level flight, 0) and pitch = theta + alpha.
    * ``nonlinear``: eq. 8-9 corrected (readable form:
      :class:`fairsep_sim.core.longitudinal.LongitudinalModel`) from trim, the increments added to
      its coefficients and the bolt torque as an extra moment, on the exponential atmosphere.

:func:`simulate_closed_loop` flies a run ROS-free under the controller node's own law, a
:class:`fairsep_common.supervisor.SwitchingSupervisor` (gains and trim switched on the separation
phases, saturation, watchdog), fed what the node is fed.

Everything is deterministic: no wall clock, no unseeded randomness.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

from fairsep_common.design import Design
from fairsep_common.errors import FairsepError
from fairsep_common.feedback import SwitchingStateFeedback
from fairsep_common.phases import (
    CONFIGURATION_WITH_FAIRING,
    DEFAULT_TRIGGER_PHASE,
    SeparationPhase,
)
from fairsep_common.supervisor import DEFAULT_U_LIMIT_RAD, SwitchingSupervisor
from fairsep_common.trim_schedule import OperatingPoints, load_trim_schedule
from fairsep_sim.core.errors import FairsepSimError
from fairsep_sim.core.plants import LinearPlant, NonlinearPlant, plant_supports
from fairsep_sim.core.scenario import MAX_DURATION_S, Scenario
from fairsep_sim.core.separation import SeparationSequence
from fairsep_sim.core.simulation_records import (
    DisturbanceData,
    OperatingPoint,
    RunResult,
    SeparationPhaseChange,
    StepOutput,
    VehicleStateData,
)
from fairsep_sim.core.vehicle import ConfigurationData, VehicleData, load_vehicle

__all__ = [
    "DisturbanceData",
    "OperatingPoint",
    "RunResult",
    "SeparationPhaseChange",
    "Simulation",
    "SimulationError",
    "StepOutput",
    "VehicleStateData",
    "closed_loop_supervisor",
    "load_state_rates",
    "simulate_closed_loop",
]

FloatArray = npt.NDArray[np.float64]


class SimulationError(FairsepSimError):
    """A simulation was constructed with bad arguments or used wrongly."""


def load_state_rates(
    config: ConfigurationData,
    speed_m_s: float,
    dynamic_pressure_pa: float,
    *,
    delta_c_l: float,
    delta_c_mz: float,
    bolt_torque_nm: float,
) -> tuple[float, float]:
    """The separation loads' direct contribution to the short-period state's rates.

    From eq. 8 (corrected, :mod:`fairsep_sim.core.longitudinal`): the loads enter
    J_z d omega_z/dt through q S L delta_c_mz + M_bolt, and d alpha/dt = omega_z - d theta/dt
    through -q S delta_c_l / (m V) (the lift increment bends the path). delta_c_d acts on the
    speed only, which is not a state of the linear model. The same mapping is the linear plant's
    w(t) (:class:`fairsep_sim.core.plants.LinearPlant`, at its operating V and q).

    Returns:
        (d omega_z/dt [rad/s^2], d alpha/dt [rad/s]) added by the loads.
    """
    area = config.reference_area_m2
    moment_nm = dynamic_pressure_pa * area * config.reference_length_m * delta_c_mz
    omega_rate = (moment_nm + bolt_torque_nm) / config.inertia_zz_kg_m2
    alpha_rate = -dynamic_pressure_pa * area * delta_c_l / (config.mass_kg * speed_m_s)
    return omega_rate, alpha_rate


class Simulation:
    """One run of a scenario, stepped by the caller (see docs/CONTRACTS.md, fairsep_sim.core)."""

    def __init__(
        self,
        scenario: Scenario,
        control_rate_hz: float = 1000.0,
        substeps: int = 4,
        separation_time_s: float | None = None,
        duration_s: float | None = None,
        *,
        vehicle: VehicleData | None = None,
    ) -> None:
        """Set up a run.

        Args:
            scenario: a validated scenario (``scenario.load_scenario``).
            control_rate_hz: control (and output) rate; the command is held for 1/rate s.
            substeps: RK4 steps per control period (>= 1).
            separation_time_s: t0, bolt time; None = the scenario's (20 s in the shipped ones).
            duration_s: run length; None = the scenario's (40 s in the shipped ones).
            vehicle: vehicle data to fly instead of loading ``scenario.vehicle`` (a dispersed
                copy, fairsep_montecarlo.dispersions); None = load the scenario's.

        Raises:
            SimulationError: for a non-positive rate, substeps < 1, times out of range, or a
                plant the compiled plant does not fly (a nonlinear vehicle on another than the
                exponential atmosphere; a linear plant of other than 2 states, 1 input, 2 modes).
        """
        if not (math.isfinite(control_rate_hz) and control_rate_hz > 0.0):
            raise SimulationError(f"control_rate_hz must be > 0, got {control_rate_hz}")
        if isinstance(substeps, bool) or not isinstance(substeps, int) or substeps < 1:
            raise SimulationError(f"substeps must be an integer >= 1, got {substeps!r}")
        duration = scenario.duration_s if duration_s is None else float(duration_s)
        t0 = scenario.separation_time_s if separation_time_s is None else float(separation_time_s)
        if not (math.isfinite(duration) and 0.0 < duration <= MAX_DURATION_S):
            raise SimulationError(
                f"duration_s must be in (0, {MAX_DURATION_S:g}] s, got {duration}"
            )
        if not (math.isfinite(t0) and t0 >= 0.0):
            raise SimulationError(f"separation_time_s must be >= 0, got {t0}")
        self.scenario = scenario
        self.control_rate_hz = float(control_rate_hz)
        self.control_period_s = 1.0 / self.control_rate_hz
        self.substeps = substeps
        self.substep_s = self.control_period_s / substeps
        self.duration_s = duration
        self.separation_time_s = t0
        self.n_steps = math.floor(duration * self.control_rate_hz + 1e-9)
        if self.n_steps < 1:
            raise SimulationError(f"duration_s = {duration} is shorter than one control period")
        self.sequence: SeparationSequence = scenario.sequence(t0)
        self.actuator = scenario.actuator
        if vehicle is not None:
            self.vehicle = vehicle
        else:
            try:
                self.vehicle = load_vehicle(scenario.vehicle)
            except FairsepSimError as error:
                raise SimulationError(f"{scenario.source}: vehicle: {error}") from None
        self._configuration_names = self.vehicle.configuration_names
        self.plant: NonlinearPlant | LinearPlant
        """The compiled plant a step flies (its arrays are what the batch path flies)."""
        self._model: Any = None
        self._x0: FloatArray
        if scenario.model == "linear":
            assert scenario.plant is not None
            self.operating_point = self._level_flight_condition()
            self.operating_points = (self.operating_point,) * len(scenario.plant.modes)
            profile = scenario.uncertainty.build(
                scenario.plant.uncertainty_shape, self.sequence, duration
            )
            try:
                self.plant = LinearPlant(
                    scenario.plant,
                    self.vehicle,
                    self.sequence,
                    profile,
                    speed_m_s=self.operating_point.speed_m_s,
                    dynamic_pressure_pa=self.operating_point.dynamic_pressure_pa,
                    actuator=self.actuator,
                    substep_s=self.substep_s,
                    substeps=self.substeps,
                )
            except FairsepSimError as error:
                raise SimulationError(f"{scenario.source}: {error}") from None
            self.uncertainty_shape = scenario.plant.uncertainty_shape
            self._x0 = np.array(
                (scenario.initial_omega_z_rad_s, scenario.initial_alpha_rad, 0.0),
                dtype=np.float64,
            )
        else:
            self._setup_nonlinear()
            self.uncertainty_shape = (0, 0)
        self._step = 0
        self._z = self._x0.copy()
        self._last_command = 0.0

    # --- set-up -------------------------------------------------------------------------------
    def _level_flight_condition(self) -> OperatingPoint:
        condition = self.scenario.flight_condition
        air = self.vehicle.atmosphere().properties(condition.altitude_m)
        speed = condition.mach * air.speed_of_sound_m_s
        return OperatingPoint(
            alpha_rad=0.0,
            delta_e_rad=0.0,
            flight_path_angle_rad=0.0,
            speed_m_s=speed,
            altitude_m=condition.altitude_m,
            mach=condition.mach,
            dynamic_pressure_pa=0.5 * air.density_kg_m3 * speed * speed,
        )

    def _setup_nonlinear(self) -> None:
        from fairsep_sim.core import trim as trim_module  # noqa: PLC0415 (part A's module)
        from fairsep_sim.core.longitudinal import (  # noqa: PLC0415
            IDX_OMEGA_Z,
            IDX_PITCH,
            LongitudinalModel,
        )

        model = LongitudinalModel(self.vehicle, self.vehicle.atmosphere())
        if not plant_supports(model.atmosphere):
            raise SimulationError(
                f"{self.scenario.source}: vehicle {self.vehicle.name!r}: the simulator flies the "
                f"exponential atmosphere (eq. 9), not {type(model.atmosphere).__name__}"
            )
        condition = self.scenario.flight_condition
        points = []
        for name in self._configuration_names:
            try:
                points.append(trim_module.trim(model, name, condition.mach, condition.altitude_m))
            except FairsepSimError as error:
                raise SimulationError(f"{self.scenario.source}: trim {name}: {error}") from None
        self._model = model
        operating = []
        for point in points:
            trim_x = np.array(point.x, dtype=np.float64)
            operating.append(
                OperatingPoint(
                    alpha_rad=float(point.alpha_rad),
                    delta_e_rad=float(point.delta_e_rad),
                    flight_path_angle_rad=float(trim_x[1]),
                    speed_m_s=float(trim_x[0]),
                    altitude_m=float(trim_x[4]),
                    mach=float(model.mach(trim_x)),
                    dynamic_pressure_pa=float(model.dynamic_pressure(trim_x)),
                )
            )
        self.operating_points = tuple(operating)
        self.operating_point = operating[CONFIGURATION_WITH_FAIRING - 1]
        point = points[CONFIGURATION_WITH_FAIRING - 1]
        x = np.array(point.x, dtype=np.float64)
        x[IDX_OMEGA_Z] += self.scenario.initial_omega_z_rad_s
        x[IDX_PITCH] += self.scenario.initial_alpha_rad
        self._x0 = np.append(x, float(point.delta_e_rad))
        self.plant = NonlinearPlant(
            model,
            self._configuration_names,
            self.sequence,
            actuator=self.actuator,
            substep_s=self.substep_s,
            substeps=self.substeps,
        )

    # --- public API ---------------------------------------------------------------------------
    @property
    def step_index(self) -> int:
        """Index k of the current state (0 after reset)."""
        return self._step

    @property
    def initial_state(self) -> FloatArray:
        """The state z at step 0 (a copy): [omega_z, alpha, delta_e] or the nonlinear (7,)."""
        return self._x0.copy()

    @property
    def t_s(self) -> float:
        """Time of the current state, k * control_period_s."""
        return self._step * self.control_period_s

    @property
    def done(self) -> bool:
        """True when the state at t = duration has been produced (no further step allowed)."""
        return self._step >= self.n_steps

    @property
    def phase(self) -> SeparationPhase:
        """Separation phase in force at the current time."""
        return self.sequence.phase_at(self.t_s)

    def phase_changes_at_step(self, step: int) -> tuple[tuple[SeparationPhase, float], ...]:
        """(phase, start time) of the phase events reported with the state of step k.

        Step 0 reports ARMED (at t = 0) and any phase starting at or before t = 0; step k > 0 the
        phases starting in ((k - 1) T, k T], T the control period.
        """
        if step == 0:
            armed = ((SeparationPhase.ARMED, 0.0),)
            return armed + self.sequence.phase_changes_between(-math.inf, 0.0)
        return self.sequence.phase_changes_between(
            (step - 1) * self.control_period_s, step * self.control_period_s
        )

    def controller_operating_points(self) -> tuple[FloatArray, FloatArray]:
        """Per-mode operating points for the controller: rows x0_j = [0, alpha_j], and u0_j.

        What the scenario runner passes to the controller node as ``x_trim`` / ``u_trim_rad``:
        every configuration's trim (all zero for the linear scenarios).
        """
        x_trim = np.array(
            [(0.0, float(point.alpha_rad)) for point in self.operating_points], dtype=np.float64
        )
        u_trim = np.array([float(p.delta_e_rad) for p in self.operating_points], dtype=np.float64)
        return x_trim, u_trim

    def controller_trim(self, fixed: bool = False) -> OperatingPoints:
        """The operating points the controller flies on this scenario (modes named).

        The scenario's ``trim_schedule`` (the nominal schedule file: what the flight computer
        carries, also for a dispersed vehicle), or with none or ``fixed`` the fixed points of
        :meth:`controller_operating_points`.

        Raises:
            SimulationError: the schedule cannot be loaded or its modes are not the vehicle's
                configurations.
        """
        names = self._configuration_names
        if self.scenario.trim_schedule is None or fixed:
            x_trim, u_trim = self.controller_operating_points()
            return OperatingPoints.fixed(x_trim, u_trim, len(x_trim), mode_names=names)
        try:
            schedule = load_trim_schedule(self.scenario.trim_schedule)
            return schedule.with_mode_names(names, f"trim schedule {schedule.id}")
        except FairsepError as error:
            raise SimulationError(f"{self.scenario.source}: trim_schedule: {error}") from None

    def reset(self) -> StepOutput:
        """Back to t = 0; returns the state at step 0 and the ARMED event."""
        self._step = 0
        self._z = self._x0.copy()
        self._last_command = float(self._z[-1])
        changes = self.phase_changes_at_step(0)
        return self._output(tuple(self._event(phase, start) for phase, start in changes))

    def step(self, delta_e_command_rad: float) -> StepOutput:
        """Hold the command for one period, integrate, return the state at step k + 1.

        Raises:
            SimulationError: after the run is done, or for a non-finite command.
        """
        if self.done:
            raise SimulationError(f"run is done after {self.n_steps} steps; call reset()")
        command = float(delta_e_command_rad)
        if not math.isfinite(command):
            raise SimulationError(f"delta_e_command_rad must be finite, got {command}")
        t_k = self.t_s
        self._last_command = command
        self._z = self.plant.advance(self._z, t_k, command)
        self._step += 1
        changes = self.phase_changes_at_step(self._step)
        return self._output(tuple(self._event(phase, start) for phase, start in changes))

    def run(self, controller: Callable[[StepOutput], float]) -> RunResult:
        """Reset and run to the end, asking ``controller`` for each command.

        Args:
            controller: maps the current StepOutput to delta_e_command_rad.

        Returns:
            The whole run as numpy arrays.
        """
        outputs = [self.reset()]
        commands: list[float] = []
        while not self.done:
            command = float(controller(outputs[-1]))
            commands.append(command)
            outputs.append(self.step(command))
        return self._collect(outputs, commands)

    # --- outputs ------------------------------------------------------------------------------
    def _event(self, phase: SeparationPhase, t_s: float) -> SeparationPhaseChange:
        since = t_s - self.sequence.bolt_time_s
        x_m, y_m = self.sequence.timeline.relative_position_m(since) if since >= 0.0 else (0.0, 0.0)
        return SeparationPhaseChange(
            phase=int(phase),
            t_s=t_s,
            time_since_bolt_s=since,
            relative_position_x_m=x_m,
            relative_position_y_m=y_m,
        )

    def _output(self, events: tuple[SeparationPhaseChange, ...]) -> StepOutput:
        t_s = self.t_s
        configuration = self.sequence.configuration_at(t_s)
        loads = self.sequence.increments(t_s)
        z = self._z
        config = self.vehicle.configuration(self._configuration_names[configuration - 1])
        if isinstance(self.plant, LinearPlant):
            op = self.operating_point
            alpha = float(z[1])
            state = VehicleStateData(
                omega_z_rad_s=float(z[0]),
                alpha_rad=alpha,
                pitch_rad=op.flight_path_angle_rad + alpha,
                flight_path_angle_rad=op.flight_path_angle_rad,
                speed_m_s=op.speed_m_s,
                altitude_m=op.altitude_m,
                downrange_m=op.speed_m_s * math.cos(op.flight_path_angle_rad) * t_s,
                mach=op.mach,
                dynamic_pressure_pa=op.dynamic_pressure_pa,
                delta_e_rad=float(z[2]),
                configuration=configuration,
            )
            factor = self.plant.factor(t_s)
            flat = (
                tuple(float(v) for v in factor.ravel())
                if factor is not None
                else (0.0,) * (self.uncertainty_shape[0] * self.uncertainty_shape[1])
            )
        else:
            alpha_rad, mach, dynamic_pressure_pa = self.plant.flight_condition(z)
            values = z.tolist()  # the same doubles as float(z[i]), in one call
            state = VehicleStateData(
                omega_z_rad_s=values[3],
                alpha_rad=alpha_rad,
                pitch_rad=values[2],
                flight_path_angle_rad=values[1],
                speed_m_s=values[0],
                altitude_m=values[4],
                downrange_m=values[5],
                mach=mach,
                dynamic_pressure_pa=dynamic_pressure_pa,
                delta_e_rad=values[6],
                configuration=configuration,
            )
            flat = ()
        moment = (
            state.dynamic_pressure_pa
            * config.reference_area_m2
            * config.reference_length_m
            * loads.delta_c_mz
        )
        rate_omega, rate_alpha = (
            load_state_rates(
                config,
                state.speed_m_s,
                state.dynamic_pressure_pa,
                delta_c_l=loads.delta_c_l,
                delta_c_mz=loads.delta_c_mz,
                bolt_torque_nm=loads.bolt_torque_nm,
            )
            if loads.delta_c_l or loads.delta_c_mz or loads.bolt_torque_nm
            else (0.0, 0.0)
        )
        disturbance = DisturbanceData(
            delta_c_l=loads.delta_c_l,
            delta_c_d=loads.delta_c_d,
            delta_c_y=loads.delta_c_y,
            delta_c_mz=loads.delta_c_mz,
            moment_z_nm=moment,
            bolt_torque_nm=loads.bolt_torque_nm,
            uncertainty_factor=flat,
            uncertainty_shape=self.uncertainty_shape,
            state_rate_omega_z_rad_s2=rate_omega,
            state_rate_alpha_rad_s=rate_alpha,
        )
        return StepOutput(
            step=self._step, t_s=t_s, state=state, disturbance=disturbance, events=events
        )

    def _collect(self, outputs: Sequence[StepOutput], commands: Sequence[float]) -> RunResult:
        def column(name: str) -> FloatArray:
            return np.array([getattr(o.state, name) for o in outputs], dtype=np.float64)

        def load(name: str) -> FloatArray:
            return np.array([getattr(o.disturbance, name) for o in outputs], dtype=np.float64)

        t = np.array([o.t_s for o in outputs], dtype=np.float64)
        phases = np.array([int(self.sequence.phase_at(ts)) for ts in t], dtype=np.int64)
        return RunResult(
            scenario=self.scenario.name,
            t_s=t,
            omega_z_rad_s=column("omega_z_rad_s"),
            alpha_rad=column("alpha_rad"),
            pitch_rad=column("pitch_rad"),
            flight_path_angle_rad=column("flight_path_angle_rad"),
            speed_m_s=column("speed_m_s"),
            altitude_m=column("altitude_m"),
            downrange_m=column("downrange_m"),
            mach=column("mach"),
            dynamic_pressure_pa=column("dynamic_pressure_pa"),
            delta_e_rad=column("delta_e_rad"),
            delta_e_command_rad=np.array(commands, dtype=np.float64),
            configuration=np.array([o.state.configuration for o in outputs], dtype=np.int64),
            phase=phases,
            delta_c_l=load("delta_c_l"),
            delta_c_d=load("delta_c_d"),
            delta_c_y=load("delta_c_y"),
            delta_c_mz=load("delta_c_mz"),
            moment_z_nm=load("moment_z_nm"),
            bolt_torque_nm=load("bolt_torque_nm"),
            events=tuple(event for o in outputs for event in o.events),
            operating_point=self.operating_point,
        )


GainsLike = Mapping[int, npt.ArrayLike] | Sequence[npt.ArrayLike]
"""K_j per mode: a mapping keyed by the 1-based mode index, or a sequence (index 0 = mode 1)."""


def closed_loop_supervisor(
    simulation: Simulation,
    law: SwitchingSupervisor | Design | GainsLike,
    trigger_phase: int | None = None,
    u_limit_rad: float | None = DEFAULT_U_LIMIT_RAD,
    operating_points: OperatingPoints | None = None,
) -> SwitchingSupervisor:
    """The supervisor the controller node would fly on this simulation.

    A Design (or bare gains) becomes ``SwitchingSupervisor(SwitchingStateFeedback(design, None),
    ...)`` as in the controller node: the simulation's operating points
    (:meth:`Simulation.controller_trim`: the scenario's trim schedule, or fixed per-mode points;
    as the scenario runner passes them),
    saturation at ``u_limit_rad``, the trigger phase and the default watchdog limits.

    Args:
        simulation: the run to be flown (its operating points).
        law: a fresh supervisor (used as given), a certified design, or bare gains K_j (1 x 2).
        trigger_phase: first phase that selects mode 2; None = the node's default
            (DEFAULT_TRIGGER_PHASE, BOLT_FIRED = t0). Not allowed with a supervisor.
        u_limit_rad: saturation of the absolute command [rad] (the node's default), None for
            none. Ignored for a given supervisor.
        operating_points: fly these instead of the simulation's (e.g. ``controller_trim(
            fixed=True)`` for the paper's fixed operating point). Ignored for a supervisor.

    Returns:
        The supervisor.

    Raises:
        SimulationError: bad gains or limits, or a trigger phase given with a supervisor.
    """
    if isinstance(law, SwitchingSupervisor):
        if trigger_phase is not None:
            raise SimulationError("give the trigger phase to the supervisor, not here")
        return law
    if isinstance(law, Mapping) and sorted(law) != list(range(1, len(law) + 1)):
        raise SimulationError(f"gains must be keyed 1..N by mode, got {sorted(law)}")
    try:
        if isinstance(law, Design):
            feedback = SwitchingStateFeedback(law, None)  # saturation: the supervisor's
        elif isinstance(law, Mapping):
            feedback = SwitchingStateFeedback.from_gains([law[j] for j in sorted(law)])
        else:
            feedback = SwitchingStateFeedback.from_gains(law)
        points = simulation.controller_trim() if operating_points is None else operating_points
        return SwitchingSupervisor(
            law=feedback,
            operating_points=points,
            u_limit_rad=u_limit_rad,
            trigger_phase=DEFAULT_TRIGGER_PHASE if trigger_phase is None else int(trigger_phase),
        )
    except (FairsepError, ValueError) as error:  # SupervisorError is a ValueError
        raise SimulationError(f"closed loop: {error}") from None


def simulate_closed_loop(
    scenario: Scenario,
    law: SwitchingSupervisor | Design | GainsLike,
    switch_phase: int | None = None,
    *,
    u_limit_rad: float | None = DEFAULT_U_LIMIT_RAD,
    operating_points: OperatingPoints | None = None,
    **simulation_options: Any,
) -> RunResult:
    """Run a scenario ROS-free under the controller node's law (see :func:`closed_loop_supervisor`).

    Per step, as the controller node is fed: the step's separation events go to
    ``supervisor.on_separation_phase`` first, then the state x = [omega_z, alpha] to
    ``supervisor.decide`` (step counter, time stamp, no clock, the state's configuration), whose
    delta_e is the command: u = sat(u0_c + K_j z), z = [x - x0_c, xi], j = 1 before the trigger
    phase and 2 from it on, (x0_c, u0_c) the point of the airframe's configuration c, at the
    state's Mach number and dynamic pressure when a trim schedule is flown.

    Args:
        scenario: the scenario.
        law: a fresh supervisor, a design, or bare gains K_j (1 x 2) per mode.
        switch_phase: the supervisor's trigger phase; None = the node's default (BOLT_FIRED).
        u_limit_rad: saturation of the absolute command [rad], None for none.
        operating_points: fly these instead of the scenario's (see :func:`closed_loop_supervisor`).
        **simulation_options: passed to :class:`Simulation` (control_rate_hz, substeps, ...).

    Returns:
        The run's arrays.

    Raises:
        SimulationError: bad arguments (see :class:`Simulation`, :func:`closed_loop_supervisor`).
    """
    simulation = Simulation(scenario, **simulation_options)
    supervisor = closed_loop_supervisor(
        simulation, law, switch_phase, u_limit_rad, operating_points
    )

    def controller(output: StepOutput) -> float:
        for event in output.events:
            supervisor.on_separation_phase(event.phase)
        state = output.state
        x = np.array([state.omega_z_rad_s, state.alpha_rad], dtype=float)
        return supervisor.decide(
            x,
            output.step,
            output.t_s,
            mach=state.mach,
            dynamic_pressure_pa=state.dynamic_pressure_pa,
            configuration=state.configuration,
        ).delta_e_rad

    return simulation.run(controller)
