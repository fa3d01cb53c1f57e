"""The settling-time rules: the absolute band of omega_z and alpha; 2 % of the own peak."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fairsep_common.settling import (
    ALPHA_BAND_RAD,
    OMEGA_BAND_RAD_S,
    SETTLING_BAND,
    band_settling_time,
    settling_time,
)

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


def test_the_band_rule_is_absolute_and_needs_both_channels() -> None:
    omega_band, alpha_band = OMEGA_BAND_RAD_S, ALPHA_BAND_RAD
    assert omega_band == pytest.approx(math.radians(0.5))
    assert alpha_band == pytest.approx(math.radians(0.5))
    omega = np.array([0.0, 0.5, -0.1, 0.005, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    alpha = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.02, -0.005, 0.0, 0.0, 0.0, 0.0])
    # omega_z inside from 0.3 s, alpha outside until 0.5 s: settled at 0.6 s, 0.45 s after 0.15
    assert band_settling_time(T, omega, alpha, 0.15, omega_band, alpha_band) == T[6] - 0.15
    assert band_settling_time(T, omega, np.zeros(11), 0.15, omega_band, alpha_band) == T[3] - 0.15
    # inside throughout: settled at the first sample from t_from on
    assert band_settling_time(T, np.zeros(11), np.zeros(11), 0.25, omega_band, alpha_band) == (
        T[3] - 0.25
    )


def test_a_smaller_disturbance_is_not_judged_harder() -> None:
    """The same decay at a tenth of the size, over the same small residual (a bias)."""
    times = np.arange(3001) * 1e-3
    residual = 1e-3  # rad/s, well inside 0.5 deg/s
    response = np.exp(-2.0 * times) * np.cos(12.0 * times)
    large, small = 0.2 * response + residual, 0.02 * response + residual
    zero = np.zeros_like(times)
    band_large = band_settling_time(times, large, zero, 0.0, OMEGA_BAND_RAD_S, ALPHA_BAND_RAD)
    band_small = band_settling_time(times, small, zero, 0.0, OMEGA_BAND_RAD_S, ALPHA_BAND_RAD)
    assert band_small < band_large < 3.0
    # 2 % of the own peak: the large one settles, the small one never does (the residual is
    # more than 2 % of its peak)
    assert settling_time(times, large, 0.0, SETTLING_BAND)[0] < 3.0
    assert math.isnan(settling_time(times, small, 0.0, SETTLING_BAND)[0])


def test_a_run_that_never_settles_has_an_infinite_settling_time() -> None:
    omega = np.zeros(11)
    alpha = np.zeros(11)
    alpha[-1] = 0.1
    assert band_settling_time(T, omega, alpha, 0.0, OMEGA_BAND_RAD_S, ALPHA_BAND_RAD) == math.inf
    omega[-1] = math.nan  # a non-finite sample is outside
    assert band_settling_time(T, omega, T * 0, 0.0, OMEGA_BAND_RAD_S, ALPHA_BAND_RAD) == math.inf
    # nothing at or after t_from: undefined
    assert math.isnan(band_settling_time(T, T * 0, T * 0, 2.0, OMEGA_BAND_RAD_S, ALPHA_BAND_RAD))
