"""The controller node and the scenario runner do not load the solver (cvxpy) on import.

Only a controller started without gains synthesises (and then imports cvxpy lazily); flying a
gains file, reading design requests and the Design data model are solver-free.
"""

from __future__ import annotations

import subprocess
import sys

import pytest


@pytest.mark.parametrize(
    "module",
    [
        "fairsep_control.controller_node",
        "fairsep_bringup.scenario_cli",
        "fairsep_control.core.design_source",
        "fairsep_control.core.requests",
        "fairsep_control.core.envelope",
        "fairsep_control.core.envelope_certificate",
        "fairsep_control.core.loop_margins",
    ],
)
def test_import_does_not_load_cvxpy(module: str) -> None:
    code = f"import {module}, sys; assert 'cvxpy' not in sys.modules, 'cvxpy loaded'"
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=False
    )
    assert result.returncode == 0, result.stderr


def test_synthesis_still_loads_it() -> None:
    code = "import fairsep_control.core.synthesis, sys; assert 'cvxpy' in sys.modules"
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=False
    )
    assert result.returncode == 0, result.stderr
