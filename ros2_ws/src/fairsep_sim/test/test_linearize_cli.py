"""The ``linearize`` CLI: output, determinism, errors, installed executable."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import fairsep_common
import fairsep_sim
from fairsep_common.plant import load_plant

REPO = Path(__file__).resolve().parents[4]
INSTALLED = REPO / "ros2_ws" / "install" / "fairsep_sim" / "lib" / "fairsep_sim" / "linearize"


def _env() -> dict[str, str]:
    """The test process's own packages on PYTHONPATH, whatever the caller set."""
    paths = [str(Path(str(p.__file__)).resolve().parents[1]) for p in (fairsep_sim, fairsep_common)]
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([*paths, env.get("PYTHONPATH", "")])
    return env


def run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "fairsep_sim.linearize_cli", *args],
        capture_output=True,
        text=True,
        env=_env(),
        timeout=60,
        check=False,
    )


def targets() -> dict[str, Any]:
    return {m.name: {"A": m.A.tolist(), "B": m.B.tolist()} for m in load_plant("paper-3.2").modes}


@pytest.mark.parametrize("name", ["with_fairing", "without_fairing"])
@pytest.mark.parametrize("atmosphere", ["exponential", "us76"])
def test_json_output_reproduces_the_paper_within_1_percent(name: str, atmosphere: str) -> None:
    done = run("--config", name, "--atmosphere", atmosphere, "--json")
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout)
    assert report["state_order"] == ["omega_z", "alpha"]
    assert report["configuration"] == name
    assert report["mach"] == 5.6
    assert report["altitude_m"] == 21_000.0
    target = targets()[name]
    for key in ("A", "B"):
        got, want = np.array(report[key]), np.array(target[key])
        scale = np.where(want != 0.0, np.abs(want), np.max(np.abs(want)))
        assert np.max(np.abs(got - want) / scale) < 0.01
    assert 0.0 < report["trim"]["alpha_deg"] < 10.0
    assert report["trim"]["speed_rate_m_s2"] < 0.0


def test_text_output_names_state_order_and_matrices() -> None:
    done = run("--config", "with_fairing")
    assert done.returncode == 0, done.stderr
    assert 'state_order: ["omega_z", "alpha"]' in done.stdout
    assert "A =" in done.stdout
    assert "B =" in done.stdout
    assert "alpha =" in done.stdout


def test_other_flight_condition() -> None:
    done = run("--config", "without_fairing", "--mach", "6.5", "--altitude-m", "25000", "--json")
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout)
    assert report["mach"] == 6.5
    assert report["altitude_m"] == 25_000.0
    assert report["A"] != targets()["without_fairing"]["A"]


@pytest.mark.parametrize("extra", [[], ["--json"]])
def test_same_inputs_give_bit_identical_output(extra: list[str]) -> None:
    first = run("--config", "without_fairing", *extra)
    second = run("--config", "without_fairing", *extra)
    assert first.returncode == second.returncode == 0
    assert first.stdout == second.stdout


@pytest.mark.parametrize(
    ("args", "named"),
    [
        (["--config", "no_such"], "--config"),
        (["--config", "with_fairing", "--mach", "nan"], "--mach"),
        (["--config", "with_fairing", "--mach", "inf"], "--mach"),
        (["--config", "with_fairing", "--mach", "12"], "--mach"),
        (["--config", "with_fairing", "--mach", "fast"], "--mach"),
        (["--config", "with_fairing", "--altitude-m", "80000"], "--altitude-m"),
        (["--config", "with_fairing", "--altitude-m", "-inf"], "--altitude-m"),
        (["--config", "with_fairing", "--mach", "4", "--altitude-m", "40000"], "no trim"),
        (["--config", "with_fairing", "--atmosphere", "mars"], "--atmosphere"),
        ([], "--config"),
    ],
)
def test_bad_input_is_one_line_exit_2_no_traceback(args: list[str], named: str) -> None:
    done = run(*args)
    assert done.returncode == 2
    assert done.stdout == ""
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1, done.stderr
    assert lines[0].startswith("linearize: error:")
    assert named in lines[0]
    assert "Traceback" not in done.stderr


@pytest.mark.skipif(not INSTALLED.exists(), reason="workspace not built (run: bash tools/setup.sh)")
def test_installed_executable_runs() -> None:
    setup = REPO / "ros2_ws" / "install" / "setup.bash"
    done = subprocess.run(
        ["bash", "-c", f'source "{setup}" && "{INSTALLED}" --config with_fairing --json'],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["state_order"] == ["omega_z", "alpha"]
