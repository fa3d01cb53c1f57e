"""Every design shipped as package data synthesises to a certified gain set."""

from __future__ import annotations

from collections.abc import Callable
from importlib import resources

import pytest

from fairsep_control.core.envelope_synthesis import EnvelopeDesign
from fairsep_control.core.requests import EnvelopeDesignRequest, load_named_request
from fairsep_control.core.synthesis import synthesize_request

DESIGNS = sorted(
    entry.name.removesuffix(".yaml")
    for entry in resources.files("fairsep_control").joinpath("data", "designs").iterdir()
    if entry.name.endswith(".yaml")
)


def test_designs_are_shipped() -> None:
    assert {"default", "paper-3.1", "envelope-robust"} <= set(DESIGNS)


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
