"""How fairsep's nodes wait: a take-based hot loop beside the classic executor.

The per-step path of the simulator (the command) and of the controller (the state) does not go
through an executor. :class:`HotLoop` waits in one wait set, created once, that holds only the
subscriptions the step waits for; when it wakes it takes the pending messages of those
subscriptions, at most TAKES_PER_SUBSCRIPTION of each (``take_message``: message + MessageInfo,
one C call), and hands each to the subscription's own callback, with or without the
MessageInfo exactly as rclpy's executor would.
Everything else of the node (parameter services, timers, the /clock subscription of its time
source, QoS-event handlers, the subscriptions of the hot loop too) is served by the classic
``SingleThreadedExecutor`` in :meth:`HotLoop.housekeeping`, a non-blocking ``spin_once`` at a
low rate (every ``housekeeping_period_s`` of wall time, 50 Hz by default).

Why not an executor per step: ``SingleThreadedExecutor.spin_once`` rebuilds its wait set from
every entity of the node on every call (six parameter services, the time source's /clock
subscription, an event handler per endpoint), about a fifth of each process's loop in
bench/profile_step.py; a node on sim time is also woken by every /clock message. rclpy's
experimental ``EventsExecutor`` was tried and rejected (docs/ros.md, "Executor").

Integrity guards belong at the top of the subscription callbacks: both paths (hot loop and
executor) call those callbacks, with the MessageInfo when the callback takes a second argument.
"""

from __future__ import annotations

import os
import threading
import time
from collections.abc import Sequence
from typing import Any

from rclpy.executors import Executor, ShutdownException, SingleThreadedExecutor, TimeoutException
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.subscription import Subscription

from fairsep_common.ros.parameters import ParameterError, declare, descriptor

#: Wall time between two housekeeping spins (services, timers, /clock, events) [s].
HOUSEKEEPING_PERIOD_S = 0.02
#: Most callbacks one housekeeping round runs (``spin_once`` runs one per call).
HOUSEKEEPING_CALLBACKS = 8
#: Most messages one :meth:`HotLoop.take_pending` takes from each subscription: a flood on one
#: of them (forged separation events, served before the state) cannot starve the others, nor
#: the housekeeping, however fast it comes.
TAKES_PER_SUBSCRIPTION = 100


def make_executor() -> Executor:
    """The executor every fairsep node spins in (for everything off the hot path)."""
    return SingleThreadedExecutor()


class HotLoop:
    """Wait for a few subscriptions only; serve the rest of the node at a low rate.

    Args:
        node: the node whose subscriptions are waited for.
        executor: the executor the node was added to (serves everything else).
        housekeeping_period_s: wall time between two housekeeping spins.
    """

    def __init__(
        self,
        node: Node,
        executor: Executor,
        housekeeping_period_s: float = HOUSEKEEPING_PERIOD_S,
    ) -> None:
        self.node = node
        self.executor = executor
        self.housekeeping_period_s = housekeeping_period_s
        self._wait_sets: dict[int, Any] = {}
        self._next_housekeeping = 0.0
        #: Wall time (monotonic) of the last housekeeping spin.
        self.last_housekeeping = time.monotonic()
        #: Wake-ups of :meth:`wait` and messages it dispatched (bench/profile_step.py reads them).
        self.wakeups = 0
        self.dispatched = 0

    def _wait_set(self, count: int) -> Any:
        wait_set = self._wait_sets.get(count)
        if wait_set is None:
            context = self.node.context.handle
            if context is None:
                raise RuntimeError("the node's context is not initialised")
            with context:
                wait_set = _rclpy.WaitSet(count, 0, 0, 0, 0, 0, context)
            self._wait_sets[count] = wait_set
        return wait_set

    def wait(self, subscriptions: Sequence[Subscription[Any]], timeout_s: float) -> int:
        """Wait up to ``timeout_s`` for a message on ``subscriptions``; dispatch the pending
        ones (:meth:`take_pending`).

        Subscriptions are served in the order given (e.g. separation before state). Returns
        the number of messages dispatched (0 on a timeout).
        """
        dispatched = self.take_pending(subscriptions)
        if dispatched:
            return dispatched
        wait_set = self._wait_set(len(subscriptions))
        wait_set.clear_entities()
        handles = [subscription.handle for subscription in subscriptions]
        for handle in handles:
            handle.__enter__()
        try:
            for handle in handles:
                wait_set.add_subscription(handle)
            wait_set.wait(max(int(timeout_s * 1e9), 0))
        finally:
            for handle in handles:
                handle.__exit__(None, None, None)
        self.wakeups += 1
        return self.take_pending(subscriptions)

    def take_pending(self, subscriptions: Sequence[Subscription[Any]]) -> int:
        """Take the pending messages of ``subscriptions`` (at most TAKES_PER_SUBSCRIPTION of
        each, in the order given) and run their callbacks; the count."""
        dispatched = 0
        for subscription in subscriptions:
            with_info = subscription._callback_type is Subscription.CallbackType.WithMessageInfo
            callback: Any = subscription.callback
            for _ in range(TAKES_PER_SUBSCRIPTION):
                with subscription.handle:
                    # None when nothing is pending (the stub's return type omits it)
                    taken: tuple[Any, Any] | None = subscription.handle.take_message(
                        subscription.msg_type, subscription.raw
                    )
                if taken is None:
                    break
                dispatched += 1
                if with_info:
                    callback(*taken)
                else:
                    callback(taken[0])
        self.dispatched += dispatched
        return dispatched

    def housekeeping_due(self) -> bool:
        """True when the next housekeeping spin is due (wall time)."""
        return time.monotonic() >= self._next_housekeeping

    def housekeeping(self, force: bool = False) -> int:
        """Serve the node's other entities without blocking (once per period, or now if forced).

        Runs every callback that is ready at this moment (at most HOUSEKEEPING_CALLBACKS);
        returns how many ran.
        """
        now = time.monotonic()
        if not force and now < self._next_housekeeping:
            return 0
        self._next_housekeeping = now + self.housekeeping_period_s
        self.last_housekeeping = now
        ran = 0
        while ran < HOUSEKEEPING_CALLBACKS:
            try:
                handler, _entity, _node = self.executor.wait_for_ready_callbacks(timeout_sec=0.0)
            except (TimeoutException, ShutdownException):
                break
            handler()
            exception = handler.exception()
            if exception is not None:
                raise exception
            ran += 1
        return ran

    def seconds_to_housekeeping(self) -> float:
        """Wall time until the next housekeeping spin is due [s] (>= 0)."""
        return max(self._next_housekeeping - time.monotonic(), 0.0)


