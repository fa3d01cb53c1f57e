"""The recover-bag executable: refused inputs exit 2 with one message."""

from pathlib import Path

import pytest

from fairsep_bringup.recover_bag import main as recover_main


def test_recover_cli(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bag = tmp_path / "bag"
    bag.mkdir()
    (bag / "bag_0.mcap").write_bytes(b"not an mcap file at all")
    assert recover_main([str(bag)]) == 2
    assert "not an MCAP file" in capsys.readouterr().err
    empty = tmp_path / "empty"
    empty.mkdir()
    assert recover_main([str(empty)]) == 2
