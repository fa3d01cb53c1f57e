"""What a Monte Carlo campaign measures per run: the metric catalogue and its definitions.

:data:`METRICS` names every per-run metric (SI units, NaN where undefined); :func:`run_metrics`
computes them from one run's states and decisions (the reference path,
fairsep_montecarlo.reference_flight); the batch kernel computes the same online
(fairsep_sim.core.batch_kernel.BATCH_METRICS, the same names). The settling times are
fairsep_common.settling's rule, as ``analyze`` reports it. docs/montecarlo-physics.md holds
:func:`metrics_markdown`'s table (tested).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Final

import numpy as np
import numpy.typing as npt

from fairsep_common.phases import MODE_WITHOUT_FAIRING
from fairsep_common.settling import SETTLING_BAND, settling_time

__all__ = ["METRICS", "MetricSpec", "metrics_markdown", "run_metrics"]

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True)
class MetricSpec:
    """One per-run metric (every value is a float; NaN where undefined).

    Attributes:
        name: stable name (a key of ``BatchResult.metrics`` and of :func:`fly_one`'s answer).
        unit: SI unit ("1" for a count or flag).
        description: the definition.
    """

    name: str
    unit: str
    description: str


METRICS: Final[Mapping[str, MetricSpec]] = {
    spec.name: spec
    for spec in (
        MetricSpec("peak_omega_z_rad_s", "rad/s", "max |omega_z| over the states at t >= t0"),
        MetricSpec(
            "peak_alpha_dev_rad",
            "rad",
            "max |alpha - alpha0_j(M, q)| over the states at t >= t0, alpha0_j(M, q) the alpha"
            " of the operating point the controller flies about at that state: the mode answering"
            " it, at the state's own Mach and q (the nominal trim schedule interpolated; fixed"
            " points: the nominal fixed trim)",
        ),
        MetricSpec("peak_delta_e_rad", "rad", "max |delta_e| (elevator position) over t >= t0"),
        MetricSpec(
            "time_saturated_s",
            "s",
            "control period times the number of commands of the run clipped at u_limit",
        ),
        MetricSpec(
            "hold_steps",
            "1",
            "commands that were watchdog holds (state rejected: non-finite or out of range)",
        ),
        MetricSpec(
            "switch_time_s",
            "s",
            "time of the first state answered in mode 2 (NaN: never switched)",
        ),
        MetricSpec(
            "settling_time_s",
            "s",
            "2 % settling of omega_z after the switch, as fairsep_analysis (metrics.json"
            " phases.post.settling_time_s): the time after switch_time_s of the first state"
            " after the last one with |omega_z| > 0.02 max |omega_z| (max over t >= switch"
            " time); NaN if the last state is outside or the run never switched",
        ),
        MetricSpec(
            "settling_time_alpha_s",
            "s",
            "the same rule for alpha - alpha0_j(M, q) (states from the switch on, all answered in"
            " the final mode); fairsep_analysis's settling_time_alpha_s uses one reference alpha"
            " instead",
        ),
        MetricSpec("final_omega_z_rad_s", "rad/s", "omega_z at the last state"),
        MetricSpec(
            "final_alpha_dev_rad",
            "rad",
            "alpha - alpha0_j(M, q) at the last state (the final mode's point at its Mach and q)",
        ),
        MetricSpec(
            "diverged",
            "1",
            "1 if any state was rejected by the watchdog (hold_steps > 0), else 0",
        ),
    )
}
"""Per-run metrics by name."""


def metrics_markdown() -> str:
    """The METRICS table in Markdown (docs/montecarlo-physics.md holds this text, tested)."""
    lines = ["| metric | unit | definition |", "|---|---|---|"]
    lines += [f"| `{m.name}` | {m.unit} | {m.description} |" for m in METRICS.values()]
    return "\n".join(lines) + "\n"


def _settled(t_s: FloatArray, deviation: FloatArray, switch_time_s: float) -> float:
    """The 2 % settling time after the switch (NaN: never switched or never settled)."""
    if math.isnan(switch_time_s):
        return math.nan
    return float(settling_time(t_s, deviation, switch_time_s, SETTLING_BAND)[0])


def run_metrics(  # noqa: PLR0917 (the aligned arrays of one run)
    t_s: FloatArray,
    omega: FloatArray,
    alpha: FloatArray,
    delta_e: FloatArray,
    mode: npt.NDArray[np.int64],
    saturated: npt.NDArray[np.bool_],
    hold: npt.NDArray[np.bool_],
    alpha0: FloatArray,
    t0_s: float,
    period_s: float,
) -> dict[str, float]:
    """The METRICS of one run from its states (k = 0..n) and decisions (k = 0..n-1).

    ``alpha0[k]`` is the alpha of the operating point flown about at state k (the answering
    mode's, at the state's Mach and q). The mode only rises, so from the switch on every state
    is answered in the final mode: ``alpha - alpha0`` there is the final mode's deviation.
    """
    after = t_s >= t0_s
    alpha_dev = alpha - alpha0
    switched = np.nonzero(mode[:-1] == MODE_WITHOUT_FAIRING)[0]
    switch_time = float(t_s[switched[0]]) if switched.size else math.nan
    final_dev = alpha_dev
    holds = int(np.count_nonzero(hold))
    return {
        "peak_omega_z_rad_s": float(np.max(np.abs(omega[after]))) if after.any() else math.nan,
        "peak_alpha_dev_rad": float(np.max(np.abs(alpha_dev[after]))) if after.any() else math.nan,
        "peak_delta_e_rad": float(np.max(np.abs(delta_e[after]))) if after.any() else math.nan,
        "time_saturated_s": int(np.count_nonzero(saturated)) * period_s,
        "hold_steps": float(holds),
        "switch_time_s": switch_time,
        "settling_time_s": _settled(t_s, omega, switch_time),
        "settling_time_alpha_s": _settled(t_s, final_dev, switch_time),
        "final_omega_z_rad_s": float(omega[-1]),
        "final_alpha_dev_rad": float(final_dev[-1]),
        "diverged": 1.0 if holds else 0.0,
    }
