"""Ctrl-C and SIGTERM held back while the main thread waits on a Condition, then raised.

``scenario`` installs :func:`raise_interrupt` for SIGINT and SIGTERM; its waits on the run
monitor's Condition run inside :func:`interrupts_deferred` and poll :func:`interrupt_pending`.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

__all__ = ["interrupt_pending", "interrupts_deferred", "raise_interrupt"]


#: "deferring": the main thread is inside :func:`interrupts_deferred`; "pending": a SIGINT or
#: SIGTERM arrived meanwhile. Plain flags, no locks: a signal handler must not wait on one the
#: interrupted main thread may hold.
_SIGNALS = {"deferring": False, "pending": False}


@contextmanager
def interrupts_deferred() -> Iterator[None]:
    """Hold Ctrl-C/SIGTERM back while the main thread waits on a Condition, then raise it.

    A KeyboardInterrupt raised inside ``Condition.wait`` can land after the lock was released
    and before it is re-acquired; the ``with`` block then fails to release it ("cannot release
    un-acquired lock", exit 1 instead of 130). Inside this section the handler only sets
    a flag (the waits poll it every <= 0.1 s); the interrupt is raised once outside.
    """
    _SIGNALS["deferring"] = True
    try:
        yield
    finally:
        _SIGNALS["deferring"] = False
    if _SIGNALS["pending"]:
        _SIGNALS["pending"] = False
        raise KeyboardInterrupt


def raise_interrupt(signum: int, frame: object) -> None:
    """The signal handler: a KeyboardInterrupt now, or once the deferred section is left."""
    if _SIGNALS["deferring"]:
        _SIGNALS["pending"] = True
        return
    raise KeyboardInterrupt


def interrupt_pending() -> bool:
    """True while an interrupt that arrived in a deferred section waits to be raised."""
    return _SIGNALS["pending"]
