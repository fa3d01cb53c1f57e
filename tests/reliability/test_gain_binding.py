"""Tampered gains are refused before the controller flies anything.

The attacks, against the installed controller executable (real rcl
argument parsing, the params file read by ROS): a gains file with ``mode_names`` swapped (gains
matched by name, flown by index), ``decay_rate`` weakened, ``u_max`` removed or zeroed, an empty
params file, a missing design and ``u_limit_rad:=-1``. Each is refused with exit code 2 and one
line naming the file and the field; none reaches "flying gain set".
"""

from __future__ import annotations

import copy
import dataclasses
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import yaml

from fairsep_common.design import Design, design_id
from fairsep_common.exit_codes import EXIT_INVALID_INPUT
from fairsep_common.gains_file import NODE_NAME, write_gains_yaml
from fairsep_control.core.synthesis import paper_disk_design_request, synthesize_request
from inputs_harness import CONTROLLER, Verdict, run_until_verdict

pytestmark = [pytest.mark.ros, pytest.mark.slow]

Edit = Callable[[dict[str, Any]], None]


@pytest.fixture(scope="module")
def design() -> Design:
    """The project's default design (certified)."""
    result = synthesize_request(paper_disk_design_request())
    assert result.status == "certified", result.message
    return result


@pytest.fixture(scope="module")
def gains_file(tmp_path_factory: pytest.TempPathFactory, design: Design) -> Path:
    path = tmp_path_factory.mktemp("gains") / "default.yaml"
    write_gains_yaml(design, path)
    return path


def tampered(gains_file: Path, target: Path, edit: Edit) -> Path:
    """A copy of the gains file with its gain_set edited in place by ``edit``."""
    document = yaml.safe_load(gains_file.read_text())
    edited = copy.deepcopy(document)
    edit(edited[NODE_NAME]["ros__parameters"]["gain_set"])
    target.write_text(yaml.safe_dump(edited, sort_keys=False))
    return target


def controller(*ros_args: str | Path) -> Verdict:
    return run_until_verdict([CONTROLLER, "--ros-args", *ros_args])


def assert_refused(verdict: Verdict, *named: str) -> None:
    """Exit 2, no traceback, and one last line that names every string of ``named``."""
    assert verdict.code == EXIT_INVALID_INPUT, (
        f"accepted (exit {verdict.code}):\n{verdict.output[-2000:]}"
    )
    assert "Traceback" not in verdict.output, verdict.output
    line = verdict.last_line
    assert line.startswith("controller: "), verdict.output
    for text in named:
        assert text in line, f"{text!r} not named in: {line}"


def swap_modes(gain_set: dict[str, Any]) -> None:
    gain_set["mode_names"] = list(reversed(gain_set["mode_names"]))


def test_the_gains_file_itself_flies(gains_file: Path) -> None:
    """The control case: the untampered file is flown (so a refusal below is the edit's)."""
    verdict = controller("--params-file", gains_file)
    assert verdict.code is None and "flying gain set" in verdict.output, verdict.output


def test_swapped_mode_names_are_refused(gains_file: Path, tmp_path: Path) -> None:
    """Finding 1's attack: mode_names swapped, K unchanged (so every K still names its mode)."""
    path = tampered(gains_file, tmp_path / "swapped.yaml", swap_modes)
    assert_refused(controller("--params-file", path), str(path), "field id", "mode_names")


def test_swapped_mode_names_with_a_recomputed_id_are_refused(
    design: Design, tmp_path: Path
) -> None:
    """An attacker who recomputes the content hash still cannot fly the gains the wrong way."""
    swapped = dataclasses.replace(design, mode_names=tuple(reversed(design.mode_names)))
    swapped = dataclasses.replace(swapped, id=design_id(swapped))
    path = tmp_path / "swapped_rehashed.yaml"
    write_gains_yaml(swapped, path)
    assert_refused(controller("--params-file", path), str(path), "field mode_names")


@pytest.mark.parametrize(
    ("name", "edit", "field"),
    [
        ("decay", lambda g: g.__setitem__("decay_rate", 1e-6), "decay_rate"),
        ("u_max_zero", lambda g: g.__setitem__("u_max", 0.0), "u_max"),
        ("u_max_removed", lambda g: g.pop("u_max"), "'u_max'"),
    ],
)
def test_weakened_certificate_fields_are_refused(
    gains_file: Path, tmp_path: Path, name: str, edit: Edit, field: str
) -> None:
    path = tampered(gains_file, tmp_path / f"{name}.yaml", edit)
    assert_refused(controller("--params-file", path), str(path), field)


def test_an_empty_params_file_is_refused(tmp_path: Path) -> None:
    """It used to fly a synthesised default in silence."""
    for text in ("", "/**:\n  ros__parameters: {}\n"):
        path = tmp_path / "empty.yaml"
        path.write_text(text)
        assert_refused(controller("--params-file", path), str(path), "field gain_set")


def test_a_missing_design_or_gains_file_is_refused(tmp_path: Path) -> None:
    missing = tmp_path / "missing.yaml"
    assert_refused(controller("-p", f"design:={missing}"), str(missing))
    assert_refused(controller("-p", f"gains_file:={missing}"), str(missing))


@pytest.mark.parametrize("value", ["-1", "-1.0"])
def test_a_negative_elevator_limit_is_refused(gains_file: Path, value: str) -> None:
    verdict = controller("--params-file", gains_file, "-p", f"u_limit_rad:={value}")
    assert_refused(verdict, "u_limit_rad")


def test_a_string_in_k_is_one_line_not_a_traceback(gains_file: Path, tmp_path: Path) -> None:
    """Finding 5: rcl refuses the params file; the controller says so in one line."""
    path = tampered(
        gains_file, tmp_path / "k_string.yaml", lambda g: g["K"].update(with_fairing=["a", 1.0])
    )
    assert_refused(controller("--params-file", path), str(path))
    by_name = tampered(
        gains_file,
        tmp_path / "k_string_file.yaml",
        lambda g: g["K"].update(with_fairing=["a", 1.0]),
    )
    assert_refused(controller("-p", f"gains_file:={by_name}"), str(by_name), "K.with_fairing")
