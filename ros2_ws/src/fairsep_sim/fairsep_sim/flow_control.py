"""Lockstep flow control: the loop flies at most a window of steps ahead of the recorder.

A recorder that announces its progress (``RECORDER_PROGRESS_TOPIC``: the sim time of the newest
state it has taken) holds the loop back when it falls a window behind, instead of losing
samples; after the last step the run ends once the recorder has the last state. A recorder that
leaves the graph, or whose progress does not come for ``timeout_s`` (wall), releases the loop:
it flies on (or ends) without flow control (docs/recording.md). ROS-free: the node feeds the
progress in and asks whether to wait.
"""

from __future__ import annotations

import math

__all__ = ["RecorderFlowControl"]


class RecorderFlowControl:
    """The recorder's progress and the loop's lead over it, with what the waits cost.

    Args:
        window_steps: steps the loop may fly ahead of the recorder's progress (0: none).
        control_rate_hz: the control rate (converts the window to sim time).
        timeout_s: wall time a wait may last before the loop flies on without flow control.
    """

    def __init__(self, window_steps: int, control_rate_hz: float, timeout_s: float) -> None:
        self.window_steps = window_steps
        self.timeout_s = timeout_s
        #: The window in sim time [s] (half a step less, against rounding).
        self.window_s = (window_steps - 0.5) / control_rate_hz
        #: ... and after the last step: the recorder must have taken the last state itself.
        self.final_window_s = 0.5 / control_rate_hz
        #: Sim time of the newest state the recorder announced it has taken [s]; none before
        #: its first announcement, so the loop waits at step 0 until the recorder has the first
        #: state: the batch path proven end to end before anything else is flown (a run started
        #: by hand, without a start delay, otherwise flew its first batch before the recorder's
        #: reader had matched it, and lost it). The step-0 batch is ``awaited``: the wait is
        #: about one poll round.
        self.progress_s = -math.inf
        #: Active once a recorder's progress publisher is seen at the start (lockstep only).
        self.active = False
        #: Steps held back for the recorder, their wall time [s], and the timeouts.
        self.waits = 0
        self.wait_s = 0.0
        self.timeouts = 0
        #: Wall time the current wait began [s].
        self.waiting_since = 0.0
        #: Sim time of the state last handed over with a request to write at once [s].
        self.flush_requested_s = -math.inf

    def allowed_lead_s(self, done: bool) -> float:
        """How far [s sim] the step last published may be ahead of the recorder's progress."""
        return self.final_window_s if done else self.window_s

    def note_progress(self, progress_s: float) -> None:
        """The recorder announced it has taken the state of sim time ``progress_s``."""
        self.progress_s = max(self.progress_s, progress_s)

    def ahead(self, t_s: float, done: bool) -> bool:
        """True if the state of sim time ``t_s`` is a window or more ahead of the progress."""
        return t_s - self.progress_s >= self.allowed_lead_s(done)

    def flush_wanted(self, t_s: float) -> bool:
        """True if the state of sim time ``t_s`` is half a window or more ahead of both the
        recorder's progress and the last such request (which it then becomes).

        The batch handed over then asks the recorder to write at once (``awaited``): the
        recorder announces only what it has flushed, up to its ``durable_period_s`` (0.25 s)
        after taking it, and a loop faster than the window per durable period (2,000 steps in
        0.25 s: 8,000 steps/s) would otherwise wait for every flush. A slower loop never asks.
        """
        if t_s - max(self.progress_s, self.flush_requested_s) < 0.5 * self.window_s:
            return False
        self.flush_requested_s = t_s
        return True

    def start_wait(self, now: float) -> None:
        """A wait for the recorder begins at wall time ``now``."""
        self.waits += 1
        self.waiting_since = now

    def end_wait(self, now: float) -> None:
        """The wait ends at wall time ``now`` (the recorder caught up, or it was given up)."""
        self.wait_s += now - self.waiting_since

    def overdue(self, now: float) -> bool:
        """True once the current wait has lasted longer than ``timeout_s``."""
        return now - self.waiting_since > self.timeout_s

    def give_up(self) -> None:
        """Fly on without flow control (the recorder left, or its progress did not come)."""
        self.timeouts += 1
        self.active = False

    @property
    def reported(self) -> bool:
        """Whether the run's figures report flow control (it was active at some point)."""
        return self.active or self.timeouts > 0
