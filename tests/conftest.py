"""Test-session set-up shared by every test: ROS isolation happens before rclpy is imported."""

from __future__ import annotations

import os
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from ros_harness import isolate_environment

isolate_environment(os.environ)

from fairsep_common.gains_file import write_gains_yaml  # noqa: E402
from fairsep_control.core.design_source import synthesise_named_design  # noqa: E402
from ros_harness import RosTestEnv, ros_test_env  # noqa: E402


@pytest.fixture
def ros() -> Iterator[RosTestEnv]:
    """A private rclpy context and executor for one test (see ros_harness.RosTestEnv)."""
    with ros_test_env() as env:
        yield env


@pytest.fixture(scope="session")
def gains_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The paper-theorem design ``paper-3.2-disk`` (2 states, made for the paper-3.2 plant the
    linear scenarios fly), synthesised once per session and written as a gains file.

    Read-only for the tests that use it (a test that edits gains copies the file first).
    """
    design = synthesise_named_design("paper-3.2-disk")
    assert design.status == "certified", design.message
    path = tmp_path_factory.mktemp("gains") / "paper-3.2-disk.yaml"
    write_gains_yaml(design, path)
    return path


@pytest.fixture(scope="session")
def default_gains_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The flight stack's default design (envelope-robust, 3 states with the integrator) as a
    gains file, synthesised once per session (or read from the design cache)."""
    design = synthesise_named_design("default")
    assert design.status == "certified", design.message
    path = tmp_path_factory.mktemp("gains") / "default.yaml"
    write_gains_yaml(design, path)
    return path
