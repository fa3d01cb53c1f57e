"""The input-to-state (ISS) form of the certified V bounds, from recorded inputs (ROS-free).

docs/mismatch.md, "Input-to-state bound". With the common P and an additive input g(t) to the
linear loop about the flown operating point x0(t), dx = x - x0, dx' = L dx + g:

    V' = dx^T (L^T P + P L) dx + 2 dx^T P g <= r V + eps V + (1/eps) g^T P g     (any eps > 0)

(Young's inequality in the P inner product), r = -2d on matched stretches (the certified decay)
and r = beta_ij in a mismatch window (the certified growth). By Gronwall, for every eps > 0,

    V(t) <= e^{(r+eps)(t-t_s)} V(t_s) + (1/eps) int_{t_s}^t e^{(r+eps)(t-s)} g(s)^T P g(s) ds,

so the pointwise minimum over a fixed grid of eps is a bound too. The recorded inputs:
g = g_w + g_x0, g_w the separation loads' direct state rates (AeroDisturbance.state_rate_*, one
sample per step) and g_x0 = -dx0/dt, the drift of the operating point flown, as the forward
difference of x0 over each control period (its exact mean over the period). The integral is the
trapezoidal rule per period of e^{(r+eps)(t_{k+1}-s)} |g(s)|_P^2 with g_w sampled at both ends and
the period's g_x0 (exact for an input constant over the period), evaluated in closed form over
short blocks of steps (:func:`iss_bound`).
"""

from __future__ import annotations

from typing import Final

import numpy as np
from numpy.typing import NDArray

__all__ = ["EPS_GRID_1_S", "interval_inputs", "iss_bound"]

FloatArray = NDArray[np.float64]

#: Largest exponent |r + eps| (t - t_s) inside one block of the closed-form evaluation.
BLOCK_EXPONENT: Final = 50.0

#: The fixed grid of Young's eps [1/s]: 25 values, 1e-3 to 1e3, logarithmically spaced.
EPS_GRID_1_S: Final[tuple[float, ...]] = tuple(float(v) for v in np.logspace(-3.0, 3.0, 25))


def interval_inputs(
    t: FloatArray, load_rates: FloatArray, x0: FloatArray, P: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """|g|_P^2 at both ends of every control period, and the drift input per period.

    Args:
        t: step times (n,) [s].
        load_rates: g_w per step (n, 2) [rad/s^2, rad/s].
        x0: the operating point flown at each step (n, 2) [rad/s, rad].
        P: the Lyapunov matrix (2, 2).

    Returns:
        (G_start, G_end, g_x0): (n - 1,) values of g^T P g at the start and the end of each
        period with g = g_w(t_k or t_k+1) + g_x0 of the period, and g_x0 (n - 1, 2).
    """
    h = np.diff(t)
    drift = -np.diff(x0, axis=0) / h[:, None]
    start = load_rates[:-1] + drift
    end = load_rates[1:] + drift
    g_start = np.einsum("ki,ij,kj->k", start, P, start)
    g_end = np.einsum("ki,ij,kj->k", end, P, end)
    return g_start, g_end, drift


def iss_bound(
    t: FloatArray,
    v_start: float,
    g_start: FloatArray,
    g_end: FloatArray,
    rate_1_s: float,
    *,
    eps_grid: tuple[float, ...] = EPS_GRID_1_S,
) -> tuple[FloatArray, FloatArray]:
    """min over eps of e^{(r+eps)(t-t_s)} V(t_s) + (1/eps) int e^{(r+eps)(t-s)} |g(s)|_P^2 ds.

    The exact one-period recursion B_{k+1} = e^{a h_k} B_k + I_k / eps, a = r + eps,
    I_k = h_k / 2 (e^{a h_k} G_start,k + G_end,k) (the module docstring), for all eps at once. It
    is evaluated in closed form over blocks of steps, B_j = E_j (B_s + sum_{k=s}^{j-1} c_k /
    E_{k+1}) with E_j = e^{a (t_j - t_s)} from the block's first step s and c_k = I_k / eps,
    the blocks short enough that |a| (t_j - t_s) <= BLOCK_EXPONENT (no overflow).

    Args:
        t: step times of one stretch (n,), t[0] = t_s [s].
        v_start: V(t_s).
        g_start, g_end: (n - 1,) from :func:`interval_inputs`.
        rate_1_s: r, the certified rate of V without input (-2d, or beta_ij) [1/s].
        eps_grid: the eps values [1/s].

    Returns:
        (bound (n,), eps (n,)): the bound at each step (bound[0] = V(t_s)) and the eps that
        attains it there.
    """
    eps = np.asarray(eps_grid, dtype=np.float64)
    a = rate_1_s + eps
    n = t.size
    out = np.empty((n, eps.size))
    out[0] = v_start
    h = np.diff(t)
    growth = np.exp(np.outer(h, a))  # (n - 1, n_eps)
    c = 0.5 * h[:, None] * (growth * g_start[:, None] + g_end[:, None]) / eps
    span_s = BLOCK_EXPONENT / float(np.max(np.abs(a)))
    first = 0
    with np.errstate(over="ignore"):  # a large eps's bound may overflow to inf: never the min
        while first < n - 1:
            last = int(np.searchsorted(t, t[first] + span_s, side="right")) - 1
            last = min(max(last, first + 1), n - 1)
            tau = t[first + 1 : last + 1] - t[first]
            exponent = np.outer(tau, a)  # E_j for j = first+1..last
            scaled = np.cumsum(c[first:last] * np.exp(-exponent), axis=0)
            out[first + 1 : last + 1] = np.exp(exponent) * (out[first] + scaled)
            first = last
    best = np.argmin(out, axis=1)
    bound: FloatArray = out[np.arange(n), best]
    return bound, eps[best]
