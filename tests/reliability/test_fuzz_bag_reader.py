"""Property-based fuzzing of the bag reader and recover-bag on damaged bags.

A real recorded flight is damaged at random (bytes overwritten, cut out or inserted, the file
truncated, metadata.yaml replaced); ``read_flight`` either reads it (partial where it must be)
or raises a FairsepError naming the bag, and ``recover_bag`` likewise: never another exception.
"""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fairsep_common.bag.reader import read_flight
from fairsep_common.bag.recovery import recover_bag
from fuzz_strategies import FUZZ, loads_or_refuses

pytestmark = [pytest.mark.ros, pytest.mark.slow]


@pytest.fixture(scope="module")
def flown_bag(linear_run: Path) -> Path:
    """The bag of the session's real 2 s flight (separation at 0.5 s); damaged as copies."""
    return linear_run / "bag"


@st.composite
def damage(draw: st.DrawFn, size: int) -> list[tuple[str, int, bytes]]:
    """A few edits of a file of ``size`` bytes: (kind, offset, bytes)."""
    edits = []
    for _ in range(draw(st.integers(min_value=1, max_value=3))):
        kind = draw(st.sampled_from(["overwrite", "cut", "insert", "truncate", "flip"]))
        offset = draw(st.integers(min_value=0, max_value=max(size - 1, 0)))
        edits.append((kind, offset, draw(st.binary(min_size=1, max_size=64))))
    return edits


def damaged_copy(bag: Path, target: Path, edits: list[tuple[str, int, bytes]]) -> Path:
    shutil.copytree(bag, target)
    (mcap,) = target.glob("*.mcap")
    data = bytearray(mcap.read_bytes())
    for kind, wanted, chunk in edits:
        offset = min(wanted, len(data))
        if kind == "overwrite":
            data[offset : offset + len(chunk)] = chunk
        elif kind == "cut":
            del data[offset : offset + 16 * len(chunk)]
        elif kind == "insert":
            data[offset:offset] = chunk
        elif kind == "truncate":
            del data[offset:]
        elif offset < len(data):
            data[offset] ^= 1 << (chunk[0] % 8)
    mcap.write_bytes(bytes(data))
    return target


@settings(FUZZ, max_examples=40)
@given(data=st.data(), drop_metadata=st.booleans())
def test_damaged_bags_read_or_refuse(
    flown_bag: Path, data: st.DataObject, drop_metadata: bool
) -> None:
    (mcap,) = flown_bag.glob("*.mcap")
    edits = data.draw(damage(mcap.stat().st_size))
    with tempfile.TemporaryDirectory() as directory:
        bag = damaged_copy(flown_bag, Path(directory) / "bag", edits)
        if drop_metadata:
            (bag / "metadata.yaml").unlink()
        log = loads_or_refuses(lambda: read_flight(bag), str(bag))
        if log is not None and drop_metadata:
            assert log.partial  # no metadata: never read as a clean recording
        report = loads_or_refuses(lambda: recover_bag(bag, Path(directory) / "out"), str(bag))
        if report is not None and not report.was_complete:
            again = loads_or_refuses(lambda: read_flight(Path(directory) / "out"), "out")
            assert again is None or again.partial
