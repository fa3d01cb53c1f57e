"""The project's linters as a test of this package (ROS convention: `colcon test` runs them)."""

import subprocess
import sys
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1]


def test_ruff_check_and_format() -> None:
    """`ruff check` and `ruff format --check` pass on this package (the repo's ruff config)."""
    for command in (["check"], ["format", "--check"]):
        run = subprocess.run(
            [sys.executable, "-m", "ruff", *command, str(PACKAGE)],
            capture_output=True,
            text=True,
            check=False,
        )
        assert run.returncode == 0, f"ruff {' '.join(command)}:\n{run.stdout}{run.stderr}"
