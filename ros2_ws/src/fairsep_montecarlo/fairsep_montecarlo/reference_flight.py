"""The reference path of a Monte Carlo batch: each dispersed run flown step by step.

:func:`fly_one` flies one run through the simulator's own
:class:`fairsep_sim.core.simulation.Simulation` under the controller node's own
:class:`fairsep_common.supervisor.SwitchingSupervisor`, fed as
:func:`fairsep_sim.core.simulation.simulate_closed_loop` feeds it (with no dispersion it *is* that
closed loop), plus the sensor model and the switch delay (fairsep_montecarlo.dispersions).
fairsep_montecarlo.batch_flight flies the same runs in one compiled loop and is tested equal to
this path to round-off.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
import numpy.typing as npt

from fairsep_common.errors import FairsepError
from fairsep_montecarlo.batch_case import (
    BatchCase,
    BatchResult,
    case_supervisor,
    check_values,
    dispersed_simulation,
    prepare_case,
    value_columns,
)
from fairsep_montecarlo.dispersion_errors import RunError
from fairsep_montecarlo.dispersion_parameters import checked_values
from fairsep_montecarlo.dispersions import controller_dispersion
from fairsep_montecarlo.run_metrics import METRICS, run_metrics
from fairsep_sim.core.batch_kernel import sensor_noise
from fairsep_sim.core.separation import TIME_TOLERANCE_S

__all__ = ["fly_batch_reference", "fly_one"]


def fly_one(case: BatchCase, values: Mapping[str, float]) -> dict[str, float]:
    """Fly one dispersed run on the reference path; return its METRICS.

    The simulator's :class:`Simulation` stepped under the controller node's
    :class:`SwitchingSupervisor` (nominal operating points, the case's saturation and trigger),
    each state's separation events delivered before the state is answered, as
    :func:`fairsep_sim.core.simulation.simulate_closed_loop` does (plus the switch delay and the
    sensor model of the module docstring).

    Raises:
        DispersionError: the case or a parameter name is invalid.
        RunError: this run fails (a value out of range, the state leaves the model).
    """
    prepared = prepare_case(case)
    check_values(case, list(values))
    dispersed = checked_values(values)
    controller = controller_dispersion(dispersed, case.trigger_phase)
    simulation = dispersed_simulation(prepared, dispersed)
    supervisor = case_supervisor(prepared, controller.trigger_phase)
    n = simulation.n_steps
    t = np.empty(n + 1)
    omega = np.empty(n + 1)
    alpha = np.empty(n + 1)
    delta_e = np.empty(n + 1)
    alpha0 = np.empty((n + 1, 2))
    mode = np.empty(n + 1, dtype=np.int64)
    configuration = np.empty(n + 1, dtype=np.int64)
    saturated = np.zeros(n, dtype=bool)
    hold = np.zeros(n, dtype=bool)
    pending: list[tuple[float, int]] = []
    delay = controller.switch_delay_s
    try:
        output = simulation.reset()
        while True:
            k = output.step
            pending.extend((event.t_s + delay, event.phase) for event in output.events)
            due = [phase for when, phase in pending if when <= output.t_s + TIME_TOLERANCE_S]
            pending = [
                (when, phase) for when, phase in pending if when > output.t_s + TIME_TOLERANCE_S
            ]
            for phase in due:
                supervisor.on_separation_phase(phase)
            state = output.state
            t[k] = output.t_s
            omega[k] = state.omega_z_rad_s
            alpha[k] = state.alpha_rad
            delta_e[k] = state.delta_e_rad
            mode[k] = supervisor.mode
            configuration[k] = state.configuration
            for c in (1, 2):  # each configuration's point (modes and configurations share 1, 2)
                alpha0[k, c - 1] = supervisor.operating_point(
                    c, state.mach, state.dynamic_pressure_pa
                )[0][1]
            if simulation.done:
                break
            measured = np.array(
                (
                    state.omega_z_rad_s
                    + controller.omega_bias_rad_s
                    + controller.omega_noise_rad_s * sensor_noise(controller.noise_seed, k, 0),
                    state.alpha_rad
                    + controller.alpha_bias_rad
                    + controller.alpha_noise_rad * sensor_noise(controller.noise_seed, k, 1),
                ),
                dtype=float,
            )
            decision = supervisor.decide(
                measured,
                k,
                output.t_s,
                mach=state.mach,
                dynamic_pressure_pa=state.dynamic_pressure_pa,
                configuration=state.configuration,
            )
            saturated[k] = decision.saturated
            hold[k] = decision.hold
            output = simulation.step(decision.delta_e_rad)
    except FairsepError as error:
        raise RunError(f"at t = {simulation.t_s:.6g} s: {error}") from None
    return run_metrics(
        t,
        omega,
        alpha,
        delta_e,
        mode,
        configuration,
        saturated,
        hold,
        alpha0,
        simulation.separation_time_s,
        simulation.control_period_s,
    )


def fly_batch_reference(
    case: BatchCase, values: Mapping[str, npt.ArrayLike], n_runs: int | None = None
) -> BatchResult:
    """:func:`fly_batch` as a loop over :func:`fly_one` (the reference for the batch path)."""
    check_values(case, list(values))
    columns, n = value_columns(values, n_runs)
    metrics = {name: np.full(n, math.nan) for name in METRICS}
    errors: list[str | None] = [None] * n
    for i in range(n):
        try:
            result = fly_one(case, {name: float(column[i]) for name, column in columns.items()})
        except RunError as error:
            errors[i] = str(error)
            continue
        for name, value in result.items():
            metrics[name][i] = value
    return BatchResult(metrics=metrics, errors=errors)
