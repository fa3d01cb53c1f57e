"""Regenerate (or check) the calibrated coefficient block of the default vehicle file.

Development tool, not shipped: solves the five coefficient derivatives per configuration with
:func:`fairsep_sim.core.calibration.calibrate` so the nonlinear model's short-period linearisation
reproduces the paper's section-3.2 plant (see docs/physics.md, "Calibration method and result").

Usage (from the repository root, after ``source tools/env.sh``)::

    .venv/bin/python tools/calibrate_vehicle.py [--write | --check] [--vehicle-file PATH]

Without an option the block is printed; ``--write`` rewrites it in the source tree's
``fairsep_sim/data/vehicle/default.yaml``; ``--check`` exits 1 if the stored block is stale.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from fairsep_sim.core.calibration import (
    calibrate,
    render_calibrated_block,
    replace_calibrated_block,
    stale_terms,
)
from fairsep_sim.core.errors import FairsepSimError
from fairsep_sim.core.vehicle import load_vehicle

REPO = Path(__file__).resolve().parents[1]
SOURCE_VEHICLE_FILE = REPO / "ros2_ws/src/fairsep_sim/fairsep_sim/data/vehicle/default.yaml"


def main(argv: list[str] | None = None) -> int:
    """CLI: print, ``--check`` or ``--write`` the calibrated block of the default vehicle."""
    parser = argparse.ArgumentParser(
        prog="tools/calibrate_vehicle.py", description=__doc__.splitlines()[0]
    )
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--write", action="store_true", help="rewrite the block in the YAML file")
    group.add_argument("--check", action="store_true", help="exit 1 if the stored block is stale")
    parser.add_argument(
        "--vehicle-file",
        type=Path,
        default=SOURCE_VEHICLE_FILE,
        help="vehicle YAML in the source tree (default: %(default)s)",
    )
    args = parser.parse_args(argv)
    path: Path = args.vehicle_file
    try:
        vehicle = load_vehicle(str(path))
        _, calibrated, iterations = calibrate(vehicle)
        block = render_calibrated_block(vehicle, calibrated)
        if args.write:
            text = replace_calibrated_block(path.read_text(encoding="utf-8"), block, str(path))
    except FairsepSimError as error:
        print(f"calibration: error: {error}", file=sys.stderr)
        return 2
    if args.check:
        stale = stale_terms(vehicle, calibrated)
        if stale:
            print(f"calibration: stale terms in {path}: {', '.join(stale)}", file=sys.stderr)
            return 1
        print(f"calibration: {path} is up to date ({iterations} iterations)")
        return 0
    if args.write:
        path.write_text(text, "utf-8")
        print(f"calibration: wrote {path} ({iterations} iterations)")
        return 0
    sys.stdout.write(block)
    return 0


if __name__ == "__main__":
    sys.exit(main())
