"""`make setup` refuses bad environments with one message naming what is missing."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import pytest

from ros_harness import REPO_ROOT

SETUP = REPO_ROOT / "tools" / "setup.sh"


def run_setup(tmp_path: Path, **env: str) -> subprocess.CompletedProcess[str]:
    environ = dict(os.environ)
    environ["FAIRSEP_VENV"] = str(tmp_path / "venv")  # never touch the real .venv
    environ.update(env)
    return subprocess.run(
        ["bash", str(SETUP)], check=False, capture_output=True, text=True, env=environ, timeout=120
    )


def fake_python(tmp_path: Path, version: str, implementation: str = "CPython") -> Path:
    script = tmp_path / "python-fake"
    script.write_text(
        "#!/bin/sh\n"
        f'case "$2" in *implementation*) echo {implementation};; *) echo {version};; esac\n'
    )
    script.chmod(0o755)
    return script


@pytest.mark.parametrize("version", ["3.10", "3.12", "3.13"])
def test_unsupported_python_is_refused(tmp_path: Path, version: str) -> None:
    result = run_setup(tmp_path, FAIRSEP_PYTHON=str(fake_python(tmp_path, version)))
    assert result.returncode != 0
    assert f"CPython {version}" in result.stderr
    assert "supported: CPython 3.11" in result.stderr
    assert not (tmp_path / "venv").exists()


def test_pypy_is_refused(tmp_path: Path) -> None:
    result = run_setup(tmp_path, FAIRSEP_PYTHON=str(fake_python(tmp_path, "3.11", "PyPy")))
    assert result.returncode != 0
    assert "PyPy 3.11" in result.stderr


def test_missing_cmake_is_named(tmp_path: Path) -> None:
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    for tool in ("bash", "make", "cc", "gcc", "c++", "g++", "cat", "sha256sum", "cut"):
        found = shutil.which(tool)
        if found:
            (bin_dir / tool).symlink_to(found)
    result = run_setup(tmp_path, PATH=str(bin_dir))
    assert result.returncode != 0
    assert "'cmake' not found" in result.stderr
    assert "install CMake" in result.stderr


def test_missing_compiler_is_named(tmp_path: Path) -> None:
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    for tool in ("bash", "make", "cmake", "cat", "sha256sum", "cut"):
        found = shutil.which(tool)
        if found:
            (bin_dir / tool).symlink_to(found)
    result = run_setup(tmp_path, PATH=str(bin_dir))
    assert result.returncode != 0
    assert "no C compiler" in result.stderr


def test_unreachable_registry_is_named(tmp_path: Path) -> None:
    """With no reachable index, setup says so and leaves no stamp that would skip the retry."""
    result = run_setup(
        tmp_path,
        PIP_CONFIG_FILE=os.devnull,
        PIP_INDEX_URL="http://127.0.0.1:9/simple",
        PIP_NO_INDEX="",
        PIP_FIND_LINKS="",
        PIP_RETRIES="0",
        PIP_DEFAULT_TIMEOUT="2",
    )
    assert result.returncode != 0
    assert "could not reach the package registry" in result.stderr
    assert not (tmp_path / "venv" / ".fairsep-deps").exists()
