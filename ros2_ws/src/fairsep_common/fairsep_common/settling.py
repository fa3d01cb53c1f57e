"""The settling-time rule: the 2 % band of a response's own peak after a time.

The one home of the rule, written as plain scalar Python over arrays so that numba can compile the
same source for the batch simulator (fairsep_sim.core.batch_kernel); ``analyze``
(fairsep_analysis, metrics.json ``settling_time_s``) and the Monte Carlo metrics (reference path
and batch) all call it.

Of the samples at t >= t_from, the peak is max |deviation| and the settling time is the time after
t_from of the first sample after the last one with |deviation| > band x peak. It is undefined (NaN)
when no sample is at or after t_from, when one of those is non-finite, or when the last sample is
still outside the band; a response that is zero throughout settles at once (0).
"""

from __future__ import annotations

import math
from typing import Any

__all__ = ["SETTLING_BAND", "settling_time"]

#: The default band, a fraction of the peak (fairsep_analysis ``AnalysisOptions.settling_band``).
SETTLING_BAND = 0.02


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
