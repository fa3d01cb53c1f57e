"""The executor fairsep's nodes spin in.

The classic ``SingleThreadedExecutor``. rclpy's experimental ``EventsExecutor`` (Kilted) was
tried and rejected: with the controller on sim time it went into a 100 % CPU busy loop and
stopped answering after about a thousand lockstep steps, and it fails on callbacks that take a
MessageInfo argument (docs/ros.md, "Executor").
"""

from __future__ import annotations

from rclpy.executors import Executor, SingleThreadedExecutor


def make_executor() -> Executor:
    """The executor every fairsep node spins in."""
    return SingleThreadedExecutor()
