"""One exit-code table for every executable (docs/ros.md), matching fairsep_common.exit_codes."""

from __future__ import annotations

import re
from pathlib import Path

from fairsep_common import exit_codes

REPO = Path(__file__).resolve().parents[2]
DOC = REPO / "docs" / "ros.md"


def _console_scripts() -> set[str]:
    names: set[str] = set()
    for setup in (REPO / "ros2_ws" / "src").glob("*/setup.py"):
        names |= set(re.findall(r'"([\w-]+) = [\w.]+:main"', setup.read_text()))
    return names


def _table(header: str) -> dict[str, str]:
    """First column -> second column of the markdown table whose header row starts ``header``."""
    lines = DOC.read_text().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(header))
    rows: dict[str, str] = {}
    for line in lines[start + 2 :]:
        if not line.startswith("|"):
            break
        cells = [cell.strip() for cell in line.strip("|").split("|")]
        rows[cells[0].strip("`")] = cells[1]
    return rows


def test_the_code_table_defines_every_exit_code_once() -> None:
    meanings = _table("| code | meaning |")
    defined = {getattr(exit_codes, name) for name in exit_codes.__all__ if name.startswith("EXIT_")}
    assert {int(code) for code in meanings} == defined
    assert meanings["0"].startswith("done") and meanings["2"].startswith("bad input")
    assert meanings["3"].startswith("refused") and meanings["130"].startswith("interrupted")
    assert meanings["4"].startswith("incomplete")


def test_every_executable_has_a_row_using_only_defined_codes() -> None:
    rows = _table("| executable | exit codes |")
    scripts = _console_scripts()
    assert len(scripts) >= 9
    assert set(rows) == scripts
    defined = {str(getattr(exit_codes, name)) for name in exit_codes.__all__}
    for name, text in rows.items():
        used = set(re.findall(r"(?:^|; )(\d+)", text))
        assert used and used <= defined, (name, text)
        assert "0" in used, name
