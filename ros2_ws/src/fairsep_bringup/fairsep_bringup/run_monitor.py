"""Following a run over ROS: the recorder's and the simulator's latched run status topics, and
the controller's status, each believed only from the processes the runner started
(:mod:`fairsep_bringup.run_sources`)."""

from __future__ import annotations

import math
import threading
import time
from typing import Any

import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from rclpy._rclpy_pybind11 import RCLError
from rclpy.context import Context
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from fairsep_bringup.deferred_interrupts import interrupt_pending, interrupts_deferred
from fairsep_bringup.node_processes import Child
from fairsep_bringup.run_sources import RunSources
from fairsep_common.ros.provenance import message_source, publisher_owners
from fairsep_common.ros.topics import (
    RECORDER_STATUS_TOPIC,
    SIMULATOR_STATUS_TOPIC,
    latched_qos,
)

__all__ = ["MONITOR_QOS", "RunMonitor", "follow_simulator", "progress_bar"]

#: The monitor's readers of the latched run status topics: the writers' QoS with a deeper
#: history, so that a forged status arriving just after the genuine one cannot evict it from
#: the history all of a topic's publishers share before it is taken (a writer keeps only its
#: newest: a late joiner still gets one message per publisher).
MONITOR_QOS = latched_qos(100)


class RunMonitor:
    """Follows the run over ROS: the recorder's and the simulator's latched status topics.

    A node of its own (own Context, spun in a daemon thread) subscribes to
    ``RECORDER_STATUS_TOPIC`` (which topics the recorder has matched) and
    ``SIMULATOR_STATUS_TOPIC`` (step, sim time, real-time factor, done). A message is taken
    only from a process :meth:`trust` was told about (:attr:`sources` counts the rest).
    """

    def __init__(self) -> None:
        self._context = Context()
        rclpy.init(context=self._context, signal_handler_options=SignalHandlerOptions.NO)
        self._node = Node("_scenario_monitor", context=self._context, enable_rosout=False)
        self._changed = threading.Condition()
        self.matched: set[str] = set()
        self.simulator: dict[str, str] = {}
        self.sources = RunSources(lambda topic, gid: publisher_owners(self._node, topic).get(gid))
        self._last_message_s = time.monotonic()
        self._node.create_subscription(
            DiagnosticArray, RECORDER_STATUS_TOPIC, self._on_recorder, MONITOR_QOS
        )
        self._node.create_subscription(
            DiagnosticArray, SIMULATOR_STATUS_TOPIC, self._on_simulator, MONITOR_QOS
        )
        # The controller's per-step status is not followed here: a reliable reader in this
        # process would cost the loop a delivery per step and hold the composed flight's final
        # delivery wait; the summary takes the controller's counters from the bag, where the
        # recorder keeps only the run's own controller's statuses (docs/recording.md).
        self._executor = SingleThreadedExecutor(context=self._context)
        self._executor.add_node(self._node)
        self._thread = threading.Thread(target=self._spin, name="scenario-monitor", daemon=True)
        self._thread.start()

    def _spin(self) -> None:
        try:
            while self._context.ok():
                self._executor.spin_once(timeout_sec=0.1)
        except (ExternalShutdownException, RCLError):
            pass

    @staticmethod
    def _values(message: DiagnosticArray) -> dict[str, str]:
        return {kv.key: kv.value for status in message.status for kv in status.values}

    def trust(self, child: Child, nodes: tuple[str, ...]) -> None:
        """Believe the messages of ``child``'s process (hosting ``nodes``)."""
        with self._changed:
            self.sources.trust(child.process.pid, child.name, nodes)

    def _believed(self, topic: str, info: Any) -> bool:
        gid, _sequence = message_source(info)
        with self._changed:
            self._last_message_s = time.monotonic()
            return self.sources.accept(topic, gid)

    def _on_recorder(self, message: DiagnosticArray, info: Any) -> None:
        if not self._believed(RECORDER_STATUS_TOPIC, info):
            return
        matched = self._values(message).get("matched", "")
        with self._changed:
            self.matched = {topic for topic in matched.split(",") if topic}
            self._changed.notify_all()

    def _on_simulator(self, message: DiagnosticArray, info: Any) -> None:
        if not self._believed(SIMULATOR_STATUS_TOPIC, info):
            return
        with self._changed:
            self.simulator = self._values(message)
            self._changed.notify_all()

    def wait_for_matches(self, topics: set[str], timeout_s: float, child: Child) -> set[str]:
        """Wait until the recorder reports every topic matched (or timeout / its exit)."""
        deadline = time.monotonic() + timeout_s
        with interrupts_deferred(), self._changed:
            while not topics <= self.matched and not interrupt_pending():
                remaining = deadline - time.monotonic()
                if remaining <= 0.0 or child.process.poll() is not None:
                    break
                self._changed.wait(min(remaining, 0.1))
            return topics - self.matched

    def wait_for_status(self, timeout_s: float, after: dict[str, str] | None) -> dict[str, str]:
        """The simulator's newest status, waiting up to ``timeout_s`` for one newer than after."""
        deadline = time.monotonic() + timeout_s
        with interrupts_deferred(), self._changed:
            while (
                self.simulator == (after or {})
                and time.monotonic() < deadline
                and not interrupt_pending()
            ):
                self._changed.wait(max(0.0, min(deadline - time.monotonic(), 0.1)))
            return dict(self.simulator)

    def close(self, settle_s: float = 0.2, limit_s: float = 2.0) -> None:
        """Take what is still queued (until no message came for ``settle_s``, at most
        ``limit_s``: the controller's last statuses), stop spinning, shut the context down."""
        deadline = time.monotonic() + limit_s
        while self._thread.is_alive() and time.monotonic() < deadline:
            with self._changed:
                quiet_s = time.monotonic() - self._last_message_s
            if quiet_s >= settle_s:
                break
            time.sleep(settle_s - quiet_s)
        if self._context.ok():
            self._context.try_shutdown()
        self._thread.join(2.0)
        self._executor.shutdown()
        self._node.destroy_node()


def progress_bar(fraction: float, width: int = 30) -> str:
    """A text progress bar."""
    filled = max(0, min(width, round(fraction * width)))
    return "[" + "#" * filled + "-" * (width - filled) + "]"


def follow_simulator(
    child: Child, monitor: RunMonitor, interactive: bool
) -> tuple[float, dict[str, str]]:
    """Draw progress from the simulator's status until it reports done, or exits.

    Returns its final real-time factor (NaN when it ended without reporting ``done``) and its
    last status values (with ``done``: the loop figures, see :func:`loop_figures`).
    """
    status: dict[str, str] = {}
    while True:
        exited = child.process.poll() is not None
        newer = monitor.wait_for_status(2.0 if exited else 0.5, status)
        if newer != status and newer:
            status = newer
            fraction = int(status["step"]) / max(int(status["n_steps"]), 1)
            text = (
                f"{progress_bar(fraction)} sim t = {float(status['sim_time_s']):7.3f} s"
                f"  real-time factor {float(status['real_time_factor']):.2f}"
            )
            print("\r" + text if interactive else text, end="" if interactive else "\n", flush=True)
        # Done is the last status: the caller waits for the exit (waiting here for a newer
        # status after the exit cost every run 2 s).
        if status.get("done") == "true" or (exited and newer == status):
            break
    if interactive:
        print()
    done = status.get("done") == "true"
    return (float(status["real_time_factor"]) if done else math.nan), status
