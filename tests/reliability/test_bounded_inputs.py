"""Bounded inputs: hostile files and settings are refused by kind and size, in one line.

Each test reproduces a finding of the hostile probe (an alias bomb, a K of 10^6 entries, a FIFO
where a file belongs, a link to /dev/zero as a bag, an absurd run count, a broken scheduler
address, an out-of-range ROS domain) and asserts the refusal; on the code before the bounds each
of them fails (hangs past its timeout, or passes the input on).
"""

from __future__ import annotations

import os
import shutil
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from fairsep_analysis.analyze_cli import analyse_paths
from fairsep_bringup.recover_bag import main as recover_bag_main
from fairsep_common.bag.metadata import BagError, find_mcap_file
from fairsep_common.errors import FairsepError
from fairsep_common.exit_codes import EXIT_INVALID_INPUT, EXIT_REFUSED
from fairsep_common.yaml_files import check_params_file, read_yaml
from fairsep_montecarlo.campaign import CampaignError, load_campaign
from fairsep_montecarlo.cli import main as montecarlo_main
from ros_harness import INSTALL_DIR, SCENARIO

CONTROLLER = INSTALL_DIR / "fairsep_control" / "lib" / "fairsep_control" / "controller"
LINEAR = "paper-3.2-linear-uncertain"


def _bomb(levels: int = 9) -> str:
    """A billion-laughs document: a few hundred bytes that expand to 9**levels strings."""
    lines = ['a0: &a0 ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]']
    for level in range(1, levels):
        refs = ",".join([f"*a{level - 1}"] * 9)
        lines.append(f"a{level}: &a{level} [{refs}]")
    return "\n".join(lines) + "\n"


def test_a_yaml_alias_bomb_is_refused_at_once_in_a_short_message(tmp_path: Path) -> None:
    scenario = tmp_path / "scenario.yaml"
    scenario.write_text(_bomb())
    started = time.monotonic()
    with pytest.raises(FairsepError) as refused:
        read_yaml(scenario, FairsepError, "scenario file")
    assert time.monotonic() - started < 5.0
    assert "expands to more than" in str(refused.value)
    assert len(str(refused.value)) < 300


def test_an_alias_bomb_in_a_campaign_description_is_refused(tmp_path: Path) -> None:
    campaign = tmp_path / "campaign.yaml"
    campaign.write_text(_bomb() + "name: bomb\ndescription: *a8\nruns: 10\nmaster_seed: 1\n")
    started = time.monotonic()
    with pytest.raises(CampaignError, match="expands to more than"):
        load_campaign(str(campaign))
    assert time.monotonic() - started < 5.0


def test_campaign_runs_are_bounded_and_a_long_bad_value_is_quoted_short(tmp_path: Path) -> None:
    campaign = tmp_path / "campaign.yaml"
    campaign.write_text("name: many\nruns: 10000000000\nmaster_seed: 1\n")
    with pytest.raises(CampaignError, match="must be <= 1000000"):
        load_campaign(str(campaign))
    campaign.write_text(f"name: long\nruns: '{'9' * 100_000}'\nmaster_seed: 1\n")
    with pytest.raises(CampaignError) as refused:
        load_campaign(str(campaign))
    assert "100000 characters" in str(refused.value)
    assert len(str(refused.value)) < 400


