"""Dynamics of the linear switched plant with a disturbance input, for the simulator.

Implements, for mode j (1 = with fairing, 2 = without),

    x_dot = (A_j + D_j F(t) E_j) x + B_j u + w(t)        (paper eqs. 10-13 and section 2.4)

with x = [omega_z (rad/s), alpha (rad)], u = delta_e (rad), F(t) a p x q matrix with
||F||_2 <= 1 and w(t) an additive disturbance already expressed as a state-derivative increment
(see ``fairsep_sim.core.simulation`` for how the separation loads map into w). The plant is the
one model and loader of the project, :class:`fairsep_common.plant.SwitchedPlant`
(:func:`fairsep_common.plant.load_plant`); the simulator's extra requirements on it (state order
[omega_z, alpha], two modes, one input, one F shape for all modes) are checked where a scenario
is loaded (:func:`fairsep_sim.core.scenario.load_scenario`).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from fairsep_common.plant import SwitchedPlant

__all__ = ["batch_derivative", "derivative"]

FloatArray = npt.NDArray[np.float64]


def derivative(
    plant: SwitchedPlant,
    mode_index: int,
    x: FloatArray,
    u: FloatArray,
    *,
    factor: FloatArray | None = None,
    disturbance: FloatArray | None = None,
) -> FloatArray:
    """x_dot = (A_j + D_j F E_j) x + B_j u + w for one state vector.

    Args:
        plant: the switched plant.
        mode_index: 1-based mode j.
        x: state (n,) [omega_z rad/s, alpha rad].
        u: input (m,) [delta_e rad].
        factor: F (p, q) or None.
        disturbance: additive state-derivative increment w (n,) or None.

    Returns:
        The state derivative (n,).
    """
    mode = plant.mode(mode_index)
    x_dot: FloatArray = mode.state_matrix(factor) @ x + mode.B @ u
    if disturbance is not None:
        x_dot = x_dot + disturbance
    return x_dot


def batch_derivative(
    plant: SwitchedPlant,
    mode_index: int,
    x: FloatArray,
    u: FloatArray,
    *,
    factor: FloatArray | None = None,
    disturbance: FloatArray | None = None,
) -> FloatArray:
    """Vectorised x_dot for N runs at once (Monte Carlo).

    Args:
        plant: the switched plant.
        mode_index: 1-based mode j, common to all runs.
        x: states (N, n).
        u: inputs (N, m).
        factor: per-run F (N, p, q), or None.
        disturbance: additive increment w, (n,) common or (N, n) per run, or None.

    Returns:
        The derivatives (N, n).
    """
    mode = plant.mode(mode_index)
    x_dot: FloatArray = x @ mode.A.T + u @ mode.B.T
    if factor is not None and factor.size and mode.D is not None and mode.E is not None:
        e_x = x @ mode.E.T  # (N, q)
        f_e_x = np.einsum("kpq,kq->kp", factor, e_x)  # (N, p)
        x_dot = x_dot + f_e_x @ mode.D.T
    if disturbance is not None:
        x_dot = x_dot + disturbance
    return x_dot
