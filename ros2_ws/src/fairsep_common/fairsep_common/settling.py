"""The settling-time rules: an absolute band on omega_z and alpha, and 2 % of a response's peak.

The one home of both rules, written as plain scalar Python over arrays so that numba can compile
the same source for the batch simulator (fairsep_sim.core.batch_kernel).

:func:`band_settling_time` is the Monte Carlo campaign's rule (reference path and batch): the time
after t_from from which |omega_z| <= :data:`OMEGA_BAND_RAD_S` and |alpha - alpha0| <=
:data:`ALPHA_BAND_RAD` hold together to the end of the record. Of the samples at t >= t_from, it is
the time after t_from of the first sample after the last one outside either band (a non-finite
sample is outside); +inf when the last sample is outside (never settled), NaN when no sample is at
or after t_from. The band is absolute, so a run with a smaller disturbance never counts as harder.

:func:`settling_time` is ``analyze``'s rule (fairsep_analysis, metrics.json ``settling_time_s``):
of the samples at t >= t_from, the peak is max |deviation| and the settling time is the time after
t_from of the first sample after the last one with |deviation| > band x peak. It is undefined (NaN)
when no sample is at or after t_from, when one of those is non-finite, or when the last sample is
still outside the band; a response that is zero throughout settles at once (0).
"""

from __future__ import annotations

import math
from typing import Any

__all__ = [
    "ALPHA_BAND_RAD",
    "OMEGA_BAND_RAD_S",
    "SETTLING_BAND",
    "band_settling_time",
    "settling_time",
]

#: The default band, a fraction of the peak (fairsep_analysis ``AnalysisOptions.settling_band``).
SETTLING_BAND = 0.02

#: The absolute omega_z band of :func:`band_settling_time`: 0.5 deg/s [rad/s].
OMEGA_BAND_RAD_S = math.radians(0.5)

#: The absolute alpha - alpha0 band of :func:`band_settling_time`: 0.5 deg [rad].
ALPHA_BAND_RAD = math.radians(0.5)


def band_settling_time(  # noqa: PLR0917 (numba calls are positional)
    times_s: Any,
    omega_z: Any,
    alpha_deviation: Any,
    t_from_s: float,
    omega_band: float,
    alpha_band: float,
) -> float:
    """The settling time after t_from_s [s] into both absolute bands (module docstring).

    Args:
        times_s: sample times [s] (a 1-D float array).
        omega_z: pitch rate at those times [rad/s], same length.
        alpha_deviation: alpha - alpha0 at those times [rad], same length.
        t_from_s: the time the settling is measured from [s].
        omega_band: the |omega_z| band [rad/s] (e.g. :data:`OMEGA_BAND_RAD_S`).
        alpha_band: the |alpha - alpha0| band [rad] (e.g. :data:`ALPHA_BAND_RAD`).

    Returns:
        The settling time; +inf when the last sample is outside a band, NaN when no sample is at
        or after t_from_s.
    """
    n = len(times_s)
    last = -1
    count = 0
    for k in range(n - 1, -1, -1):
        if not times_s[k] >= t_from_s:
            continue
        count += 1
        # "not <=" so that a NaN sample is outside the band
        if not (abs(omega_z[k]) <= omega_band and abs(alpha_deviation[k]) <= alpha_band):
            last = k
            break
    if count == 0:
        return math.nan
    following = last + 1
    while following < n and not times_s[following] >= t_from_s:
        following += 1
    if following == n:
        return math.inf
    settled_s: float = times_s[following] - t_from_s
    return settled_s


def settling_time(
    times_s: Any, deviation: Any, t_from_s: float, band: float
) -> tuple[float, float]:
    """(settling time after t_from_s [s], peak |deviation|) by the module's rule (NaN: undefined).

    Args:
        times_s: sample times [s] (a 1-D float array).
        deviation: the response at those times, same length (its magnitude is judged).
        t_from_s: the time the settling is measured from [s].
        band: the band as a fraction of the peak (e.g. :data:`SETTLING_BAND`).

    Returns:
        The settling time (NaN when undefined) and the peak (NaN when no finite samples count).
    """
    n = len(times_s)
    peak = 0.0
    count = 0
    for k in range(n):
        if times_s[k] >= t_from_s:
            value = abs(deviation[k])
            if not math.isfinite(value):
                return math.nan, math.nan
            peak = max(peak, value)
            count += 1
    if count == 0:
        return math.nan, math.nan
    if peak == 0.0:
        return 0.0, 0.0
    threshold = band * peak
    last = -1
    for k in range(n - 1, -1, -1):
        if times_s[k] >= t_from_s and abs(deviation[k]) > threshold:
            last = k
            break
    following = last + 1
    while following < n and not times_s[following] >= t_from_s:
        following += 1
    if following == n:
        return math.nan, peak
    settled_s: float = times_s[following] - t_from_s
    return settled_s, peak
