"""Fixed-step classical Runge-Kutta (RK4) integration, deterministic by construction.

No adaptive step, no randomness, no parallel reduction: the same inputs give bit-identical
outputs on the same platform. ``rk4_step`` works on numpy arrays of any shape (single runs or a
batch of N runs); ``rk4_integrate`` repeats it for a fixed number of substeps.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import numpy.typing as npt

__all__ = ["Derivative", "rk4_integrate", "rk4_step"]

FloatArray = npt.NDArray[np.float64]
Derivative = Callable[[float, FloatArray], FloatArray]
"""f(t, x) -> x_dot, same shape as x."""


def rk4_step(f: Derivative, t_s: float, x: FloatArray, h_s: float) -> FloatArray:
    """One classical RK4 step of size h_s from (t_s, x).

    Args:
        f: derivative f(t, x).
        t_s: time at the start of the step (s).
        x: state at t_s.
        h_s: step size (s).

    Returns:
        The state at t_s + h_s (local error O(h^5), global O(h^4)).
    """
    half = 0.5 * h_s
    k1 = f(t_s, x)
    k2 = f(t_s + half, x + half * k1)
    k3 = f(t_s + half, x + half * k2)
    k4 = f(t_s + h_s, x + h_s * k3)
    result: FloatArray = x + (h_s / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    return result


def rk4_integrate(
    f: Derivative, t_s: float, x: FloatArray, period_s: float, substeps: int
) -> FloatArray:
    """Integrate over one period with ``substeps`` equal RK4 steps.

    Substep i starts at t_s + i * (period_s / substeps) (computed by multiplication, not by
    accumulation, so the time grid is identical however the run is split).
    """
    h_s = period_s / substeps
    for i in range(substeps):
        x = rk4_step(f, t_s + i * h_s, x, h_s)
    return x
