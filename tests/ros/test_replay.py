"""SIL replay over real DDS: a recorded flight flown again by the installed controller."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path
from typing import Any

import pytest

from ros_harness import INSTALL_DIR, ROBUST_GAINS

REPLAY = INSTALL_DIR / "fairsep_bringup" / "lib" / "fairsep_bringup" / "replay"
SYNTHESIZE = INSTALL_DIR / "fairsep_control" / "lib" / "fairsep_control" / "synthesize"


def run(argv: list[str]) -> subprocess.CompletedProcess[str]:
    return subprocess.run(argv, capture_output=True, text=True, timeout=300, check=False)


@pytest.fixture
def recorded_run(linear_lockstep_run: Path) -> Path:
    """A real 0.5 s flight of the linear uncertain scenario with the session's paper-3.2-disk
    gains file, separation at 0.25 s: the session's ``linear_lockstep_run`` (read-only)."""
    return linear_lockstep_run


def replay_diff(run_dir: Path, out: Path, *extra: str) -> dict[str, Any]:
    result = run([str(REPLAY), str(run_dir), "--diff", "--out", str(out), *extra])
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    assert "diff: " in result.stdout
    diff: dict[str, Any] = json.loads((out / "diff.json").read_text())
    assert (out / "diff.md").read_text().startswith("# Replay diff")
    return diff


def test_same_gains_give_identical_commands(
    recorded_run: Path, tmp_path: Path, gains_file: Path
) -> None:
    diff = replay_diff(recorded_run, tmp_path / "same", "--controller", str(gains_file))
    assert diff["states_replayed"] > 450  # of 501 steps (the recorder may miss the last few)
    assert diff["steps_recorded"] == diff["states_replayed"]
    assert diff["steps_compared"] == diff["states_replayed"]
    assert diff["steps_without_new_command"] == 0
    assert diff["max_abs_diff_rad"] == 0.0
    assert diff["exceeding_steps"] == 0 and diff["first_exceeding_step"] is None
    assert diff["mode_mismatches"] == 0  # the switch happens at the recorded step
    assert diff["answer_timeouts"] == 0 and diff["handshake_timeouts"] == 0
    assert diff["new_gain_set_id"] == diff["recorded_gain_set_id"]
    assert diff["identical"]


def test_other_gains_give_a_reported_difference(recorded_run: Path, tmp_path: Path) -> None:
    gains = tmp_path / "other.yaml"
    result = run(
        [str(SYNTHESIZE), "--plant", "paper-3.2", "--theorem", "4-corrected", "--disk", "0.5",
         "2", "--out", str(gains)]
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    diff = replay_diff(recorded_run, tmp_path / "other", "--controller", str(gains))
    assert diff["new_gain_set_id"] != diff["recorded_gain_set_id"]
    assert diff["steps_compared"] == diff["states_replayed"]
    assert diff["max_abs_diff_rad"] > 1e-6
    assert diff["exceeding_steps"] > 0
    assert diff["first_exceeding_step"] is not None
    assert diff["first_exceeding_diff_rad"] > diff["tolerance_rad"]
    assert 0 <= diff["max_abs_diff_step"] <= 500
    assert diff["mode_mismatches"] == 0
    assert not diff["identical"]


def test_replay_names_a_missing_bag(tmp_path: Path) -> None:
    result = run([str(REPLAY), str(tmp_path / "missing")])
    assert result.returncode == 2
    assert "no such bag directory" in result.stderr and "Traceback" not in result.stderr


def test_the_integrator_is_flown_again_from_the_bag(
    tmp_path: Path, nonlinear_lockstep_run: Path
) -> None:
    """A nonlinear flight of the three-state design (trim schedule, integrator, bumpless resets
    at the gain switch and at the configuration change), the session's
    ``nonlinear_lockstep_run``, replayed: the same commands."""
    diff = replay_diff(
        nonlinear_lockstep_run, tmp_path / "replay", "--controller", str(ROBUST_GAINS)
    )
    assert diff["states_replayed"] > 540  # of 601 steps
    assert diff["steps_compared"] == diff["states_replayed"]
    assert diff["max_abs_diff_rad"] == 0.0 and diff["mode_mismatches"] == 0
    assert diff["new_gain_set_id"] == diff["recorded_gain_set_id"]
    assert diff["identical"]
