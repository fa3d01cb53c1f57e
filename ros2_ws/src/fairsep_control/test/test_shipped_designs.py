"""Every design shipped as package data synthesises to a certified gain set."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from importlib import resources
from pathlib import Path

import pytest
import yaml

from fairsep_control.core.design_source import CACHE_ENV, synthesise_named_design
from fairsep_control.core.envelope_synthesis import EnvelopeDesign
from fairsep_control.core.errors import SynthesisError
from fairsep_control.core.requests import (
    SAME_AS_KEY,
    EnvelopeDesignRequest,
    load_named_request,
)
from fairsep_control.core.synthesis import synthesize_request

SHIPPED = resources.files("fairsep_control").joinpath("data", "designs")
NAMES = sorted(e.name.removesuffix(".yaml") for e in SHIPPED.iterdir() if e.name.endswith(".yaml"))
ALIASES = [
    n for n in NAMES if SAME_AS_KEY in yaml.safe_load(SHIPPED.joinpath(f"{n}.yaml").read_text())
]
DESIGNS = [n for n in NAMES if n not in ALIASES]


def test_designs_are_shipped() -> None:
    assert {"default", "paper-3.1", "paper-3.2-disk", "envelope-robust"} <= set(NAMES)
    assert ALIASES == ["default"]


def test_the_default_is_the_envelope_robust_design_under_its_own_name() -> None:
    default, robust = load_named_request("default"), load_named_request("envelope-robust")
    assert isinstance(default, EnvelopeDesignRequest) and default.integral_action
    assert default.name == "default"
    assert dataclasses.replace(default, name=robust.name) == robust


def test_an_alias_of_an_alias_or_with_keys_is_refused(tmp_path: Path) -> None:
    # Aliases are package data only: a design file is read as it is (same_as is an unknown key).
    path = tmp_path / "alias.yaml"
    path.write_text("name: x\nsame_as: envelope-robust\n")
    with pytest.raises(SynthesisError, match="same_as"):
        load_named_request(str(path))


def test_a_certified_synthesis_is_cached_and_a_damaged_cache_is_resynthesised(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv(CACHE_ENV, str(tmp_path))
    first = synthesise_named_design("paper-3.1")
    (entry,) = tmp_path.iterdir()
    assert synthesise_named_design("paper-3.1").id == first.id
    entry.write_text("not: [a gains file")
    assert synthesise_named_design("paper-3.1").id == first.id
    assert "gain_set" in entry.read_text()
    monkeypatch.setenv(CACHE_ENV, "")
    assert synthesise_named_design("paper-3.1").id == first.id


@pytest.mark.parametrize("name", DESIGNS)
def test_shipped_design_is_certified(
    name: str, envelope_design: Callable[[str], EnvelopeDesign]
) -> None:
    request = load_named_request(name)
    if isinstance(request, EnvelopeDesignRequest):
        design = envelope_design(name).design
    else:
        design = synthesize_request(request)
    assert design.status == "certified", design.message
    assert all(check.passed for check in design.checks)
