"""The plant's RK4 step: fourth-order convergence, determinism (through Simulation)."""

from __future__ import annotations

import itertools
import math

import numpy as np

from fairsep_common.phases import SeparationPhase
from fairsep_sim.core.scenario import load_scenario
from fairsep_sim.core.simulation import Simulation


def _orders(errors: list[float]) -> list[float]:
    return [math.log2(a / b) for a, b in itertools.pairwise(errors)]


def _linear_final_state(substeps: int) -> np.ndarray:
    """Closed loop through the separation window with loads, F(t) and the switch."""
    scenario = load_scenario("paper-3.2-linear-uncertain")
    sim = Simulation(scenario, control_rate_hz=50.0, substeps=substeps, duration_s=20.4)
    out = sim.reset()
    phase = 0
    while not sim.done:
        phase = max([phase, *(e.phase for e in out.events)])
        k = (0.25, -1.2) if phase < SeparationPhase.BOLT_FIRED else (0.08, -0.3)
        out = sim.step(1e-3 * math.sin(out.t_s) + k[0] * out.state.omega_z_rad_s)
    return np.array([out.state.omega_z_rad_s, out.state.alpha_rad, out.state.delta_e_rad])


def test_simulation_substeps_converge_at_fourth_order() -> None:
    # 50 Hz control: 20 ms periods align with the 20 ms disturbance knots, the bolt pulse is
    # resolved by the substeps (8..64 per period = 2.5..0.3125 ms), and the actuator stays
    # inside its limits, so the right-hand side is smooth on every substep.
    reference = _linear_final_state(256)
    errors = [float(np.max(np.abs(_linear_final_state(n) - reference))) for n in (8, 16, 32)]
    orders = _orders(errors)
    assert all(3.5 < order < 4.5 for order in orders), (errors, orders)


def test_same_inputs_give_bit_identical_outputs() -> None:
    scenario = load_scenario("paper-3.2-linear-uncertain")
    a = Simulation(scenario, duration_s=20.3).run(lambda o: -0.3 * o.state.omega_z_rad_s)
    b = Simulation(scenario, duration_s=20.3).run(lambda o: -0.3 * o.state.omega_z_rad_s)
    for name in ("omega_z_rad_s", "alpha_rad", "delta_e_rad", "delta_c_mz", "moment_z_nm"):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name
