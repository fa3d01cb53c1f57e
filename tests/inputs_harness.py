"""Running an installed fairsep executable on a bad input and reading its verdict."""

from __future__ import annotations

import os
import subprocess
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from ros_harness import INSTALL_DIR

CONTROLLER = INSTALL_DIR / "fairsep_control" / "lib" / "fairsep_control" / "controller"
SIMULATOR = INSTALL_DIR / "fairsep_sim" / "lib" / "fairsep_sim" / "simulator"
SYNTHESIZE = INSTALL_DIR / "fairsep_control" / "lib" / "fairsep_control" / "synthesize"
RECOVER_BAG = INSTALL_DIR / "fairsep_bringup" / "lib" / "fairsep_bringup" / "recover-bag"
SCENARIO = INSTALL_DIR / "fairsep_bringup" / "lib" / "fairsep_bringup" / "scenario"
ANALYZE = INSTALL_DIR / "fairsep_analysis" / "lib" / "fairsep_analysis" / "analyze"
REPLAY = INSTALL_DIR / "fairsep_bringup" / "lib" / "fairsep_bringup" / "replay"
#: What a node logs once it has accepted its input and serves (the input was not refused).
SERVING_MARKS = ("flying gain set", "substeps, separation t0")


@dataclass(frozen=True)
class Verdict:
    """How an executable met an input: its exit code (None: it accepted and served) and output."""

    code: int | None
    output: str

    @property
    def last_line(self) -> str:
        """The last non-empty output line (where the one-line refusal is)."""
        lines = [line for line in self.output.splitlines() if line.strip()]
        return lines[-1] if lines else ""


def run_until_verdict(
    argv: Sequence[str | Path], timeout_s: float = 120.0, serving: Sequence[str] = SERVING_MARKS
) -> Verdict:
    """Run ``argv`` until it exits or logs that it serves (then stop it: the input was taken).

    A refused input ends the process with a code; an accepted one makes a node log one of
    ``serving`` and keep running, so it is stopped and reported with ``code`` None.
    """
    process = subprocess.Popen(
        [str(item) for item in argv],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        env=dict(os.environ),
    )
    assert process.stdout is not None
    seen: list[str] = []
    try:
        for line in process.stdout:
            seen.append(line)
            if any(mark in line for mark in serving):
                process.terminate()
                process.wait(timeout=timeout_s)
                return Verdict(None, "".join(seen))
        return Verdict(process.wait(timeout=timeout_s), "".join(seen))
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()
        process.stdout.close()


def run_cli(argv: Sequence[str | Path], timeout_s: float = 300.0) -> Verdict:
    """Run a command-line tool to its end."""
    result = subprocess.run(
        [str(item) for item in argv],
        capture_output=True,
        text=True,
        timeout=timeout_s,
        check=False,
    )
    return Verdict(result.returncode, result.stdout + result.stderr)
