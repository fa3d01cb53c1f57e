"""The run's summary: the bag's metrics with the simulator's loop figures (summary.json/.txt)."""

from __future__ import annotations

import json
import math
import os
import sys
import tempfile
from contextlib import suppress
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from fairsep_common.bag.latency import state_command_latency
from fairsep_common.bag.reader import FlightLogError, format_summary, read_flight, summarise
from fairsep_common.exit_codes import EXIT_FAILED, EXIT_INCOMPLETE

__all__ = ["FlightOutcome", "loop_figures", "summarise_run", "summary_text", "write_atomically"]


@dataclass
class FlightOutcome:
    """How the flight of a run ended, as ``scenario`` saw it.

    Attributes:
        code: the run's exit code so far.
        interrupted: Ctrl-C or SIGTERM ended it.
        sim_code: the simulator's (or flight's) exit code; None if it was not waited for.
        real_time_factor: the simulator's final one (NaN without its ``done`` status).
        final_status: the simulator's last run status values.
        foreign_sources: messages the runner refused from processes outside the run, per
            topic (``RunSources.report``).
    """

    code: int = 0
    interrupted: bool = False
    sim_code: int | None = None
    real_time_factor: float = math.nan
    final_status: dict[str, str] = field(default_factory=dict)
    foreign_sources: dict[str, dict[str, object]] = field(default_factory=dict)


def loop_figures(status: dict[str, str]) -> dict[str, object]:
    """The simulator's loop figures from its final status (docs/ros.md, "Realtime").

    ``round_trip_ms``: wall time in the simulator from publishing a step's state to receiving
    that step's command; ``fresh_share``: share of the steps flown with the command computed
    from their own state; ``late_steps`` (realtime: flown with the previous command) and
    ``missed_steps`` (lockstep: command timed out) as the simulator counted them;
    ``recorder_waits`` / ``recorder_wait_ms`` / ``recorder_timeouts``: how often the lockstep
    loop waited for a recorder a window behind (``flow_control``; after the last step, for the
    last state), the wall time that cost, and waits given up.
    """

    def number(key: str) -> float:
        try:
            return float(status[key])
        except (KeyError, ValueError):
            return math.nan

    def count(key: str) -> int | None:
        value = status.get(key)
        return int(value) if value is not None and value.isdigit() else None

    return {
        "mode": status.get("mode"),
        "fresh_share": number("fresh_share"),
        "late_steps": count("late_commands"),
        "missed_steps": count("missed_commands"),
        "handshake_timeouts": count("handshake_timeouts"),
        "round_trip_ms": {
            "p50": 1e3 * number("latency_p50_s"),
            "p99": 1e3 * number("latency_p99_s"),
            "max": 1e3 * number("latency_max_s"),
            "steps": count("latency_answered"),
        },
        "states_behind_schedule": count("behind_schedule"),
        "max_behind_schedule_ms": 1e3 * number("max_behind_schedule_s"),
        "schedule_slipped_ms": 1e3 * number("schedule_slipped_s"),
        "disturbance_messages": count("disturbance_messages"),
        "flow_control": status.get("flow_control") == "true",
        "recorder_waits": count("recorder_waits"),
        "recorder_wait_ms": 1e3 * number("recorder_wait_s"),
        "recorder_timeouts": count("recorder_timeouts"),
    }


