"""Launch-free ROS 2 test harness: isolation, discovery waits, bounded spinning, peer processes.

Isolation: every pytest process gets its own ``ROS_DOMAIN_ID`` and LOCALHOST discovery (set by
``tests/conftest.py`` before rclpy is imported); every test gets its own ``Context`` and executor
(the ``ros`` fixture), shut down in teardown even when the test fails, so nothing leaks into the
next test. Child processes inherit the environment, hence the domain.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager, suppress
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Any, TypeVar

import rclpy
from mcap.reader import make_reader
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.publisher import Publisher
from rclpy.subscription import Subscription

from fairsep_control.controller_node import ControllerNode
from fairsep_sim.simulator_node import SimulatorNode

DEFAULT_TIMEOUT_S = 10.0
REPO_ROOT = Path(__file__).resolve().parents[1]
INSTALL_DIR = REPO_ROOT / "ros2_ws" / "install"
SCENARIO = INSTALL_DIR / "fairsep_bringup" / "lib" / "fairsep_bringup" / "scenario"
NodeT = TypeVar("NodeT", bound=Node)

#: The envelope-robust design with integral action as a gains file (fairsep_montecarlo's test
#: data): the three-state law about the trim schedule, no synthesis at start-up.
ROBUST_GAINS = REPO_ROOT / "ros2_ws/src/fairsep_montecarlo/test/data/gains_envelope_robust.yaml"
#: Lockstep flights that tests compare a second flight with, (scenario, duration [s],
#: separation time [s]); tests/conftest.py flies the first of each once per session.
#: The nonlinear default scenario (flown with ROBUST_GAINS, see fly_nonlinear_lockstep), bolt at
#: 0.2 s: the handshake, the gain switch, the configuration change (t0 + 0.12 s) and the loads
#: are in the run.
NONLINEAR_LOCKSTEP = ("separation-nonlinear", 0.6, 0.2)
#: The paper-3.2 linear uncertain scenario, separation half-way (flown with the session's gains).
LINEAR_LOCKSTEP = ("paper-3.2-linear-uncertain", 0.5, 0.25)


def fly_scenario(
    runs: Path, scenario: str, duration_s: float, separation_s: float, *extra: str
) -> Path:
    """Fly ``scenario`` with the installed ``scenario`` executable; return the run directory."""
    result = subprocess.run(
        [
            str(SCENARIO),
            "--scenario",
            scenario,
            "--duration-s",
            str(duration_s),
            "--separation-time-s",
            str(separation_s),
            "--runs-dir",
            str(runs),
            *extra,
        ],
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    (run_dir,) = [
        line.split(": ", 1)[1] for line in result.stdout.splitlines() if line.startswith("run: ")
    ]
    return Path(run_dir)


def fly_nonlinear_lockstep(runs: Path, layout: str) -> Path:
    """``NONLINEAR_LOCKSTEP`` flown with ``ROBUST_GAINS`` in ``layout`` (processes, composed)."""
    return fly_scenario(runs, *NONLINEAR_LOCKSTEP, "--gains", str(ROBUST_GAINS), "--layout", layout)


#: Exec ``argv[1:]`` with SIGINT at its default disposition (kept across exec, unlike a handler).
_EXEC_WITH_SIGINT = (
    "import os, signal, sys; signal.signal(signal.SIGINT, signal.SIG_DFL);"
    " os.execv(sys.argv[1], sys.argv[1:])"
)


def start_interruptible(argv: Sequence[str]) -> subprocess.Popen[str]:
    """Start ``argv`` (text pipes) so that a SIGINT sent to it acts as Ctrl-C, in its own session.

    A non-interactive shell starts background jobs with SIGINT ignored, and an ignored signal
    stays ignored across exec: without the reset a Ctrl-C test run from such a job (``cmd &``)
    would send a SIGINT nobody receives. The reset is a tiny exec wrapper (no ``preexec_fn``,
    which is unsafe with threads). The session lets :func:`kill_session` reap the children.
    """
    return subprocess.Popen(
        [sys.executable, "-c", _EXEC_WITH_SIGINT, *argv],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )


def wait_until_flying(process: subprocess.Popen[str]) -> None:
    """Read ``scenario``'s output until its first progress line (the run is flying).

    Raises:
        AssertionError: it ended its output first (exited before flying).
    """
    assert process.stdout is not None
    for line in process.stdout:
        if "sim t =" in line:
            return
    raise AssertionError(f"scenario ended before flying (exit {process.wait()})")


def descendants(pid: int) -> list[int]:
    """Every live process below ``pid`` (children first found, then theirs), from /proc."""
    parents: dict[int, list[int]] = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        with suppress(OSError, ValueError, IndexError):
            fields = stat.read_text().rsplit(")", 1)[1].split()
            parents.setdefault(int(fields[1]), []).append(int(stat.parent.name))
    found: list[int] = []
    pending = [pid]
    while pending:
        children = parents.get(pending.pop(), [])
        found += children
        pending += children
    return found


def kill_session(process: subprocess.Popen[str]) -> None:
    """SIGKILL ``process``'s session and every process below it, if it still runs.

    ``scenario`` starts its nodes in sessions of their own (a terminal's Ctrl-C reaches only
    it, and it stops them in order), so a kill of its session alone would leave them flying in
    the test domain, where they break the tests that follow.
    """
    if process.poll() is None:
        for pid in descendants(process.pid):
            with suppress(ProcessLookupError):
                os.kill(pid, signal.SIGKILL)
        with suppress(ProcessLookupError):
            os.killpg(process.pid, signal.SIGKILL)
        process.wait()


def interrupt_when_flying(
    argv: Sequence[str],
    interrupt: Callable[[subprocess.Popen[str]], None],
    timeout_s: float = 240.0,
) -> tuple[int, str, str]:
    """Start ``scenario`` (``argv``) interruptible, call ``interrupt`` with it once the run is
    flying, and wait for its end: (exit code, rest of stdout, stderr). Its session and nodes are
    reaped whatever happens (:func:`kill_session`)."""
    process = start_interruptible(argv)
    try:
        wait_until_flying(process)
        interrupt(process)
        stdout, stderr = process.communicate(timeout=timeout_s)
    finally:
        kill_session(process)
    return process.returncode, stdout, stderr


def cdr_by_topic(run_dir: Path, topics: tuple[str, ...]) -> dict[str, list[bytes]]:
    """The serialized messages of ``topics`` in the run's bag, in log order."""
    (mcap_path,) = sorted((run_dir / "bag").glob("*.mcap"))
    found: dict[str, list[bytes]] = {topic: [] for topic in topics}
    with mcap_path.open("rb") as stream:
        for _schema, channel, message in make_reader(stream).iter_messages(topics=list(topics)):
            found[channel.topic].append(bytes(message.data))
    return found


