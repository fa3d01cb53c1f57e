"""State->command latency of a recorded flight, from the publish stamps the bag stores.

Every message the recorder writes carries ``publish_time``: the publisher's source time stamp
(system clock, the same clock for every process on the machine). Per step k the latency is the
publish time of the (first) ElevatorCommand of step k minus that of the VehicleState of step k:
from the simulator writing the state to the controller writing its answer (delivery to the
controller, its take, the law, building and writing the command). The command's way back to the
simulator is not in the bag; the simulator measures that round trip itself (its run status).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Literal

import numpy as np
import numpy.typing as npt
from mcap.records import Channel, Message

from fairsep_common.bag.metadata import find_mcap_file
from fairsep_common.bag.recovery import SalvageStream

STATE_TOPIC = "/fairsep/state"
COMMAND_TOPIC = "/fairsep/elevator_cmd"


def header_step(cdr: bytes) -> int:
    """The ``step`` (uint64) right after a std_msgs/Header in a serialized message.

    VehicleState and ElevatorCommand both start ``Header header`` (stamp: int32 + uint32,
    frame_id: string) then ``uint64 step``; CDR aligns the uint64 to 8 bytes from the payload
    start (after the 4-byte encapsulation header). Byte order from the encapsulation header.
    """
    order: Literal["little", "big"] = "little" if cdr[1] & 1 else "big"
    offset = 4 + 8
    length = int.from_bytes(cdr[offset : offset + 4], order)
    offset += 4 + length
    offset += -(offset - 4) % 8
    return int.from_bytes(cdr[offset : offset + 8], order)


def publish_times(bag_dir: Path | str) -> dict[str, dict[int, int]]:
    """{topic: {step: publish time [ns] of its first message}} for state and command.

    Reads the .mcap record by record (:class:`~fairsep_common.bag.recovery.SalvageStream`: no
    index or footer needed), so an unfinished or truncated bag gives what it holds.

    Raises:
        BagError: no readable MCAP file in ``bag_dir``.
    """
    mcap_path = find_mcap_file(Path(bag_dir))
    found: dict[str, dict[int, int]] = {STATE_TOPIC: {}, COMMAND_TOPIC: {}}
    topics: dict[int, str] = {}  # channel id -> topic
    for record in SalvageStream(mcap_path):
        if isinstance(record, Message):
            by_step = found.get(topics.get(record.channel_id, ""))
            if by_step is not None:
                by_step.setdefault(header_step(record.data), int(record.publish_time))
        elif isinstance(record, Channel):
            topics[record.id] = record.topic
    return found


def latency_summary(
    state_steps: npt.ArrayLike,
    state_publish_ns: npt.ArrayLike,
    command_steps: npt.ArrayLike,
    command_publish_ns: npt.ArrayLike,
) -> dict[str, Any]:
    """p50/p99/max of the state->command latency [ms] from per-message steps and publish times.

    The first message of each step counts (in the order given: recorded order). JSON-ready;
    ``steps`` is how many steps were measured (NaN figures when none).
    """
    nan = math.nan

    def first_of_step(steps: npt.ArrayLike, times: npt.ArrayLike) -> tuple[Any, Any]:
        step_array = np.asarray(steps, dtype=np.int64)
        unique, first = np.unique(step_array, return_index=True)
        return unique, np.asarray(times, dtype=np.int64)[first]

    state_step, state_ns = first_of_step(state_steps, state_publish_ns)
    command_step, command_ns = first_of_step(command_steps, command_publish_ns)
    _, state_at, command_at = np.intersect1d(
        state_step, command_step, assume_unique=True, return_indices=True
    )
    latency_ms = (command_ns[command_at] - state_ns[state_at]).astype(np.float64) * 1e-6
    if not latency_ms.size:
        return {"steps": 0, "p50_ms": nan, "p99_ms": nan, "max_ms": nan}
    return {
        "steps": int(latency_ms.size),
        "p50_ms": float(np.percentile(latency_ms, 50)),
        "p99_ms": float(np.percentile(latency_ms, 99)),
        "max_ms": float(latency_ms.max()),
        "definition": "publish time of step k's command minus that of step k's state (bag)",
    }


def state_command_latency(bag_dir: Path | str) -> dict[str, Any]:
    """p50/p99/max of the state->command latency [ms] over the steps with both messages.

    Returns a JSON-ready mapping (``steps``: how many steps were measured; NaN figures when
    none, or when the bag cannot be read: ``error`` says why).
    """
    nan = math.nan
    try:
        times = publish_times(bag_dir)
    except Exception as error:  # auxiliary figures: never a reason to fail an analysis
        reason = f"{type(error).__name__}: {error}"
        return {"steps": 0, "p50_ms": nan, "p99_ms": nan, "max_ms": nan, "error": reason}
    states, commands = times[STATE_TOPIC], times[COMMAND_TOPIC]
    return latency_summary(
        list(states), list(states.values()), list(commands), list(commands.values())
    )
