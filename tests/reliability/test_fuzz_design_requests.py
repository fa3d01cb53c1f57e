"""Property-based fuzzing of the design-request loader and of a real gains file.

Mutated design requests, and mutations of a certified design's gains file, either load or raise
a FairsepError naming the file, never another exception; a mutated gains file that loads is
still refused or certified by the pre-flight re-check, never flown unchecked.
"""

from __future__ import annotations

import tempfile
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from fairsep_common.design import Design, design_to_dict
from fairsep_common.gains_file import NODE_NAME, load_gains_yaml
from fairsep_control.core.design_source import recheck
from fairsep_control.core.requests import design_request_from_mapping, load_design_request
from fuzz_strategies import FUZZ, documents, loads_or_refuses, yaml_bytes

CONTROL = Path(__file__).resolve().parents[2] / "ros2_ws" / "src" / "fairsep_control"
DESIGNS = CONTROL / "fairsep_control" / "data" / "designs"
REQUESTS = {path.stem: path.read_text() for path in sorted(DESIGNS.glob("*.yaml"))}
GAINS = CONTROL / "test" / "data" / "gains_paper-3.1_theorem-2.yaml"


@FUZZ
@given(st.sampled_from(sorted(REQUESTS)).flatmap(
    lambda name: documents(yaml.safe_load(REQUESTS[name]))
))  # fmt: skip
def test_design_request_mapping_loads_or_refuses(document: Any) -> None:
    loads_or_refuses(lambda: design_request_from_mapping(document, "fuzz.yaml"), "fuzz.yaml")


@FUZZ
@given(st.sampled_from(sorted(REQUESTS)).flatmap(lambda name: yaml_bytes(REQUESTS[name])))
def test_design_request_file_loads_or_refuses(content: bytes) -> None:
    with tempfile.TemporaryDirectory() as directory:
        path = Path(directory) / "design.yaml"
        path.write_bytes(content)
        loads_or_refuses(lambda: load_design_request(str(path)), str(path))


@pytest.fixture(scope="module")
def gain_set() -> dict[str, Any]:
    design: Design = load_gains_yaml(GAINS)
    return design_to_dict(design)


@settings(FUZZ, max_examples=60)
@given(data=st.data())
def test_mutated_gains_file_is_refused_or_certified(
    gain_set: dict[str, Any], data: st.DataObject
) -> None:
    mutated = data.draw(documents(gain_set))
    with tempfile.TemporaryDirectory() as directory:
        path = Path(directory) / "gains.yaml"
        path.write_text(yaml.safe_dump({NODE_NAME: {"ros__parameters": {"gain_set": mutated}}}))
        design = loads_or_refuses(lambda: load_gains_yaml(path), str(path))
        if design is not None:
            loads_or_refuses(lambda: recheck(design), "gain set")
