"""The switching state-feedback gains K_j and their law u = sat(K_j x) (paper eq. 15).

The gains and the common Lyapunov function of a design, flown by
:class:`fairsep_common.supervisor.SwitchingSupervisor` in the controller node (and so in replay),
in the ROS-free closed-loop simulation and (its gains as arrays) in the batch simulator. The law
itself is :mod:`fairsep_common.control_law`'s (:meth:`SwitchingStateFeedback.command` calls it).
It holds no state: the active mode j is an input, so the caller decides when to switch (at
separation), and the integrator xi of a design with integral action (three states) is the
caller's (:class:`fairsep_common.supervisor.SwitchingSupervisor`); this object only carries what
the law needs for it: T (:attr:`SwitchingStateFeedback.integrator_period_s`) and the integral's
row of P (:attr:`SwitchingStateFeedback.p_integral_row`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from fairsep_common.control_law import feedback, saturate
from fairsep_common.design import Design
from fairsep_common.errors import FairsepError

__all__ = ["ControlOutput", "SwitchingStateFeedback"]

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class ControlOutput:
    """One control evaluation.

    Attributes:
        u: command after saturation, shape (m,) [rad].
        u_unsaturated: K_j x before saturation, shape (m,) [rad].
        saturated: True when any component was clipped at the limit.
    """

    u: FloatArray
    u_unsaturated: FloatArray
    saturated: bool

    @property
    def delta_e_rad(self) -> float:
        """The single elevator command u[0] [rad] (single-input plants)."""
        return float(self.u[0])

    @property
    def delta_e_unsaturated_rad(self) -> float:
        """The single unsaturated command u_unsaturated[0] [rad] (single-input plants)."""
        return float(self.u_unsaturated[0])


class SwitchingStateFeedback:
    """u = sat(K_j x) with the gains of a design; V = x^T P x is its Lyapunov function.

    Args:
        design: a design with gains and P (normally loaded from a gains file).
        u_limit_rad: symmetric saturation limit |u| <= u_limit [rad], or None for none.

    Raises:
        FairsepError: the design has no gains/P, or the limit is not positive.
    """

    def __init__(self, design: Design, u_limit_rad: float | None) -> None:
        if design.P is None or not design.gains:
            raise FairsepError(f"design {design.id or '(unnamed)'} has no gains to fly")
        gains = tuple(np.array(design.gains[name], dtype=np.float64) for name in design.mode_names)
        P = np.array(design.P, dtype=np.float64)
        self._setup(gains, P, u_limit_rad)
        self.mode_names = design.mode_names
        self.design_id = design.id
        if self._n > 2:
            if design.integrator is None or self._n != 3:
                raise FairsepError(
                    f"design {design.id or '(unnamed)'} has {self._n} states but no integrator"
                    " (the law flies [omega_z, alpha] or [omega_z, alpha, alpha_integral])"
                )
            self.integrator_period_s = design.integrator.period_s
            self.p_integral_row = np.ascontiguousarray(P[2], dtype=np.float64)

    @classmethod
    def from_gains(
        cls, gains: Sequence[npt.ArrayLike], u_limit_rad: float | None = None
    ) -> SwitchingStateFeedback:
        """The law of bare gains K_1..K_N (no design, no P: :meth:`lyapunov` returns nan).

        For development gains (e.g. an LQR) flown by the ROS-free simulations; the modes are
        named ``mode1`` .. ``modeN``.

        Args:
            gains: K_j (m x n, or a length-n row for one input) in mode order.
            u_limit_rad: symmetric saturation limit [rad], or None for none.

        Raises:
            FairsepError: no gains, gains of different or empty shapes, non-finite entries, or a
                non-positive limit.
        """
        rows = tuple(np.atleast_2d(np.array(k, dtype=np.float64)) for k in gains)
        if not rows or rows[0].ndim != 2 or rows[0].size == 0:
            raise FairsepError("from_gains needs at least one non-empty gain K_j")
        if any(k.shape != rows[0].shape for k in rows):
            shapes = [k.shape for k in rows]
            raise FairsepError(f"every gain K_j must have the same shape, got {shapes}")
        if rows[0].shape[1] != 2:
            raise FairsepError(
                f"bare gains K_j act on [omega_z, alpha] (2 columns), got {rows[0].shape[1]};"
                " a design with integral action needs its P and period (a Design)"
            )
        if not all(np.all(np.isfinite(k)) for k in rows):
            raise FairsepError("gains K_j must be finite")
        law = cls.__new__(cls)
        law._setup(rows, None, u_limit_rad)
        law.mode_names = tuple(f"mode{j}" for j in range(1, len(rows) + 1))
        law.design_id = ""
        return law

    def _setup(
        self, gains: tuple[FloatArray, ...], P: FloatArray | None, u_limit_rad: float | None
    ) -> None:
        if u_limit_rad is not None and not (np.isfinite(u_limit_rad) and u_limit_rad > 0.0):
            raise FairsepError(f"u_limit_rad must be positive, got {u_limit_rad}")
        self._gains = gains
        self._P = P
        self._n = int(gains[0].shape[1]) if P is None else int(P.shape[0])
        self.u_limit_rad = u_limit_rad
        #: T of the integrator [s] (nan: no integrator).
        self.integrator_period_s = float("nan")
        #: The integral's row of P, [P_xi,omega, P_xi,alpha, P_xixi] (zeros: no integrator).
        self.p_integral_row = np.zeros(3)

    @property
    def has_integrator(self) -> bool:
        """True when the state is [omega_z, alpha, alpha_integral] (xi flown by the law)."""
        return self._n == 3

    @property
    def n_modes(self) -> int:
        """Number of modes (valid mode indices are 1..n_modes)."""
        return len(self._gains)

    def _state(self, x: npt.ArrayLike) -> FloatArray:
        state = np.asarray(x, dtype=np.float64).ravel()
        if state.shape != (self._n,):
            raise FairsepError(f"state must have {self._n} entries, got {state.shape}")
        return state

    def gain(self, mode_index: int) -> FloatArray:
        """K_j of the 1-based mode j, shape (m, n) (read-only).

        Raises:
            FairsepError: unknown mode index.
        """
        if not 1 <= mode_index <= len(self._gains):
            raise FairsepError(f"mode index {mode_index} outside 1..{len(self._gains)}")
        gain = self._gains[mode_index - 1].view()
        gain.setflags(write=False)
        return gain

    def command(self, x: npt.ArrayLike, mode_index: int) -> ControlOutput:
        """u = K_j x saturated at the limit (control_law.feedback and saturate per input).

        Args:
            x: state [omega_z (rad/s), alpha (rad)] (or the plant's state order, e.g. with the
                integral state last).
            mode_index: 1-based mode j (1 = with fairing, 2 = without for the paper plants).

        Returns:
            The saturated and unsaturated commands.

        Raises:
            FairsepError: unknown mode index or wrong state size.
        """
        gain = self.gain(mode_index)
        state = self._state(x)
        raw = np.array([feedback(row, state) for row in gain], dtype=np.float64)
        if self.u_limit_rad is None:
            return ControlOutput(raw, raw.copy(), False)
        limit = self.u_limit_rad
        clipped = np.array([saturate(float(u), limit) for u in raw], dtype=np.float64)
        return ControlOutput(clipped, raw, bool(np.any(clipped != raw)))

    def lyapunov(self, x: npt.ArrayLike) -> float:
        """V = z^T P z of the common Lyapunov function over the full state z [-] (nan: no P)."""
        state = self._state(x)
        if self._P is None:
            return float("nan")
        return float(state @ self._P @ state)
