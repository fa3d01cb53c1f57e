"""The one Design serialisation: gains YAML (ROS 2 parameter-file layout), ``gain_set.*``
parameters and GainSet message fields; exact round trips, files written before load the same."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from fairsep_common.design import (
    GAIN_SET_MESSAGE_FIELDS,
    Check,
    Design,
    Disk,
    design_from_dict,
    design_id,
    design_to_dict,
    gain_set_message_fields,
)
from fairsep_common.errors import DesignError, GainFileError
from fairsep_common.gains_file import (
    design_from_parameters,
    design_to_parameters,
    load_gains_yaml,
    write_gains_yaml,
)
from fairsep_control.core.synthesis import synthesize

#: Written by the code before the serialisation was unified (paper-3.1, theorem 2, C(1, 2)); its
#: id regenerated when the id came to cover every law field, the numbers unchanged.
GAINS_WRITTEN_BEFORE = Path(__file__).parent / "data" / "gains_paper-3.1_theorem-2.yaml"
#: The same file with the id of the old scheme (gains, P, region and theorem only).
GAINS_OLD_ID = Path(__file__).parent / "data" / "gains_paper-3.1_theorem-2_old-id.yaml"
GAIN_SET_MSG = Path(__file__).resolve().parents[4] / "ros2_ws/src/fairsep_msgs/msg/GainSet.msg"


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


def assert_same_design(loaded: Design, design: Design) -> None:
    """Every serialised field equal, bit for bit."""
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
    assert loaded.mismatch == design.mismatch


def test_round_trip_is_exact(tmp_path: Path, design: Design) -> None:
    path = tmp_path / "gains.yaml"
    write_gains_yaml(design, path)
    assert_same_design(load_gains_yaml(path), design)


def test_file_written_before_loads_the_same(tmp_path: Path) -> None:
    design = load_gains_yaml(GAINS_WRITTEN_BEFORE)
    assert design.id == "623291a762aefb94"  # regenerated when the id came to cover every field
    assert design_id(design) == design.id
    rewritten = tmp_path / "gains.yaml"
    write_gains_yaml(design, rewritten, node_name="controller")  # the old file is keyed by name
    assert rewritten.read_bytes() == GAINS_WRITTEN_BEFORE.read_bytes()


def test_file_with_an_old_scheme_id_is_refused_with_how_to_regenerate() -> None:
    old_scheme = r"old-id\.yaml: field id a376e195f49fe161 is of the old id scheme"
    with pytest.raises(GainFileError, match=old_scheme):
        load_gains_yaml(GAINS_OLD_ID)


def _leaves(mapping: dict[str, Any], prefix: str) -> dict[str, Any]:
    flat: dict[str, Any] = {}
    for key, value in mapping.items():
        if isinstance(value, dict):
            flat.update(_leaves(value, f"{prefix}{key}."))
        else:
            flat[prefix + key] = value
    return flat


def test_parameters_are_the_file_as_ros_reads_it(tmp_path: Path, design: Design) -> None:
    path = tmp_path / "gains.yaml"
    write_gains_yaml(design, path)
    gain_set = yaml.safe_load(path.read_text())["/**"]["ros__parameters"]["gain_set"]
    assert gain_set == design_to_dict(design)
    assert design_to_parameters(design) == _leaves(gain_set, "gain_set.")


def test_parameters_round_trip_is_exact(design: Design) -> None:
    parameters: dict[str, Any] = {
        name: tuple(value) if isinstance(value, list) else value  # rclpy may hand tuples
        for name, value in design_to_parameters(design).items()
    }
    parameters["use_sim_time"] = True  # not a gain_set parameter: ignored
    assert_same_design(design_from_parameters(parameters), design)


def test_edited_parameters_are_refused(design: Design) -> None:
    parameters = design_to_parameters(design)
    parameters["gain_set.K.with_fairing"][0] *= 10.0
    with pytest.raises(GainFileError, match="does not match the contents"):
        design_from_parameters(parameters)
    del parameters["gain_set.P"]
    with pytest.raises(GainFileError, match="missing key 'P'"):
        design_from_parameters(parameters)


def test_mapping_of_an_uncertified_or_failed_design_is_refused(design: Design) -> None:
    with pytest.raises(DesignError, match="only certified"):
        design_to_dict(replace(design, status="uncertified"))
    mapping = design_to_dict(design)
    with pytest.raises(DesignError, match="not certified"):
        design_from_dict({**mapping, "status": "uncertified"})
    failed = replace(design, checks=(*design.checks[:-1], Check("x", False, -1.0)))
    with pytest.raises(DesignError, match="failed checks"):
        design_from_dict(design_to_dict(replace(failed, status="certified")))


def _message_fields() -> list[str]:
    names = []
    for line in GAIN_SET_MSG.read_text().splitlines():
        words = line.split("#", 1)[0].split()
        if len(words) == 2:
            names.append(words[1])
    return names


def test_gain_set_message_fields_are_the_mapping_renamed(design: Design) -> None:
    operating_point = {
        "header",
        "x_trim",
        "u_trim",
        "trim_mach",
        "trim_dynamic_pressure",
        "u_limit",
        "design_id",  # set by the controller too: the design's id before the operating points
    }
    assert set(GAIN_SET_MESSAGE_FIELDS) == set(_message_fields()) - operating_point
    fields = gain_set_message_fields(design)
    assert list(fields) == list(GAIN_SET_MESSAGE_FIELDS)
    assert design.P is not None and design.W is not None
    stacked = np.concatenate([design.gains[name].ravel() for name in design.mode_names])
    assert fields["gains"] == stacked.tolist()
    assert fields["p"] == design.P.ravel().tolist()
    assert fields["w"] == design.W.ravel().tolist()
    assert (fields["n_states"], fields["n_inputs"]) == (2, 1)
    assert (fields["has_region"], fields["region_d"], fields["region_r"]) == (True, 0.5, 2.0)
    assert fields["u_max"] == design.u_max
    assert (fields["solver"], fields["solver_status"], fields["solve_time"]) == (
        design.solver.name,
        design.solver.status,
        design.solver.solve_time_s,
    )
    assert fields["check_names"] == [check.name for check in design.checks]
    assert fields["check_passed"] == [check.passed for check in design.checks]
    assert fields["check_margins"] == [check.margin for check in design.checks]
    assert (fields["id"], fields["status"], fields["theorem"]) == (
        design.id,
        design.status,
        design.theorem,
    )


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
