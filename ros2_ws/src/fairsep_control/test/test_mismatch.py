"""Mismatch certificate (docs/mismatch.md): beta_ij of the mismatched pairs and tau_max.

The growth rates are recomputed here with numpy alone from the P and K_j that were written out:
for the scalar uncertainty of paper-3.2 the largest eigenvalue is convex in F, so its maximum
over F in [-1, 1] is at a vertex (an independent route to the Petersen-lemma value).
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from fairsep_common.design import (
    MISMATCH_WINDOW_FACTOR,
    Design,
    design_from_dict,
    design_id,
    design_to_dict,
)
from fairsep_common.errors import DesignError
from fairsep_common.gains_file import (
    design_from_parameters,
    design_to_parameters,
    load_gains_yaml,
    write_gains_yaml,
)
from fairsep_common.plant import SwitchedPlant, load_plant
from fairsep_control.core.synthesis import (
    Disk,
    paper_disk_design_request,
    synthesize,
    synthesize_request,
)
from fairsep_control.synthesize_cli import main

#: Written before the mismatch certificate existed (no ``mismatch`` key).
GAINS_WRITTEN_BEFORE = Path(__file__).parent / "data" / "gains_paper-3.1_theorem-2.yaml"


def numpy_growth_rate(plant: SwitchedPlant, i: int, j: int, P: Any, gains: Any) -> float:
    """max over the F vertices of lambda_max(P^-1/2 (L^T P + P L) P^-1/2) (numpy only).

    L = A_i + D_i F E_i + B_i K_j; modes 1-based.
    """
    mode, gain_mode = plant.modes[i - 1], plant.modes[j - 1]
    P = np.asarray(P, dtype=float)
    values, vectors = np.linalg.eigh(P)
    inverse_root = (vectors / np.sqrt(values)) @ vectors.T
    nominal = mode.A + mode.B @ np.asarray(gains[gain_mode.name], dtype=float)
    D, E = mode.D, mode.E
    vertices = [np.zeros((1, 1))] if D is None else [np.array([[-1.0]]), np.array([[1.0]])]
    rates = []
    for F in vertices:
        L = nominal if D is None or E is None else nominal + D @ F @ E
        rates.append(np.max(np.linalg.eigvalsh(inverse_root @ (L.T @ P + P @ L) @ inverse_root)))
    return float(max(rates))


@pytest.fixture(scope="module")
def default_design() -> Design:
    design = synthesize_request(paper_disk_design_request())
    assert design.status == "certified"
    return design


def test_default_design_reports_both_mismatched_pairs(default_design: Design) -> None:
    mismatch = default_design.mismatch
    assert mismatch is not None and mismatch.required_window_s is None
    assert [(p.plant_mode, p.gain_mode) for p in mismatch.pairs] == [(1, 2), (2, 1)]
    plant = load_plant(default_design.plant)
    for pair in mismatch.pairs:
        expected = numpy_growth_rate(
            plant, pair.plant_mode, pair.gain_mode, default_design.P, default_design.gains
        )
        assert pair.growth_rate == pytest.approx(expected, rel=1e-6, abs=1e-9)
    # The numbers: 4.3 1/s (fairing, second gains) and 13.7 1/s (the mirror pair).
    assert mismatch.growth_rate(1, 2) == pytest.approx(4.3, abs=0.05)
    assert mismatch.growth_rate(2, 1) == pytest.approx(13.7, abs=0.05)
    worst = max(p.growth_rate for p in mismatch.pairs)
    assert mismatch.tau_max_s == pytest.approx(math.log(MISMATCH_WINDOW_FACTOR) / worst)


def test_mismatch_is_optional_and_covered_by_the_id(default_design: Design) -> None:
    mapping = design_to_dict(default_design)
    assert set(mapping["mismatch"]) == {
        "plant_modes",
        "gain_modes",
        "growth_rates",
        "window_factor",
        "required_window_s",
    }
    # The analysis bounds V growth with the stored rates: dropping them is an edit.
    without = {key: value for key, value in mapping.items() if key != "mismatch"}
    with pytest.raises(DesignError, match=r"field id \w+ does not match the contents"):
        design_from_dict(without)
    assert design_from_dict(mapping).mismatch == default_design.mismatch
    old = load_gains_yaml(GAINS_WRITTEN_BEFORE)
    assert old.mismatch is None
    assert design_id(old) == old.id


def test_mismatch_round_trips_through_file_and_parameters(
    tmp_path: Path, default_design: Design
) -> None:
    path = tmp_path / "gains.yaml"
    write_gains_yaml(default_design, path)
    assert load_gains_yaml(path).mismatch == default_design.mismatch
    parameters = {
        name: tuple(value) if isinstance(value, list) else value
        for name, value in design_to_parameters(default_design).items()
    }
    assert design_from_parameters(parameters).mismatch == default_design.mismatch


def test_cli_json_agrees_with_numpy_from_the_written_gains(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "gains.yaml"
    code = main(["--design", "paper-3.2-disk", "--out", str(out), "--json"])
    report = json.loads(capsys.readouterr().out)
    assert code == 0
    written = load_gains_yaml(out)
    plant = load_plant(written.plant)
    pairs = report["mismatch"]["pairs"]
    assert [(p["plant_mode"], p["gain_mode"]) for p in pairs] == [(1, 2), (2, 1)]
    rates = []
    for pair in pairs:
        rate = numpy_growth_rate(
            plant, pair["plant_mode"], pair["gain_mode"], written.P, written.gains
        )
        assert pair["growth_rate"] == pytest.approx(rate, rel=1e-6, abs=1e-9)
        rates.append(rate)
    assert report["mismatch"]["tau_max_s"] == pytest.approx(1.0 / max(rates), rel=1e-6)


def test_mismatch_window_0_12_is_certified(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "gains.yaml"
    args = ["--plant", "paper-3.1", "--theorem", "2", "--disk", "0.5", "2"]
    code = main([*args, "--mismatch-window", "0.12", "--out", str(out), "--json"])
    report = json.loads(capsys.readouterr().out)
    assert code == 0, report["message"]
    assert report["mismatch"]["tau_max_s"] >= 0.12
    assert report["mismatch"]["required_window_s"] == 0.12
    names = {check["name"]: check for check in report["checks"]}
    assert {"mismatch_window:1|2", "mismatch_window:2|1"} <= set(names)
    assert all(check["passed"] for check in report["checks"])
    written = load_gains_yaml(out)
    plant = load_plant(written.plant)
    for i, j in ((1, 2), (2, 1)):
        rate = numpy_growth_rate(plant, i, j, written.P, written.gains)
        assert math.exp(rate * 0.12) <= MISMATCH_WINDOW_FACTOR
    # Without the option the same problem does not certify the window.
    code = main([*args, "--json"])
    free = json.loads(capsys.readouterr().out)
    assert code == 0
    assert free["mismatch"]["tau_max_s"] < 0.12


def test_mismatch_window_on_an_uncertain_plant_is_robust() -> None:
    design = synthesize("paper-3.2", "3", mismatch_window_s=0.12)
    assert design.status == "certified", design.message
    assert design.mismatch is not None and design.mismatch.tau_max_s >= 0.12
    plant = load_plant("paper-3.2")
    for pair in design.mismatch.pairs:
        rate = numpy_growth_rate(plant, pair.plant_mode, pair.gain_mode, design.P, design.gains)
        assert rate * 0.12 <= 1.0


def test_an_impossible_window_is_infeasible_not_uncertified() -> None:
    design = synthesize("paper-3.2", "4-corrected", Disk(0.5, 2.0), mismatch_window_s=0.12)
    assert design.status == "infeasible"


@pytest.mark.parametrize("window", [0.0, -1.0, math.inf, math.nan])
def test_bad_windows_are_refused(window: float) -> None:
    with pytest.raises(Exception, match="mismatch window"):
        synthesize("paper-3.1", "1", mismatch_window_s=window)
