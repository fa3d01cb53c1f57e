"""Read a recorded fairsep flight (rosbag2 + MCAP) into arrays, and summarise it.

ROS-free: the bag is read with rosbags' ``AnyReader``, which decodes the fairsep types from the
message definitions stored in the bag itself, so no colcon build is needed to analyse a flight.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray
from rosbags.highlevel import AnyReader, AnyReaderError

from fairsep_control.core.errors import FairsepControlError

STATE_TYPE = "fairsep_msgs/msg/VehicleState"
COMMAND_TYPE = "fairsep_msgs/msg/ElevatorCommand"
DISTURBANCE_TYPE = "fairsep_msgs/msg/AeroDisturbance"
SEPARATION_TYPE = "fairsep_msgs/msg/SeparationEvent"
STATUS_TYPE = "fairsep_msgs/msg/ControllerStatus"
GAIN_SET_TYPE = "fairsep_msgs/msg/GainSet"

FloatArray = NDArray[np.float64]


class FlightLogError(FairsepControlError):
    """A bag that cannot be read as a fairsep flight (missing, damaged, wrong topics)."""


def _stamp(header: Any) -> float:
    return float(header.stamp.sec) + 1e-9 * float(header.stamp.nanosec)


@dataclass
class FlightLog:
    """A flight as arrays (SI units, radians), one row per message, in recorded order."""

    bag_dir: Path
    state_t_s: FloatArray
    state_step: NDArray[np.int64]
    omega_z_rad_s: FloatArray
    alpha_rad: FloatArray
    delta_e_rad: FloatArray
    configuration: NDArray[np.int64]
    command_t_s: FloatArray
    command_step: NDArray[np.int64]
    command_delta_e_rad: FloatArray
    command_unsaturated_rad: FloatArray
    command_mode: NDArray[np.int64]
    command_hold: NDArray[np.bool_]
    disturbance_t_s: FloatArray
    delta_c_mz: FloatArray
    moment_z_nm: FloatArray
    bolt_torque_nm: FloatArray
    separation_events: list[tuple[int, float]] = field(default_factory=list)
    gain_sets: list[Any] = field(default_factory=list)
    last_status: Any = None
    message_counts: dict[str, int] = field(default_factory=dict)

    @property
    def switch_time_s(self) -> float:
        """Stamp of the first state answered in a mode other than the first one (nan if none)."""
        changed = np.nonzero(self.command_mode != self.command_mode[0])[0]
        return (
            float(self.command_t_s[changed[0]])
            if self.command_mode.size and changed.size
            else math.nan
        )

    def event_time_s(self, phase: int) -> float:
        """Stamp of the first separation event of ``phase`` (nan if none was recorded)."""
        times = [t for p, t in self.separation_events if p == phase]
        return min(times) if times else math.nan


def read_flight(bag_dir: Path | str) -> FlightLog:
    """Read a fairsep bag directory.

    Raises:
        FlightLogError: the path is missing, is not a rosbag2 bag, or lacks the state topic.
    """
    path = Path(bag_dir)
    if not path.exists():
        raise FlightLogError(f"{path}: no such bag directory")
    columns: dict[str, list[Any]] = {}

    def push(name: str, value: Any) -> None:
        columns.setdefault(name, []).append(value)

    log_events: list[tuple[int, float]] = []
    gain_sets: list[Any] = []
    last_status: Any = None
    counts: dict[str, int] = {}
    try:
        with AnyReader([path]) as reader:
            types = {c.msgtype for c in reader.connections}
            if STATE_TYPE not in types:
                raise FlightLogError(f"{path}: bag has no {STATE_TYPE} topic")
            for connection, _timestamp, raw in reader.messages():
                counts[connection.topic] = counts.get(connection.topic, 0) + 1
                kind = connection.msgtype
                if kind not in (
                    STATE_TYPE,
                    COMMAND_TYPE,
                    DISTURBANCE_TYPE,
                    SEPARATION_TYPE,
                    STATUS_TYPE,
                    GAIN_SET_TYPE,
                ):
                    continue
                msg: Any = reader.deserialize(raw, kind)
                if kind == STATE_TYPE:
                    push("state_t_s", _stamp(msg.header))
                    push("state_step", msg.step)
                    push("omega_z_rad_s", msg.omega_z)
                    push("alpha_rad", msg.alpha)
                    push("delta_e_rad", msg.delta_e)
                    push("configuration", msg.configuration)
                elif kind == COMMAND_TYPE:
                    push("command_t_s", _stamp(msg.header))
                    push("command_step", msg.step)
                    push("command_delta_e_rad", msg.delta_e)
                    push("command_unsaturated_rad", msg.delta_e_unsaturated)
                    push("command_mode", msg.mode)
                    push("command_hold", msg.hold)
                elif kind == DISTURBANCE_TYPE:
                    push("disturbance_t_s", _stamp(msg.header))
                    push("delta_c_mz", msg.delta_c_mz)
                    push("moment_z_nm", msg.moment_z)
                    push("bolt_torque_nm", msg.bolt_torque)
                elif kind == SEPARATION_TYPE:
                    log_events.append((int(msg.phase), _stamp(msg.header)))
                elif kind == STATUS_TYPE:
                    last_status = msg
                else:
                    gain_sets.append(msg)
    except AnyReaderError as error:
        raise FlightLogError(f"{path}: cannot read bag: {error}") from None

    def floats(name: str) -> FloatArray:
        return np.asarray(columns.get(name, []), dtype=np.float64)

    def ints(name: str) -> NDArray[np.int64]:
        return np.asarray(columns.get(name, []), dtype=np.int64)

    return FlightLog(
        bag_dir=path,
        state_t_s=floats("state_t_s"),
        state_step=ints("state_step"),
        omega_z_rad_s=floats("omega_z_rad_s"),
        alpha_rad=floats("alpha_rad"),
        delta_e_rad=floats("delta_e_rad"),
        configuration=ints("configuration"),
        command_t_s=floats("command_t_s"),
        command_step=ints("command_step"),
        command_delta_e_rad=floats("command_delta_e_rad"),
        command_unsaturated_rad=floats("command_unsaturated_rad"),
        command_mode=ints("command_mode"),
        command_hold=np.asarray(columns.get("command_hold", []), dtype=bool),
        disturbance_t_s=floats("disturbance_t_s"),
        delta_c_mz=floats("delta_c_mz"),
        moment_z_nm=floats("moment_z_nm"),
        bolt_torque_nm=floats("bolt_torque_nm"),
        separation_events=sorted(set(log_events), key=lambda e: (e[1], e[0])),
        gain_sets=gain_sets,
        last_status=last_status,
        message_counts=counts,
    )


def _peak(values: FloatArray, mask: NDArray[np.bool_]) -> float:
    selected = values[mask] if values.size == mask.size else np.empty(0)
    return float(np.max(np.abs(selected))) if selected.size else math.nan


def summarise(log: FlightLog) -> dict[str, Any]:
    """Peaks before/after the switch, switch time, steps and late/missed counts (SI units).

    Returns:
        A JSON-ready mapping; keys carry their units.
    """
    switch_s = log.switch_time_s
    t = log.state_t_s
    before = t < switch_s if math.isfinite(switch_s) else np.ones(t.size, dtype=bool)
    after = ~before
    status = log.last_status
    summary: dict[str, Any] = {
        "states": int(t.size),
        "commands": int(log.command_t_s.size),
        "last_step": int(log.state_step[-1]) if log.state_step.size else -1,
        "duration_s": float(t[-1] - t[0]) if t.size else 0.0,
        "switch_time_s": switch_s,
        "bolt_fired_time_s": log.event_time_s(1),
        "holds": int(np.count_nonzero(log.command_hold)),
        "late_steps": int(status.late_steps) if status is not None else None,
        "missed_steps": int(status.missed_steps) if status is not None else None,
        "rejected_states": int(status.rejected_states) if status is not None else None,
        "gain_set_id": log.gain_sets[-1].id if log.gain_sets else None,
    }
    for label, mask in (("before_switch", before), ("after_switch", after)):
        summary[label] = {
            "peak_abs_omega_z_rad_s": _peak(log.omega_z_rad_s, mask),
            "peak_abs_alpha_rad": _peak(log.alpha_rad, mask),
            "peak_abs_delta_e_rad": _peak(log.delta_e_rad, mask),
        }
    return summary


def format_summary(summary: dict[str, Any]) -> str:
    """A short human-readable rendering of :func:`summarise` (degrees for angles)."""
    lines = [
        f"states {summary['states']}, commands {summary['commands']},"
        f" duration {summary['duration_s']:.3f} s",
        f"separation t0 (BOLT_FIRED) at {summary['bolt_fired_time_s']:.4f} s;"
        f" gains switched at {summary['switch_time_s']:.4f} s",
        f"late steps {summary['late_steps']}, missed steps {summary['missed_steps']},"
        f" rejected states {summary['rejected_states']}, hold commands {summary['holds']}",
    ]
    for label in ("before_switch", "after_switch"):
        peaks = summary[label]
        lines.append(
            f"{label.replace('_', ' '):>13}: |omega_z| <= "
            f"{math.degrees(peaks['peak_abs_omega_z_rad_s']):.3f} deg/s, |alpha| <= "
            f"{math.degrees(peaks['peak_abs_alpha_rad']):.3f} deg, |delta_e| <= "
            f"{math.degrees(peaks['peak_abs_delta_e_rad']):.3f} deg"
        )
    return "\n".join(lines)
