"""The compiled plant against its readable forms: LongitudinalModel and the switched plant."""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Callable

import numpy as np
import pytest

from fairsep_sim.core.compiled_plant import (
    OK,
    SCALARS,
    actuator_of,
    air_of,
    nonlinear_rates,
    separation_loads,
)
from fairsep_sim.core.errors import ModelError
from fairsep_sim.core.longitudinal import NO_INCREMENTS, AeroIncrements
from fairsep_sim.core.plants import LinearPlant, NonlinearPlant
from fairsep_sim.core.scenario import UncertaintySpec, load_scenario
from fairsep_sim.core.simulation import Simulation, SimulationError, StepOutput
from fairsep_sim.core.vehicle import load_vehicle

SCENARIO = "separation-nonlinear"
LINEAR = "paper-3.2-linear-uncertain"
FloatArray = np.ndarray
LOAD_SCALARS = ("bolt_time_s", "window_end_s", "bolt_peak_nm", "bolt_duration_s", "has_disturbance")
"""The scalars that close a ``loads`` tuple (compiled_plant.separation_loads), in its order."""


def _simulation(**options: float) -> Simulation:
    return Simulation(load_scenario(SCENARIO), **options)  # type: ignore[arg-type]


def _nonlinear(sim: Simulation) -> NonlinearPlant:
    plant = sim.plant
    assert isinstance(plant, NonlinearPlant)
    return plant


def _rk4(
    f: Callable[[float, FloatArray], FloatArray], t_s: float, x: FloatArray, h: float
) -> FloatArray:
    """The classical RK4 step, readable: the schedule the compiled step must follow."""
    half = 0.5 * h
    k1 = f(t_s, x)
    k2 = f(t_s + half, x + half * k1)
    k3 = f(t_s + half, x + half * k2)
    k4 = f(t_s + h, x + h * k3)
    result: FloatArray = x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    return result


def _readable_nonlinear_advance(
    sim: Simulation, z: FloatArray, t_k: float, command: float
) -> FloatArray:
    """One period: RK4 substeps over LongitudinalModel.derivatives and ElevatorActuator.rate."""
    model = _nonlinear(sim).model
    sequence = sim.sequence
    disturbance = sequence.disturbance
    assert disturbance is not None
    bolt_s = sequence.bolt_time_s
    window_end_s = bolt_s + disturbance.end_offset_s
    names = sim.vehicle.configuration_names
    h = sim.substep_s
    for i in range(sim.substeps):
        t_a = t_k + i * h
        name = names[sequence.configuration_at(t_a) - 1]

        def f(t: float, state: FloatArray, _name: str = name) -> FloatArray:
            increments, bolt_torque_nm = NO_INCREMENTS, 0.0
            if bolt_s < t < window_end_s:
                loads = disturbance.values(t - bolt_s)
                increments = AeroIncrements(loads.delta_c_l, loads.delta_c_d, loads.delta_c_mz)
                bolt_torque_nm = loads.bolt_torque_nm
            out = np.empty(7)
            out[:6] = model.derivatives(
                state[:6], float(state[6]), _name, increments, bolt_torque_nm
            )
            out[6] = sim.actuator.rate(float(state[6]), command)
            return out

        z = _rk4(f, t_a, z, h)
        z[6] = sim.actuator.clip_position(float(z[6]))
    return z


def _nonlinear_state(out: StepOutput) -> FloatArray:
    s = out.state
    return np.array(
        (
            s.speed_m_s,
            s.flight_path_angle_rad,
            s.pitch_rad,
            s.omega_z_rad_s,
            s.altitude_m,
            s.downrange_m,
            s.delta_e_rad,
        )
    )


def test_the_shipped_scenarios_fly_the_compiled_plants() -> None:
    assert isinstance(_simulation(duration_s=0.01).plant, NonlinearPlant)
    assert isinstance(Simulation(load_scenario(LINEAR), duration_s=0.01).plant, LinearPlant)


def test_a_vehicle_on_another_atmosphere_is_refused() -> None:
    scenario = load_scenario(SCENARIO)
    vehicle = dataclasses.replace(load_vehicle(scenario.vehicle), atmosphere_model="us76")
    with pytest.raises(SimulationError, match="exponential atmosphere"):
        Simulation(scenario, duration_s=0.01, vehicle=vehicle)


