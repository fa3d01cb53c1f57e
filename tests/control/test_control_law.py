"""Switching state feedback u = sat(K_j x) and V = x^T P x."""

from __future__ import annotations

import numpy as np
import pytest

from fairsep_common.design import Check, Design, SolverInfo
from fairsep_common.errors import FairsepError
from fairsep_common.feedback import SwitchingStateFeedback


def _design() -> Design:
    return Design(
        status="certified",
        mode_names=("with_fairing", "without_fairing"),
        gains={"with_fairing": np.array([[2.0, -1.0]]), "without_fairing": np.array([[0.5, 0.0]])},
        P=np.array([[2.0, 0.0], [0.0, 3.0]]),
        W=np.diag([0.5, 1 / 3]),
        region=None,
        decay_rate=0.0,
        u_max=None,
        theorem="1",
        formulation="test",
        plant="test",
        state_order=("omega_z", "alpha"),
        solver=SolverInfo("CLARABEL", "optimal", 0.0),
        checks=(Check("P_positive_definite", True, 1.0),),
        id="test",
    )


def test_gain_per_mode_and_lyapunov() -> None:
    law = SwitchingStateFeedback(_design(), None)
    out = law.command([0.1, 0.2], 1)
    assert out.delta_e_rad == pytest.approx(2 * 0.1 - 0.2)
    assert not out.saturated
    assert law.command(np.array([0.1, 0.2]), 2).delta_e_rad == pytest.approx(0.05)
    assert law.lyapunov([1.0, 2.0]) == pytest.approx(2 + 12)
    assert law.n_modes == 2


def test_saturation_keeps_the_unsaturated_value() -> None:
    law = SwitchingStateFeedback(_design(), 0.349)
    out = law.command([1.0, 0.0], 1)
    assert out.saturated
    assert out.delta_e_rad == pytest.approx(0.349)
    assert out.delta_e_unsaturated_rad == pytest.approx(2.0)
    assert law.command([-1.0, 0.0], 1).delta_e_rad == pytest.approx(-0.349)


@pytest.mark.parametrize("mode_index", [0, 3])
def test_bad_mode_index(mode_index: int) -> None:
    with pytest.raises(FairsepError, match="mode index"):
        SwitchingStateFeedback(_design(), None).command([0.0, 0.0], mode_index)


def test_bad_state_and_limit() -> None:
    with pytest.raises(FairsepError, match="2 entries"):
        SwitchingStateFeedback(_design(), None).command([0.0, 0.0, 0.0], 1)
    with pytest.raises(FairsepError, match="positive"):
        SwitchingStateFeedback(_design(), 0.0)
