"""Step-aligned arrays reduced to JSON-ready values: V against a bound, its violating runs."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from fairsep_analysis.alignment import BoolArray, FloatArray

__all__ = ["bound_ratio", "max_or_none", "nan_to_none", "violation_intervals"]


def nan_to_none(value: float) -> float | None:
    return None if not math.isfinite(value) else float(value)


def bound_ratio(v: FloatArray, bound: FloatArray, floor: float) -> FloatArray:
    """V / bound where the bound is above the V floor (nan elsewhere: the ratio is meaningless)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(bound > floor, v / bound, np.nan)


def max_or_none(values: FloatArray) -> float | None:
    finite = values[np.isfinite(values)]
    return float(np.max(finite)) if finite.size else None


def violation_intervals(
    t: FloatArray,
    start: BoolArray,
    v: FloatArray,
    bound: FloatArray,
    violation: BoolArray,
    *,
    v_floor: float,
) -> list[dict[str, Any]]:
    """Maximal runs of violating steps (split at stretch starts) with their worst excess."""
    starts = np.nonzero(start)[0]
    stretch_of = np.cumsum(start) - 1
    edges = np.diff(np.concatenate([[0], violation.astype(np.int8), [0]]))
    run_starts = np.nonzero(edges == 1)[0]
    run_ends = np.nonzero(edges == -1)[0] - 1
    # a violating run never spans two stretches: split runs at stretch starts
    split_starts: list[int] = []
    split_ends: list[int] = []
    for run_start, run_end in zip(run_starts, run_ends, strict=True):
        cuts = [int(s) for s in starts if run_start < s <= run_end]
        lows = [int(run_start), *cuts]
        for lo, hi in zip(lows, [*[c - 1 for c in cuts], int(run_end)], strict=True):
            split_starts.append(lo)
            split_ends.append(hi)
    violations: list[dict[str, Any]] = []
    for a, b in zip(split_starts, split_ends, strict=True):
        segment = slice(a, b + 1)
        excess = v[segment] - bound[segment]
        ratios = bound_ratio(v[segment], bound[segment], v_floor)
        worst = a + int(np.argmax(excess))
        violations.append(
            {
                "stretch": int(stretch_of[a]),
                "start_s": float(t[a]),
                "end_s": float(t[b]),
                "steps": int(b - a + 1),
                "worst_time_s": float(t[worst]),
                "max_excess": float(excess[worst - a]),
                "max_ratio_v_to_bound": max_or_none(ratios),
            }
        )
    return violations