def step_of(cdr: bytes) -> int:
    """The ``step`` field after a std_msgs/Header (stamp, frame_id) in little-endian CDR."""
    offset = 4 + 8  # encapsulation header, stamp (int32 sec, uint32 nanosec)
    length = int.from_bytes(cdr[offset : offset + 4], "little")
    offset += 4 + length
    offset += -(offset - 4) % 8  # uint64 aligned to 8 from the start of the payload
    return int.from_bytes(cdr[offset : offset + 8], "little")


def domain_id_for_process(pid: int | None = None) -> int:
    """A ROS domain id for this test process: 1..200, derived from the pid.

    Fast DDS supports domain ids 0..232; 0 (the default) is left to interactive use.
    """
    return 1 + (os.getpid() if pid is None else pid) % 200


def isolate_environment(environ: Any = os.environ) -> None:
    """Give this process (and its children) a private ROS domain on localhost only.

    ``FAIRSEP_TEST_DOMAIN_ID`` overrides the pid-derived domain (a user's own ``ROS_DOMAIN_ID``
    is deliberately not reused: tests must not talk to a live system).
    """
    environ["ROS_DOMAIN_ID"] = environ.get("FAIRSEP_TEST_DOMAIN_ID", str(domain_id_for_process()))
    environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    environ.setdefault("RMW_IMPLEMENTATION", "rmw_fastrtps_cpp")
    environ["PYTHONUNBUFFERED"] = "1"


class HarnessTimeoutError(AssertionError):
    """A bounded wait ran out; the message says what was awaited."""


