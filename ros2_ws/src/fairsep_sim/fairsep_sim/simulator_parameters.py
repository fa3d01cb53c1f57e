"""The simulator node's parameters: their descriptors, defaults and validation (docs/ros.md).

:func:`declare_simulator_parameters` declares every parameter on the node in one order (the
order ``ros2 param list`` shows), refuses unknown overrides and checks the values, so that a
bad parameter is refused before anything is built.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from rclpy.node import Node

from fairsep_common.cli_args import MAX_WAIT_S
from fairsep_common.ros.executors import declare_cpu_affinity
from fairsep_common.ros.parameters import declare, descriptor, refuse_unknown_parameters
from fairsep_sim.core.scenario import load_scenario
from fairsep_sim.core.simulation import Simulation

__all__ = [
    "DEFAULT_RECORDER_WINDOW_STEPS",
    "MODES",
    "PER_MESSAGE_RECORDER_WINDOW_STEPS",
    "SimulatorParameters",
    "declare_simulator_parameters",
]

MODES = ("lockstep", "realtime")
#: Flow control (lockstep): steps the loop may run ahead of the recorder's progress, for a
#: recorder fed by record batches (the default). Bounded by the middleware's buffers, not by
#: time: 2000 steps of a 4.5 kHz composed loop are about 25 batches per publisher in flight
#: (the publishers keep 1000). The recorder announces only what it has flushed, up to its
#: ``durable_period_s`` (0.25 s) after taking it; with the batch period and its poll that is
#: about 0.3 s, 1300 steps of that loop: a shorter window makes the loop wait for the recorder
#: (100 steps: dozens of waits per 10 s run). A faster loop asks the recorder to write at once
#: half a window ahead (RecorderFlowControl.flush_wanted). A longer window does not help: at 8000
#: a 0.6 s recorder stall lost best-effort /diagnostics samples (docs/recording.md).
DEFAULT_RECORDER_WINDOW_STEPS = 2000
#: The window for a recorder subscribed to every per-step topic (``stream_source:=messages``):
#: about 3 samples per step (state, command, /clock) stay well inside the 512 descriptors of a
#: Fast DDS shared-memory port the recorder's reader drains, which a composed loop overran (601
#: states lost) when nothing held it back.
PER_MESSAGE_RECORDER_WINDOW_STEPS = 100

SCENARIO = descriptor("scenario name (e.g. separation-nonlinear) or scenario YAML file")
MODE = descriptor(
    "lockstep: wait for the command of every step; realtime: paced by the wall clock",
    constraints="lockstep or realtime",
)
CONTROL_RATE = descriptor("control (and state publication) rate [Hz]", constraints="> 0")
SUBSTEPS = descriptor("RK4 integration substeps per control period", integer_range=(1, 10_000))
SEPARATION_TIME = descriptor(
    "separation start t0 (bolt fired), sim time [s]", constraints=">= 0, < duration_s"
)
DURATION = descriptor("flight duration, sim time [s]", constraints="> 0, <= 3600")
COMMAND_TIMEOUT = descriptor(
    "lockstep: wall time to wait for a step's command before holding the last one and"
    " counting it missed [s]",
    constraints="> 0",
)
DEPARTURE_TIMEOUT = descriptor(
    "wall time without any command after which the controller counts as departed and the run"
    " ends (exit 4); the run also ends at once when no node publishes commands any more [s]",
    constraints="> 0",
)
DISCOVERY_TIMEOUT = descriptor(
    "wall time to wait for the controller before giving up [s]", constraints="> 0"
)
MIN_STATE_SUBSCRIBERS = descriptor(
    "subscribers of the state needed before the run starts, on its topic or on the record"
    " batches that carry it (2 with a recorder)",
    integer_range=(0, 1000),
)
MIN_STATUS_SUBSCRIBERS = descriptor(
    "subscribers of the run status topic (/fairsep/run/simulator_status) needed before the run"
    " starts (1 under scenario: its progress monitor, which must see the run's end)",
    integer_range=(0, 1000),
)
WAIT_FOR_SUBSCRIBER_NODE = descriptor(
    "node that must subscribe to every loop topic before the run starts (the recorder's"
    " subscriber node); '' = none"
)
START_DELAY = descriptor("settle time after the peers are discovered [s]", constraints=">= 0")
EVENT_HANDSHAKE = descriptor(
    "lockstep: at a separation phase wait for the controller's acknowledgement before the"
    " state of that step"
)
HANDSHAKE_TIMEOUT = descriptor(
    "wall time to wait for the separation handshake [s]", constraints="> 0"
)
CONTROLLER_NODE = descriptor(
    "node whose /fairsep/elevator_cmd and /fairsep/controller_status publishers are trusted"
    " (publisher identity from the message info); a command from any other publisher ends a"
    " lockstep run (exit 3) and is refused in realtime; '' = the first publisher heard"
)
RECORDER_NODE = descriptor(
    "node whose /fairsep/run/recorder_progress publisher is trusted for flow control (publisher"
    " identity from the message info; other publishers are refused); '' = the first publisher"
    " heard"
)
PROGRESS_PERIOD = descriptor(
    "wall time between progress log lines and run status [s]", constraints="> 0"
)
REALTIME_PRIORITY = descriptor(
    "realtime mode: run the node's threads under SCHED_FIFO at this priority (1..99) so the"
    " 1 ms deadline holds on a loaded machine; 0 = normal scheduling. Ignored in lockstep",
    integer_range=(0, 99),
)
RECORDER_WINDOW = descriptor(
    "lockstep with a recorder that announces its progress (/fairsep/run/recorder_progress):"
    " fly at most this many steps ahead of the newest state it has taken, so that a recorder"
    " that falls behind slows the loop down instead of losing samples; after the last step,"
    " the run ends once it has the last state; 0 = no flow control",
    integer_range=(0, 1_000_000),
)
RECORDER_TIMEOUT = descriptor(
    "wall time the loop waits for a lagging recorder's progress before it flies on without"
    " flow control (warned once; after the last step: before it ends the run) [s]",
    constraints="> 0",
)
DISTURBANCE_KEEP_ALIVE = descriptor(
    "the aero disturbance is published when it changes and at least every this much sim time"
    " (a keep-alive); 0 = at every step [s]",
    constraints=">= 0",
)


@dataclass(frozen=True)
class SimulatorParameters:
    """The simulator's parameters as declared (units in the names; see the descriptors)."""

    scenario: str
    mode: str
    control_rate_hz: float
    substeps: int
    separation_time_s: float
    duration_s: float
    command_timeout_s: float
    departure_timeout_s: float
    discovery_timeout_s: float
    min_state_subscribers: int
    min_status_subscribers: int
    wait_for_subscriber_node: str
    start_delay_s: float
    event_handshake: bool
    handshake_timeout_s: float
    progress_period_s: float
    controller_node: str
    recorder_node: str
    realtime_priority: int
    #: CPUs every thread of the node runs on (empty: not pinned), checked at start-up.
    cpu_affinity: tuple[int, ...]
    disturbance_keep_alive_s: float
    recorder_window_steps: int
    recorder_timeout_s: float

    def simulation(self) -> Simulation:
        """The scenario's simulation at the rate, substeps and times of these parameters.

        Raises:
            FairsepError, OSError: the scenario cannot be loaded.
        """
        return Simulation(
            load_scenario(self.scenario),
            control_rate_hz=self.control_rate_hz,
            substeps=self.substeps,
            separation_time_s=self.separation_time_s,
            duration_s=self.duration_s,
        )

    def validate(self) -> None:
        """Check the values against their descriptors' constraints.

        Raises:
            ValueError: a value outside its range (names the parameter).
        """
        if self.mode not in MODES:
            raise ValueError(f"parameter 'mode' must be one of {MODES}, got {self.mode!r}")
        for name, value in (
            ("control_rate_hz", self.control_rate_hz),
            ("duration_s", self.duration_s),
            ("command_timeout_s", self.command_timeout_s),
            ("departure_timeout_s", self.departure_timeout_s),
            ("recorder_timeout_s", self.recorder_timeout_s),
        ):
            if not (math.isfinite(value) and value > 0.0):
                raise ValueError(f"parameter '{name}' must be finite and > 0, got {value}")
        for name, value in (
            ("discovery_timeout_s", self.discovery_timeout_s),
            ("handshake_timeout_s", self.handshake_timeout_s),
            ("progress_period_s", self.progress_period_s),
        ):
            if not (math.isfinite(value) and 0.0 < value <= MAX_WAIT_S):
                raise ValueError(
                    f"parameter '{name}' must be in (0, {MAX_WAIT_S:g}] s, got {value}"
                )
        if not (math.isfinite(self.start_delay_s) and 0.0 <= self.start_delay_s <= MAX_WAIT_S):
            raise ValueError(
                f"parameter 'start_delay_s' must be in [0, {MAX_WAIT_S:g}] s,"
                f" got {self.start_delay_s}"
            )
        if math.isfinite(self.separation_time_s) and self.separation_time_s >= self.duration_s:
            raise ValueError(
                f"parameter 'separation_time_s' = {self.separation_time_s} s must lie inside the"
                f" run (duration_s = {self.duration_s} s): no separation would be flown"
            )
        keep_alive_s = self.disturbance_keep_alive_s
        if not (math.isfinite(keep_alive_s) and keep_alive_s >= 0.0):
            raise ValueError(
                f"parameter 'disturbance_keep_alive_s' must be finite and >= 0, got {keep_alive_s}"
            )
        if self.substeps < 1:
            raise ValueError(f"parameter 'substeps' must be >= 1, got {self.substeps}")