def _compiled_rates(
    plant: NonlinearPlant, t_s: float, z: FloatArray, configuration: int, command: float
) -> FloatArray:
    """compiled_plant.separation_loads then nonlinear_rates, called from Python."""
    knots, shapes = plant.knots, plant.shapes
    loads = (
        *(tuple(row) for row in knots),
        *(tuple(row) for row in shapes),
        tuple(int(n) for n in plant.counts),
        tuple(plant.peaks),
        *(float(plant.scalars[SCALARS.index(name)]) for name in LOAD_SCALARS),
    )
    dcl, dcd, dcmz, bolt_nm = separation_loads(t_s, loads)
    speed, gamma, pitch, omega, altitude, _, delta = (float(v) for v in z)
    status, *rates = nonlinear_rates(
        speed,
        gamma,
        pitch,
        omega,
        altitude,
        delta,
        command,
        dcl,
        dcd,
        dcmz,
        bolt_nm,
        tuple(plant.configurations[configuration - 1]),
        air_of(plant.scalars),
        actuator_of(plant.scalars),
    )
    assert status == OK
    return np.array(rates)


def test_rates_agree_with_the_readable_model_on_random_states() -> None:
    # Random states over the model's sanity envelope (test_longitudinal.py), both
    # configurations, with and without the separation loads (times inside and outside the
    # disturbance window), commands inside and beyond the position limit.
    sim = _simulation(duration_s=0.01)
    plant = _nonlinear(sim)
    model = plant.model
    names = sim.vehicle.configuration_names
    disturbance = sim.sequence.disturbance
    assert disturbance is not None
    bolt_s = sim.sequence.bolt_time_s
    rng = np.random.default_rng(20221)
    inside_count = 0
    for _ in range(2000):
        z = np.array(
            (
                rng.uniform(1200.0, 2400.0),
                rng.uniform(-0.2, 0.2),
                rng.uniform(-0.3, 0.3),
                rng.uniform(-0.5, 0.5),
                rng.uniform(15e3, 40e3),
                rng.uniform(0.0, 1e5),
                rng.uniform(-0.35, 0.35),
            )
        )
        t_s = bolt_s + rng.uniform(-0.05, 0.3)
        configuration = int(rng.integers(1, 3))
        command = rng.uniform(-0.5, 0.5)
        loads = sim.sequence.increments(t_s)
        inside = bolt_s < t_s < bolt_s + disturbance.end_offset_s
        inside_count += inside
        increments = AeroIncrements(loads.delta_c_l, loads.delta_c_d, loads.delta_c_mz)
        expected = np.empty(7)
        expected[:6] = model.derivatives(
            z[:6],
            float(z[6]),
            names[configuration - 1],
            increments if inside else AeroIncrements(),
            loads.bolt_torque_nm if inside else 0.0,
        )
        expected[6] = sim.actuator.rate(float(z[6]), command)
        got = _compiled_rates(plant, t_s, z, configuration, command)
        np.testing.assert_allclose(got, expected, rtol=1e-12, atol=0.0)
    assert 0 < inside_count < 2000


def test_a_run_through_the_separation_is_bit_identical_to_the_readable_model() -> None:
    # Separation at 0.1 s: the bolt pulse, every increment knot, the configuration switch and a
    # command that saturates the actuator's rate, all within 0.5 s.
    sim = _simulation(separation_time_s=0.1, duration_s=0.5)
    out = sim.reset()
    z = _nonlinear_state(out)
    compiled, readable = [], []
    while not sim.done:
        command = 0.3 * math.sin(40.0 * out.t_s) - 2.0 * out.state.omega_z_rad_s
        z = _readable_nonlinear_advance(sim, z, out.t_s, command)
        out = sim.step(command)
        compiled.append(_nonlinear_state(out))
        readable.append(z)
    assert np.array_equal(np.array(compiled), np.array(readable))
    assert np.max(np.abs(np.diff(np.array(compiled)[:, 6]))) == pytest.approx(
        math.radians(300.0) * 1e-3, rel=1e-9
    )  # the rate limit was reached