@dataclass
class RosTestEnv:
    """One test's private rclpy context, executor and nodes."""

    context: Context
    executor: SingleThreadedExecutor
    nodes: list[Node] = field(default_factory=list)

    def node(self, name: str) -> Node:
        """Create a node in this test's context and add it to the executor."""
        return self.adopt(Node(name, context=self.context))

    def loop_nodes(
        self,
        gains_file: Path,
        scenario: str,
        duration_s: float,
        separation_s: float,
        *simulator_parameters: Parameter[Any],
        state_subscribers: int = 2,
    ) -> tuple[ControllerNode, SimulatorNode]:
        """A controller (sim time) and a simulator in this context, not spun yet (``adopt``
        them); by default the simulator waits for one more state subscriber than the
        controller."""
        controller = ControllerNode(
            context=self.context,
            parameter_overrides=[
                Parameter("gains_file", value=str(gains_file)),
                Parameter("use_sim_time", value=True),
            ],
        )
        simulator = SimulatorNode(
            context=self.context,
            parameter_overrides=[
                Parameter("scenario", value=scenario),
                Parameter("duration_s", value=duration_s),
                Parameter("separation_time_s", value=separation_s),
                Parameter("min_state_subscribers", value=state_subscribers),
                *simulator_parameters,
            ],
        )
        return controller, simulator

    def adopt(self, node: NodeT) -> NodeT:
        """Spin a node made elsewhere (in this context) with this test's executor; torn down."""
        self.nodes.append(node)
        self.executor.add_node(node)
        return node

    def spin_until(
        self,
        predicate: Callable[[], bool],
        timeout_s: float = DEFAULT_TIMEOUT_S,
        what: str = "condition",
    ) -> None:
        """Spin the executor until ``predicate()`` holds; raise at the deadline."""
        deadline = time.monotonic() + timeout_s
        while not predicate():
            remaining = deadline - time.monotonic()
            if remaining <= 0.0:
                raise HarnessTimeoutError(f"timed out after {timeout_s:.1f} s waiting for {what}")
            self.executor.spin_once(timeout_sec=min(0.05, remaining))

    def spin_for(self, duration_s: float) -> None:
        """Spin for a fixed wall-clock duration (for 'nothing else arrives' checks)."""
        deadline = time.monotonic() + duration_s
        while (remaining := deadline - time.monotonic()) > 0.0:
            self.executor.spin_once(timeout_sec=min(0.05, remaining))

    def wait_for_publisher_match(
        self, publisher: Publisher[Any], count: int = 1, timeout_s: float = DEFAULT_TIMEOUT_S
    ) -> None:
        """Wait until ``publisher`` sees at least ``count`` subscriptions."""
        self.spin_until(
            lambda: publisher.get_subscription_count() >= count,
            timeout_s,
            f"{count} subscriber(s) on {publisher.topic_name}",
        )

    def wait_for_subscription_match(
        self,
        node: Node,
        subscription: Subscription[Any],
        count: int = 1,
        timeout_s: float = DEFAULT_TIMEOUT_S,
    ) -> None:
        """Wait until ``node`` sees at least ``count`` publishers on the subscription's topic."""
        topic = subscription.topic_name
        self.spin_until(
            lambda: node.count_publishers(topic) >= count,
            timeout_s,
            f"{count} publisher(s) on {topic}",
        )

    def close(self) -> None:
        """Destroy nodes, executor and context; safe to call twice."""
        for created in self.nodes:
            self.executor.remove_node(created)
            created.destroy_node()
        self.nodes.clear()
        self.executor.shutdown(timeout_sec=1.0)
        if self.context.ok():
            rclpy.shutdown(context=self.context)


@contextmanager
def ros_test_env() -> Iterator[RosTestEnv]:
    """A fresh context + executor, torn down on exit whatever happened inside."""
    context = Context()
    rclpy.init(context=context, domain_id=int(os.environ["ROS_DOMAIN_ID"]))
    env = RosTestEnv(context=context, executor=SingleThreadedExecutor(context=context))
    try:
        yield env
    finally:
        env.close()


@dataclass
class Peer:
    """A child OS process taking part in a test (a node under test or a helper peer)."""

    process: subprocess.Popen[str]
    name: str

    @property
    def stdout(self) -> IO[str]:
        """The child's stdout pipe."""
        assert self.process.stdout is not None
        return self.process.stdout

    def wait_for_line(self, prefix: str, timeout_s: float = DEFAULT_TIMEOUT_S) -> str:
        """Read the child's stdout until a line starting with ``prefix``; return that line."""
        deadline = time.monotonic() + timeout_s
        seen: list[str] = []
        while time.monotonic() < deadline:
            if self.process.poll() is not None and not self.stdout.readable():
                break
            line = self.stdout.readline()
            if not line:
                if self.process.poll() is not None:
                    break
                time.sleep(0.01)
                continue
            seen.append(line.rstrip())
            if line.startswith(prefix):
                return line.rstrip()
        tail = "\n".join(seen[-20:])
        raise HarnessTimeoutError(
            f"{self.name}: no line starting with {prefix!r} within {timeout_s:.1f} s "
            f"(exit code {self.process.poll()}); output so far:\n{tail}"
        )

    def stop(self, timeout_s: float = 5.0) -> int:
        """Terminate (SIGTERM, then SIGKILL) and reap the child; return its exit code."""
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=timeout_s)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait(timeout=timeout_s)
        if self.process.stdout is not None:
            self.process.stdout.close()
        return self.process.returncode


@contextmanager
def peer_process(argv: Sequence[str], name: str, *, python: bool = True) -> Iterator[Peer]:
    """Start a child process (``python argv...`` by default) that is always reaped on exit."""
    command = [sys.executable, *argv] if python else list(argv)
    process = subprocess.Popen(
        command,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        env=dict(os.environ),
    )
    peer = Peer(process=process, name=name)
    try:
        yield peer
    finally:
        peer.stop()
