"""The settling-time rule: the band of the response's own peak after a time."""

from __future__ import annotations

import math

import numpy as np

from fairsep_common.settling import SETTLING_BAND, settling_time

T = np.arange(11) * 0.1  # 0.0 .. 1.0 s


def test_the_first_sample_after_the_last_one_outside_the_band() -> None:
    deviation = np.array([9.0, 9.0, -1.0, 0.5, -0.3, 0.05, 0.01, 0.0, 0.01, 0.0, 0.0])
    # From 0.15 s: peak |-1.0|; outside 2 % (0.02): samples up to 0.5 s; settled at 0.6 s.
    settled, peak = settling_time(T, deviation, 0.15, SETTLING_BAND)
    assert peak == 1.0
    assert settled == T[6] - 0.15
    # A wider band settles sooner; the samples before t_from do not count (the 9s).
    assert settling_time(T, deviation, 0.15, 0.1) == (T[5] - 0.15, 1.0)
    assert settling_time(T, deviation, 0.0, SETTLING_BAND) == (T[5], 9.0)


def test_undefined_when_never_settled_empty_or_non_finite() -> None:
    rising = np.linspace(0.0, 1.0, 11)
    settled, peak = settling_time(T, rising, 0.0, SETTLING_BAND)
    assert math.isnan(settled) and peak == 1.0  # the last sample is outside the band
    assert all(map(math.isnan, settling_time(T, rising, 2.0, SETTLING_BAND)))  # nothing after
    broken = rising.copy()
    broken[5] = math.nan
    assert all(map(math.isnan, settling_time(T, broken, 0.0, SETTLING_BAND)))
    broken[5] = math.inf
    assert all(map(math.isnan, settling_time(T, broken, 0.0, SETTLING_BAND)))
    broken[5] = math.nan  # before t_from: ignored
    assert settling_time(T, broken, 0.6, SETTLING_BAND)[1] == 1.0


def test_a_response_at_rest_settles_at_once() -> None:
    assert settling_time(T, np.zeros(11), 0.3, SETTLING_BAND) == (0.0, 0.0)


def test_the_samples_that_count_are_those_at_or_after_t_from_in_any_order() -> None:
    # Unsorted times (a merged record): the rule reads the samples with t >= t_from in order.
    times = np.array([0.5, 0.1, 0.6, 0.2, 0.7, 0.8])
    deviation = np.array([1.0, 50.0, 0.5, 50.0, 0.01, 0.0])
    assert settling_time(times, deviation, 0.45, SETTLING_BAND) == (0.7 - 0.45, 1.0)
