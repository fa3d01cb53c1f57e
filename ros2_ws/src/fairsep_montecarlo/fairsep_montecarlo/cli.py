"""`montecarlo`: Monte Carlo dispersion campaigns of the fairing separation on Dask.

Subcommands::

    montecarlo run --campaign NAME|PATH [--out DIR] [--workers N] [--scheduler tcp://host:port]
                   [--runs N] [--no-progress]
    montecarlo rerun DIR --run N [--json]
    montecarlo refly DIR --worst K [--domain-id ID]
    montecarlo list

``run`` flies the campaign (a dispersion campaign or a ``switching_stress`` one) and writes
``DIR`` (default ``campaigns/<UTC>-<name>/``): runs.parquet, summary.json, report.md + PNGs.
``rerun`` flies one run again from its saved seed and prints its metrics (``--json``: as JSON,
the same keys and values as its row in runs.parquet); exit 1 if they differ from the row by more
than rounding (``RERUN_REL_TOL``).
``refly`` flies the K worst runs through the real simulator, controller and recorder
processes and compares ``analyze``'s metrics with the table. Exit codes: 0 ok, 1 failed
(a rerun that does not match, a refly outside tolerance), 2 bad input (a bad campaign file: one
line naming the key), 130 interrupted.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any

from fairsep_common.errors import FairsepError
from fairsep_common.exit_codes import (
    EXIT_FAILED,
    EXIT_INTERRUPTED,
    EXIT_INVALID_INPUT,
    EXIT_OK,
    EXIT_REFUSED,
)
from fairsep_montecarlo.scheduler import SchedulerUnreachableError, check_scheduler

__all__ = ["main", "parser"]


def _json_value(value: Any) -> Any:
    if isinstance(value, float) and not math.isfinite(value):
        return None if math.isnan(value) else ("inf" if value > 0 else "-inf")
    return value


def command_run(args: argparse.Namespace) -> int:
    """``montecarlo run``."""
    from fairsep_montecarlo.campaign import load_campaign  # noqa: PLC0415
    from fairsep_montecarlo.campaign_output import default_out_dir  # noqa: PLC0415
    from fairsep_montecarlo.campaign_run import run_campaign  # noqa: PLC0415

    campaign = load_campaign(args.campaign)
    if args.runs is not None:
        campaign = campaign.with_runs(args.runs)
    if args.scheduler:
        check_scheduler(args.scheduler)
    out_dir = args.out or default_out_dir(campaign)
    where = f"scheduler {args.scheduler}" if args.scheduler else "a local Dask cluster"
    print(
        f"montecarlo: {campaign.runs} {campaign.mode} runs of {campaign.name} on {where}"
        f" -> {out_dir}",
        file=sys.stderr,
        flush=True,
    )
    output = run_campaign(
        campaign,
        Path(out_dir),
        workers=args.workers,
        scheduler=args.scheduler,
        progress=not args.no_progress,
    )
    summary = output.summary
    print(
        f"{summary['runs']} runs in {summary['elapsed_s']:.1f} s"
        f" ({summary['runs_per_minute']:.0f} runs/min on {summary.get('workers')} workers);"
        f" failed {summary['failed_runs']}; pass rate {summary['pass_rate']:.4f}"
        f" (95 % lower bound {summary['pass_rate_lower_bound_95']:.4f})"
    )
    for name, entry in summary.get("bounded", {}).items():
        print(
            f"  {name}: bounded {entry['bounded_runs']}/{summary['runs']}"
            f" (max growth {entry['max_growth']:.3g})"
        )
    print(f"report: {Path(out_dir) / 'report.md'}")
    return EXIT_OK


def command_rerun(args: argparse.Namespace) -> int:
    """``montecarlo rerun``."""
    from fairsep_montecarlo.campaign_output import load_output  # noqa: PLC0415
    from fairsep_montecarlo.campaign_run import rerun, same_to_rounding  # noqa: PLC0415

    _, table = load_output(args.dir)
    result = rerun(args.dir, args.run)
    row = table.row(args.run)
    differs = sorted(k for k in row if k in result and not same_to_rounding(row[k], result[k]))
    if args.json:
        print(json.dumps({k: _json_value(v) for k, v in result.items()}, indent=2))
    else:
        for name, value in result.items():
            print(f"{name}: {value}")
    if differs:
        print(
            f"montecarlo rerun: run {args.run} differs from its row in: {', '.join(differs)}",
            file=sys.stderr,
        )
        return EXIT_FAILED
    return EXIT_OK


def command_refly(args: argparse.Namespace) -> int:
    """``montecarlo refly``."""
    from fairsep_montecarlo.refly import format_refly, refly  # noqa: PLC0415

    report = refly(args.dir, args.worst, args.domain_id)
    print(format_refly(report))
    print(f"refly: {args.dir / 'refly' / 'refly.json'}")
    ok = all(entry.get("within_tolerance", False) or "skipped" in entry for entry in report["runs"])
    return EXIT_OK if ok else EXIT_FAILED


def command_list(args: argparse.Namespace) -> int:
    """``montecarlo list``: shipped campaigns, parameters and metrics."""
    del args
    from fairsep_montecarlo.campaign import campaign_names  # noqa: PLC0415
    from fairsep_montecarlo.dispersion_parameters import PARAMETERS  # noqa: PLC0415
    from fairsep_montecarlo.run_metrics import METRICS  # noqa: PLC0415

    print("campaigns: " + ", ".join(campaign_names()))
    print("parameters:")
    for name, spec in PARAMETERS.items():
        print(f"  {name} [{spec.unit}] ({'/'.join(spec.models)}): {spec.description}")
    print("metrics:")
    for name, metric in METRICS.items():
        print(f"  {name} [{metric.unit}]: {metric.description}")
    return EXIT_OK


def parser() -> argparse.ArgumentParser:
    """Command-line interface."""
    cli = argparse.ArgumentParser(prog="montecarlo", description=__doc__.split("\n")[0])
    commands = cli.add_subparsers(dest="command", required=True)
    run = commands.add_parser("run", help="fly a campaign")
    run.add_argument("--campaign", required=True, help="shipped campaign name or YAML path")
    run.add_argument("--out", type=Path, help="output directory (default campaigns/<UTC>-<name>)")
    run.add_argument("--workers", type=int, help="local Dask worker processes (default: cores)")
    run.add_argument("--scheduler", help="existing Dask scheduler, tcp://host:port")
    run.add_argument("--runs", type=int, help="override the campaign's number of runs")
    run.add_argument("--no-progress", action="store_true", help="no progress bar")
    run.set_defaults(handler=command_run)
    again = commands.add_parser("rerun", help="fly one run again from its seed")
    again.add_argument("dir", type=Path, help="campaign output directory")
    again.add_argument("--run", type=int, required=True, help="run index")
    again.add_argument("--json", action="store_true", help="print the run as JSON")
    again.set_defaults(handler=command_rerun)
    refly = commands.add_parser("refly", help="re-fly the worst runs through the ROS processes")
    refly.add_argument("dir", type=Path, help="campaign output directory")
    refly.add_argument("--worst", type=int, required=True, help="how many worst runs")
    refly.add_argument("--domain-id", type=int, help="ROS_DOMAIN_ID of the re-flown runs")
    refly.set_defaults(handler=command_refly)
    listing = commands.add_parser("list", help="shipped campaigns, parameters and metrics")
    listing.set_defaults(handler=command_list)
    return cli


def main(argv: list[str] | None = None) -> None:
    """Entry point of the ``montecarlo`` executable."""
    args = parser().parse_args(argv)
    if getattr(args, "workers", None) is not None and args.workers < 1:
        print(f"montecarlo: --workers {args.workers}: must be at least 1", file=sys.stderr)
        sys.exit(EXIT_INVALID_INPUT)
    if getattr(args, "worst", None) is not None and args.worst < 1:
        print(f"montecarlo: --worst {args.worst}: must be at least 1", file=sys.stderr)
        sys.exit(EXIT_INVALID_INPUT)
    try:
        code = args.handler(args)
    except SchedulerUnreachableError as error:
        print(f"montecarlo: {error}", file=sys.stderr)
        sys.exit(EXIT_REFUSED)
    except FairsepError as error:
        print(f"montecarlo: {error}", file=sys.stderr)
        sys.exit(EXIT_INVALID_INPUT)
    except KeyboardInterrupt:
        print("montecarlo: interrupted", file=sys.stderr)
        sys.exit(EXIT_INTERRUPTED)
    sys.exit(code)


if __name__ == "__main__":
    main()
