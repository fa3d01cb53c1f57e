"""recover-bag: make a killed recorder's bag readable (see fairsep_common.bag.recovery.recover_bag).

Usage: ``recover-bag BAG_DIR [--output NEW_BAG_DIR]``. In place by default (the damaged file is
kept as ``<file>.damaged``); with ``--output`` a new bag is written and BAG_DIR left untouched.
Exit code 0 when messages were recovered (the bag is then marked partial in its metadata,
with what is missing, and ``analyze`` reports ``partial: true``) or the bag was already complete;
2 when nothing is recoverable: no readable MCAP, or not one message (e.g. a 100-byte stub).
Refused with exit 2 and nothing changed: a ``.mcap`` that is a symlink (recovery renames and
rewrites the bag's own file, never a link's target), not a regular file (a FIFO, a device), or
without the MCAP magic. The bag directory itself may be a symlink.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from fairsep_common.bag.metadata import BagError
from fairsep_common.bag.recovery import recover_bag
from fairsep_common.exit_codes import EXIT_INVALID_INPUT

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
        return EXIT_INVALID_INPUT
    if not report.rewritten:
        print(
            f"{report.bag_dir}: complete bag, nothing to recover ({report.message_count} messages)"
        )
        return 0
    if report.message_count == 0:
        print(
            f"recover-bag: {report.source}: no message recoverable"
            f" ({report.stopped_reason or 'the file holds none'})",
            file=sys.stderr,
        )
        return EXIT_INVALID_INPUT
    print(f"{report.bag_dir}: recovered {report.message_count} messages from {report.source}")
    if report.stopped_reason:
        print(f"  read stopped at: {report.stopped_reason}")
        print("  marked partial in metadata.yaml (custom_data fairsep.partial, fairsep.missing)")
    for topic, count in sorted(report.message_counts.items()):
        print(f"  {topic}: {count}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
