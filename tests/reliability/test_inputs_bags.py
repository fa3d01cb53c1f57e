"""A recovered bag is partial, and bad bags are refused.

A real flight is recorded once; its bag is then damaged the way a killed recorder leaves it (the
``.mcap`` cut mid-chunk, no ``metadata.yaml``), or given a garbage ``metadata.yaml``, or cut to
100 bytes. ``recover-bag`` and ``analyze`` are the installed executables.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from fairsep_common.exit_codes import EXIT_INCOMPLETE, EXIT_INVALID_INPUT, EXIT_OK
from inputs_harness import ANALYZE, RECOVER_BAG, run_cli

pytestmark = [pytest.mark.ros, pytest.mark.slow]


@pytest.fixture(scope="module")
def flown_bag(linear_run: Path) -> Path:
    """The bag of the session's real 2 s flight (tests/conftest.py: separation at 0.5 s, 64 KiB
    chunks: a fast run can fly within the 1 s flush period and leave every state in one 1 MiB
    chunk, which the cut below would then take whole). Read only: the tests change copies."""
    return linear_run / "bag"


def killed_copy(bag: Path, target: Path, fraction: float) -> Path:
    """The bag as a recorder killed at ``fraction`` of its writing leaves it."""
    target.mkdir(parents=True)
    (mcap,) = bag.glob("*.mcap")
    data = mcap.read_bytes()
    (target / mcap.name).write_bytes(data[: int(len(data) * fraction)])
    return target


def test_a_recovered_bag_is_analysed_as_partial(flown_bag: Path, tmp_path: Path) -> None:
    bag = killed_copy(flown_bag, tmp_path / "run" / "bag", 0.6)
    recovered = run_cli([RECOVER_BAG, bag])
    assert recovered.code == EXIT_OK, recovered.output
    assert "marked partial" in recovered.output
    metadata = (bag / "metadata.yaml").read_text()
    assert "fairsep.partial: 'true'" in metadata and "fairsep.missing" in metadata
    analysed = run_cli([ANALYZE, bag.parent, "--no-figures"])
    assert analysed.code == EXIT_INCOMPLETE, analysed.output
    metrics = json.loads((bag.parent / "report" / "metrics.json").read_text())
    assert metrics["partial"] is True
    assert "recovered from" in metrics["partial_reason"]
    assert "partial bag" in analysed.output


def test_a_complete_bag_recovered_elsewhere_is_not_partial(flown_bag: Path, tmp_path: Path) -> None:
    copy = tmp_path / "bag"
    shutil.copytree(flown_bag, copy)
    (copy / "metadata.yaml").unlink()
    out = tmp_path / "run" / "bag"
    assert run_cli([RECOVER_BAG, copy, "--output", out]).code == EXIT_OK
    analysed = run_cli([ANALYZE, out, "--no-figures", "--quiet"])
    metrics = json.loads((out.parent / "report" / "metrics.json").read_text())
    assert metrics["partial"] is False, analysed.output


@pytest.mark.parametrize(
    "garbage",
    [
        bytes(range(256)) * 4,
        b"rosbag2_bagfile_information: 5\n",
        b"rosbag2_bagfile_information: {topics_with_message_count: [1, {a: 2}]}\n",
        b"rosbag2_bagfile_information: {relative_file_paths: [../../../etc/passwd]}\n",
        b"[" * 50_000,
        b"- just\n- a list\n",
    ],
)
def test_garbage_metadata_is_no_traceback(flown_bag: Path, tmp_path: Path, garbage: bytes) -> None:
    bag = tmp_path / "bag"
    shutil.copytree(flown_bag, bag)
    (bag / "metadata.yaml").write_bytes(garbage)
    recovered = run_cli([RECOVER_BAG, bag])
    assert "Traceback" not in recovered.output, recovered.output
    assert recovered.code == EXIT_OK, recovered.output  # the .mcap is intact: all recovered
    analysed = run_cli([ANALYZE, bag, "--no-figures", "--quiet"])
    assert "Traceback" not in analysed.output and analysed.code == EXIT_OK, analysed.output


def test_recover_bag_on_a_100_byte_file_fails(flown_bag: Path, tmp_path: Path) -> None:
    bag = tmp_path / "stub"
    bag.mkdir()
    (mcap,) = flown_bag.glob("*.mcap")
    (bag / mcap.name).write_bytes(mcap.read_bytes()[:100])
    recovered = run_cli([RECOVER_BAG, bag])
    assert recovered.code == EXIT_INVALID_INPUT, recovered.output
    assert "Traceback" not in recovered.output
    assert str(bag) in recovered.last_line
