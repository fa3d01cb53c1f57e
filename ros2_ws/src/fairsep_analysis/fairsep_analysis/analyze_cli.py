"""`analyze`: metrics, the Lyapunov certificate checked along the flight, and paper-style figures.

``analyze RUN`` where RUN is a run directory (``runs/<stamp>-<scenario>/``, holding ``bag/``) or
a bag directory. Writes ``RUN/report/{report.md, metrics.json, *.png}`` (``--out`` elsewhere).
Exit status: 0 = analysed; 3 = analysed, but the bag is partial (unfinished or damaged; the
report says so and the reason is printed); 2 = cannot be analysed (one line on stderr naming
the problem, nothing written).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from fairsep_analysis.analysis import Analysis, AnalysisOptions, analyze_flight
from fairsep_analysis.report import render_markdown, write_metrics
from fairsep_common.bag.metadata import METADATA_FILE
from fairsep_common.bag.reader import read_flight
from fairsep_common.errors import FairsepError

EXIT_OK = 0
EXIT_ERROR = 2
EXIT_PARTIAL = 3


def resolve_run(path: Path) -> tuple[Path, Path, str]:
    """(bag directory, default report directory, label) for a run or bag directory."""
    if (path / "bag").is_dir():
        return path / "bag", path / "report", path.name
    is_bag = (path / METADATA_FILE).is_file() or any(path.glob("*.mcap"))
    if is_bag and path.name == "bag":
        return path, path.parent / "report", path.parent.name
    return path, path / "report", path.name


def analyse_paths(
    run: Path,
    compare: Path | None = None,
    out_dir: Path | None = None,
    figures: bool = True,
    options: AnalysisOptions | None = None,
) -> tuple[list[Analysis], Path]:
    """Analyse a run (and optionally a second one) and write the report; return both.

    Raises:
        FairsepError: a bag cannot be read or analysed (the message names it).
    """
    bag, default_out, label = resolve_run(run)
    runs = [(bag, label)]
    if compare is not None:
        other_bag, _, other_label = resolve_run(compare)
        runs.append((other_bag, other_label if other_label != label else f"{other_label} (2)"))
    analyses = [analyze_flight(read_flight(path), options) for path, _ in runs]
    target = out_dir or default_out
    try:
        target.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise FairsepError(f"cannot create the report directory {target}: {error}") from None
    labels = [name for _, name in runs]
    names: list[str] = []
    if figures:
        # matplotlib costs ~0.6 s to import: only when drawing
        from fairsep_analysis.figures import write_figures  # noqa: PLC0415

        names = write_figures(target, [a.series for a in analyses], labels)
    metrics = [a.metrics for a in analyses]
    write_metrics(
        target / "metrics.json",
        metrics[0] if len(metrics) == 1 else {"run": metrics[0], "compare": metrics[1]},
    )
    (target / "report.md").write_text(render_markdown(metrics, labels, names))
    return analyses, target


def parser() -> argparse.ArgumentParser:
    """Command-line interface."""
    cli = argparse.ArgumentParser(prog="analyze", description=__doc__.split("\n")[0])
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


def main(argv: list[str] | None = None) -> None:
    """Entry point of the ``analyze`` executable."""
    args = parser().parse_args(argv)
    options = AnalysisOptions(uncertainty_as_disturbance=args.uncertainty_as_disturbance)
    started = time.perf_counter()
    try:
        analyses, target = analyse_paths(
            args.run, args.compare, args.out, not args.no_figures, options
        )
    except FairsepError as error:
        print(f"analyze: {error}", file=sys.stderr)
        sys.exit(EXIT_ERROR)
    except KeyboardInterrupt:
        sys.exit(130)
    partial = [a.metrics for a in analyses if a.metrics["partial"]]
    for metrics in partial:
        print(
            f"analyze: partial bag {metrics['bag']}: {metrics['partial_reason']}", file=sys.stderr
        )
    if not args.quiet:
        for analysis in analyses:
            metrics = analysis.metrics
            cert = metrics["certificate"]
            post = metrics["phases"]["post"]
            peak = metrics["separation"]["peak_abs_omega_z_after_switch_rad_s"]
            verdict = (
                "not evaluated"
                if not cert["evaluated"]
                else "holds"
                if cert["bound_holds"]
                else f"violated ({cert['violation_count']} intervals, {cert['violating_steps']}"
                f" steps, max excess {cert['max_excess']:.3g})"
            )
            peak_text = "–" if peak is None else f"{peak * 57.29577951308232:.3f} deg/s"
            settle = post["settling_time_s"]
            print(
                f"{metrics['bag']}: {metrics['states']} states; peak |omega_z| after switch"
                f" {peak_text}; omega_z settling"
                f" {'not settled' if settle is None else f'{settle:.3f} s'}; decay bound {verdict}"
            )
        print(f"report: {target / 'report.md'} ({time.perf_counter() - started:.2f} s)")
    sys.exit(EXIT_PARTIAL if partial else EXIT_OK)


__all__ = ["analyse_paths", "main", "resolve_run"]

if __name__ == "__main__":
    main()
