"""Sim-time stamps: seconds <-> builtin_interfaces/Time, one definition for every node."""

from __future__ import annotations

from builtin_interfaces.msg import Time

NANOSECONDS_PER_SECOND = 1_000_000_000


def time_msg(t_s: float) -> Time:
    """A builtin_interfaces/Time for ``t_s`` seconds (rounded to the nanosecond)."""
    total_ns = round(t_s * 1e9)
    return Time(sec=total_ns // NANOSECONDS_PER_SECOND, nanosec=total_ns % NANOSECONDS_PER_SECOND)


def stamp_seconds(stamp: Time) -> float:
    """Seconds of a builtin_interfaces/Time."""
    return float(stamp.sec) + 1e-9 * float(stamp.nanosec)
