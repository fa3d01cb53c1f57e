"""The README is a front door and docs/ a reference: sizes, an index, and paths that exist."""

from __future__ import annotations

import re
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
SRC = REPO / "ros2_ws" / "src"
README = REPO / "README.md"
DOCS = REPO / "docs"
PAGES = sorted(DOCS.glob("*.md"))

# A path-like token (two or more segments) in text, in backticks or as a markdown link target.
PATH_TOKEN = re.compile(r"(?:^|(?<=[\s`(\"]))((?:\.\./)?[\w.{},-]+(?:/[\w.{},*<>-]+)+/?)")
ROOTS = ("bench", "docs", "tests", "tools", "ros2_ws", ".ci", "data")


def _expand(path: str) -> list[str]:
    """``a/{b,c}.py`` -> ``a/b.py``, ``a/c.py``."""
    match = re.search(r"\{([^}]*)\}", path)
    if match is None:
        return [path]
    return [
        expanded
        for alternative in match.group(1).split(",")
        for expanded in _expand(path[: match.start()] + alternative + path[match.end() :])
    ]


def _checked(path: str) -> bool:
    """Whether ``path`` names a file of this repository (not a placeholder or an output)."""
    if "://" in path:
        return False
    first = path.split("/", maxsplit=1)[0]
    if any(mark in path for mark in "<>*") or path.startswith(("ros2_ws/install", "ros2_ws/build")):
        return False
    if first.startswith("fairsep_msgs") and "." not in path.rsplit("/", 1)[-1]:
        return False  # an interface type name, fairsep_msgs/VehicleState
    return first in ROOTS or first.startswith("fairsep_") or first == ".."


def _exists(path: str, page: Path) -> bool:
    path = path.rstrip("/.,;:")
    packages = [p for p in SRC.iterdir() if p.is_dir()]
    candidates = [REPO / path, page.parent / path, SRC / path]
    candidates += [package / path for package in packages]  # fairsep_sim/test/...
    candidates += [package / package.name / path for package in packages]  # data/..., core/...
    first = path.split("/", maxsplit=1)[0]
    if first.startswith("fairsep_"):
        candidates.append(SRC / first / path)  # fairsep_sim/core/x.py -> the python package
    return any(candidate.exists() for candidate in candidates)


def test_the_readme_is_short_and_has_no_dates_hashes_or_issue_numbers() -> None:
    text = README.read_text(encoding="utf-8")
    assert len(text.splitlines()) <= 250
    assert not re.search(r"\b20\d\d-\d\d-\d\d\b", text), "a date"
    assert not re.search(r"\b(?=[0-9a-f]*\d)(?=[0-9a-f]*[a-f])[0-9a-f]{7,40}\b", text), "a hash"
    assert not re.search(r"\bissue \d", text, re.IGNORECASE), "an issue number"


def test_the_readme_names_every_executable_with_its_package() -> None:
    text = README.read_text(encoding="utf-8")
    for setup in SRC.glob("*/setup.py"):
        for script in re.findall(r'"([\w-]+) = [\w.]+:main"', setup.read_text()):
            assert re.search(rf"\| `{script}` \| {setup.parent.name} \|", text), script


def test_the_docs_index_lists_every_page_and_only_pages_that_exist() -> None:
    index = (DOCS / "README.md").read_text(encoding="utf-8")
    listed = set(re.findall(r"\]\(([\w.-]+\.md)\)", index))
    assert listed == {page.name for page in PAGES if page.name != "README.md"}


def test_every_path_a_doc_names_exists() -> None:
    missing = []
    for page in [README, *PAGES]:
        for number, line in enumerate(page.read_text(encoding="utf-8").splitlines(), 1):
            for token in PATH_TOKEN.findall(line):
                for path in _expand(token):
                    if _checked(path) and not _exists(path, page):
                        missing.append(f"{page.relative_to(REPO)}:{number}: {path}")
    assert not missing, "\n".join(missing)
