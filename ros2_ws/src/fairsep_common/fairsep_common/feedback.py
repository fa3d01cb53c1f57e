"""The switching state-feedback law u = K_j x with elevator saturation (paper eq. 15).

The same object runs in the controller node, in the batch simulator and in replay. It holds no
state: the active mode j is an input, so the caller decides when to switch (at separation).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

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
        if u_limit_rad is not None and not (np.isfinite(u_limit_rad) and u_limit_rad > 0.0):
            raise FairsepError(f"u_limit_rad must be positive, got {u_limit_rad}")
        self._gains = tuple(
            np.array(design.gains[name], dtype=np.float64) for name in design.mode_names
        )
        self._P = np.array(design.P, dtype=np.float64)
        self._n = self._P.shape[0]
        self.u_limit_rad = u_limit_rad
        self.mode_names = design.mode_names
        self.design_id = design.id

    @property
    def n_modes(self) -> int:
        """Number of modes (valid mode indices are 1..n_modes)."""
        return len(self._gains)

    def _state(self, x: npt.ArrayLike) -> FloatArray:
        state = np.asarray(x, dtype=np.float64).ravel()
        if state.shape != (self._n,):
            raise FairsepError(f"state must have {self._n} entries, got {state.shape}")
        return state

    def command(self, x: npt.ArrayLike, mode_index: int) -> ControlOutput:
        """u = K_j x saturated at the limit.

        Args:
            x: state [omega_z (rad/s), alpha (rad)] (or the plant's state order).
            mode_index: 1-based mode j (1 = with fairing, 2 = without for the paper plants).

        Returns:
            The saturated and unsaturated commands.

        Raises:
            FairsepError: unknown mode index or wrong state size.
        """
        if not 1 <= mode_index <= len(self._gains):
            raise FairsepError(f"mode index {mode_index} outside 1..{len(self._gains)}")
        raw = self._gains[mode_index - 1] @ self._state(x)
        if self.u_limit_rad is None:
            return ControlOutput(raw, raw.copy(), False)
        clipped = np.clip(raw, -self.u_limit_rad, self.u_limit_rad)
        return ControlOutput(clipped, raw, bool(np.any(clipped != raw)))

    def lyapunov(self, x: npt.ArrayLike) -> float:
        """V = x^T P x of the common Lyapunov function [-]."""
        state = self._state(x)
        return float(state @ self._P @ state)
