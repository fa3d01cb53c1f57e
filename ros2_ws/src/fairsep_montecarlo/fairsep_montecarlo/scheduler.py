"""A ``--scheduler`` address judged before a campaign starts: its form, then a TCP connection.

Dask's own client answers a malformed address with a ``ValueError`` traceback and an unreachable
one with an ``OSError`` after its connect timeout. Both end here in one line: a malformed
address is bad input (exit 2), an unreachable scheduler is the surroundings (exit 3,
:mod:`fairsep_common.exit_codes`).
"""

from __future__ import annotations

import socket
from urllib.parse import urlsplit

from fairsep_common.bounded import quote
from fairsep_common.errors import FairsepError

__all__ = ["CONNECT_TIMEOUT_S", "SchedulerError", "SchedulerUnreachableError", "check_scheduler"]

#: How long a TCP connection to the scheduler may take before it is judged unreachable [s].
CONNECT_TIMEOUT_S = 5.0


class SchedulerError(FairsepError):
    """A ``--scheduler`` address that is not ``tcp://host:port``."""


class SchedulerUnreachableError(FairsepError):
    """A well-formed ``--scheduler`` address where nothing accepts a connection."""


def check_scheduler(address: str, timeout_s: float = CONNECT_TIMEOUT_S) -> tuple[str, int]:
    """(host, port) of a ``tcp://host:port`` scheduler that accepts a TCP connection.

    Raises:
        SchedulerError: not of the form ``tcp://host:port`` (port 1..65535).
        SchedulerUnreachableError: no connection within ``timeout_s``.
    """
    form = f"--scheduler {quote(address)}: expected tcp://host:port"
    try:
        parts = urlsplit(address)
        port = parts.port
    except ValueError:
        raise SchedulerError(form) from None
    if parts.scheme != "tcp" or not parts.hostname or port is None or not 1 <= port <= 65535:
        raise SchedulerError(form)
    if parts.path not in ("", "/") or parts.query or parts.fragment:
        raise SchedulerError(form)
    try:
        with socket.create_connection((parts.hostname, port), timeout=timeout_s):
            pass
    except OSError as error:
        reason = error.strerror or type(error).__name__
        raise SchedulerUnreachableError(
            f"--scheduler {address}: no scheduler reachable ({reason})"
        ) from None
    return parts.hostname, port
