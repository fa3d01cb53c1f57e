"""Time profiles of the uncertainty factor F(t) in Delta A_j = D_j F(t) E_j, ||F(t)||_2 <= 1.

The paper (section 3.2) prints F_1 = F_2 = I. For robustness studies we also provide a vertex
(+-I), a seeded random piecewise-constant F, and an F scripted along the separation timeline.
Every profile is piecewise constant; the simulator samples it at the start of each RK4 substep, so
a change takes effect at the first substep boundary at or after its scheduled time.
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

__all__ = [
    "ConstantFactor",
    "RandomPiecewiseConstantFactor",
    "ScriptedFactor",
    "UncertaintyProfile",
    "spectral_norm",
]

FloatArray = npt.NDArray[np.float64]
TIME_TOLERANCE_S = 1e-9


def spectral_norm(matrix: FloatArray) -> float:
    """Largest singular value ||F||_2 (0 for an empty matrix)."""
    if matrix.size == 0:
        return 0.0
    return float(np.linalg.norm(matrix, 2))


class UncertaintyProfile:
    """Base class: F(t) as a p x q matrix, piecewise constant in time."""

    shape: tuple[int, int]

    def factor(self, t_s: float) -> FloatArray:
        """F at time t_s (p x q)."""
        raise NotImplementedError


@dataclass(frozen=True)
class ConstantFactor(UncertaintyProfile):
    """F(t) = value for all t (the paper's F = I, a vertex +-I, or any fixed F)."""

    value: FloatArray
    shape: tuple[int, int]

    def factor(self, t_s: float) -> FloatArray:
        """F at time t_s."""
        del t_s
        return self.value


@dataclass(frozen=True)
class ScriptedFactor(UncertaintyProfile):
    """F(t) piecewise constant with values switched at given absolute times.

    ``times_s[i]`` is when ``values[i]`` starts; before ``times_s[0]`` F = ``initial``.
    """

    times_s: tuple[float, ...]
    values: tuple[FloatArray, ...]
    initial: FloatArray
    shape: tuple[int, int]

    def factor(self, t_s: float) -> FloatArray:
        """F at time t_s."""
        index = bisect.bisect_right(self.times_s, t_s + TIME_TOLERANCE_S) - 1
        return self.initial if index < 0 else self.values[index]


@dataclass(frozen=True)
class RandomPiecewiseConstantFactor(UncertaintyProfile):
    """Seeded random F, redrawn every ``hold_time_s``: entries uniform in [-1, 1], then scaled.

    Each draw is divided by max(1, ||F||_2) so that ||F||_2 <= 1 holds exactly. The values are
    drawn once at construction from numpy's PCG64 generator with the given seed, so the profile is
    a deterministic function of (seed, hold_time_s, duration_s).
    """

    seed: int
    hold_time_s: float
    duration_s: float
    shape: tuple[int, int]
    draws: FloatArray  # (n_intervals, p, q)

    @classmethod
    def create(
        cls, shape: tuple[int, int], seed: int, hold_time_s: float, duration_s: float
    ) -> RandomPiecewiseConstantFactor:
        """Draw all intervals for [0, duration_s]."""
        n_intervals = int(np.ceil(duration_s / hold_time_s)) + 1
        rng = np.random.default_rng(seed)
        draws = rng.uniform(-1.0, 1.0, size=(n_intervals, *shape))
        for k in range(n_intervals):
            draws[k] /= max(1.0, spectral_norm(draws[k]))
        return cls(
            seed=seed, hold_time_s=hold_time_s, duration_s=duration_s, shape=shape, draws=draws
        )

    def factor(self, t_s: float) -> FloatArray:
        """F at time t_s (the last draw is held beyond duration_s)."""
        index = int((t_s + TIME_TOLERANCE_S) // self.hold_time_s)
        index = min(max(index, 0), self.draws.shape[0] - 1)
        value: FloatArray = self.draws[index]
        return value
