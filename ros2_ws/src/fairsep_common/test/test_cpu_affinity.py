"""Pinning a node's threads (``cpu_affinity``): checked against the CPUs the process may use,
applied to every thread present and inherited by the threads started later."""

from __future__ import annotations

import contextlib
import os
import threading
from collections.abc import Iterator

import pytest

from fairsep_common.ros.executors import check_cpu_affinity, pin_threads
from fairsep_common.ros.parameters import ParameterError


def _allowed_cpus(thread: int) -> set[int]:
    """The CPUs the kernel lets ``thread`` run on (its Cpus_allowed_list)."""
    with open(f"/proc/self/task/{thread}/status", encoding="ascii") as status:
        for line in status:
            if line.startswith("Cpus_allowed_list:"):
                cpus: set[int] = set()
                for part in line.split(":", 1)[1].strip().split(","):
                    low, _, high = part.partition("-")
                    cpus.update(range(int(low), int(high or low) + 1))
                return cpus
    raise AssertionError("no Cpus_allowed_list")


@pytest.fixture
def restored_affinity() -> Iterator[set[int]]:
    """This process's CPUs; every thread gets them back after the test."""
    before = os.sched_getaffinity(0)
    yield before
    for name in os.listdir("/proc/self/task"):
        with contextlib.suppress(ProcessLookupError):  # a thread that ended meanwhile
            os.sched_setaffinity(int(name), before)


def test_an_empty_list_pins_nothing() -> None:
    assert check_cpu_affinity([]) == ()
    assert pin_threads(()) == "CPU affinity: not pinned"


def test_a_cpu_the_process_may_not_use_is_refused_by_name(restored_affinity: set[int]) -> None:
    absent = max(restored_affinity) + 1
    with pytest.raises(ParameterError, match=rf"'cpu_affinity': CPU {absent} not available"):
        check_cpu_affinity([min(restored_affinity), absent])
    assert check_cpu_affinity([min(restored_affinity)] * 2) == (min(restored_affinity),)


def test_every_thread_present_and_every_later_one_runs_on_the_cpus_given(
    restored_affinity: set[int],
) -> None:
    cpu = min(restored_affinity)
    started = threading.Event()
    release = threading.Event()
    ids: list[int] = []

    def worker() -> None:
        ids.append(threading.get_native_id())
        started.set()
        release.wait(10.0)

    before = threading.Thread(target=worker)
    before.start()
    assert started.wait(10.0)
    started.clear()
    message = pin_threads(check_cpu_affinity([cpu]))
    after = threading.Thread(target=worker)
    after.start()
    assert started.wait(10.0)
    try:
        assert message.startswith("CPU affinity:") and f"pinned to CPU {cpu}" in message
        for thread in (threading.get_native_id(), *ids):
            assert _allowed_cpus(thread) == {cpu}
    finally:
        release.set()
        before.join()
        after.join()
