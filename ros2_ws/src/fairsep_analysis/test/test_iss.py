"""fairsep_analysis.iss: the ISS bound of a linear loop flown about a moving operating point.

A certified loop x' = L (x - x0(t)) (P, decay 2d from a Lyapunov equation) flown about an
operating point that moves at a constant rate: V = dx^T P dx starts at 0 and grows, so the
disturbance-free bound V(t_s) e^{-2d (t - t_s)} = 0 fails at once; with the drift as the input,
g_x0 = -dx0/dt, the ISS bound holds at every step. Without input the ISS bound is the
disturbance-free one (up to the smallest eps of the grid).
"""

from __future__ import annotations

import numpy as np

from fairsep_analysis.iss import EPS_GRID_1_S, interval_inputs, iss_bound

L = np.array([[-3.0, -8.0], [1.0, -1.5]])
H_S = 0.001


def _expm(M: np.ndarray) -> np.ndarray:
    """exp(M) of a diagonalisable matrix (numpy only; the package does not depend on scipy)."""
    values, vectors = np.linalg.eig(M)
    result: np.ndarray = np.real(vectors @ np.diag(np.exp(values)) @ np.linalg.inv(vectors))
    return result


def _certified() -> tuple[np.ndarray, float]:
    """P with L^T P + P L = -I, and the decay rate r: L^T P + P L <= r P."""
    n = L.shape[0]
    kron = np.kron(np.eye(n), L.T) + np.kron(L.T, np.eye(n))
    P = np.linalg.solve(kron, -np.eye(n).reshape(-1)).reshape(n, n)
    P = 0.5 * (P + P.T)
    assert np.allclose(L.T @ P + P @ L, -np.eye(n))
    root = np.linalg.cholesky(np.linalg.inv(P))
    M = root.T @ (L.T @ P + P @ L) @ root
    return P, float(np.max(np.linalg.eigvalsh(M)))


def test_a_moving_operating_point_breaks_the_decay_bound_and_meets_the_iss_bound() -> None:
    P, r = _certified()
    assert r < 0.0
    t = np.arange(0.0, 3.0 + H_S / 2, H_S)
    rate = np.array([0.0, 2e-3])  # x0 moves: alpha0 rises at 2 mrad/s
    x0 = t[:, None] * rate[None, :]
    # Exact flight of x' = L (x - x0(t)) from x = x0(0): dx' = L dx - rate, so
    # dx(t + h) = e^{L h} dx(t) + L^-1 (e^{L h} - I) (-rate).
    transition = _expm(L * H_S)
    forced = np.linalg.solve(L, (transition - np.eye(2)) @ -rate)
    dx = np.zeros((t.size, 2))
    for k in range(t.size - 1):
        dx[k + 1] = transition @ dx[k] + forced
    v = np.einsum("ki,ij,kj->k", dx, P, dx)
    decay_bound = v[0] * np.exp(r * t)
    assert np.all(v[1:] > decay_bound[1:] + 1e-12)  # the disturbance-free bound fails
    g_start, g_end, drift = interval_inputs(t, np.zeros((t.size, 2)), x0, P)
    np.testing.assert_allclose(drift, np.broadcast_to(-rate, drift.shape), rtol=1e-9)
    bound, eps = iss_bound(t, float(v[0]), g_start, g_end, r)
    assert np.all(v <= bound * (1.0 + 1e-12))  # the ISS bound holds
    assert bound[-1] < 20.0 * v[-1]  # and is not vacuous
    assert set(eps[1:]) <= set(EPS_GRID_1_S)
    # The same bound against a drift it does not know fails.
    bound_without, _ = iss_bound(t, float(v[0]), np.zeros(t.size - 1), np.zeros(t.size - 1), r)
    assert np.any(v > bound_without)


def test_without_input_it_is_the_disturbance_free_bound() -> None:
    _, r = _certified()
    t = np.arange(0.0, 2.0 + H_S / 2, H_S)
    zero = np.zeros(t.size - 1)
    bound, eps = iss_bound(t, 0.3, zero, zero, r)
    np.testing.assert_allclose(bound, 0.3 * np.exp((r + EPS_GRID_1_S[0]) * t), rtol=1e-9)
    assert np.all(eps == EPS_GRID_1_S[0])
    assert np.all(bound >= 0.3 * np.exp(r * t))
