"""The node processes of a run: found through the ament index and started as ``ros2 run`` does.

Each process gets its parameters as ``--ros-args -p name:=value`` (or a params file), its output
in ``logs/<name>.log``, its own session (an interrupt is forwarded deliberately, in order), and
is stopped with SIGINT first, so that a node shuts down cleanly (the recorder closes its bag).
"""

from __future__ import annotations

import os
import signal
import subprocess
from dataclasses import dataclass
from pathlib import Path
from typing import IO

from ament_index_python.packages import PackageNotFoundError, get_package_prefix

__all__ = [
    "Child",
    "ScenarioRunError",
    "executable",
    "log_tail",
    "ros_args",
    "start",
    "stop",
]


class ScenarioRunError(RuntimeError):
    """A process of the run failed or the run could not be set up."""


def executable(package: str, name: str) -> Path:
    """Locate ``lib/<package>/<name>`` through the ament index, as ``ros2 run`` does."""
    try:
        prefix = Path(get_package_prefix(package))
    except PackageNotFoundError:
        raise ScenarioRunError(
            f"package {package!r} is not in the ament index (AMENT_PREFIX_PATH); source"
            " ros2_ws/install/setup.bash or run 'make setup'"
        ) from None
    path = prefix / "lib" / package / name
    if not os.access(path, os.X_OK):
        raise ScenarioRunError(f"{path}: executable {name!r} of {package!r} not found")
    return path


def ros_args(node_params: dict[str, object]) -> list[str]:
    """``--ros-args -p name:=value ...`` for the given parameters (YAML-typed values)."""
    args = ["--ros-args"]
    for name, value in node_params.items():
        if isinstance(value, bool):
            text = "true" if value else "false"
        elif isinstance(value, list | tuple) and value and all(isinstance(v, str) for v in value):
            text = "[" + ",".join("'" + v.replace("'", "''") + "'" for v in value) + "]"
        elif (
            isinstance(value, list | tuple)
            and value
            and all(isinstance(v, int) and not isinstance(v, bool) for v in value)
        ):  # an integer array (cpu_affinity:=[0])
            text = "[" + ",".join(str(v) for v in value) + "]"
        elif isinstance(value, list | tuple):  # a double array, even where a value is whole
            text = "[" + ",".join(repr(float(v)) for v in value) + "]"
        elif isinstance(value, float | int):
            text = repr(value)
        else:  # a YAML single-quoted string: empty strings and 'true'/'1' stay strings
            text = "'" + str(value).replace("'", "''") + "'"
        args += ["-p", f"{name}:={text}"]
    return args


@dataclass
class Child:
    """A running node process and where its output goes."""

    name: str
    process: subprocess.Popen[bytes]
    log: IO[bytes]
    log_path: Path


def start(name: str, argv: list[str], log_dir: Path) -> Child:
    """Start a node process; its output goes to ``log_dir/<name>.log``."""
    log_path = log_dir / f"{name}.log"
    log = log_path.open("wb")
    process = subprocess.Popen(
        argv,
        stdout=log,
        stderr=subprocess.STDOUT,
        start_new_session=True,  # our Ctrl-C is forwarded deliberately, in order
    )
    return Child(name, process, log, log_path)


def stop(child: Child, timeout_s: float = 20.0) -> int:
    """SIGINT (clean shutdown), then SIGTERM, then SIGKILL; return the exit code."""
    for sig, wait_s in ((signal.SIGINT, timeout_s), (signal.SIGTERM, 5.0), (signal.SIGKILL, 5.0)):
        if child.process.poll() is not None:
            break
        child.process.send_signal(sig)
        try:
            child.process.wait(timeout=wait_s)
        except subprocess.TimeoutExpired:
            continue
    code = child.process.wait()
    child.log.close()
    return code


def log_tail(child: Child, lines: int = 5) -> str:
    """The last lines of a child's log (to show a person why it failed)."""
    text = child.log_path.read_text(encoding="utf-8", errors="replace").splitlines()
    return "\n".join(f"  {line}" for line in text[-lines:])
