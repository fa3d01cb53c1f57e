"""Simulation step/run API, linear state fill, closed-loop helper."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from fairsep_common.design import Check, Design, SolverInfo
from fairsep_common.feedback import SwitchingStateFeedback
from fairsep_common.phases import DEFAULT_TRIGGER_PHASE, SeparationPhase
from fairsep_common.supervisor import SwitchingSupervisor
from fairsep_common.trim_schedule import load_trim_schedule
from fairsep_sim.core.scenario import load_scenario
from fairsep_sim.core.simulation import Simulation, SimulationError, simulate_closed_loop

GAINS = (np.array([[0.2, -1.5]]), np.array([[0.08, -0.4]]))


def _design(gains: tuple[tuple[float, float], ...] = ((0.2, -1.5), (0.08, -0.4))) -> Design:
    names = ("with_fairing", "without_fairing")
    return Design(
        status="certified",
        mode_names=names,
        gains={name: np.array([k]) for name, k in zip(names, gains, strict=True)},
        P=np.eye(2),
        W=np.eye(2),
        region=None,
        decay_rate=0.0,
        u_max=None,
        theorem="1",
        formulation="test",
        plant="paper-3.2",
        state_order=("omega_z", "alpha"),
        solver=SolverInfo("test", "optimal", 0.0),
        checks=(Check("test", True, 1.0),),
        id="test",
    )


def test_step_api_and_linear_state_fill() -> None:
    sim = Simulation(load_scenario("paper-3.1-linear"), control_rate_hz=100.0, duration_s=0.05)
    assert sim.n_steps == 5
    assert sim.control_period_s == 0.01
    first = sim.reset()
    assert first.step == 0 and first.t_s == 0.0
    assert [e.phase for e in first.events] == [SeparationPhase.ARMED]
    assert first.events[0].time_since_bolt_s == -20.0
    state = first.state
    assert state.omega_z_rad_s == math.radians(1.0) and state.alpha_rad == 0.0
    # Trim condition computed from the atmosphere: Mach 5.6 at 21 km (PAPER_NOTES).
    assert math.isclose(state.speed_m_s, 1655.9, abs_tol=0.05)
    assert math.isclose(state.dynamic_pressure_pa, 103.8e3, rel_tol=1e-3)
    assert state.mach == 5.6 and state.altitude_m == 21000.0 and state.configuration == 1
    assert first.disturbance.uncertainty_shape == (0, 0)
    outputs = [sim.step(0.0) for _ in range(5)]
    assert [o.step for o in outputs] == [1, 2, 3, 4, 5]
    assert sim.done
    last = outputs[-1].state
    assert last.pitch_rad == last.flight_path_angle_rad + last.alpha_rad
    assert math.isclose(last.downrange_m, last.speed_m_s * 0.05)
    with pytest.raises(SimulationError, match="done"):
        sim.step(0.0)
    assert sim.reset().state == first.state


def test_uncertain_scenario_reports_f_and_loads() -> None:
    sim = Simulation(load_scenario("paper-3.2-linear-uncertain"), duration_s=20.2)
    result = sim.run(lambda o: 0.0)
    assert result.t_s.shape == (sim.n_steps + 1,)
    assert result.delta_e_command_rad.shape == (sim.n_steps,)
    during = (result.t_s > 20.0) & (result.t_s < 20.24)
    assert np.min(result.delta_c_mz[during]) < 0.0 < np.max(result.delta_c_mz[during])
    assert np.all(result.delta_c_mz[result.t_s < 20.0] == 0.0)
    np.testing.assert_allclose(
        result.moment_z_nm[during],
        result.dynamic_pressure_pa[during] * 0.4**2 * math.pi / 4 * 4.0 * result.delta_c_mz[during],
        rtol=1e-6,
    )
    output = sim.reset()
    assert output.disturbance.uncertainty_factor == (1.0,)
    assert output.disturbance.uncertainty_shape == (1, 1)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"control_rate_hz": 0.0}, "control_rate_hz"),
        ({"substeps": 0}, "substeps"),
        ({"duration_s": -1.0}, "duration_s"),
        ({"separation_time_s": -1.0}, "separation_time_s"),
    ],
)
def test_bad_arguments(kwargs: dict[str, float], message: str) -> None:
    with pytest.raises(SimulationError, match=message):
        Simulation(load_scenario("paper-3.1-linear"), **kwargs)  # type: ignore[arg-type]


def test_closed_loop_helper_switches_gains_at_the_phase() -> None:
    # Gains that stabilise paper-3.1 (GAINS do not: that run diverges out of the watchdog's range
    # and the supervisor holds, as the node would).
    gains = (np.array([[0.5, 1.9]]), np.array([[0.33, 0.4]]))
    scenario = load_scenario("paper-3.1-linear")
    result = simulate_closed_loop(scenario, gains, duration_s=20.5)
    k = int(np.argmax(result.t_s >= 20.0))
    state = (result.omega_z_rad_s[k], result.alpha_rad[k])
    expected = gains[1][0, 0] * state[0] + gains[1][0, 1] * state[1]
    assert result.delta_e_command_rad[k] == expected
    before = gains[0][0, 0] * result.omega_z_rad_s[k - 1] + gains[0][0, 1] * result.alpha_rad[k - 1]
    assert result.delta_e_command_rad[k - 1] == before
    assert before != 0.0 and expected != 0.0


def _node_supervisor(
    design: Design, sim: Simulation, trigger: int = DEFAULT_TRIGGER_PHASE, *, fixed: bool = False
) -> SwitchingSupervisor:
    """The supervisor exactly as the controller node builds it (node defaults, scenario trim:
    the scenario's trim schedule file as the node loads it, or with ``fixed`` / none the fixed
    per-mode trim points)."""
    if sim.scenario.trim_schedule is not None and not fixed:
        schedule = load_trim_schedule(sim.scenario.trim_schedule)
        return SwitchingSupervisor(
            law=SwitchingStateFeedback(design, None),
            operating_points=schedule.with_mode_names(design.mode_names, "test"),
            u_limit_rad=math.radians(20.0),
            trigger_phase=trigger,
        )
    x_trim, u_trim = [], []
    for point in sim.operating_points:  # as Simulation.controller_operating_points gives them
        x_trim += [0.0, float(point.alpha_rad)]
        u_trim.append(float(point.delta_e_rad))
    return SwitchingSupervisor(
        law=SwitchingStateFeedback(design, None),
        x_trim=np.asarray(x_trim, dtype=float).reshape(-1, 2),
        u_trim_rad=np.asarray(u_trim, dtype=float),
        u_limit_rad=math.radians(20.0),
        trigger_phase=trigger,
    )


class _ModePointSupervisor(SwitchingSupervisor):
    """The supervisor told no configuration: it flies the point of its gain mode."""

    @classmethod
    def of(cls, supervisor: SwitchingSupervisor) -> _ModePointSupervisor:
        supervisor.__class__ = cls
        return supervisor  # type: ignore[return-value]

    def decide(self, *arguments: Any, **options: Any) -> Any:
        options.pop("configuration", None)
        return super().decide(*arguments, **options)


def test_closed_loop_flies_the_node_supervisor_with_trim_and_saturation() -> None:
    design = _design(((-4.0, 30.0), (-1.0, 12.0)))  # saturates after the separation
    scenario = load_scenario("separation-nonlinear")
    options: dict[str, Any] = {"separation_time_s": 0.2, "duration_s": 0.6}
    result = simulate_closed_loop(scenario, design, **options)
    # The node's law, fed step by step as the node is fed, gives the same commands to the bit.
    sim = Simulation(scenario, **options)
    supervisor = _node_supervisor(design, sim)
    decisions = []

    def node(output: Any) -> float:
        for event in output.events:
            supervisor.on_separation_phase(event.phase)
        x = np.array([output.state.omega_z_rad_s, output.state.alpha_rad], dtype=float)
        decisions.append(
            supervisor.decide(
                x,
                output.step,
                output.t_s,
                mach=output.state.mach,
                dynamic_pressure_pa=output.state.dynamic_pressure_pa,
                configuration=output.state.configuration,
            )
        )
        return decisions[-1].delta_e_rad

    flown = sim.run(node)
    np.testing.assert_array_equal(result.delta_e_command_rad, flown.delta_e_command_rad)
    np.testing.assert_array_equal(result.omega_z_rad_s, flown.omega_z_rad_s)
    # Gains switched at BOLT_FIRED (t0), the trim of the airframe's configuration flown about
    # (it changes at t2), and saturation applied. The scenario flies its trim schedule: at the
    # initial condition it is the trim to 1e-15 rad.
    assert supervisor.scheduled
    k0 = int(np.argmax(result.t_s >= 0.2))
    assert [d.mode for d in decisions[k0 - 1 : k0 + 1]] == [1, 2]
    assert result.configuration[k0] == 1 and result.configuration[-1] == 2
    blind = simulate_closed_loop(  # the mode's point instead: the early trim switch at t0
        scenario,
        _ModePointSupervisor.of(_node_supervisor(design, Simulation(scenario, **options))),
        **options,
    )
    np.testing.assert_array_equal(blind.delta_e_command_rad[:k0], result.delta_e_command_rad[:k0])
    assert blind.delta_e_command_rad[k0] != result.delta_e_command_rad[k0]
    assert result.delta_e_command_rad[0] == pytest.approx(
        sim.operating_points[0].delta_e_rad, abs=1e-13
    )
    # The paper's fixed operating point (today's behaviour, kept available) flies as before.
    fixed = simulate_closed_loop(
        scenario, design, operating_points=sim.controller_trim(fixed=True), **options
    )
    fixed_given = simulate_closed_loop(
        scenario, _node_supervisor(design, Simulation(scenario, **options), fixed=True), **options
    )
    np.testing.assert_array_equal(fixed.delta_e_command_rad, fixed_given.delta_e_command_rad)
    assert fixed.delta_e_command_rad[0] == sim.operating_points[0].delta_e_rad
    assert not np.array_equal(fixed.delta_e_command_rad, result.delta_e_command_rad)
    assert any(d.saturated for d in decisions)
    assert np.max(np.abs(result.delta_e_command_rad)) == math.radians(20.0)
    # The same from a supervisor given directly, and the switch phase is the trigger phase.
    given = simulate_closed_loop(
        scenario, _node_supervisor(design, Simulation(scenario, **options)), **options
    )
    np.testing.assert_array_equal(given.delta_e_command_rad, result.delta_e_command_rad)
    late = simulate_closed_loop(scenario, design, SeparationPhase.CLEAR_OF_BODY, **options)
    k3 = int(np.argmax(result.t_s >= 0.32))
    np.testing.assert_array_equal(late.delta_e_command_rad[:k0], result.delta_e_command_rad[:k0])
    assert late.delta_e_command_rad[k3 - 1] != result.delta_e_command_rad[k3 - 1]


def test_closed_loop_rejects_bad_laws() -> None:
    scenario = load_scenario("paper-3.1-linear")
    with pytest.raises(SimulationError, match="same shape"):
        simulate_closed_loop(scenario, [np.ones((1, 2)), np.ones((1, 3))], duration_s=0.01)
    with pytest.raises(SimulationError, match=r"keyed 1\.\.N"):
        simulate_closed_loop(scenario, {1: GAINS[0], 3: GAINS[1]}, duration_s=0.01)
    sim = Simulation(scenario, duration_s=0.01)
    with pytest.raises(SimulationError, match="trigger phase"):
        simulate_closed_loop(
            scenario, _node_supervisor(_design(), sim), SeparationPhase.BOLT_FIRED, duration_s=0.01
        )


def test_nonlinear_scenario_starts_in_trim_and_separates() -> None:
    scenario = load_scenario("separation-nonlinear")
    sim = Simulation(scenario, separation_time_s=0.1, duration_s=0.6)
    op = sim.operating_point
    first = sim.reset()
    assert math.isclose(first.state.alpha_rad, op.alpha_rad)
    assert first.state.delta_e_rad == op.delta_e_rad
    assert math.isclose(first.state.mach, 5.6, rel_tol=1e-9)
    result = sim.run(lambda o: op.delta_e_rad)
    quiet = result.t_s < 0.1
    assert np.max(np.abs(result.omega_z_rad_s[quiet])) < 1e-4  # trimmed: nothing happens
    assert np.max(np.abs(result.omega_z_rad_s)) > 1e-2  # the separation kicks the vehicle
    assert result.configuration[-1] == 2
