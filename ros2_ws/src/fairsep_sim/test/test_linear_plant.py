"""Linear switched plant as the simulator flies it: fairsep_common's presets, Delta A = D F E.

The compiled plant against this model: test_compiled_plant.py.
"""

from __future__ import annotations

import numpy as np
import pytest

from fairsep_common.errors import PlantError
from fairsep_common.plant import load_plant
from fairsep_sim.core.uncertainty import RandomPiecewiseConstantFactor, spectral_norm


def test_paper_presets_are_read_as_printed() -> None:
    plant = load_plant("paper-3.2")
    assert plant.state_order == ("omega_z", "alpha")
    assert [m.name for m in plant.modes] == ["with_fairing", "without_fairing"]
    np.testing.assert_array_equal(plant.mode(1).A, [[-0.3563, -23.7567], [1.0, -0.0955]])
    np.testing.assert_array_equal(plant.mode(2).B, [[-74.0901], [-0.0355]])
    assert plant.uncertainty_shape == (1, 1)
    assert load_plant("paper-3.1").mode(1).A[0, 1] == 23.7567
    assert load_plant("paper-3.1").uncertainty_shape == (0, 0)
    assert load_plant("paper-3.2-nominal").uncertainty_shape == (0, 0)


def test_uncertain_state_matrix_is_a_plus_d_f_e() -> None:
    mode = load_plant("paper-3.2").mode(1)
    # Paper section 3.2 prints Delta A_1 = [[0, 2.5], [0, 0.01]] for F = I.
    np.testing.assert_allclose(mode.state_matrix(np.eye(1)) - mode.A, [[0, 2.5], [0, 0.01]])
    nominal = mode.state_matrix(None)
    np.testing.assert_array_equal(nominal, mode.A)
    assert nominal is not mode.A


def test_random_factor_is_bounded_seeded_and_piecewise_constant() -> None:
    a = RandomPiecewiseConstantFactor.create((2, 3), seed=4, hold_time_s=0.5, duration_s=10.0)
    b = RandomPiecewiseConstantFactor.create((2, 3), seed=4, hold_time_s=0.5, duration_s=10.0)
    c = RandomPiecewiseConstantFactor.create((2, 3), seed=5, hold_time_s=0.5, duration_s=10.0)
    np.testing.assert_array_equal(a.draws, b.draws)
    assert not np.array_equal(a.draws, c.draws)
    assert max(spectral_norm(d) for d in a.draws) <= 1.0 + 1e-12
    np.testing.assert_array_equal(a.factor(0.5), a.factor(0.99))
    assert not np.array_equal(a.factor(0.49), a.factor(0.5))


def test_unknown_preset_and_bad_mode_index() -> None:
    with pytest.raises(
        PlantError, match=r"plant 'nope' is neither a preset \(paper-3\.1, paper-3\.2"
    ):
        load_plant("nope")
    with pytest.raises(PlantError, match="mode index 3"):
        load_plant("paper-3.1").mode(3)
