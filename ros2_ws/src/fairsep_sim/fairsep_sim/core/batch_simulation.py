"""Many closed-loop runs of their own :class:`Simulation` flown in one compiled call.

The physics side of a Monte Carlo batch (fairsep_montecarlo.batch_flight): each run is a
:class:`~fairsep_sim.core.simulation.Simulation` (its trim, configuration rows and loads), flown
to the end by :mod:`fairsep_sim.core.batch_kernel` under the supervisor's law (compiled from
fairsep_common), with the run's sensor model and the step its mode switches at; the kernel
returns the metrics of :data:`fairsep_sim.core.batch_kernel.BATCH_METRICS` per run, no
trajectories. Equal to flying each Simulation under the supervisor step by step, to round-off.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from fairsep_common.supervisor import WatchdogLimits
from fairsep_common.trim_schedule import OperatingPoints
from fairsep_sim.core import batch_kernel
from fairsep_sim.core.compiled_plant import MAX_KNOTS, ROW_WIDTH
from fairsep_sim.core.plants import NonlinearPlant
from fairsep_sim.core.separation import TIME_TOLERANCE_S
from fairsep_sim.core.simulation import Simulation

__all__ = ["BatchLaw", "BatchRun", "covers", "fly_simulations", "trigger_step"]

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]


@dataclass(frozen=True, eq=False)
class BatchRun:
    """One run of a batch.

    Attributes:
        simulation: the run's own simulation (dispersed vehicle and scenario).
        trigger_step: the first step answered in mode 2 (:func:`trigger_step`; n_steps + 1:
            never).
        omega_bias_rad_s: bias on the omega_z the law is fed [rad/s].
        omega_noise_rad_s: standard deviation of its white noise [rad/s].
        alpha_bias_rad: bias on the alpha the law is fed [rad].
        alpha_noise_rad: standard deviation of its white noise [rad].
        noise_seed: the sensor noise's seed (batch_kernel.sensor_noise).
    """

    simulation: Simulation
    trigger_step: int
    omega_bias_rad_s: float = 0.0
    omega_noise_rad_s: float = 0.0
    alpha_bias_rad: float = 0.0
    alpha_noise_rad: float = 0.0
    noise_seed: int = 0


@dataclass(frozen=True, eq=False)
class BatchLaw:
    """The supervisor every run of a batch flies (one design, nominal operating points).

    Attributes:
        gains: K_1 and K_2 as rows (2 x n: omega_z and alpha gain per mode, and the integral's
            for a design with integral action, n = 3).
        points: the operating points the controller flies about.
        u_limit_rad: saturation of the absolute command [rad].
        limits: the watchdog's limits (range checks; a batch has no clock).
        p_integral_row: the integral's row of P (SwitchingStateFeedback.p_integral_row; zeros
            without an integrator).
        integrator_period_s: T of the integrator [s] (nan without one).
    """

    gains: FloatArray
    points: OperatingPoints
    u_limit_rad: float
    limits: WatchdogLimits
    p_integral_row: FloatArray = field(default_factory=lambda: np.zeros(3))
    integrator_period_s: float = math.nan


def covers(simulation: Simulation) -> bool:
    """True if the batch kernel can fly this simulation (else fly it step by step).

    The linear model with F(t) none, constant or at a vertex; the nonlinear model with increment
    histories of at most :data:`MAX_KNOTS` knots.
    """
    if simulation.scenario.model == "linear":
        return simulation.scenario.uncertainty.profile in ("none", "constant", "vertex")
    return simulation.plant.knots.shape[1] <= MAX_KNOTS


def trigger_step(
    phase_starts_s: Sequence[float],
    trigger_phase: int,
    switch_delay_s: float,
    period_s: float,
    n_steps: int,
) -> int:
    """The first step whose state the supervisor answers in mode 2 (n_steps + 1: never).

    A phase starting at s is reported with the state of the first step k with s <= k T + tol
    (:meth:`Simulation.phase_changes_at_step`) and reaches the supervisor ``switch_delay_s``
    late: at the first step from then on with s + delay <= k T + tol.
    """
    best = n_steps + 1
    for phase in range(trigger_phase, len(phase_starts_s) + 1):
        start = phase_starts_s[phase - 1]
        reported = _first_step_at_or_after(start, period_s)
        delivered = max(reported, _first_step_at_or_after(start + switch_delay_s, period_s))
        if reported <= n_steps and delivered <= n_steps:
            best = min(best, delivered)
    return best


def _first_step_at_or_after(t_s: float, period_s: float) -> int:
    """The smallest k >= 0 with t_s <= k T + tol (the float expressions of the simulator)."""
    k = max(0, math.ceil((t_s - TIME_TOLERANCE_S) / period_s))
    while k > 0 and t_s <= (k - 1) * period_s + TIME_TOLERANCE_S:
        k -= 1
    while t_s > k * period_s + TIME_TOLERANCE_S:
        k += 1
    return k


@dataclass(frozen=True, eq=False)
class _KernelRows:
    """One run's plant constants in the kernel's layout."""

    x0: FloatArray
    configurations: FloatArray
    scalars: FloatArray
    knots: FloatArray
    shapes: FloatArray
    counts: IntArray
    peaks: FloatArray


def _rows(simulation: Simulation) -> _KernelRows:
    """One run's plant constants, as its compiled plant holds them."""
    plant = simulation.plant
    return _KernelRows(
        simulation.initial_state,
        plant.configurations,
        plant.scalars,
        plant.knots,
        plant.shapes,
        plant.counts,
        plant.peaks,
    )


