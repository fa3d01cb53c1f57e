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
from ros_harness import (  # noqa: E402
    LINEAR_LOCKSTEP,
    RosTestEnv,
    fly_nonlinear_lockstep,
    fly_scenario,
    ros_test_env,
)

LINEAR_UNCERTAIN = "paper-3.2-linear-uncertain"


@pytest.fixture
def ros() -> Iterator[RosTestEnv]:
    """A private rclpy context and executor for one test (see ros_harness.RosTestEnv)."""
    with ros_test_env() as env:
        yield env


def _written_gains(tmp_path_factory: pytest.TempPathFactory, design_name: str) -> Path:
    """The named design, synthesised (or read from the design cache) and written as a gains
    file in a session temporary directory."""
    design = synthesise_named_design(design_name)
    assert design.status == "certified", design.message
    path = tmp_path_factory.mktemp("gains") / f"{design_name}.yaml"
    write_gains_yaml(design, path)
    return path


@pytest.fixture(scope="session")
def gains_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The paper-theorem design ``paper-3.2-disk`` (2 states, made for the paper-3.2 plant the
    linear scenarios fly), synthesised once per session and written as a gains file.

    Read-only for the tests that use it (a test that edits gains copies the file first).
    """
    return _written_gains(tmp_path_factory, "paper-3.2-disk")


@pytest.fixture(scope="session")
def linear_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A real 2 s flight of the linear uncertain scenario, separation at 0.5 s, flown once per
    session for every test that only reads it (analysis, damaged-bag and recovery tests copy
    what they change).

    Recorded in 64 KiB chunks, so that its states fill several chunks however fast the host
    (the damaged-bag tests cut and overwrite chunks): with the default 1 MiB chunk flushed every
    second, a run that flew in under a second of wall time left all its states in one chunk.
    """
    return fly_scenario(
        tmp_path_factory.mktemp("linear"), LINEAR_UNCERTAIN, 2.0, 0.5,
        "--recorder-param", "chunk_size_bytes:=65536",
    )  # fmt: skip


@pytest.fixture(scope="session")
def nonlinear_lockstep_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """``NONLINEAR_LOCKSTEP`` flown once per session in the processes layout, read-only: the
    determinism test compares a second processes run with it, the composed test a composed run,
    the replay test flies it again from its bag (each flew its own copy of this flight before)."""
    return fly_nonlinear_lockstep(tmp_path_factory.mktemp("nonlinear-lockstep"), "processes")


@pytest.fixture(scope="session")
def linear_lockstep_run(tmp_path_factory: pytest.TempPathFactory, gains_file: Path) -> Path:
    """``LINEAR_LOCKSTEP`` flown once per session with the session's gains file (processes
    layout), read-only: the closed-loop determinism test compares a second run with it, the
    replay tests fly it again from its bag."""
    return fly_scenario(
        tmp_path_factory.mktemp("linear-lockstep"), *LINEAR_LOCKSTEP, "--gains", str(gains_file)
    )
