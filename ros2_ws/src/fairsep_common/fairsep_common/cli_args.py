"""argparse value types that refuse out-of-range numbers (exit 2 with one line naming the flag).

Every fairsep command line uses these for its numeric flags, so ``--discovery-timeout-s -1``,
``--duration-s nan`` or ``--substeps 0`` are refused by argparse itself (``error: argument
--discovery-timeout-s: must be > 0, got -1``; exit code 2 = EXIT_INVALID_INPUT) instead of being
flown.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable

__all__ = ["MAX_WAIT_S", "integer", "positive", "real"]

#: Longest wall-time wait or period a flag may ask for [s] (a day: longer is a typo).
MAX_WAIT_S = 86_400.0


def _interval(low: float | None, high: float | None, low_open: bool) -> str:
    parts = []
    if low is not None:
        parts.append(f"> {low:g}" if low_open else f">= {low:g}")
    if high is not None:
        parts.append(f"<= {high:g}")
    return " and ".join(parts) or "finite"


def real(
    low: float | None = None, high: float | None = None, *, low_open: bool = False
) -> Callable[[str], float]:
    """An argparse ``type`` for a finite float in [low, high] (``(low, high]`` with low_open)."""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
        bad_low = low is not None and (value <= low if low_open else value < low)
        bad_high = high is not None and value > high
        if not math.isfinite(value) or bad_low or bad_high:
            raise argparse.ArgumentTypeError(
                f"must be {_interval(low, high, low_open)}, got {text}"
            )
        return value

    parse.__name__ = "number"
    return parse


def positive(high: float | None = None) -> Callable[[str], float]:
    """A finite float > 0 (and <= high)."""
    return real(0.0, high, low_open=True)


def integer(low: int | None = None, high: int | None = None) -> Callable[[str], int]:
    """An argparse ``type`` for an integer in [low, high]."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None
        if (low is not None and value < low) or (high is not None and value > high):
            raise argparse.ArgumentTypeError(f"must be {_interval(low, high, False)}, got {text}")
        return value

    parse.__name__ = "integer"
    return parse
