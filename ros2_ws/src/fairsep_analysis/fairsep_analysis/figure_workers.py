"""The report's figures drawn by a worker process started before the bag is read (ROS-free).

Drawing is most of what ``analyze`` costs beyond reading the bag: importing matplotlib
(~0.6 s) and rendering five PNGs (~1.5 s), all independent of each other. The worker is forked
when ``analyze`` starts and imports matplotlib while the parent reads and analyses the bag;
given the step-aligned series it forks once more (the copy shares the imported modules) and the
two processes draw their shares of :data:`fairsep_analysis.figures.FIGURES` side by side. If the
worker cannot be started or fails, the parent draws what is missing itself (the same
functions), so the report is the same either way.
"""

from __future__ import annotations

import contextlib
import json
import multiprocessing
import os
import traceback
from collections.abc import Sequence
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any

__all__ = ["SHARES", "FigureWorkers"]

#: Figure indices per drawing process, balanced by their measured drawing times (Fig. 5's five
#: axes alone take as long as the three single-axes figures).
SHARES: tuple[tuple[int, ...], ...] = ((0, 2), (1, 3, 4))


def _draw_share(out_dir: str, runs: Any, labels: Any, share: tuple[int, ...]) -> list[Any]:
    """["ok", names] or ["error", traceback] for one share (never raises)."""
    try:
        from fairsep_analysis.figures import write_some_figures  # noqa: PLC0415

        return ["ok", write_some_figures(Path(out_dir), runs, labels, share)]
    except Exception:
        return ["error", traceback.format_exc(limit=3)]


def _serve(connection: Connection, shares: tuple[tuple[int, ...], ...]) -> None:
    """The worker: import the figures, wait for the series, draw every share (module docstring).

    Answers {figure index: file name} for the shares drawn.
    """
    try:
        import fairsep_analysis.figures  # noqa: F401, PLC0415 - matplotlib, while the bag is read

        job = connection.recv()
    except (EOFError, OSError, KeyboardInterrupt):
        return
    except Exception:
        job = None
    if job is None:
        return
    out_dir, runs, labels = job
    read_end, write_end = os.pipe()
    helper = -1
    if len(shares) > 1:
        with contextlib.suppress(OSError):
            helper = os.fork()
    if helper == 0:  # the copy: the second share, its answer through the pipe
        os.close(read_end)
        payload = json.dumps(_draw_share(out_dir, runs, labels, shares[1])).encode()
        with os.fdopen(write_end, "wb") as stream:
            stream.write(payload)
        os._exit(0)
    os.close(write_end)
    results = [(shares[0], _draw_share(out_dir, runs, labels, shares[0]))]
    with os.fdopen(read_end, "rb") as stream:
        payload_text = stream.read() if helper > 0 else b""
    if helper > 0:
        os.waitpid(helper, 0)
        with contextlib.suppress(ValueError):
            results.append((shares[1], json.loads(payload_text)))
    remaining = shares[2:] if helper > 0 else shares[1:]  # no copy: drawn here, one by one
    results += [(share, _draw_share(out_dir, runs, labels, share)) for share in remaining]
    names: dict[int, str] = {}
    for share, (status, value) in results:
        if status == "ok":
            names.update(zip(share, value, strict=True))
    with contextlib.suppress(OSError):
        connection.send(names)
    connection.close()


class FigureWorkers:
    """The forked figure worker; :meth:`draw` hands it the series, :meth:`close` ends it."""

    def __init__(self, shares: Sequence[tuple[int, ...]] = SHARES) -> None:
        self.shares = tuple(shares)
        self._worker: tuple[Any, Connection] | None = None
        if "fork" not in multiprocessing.get_all_start_methods():
            return
        context = multiprocessing.get_context("fork")
        try:
            parent, child = context.Pipe()
            process = context.Process(target=_serve, args=(child, self.shares), daemon=True)
            process.start()
            child.close()
            self._worker = (process, parent)
        except OSError:
            self._worker = None

    def draw(
        self, out_dir: Path, runs: Sequence[dict[str, Any]], labels: Sequence[str]
    ) -> list[str]:
        """Draw every figure (by the worker; here whatever it did not draw).

        Returns:
            The file names, in :data:`~fairsep_analysis.figures.FIGURES` order.
        """
        names: dict[int, str] = {}
        if self._worker is not None:
            connection = self._worker[1]
            try:
                connection.send((str(out_dir), list(runs), list(labels)))
                answer = connection.recv()
                if isinstance(answer, dict):
                    names.update(answer)
            except (EOFError, OSError, ValueError):
                pass
        left = [index for share in self.shares for index in share if index not in names]
        if left:  # the worker failed: those figures here, with the same functions
            from fairsep_analysis.figures import write_some_figures  # noqa: PLC0415

            names.update(zip(left, write_some_figures(out_dir, runs, labels, left), strict=True))
        self.close()
        return [names[index] for index in sorted(names)]

    def close(self) -> None:
        """End the worker (told to stop if it is still waiting for the series)."""
        if self._worker is None:
            return
        process, connection = self._worker
        with contextlib.suppress(OSError, ValueError):
            connection.send(None)
        connection.close()
        process.join(timeout=5.0)
        if process.is_alive():
            process.kill()
            process.join()
        self._worker = None
