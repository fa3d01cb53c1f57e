"""What a Monte Carlo campaign measures per run: the metric catalogue and its definitions.

:data:`METRICS` names every per-run metric (SI units, NaN where undefined); :func:`run_metrics`
computes them from one run's states and decisions (the reference path,
fairsep_montecarlo.reference_flight); the batch kernel computes the same online
(fairsep_sim.core.batch_kernel.BATCH_METRICS, the same names). The settling time is
fairsep_common.settling.band_settling_time (an absolute band on omega_z and alpha from t0).
docs/montecarlo-physics.md holds :func:`metrics_markdown`'s table (tested).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Final

import numpy as np
import numpy.typing as npt

from fairsep_common.phases import MODE_WITHOUT_FAIRING
from fairsep_common.settling import (
    ALPHA_BAND_RAD,
    OMEGA_BAND_RAD_S,
    SETTLING_BAND,
    band_settling_time,
    settling_time,
)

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
            "max over the states at t >= t0 of alpha's deviation about alpha0_c(M, q), the alpha"
            " of the operating point of the configuration c the airframe is in at that state"
            " (with fairing before the configuration switch, without from it on), at the state's"
            " own Mach and q (the nominal trim schedule interpolated; fixed points: the nominal"
            " fixed trim), the step between the two configurations' points not counted: the"
            " distance of alpha from the interval between alpha0_1(M, q) and alpha0_2(M, q)"
            " (|alpha - alpha0_c| when alpha is beyond alpha0_c, |alpha - alpha0_c| less the"
            " step when it lags beyond the other point, 0 in transit between them)",
        ),
        MetricSpec("peak_delta_e_rad", "rad", "max |delta_e| (elevator position) over t >= t0"),
        MetricSpec(
            "time_saturated_s",
            "s",
            "control period times the number of commands of the run that were not the law's"
            " linear command: clipped at u_limit, or a watchdog hold (a hold counts, so the"
            " watchdog cannot hide a run that leaves the law's authority)",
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
            "the time after t0 from which |omega_z| <= 0.5 deg/s and |alpha - alpha0_c(M, q)| <="
            " 0.5 deg hold together to the last state (fairsep_common.settling"
            ".band_settling_time; an absolute band); +inf if the last state is outside",
        ),
        MetricSpec(
            "settling_time_relative_s",
            "s",
            "analyze's 2 % settling of omega_z after the switch (metrics.json"
            " phases.post.settling_time_s; fairsep_common.settling.settling_time): the time after"
            " switch_time_s of the first state after the last one with |omega_z| > 0.02 max"
            " |omega_z| (max over t >= switch time); NaN if the last state is outside or the run"
            " never switched. What ``montecarlo refly`` compares with the ROS flight; judged by"
            " no requirement (a smaller disturbance has a tighter band)",
        ),
        MetricSpec("final_omega_z_rad_s", "rad/s", "omega_z at the last state"),
        MetricSpec(
            "final_alpha_dev_rad",
            "rad",
            "alpha - alpha0_c(M, q) at the last state (the airframe's configuration's point at"
            " its Mach and q)",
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


def _relative_settling(t_s: FloatArray, omega: FloatArray, switch_time_s: float) -> float:
    """analyze's 2 % settling of omega_z after the switch (NaN: never switched or settled)."""
    if math.isnan(switch_time_s):
        return math.nan
    return float(settling_time(t_s, omega, switch_time_s, SETTLING_BAND)[0])


def run_metrics(  # noqa: PLR0917 (the aligned arrays of one run)
    t_s: FloatArray,
    omega: FloatArray,
    alpha: FloatArray,
    delta_e: FloatArray,
    mode: npt.NDArray[np.int64],
    configuration: npt.NDArray[np.int64],
    saturated: npt.NDArray[np.bool_],
    hold: npt.NDArray[np.bool_],
    alpha0: FloatArray,
    t0_s: float,
    period_s: float,
) -> dict[str, float]:
    """The METRICS of one run from its states (k = 0..n) and decisions (k = 0..n-1).

    ``alpha0[k, c - 1]`` is the alpha of configuration c's operating point at state k's Mach and
    q, ``configuration[k]`` the configuration the airframe is in at state k; ``saturated`` and
    ``hold`` are the supervisor's flags of each command.
    """
    after = t_s >= t0_s
    alpha_dev = alpha - alpha0[np.arange(alpha.size), configuration - 1]
    low = np.min(alpha0, axis=1)
    high = np.max(alpha0, axis=1)
    excursion = np.maximum(np.maximum(alpha - high, low - alpha), 0.0)
    switched = np.nonzero(mode[:-1] == MODE_WITHOUT_FAIRING)[0]
    switch_time = float(t_s[switched[0]]) if switched.size else math.nan
    holds = int(np.count_nonzero(hold))
    settling = band_settling_time(t_s, omega, alpha_dev, t0_s, OMEGA_BAND_RAD_S, ALPHA_BAND_RAD)
    return {
        "peak_omega_z_rad_s": float(np.max(np.abs(omega[after]))) if after.any() else math.nan,
        "peak_alpha_dev_rad": float(np.max(excursion[after])) if after.any() else math.nan,
        "peak_delta_e_rad": float(np.max(np.abs(delta_e[after]))) if after.any() else math.nan,
        "time_saturated_s": int(np.count_nonzero(saturated | hold)) * period_s,
        "hold_steps": float(holds),
        "switch_time_s": switch_time,
        "settling_time_s": float(settling),
        "settling_time_relative_s": _relative_settling(t_s, omega, switch_time),
        "final_omega_z_rad_s": float(omega[-1]),
        "final_alpha_dev_rad": float(alpha_dev[-1]),
        "diverged": 1.0 if holds else 0.0,
    }
