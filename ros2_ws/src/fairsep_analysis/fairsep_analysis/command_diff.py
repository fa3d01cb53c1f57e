"""Compare a replayed controller's commands with the recorded ones, step by step (ROS-free)."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

__all__ = ["NewCommand", "diff_commands", "format_diff"]


@dataclass(frozen=True)
class NewCommand:
    """One command of the controller under test."""

    delta_e_rad: float
    mode: int
    hold: bool


def diff_commands(
    step: NDArray[np.int64],
    t_s: NDArray[np.float64],
    recorded_delta_e_rad: NDArray[np.float64],
    recorded_mode: NDArray[np.int64],
    new: Mapping[int, NewCommand],
    *,
    tolerance_rad: float,
) -> dict[str, Any]:
    """Where and by how much new commands differ from the recorded ones (SI units).

    Args:
        step: steps of the recorded commands (each once).
        t_s: sim time of each of those steps [s].
        recorded_delta_e_rad: the recorded commands [rad].
        recorded_mode: the recorded modes.
        new: the new commands by step.
        tolerance_rad: a difference above this counts as exceeding [rad].
    """
    present = np.array([int(k) in new for k in step], dtype=bool)
    new_delta = np.array([new[int(k)].delta_e_rad if int(k) in new else np.nan for k in step])
    new_mode = np.array([new[int(k)].mode if int(k) in new else -1 for k in step])
    difference = np.abs(new_delta - recorded_delta_e_rad)
    compared = present & np.isfinite(difference)
    exceeding = compared & (difference > tolerance_rad)
    mode_mismatch = present & (new_mode != recorded_mode)
    worst = int(np.argmax(np.where(compared, difference, -1.0))) if compared.any() else -1
    first = int(np.argmax(exceeding)) if exceeding.any() else -1
    first_mode = int(np.argmax(mode_mismatch)) if mode_mismatch.any() else -1
    max_diff = float(difference[worst]) if worst >= 0 else math.nan
    return {
        "tolerance_rad": tolerance_rad,
        "steps_recorded": int(step.size),
        "steps_compared": int(np.count_nonzero(compared)),
        "steps_without_new_command": int(np.count_nonzero(~present)),
        "max_abs_diff_rad": max_diff if worst >= 0 else None,
        "max_abs_diff_step": int(step[worst]) if worst >= 0 else None,
        "max_abs_diff_time_s": float(t_s[worst]) if worst >= 0 else None,
        "rms_diff_rad": float(np.sqrt(np.mean(difference[compared] ** 2)))
        if compared.any()
        else None,
        "exceeding_steps": int(np.count_nonzero(exceeding)),
        "first_exceeding_step": int(step[first]) if first >= 0 else None,
        "first_exceeding_time_s": float(t_s[first]) if first >= 0 else None,
        "first_exceeding_diff_rad": float(difference[first]) if first >= 0 else None,
        "mode_mismatches": int(np.count_nonzero(mode_mismatch)),
        "first_mode_mismatch_step": int(step[first_mode]) if first_mode >= 0 else None,
        "new_hold_commands": sum(1 for c in new.values() if c.hold),
        "identical": bool(
            compared.all() and max_diff == 0.0 and not mode_mismatch.any() and step.size
        ),
    }


def format_diff(diff: Mapping[str, Any]) -> str:
    """One paragraph for people (degrees for angles)."""
    if diff["max_abs_diff_rad"] is None:
        return f"no new command to compare ({diff['steps_recorded']} steps recorded)"
    text = (
        f"compared {diff['steps_compared']}/{diff['steps_recorded']} steps"
        f" ({diff['steps_without_new_command']} without a new command): max |new - recorded|"
        f" = {diff['max_abs_diff_rad']:.3e} rad ({math.degrees(diff['max_abs_diff_rad']):.4g}"
        f" deg) at step {diff['max_abs_diff_step']} (t = {diff['max_abs_diff_time_s']:.4f} s);"
        f" {diff['exceeding_steps']} steps above {diff['tolerance_rad']:g} rad"
    )
    if diff["first_exceeding_step"] is not None:
        text += (
            f", first at step {diff['first_exceeding_step']}"
            f" (t = {diff['first_exceeding_time_s']:.4f} s,"
            f" {diff['first_exceeding_diff_rad']:.3e} rad)"
        )
    text += f"; {diff['mode_mismatches']} mode mismatches"
    return text + (" — identical" if diff["identical"] else "")
