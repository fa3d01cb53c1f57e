"""When the controller counts as departed: no command publisher any more, or silent too long.

Judged only when a command is overdue (never on the per-step path). A command for any step
received since the last look is a sign of life: a realtime controller that lags behind is slow,
not gone. ROS-free: the node passes what it received and what the ROS graph lists.
"""

from __future__ import annotations

from fairsep_common.ros.topics import ELEVATOR_COMMAND_TOPIC

__all__ = ["DepartureWatch"]


class DepartureWatch:
    """The controller's signs of life over a run.

    Args:
        timeout_s: wall time without any command after which the controller counts as departed.
    """

    def __init__(self, timeout_s: float) -> None:
        self.timeout_s = timeout_s
        #: Wall time since which no command at all has arrived [s] (None: not judged yet).
        self.silent_since: float | None = None
        #: Commands received at the last look.
        self.received_at_check = 0
        # The graph listed a command publisher at some look (before that, an empty listing may
        # only mean the node-name mapping has not arrived yet: DDS delivers data first).
        self.publisher_listed = False

    def heard(self, received: int, now: float) -> bool:
        """Note the commands ``received`` so far at wall time ``now``: True if any were new."""
        if received == self.received_at_check:
            return False
        self.received_at_check = received
        self.silent_since = now
        return True

    def reason(self, now: float, received: int, listed: bool, overdue_since: float) -> str | None:
        """Why the controller has departed, or None while it has not.

        Args:
            now: wall time of the look [s].
            received: commands received so far (any step).
            listed: whether the ROS graph lists a publisher of the command topic.
            overdue_since: wall time the overdue step's state was published [s] (the start of
                the silence when none was judged before).
        """
        if not self.heard(received, now) and self.silent_since is None:
            self.silent_since = overdue_since
        assert self.silent_since is not None
        silent_s = now - self.silent_since
        self.publisher_listed = self.publisher_listed or listed
        if not listed and (self.publisher_listed or received > 0):
            # A controller heard from (or seen in the graph) is gone from the graph. One never
            # listed yet is judged by its silence only: under load a run's first commands can
            # arrive before the graph maps the controller's endpoints to its node.
            return f"no node publishes {ELEVATOR_COMMAND_TOPIC} any more"
        if silent_s > self.timeout_s:
            return f"no command for {silent_s:.1f} s (departure_timeout_s)"
        return None
