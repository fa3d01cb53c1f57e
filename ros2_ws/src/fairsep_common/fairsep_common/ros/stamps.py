"""Sim-time stamps: seconds <-> builtin_interfaces/Time, one definition for every node."""

from __future__ import annotations

from typing import Any

from builtin_interfaces.msg import Time

NANOSECONDS_PER_SECOND = 1_000_000_000


def stamp_parts(t_s: float) -> tuple[int, int]:
    """(sec, nanosec) of ``t_s`` seconds, rounded to the nanosecond (a Time's two fields)."""
    total_ns = round(t_s * 1e9)
    return total_ns // NANOSECONDS_PER_SECOND, total_ns % NANOSECONDS_PER_SECOND


def time_msg(t_s: float) -> Time:
    """A builtin_interfaces/Time for ``t_s`` seconds (rounded to the nanosecond)."""
    sec, nanosec = stamp_parts(t_s)
    return Time(sec=sec, nanosec=nanosec)


def parts_seconds(sec: int, nanosec: int) -> float:
    """Seconds of a stamp given as its (sec, nanosec) fields."""
    return float(sec) + 1e-9 * float(nanosec)


def stamp_seconds(stamp: Any) -> float:
    """Seconds of a builtin_interfaces/Time (or anything with its ``sec`` / ``nanosec``: a raw
    CDR view, fairsep_common.ros.cdr)."""
    return parts_seconds(stamp.sec, stamp.nanosec)
