"""The linear switched plant flown for N runs at once in numpy (Monte Carlo over F(t)).

Same model, actuator, separation loads, time grid and RK4 substeps as
:class:`fairsep_sim.core.simulation.Simulation` on a linear scenario, under the controller
node's law as :func:`fairsep_sim.core.simulation.simulate_closed_loop` flies it: one
:class:`fairsep_common.supervisor.SwitchingSupervisor` fed each step's separation events, then
deciding every run's command with :meth:`~fairsep_common.supervisor.SwitchingSupervisor.
decide_batch` (u = sat(u0_j + K_j (x - x0_j)) per run, hold on a rejected state). The runs differ
only in their uncertainty factor F(t), given as a per-run table on a common hold grid (and,
optionally, their initial state). Agreement with single runs is tested to the last bit
(fairsep_sim/test/test_simulation.py).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from fairsep_common.design import Design
from fairsep_common.supervisor import DEFAULT_U_LIMIT_RAD, SwitchingSupervisor
from fairsep_sim.core.scenario import Scenario
from fairsep_sim.core.simulation import (
    GainsLike,
    Simulation,
    SimulationError,
    closed_loop_supervisor,
)
from fairsep_sim.core.uncertainty import RandomPiecewiseConstantFactor

__all__ = ["BatchRunResult", "FactorTable", "LinearBatchSimulation"]

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True)
class FactorTable:
    """Per-run piecewise-constant F: ``values[n, k]`` holds on [k h, (k + 1) h), last one after.

    Attributes:
        values: (N, n_intervals, p, q) array.
        hold_time_s: interval h (s); ``math.inf`` for constant F.
    """

    values: FloatArray
    hold_time_s: float

    @classmethod
    def constant(cls, factors: FloatArray) -> FactorTable:
        """One constant F per run, ``factors`` of shape (N, p, q)."""
        return cls(values=np.asarray(factors, dtype=np.float64)[:, None], hold_time_s=math.inf)

    @classmethod
    def random(
        cls, shape: tuple[int, int], seeds: Sequence[int], hold_time_s: float, duration_s: float
    ) -> FactorTable:
        """The random profiles of the given seeds (identical to the single-run ones)."""
        draws = [
            RandomPiecewiseConstantFactor.create(shape, seed, hold_time_s, duration_s).draws
            for seed in seeds
        ]
        return cls(values=np.stack(draws), hold_time_s=hold_time_s)

    def index(self, t_s: float) -> int:
        """Interval index in force at t_s (same rounding as the single-run profile)."""
        if math.isinf(self.hold_time_s):
            return 0
        k = int((t_s + 1e-9) // self.hold_time_s)
        return min(max(k, 0), int(self.values.shape[1]) - 1)


@dataclass(frozen=True)
class BatchRunResult:
    """States (N, n_steps + 1) and commands (N, n_steps) of N runs on a common time grid."""

    t_s: FloatArray
    omega_z_rad_s: FloatArray
    alpha_rad: FloatArray
    delta_e_rad: FloatArray
    delta_e_command_rad: FloatArray
    configuration: npt.NDArray[np.int64]


class LinearBatchSimulation:
    """N closed-loop runs of one linear scenario, vectorised over runs."""

    def __init__(
        self,
        scenario: Scenario,
        factors: FactorTable | None,
        n_runs: int | None = None,
        **simulation_options: Any,
    ) -> None:
        """Set up the batch.

        Args:
            scenario: a linear scenario.
            factors: per-run F table; None = no uncertainty (then ``n_runs`` is required).
            n_runs: number of runs when ``factors`` is None.
            **simulation_options: as for :class:`Simulation` (control_rate_hz, substeps, ...).

        Raises:
            SimulationError: for a nonlinear scenario or inconsistent sizes.
        """
        if scenario.model != "linear" or scenario.plant is None:
            raise SimulationError("LinearBatchSimulation needs a linear scenario")
        # A single Simulation supplies the validated time grid, sequence, loads and constants.
        self.reference = Simulation(scenario, **simulation_options)
        self.plant = scenario.plant
        shape = self.plant.uncertainty_shape
        if factors is not None:
            if shape == (0, 0):
                raise SimulationError(f"plant {self.plant.name!r} has no uncertainty (D, E)")
            if factors.values.shape[2:] != shape:
                raise SimulationError(
                    f"factor table has F of shape {factors.values.shape[2:]}, plant needs {shape}"
                )
            self.n_runs = int(factors.values.shape[0])
        else:
            if n_runs is None or n_runs < 1:
                raise SimulationError("give factors or n_runs >= 1")
            self.n_runs = n_runs
        self.factors = factors

    def _coefficients(self, mode_index: int, interval: int) -> FloatArray:
        """(N, 9) per-run coefficients as in Simulation's linear backend."""
        backend = self.reference._linear
        assert backend is not None
        if self.factors is None:
            row = backend.coefficients(mode_index, None)
            return np.tile(np.array(row), (self.n_runs, 1))
        return np.array(
            [
                backend.coefficients(mode_index, self.factors.values[n, interval])
                for n in range(self.n_runs)
            ]
        )

    def run(
        self,
        law: SwitchingSupervisor | Design | GainsLike,
        switch_phase: int | None = None,
        initial_state: FloatArray | None = None,
        *,
        u_limit_rad: float | None = DEFAULT_U_LIMIT_RAD,
    ) -> BatchRunResult:
        """Fly all runs under the supervisor's law (as ``simulate_closed_loop`` flies one run).

        Args:
            law: a fresh supervisor, a design, or bare gains K_j (1 x 2) per mode
                (:func:`fairsep_sim.core.simulation.closed_loop_supervisor`).
            switch_phase: the supervisor's trigger phase; None = the node's default (BOLT_FIRED).
            initial_state: (N, 2) initial [omega_z, alpha]; default the scenario's for all.
            u_limit_rad: saturation of the absolute command [rad], None for none.

        Returns:
            The batch's arrays.
        """
        sim = self.reference
        supervisor = closed_loop_supervisor(sim, law, switch_phase, u_limit_rad)
        sequence = sim.sequence
        disturbance = sequence.disturbance
        bolt_s = sequence.bolt_time_s
        window_end_s = bolt_s + (disturbance.end_offset_s if disturbance is not None else 0.0)
        actuator = sim.actuator
        tau, limit, rate_limit = (
            actuator.time_constant_s,
            actuator.position_limit_rad,
            actuator.rate_limit_rad_s,
        )
        n, steps = self.n_runs, sim.n_steps
        x0 = sim.reset()
        omega = np.full(n, x0.state.omega_z_rad_s)
        alpha = np.full(n, x0.state.alpha_rad)
        if initial_state is not None:
            initial = np.asarray(initial_state, dtype=np.float64)
            if initial.shape != (n, 2):
                raise SimulationError(f"initial_state must be ({n}, 2), got {initial.shape}")
            omega, alpha = initial[:, 0].copy(), initial[:, 1].copy()
        delta = np.zeros(n)
        out_omega = np.empty((n, steps + 1))
        out_alpha = np.empty((n, steps + 1))
        out_delta = np.empty((n, steps + 1))
        out_command = np.empty((n, steps))
        configuration = np.empty(steps + 1, dtype=np.int64)
        t_grid = np.arange(steps + 1, dtype=np.float64) * sim.control_period_s
        out_omega[:, 0], out_alpha[:, 0], out_delta[:, 0] = omega, alpha, delta
        configuration[0] = sequence.configuration_at(0.0)
        h = sim.substep_s
        half, sixth = 0.5 * h, h / 6.0
        cache_key: tuple[int, int] | None = None
        c = np.empty((n, 9))

        def rates(
            t: float, w: FloatArray, a: FloatArray, d: FloatArray, target: FloatArray
        ) -> tuple[FloatArray, FloatArray, FloatArray]:
            w1: FloatArray | float = 0.0
            w2: FloatArray | float = 0.0
            if disturbance is not None and bolt_s < t < window_end_s:
                tau_s = t - bolt_s
                moment = c[:, 8] * disturbance.c_mz.value(tau_s) + disturbance.bolt_torque_nm(tau_s)
                w1 = c[:, 6] * moment
                w2 = c[:, 7] * disturbance.c_l.value(tau_s)
            rate = np.clip((target - d) / tau, -rate_limit, rate_limit)
            return (
                c[:, 0] * w + c[:, 1] * a + c[:, 4] * d + w1,
                c[:, 2] * w + c[:, 3] * a + c[:, 5] * d + w2,
                rate,
            )

        last_good: FloatArray | None = None
        for k in range(steps):
            t_k = k * sim.control_period_s
            for phase, _ in sim.phase_changes_at_step(k):
                supervisor.on_separation_phase(phase)
            decision = supervisor.decide_batch(np.column_stack((omega, alpha)), k, t_k, last_good)
            last_good = decision.last_good_u_rad
            command = decision.delta_e_rad
            out_command[:, k] = command
            target = np.clip(command, -limit, limit)
            for i in range(sim.substeps):
                t_a = t_k + i * h
                j = sequence.configuration_at(t_a)
                interval = self.factors.index(t_a) if self.factors is not None else 0
                if cache_key != (j, interval):
                    c = self._coefficients(j, interval)
                    cache_key = (j, interval)
                k1 = rates(t_a, omega, alpha, delta, target)
                k2 = rates(
                    t_a + half,
                    omega + half * k1[0],
                    alpha + half * k1[1],
                    delta + half * k1[2],
                    target,
                )
                k3 = rates(
                    t_a + half,
                    omega + half * k2[0],
                    alpha + half * k2[1],
                    delta + half * k2[2],
                    target,
                )
                k4 = rates(t_a + h, omega + h * k3[0], alpha + h * k3[1], delta + h * k3[2], target)
                omega = omega + sixth * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0])
                alpha = alpha + sixth * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1])
                delta = np.clip(
                    delta + sixth * (k1[2] + 2.0 * k2[2] + 2.0 * k3[2] + k4[2]), -limit, limit
                )
            out_omega[:, k + 1], out_alpha[:, k + 1], out_delta[:, k + 1] = omega, alpha, delta
            configuration[k + 1] = sequence.configuration_at(t_grid[k + 1])
        return BatchRunResult(
            t_s=t_grid,
            omega_z_rad_s=out_omega,
            alpha_rad=out_alpha,
            delta_e_rad=out_delta,
            delta_e_command_rad=out_command,
            configuration=configuration,
        )
