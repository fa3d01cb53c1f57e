"""Damaged copies of real bags: a clear one-line error (exit 2), or an incomplete flight (exit 4).

Incomplete: a partial bag, a flight cut short, or states without commands (docs/ros.md).
"""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import pytest
from mcap.reader import make_reader

from fairsep_common.exit_codes import EXIT_INCOMPLETE, EXIT_INVALID_INPUT
from fairsep_common.ros.topics import STATE_TOPIC

from .conftest import ANALYZE, copy_run, rewrite_bag

EXIT_ERROR = EXIT_INVALID_INPUT
EXIT_PARTIAL = EXIT_INCOMPLETE


def analyze(path: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [str(ANALYZE), str(path), "--no-figures", "--quiet"],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )


def assert_clear_error(result: subprocess.CompletedProcess[str], *words: str) -> None:
    assert result.returncode == EXIT_ERROR, result.stdout + result.stderr
    assert "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    for word in words:
        assert word in lines[0], lines[0]


def mcap_of(run: Path) -> Path:
    (path,) = sorted((run / "bag").glob("*.mcap"))
    return path


def test_missing_bag(tmp_path: Path) -> None:
    assert_clear_error(analyze(tmp_path / "nothing-here"), "no such bag directory")


def test_directory_that_is_not_a_bag(tmp_path: Path) -> None:
    (tmp_path / "empty").mkdir()
    assert_clear_error(analyze(tmp_path / "empty"), "not a rosbag2 bag")


def test_truncated_bag_is_analysed_as_partial(linear_run: Path, tmp_path: Path) -> None:
    run = copy_run(linear_run, tmp_path / "run")
    mcap = mcap_of(run)
    data = mcap.read_bytes()
    mcap.write_bytes(data[: int(len(data) * 0.6)])
    result = analyze(run)
    assert result.returncode == EXIT_PARTIAL, result.stderr
    assert "partial bag" in result.stderr and "ends early" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    metrics = json.loads((run / "report" / "metrics.json").read_text())
    assert metrics["partial"] and "ends early" in metrics["partial_reason"]
    complete = json.loads((linear_run / "summary.json").read_text())["states"]
    assert 0 < metrics["states"] < complete
    assert "PARTIAL BAG" in (run / "report" / "report.md").read_text()


def test_truncated_to_nothing_readable(linear_run: Path, tmp_path: Path) -> None:
    run = copy_run(linear_run, tmp_path / "run")
    mcap = mcap_of(run)
    mcap.write_bytes(mcap.read_bytes()[:5])
    assert_clear_error(analyze(run), "not a readable MCAP file")


