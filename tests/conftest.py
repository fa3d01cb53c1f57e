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

from ros_harness import RosTestEnv, ros_test_env  # noqa: E402


@pytest.fixture
def ros() -> Iterator[RosTestEnv]:
    """A private rclpy context and executor for one test (see ros_harness.RosTestEnv)."""
    with ros_test_env() as env:
        yield env
