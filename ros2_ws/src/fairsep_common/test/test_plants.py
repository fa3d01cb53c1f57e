"""Plant presets and user plant files: loading, validation, stabilisability."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from fairsep_common.errors import PlantError
from fairsep_common.plant import is_stabilisable, load_plant


def test_presets_are_the_printed_matrices() -> None:
    unstable = load_plant("paper-3.1")
    stable = load_plant("paper-3.2")
    assert unstable.mode_names == ("with_fairing", "without_fairing")
    assert unstable.state_order == ("omega_z", "alpha")
    assert (unstable.n_states, unstable.n_inputs) == (2, 1)
    # The two sections differ only in the sign of A(1,2) (PAPER_NOTES.md).
    assert unstable.modes[0].A[0, 1] == 23.7567
    assert stable.modes[0].A[0, 1] == -23.7567
    assert unstable.modes[1].A[0, 1] == 9.2644
    assert stable.modes[1].A[0, 1] == -9.2644
    assert not unstable.is_uncertain
    assert stable.is_uncertain
    assert stable.modes[0].D is not None and stable.modes[0].E is not None
    assert stable.modes[1].D is not None and stable.modes[1].E is not None
    np.testing.assert_array_equal(stable.modes[0].D @ stable.modes[0].E, [[0, 2.5], [0, 0.01]])
    np.testing.assert_array_equal(stable.modes[1].D @ stable.modes[1].E, [[0, 2.0], [0, 0.009]])
    # 3.1 is statically unstable with the fairing, 3.2 is stable.
    assert np.max(np.linalg.eigvals(unstable.modes[0].A).real) > 0
    assert np.max(np.linalg.eigvals(stable.modes[0].A).real) < 0


def test_nominal_drops_the_uncertainty() -> None:
    nominal = load_plant("paper-3.2").nominal()
    assert not nominal.is_uncertain
    assert nominal.name == "paper-3.2-nominal"


def _write(tmp_path: Path, data: object) -> str:
    path = tmp_path / "plant.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    return str(path)


def test_user_plant_with_three_states_two_inputs(tmp_path: Path) -> None:
    data = {
        "name": "three",
        "modes": [
            {"name": "a", "A": np.diag([1.0, 2.0, 3.0]).tolist(), "B": [[1, 0], [0, 1], [1, 1]]},
            {"name": "b", "A": (-np.eye(3)).tolist(), "B": [[1, 0], [0, 1], [0, 0]]},
        ],
    }
    plant = load_plant(_write(tmp_path, data))
    assert (plant.n_states, plant.n_inputs, len(plant.modes)) == (3, 2, 2)
    assert plant.state_order == ("x1", "x2", "x3")
    assert plant.name == "three"


@pytest.mark.parametrize(
    ("modes", "message"),
    [
        ([{"name": "a", "A": [[1, 0]], "B": [[1]]}], "square"),
        ([{"name": "a", "A": [[1, 0], [0, 1]], "B": [[1]]}], "B must be 2x1"),
        ([{"name": "a", "A": [[1, float("nan")], [0, 1]], "B": [[1], [0]]}], "non-finite"),
        ([{"name": "a", "A": [[0, 0], [0, 0]], "B": [[1], [0]], "D": [[1], [0]]}], "both D and E"),
        ([{"name": "a", "A": [[-1, 0], [0, -1]], "B": [[1], [0]], "E": [[1, 0, 0]]}], "both D"),
        ([{"name": "bad name", "A": [[-1]], "B": [[1]]}], "identifier"),
        ([{"name": "a", "A": "x", "B": [[1]]}], "numeric"),
        ([], "non-empty"),
    ],
)
def test_malformed_plants_are_refused(tmp_path: Path, modes: object, message: str) -> None:
    with pytest.raises(PlantError, match=message):
        load_plant(_write(tmp_path, {"modes": modes}))


def test_unstabilisable_mode_is_named(tmp_path: Path) -> None:
    data = {
        "modes": [
            {"name": "fine", "A": [[-1, 0], [0, -2]], "B": [[1], [0]]},
            # x2 is unstable (eigenvalue +0.5) and B does not reach it.
            {"name": "stuck", "A": [[-1, 0], [0, 0.5]], "B": [[1], [0]]},
        ]
    }
    with pytest.raises(PlantError, match=r"mode 'stuck' cannot be stabilised.*0\.5"):
        load_plant(_write(tmp_path, data))


def test_uncontrollable_but_stable_mode_is_accepted(tmp_path: Path) -> None:
    data = {"modes": [{"name": "ok", "A": [[1, 0], [0, -3]], "B": [[1], [0]]}]}
    assert load_plant(_write(tmp_path, data)).modes[0].name == "ok"


def test_pbh_test() -> None:
    assert is_stabilisable(np.array([[1.0, 1.0], [0.0, 1.0]]), np.array([[0.0], [1.0]]))[0]
    ok, eigenvalue = is_stabilisable(np.array([[2.0, 0.0], [0.0, -1.0]]), np.array([[0.0], [1.0]]))
    assert not ok and eigenvalue == pytest.approx(2.0)


def test_unknown_preset_lists_the_presets() -> None:
    with pytest.raises(PlantError, match=r"paper-3\.1, paper-3\.2"):
        load_plant("paper-9.9")


def test_nominal_suffix_spec() -> None:
    plant = load_plant("paper-3.2-nominal")
    assert not plant.is_uncertain
    assert plant.name == "paper-3.2-nominal"
    np.testing.assert_array_equal(plant.modes[0].A, load_plant("paper-3.2").modes[0].A)