def test_overwritten_bytes_stop_at_the_corrupt_chunk(linear_run: Path, tmp_path: Path) -> None:
    run = copy_run(linear_run, tmp_path / "run")
    mcap = mcap_of(run)
    with mcap.open("rb") as stream:
        summary = make_reader(stream).get_summary()
    assert summary is not None
    # Damage a chunk after the first one holding states, so that some states come before it:
    # the recorder may flush a chunk with the latched GainSet alone first, and how many chunks a
    # 2 s flight fills depends on timing (the middle chunk by count was once the first state one).
    (state_channel,) = [c.id for c in summary.channels.values() if c.topic == STATE_TOPIC]
    chunks = sorted(summary.chunk_indexes, key=lambda c: c.chunk_start_offset)
    with_states = [c for c in chunks if state_channel in c.message_index_offsets]
    assert len(with_states) >= 2, [c.message_index_offsets for c in chunks]
    target = with_states[max(len(with_states) // 2, 1)]  # in the middle of the flight
    middle = target.chunk_start_offset + target.chunk_length // 2
    data = bytearray(mcap.read_bytes())
    data[middle : middle + 64] = b"\xa5" * 64
    mcap.write_bytes(bytes(data))
    result = analyze(run)
    assert result.returncode == EXIT_PARTIAL, result.stderr
    assert "Traceback" not in result.stderr
    metrics = json.loads((run / "report" / "metrics.json").read_text())
    assert metrics["partial"]
    assert "rosbags cannot read the bag" in metrics["partial_reason"]
    # the stream stops at the damaged chunk: what came before it is analysed, nothing after
    complete = json.loads((linear_run / "summary.json").read_text())["states"]
    assert 0 < metrics["states"] < complete
    assert metrics["first_step"] == 0


def test_corrupt_file_header(linear_run: Path, tmp_path: Path) -> None:
    run = copy_run(linear_run, tmp_path / "run")
    mcap = mcap_of(run)
    data = bytearray(mcap.read_bytes())
    data[:8] = b"NOTMCAP!"
    mcap.write_bytes(bytes(data))
    assert_clear_error(analyze(run), "not a readable MCAP file")


def test_missing_metadata_is_reported_as_unfinished(linear_run: Path, tmp_path: Path) -> None:
    run = copy_run(linear_run, tmp_path / "run")
    (run / "bag" / "metadata.yaml").unlink()
    result = analyze(run)
    assert result.returncode == EXIT_PARTIAL, result.stderr
    assert "no metadata.yaml" in result.stderr
    metrics = json.loads((run / "report" / "metrics.json").read_text())
    # the .mcap itself is complete: every state is still there
    assert metrics["states"] == json.loads((linear_run / "summary.json").read_text())["states"]


def test_bag_without_the_state_topic(linear_run: Path, tmp_path: Path) -> None:
    bag = rewrite_bag(linear_run / "bag", tmp_path / "bag", drop_topics=["/fairsep/state"])
    assert_clear_error(analyze(bag), "no fairsep_msgs/msg/VehicleState topic")


def test_incompatible_message_version(linear_run: Path, tmp_path: Path) -> None:
    def without_omega_z(type_name: str, definition: str) -> str:
        if type_name != "fairsep_msgs/msg/VehicleState":
            return definition
        lines = definition.splitlines()
        return "\n".join(line for line in lines if not line.startswith("float64 omega_z"))

    bag = rewrite_bag(linear_run / "bag", tmp_path / "bag", edit_definition=without_omega_z)
    assert_clear_error(analyze(bag), "VehicleState", "omega_z", "incompatible message version")


@pytest.mark.parametrize("field", ["alpha", "step"])
def test_changed_field_type_is_incompatible(linear_run: Path, tmp_path: Path, field: str) -> None:
    def retyped(type_name: str, definition: str) -> str:
        if type_name != "fairsep_msgs/msg/VehicleState":
            return definition
        return "\n".join(
            f"int32 {field}" if line.split("#")[0].split()[1:2] == [field] else line
            for line in definition.splitlines()
        )

    bag = rewrite_bag(linear_run / "bag", tmp_path / "bag", edit_definition=retyped)
    assert_clear_error(analyze(bag), "VehicleState", field, "incompatible message version")


def test_states_without_commands_make_the_flight_incomplete(
    linear_run: Path, tmp_path: Path
) -> None:
    run = tmp_path / "run"
    run.mkdir()
    rewrite_bag(linear_run / "bag", run / "bag", drop_topics=["/fairsep/elevator_cmd"])
    result = subprocess.run(
        [str(ANALYZE), str(run), "--no-figures"],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert result.returncode == EXIT_INCOMPLETE, result.stdout + result.stderr
    states = json.loads((linear_run / "summary.json").read_text())["states"]
    assert f"{states} state(s) without a command" in result.stderr
    (summary_line,) = [line for line in result.stdout.splitlines() if " states" in line]
    assert "INCOMPLETE" in summary_line and "without a command" in summary_line


def test_flight_cut_short_against_its_plan_is_incomplete(linear_run: Path, tmp_path: Path) -> None:
    """The run's summary.json planned more steps than the bag holds (a simulator cut short)."""
    run = copy_run(linear_run, tmp_path / "run")
    summary = json.loads((run / "summary.json").read_text())
    assert summary["completed"] is True
    planned = summary["planned_steps"]
    summary["planned_steps"] = planned * 2
    (run / "summary.json").write_text(json.dumps(summary))
    result = analyze(run)
    assert result.returncode == EXIT_INCOMPLETE, result.stderr
    assert f"cut short: last state step {planned} of {planned * 2}" in result.stderr
    assert analyze(linear_run).returncode == 0  # the complete original
