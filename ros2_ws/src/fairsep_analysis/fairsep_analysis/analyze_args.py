"""The command line of ``analyze`` (ROS-free, standard library only: read before the fork in
fairsep_analysis.analyze_entry)."""

from __future__ import annotations

import argparse
from pathlib import Path

__all__ = ["parser"]


def parser() -> argparse.ArgumentParser:
    """Command-line interface of ``analyze``."""
    cli = argparse.ArgumentParser(
        prog="analyze",
        description="`analyze`: metrics, the Lyapunov certificate checked along the flight,"
        " and paper-style figures.",
    )
    cli.add_argument("run", type=Path, help="run directory (with bag/) or bag directory")
    cli.add_argument("--compare", type=Path, help="a second run, put side by side in the report")
    cli.add_argument("--out", type=Path, help="report directory (default: RUN/report)")
    cli.add_argument("--no-figures", action="store_true", help="metrics and report.md only")
    cli.add_argument(
        "--uncertainty-as-disturbance",
        action="store_true",
        help="treat every F(t) != 0 as a disturbance in the decay check (default: F with"
        " ||F|| <= 1 is covered when the gain set certifies robust decay)",
    )
    cli.add_argument("--quiet", action="store_true", help="print only errors")
    return cli