def _thread_ids() -> list[int]:
    """The kernel ids of this process's threads ([0], the calling thread, without /proc)."""
    try:
        return [int(name) for name in os.listdir("/proc/self/task")]
    except OSError:
        return [0]


def request_realtime_priority(priority: int) -> str:
    """Put every thread of this process under SCHED_FIFO at ``priority`` (1..99); 0 = no change.

    For ``--mode realtime``: on a loaded machine a control loop at normal (CFS) priority waits
    for a CPU behind every other runnable task, and its 1 ms deadline is missed; real-time
    stacks on Linux (ros2_control, PX4) run their loop threads under SCHED_FIFO for this reason.
    Applied to every thread present (the middleware's receive threads deliver the messages);
    threads created later inherit it. The kernel's RT throttling (``sched_rt_runtime_us``, 95 %
    by default) still leaves the machine to other tasks. Never used in lockstep, whose loop never
    sleeps. Returns what was done, for the log (a refusal, e.g. no CAP_SYS_NICE, is not fatal).
    """
    if priority <= 0:
        return "normal scheduling"
    if not hasattr(os, "sched_setscheduler"):
        return "SCHED_FIFO not available on this platform; normal scheduling"
    threads = _thread_ids()
    main = threading.get_native_id()
    loop_priority = max(priority - 1, 1)
    try:
        for thread in threads:
            # The middleware's threads one above the loop thread: a busy loop thread never
            # keeps them (and the messages they deliver) from running on its core.
            chosen = loop_priority if thread == main else priority
            os.sched_setscheduler(thread, os.SCHED_FIFO, os.sched_param(chosen))
    except OSError as error:
        return f"SCHED_FIFO {priority} refused ({error.strerror}); normal scheduling"
    return (
        f"SCHED_FIFO: loop thread priority {loop_priority}, {len(threads) - 1} middleware"
        f" thread(s) {priority}"
    )


#: The ``cpu_affinity`` parameter of the loop's nodes (simulator, controller).
CPU_AFFINITY = descriptor(
    "CPUs every thread of the node runs on, e.g. [0]; empty = not pinned. scenario pins the"
    " simulator and the controller of the processes layout to a CPU each (--cpu-affinity)"
)


def declare_cpu_affinity(node: Node) -> tuple[int, ...]:
    """Declare ``cpu_affinity`` on ``node``; its CPUs, checked (:func:`check_cpu_affinity`).

    Raises:
        ParameterError: not an integer list, or a CPU this process may not run on.
    """
    return check_cpu_affinity(
        declare(node, "cpu_affinity", Parameter.Type.INTEGER_ARRAY, CPU_AFFINITY) or ()
    )


def check_cpu_affinity(cpus: Sequence[int], name: str = "cpu_affinity") -> tuple[int, ...]:
    """The CPUs of parameter ``name``, checked: each one available to this process; () = none.

    Raises:
        ParameterError: a CPU this process may not run on (the message names it and the CPUs
            allowed), or pinning is not available on this platform.
    """
    wanted = tuple(sorted({int(cpu) for cpu in cpus}))
    if not wanted:
        return ()
    if not hasattr(os, "sched_getaffinity"):
        raise ParameterError(f"parameter {name!r}: CPU affinity is not available on this platform")
    allowed = os.sched_getaffinity(0)
    missing = [cpu for cpu in wanted if cpu not in allowed]
    if missing:
        raise ParameterError(
            f"parameter {name!r}: CPU {', '.join(map(str, missing))} not available to this"
            f" process (allowed: {', '.join(map(str, sorted(allowed)))})"
        )
    return wanted


def pin_threads(cpus: Sequence[int]) -> str:
    """Pin every thread of this process to ``cpus`` (threads started later inherit it); () = no
    change. Returns what was done, for the log.

    For the lockstep loop of the processes layout, simulator and controller each on a CPU of
    their own: unpinned, the scheduler moves the loop's threads (and the middleware's) between
    the CPUs as other processes wake, a recorder among them (docs/ros.md, "CPU affinity").
    ``cpus`` must have passed :func:`check_cpu_affinity`.
    """
    if not cpus:
        return "CPU affinity: not pinned"
    threads = _thread_ids()
    pinned = 0
    for thread in threads:
        try:
            os.sched_setaffinity(thread, set(cpus))
        except ProcessLookupError:  # the thread ended meanwhile
            continue
        pinned += 1
    return f"CPU affinity: {pinned} thread(s) pinned to CPU {', '.join(map(str, cpus))}"
