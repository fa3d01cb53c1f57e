"""The ``synthesize`` CLI: exit codes, JSON, gains file, one-line errors."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from fairsep_common.gains_file import load_gains_yaml
from fairsep_control.synthesize_cli import main

REPO = Path(__file__).resolve().parents[4]
SOURCE = REPO / "ros2_ws" / "src" / "fairsep_control"
#: A named design that solves in about a second (the default's envelope synthesis takes many):
#: for the tests of the CLI's plumbing, where which design is synthesised does not matter.
QUICK = "paper-3.2-disk"
INSTALLED = (
    REPO / "ros2_ws" / "install" / "fairsep_control" / "lib" / "fairsep_control" / "synthesize"
)


def run_cli(*args: str) -> subprocess.CompletedProcess[str]:
    """Run the CLI as ``python -m fairsep_control.synthesize_cli`` in a fresh process."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(SOURCE), env.get("PYTHONPATH", "")])
    return subprocess.run(
        [sys.executable, "-m", "fairsep_control.synthesize_cli", *args],
        capture_output=True,
        text=True,
        env=env,
        timeout=120,
        check=False,
    )


def test_certified_design_json_and_gains_file(tmp_path: Path) -> None:
    out = tmp_path / "gains.yaml"
    result = run_cli(
        "--plant",
        "paper-3.2",
        "--theorem",
        "4-corrected",
        "--disk",
        "0.5",
        "2",
        "--objective",
        "min-gain",
        "--u-max",
        "0.349",
        "--x0",
        "0.017453292519943295",
        "0",
        "--out",
        str(out),
        "--json",
    )
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    assert report["status"] == "certified"
    assert set(report["gains"]) == {"with_fairing", "without_fairing"}
    assert np.shape(report["gains"]["with_fairing"]) == (1, 2)
    assert np.shape(report["P"]) == (2, 2) and np.shape(report["W"]) == (2, 2)
    assert report["region"] == {"d": 0.5, "r": 2.0}
    assert report["solver"]["name"] == "CLARABEL"
    assert report["solver"]["solve_time_s"] > 0
    assert all(check["passed"] for check in report["checks"])
    loaded = load_gains_yaml(out)
    assert loaded.id == report["id"]
    for name, K in report["gains"].items():
        np.testing.assert_array_equal(loaded.gains[name], np.array(K))
    assert loaded.P is not None
    np.testing.assert_array_equal(loaded.P, np.array(report["P"]))


def test_infeasible_region_reports_smallest_radius(tmp_path: Path) -> None:
    out = tmp_path / "gains.yaml"
    result = run_cli(
        "--plant",
        "paper-3.2",
        "--theorem",
        "4-corrected",
        "--disk",
        "2",
        "0.5",
        "--json",
        "--out",
        str(out),
    )
    assert result.returncode == 2
    report = json.loads(result.stdout)
    assert report["status"] == "infeasible"
    assert report["solver"]["status"].startswith("infeasible")
    assert 0.5 < report["smallest_feasible_radius"] <= 2.5
    assert len(result.stderr.strip().splitlines()) == 1
    assert "Traceback" not in result.stderr
    assert not out.exists()