def summarise_run(
    run_dir: Path, scenario_name: str, mode: str, planned_steps: int, outcome: FlightOutcome
) -> int:
    """Write ``summary.json`` and ``summary.txt`` of the recorded run, print it; the exit code.

    A completed flight whose bag lacks states (a recorder that stopped or fell behind) is not a
    complete record: it exits as for a cut-short run (EXIT_INCOMPLETE).
    """
    bag_dir, log_dir = run_dir / "bag", run_dir / "logs"
    code = outcome.code
    try:
        summary = summarise(read_flight(bag_dir))
    except FlightLogError as error:
        print(f"scenario: {error}", file=sys.stderr)
        return code or EXIT_FAILED
    interrupted = outcome.interrupted
    # The controller's counters are its last status in the bag: the recorder keeps only the
    # run's own controller's statuses there (foreign ones are counted apart).
    summary["foreign_sources"] = outcome.foreign_sources
    summary["scenario"] = scenario_name
    summary["real_time_factor"] = outcome.real_time_factor if not interrupted else math.nan
    summary["loop"] = loop_figures(outcome.final_status)
    summary["state_to_command_latency_ms"] = state_command_latency(bag_dir)
    summary["partial"] = interrupted
    # What `analyze` judges a cut-short flight by: the steps planned and whether all were flown.
    summary["planned_steps"] = int(planned_steps)
    summary["completed"] = (
        not interrupted and outcome.sim_code == 0 and math.isfinite(outcome.real_time_factor)
    )
    flown_states = int(planned_steps) + 1  # steps 0..n
    summary["states_not_recorded"] = (
        max(flown_states - summary["states"], 0) if summary["completed"] else None
    )
    if summary["states_not_recorded"]:
        print(
            f"scenario: the bag holds {summary['states']} of the {flown_states} states flown"
            f" (log: {log_dir}/recorder.log)",
            file=sys.stderr,
        )
        code = code or EXIT_INCOMPLETE
    text = summary_text(summary, mode)
    try:
        write_atomically(run_dir / "summary.json", json.dumps(summary, indent=2, allow_nan=True))
        write_atomically(run_dir / "summary.txt", text)
    except OSError as error:
        print(text, end="")
        print(
            f"scenario: cannot write the summary in {run_dir}: {error.strerror or error}"
            " (the bag is complete; 'analyze' reads it)",
            file=sys.stderr,
        )
        return code or EXIT_FAILED
    print(text, end="")
    print(f"run: {run_dir}")
    return code


def _umask() -> int:
    """The process's file mode creation mask."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def write_atomically(path: Path, text: str) -> None:
    """Write ``text`` (plus a final newline if missing) to ``path`` all or nothing: a temporary
    file in the same directory, flushed to disk, then ``os.replace``. On an error (a full
    disk) the temporary file is removed and ``path`` is left as it was.

    Raises:
        OSError: the file could not be written.
    """
    if not text.endswith("\n"):
        text += "\n"
    descriptor, temporary = tempfile.mkstemp(
        dir=path.parent, prefix=f".{path.name}.", suffix=".tmp"
    )
    try:
        os.fchmod(descriptor, 0o666 & ~_umask())  # as open() would create it, not mkstemp's 0600
        with os.fdopen(descriptor, "w", encoding="utf-8") as stream:
            stream.write(text)
            stream.flush()
            os.fsync(stream.fileno())
        os.replace(temporary, path)
    except BaseException:
        with suppress(OSError):
            os.unlink(temporary)
        raise


def summary_text(summary: dict[str, Any], mode: str) -> str:
    """The summary for people (summary.txt): the bag's, the real-time factor and latencies."""
    loop = summary["loop"]
    latency = summary["state_to_command_latency_ms"]
    foreign = summary.get("foreign_sources") or {}
    refused = "".join(
        f"\nFOREIGN: {topic}: {source['messages']} message(s) refused from"
        f" {', '.join(str(p) for p in source['publishers'])}"
        for topic, source in foreign.items()
    )
    return (
        format_summary(summary)
        + refused
        + f"\nreal-time factor {summary['real_time_factor']:.2f} ({mode}),"
        + f" steps flown with their own command {100 * loop['fresh_share']:.2f} %"
        + f"\nstate->command latency (bag publish stamps) p50 {latency['p50_ms']:.3f} ms,"
        + f" p99 {latency['p99_ms']:.3f} ms, max {latency['max_ms']:.3f} ms;"
        + f" round trip in the simulator p50 {loop['round_trip_ms']['p50']:.3f} ms,"
        + f" p99 {loop['round_trip_ms']['p99']:.3f} ms, max {loop['round_trip_ms']['max']:.3f} ms\n"
    )
