"""The ``analyze`` executable: the figure worker is forked before the analysis modules load.

Drawing the figures is the longest part of ``analyze`` after the bag is read, and the worker
first imports matplotlib (~0.4 s). Forked here, from an interpreter that has loaded only the
standard library, it imports matplotlib while this process imports numpy and the analysis and
reads the bag (:mod:`fairsep_analysis.figure_workers`); forked after those imports, its import
was the longest step between the analysis and the figures. The rest is
:func:`fairsep_analysis.analyze_cli.run`, whose docstring is the usage.
"""

from __future__ import annotations

from fairsep_analysis.analyze_args import parser
from fairsep_analysis.figure_workers import FigureWorkers

__all__ = ["main"]


def main(argv: list[str] | None = None) -> None:
    """Entry point of the ``analyze`` executable (module docstring)."""
    args = parser().parse_args(argv)
    workers = None if args.no_figures else FigureWorkers()
    try:
        from fairsep_analysis.analyze_cli import run  # noqa: PLC0415 - after the fork

        run(args, workers)
    finally:
        if workers is not None:
            workers.close()