def test_uncertified_design_is_not_written(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "gains.yaml"
    # Theorem 2 ignores the uncertainty of paper-3.2; its design fails the robust checks.
    code = main(["--plant", "paper-3.2", "--theorem", "2", "--disk", "2", "0.5", "--out", str(out)])
    captured = capsys.readouterr()
    assert code == 1
    assert not out.exists()
    assert "robust_" in captured.err and "failed by" in captured.err
    assert len(captured.err.strip().splitlines()) == 1


def test_nominal_flag_certifies_the_nominal_plant(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "gains.yaml"
    code = main(
        [
            "--plant",
            "paper-3.2",
            "--theorem",
            "2",
            "--disk",
            "2",
            "0.5",
            "--nominal",
            "--out",
            str(out),
        ]
    )
    assert code == 0, capsys.readouterr().err
    assert load_gains_yaml(out).plant == "paper-3.2-nominal"


def _unstabilisable(tmp_path: Path) -> str:
    path = tmp_path / "stuck.yaml"
    path.write_text(
        yaml.safe_dump(
            {
                "modes": [
                    {"name": "stuck", "A": [[-1.0, 0.0], [0.0, 0.5]], "B": [[1.0], [0.0]]},
                ]
            }
        )
    )
    return str(path)


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--plant", "paper-3.1", "--theorem", "9"], "invalid choice"),
        (["--plant", "missing.yaml", "--theorem", "1"], "neither a preset"),
        (["--plant", "paper-3.1", "--theorem", "3"], "uncertain plants"),
        (["--plant", "paper-3.1", "--theorem", "1", "--disk", "1", "1"], "no pole region"),
        (["--plant", "paper-3.1", "--theorem", "2"], "disk"),
        (["--plant", "paper-3.1", "--theorem", "2", "--disk", "1", "-1"], "r > 0"),
        (["--plant", "paper-3.1", "--theorem", "1", "--u-max", "0.3"], "x0"),
        (["--theorem", "1"], "--plant"),
        (["--design", "no-such-design"], "named design"),
        (
            [
                "--plant",
                "paper-3.1",
                "--theorem",
                "2",
                "--disk",
                "1",
                "1",
                "--sweep-radius",
                "1",
                "x",
                "3",
            ],
            "numbers",
        ),
    ],
)
def test_refused_input_exits_2_with_one_line(
    args: list[str], message: str, capsys: pytest.CaptureFixture[str]
) -> None:
    try:
        code = main(args)
    except SystemExit as exit_:  # argparse errors exit from inside main
        code = int(exit_.code or 0)
    captured = capsys.readouterr()
    assert code == 2
    assert message in captured.err
    assert len(captured.err.strip().splitlines()) == 1
    assert "Traceback" not in captured.err


def test_unstabilisable_plant_names_the_mode(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["--plant", _unstabilisable(tmp_path), "--theorem", "1"]) == 2
    err = capsys.readouterr().err
    assert "'stuck' cannot be stabilised" in err
    assert len(err.strip().splitlines()) == 1


def test_default_design(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "gains.yaml"
    assert main(["--design", "default", "--out", str(out)]) == 0
    assert "CERTIFIED" in capsys.readouterr().out
    assert load_gains_yaml(out).status == "certified"


def test_sweep_radius_json(capsys: pytest.CaptureFixture[str]) -> None:
    code = main(
        [
            "--plant",
            "paper-3.1",
            "--theorem",
            "2",
            "--disk",
            "0.5",
            "2",
            "--sweep-radius",
            "1",
            "3",
            "3",
            "--json",
        ]
    )
    assert code == 0
    reports = json.loads(capsys.readouterr().out)
    assert [report["region"]["r"] for report in reports] == [1.0, 2.0, 3.0]
    assert all(report["status"] == "certified" for report in reports)


def test_installed_console_script_runs(tmp_path: Path) -> None:
    if not INSTALLED.exists():
        pytest.skip(f"{INSTALLED} not built (run 'bash tools/setup.sh' / make setup)")
    out = tmp_path / "gains.yaml"
    setup = REPO / "ros2_ws" / "install" / "setup.bash"
    # As `ros2 run` would: inside the sourced workspace.
    # (Any named design does: the quick paper one; the default is synthesised in
    # test_default_design.)
    command = f'source "{setup}" && exec "{INSTALLED}" --design {QUICK} --out "{out}" --json'
    result = subprocess.run(
        ["bash", "-c", command], capture_output=True, text=True, timeout=120, check=False
    )
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout)["status"] == "certified"
    assert load_gains_yaml(out).status == "certified"


def test_gains_file_is_keyed_for_any_node_or_the_one_named(tmp_path: Path) -> None:
    any_node, named = tmp_path / "any.yaml", tmp_path / "named.yaml"
    assert run_cli("--design", QUICK, "--out", str(any_node)).returncode == 0
    assert run_cli("--design", QUICK, "--out", str(named), "--node-name", "ctrl2").returncode == 0
    assert list(yaml.safe_load(any_node.read_text())) == ["/**"]
    assert list(yaml.safe_load(named.read_text())) == ["ctrl2"]
    assert load_gains_yaml(named).id == load_gains_yaml(any_node).id
