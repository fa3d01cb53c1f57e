"""Gains YAML: ROS 2 parameter-file layout and exact round trip."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from fairsep_common.design import Design, Disk
from fairsep_common.errors import GainFileError
from fairsep_common.gains_file import load_gains_yaml, write_gains_yaml
from fairsep_control.core.synthesis import synthesize


@pytest.fixture(scope="module")
def design() -> Design:
    result = synthesize(
        "paper-3.2",
        "4-corrected",
        Disk(0.5, 2.0),
        "min-gain",
        u_max=0.349,
        x0_set=[[np.deg2rad(1.0), 0.0]],
    )
    assert result.status == "certified"
    return result


def _walk(value: Any) -> list[Any]:
    if isinstance(value, dict):
        return [value, *[item for v in value.values() for item in _walk(v)]]
    return [value]


def test_file_is_a_ros2_parameter_file(tmp_path: Path, design: Design) -> None:
    path = tmp_path / "gains.yaml"
    write_gains_yaml(design, path)
    document = yaml.safe_load(path.read_text())
    assert list(document) == ["/**"]  # any node name (-r __node:=...) reads it
    gain_set = document["/**"]["ros__parameters"]["gain_set"]
    assert gain_set["status"] == "certified"
    assert gain_set["mode_names"] == ["with_fairing", "without_fairing"]
    assert set(gain_set["K"]) == {"with_fairing", "without_fairing"}
    assert gain_set["region"] == {"has_region": True, "d": 0.5, "r": 2.0}
    for value in _walk(gain_set):
        if isinstance(value, list):
            assert value, "ROS parameters cannot type an empty list"
            assert len({type(item) for item in value}) == 1, "ROS arrays are homogeneous"


def test_round_trip_is_exact(tmp_path: Path, design: Design) -> None:
    path = tmp_path / "gains.yaml"
    write_gains_yaml(design, path)
    loaded = load_gains_yaml(path)
    assert loaded.id == design.id
    assert loaded.mode_names == design.mode_names
    for name in design.mode_names:
        np.testing.assert_array_equal(loaded.gains[name], design.gains[name])
    assert loaded.P is not None and loaded.W is not None
    assert design.P is not None and design.W is not None
    np.testing.assert_array_equal(loaded.P, design.P)
    np.testing.assert_array_equal(loaded.W, design.W)
    assert loaded.region == design.region
    assert loaded.decay_rate == design.decay_rate
    assert loaded.u_max == design.u_max
    assert loaded.checks == design.checks
    assert loaded.solver == design.solver
    assert (loaded.theorem, loaded.formulation, loaded.plant) == (
        design.theorem,
        design.formulation,
        design.plant,
    )
    assert loaded.state_order == design.state_order


def test_design_without_region_or_limit(tmp_path: Path) -> None:
    design = synthesize("paper-3.1", "1")
    path = tmp_path / "gains.yaml"
    write_gains_yaml(design, path)
    gain_set = yaml.safe_load(path.read_text())["/**"]["ros__parameters"]["gain_set"]
    assert gain_set["region"] == {"has_region": False, "d": 0.0, "r": 0.0}
    assert gain_set["u_max"] == 0.0
    loaded = load_gains_yaml(path)
    assert loaded.region is None and loaded.u_max is None


def test_uncertified_design_is_never_written(tmp_path: Path, design: Design) -> None:
    path = tmp_path / "gains.yaml"
    with pytest.raises(GainFileError, match="only certified"):
        write_gains_yaml(replace(design, status="uncertified"), path)
    assert not path.exists()
    infeasible = synthesize("paper-3.2", "4-corrected", Disk(2.0, 0.5))
    with pytest.raises(GainFileError):
        write_gains_yaml(infeasible, path)
    assert not path.exists()


def test_edited_file_is_refused(tmp_path: Path, design: Design) -> None:
    path = tmp_path / "gains.yaml"
    write_gains_yaml(design, path)
    document = yaml.safe_load(path.read_text())
    document["/**"]["ros__parameters"]["gain_set"]["K"]["with_fairing"][0] *= 10.0
    path.write_text(yaml.safe_dump(document))
    with pytest.raises(GainFileError, match="edited"):
        load_gains_yaml(path)


@pytest.mark.parametrize("text", ["controller: {}", "[1, 2]", "a: : b", ""])
def test_malformed_files_raise_gain_file_error(tmp_path: Path, text: str) -> None:
    path = tmp_path / "gains.yaml"
    path.write_text(text)
    with pytest.raises(GainFileError):
        load_gains_yaml(path)


@pytest.mark.parametrize("node_name", ["controller", "ctrl2", "/fleet/controller"])
def test_file_filed_under_one_node_name_loads_back(
    tmp_path: Path, design: Design, node_name: str
) -> None:
    """`synthesize --node-name` (and files written before `/**`) still load."""
    path = tmp_path / "gains.yaml"
    write_gains_yaml(design, path, node_name)
    assert list(yaml.safe_load(path.read_text())) == [node_name]
    assert load_gains_yaml(path).id == design.id