def test_a_params_file_with_a_million_gains_is_refused_before_rcl_parses_it(
    tmp_path: Path, gains_file: Path
) -> None:
    huge = tmp_path / "huge.yaml"
    huge.write_text(
        gains_file.read_text().replace(
            "gain_set:\n", "gain_set:\n      K_huge: [" + "0.0, " * 10**6 + "0.0]\n", 1
        )
    )
    started = time.monotonic()
    with pytest.raises(FairsepError, match="params file"):
        check_params_file(huge, FairsepError)
    assert time.monotonic() - started < 2.0
    check_params_file(gains_file, FairsepError)  # a real gains file passes
    dense = tmp_path / "dense.yaml"  # small enough in bytes, too many items
    dense.write_text("/**:\n  ros__parameters:\n    x: [" + "0," * 100_000 + "0]\n")
    with pytest.raises(FairsepError, match="list items"):
        check_params_file(dense, FairsepError)
    result = subprocess.run(
        [sys.executable, str(CONTROLLER), "--ros-args", "--params-file", str(huge)],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert result.returncode == EXIT_INVALID_INPUT, result.stderr[-2000:]
    assert "params file" in result.stderr and len(result.stderr.splitlines()) == 1


def test_a_fifo_is_refused_as_such_wherever_a_file_is_read(tmp_path: Path) -> None:
    fifo = tmp_path / "gains.yaml"
    os.mkfifo(fifo)
    with pytest.raises(FairsepError, match="FIFO"):
        read_yaml(fifo, FairsepError, "gains file")
    with pytest.raises(CampaignError, match="FIFO"):
        load_campaign(str(fifo))
    controller = subprocess.run(  # rcl's parser would block on the FIFO forever
        [sys.executable, str(CONTROLLER), "--ros-args", "--params-file", str(fifo)],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert controller.returncode == EXIT_INVALID_INPUT
    assert "FIFO" in controller.stderr, controller.stderr[-2000:]
    scenario = subprocess.run(
        [str(SCENARIO), "--gains", str(fifo), "--runs-dir", str(tmp_path / "runs")],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert scenario.returncode == EXIT_INVALID_INPUT
    assert "FIFO" in scenario.stderr and "no such file" not in scenario.stderr
    bag = tmp_path / "bag"
    bag.mkdir()
    os.mkfifo(bag / "flight_0.mcap")
    with pytest.raises(BagError, match="FIFO"):
        find_mcap_file(bag)


def test_an_out_of_range_ros_domain_id_is_refused_before_any_run_directory(
    tmp_path: Path,
) -> None:
    runs = tmp_path / "runs"
    result = subprocess.run(
        [str(SCENARIO), "--scenario", LINEAR, "--runs-dir", str(runs)],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
        env={**os.environ, "ROS_DOMAIN_ID": "240"},
    )
    assert result.returncode == EXIT_INVALID_INPUT, result.stderr[-2000:]
    assert "ROS_DOMAIN_ID" in result.stderr and len(result.stderr.splitlines()) == 1
    assert not runs.exists() or not any(runs.iterdir())


def test_recover_bag_changes_nothing_on_a_link_to_dev_zero(tmp_path: Path) -> None:
    bag = tmp_path / "bag"
    bag.mkdir()
    (bag / "flight_0.mcap").symlink_to("/dev/zero")
    before = sorted(p.name for p in bag.iterdir())
    for _ in range(2):  # the second call says the same: nothing was renamed or written
        assert recover_bag_main([str(bag)]) == EXIT_INVALID_INPUT
        assert sorted(p.name for p in bag.iterdir()) == before
        assert (bag / "flight_0.mcap").is_symlink()


def test_analyze_does_not_write_its_report_through_a_symlink(
    linear_run: Path, tmp_path: Path
) -> None:
    run = tmp_path / "run"  # a copy of the session's flight (tests/conftest.py), bag and summary
    shutil.copytree(linear_run, run, ignore=shutil.ignore_patterns("report"))
    outside = tmp_path / "outside"
    outside.mkdir()
    (run / "report").symlink_to(outside, target_is_directory=True)
    with pytest.raises(FairsepError, match="symlink"):
        analyse_paths(run, None, None, False)
    assert not any(outside.iterdir())


def _closed_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


@pytest.mark.parametrize(
    ("address", "code", "text"),
    [
        ("not-an-address", EXIT_INVALID_INPUT, "expected tcp://host:port"),
        ("tcp://127.0.0.1:99999", EXIT_INVALID_INPUT, "expected tcp://host:port"),
        (None, EXIT_REFUSED, "no scheduler reachable"),
    ],
)
def test_a_broken_scheduler_ends_in_one_line_and_an_exit_code(
    address: str | None, code: int, text: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    address = address or f"tcp://127.0.0.1:{_closed_port()}"
    argv = ["run", "--campaign", "example", "--scheduler", address, "--out", str(tmp_path / "o")]
    with pytest.raises(SystemExit) as ended:
        montecarlo_main(argv)
    assert ended.value.code == code
    error = capsys.readouterr().err
    assert text in error and len(error.strip().splitlines()) == 1, error
