"""Elevator actuator: first-order lag, position and rate limits."""

from __future__ import annotations

import math

from fairsep_sim.core.actuator import ElevatorActuator
from fairsep_sim.core.scenario import load_scenario
from fairsep_sim.core.simulation import Simulation

ACTUATOR = ElevatorActuator(
    time_constant_s=0.02, position_limit_rad=math.radians(20.0), rate_limit_rad_s=math.radians(300)
)


def test_default_actuator_file_values() -> None:
    actuator = load_scenario("paper-3.1-linear").actuator
    assert actuator.time_constant_s == 0.02
    assert math.isclose(actuator.position_limit_rad, math.radians(20.0))
    assert math.isclose(actuator.rate_limit_rad_s, math.radians(300.0))


def test_lag_rate_and_limits() -> None:
    # Small step: plain first-order lag, rate = error / tau.
    assert math.isclose(ACTUATOR.rate(0.0, 0.001), 0.001 / 0.02)
    # Large step: rate limited.
    assert ACTUATOR.rate(0.0, 0.3) == math.radians(300.0)
    assert ACTUATOR.rate(0.0, -0.3) == -math.radians(300.0)
    # Command beyond the position limit: the target is the limit.
    assert ACTUATOR.rate(math.radians(20.0), 1.0) == 0.0


def test_actuator_inside_simulation_step_response() -> None:
    sim = Simulation(load_scenario("paper-3.1-linear"), duration_s=0.2)
    sim.reset()
    small = math.radians(0.5)  # below the rate limit: exponential approach
    outputs = [sim.step(small) for _ in range(20)]  # 20 ms = one time constant
    assert math.isclose(outputs[-1].state.delta_e_rad, small * (1 - math.exp(-1)), rel_tol=1e-6)
    sim.reset()
    big = math.radians(40.0)  # beyond the position limit, rate limited on the way
    deflections = [sim.step(big).state.delta_e_rad for _ in range(200)]
    assert math.isclose(deflections[9], math.radians(300.0) * 0.010, rel_tol=1e-9)
    assert max(deflections) <= math.radians(20.0)
    assert math.isclose(deflections[-1], math.radians(20.0), rel_tol=1e-3)
