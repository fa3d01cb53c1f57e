"""Deterministic, fully populated sample messages for round-trip tests.

Every field of every fairsep message gets a distinct non-default value derived from the field's
position, so a field dropped or mixed up anywhere on the way shows up as an inequality. New fields
are covered automatically (values are generated from the type's own introspection).
"""

from __future__ import annotations

from typing import Any

from builtin_interfaces.msg import Time
from std_msgs.msg import Header

from fairsep_msgs.msg import (
    AeroDisturbance,
    ControllerStatus,
    ElevatorCommand,
    GainSet,
    RecordBatch,
    SeparationEvent,
    VehicleState,
)

ALL_MESSAGE_TYPES: tuple[type[Any], ...] = (
    VehicleState,
    AeroDisturbance,
    SeparationEvent,
    ElevatorCommand,
    ControllerStatus,
    GainSet,
    RecordBatch,
)


def _value(type_name: str, seed: int) -> Any:
    if type_name.startswith("sequence<"):
        inner = type_name[len("sequence<") : -1]
        if inner == "boolean":
            return [True, seed % 2 == 0, False]
        return [_value(inner, seed * 10 + k) for k in range(3)]
    if type_name in ("double", "float"):
        return seed + 0.125 * (seed % 7) + 1e-9 * seed
    if type_name == "boolean":
        return True  # the only non-default value
    if type_name.startswith("uint") or type_name.startswith("int") or type_name in ("octet",):
        return 1 + seed % 200
    if type_name == "string":
        return f"value-{seed}-\u00e9"
    if type_name == "std_msgs/Header":
        return Header(stamp=Time(sec=1000 + seed, nanosec=1 + seed * 1000), frame_id=f"f{seed}")
    if type_name == "builtin_interfaces/Time":
        return Time(sec=2000 + seed, nanosec=7 + seed)
    raise ValueError(f"no sample value for field type {type_name!r}")


def sample(message_type: type[Any], salt: int = 0) -> Any:
    """A message of ``message_type`` with every field set to a distinct non-default value."""
    message = message_type()
    for index, (name, type_name) in enumerate(message_type.get_fields_and_field_types().items()):
        setattr(message, name, _value(type_name, 1 + index + 100 * salt))
    return message
