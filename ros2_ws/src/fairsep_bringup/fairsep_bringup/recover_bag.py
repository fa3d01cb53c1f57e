"""recover-bag: make a killed recorder's bag readable (see fairsep_common.bag.recovery.recover_bag).

Usage: ``recover-bag BAG_DIR [--output NEW_BAG_DIR]``. In place by default (the damaged file is
kept as ``<file>.damaged``); with ``--output`` a new bag is written and BAG_DIR left untouched.
Exit code 0 on success (also when the bag was already complete), 2 when nothing is recoverable.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from fairsep_common.bag.metadata import BagError
from fairsep_common.bag.recovery import recover_bag

__all__ = ["main"]


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit code."""
    parser = argparse.ArgumentParser(prog="recover-bag", description=__doc__.splitlines()[0])
    parser.add_argument("bag_dir", help="bag directory holding the truncated .mcap")
    parser.add_argument("--output", help="write the recovered bag to this new directory")
    options = parser.parse_args(argv)
    try:
        report = recover_bag(options.bag_dir, options.output)
    except BagError as error:
        print(f"recover-bag: {error}", file=sys.stderr)
        return 2
    if not report.rewritten:
        print(
            f"{report.bag_dir}: complete bag, nothing to recover ({report.message_count} messages)"
        )
        return 0
    print(f"{report.bag_dir}: recovered {report.message_count} messages from {report.source}")
    if report.stopped_reason:
        print(f"  read stopped at: {report.stopped_reason}")
    for topic, count in sorted(report.message_counts.items()):
        print(f"  {topic}: {count}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