def _stack(parts: list[FloatArray], width: int) -> FloatArray:
    """Stack per-run arrays, zero-padding the last axis to ``width``."""
    out = np.zeros((len(parts), *parts[0].shape[:-1], width), dtype=parts[0].dtype)
    for i, part in enumerate(parts):
        out[i, ..., : part.shape[-1]] = part
    return out


def _failure_message(simulation: Simulation, code: int, value: float, step: int) -> str:
    plant = simulation.plant
    assert isinstance(plant, NonlinearPlant)
    return f"at t = {step * simulation.control_period_s:.6g} s: {plant.error(code, value)}"


def fly_simulations(
    runs: Sequence[BatchRun], law: BatchLaw
) -> tuple[dict[str, FloatArray], list[str | None]]:
    """Fly every run to the end in one compiled loop; metrics online.

    The runs must share the model, the control period, the substeps and the step count (one
    case). Every run must be :func:`covers`'d.

    Args:
        runs: the runs, at least one.
        law: the supervisor they fly.

    Returns:
        Per metric of :data:`batch_kernel.BATCH_METRICS` one value per run (NaN for a run that
        left the model), and per run its error message (None: flown).
    """
    first = runs[0].simulation
    rows = [_rows(run.simulation) for run in runs]
    n = len(runs)
    out = np.full((n, len(batch_kernel.BATCH_METRICS)), math.nan)
    status = np.zeros(n, dtype=np.int64)
    fail_value = np.zeros(n)
    fail_step = np.zeros(n, dtype=np.int64)
    flyer = (
        batch_kernel.fly_linear_batch
        if first.scenario.model == "linear"
        else batch_kernel.fly_nonlinear_batch
    )
    points = law.points
    flyer(
        x0=np.ascontiguousarray(np.array([r.x0 for r in rows], dtype=np.float64)),
        configurations=_stack([r.configurations for r in rows], ROW_WIDTH),
        scalars=np.array([r.scalars for r in rows], dtype=np.float64),
        knots=_stack([r.knots for r in rows], MAX_KNOTS),
        shapes=_stack([r.shapes for r in rows], MAX_KNOTS),
        counts=np.array([r.counts for r in rows], dtype=np.int64),
        peaks=np.array([r.peaks for r in rows], dtype=np.float64),
        substeps=int(first.substeps),
        period_s=float(first.control_period_s),
        n_steps=int(first.n_steps),
        trigger_step=np.array([run.trigger_step for run in runs], dtype=np.int64),
        t0_s=np.array([run.simulation.separation_time_s for run in runs], dtype=np.float64),
        sensor=np.array(
            [
                (
                    run.omega_bias_rad_s,
                    run.omega_noise_rad_s,
                    run.alpha_bias_rad,
                    run.alpha_noise_rad,
                )
                for run in runs
            ],
            dtype=np.float64,
        ).reshape(n, 4),
        seeds=np.array([run.noise_seed for run in runs], dtype=np.int64),
        gains=np.ascontiguousarray(law.gains, dtype=np.float64),
        p_integral=np.ascontiguousarray(law.p_integral_row, dtype=np.float64),
        integrator_period_s=float(law.integrator_period_s),
        trim_mach=np.ascontiguousarray(points.mach_grid, dtype=np.float64),
        trim_q=np.ascontiguousarray(points.dynamic_pressure_grid_pa, dtype=np.float64),
        trim_x0=np.ascontiguousarray(points.x0, dtype=np.float64),
        trim_u0=np.ascontiguousarray(points.u0_rad, dtype=np.float64),
        u_limit=float(law.u_limit_rad),
        limits=np.array([law.limits.max_abs_omega_z_rad_s, law.limits.max_abs_alpha_rad]),
        metrics=out,
        status=status,
        fail_value=fail_value,
        fail_step=fail_step,
    )
    errors: list[str | None] = [None] * n
    for i, run in enumerate(runs):
        if status[i] != 0:
            errors[i] = _failure_message(
                run.simulation, int(status[i]), float(fail_value[i]), int(fail_step[i])
            )
            out[i, :] = math.nan
    metrics = {name: out[:, index].copy() for index, name in enumerate(batch_kernel.BATCH_METRICS)}
    return metrics, errors