def test_two_compiled_runs_are_bit_identical() -> None:
    def fly() -> FloatArray:
        sim = _simulation(separation_time_s=0.1, duration_s=0.3)
        out = sim.reset()
        rows = []
        while not sim.done:
            out = sim.step(0.01 - 0.5 * out.state.omega_z_rad_s)
            rows.append(_nonlinear_state(out))
        return np.array(rows)

    assert np.array_equal(fly(), fly())


def test_the_plant_raises_the_readable_models_errors() -> None:
    plant = _nonlinear(_simulation(duration_s=0.01))
    z = np.array((1650.0, 0.0, 0.02, 0.0, 21e3, 0.0, 0.0))
    bad_speed = z.copy()
    bad_speed[0] = -1.0
    with pytest.raises(ModelError, match="speed_m_s"):
        plant.advance(bad_speed, 0.0, 0.0)
    for altitude_m in (-6e3, 2e5, math.nan):
        high = z.copy()
        high[4] = altitude_m
        with pytest.raises(ModelError, match="altitude_m"):
            plant.advance(high, 0.0, 0.0)


def test_the_compiled_flight_condition_is_the_readable_models_bit_for_bit() -> None:
    plant = _nonlinear(_simulation(duration_s=0.01))
    rng = np.random.default_rng(7)
    for _ in range(500):
        z = np.array(
            (
                rng.uniform(1200.0, 2400.0),
                rng.uniform(-0.2, 0.2),
                rng.uniform(-0.3, 0.3),
                rng.uniform(-0.5, 0.5),
                rng.uniform(15e3, 30e3),
                rng.uniform(0.0, 1e5),
                rng.uniform(-0.3, 0.3),
            )
        )
        assert plant.flight_condition(z) == plant.model.flight_condition(z[:6])
    z = np.array((1650.0, 0.0, 0.02, 0.0, 21e3, 0.0, 0.0))
    for index, value, match in (
        (0, 0.0, "speed_m_s"),
        (4, 2e5, "altitude_m"),
        (4, math.nan, "altitude_m"),
    ):
        bad = z.copy()
        bad[index] = value
        with pytest.raises(ModelError, match=match) as compiled:
            plant.flight_condition(bad)
        with pytest.raises(ModelError) as readable:
            plant.model.flight_condition(bad[:6])
        assert str(compiled.value) == str(readable.value)


def test_a_state_of_another_layout_steps_the_same_and_a_wrong_length_is_refused() -> None:
    # The plant steps through the compiled entry bound to float64 C-contiguous arrays: any
    # other layout of the same numbers gives the same bits, a state of another length an error.
    plant = _nonlinear(_simulation(duration_s=0.01))
    z = np.array((1650.0, 0.0, 0.02, 0.0, 21e3, 0.0, 0.0))
    expected = plant.advance(z, 20.05, 0.01)
    strided = np.zeros((7, 2))
    strided[:, 0] = z
    for same in (strided[:, 0], z.astype(np.longdouble), list(z)):
        assert np.array_equal(plant.advance(same, 20.05, 0.01), expected)  # type: ignore[arg-type]
    assert not np.array_equal(expected, z)
    with pytest.raises(ModelError, match=r"shape \(6,\)"):
        plant.advance(z[:6], 20.05, 0.01)
    linear = Simulation(load_scenario(LINEAR), duration_s=0.01).plant
    with pytest.raises(ModelError, match=r"shape \(7,\)"):
        linear.advance(z, 0.0, 0.0)


def test_the_constants_vector_holds_the_histories_the_batch_reads() -> None:
    plant = _nonlinear(_simulation(duration_s=0.01))
    disturbance = _simulation(duration_s=0.01).sequence.disturbance
    assert disturbance is not None
    for row, history in enumerate((disturbance.c_l, disturbance.c_d, disturbance.c_mz)):
        count = len(history.knot_offsets_s)
        assert plant.counts[row] == count
        assert tuple(plant.knots[row, :count]) == history.knot_offsets_s
        assert tuple(plant.shapes[row, :count]) == history.shape
        assert plant.peaks[row] == history.peak
    assert plant.counts.dtype == np.int64
    for view in (plant.scalars, plant.knots, plant.shapes, plant.peaks):
        assert np.shares_memory(view, plant.constants)
    bolt = SCALARS.index("bolt_time_s")
    assert plant.scalars[bolt] == plant.constants[bolt] == 20.0


