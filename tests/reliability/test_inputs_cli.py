"""Bad command-line values and bad files are refused in one line, exit 2.

Against the installed executables: a binary plant file in ``synthesize``, ``--duration-s 1e9``
(a recording without bound), ``--separation-time-s`` beyond the duration (no separation flown),
``--discovery-timeout-s -1`` and the simulator's ``handshake_timeout_s -1``. None of them may
start a flight or print a traceback.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from fairsep_common.exit_codes import EXIT_INVALID_INPUT
from inputs_harness import SCENARIO, SIMULATOR, SYNTHESIZE, Verdict, run_cli, run_until_verdict

pytestmark = [pytest.mark.ros, pytest.mark.slow]

LINEAR = "paper-3.2-linear-uncertain"


def assert_one_line_refusal(verdict: Verdict, *named: str) -> None:
    assert verdict.code == EXIT_INVALID_INPUT, (
        f"not refused (exit {verdict.code}):\n{verdict.output[-2000:]}"
    )
    assert "Traceback" not in verdict.output, verdict.output
    for text in named:
        assert text in verdict.last_line, f"{text!r} not named in: {verdict.last_line}"


@pytest.mark.parametrize(
    ("name", "content"),
    [
        ("binary.yaml", bytes(range(256)) * 8),
        ("latin1.yaml", "modes: [{name: caf\xe9}]\n".encode("latin-1")),
        ("deep.yaml", b"[" * 100_000),
        ("not_a_plant.yaml", b"just a string\n"),
    ],
)
def test_synthesize_refuses_a_bad_plant_file(tmp_path: Path, name: str, content: bytes) -> None:
    plant = tmp_path / name
    plant.write_bytes(content)
    verdict = run_cli([SYNTHESIZE, "--plant", plant, "--theorem", "1"])
    assert_one_line_refusal(verdict, str(plant))


def test_synthesize_refuses_a_binary_design_file(tmp_path: Path) -> None:
    design = tmp_path / "design.yaml"
    design.write_bytes(b"\x00\x01\x02" * 100)
    assert_one_line_refusal(run_cli([SYNTHESIZE, "--design", design]), str(design))


@pytest.mark.parametrize(
    ("arguments", "named"),
    [
        (["--duration-s", "1e9"], "--duration-s"),
        (["--duration-s", "nan"], "--duration-s"),
        (["--duration-s", "10", "--separation-time-s", "50"], "--separation-time-s"),
        (["--duration-s", "10", "--separation-time-s", "10"], "--separation-time-s"),
        (["--discovery-timeout-s", "-1"], "--discovery-timeout-s"),
        (["--progress-period-s", "0"], "--progress-period-s"),
        (["--control-rate-hz", "-5"], "--control-rate-hz"),
        (["--substeps", "0"], "--substeps"),
    ],
)
def test_scenario_refuses_out_of_range_values(
    tmp_path: Path, arguments: list[str], named: str
) -> None:
    runs = tmp_path / "runs"
    verdict = run_cli(
        [SCENARIO, "--scenario", LINEAR, "--runs-dir", runs, "--no-record", *arguments],
        timeout_s=120.0,
    )
    assert_one_line_refusal(verdict, named)
    assert not runs.exists() or not any(runs.iterdir())  # nothing was flown or recorded


@pytest.mark.parametrize(
    ("parameters", "named"),
    [
        (["handshake_timeout_s:=-1.0"], "handshake_timeout_s"),
        (["discovery_timeout_s:=-1.0"], "discovery_timeout_s"),
        (["start_delay_s:=-1.0"], "start_delay_s"),
        (["duration_s:=1.0e9"], "duration_s"),
        (["duration_s:=1.0", "separation_time_s:=5.0"], "separation_time_s"),
    ],
)
def test_simulator_refuses_out_of_range_parameters(parameters: list[str], named: str) -> None:
    argv: list[str | Path] = [SIMULATOR, "--ros-args", "-p", f"scenario:={LINEAR}"]
    for parameter in parameters:
        argv += ["-p", parameter]
    assert_one_line_refusal(run_until_verdict(argv), named)
