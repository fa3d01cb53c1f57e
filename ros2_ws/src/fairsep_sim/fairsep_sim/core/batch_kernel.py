"""Compiled batch kernels for dispersion campaigns: many closed-loop runs in one call.

The campaign path of :mod:`fairsep_sim.core.dispersion`. Besides the sensor-noise generator that
both the reference path (:func:`fairsep_sim.core.dispersion.fly_one`) and the batch path use, so
that a run's noise is a pure function of (seed, step, channel), it holds the compiled loops over
runs and steps (see :func:`fly_nonlinear_batch` and :func:`fly_linear_batch`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any, Final, TypeVar, cast

import numba
import numpy as np

__all__ = ["sensor_noise"]

_F = TypeVar("_F", bound=Callable[..., Any])

_GOLDEN: Final = np.uint64(0x9E3779B97F4A7C15)
_MIX_1: Final = np.uint64(0xBF58476D1CE4E5B9)
_MIX_2: Final = np.uint64(0x94D049BB133111EB)
_TWO_POW_MINUS_53: Final = 1.0 / 9007199254740992.0


def _compiled(function: _F) -> _F:
    """numba.njit(cache=True), typed as the plain function (compiled on the first call)."""
    return cast(_F, numba.njit(cache=True)(function))


@_compiled
def _splitmix64(value: np.uint64) -> np.uint64:
    """One splitmix64 output for a 64-bit input (Steele, Lea, Flood 2014)."""
    z = value + _GOLDEN
    z = (z ^ (z >> np.uint64(30))) * _MIX_1
    z = (z ^ (z >> np.uint64(27))) * _MIX_2
    return z ^ (z >> np.uint64(31))


@_compiled
def sensor_noise(seed: int, step: int, channel: int) -> float:
    """A standard normal sample, a pure function of (seed, step, channel).

    Counter-based (splitmix64 hashes of the three integers, then Box-Muller), so a run's noise
    needs no generator state: any step of any run can be drawn alone, in any order, and the
    reference and batch paths draw the same numbers. Channel 0 is omega_z, 1 is alpha.

    Args:
        seed: the run's noise seed, 0 <= seed < 2**63.
        step: the control step k (>= 0).
        channel: the sensor channel (0 or 1).
    """
    key = _splitmix64(_splitmix64(np.uint64(seed)) ^ np.uint64(2 * step + channel))
    first = _splitmix64(key)
    second = _splitmix64(first)
    u1 = (float(first >> np.uint64(11)) + 1.0) * _TWO_POW_MINUS_53  # (0, 1]
    u2 = float(second >> np.uint64(11)) * _TWO_POW_MINUS_53  # [0, 1)
    value: float = math.sqrt(-2.0 * math.log(u1)) * math.cos(2.0 * math.pi * u2)
    return value