def _readable_linear_rates(
    sim: Simulation, t_s: float, x: FloatArray, *, j: int, factor: FloatArray | None, command: float
) -> FloatArray:
    """[(A_j + D_j F E_j) x + B_j delta_e + w(t), actuator rate], w from the loads at (V, q)."""
    plant = sim.scenario.plant
    assert plant is not None
    mode = plant.mode(j)
    config = sim.vehicle.configuration(sim.vehicle.configuration_names[j - 1])
    sequence = sim.sequence
    disturbance = sequence.disturbance
    assert disturbance is not None
    since_s = t_s - sequence.bolt_time_s
    w = np.zeros(2)
    if 0.0 < since_s < disturbance.end_offset_s:
        q_s = sim.operating_point.dynamic_pressure_pa * config.reference_area_m2
        moment_nm = q_s * config.reference_length_m * disturbance.c_mz.value(since_s)
        w[0] = (moment_nm + disturbance.bolt_torque_nm(since_s)) / config.inertia_zz_kg_m2
        w[1] = (
            -q_s * disturbance.c_l.value(since_s) / (config.mass_kg * sim.operating_point.speed_m_s)
        )
    out = np.empty(3)
    out[:2] = mode.state_matrix(factor) @ x[:2] + mode.B[:, 0] * x[2] + w
    out[2] = sim.actuator.rate(float(x[2]), command)
    return out


def _readable_linear_run(
    sim: Simulation, controller: Callable[[float, FloatArray], float]
) -> FloatArray:
    """RK4 substeps over :func:`_readable_linear_rates`, F and the mode sampled per substep."""
    plant = sim.scenario.plant
    assert plant is not None
    profile = sim.scenario.uncertainty.build(plant.uncertainty_shape, sim.sequence, sim.duration_s)
    h = sim.substep_s
    z = sim.initial_state
    rows = [z]
    for k in range(sim.n_steps):
        t_k = k * sim.control_period_s
        command = controller(t_k, z)
        for i in range(sim.substeps):
            t_a = t_k + i * h
            j = sim.sequence.configuration_at(t_a)
            factor = None if profile is None else profile.factor(t_a)
            z = _rk4(
                functools.partial(_readable_linear_rates, sim, j=j, factor=factor, command=command),
                t_a,
                z,
                h,
            )
            z[2] = sim.actuator.clip_position(float(z[2]))
        rows.append(z)
    return np.array(rows)


@pytest.mark.parametrize("profile", ["constant", "random"])
def test_the_linear_plant_is_the_switched_plant_with_loads_and_actuator(profile: str) -> None:
    # Through the separation (loads, bolt pulse, the switch at the push-off) with a command that
    # saturates the actuator's rate; F = I or a random F redrawn every 20 ms.
    scenario = load_scenario(LINEAR)
    if profile == "random":
        spec = UncertaintySpec(profile="random", seed=5, hold_time_s=0.02)
        scenario = dataclasses.replace(scenario, uncertainty=spec)
    sim = Simulation(scenario, separation_time_s=0.1, duration_s=0.6, control_rate_hz=500.0)

    def controller(t_s: float, z: FloatArray) -> float:
        return 0.3 * math.sin(40.0 * t_s) - 0.5 * float(z[0])

    readable = _readable_linear_run(sim, controller)
    out = sim.reset()
    compiled = [sim.initial_state]
    while not sim.done:
        state = out.state
        out = sim.step(controller(out.t_s, np.array((state.omega_z_rad_s, state.alpha_rad))))
        compiled.append(
            np.array((out.state.omega_z_rad_s, out.state.alpha_rad, out.state.delta_e_rad))
        )
    np.testing.assert_allclose(np.array(compiled), readable, rtol=1e-12, atol=1e-15)
    assert np.max(np.abs(np.diff(readable[:, 2]))) == pytest.approx(
        math.radians(300.0) * 2e-3, rel=1e-9
    )  # the rate limit was reached
