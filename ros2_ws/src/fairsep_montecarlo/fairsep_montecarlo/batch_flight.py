"""The campaign path of a Monte Carlo batch: many dispersed runs in one compiled loop.

:func:`fly_batch` sets up each run's own Simulation (fairsep_montecarlo.batch_case), and flies
them all with fairsep_sim.core.batch_simulation under the case's supervisor law; metrics are
computed online (the names of fairsep_montecarlo.run_metrics.METRICS), equal to the reference
path (fairsep_montecarlo.reference_flight) to round-off (tested).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
import numpy.typing as npt

from fairsep_common.feedback import SwitchingStateFeedback
from fairsep_montecarlo.batch_case import (
    BatchCase,
    BatchResult,
    PreparedCase,
    case_supervisor,
    check_values,
    dispersed_simulation,
    prepare_case,
    value_columns,
)
from fairsep_montecarlo.dispersion_errors import RunError
from fairsep_montecarlo.dispersion_parameters import checked_values
from fairsep_montecarlo.dispersions import CONTROLLER_PREFIXES, controller_dispersion
from fairsep_montecarlo.reference_flight import fly_batch_reference
from fairsep_montecarlo.run_metrics import METRICS
from fairsep_sim.core.batch_simulation import (
    BatchLaw,
    BatchRun,
    covers,
    fly_simulations,
    trigger_step,
)

__all__ = ["fly_batch"]


def _covered(prepared: PreparedCase, names: Sequence[str]) -> bool:
    """True if the compiled path covers the case (else fly_batch loops over fly_one)."""
    if prepared.scenario.model == "linear" and "uncertainty.factor" in names:
        return True  # a constant F for the whole run
    simulation = prepared.cache.get(("simulation", ()))
    if simulation is None:
        simulation = dispersed_simulation(prepared, {})
        prepared.cache[("simulation", ())] = simulation
    return covers(simulation)


def _batch_run(prepared: PreparedCase, dispersed: dict[str, float]) -> BatchRun:
    """One run's batch inputs (its Simulation cached by the plant-side values)."""
    key = (
        "simulation",
        tuple(
            sorted((n, v) for n, v in dispersed.items() if not n.startswith(CONTROLLER_PREFIXES))
        ),
    )
    simulation = prepared.cache.get(key)
    if simulation is None:
        simulation = dispersed_simulation(prepared, dispersed)
        if len(prepared.cache) > 256:
            prepared.cache.clear()
        prepared.cache[key] = simulation
    controller = controller_dispersion(dispersed, prepared.case.trigger_phase)
    case_supervisor(prepared, controller.trigger_phase)  # validates as fly_one does
    return BatchRun(
        simulation=simulation,
        trigger_step=trigger_step(
            simulation.sequence.phase_start_times_s(),
            controller.trigger_phase,
            controller.switch_delay_s,
            simulation.control_period_s,
            simulation.n_steps,
        ),
        omega_bias_rad_s=controller.omega_bias_rad_s,
        omega_noise_rad_s=controller.omega_noise_rad_s,
        alpha_bias_rad=controller.alpha_bias_rad,
        alpha_noise_rad=controller.alpha_noise_rad,
        noise_seed=controller.noise_seed,
    )


def fly_batch(
    case: BatchCase, values: Mapping[str, npt.ArrayLike], n_runs: int | None = None
) -> BatchResult:
    """Fly n dispersed runs of a case in one compiled loop; per-run metrics and errors.

    The same runs as :func:`fly_one` (equal to round-off, tested): each run's plant constants
    are those of its own :class:`Simulation` (trim, kernel rows), flown by
    fairsep_sim.core.batch_simulation with the supervisor's law, metrics computed online. A
    linear case whose F(t) is not constant (random, scripted) loops over :func:`fly_one`
    (fairsep_montecarlo.reference_flight).

    Args:
        case: what the runs share.
        values: one array of length n per dispersed parameter (missing = nominal).
        n_runs: the number of runs when ``values`` is empty (all nominal); else its length.

    Returns:
        Metrics (NaN for a failed run) and per-run error messages (None: flown).

    Raises:
        DispersionError: the case, a parameter name or the array lengths are invalid.
    """
    prepared = prepare_case(case)
    check_values(case, list(values))
    columns, n = value_columns(values, n_runs)
    if not _covered(prepared, list(columns)):
        return fly_batch_reference(case, values, n_runs)
    metrics = {name: np.full(n, math.nan) for name in METRICS}
    errors: list[str | None] = [None] * n
    rows: list[int] = []
    runs: list[BatchRun] = []
    for i in range(n):
        try:
            dispersed = checked_values({name: float(column[i]) for name, column in columns.items()})
            runs.append(_batch_run(prepared, dispersed))
        except RunError as error:
            errors[i] = str(error)
            continue
        rows.append(i)
    if not rows:
        return BatchResult(metrics=metrics, errors=errors)
    law = SwitchingStateFeedback(prepared.design, None)
    batch_law = BatchLaw(
        gains=np.array([law.gain(j)[0] for j in (1, 2)], dtype=np.float64),
        points=prepared.points,
        u_limit_rad=float(case.u_limit_rad),
        limits=case_supervisor(prepared, case.trigger_phase).limits,
        p_integral_row=law.p_integral_row,
        integrator_period_s=law.integrator_period_s,
    )
    flown, run_errors = fly_simulations(runs, batch_law)
    for good, i in enumerate(rows):
        if run_errors[good] is not None:
            errors[i] = run_errors[good]
            continue
        for name in METRICS:
            metrics[name][i] = flown[name][good]
    return BatchResult(metrics=metrics, errors=errors)
