"""`analyze`: metrics, the Lyapunov certificate checked along the flight, and paper-style figures.

``analyze RUN`` where RUN is a run directory (``runs/<stamp>-<scenario>/``, holding ``bag/``) or
a bag directory. Writes ``RUN/report/{report.md, metrics.json, *.png}`` (``--out`` elsewhere).
Symlinks: a ``RUN/report`` that is a symlink, or holds one, is refused (exit 2, nothing written):
the run's report stays inside the run; an explicit ``--out`` is the user's and is followed.
Exit status (the table in docs/ros.md): 0 = analysed, the flight complete; 4 = analysed, but the
flight is incomplete: the bag is partial (unfinished or damaged), the flight was cut short (the
run's ``summary.json`` says the simulator did not fly every planned step), states lack
commands, or the record is disputed (foreign messages in the loop topics the verdict depends on:
a second GainSet, foreign states, statuses, separation events or /clock, a V that disagrees
with the controller's; fairsep_analysis.record_checks); the report says so and one line on
stderr names why; 2 = cannot be analysed (one line on stderr naming the problem, nothing
written).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from fairsep_analysis.analysis import Analysis, AnalysisOptions, analyze_flight
from fairsep_analysis.analyze_args import parser
from fairsep_analysis.figure_workers import FigureWorkers
from fairsep_analysis.report import render_markdown, write_metrics
from fairsep_common.bag.latency import latency_summary, state_command_latency
from fairsep_common.bag.metadata import METADATA_FILE
from fairsep_common.bag.reader import FlightLog, read_flight
from fairsep_common.bounded import no_symlinks
from fairsep_common.errors import FairsepError
from fairsep_common.exit_codes import (
    EXIT_INCOMPLETE,
    EXIT_INTERRUPTED,
    EXIT_INVALID_INPUT,
    EXIT_OK,
)

EXIT_ERROR = EXIT_INVALID_INPUT
EXIT_PARTIAL = EXIT_INCOMPLETE
#: What ``scenario`` writes beside the bag (planned steps, whether the simulator finished).
RUN_SUMMARY = "summary.json"


def resolve_run(path: Path) -> tuple[Path, Path, str]:
    """(bag directory, default report directory, label) for a run or bag directory."""
    if (path / "bag").is_dir():
        return path / "bag", path / "report", path.name
    is_bag = (path / METADATA_FILE).is_file() or any(path.glob("*.mcap"))
    if is_bag and path.name == "bag":
        return path, path.parent / "report", path.parent.name
    return path, path / "report", path.name


def run_summary(bag_dir: Path) -> dict[str, object]:
    """The ``scenario`` summary beside a bag ({} if there is none or it is unreadable)."""
    try:
        summary = json.loads((bag_dir.parent / RUN_SUMMARY).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    return summary if isinstance(summary, dict) else {}


def incomplete_reasons(metrics: dict[str, object], summary: dict[str, object]) -> list[str]:
    """Why a flight is incomplete ([] if not): partial, cut short, uncommanded, restarts, refusals.

    Args:
        metrics: the analysis metrics of the flight.
        summary: the run's ``summary.json`` (may be empty: then only the bag is judged).
    """
    reasons = []
    if metrics["partial"]:
        reasons.append(f"partial bag: {metrics['partial_reason']}")
    planned = summary.get("planned_steps")
    last_step = metrics["last_step"]
    if isinstance(planned, int) and isinstance(last_step, int) and last_step < planned:
        reasons.append(f"cut short: last state step {last_step} of {planned}")
    elif summary.get("completed") is False:
        reasons.append("cut short: the simulator did not finish the run")
    lockstep = metrics["lockstep"]
    missing = lockstep.get("states_without_command", 0) if isinstance(lockstep, dict) else 0
    if missing:
        reasons.append(f"{missing} state(s) without a command")
    record = metrics.get("record")
    if isinstance(record, dict):
        reasons += [
            f"record: {finding['text']}"
            for finding in record.get("findings", [])
            if finding.get("disputes_verdict")
        ]
    for key, what in (
        ("controller_restarts", "controller restart(s)"),
        ("commands_not_recorded", "command(s) the recorder never received"),
        ("refused_messages", "message(s) refused (foreign, out of order or disagreeing phase)"),
    ):
        count = lockstep.get(key, 0) if isinstance(lockstep, dict) else 0
        if count:
            reasons.append(f"{count} {what}")
    return reasons


def loop_timing(bag_dir: Path, log: FlightLog | None = None) -> dict[str, object]:
    """State->command latency from the bag's publish stamps; the simulator's loop figures.

    ``state_to_command_latency_ms`` is read from the bag (fairsep_common.bag.latency; from
    ``log``'s publish times when the reader kept them, else by reading the bag again); the
    round trip, the share of steps flown with their own command and the late steps come from
    the run's ``summary.json`` when there is one (``loop``, written by ``scenario``).
    """
    if log is not None and log.state_publish_ns.size and log.command_publish_ns.size:
        latency = latency_summary(
            log.state_step, log.state_publish_ns, log.command_step, log.command_publish_ns
        )
    else:
        latency = state_command_latency(bag_dir)
    timing: dict[str, object] = {"state_to_command_latency_ms": latency}
    loop = run_summary(bag_dir).get("loop")
    if isinstance(loop, dict):
        timing["simulator"] = loop
    return timing


def analyse_paths(
    run: Path,
    compare: Path | None = None,
    out_dir: Path | None = None,
    figures: bool = True,
    options: AnalysisOptions | None = None,
    *,
    workers: FigureWorkers | None = None,
) -> tuple[list[Analysis], Path]:
    """Analyse a run (and optionally a second one) and write the report; return both.

    ``workers``: the figure worker already started (fairsep_analysis.analyze_entry); else one
    is started here when ``figures``. It is closed either way.

    Raises:
        FairsepError: a bag cannot be read or analysed (the message names it).
    """
    # The figure workers import matplotlib while the bag is read (fairsep_analysis.figure_workers)
    if workers is None and figures:
        workers = FigureWorkers()
    try:
        return _analyse_paths(run, compare, out_dir, workers, options)
    finally:
        if workers is not None:
            workers.close()


def _analyse_paths(
    run: Path,
    compare: Path | None,
    out_dir: Path | None,
    workers: FigureWorkers | None,
    options: AnalysisOptions | None,
) -> tuple[list[Analysis], Path]:
    bag, default_out, label = resolve_run(run)
    runs = [(bag, label)]
    if compare is not None:
        other_bag, _, other_label = resolve_run(compare)
        runs.append((other_bag, other_label if other_label != label else f"{other_label} (2)"))
    logs = [read_flight(path) for path, _ in runs]
    analyses = [analyze_flight(log, options) for log in logs]
    for analysis, log, (path, _) in zip(analyses, logs, runs, strict=True):
        analysis.metrics["timing"] = loop_timing(path, log)
    target = out_dir or default_out
    if out_dir is None:  # the run's own report: written inside the run, through no link
        no_symlinks(target, "the report directory", FairsepError)
    try:
        target.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise FairsepError(f"cannot create the report directory {target}: {error}") from None
    labels = [name for _, name in runs]
    names = workers.draw(target, [a.series for a in analyses], labels) if workers else []
    metrics = [a.metrics for a in analyses]
    write_metrics(
        target / "metrics.json",
        metrics[0] if len(metrics) == 1 else {"run": metrics[0], "compare": metrics[1]},
    )
    (target / "report.md").write_text(render_markdown(metrics, labels, names))
    return analyses, target


def main(argv: list[str] | None = None) -> None:
    """``analyze`` in this process (the executable is fairsep_analysis.analyze_entry)."""
    run(parser().parse_args(argv))


def run(args: argparse.Namespace, workers: FigureWorkers | None = None) -> None:
    """Analyse as the parsed command line says; exits with the status of the module docstring.

    Args:
        args: from :func:`fairsep_analysis.analyze_args.parser`.
        workers: the figure worker when already started (else started here unless
            ``--no-figures``).
    """
    options = AnalysisOptions(uncertainty_as_disturbance=args.uncertainty_as_disturbance)
    started = time.perf_counter()
    try:
        analyses, target = analyse_paths(
            args.run, args.compare, args.out, not args.no_figures, options, workers=workers
        )
    except FairsepError as error:
        print(f"analyze: {error}", file=sys.stderr)
        sys.exit(EXIT_ERROR)
    except OSError as error:  # the report cannot be written (read-only, a file in the way)
        print(f"analyze: cannot write the report: {error}", file=sys.stderr)
        sys.exit(EXIT_ERROR)
    except KeyboardInterrupt:
        sys.exit(EXIT_INTERRUPTED)
    incomplete: dict[str, list[str]] = {}
    for analysis in analyses:
        metrics = analysis.metrics
        reasons = incomplete_reasons(metrics, run_summary(Path(metrics["bag"])))
        if reasons:
            incomplete[metrics["bag"]] = reasons
            print(
                f"analyze: incomplete flight {metrics['bag']}: {'; '.join(reasons)}",
                file=sys.stderr,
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
            iss = cert.get("iss")
            iss_verdict = (
                ""
                if not iss
                else "; ISS bound holds"
                if iss["bound_holds"]
                else f"; ISS bound violated ({iss['violation_count']} intervals,"
                f" {iss['violating_steps']} steps, max excess {iss['max_excess']:.3g})"
            )
            peak_text = "–" if peak is None else f"{peak * 57.29577951308232:.3f} deg/s"
            lockstep = metrics["lockstep"]
            held = lockstep.get("steps_flown_on_held_command")
            held_text = (
                f"; {held} step(s) flown on a held command, {lockstep.get('missed_steps')} missed"
                if held
                else ""
            )
            settle = post["settling_time_s"]
            reasons = incomplete.get(metrics["bag"], [])
            print(
                f"{metrics['bag']}: {metrics['states']} states"
                + (f" (INCOMPLETE: {'; '.join(reasons)})" if reasons else "")
                + f"; peak |omega_z| after switch {peak_text}; omega_z settling"
                f" {'not settled' if settle is None else f'{settle:.3f} s'}; decay bound {verdict}"
                + iss_verdict
                + held_text
            )
        print(f"report: {target / 'report.md'} ({time.perf_counter() - started:.2f} s)")
    sys.exit(EXIT_INCOMPLETE if incomplete else EXIT_OK)


__all__ = ["analyse_paths", "main", "resolve_run", "run"]

if __name__ == "__main__":
    main()
