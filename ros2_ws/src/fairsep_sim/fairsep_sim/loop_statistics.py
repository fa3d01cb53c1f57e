"""What the simulator counts over a run: commands missed or late, latency, schedule, messages.

ROS-free: the node counts into a :class:`LoopStatistics`, which gives the round-trip latency
figures and the run's loop figures of the final run status (``scenario`` writes them into
summary.json).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from fairsep_sim.flow_control import RecorderFlowControl

__all__ = ["MAX_CATCH_UP_PERIODS", "LoopStatistics"]

#: Realtime: a tick later than this many periods moves the schedule on instead of bursting.
MAX_CATCH_UP_PERIODS = 5


@dataclass
class LoopStatistics:
    """Counters of one run of ``n_steps`` steps (``n_steps + 1`` states)."""

    n_steps: int
    missed_commands: int = 0
    late_commands: int = 0
    handshake_timeouts: int = 0
    commands_received: int = 0
    disturbances_published: int = 0
    #: Realtime: states published more than half a period behind their schedule.
    behind_schedule: int = 0
    #: Realtime: wall time the schedule was moved on by (ticks too late to catch up) [s].
    slipped_s: float = 0.0
    #: Realtime: the worst lateness of a published state [s].
    max_behind_s: float = 0.0
    #: Wall time from publishing a step's state to receiving its command [s], per step
    #: (nan: no command for that step).
    latency_s: NDArray[np.float64] = field(init=False)
    #: Wall time each step's state was published [s] (nan: not published).
    state_published_at: NDArray[np.float64] = field(init=False)

    def __post_init__(self) -> None:
        self.latency_s = np.full(self.n_steps + 1, np.nan)
        self.state_published_at = np.full(self.n_steps + 1, np.nan)

    def note_answer(self, step: int, now: float) -> None:
        """A command for ``step`` arrived at wall time ``now``: the step's first one counts."""
        if 0 <= step <= self.n_steps and math.isnan(self.latency_s[step]):
            # Every step's first answer, on time or not (a late one is not flown).
            self.latency_s[step] = now - self.state_published_at[step]

    def note_tick(self, behind_s: float, period_s: float) -> float:
        """Realtime: a state published ``behind_s`` after its tick; the slip to move the
        schedule on by [s] (0 while it can catch up).

        Too far behind to catch up in a burst (which would flood the controller with states it
        cannot answer in time), the schedule moves on, and the slip is counted (it lowers the
        real-time factor).
        """
        if behind_s > 0.5 * period_s:
            self.behind_schedule += 1
        self.max_behind_s = max(self.max_behind_s, behind_s)
        if behind_s > MAX_CATCH_UP_PERIODS * period_s:
            self.slipped_s += behind_s
            return behind_s
        return 0.0

    def latency_stats(self) -> dict[str, Any]:
        """Round trip over the steps answered: state published to its command received.

        Wall time in the simulator, from just before the state of step k is published to the
        receipt of the first ElevatorCommand of step k, whether it came in time to be flown or
        not. Steps flown: every step but the last (whose state is published, never flown).
        """
        flown = self.latency_s[: self.n_steps]
        answered = flown[np.isfinite(flown)]
        nan = math.nan
        return {
            "steps_flown": int(flown.size),
            "answered": int(answered.size),
            "p50_s": float(np.percentile(answered, 50)) if answered.size else nan,
            "p99_s": float(np.percentile(answered, 99)) if answered.size else nan,
            "max_s": float(answered.max()) if answered.size else nan,
        }

    def status_values(
        self, step: int, sim_time_s: float, rtf: float, refused: tuple[int, int]
    ) -> dict[str, str]:
        """The run status of a run not done (yet) at ``step`` (``refused``: foreign, out of
        order commands); :meth:`final_values` adds the loop figures at its end."""
        foreign, out_of_order = refused
        return {
            "step": str(step),
            "n_steps": str(self.n_steps),
            "sim_time_s": repr(float(sim_time_s)),
            "real_time_factor": repr(float(rtf)),
            "done": "false",
            "refused_foreign_commands": str(foreign),
            "refused_out_of_order_commands": str(out_of_order),
        }

    def final_values(self, mode: str, flow: RecorderFlowControl) -> dict[str, str]:
        """The run's loop figures of the final run status (DiagnosticStatus key/values)."""
        latency = self.latency_stats()
        flown = max(latency["steps_flown"], 1)
        fresh = flown - self.late_commands - self.missed_commands
        return {
            "mode": mode,
            "late_commands": str(self.late_commands),
            "missed_commands": str(self.missed_commands),
            "handshake_timeouts": str(self.handshake_timeouts),
            "fresh_share": repr(fresh / flown),
            "latency_p50_s": repr(latency["p50_s"]),
            "latency_p99_s": repr(latency["p99_s"]),
            "latency_max_s": repr(latency["max_s"]),
            "latency_answered": str(latency["answered"]),
            "behind_schedule": str(self.behind_schedule),
            "max_behind_schedule_s": repr(self.max_behind_s),
            "schedule_slipped_s": repr(self.slipped_s),
            "disturbance_messages": str(self.disturbances_published),
            "flow_control": "true" if flow.reported else "false",
            "recorder_waits": str(flow.waits),
            "recorder_wait_s": repr(flow.wait_s),
            "recorder_timeouts": str(flow.timeouts),
        }

    def summary_line(
        self,
        sim_time_s: float,
        elapsed_s: float,
        mode: str,
        flow: RecorderFlowControl,
        *,
        refused: tuple[int, int],
        cpu_s: float,
    ) -> str:
        """The log line of the run's end (``refused``: foreign, out-of-order commands)."""
        latency = self.latency_stats()
        foreign, out_of_order = refused
        return (
            f"done: {self.n_steps} steps, sim {sim_time_s:.3f} s in {elapsed_s:.2f} s wall"
            f" (real-time factor {sim_time_s / elapsed_s:.2f}), missed commands"
            f" {self.missed_commands}, late commands {self.late_commands}, handshake timeouts"
            f" {self.handshake_timeouts}, refused commands {foreign}"
            f" foreign / {out_of_order} out of order; state->command latency p50"
            f" {1e3 * latency['p50_s']:.3f} ms, p99 {1e3 * latency['p99_s']:.3f} ms, max"
            f" {1e3 * latency['max_s']:.3f} ms over {latency['answered']} steps;"
            f" {self.disturbances_published} disturbance messages; process CPU {cpu_s:.2f} s"
            + (
                f"; flow control waited {flow.waits} time(s) for the recorder,"
                f" {flow.wait_s:.3f} s wall, {flow.timeouts} timeout(s)"
                if flow.reported
                else ""
            )
            + (
                f"; {self.behind_schedule} states published > half a period late (worst"
                f" {1e3 * self.max_behind_s:.3f} ms), schedule moved on by"
                f" {1e3 * self.slipped_s:.1f} ms"
                if mode == "realtime"
                else ""
            )
        )