def declare_simulator_parameters(node: Node) -> SimulatorParameters:
    """Declare the simulator's parameters on ``node``, refuse unknown ones, validate the values.

    Raises:
        ParameterError: an override of the wrong type or outside its declared range, or an
            unknown parameter.
        ValueError: a value outside its range (:meth:`SimulatorParameters.validate`).
    """
    parameters = SimulatorParameters(
        scenario=str(declare(node, "scenario", "separation-nonlinear", SCENARIO)),
        mode=str(declare(node, "mode", "lockstep", MODE)),
        control_rate_hz=float(declare(node, "control_rate_hz", 1000.0, CONTROL_RATE)),
        substeps=int(declare(node, "substeps", 4, SUBSTEPS)),
        separation_time_s=float(declare(node, "separation_time_s", 20.0, SEPARATION_TIME)),
        duration_s=float(declare(node, "duration_s", 40.0, DURATION)),
        command_timeout_s=float(declare(node, "command_timeout_s", 0.5, COMMAND_TIMEOUT)),
        departure_timeout_s=float(declare(node, "departure_timeout_s", 5.0, DEPARTURE_TIMEOUT)),
        discovery_timeout_s=float(declare(node, "discovery_timeout_s", 30.0, DISCOVERY_TIMEOUT)),
        min_state_subscribers=int(declare(node, "min_state_subscribers", 1, MIN_STATE_SUBSCRIBERS)),
        min_status_subscribers=int(
            declare(node, "min_status_subscribers", 0, MIN_STATUS_SUBSCRIBERS)
        ),
        wait_for_subscriber_node=str(
            declare(node, "wait_for_subscriber_node", "", WAIT_FOR_SUBSCRIBER_NODE)
        ),
        start_delay_s=float(declare(node, "start_delay_s", 0.0, START_DELAY)),
        event_handshake=bool(declare(node, "event_handshake", True, EVENT_HANDSHAKE)),
        handshake_timeout_s=float(declare(node, "handshake_timeout_s", 1.0, HANDSHAKE_TIMEOUT)),
        progress_period_s=float(declare(node, "progress_period_s", 2.0, PROGRESS_PERIOD)),
        controller_node=str(declare(node, "controller_node", "controller", CONTROLLER_NODE)),
        recorder_node=str(declare(node, "recorder_node", "recorder", RECORDER_NODE)),
        realtime_priority=int(declare(node, "realtime_priority", 0, REALTIME_PRIORITY)),
        cpu_affinity=declare_cpu_affinity(node),
        disturbance_keep_alive_s=float(
            declare(node, "disturbance_keep_alive_s", 0.1, DISTURBANCE_KEEP_ALIVE)
        ),
        recorder_window_steps=int(
            declare(node, "recorder_window_steps", DEFAULT_RECORDER_WINDOW_STEPS, RECORDER_WINDOW)
        ),
        recorder_timeout_s=float(declare(node, "recorder_timeout_s", 5.0, RECORDER_TIMEOUT)),
    )
    refuse_unknown_parameters(node)
    parameters.validate()
    return parameters
