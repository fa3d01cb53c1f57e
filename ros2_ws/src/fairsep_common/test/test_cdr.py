"""The raw CDR codec against rclpy's own (de)serialiser and rosbags' independent CDR writer."""

from __future__ import annotations

from typing import Any

import pytest
from builtin_interfaces.msg import Time
from hypothesis import given, settings
from hypothesis import strategies as st
from rclpy.serialization import deserialize_message, serialize_message
from rosbags.typesys.store import Typestore
from rosgraph_msgs.msg import Clock
from std_msgs.msg import Header

from fairsep_common.bag.definitions import MessageDefinitionSource
from fairsep_common.ros.cdr import (
    ENCAPSULATION,
    CdrError,
    CdrLayoutError,
    MessageCodec,
    codec,
)
from fairsep_msgs.msg import (
    AeroDisturbance,
    ControllerStatus,
    ElevatorCommand,
    GainSet,
    SeparationEvent,
    VehicleState,
)

#: The hot path's types and their parts.
TYPES = (VehicleState, ElevatorCommand, Clock, SeparationEvent, Header, Time)

_INTEGERS = {
    "B": (0, 2**8 - 1),
    "b": (-(2**7), 2**7 - 1),
    "H": (0, 2**16 - 1),
    "h": (-(2**15), 2**15 - 1),
    "I": (0, 2**32 - 1),
    "i": (-(2**31), 2**31 - 1),
    "Q": (0, 2**64 - 1),
    "q": (-(2**63), 2**63 - 1),
}
_TEXT = st.text(
    alphabet=st.characters(blacklist_characters="\x00", blacklist_categories=["Cs"]), max_size=24
)


def _leaf_strategy(code: str) -> st.SearchStrategy[Any]:
    if code in _INTEGERS:
        low, high = _INTEGERS[code]
        return st.integers(low, high)
    if code == "d":
        return st.floats(allow_nan=False, width=64)
    if code == "f":
        return st.floats(allow_nan=False, width=32)
    if code == "?":
        return st.booleans()
    if code == "s":
        return _TEXT
    raise AssertionError(f"no strategy for {code!r}")


def values_for(message_type: Any) -> st.SearchStrategy[tuple[Any, ...]]:
    """Random leaf values of a type, in the codec's order."""
    leaves = codec(message_type)._leaves
    return st.tuples(*(_leaf_strategy(leaf.code) for leaf in leaves))


@pytest.fixture(scope="module")
def typestore() -> Typestore:
    source = MessageDefinitionSource()
    for message_type in TYPES:
        source._register(codec(message_type).type_name)
    return source.typestore


def rosbags_message(store: Typestore, type_name: str, values: list[Any]) -> Any:
    """A rosbags message of ``type_name`` taking its leaves from ``values`` (consumed)."""
    fields = {}
    for name, (kind, detail) in store.fielddefs[type_name][1]:
        if kind == 2:  # Nodetype.NAME: a nested message
            fields[name] = rosbags_message(store, str(detail), values)
        else:
            fields[name] = values.pop(0)
    return store.types[type_name](**fields)


@pytest.mark.parametrize("message_type", TYPES, ids=lambda t: t.__name__)
def test_encode_matches_rclpy_and_rosbags_and_decode_reads_rclpy(
    message_type: Any, typestore: Typestore
) -> None:
    codec_ = codec(message_type)

    @settings(max_examples=60, deadline=None)
    @given(values=values_for(message_type))
    def check(values: tuple[Any, ...]) -> None:
        encoded = codec_.encode(*values)
        assert encoded[:4] == ENCAPSULATION
        # rclpy reads exactly the values written
        message = deserialize_message(encoded, message_type)
        assert codec_.values_of(message) == values
        # byte for byte what an independent CDR writer (zero padding) produces
        reference = typestore.serialize_cdr(
            rosbags_message(typestore, codec_.type_name, list(values)), codec_.type_name
        )
        assert encoded == bytes(reference)
        # rclpy's own serialisation of that message decodes to the same values
        view = codec_.decode(serialize_message(message))
        assert isinstance(view, codec_.view_type)
        assert codec_.values_of(view) == values
        assert codec_.to_message(view) == message
        assert codec_.decode(encoded) == view

    check()


def test_view_reads_attribute_names_and_nested_messages() -> None:
    state = VehicleState()
    state.header.stamp.sec, state.header.stamp.nanosec = 12, 345_000_000
    state.header.frame_id = "body"
    state.step, state.alpha, state.configuration, state.separation_phase = 7, 0.05, 2, 3
    state_codec = codec(VehicleState)
    view = state_codec.decode(serialize_message(state))
    assert (view.header.stamp.sec, view.header.stamp.nanosec) == (12, 345_000_000)
    assert view.header.frame_id == "body"
    assert (view.step, view.alpha, view.configuration, view.separation_phase) == (7, 0.05, 2, 3)
    assert view.header == codec(Header).decode(serialize_message(state.header))
    assert state_codec.getter("header.stamp.sec", "step", "header.frame_id")(view) == (
        12,
        7,
        b"body",
    )
    with pytest.raises(AttributeError):
        view.alpha = 1.0
    with pytest.raises(CdrError, match="no leaf"):
        state_codec.getter("header.stamp")


def test_a_state_is_the_133_bytes_rclpy_writes_with_zeroed_padding() -> None:
    encoded = codec(VehicleState).encode(1, 2, "body", 3, *([0.5] * 10), 1, 0, 4, True)
    fresh = VehicleState(header=Header(frame_id="body"))
    assert len(encoded) == 133 == len(serialize_message(fresh))
    # 3 bytes of padding after "body\0" (payload 17..23), step at payload offset 24
    assert encoded[4 + 17 : 4 + 24] == bytes(7)
    assert encoded[4 + 24 : 4 + 32] == (3).to_bytes(8, "little")
    assert codec(Clock).fixed_size == 8


@pytest.mark.parametrize(
    ("message_type", "field"),
    [
        (AeroDisturbance, "uncertainty_factor"),
        (GainSet, "mode_names"),
        (ControllerStatus, "integrator_state"),
    ],
)
def test_types_without_a_fixed_layout_are_refused_naming_the_field(
    message_type: Any, field: str
) -> None:
    with pytest.raises(CdrLayoutError, match=f"field '{field}' is a sequence or array"):
        MessageCodec(message_type)


def test_bad_bytes_and_bad_values_are_refused() -> None:
    state_codec = codec(VehicleState)
    good = state_codec.encode(1, 2, "body", 3, *([0.5] * 10), 1, 0, 4, True)
    with pytest.raises(CdrError, match="not CDR little endian"):
        state_codec.decode(b"\x00\x00\x00\x00" + good[4:])
    with pytest.raises(CdrError, match="cannot be read"):
        state_codec.decode(good[:60])
    with pytest.raises(CdrError, match="cannot be read"):  # a length word past the end
        state_codec.decode(good[:12] + (10_000).to_bytes(4, "little") + good[16:])
    with pytest.raises(CdrError, match="cannot encode"):
        state_codec.encode(1, 2, "body")
    with pytest.raises(CdrError, match="cannot encode"):
        codec(ElevatorCommand).encode(1, 2, "body", -1, 0.0, 0.0, 1, False)  # step is uint64
