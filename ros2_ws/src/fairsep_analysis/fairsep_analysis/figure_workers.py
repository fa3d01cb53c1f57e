"""The report's figures drawn in worker processes started before the bag is read (ROS-free).

Drawing is most of what ``analyze`` costs beyond reading the bag: importing matplotlib
(~0.6 s) and rendering five PNGs (~1 s), all independent of each other. Each worker is forked
when ``analyze`` starts, imports matplotlib while the parent reads and analyses the bag, then
draws its share of :data:`fairsep_analysis.figures.FIGURES` from the step-aligned series the
parent sends it. A worker that cannot be started or fails leaves its figures to the parent
(drawn in-process, the same functions), so the report is the same either way.
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import traceback
from collections.abc import Sequence
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any

__all__ = ["FigureWorkers"]

#: Worker processes; figure indices are dealt to them so that their drawing times balance
#: (Fig. 5's six axes and the log-scale V figure are the costly ones).
SHARES: tuple[tuple[int, ...], ...] = ((0, 2, 3), (1, 4))


def _serve(connection: Connection) -> None:
    """A worker: import the figures (matplotlib), draw the job it is sent, answer its names."""
    try:
        from fairsep_analysis.figures import write_some_figures  # noqa: PLC0415 - the point

        job = connection.recv()
    except (EOFError, OSError, KeyboardInterrupt):
        return
    except Exception:
        connection.send(("error", traceback.format_exc(limit=3)))
        return
    if job is None:
        return
    out_dir, runs, labels, which = job
    try:
        connection.send(("ok", write_some_figures(Path(out_dir), runs, labels, which)))
    except Exception:
        connection.send(("error", traceback.format_exc(limit=3)))
    finally:
        connection.close()


class FigureWorkers:
    """Forked figure workers; :meth:`draw` hands them the series, :meth:`close` ends them."""

    def __init__(self, shares: Sequence[tuple[int, ...]] = SHARES) -> None:
        self.shares = tuple(shares)
        self._workers: list[tuple[Any, Connection] | None] = []
        if os.cpu_count() == 1 or "fork" not in multiprocessing.get_all_start_methods():
            self._workers = [None] * len(self.shares)
            return
        context = multiprocessing.get_context("fork")
        for _share in self.shares:
            try:
                parent, child = context.Pipe()
                process = context.Process(target=_serve, args=(child,), daemon=True)
                process.start()
                child.close()
                self._workers.append((process, parent))
            except OSError:
                self._workers.append(None)

    def draw(
        self, out_dir: Path, runs: Sequence[dict[str, Any]], labels: Sequence[str]
    ) -> list[str]:
        """Draw every figure (by the workers, or here for a share whose worker failed).

        Returns:
            The file names, in :data:`~fairsep_analysis.figures.FIGURES` order.
        """
        sent: list[tuple[tuple[int, ...], Connection | None]] = []
        for share, worker in zip(self.shares, self._workers, strict=True):
            connection = None
            if worker is not None:
                try:
                    worker[1].send((str(out_dir), list(runs), list(labels), share))
                    connection = worker[1]
                except (OSError, ValueError):
                    connection = None
            sent.append((share, connection))
        names: dict[int, str] = {}
        left: list[int] = []
        for share, connection in sent:
            result: Any = None
            if connection is not None:
                try:
                    result = connection.recv()
                except (EOFError, OSError):
                    result = None
            if isinstance(result, tuple) and result[0] == "ok":
                names.update(zip(share, result[1], strict=True))
            else:
                left.extend(share)
        if left:  # a worker failed: its figures here, with the same functions
            from fairsep_analysis.figures import write_some_figures  # noqa: PLC0415

            names.update(zip(left, write_some_figures(out_dir, runs, labels, left), strict=True))
        self.close()
        return [names[index] for index in sorted(names)]

    def close(self) -> None:
        """End the workers (those still waiting for a job are told to stop)."""
        for worker in self._workers:
            if worker is None:
                continue
            process, connection = worker
            with contextlib.suppress(OSError, ValueError):
                connection.send(None)
            connection.close()
            process.join(timeout=5.0)
            if process.is_alive():
                process.kill()
                process.join()
        self._workers = [None] * len(self.shares)
