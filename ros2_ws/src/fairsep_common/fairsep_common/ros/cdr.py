"""Raw CDR of fixed-layout messages, generated from the rosidl Python message classes.

The hot path's messages (VehicleState, ElevatorCommand, /clock) cross rclpy's Python<->C message
conversion twice per step: ``publish(msg)`` and a take that builds the Python message cost about
65 µs more per round trip than raw bytes (``Publisher.publish(bytes)``, a ``raw=True``
subscription). :class:`MessageCodec` writes and reads those bytes with one precompiled
``struct.Struct``, its layout generated from the message class itself
(``get_fields_and_field_types()`` and ``SLOT_TYPES``, never a hand-written layout):

* XCDR1 little endian (what rmw_fastrtps writes): the encapsulation header ``00 01 00 00``, then
  every primitive aligned to its own size (at most 8) relative to the payload (the bytes after
  the header), padding written as zeros (so equal messages give equal bytes: rmw's own
  serialiser leaves padding unwritten), nested messages inline, a string as a uint32 length
  (bytes + 1) then its UTF-8 bytes and a NUL, no trailing padding.
* :meth:`MessageCodec.encode` takes the leaf values in declaration order, depth first
  (VehicleState: ``header.stamp.sec, header.stamp.nanosec, header.frame_id, step, ...``).
* :meth:`MessageCodec.decode` returns a :class:`MessageView`: a read-only tuple of those leaf
  values with the message's attribute names (``view.header.stamp.sec``), built from one
  ``unpack_from``.

A layout depends on the byte lengths of the message's strings (``header.frame_id``): one
``Struct`` per tuple of lengths, built when first met. Types with sequences, arrays, wide strings
or ``char`` are refused (:class:`CdrLayoutError` naming the field): their callers keep rclpy
messages.
"""

from __future__ import annotations

import importlib
import struct
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from operator import attrgetter, itemgetter
from typing import Any

from rosidl_parser.definition import (
    AbstractNestedType,
    AbstractWString,
    BasicType,
    BoundedString,
    NamespacedType,
    UnboundedString,
)

from fairsep_common.errors import FairsepError

__all__ = [
    "ENCAPSULATION",
    "CdrError",
    "CdrLayoutError",
    "MessageCodec",
    "MessageView",
    "codec",
]

#: CDR encapsulation header: representation identifier CDR_LE (00 01), options 00 00.
ENCAPSULATION = b"\x00\x01\x00\x00"
_HEADER_SIZE = len(ENCAPSULATION)
_LENGTH = struct.Struct("<I")

#: rosidl primitive type -> (struct code, size = CDR alignment [bytes]).
_PRIMITIVES: dict[str, tuple[str, int]] = {
    "boolean": ("?", 1),
    "octet": ("c", 1),
    "uint8": ("B", 1),
    "int8": ("b", 1),
    "uint16": ("H", 2),
    "int16": ("h", 2),
    "uint32": ("I", 4),
    "int32": ("i", 4),
    "uint64": ("Q", 8),
    "int64": ("q", 8),
    "float": ("f", 4),
    "double": ("d", 8),
}


class CdrError(FairsepError):
    """Bytes that are not this codec's message, or values it cannot encode."""


class CdrLayoutError(CdrError):
    """A message type the codec cannot lay out (a sequence, array, wstring or char field)."""


@dataclass(frozen=True)
class _Leaf:
    """One primitive or string of the flattened message, in declaration order."""

    name: str  # dotted path from the top message, e.g. "header.stamp.sec"
    code: str  # struct code; "s" for a string
    size: int  # bytes (alignment); 0 for a string
    max_length: int | None = None  # bounded string: most bytes (None: unbounded)


class MessageView(tuple[Any, ...]):
    """A decoded message: its leaf values as a tuple, read through the message's attribute names.

    Read-only (a tuple without instance attributes). Nested messages are views of their own
    slice (``state.header.stamp``). Strings are held as bytes and read as ``str``. Two views are
    equal when they are of the same message type and hold equal values.
    """

    __slots__ = ()
    #: The message class this view reads (set on each generated subclass).
    message_type: Any = None
    #: Dotted leaf names, in the tuple's order.
    leaf_names: tuple[str, ...] = ()

    def __eq__(self, other: object) -> bool:
        return type(other) is type(self) and tuple.__eq__(self, other)

    def __ne__(self, other: object) -> bool:
        return not self == other

    def __hash__(self) -> int:
        return tuple.__hash__(self)

    def __repr__(self) -> str:
        fields = ", ".join(f"{name}={getattr(self, name.split('.')[0])!r}" for name in self._top())
        return f"{self.message_type.__name__}View({fields})"

    @classmethod
    def _top(cls) -> list[str]:
        return list(dict.fromkeys(name.split(".")[0] for name in cls.leaf_names))


def _message_class(slot: NamespacedType) -> Any:
    return getattr(importlib.import_module(".".join(slot.namespaces)), slot.name)


def _leaves(message_type: Any, prefix: str = "") -> list[_Leaf]:
    """The message's primitives and strings, depth first; refuse what has no fixed layout."""
    leaves: list[_Leaf] = []
    names = list(message_type.get_fields_and_field_types())
    for name, slot in zip(names, message_type.SLOT_TYPES, strict=True):
        path = f"{prefix}{name}"
        if isinstance(slot, BasicType) and slot.typename in _PRIMITIVES:
            code, size = _PRIMITIVES[slot.typename]
            leaves.append(_Leaf(path, code, size))
        elif isinstance(slot, UnboundedString):
            leaves.append(_Leaf(path, "s", 0))
        elif isinstance(slot, BoundedString):
            leaves.append(_Leaf(path, "s", 0, int(slot.maximum_size)))
        elif isinstance(slot, NamespacedType):
            leaves += _leaves(_message_class(slot), f"{path}.")
        else:
            kind = (
                "a sequence or array"
                if isinstance(slot, AbstractNestedType)
                else "a wide string"
                if isinstance(slot, AbstractWString)
                else f"of type {message_type.get_fields_and_field_types()[name]!r}"
            )
            raise CdrLayoutError(
                f"{_type_name(message_type)}: field {path!r} is {kind}; the raw CDR codec lays"
                " out primitives, strings and nested messages only (use the rclpy message)"
            )
    return leaves


def _type_name(message_type: Any) -> str:
    module = message_type.__module__.split(".")
    return f"{module[0]}/{module[1] if len(module) > 1 else 'msg'}/{message_type.__name__}"


def _layout(leaves: Sequence[_Leaf], lengths: Sequence[int], decode: bool) -> str:
    """struct format of the payload for these string byte lengths (NUL excluded).

    Encoding packs each string's length word and its bytes (``I{n}sx``: the NUL is a pad byte);
    decoding skips the length word (``4x{n}sx``), so the unpacked tuple holds the leaf values
    only.
    """
    parts = ["<"]
    offset = 0
    strings = iter(lengths)
    for leaf in leaves:
        align = leaf.size if leaf.code != "s" else 4
        pad = -offset % align
        if pad:
            parts.append(f"{pad}x")
        offset += pad
        if leaf.code == "s":
            n = next(strings)
            parts.append(f"4x{n}sx" if decode else f"I{n}sx")
            offset += 4 + n + 1
        else:
            parts.append(leaf.code)
            offset += leaf.size
    return "".join(parts)


def _nested_property(view: type[MessageView], start: int, stop: int, doc: str) -> property:
    def read(self: MessageView) -> MessageView:
        return view(self[start:stop])

    return property(read, doc=doc)


def _string_property(index: int, doc: str) -> property:
    def read(self: MessageView) -> str:
        return str(self[index].decode("utf-8"))

    return property(read, doc=doc)


def _view_class(message_type: Any, leaves: Sequence[_Leaf]) -> type[MessageView]:
    """A MessageView subclass whose attributes are the message's fields (recursively)."""
    namespace: dict[str, Any] = {"__slots__": ()}
    index = 0
    names = list(message_type.get_fields_and_field_types())
    for name, slot in zip(names, message_type.SLOT_TYPES, strict=True):
        if isinstance(slot, NamespacedType):
            nested_type = _message_class(slot)
            nested = codec(nested_type)  # one view class per message type, wherever embedded
            nested_view = nested.view_type
            start, stop = index, index + len(nested.leaf_names)
            namespace[name] = _nested_property(
                nested_view, start, stop, f"{name} ({nested_type.__name__}, a view)"
            )
            index = stop
        elif isinstance(slot, UnboundedString | BoundedString):
            namespace[name] = _string_property(index, f"{name} (str)")
            index += 1
        else:
            namespace[name] = property(itemgetter(index), doc=name)
            index += 1
    namespace["message_type"] = message_type
    namespace["leaf_names"] = tuple(leaf.name for leaf in leaves)
    return type(f"{message_type.__name__}View", (MessageView,), namespace)


class MessageCodec:
    """Raw CDR encode / decode of one message type (see the module docstring).

    Args:
        message_type: a rosidl-generated Python message class (e.g. ``VehicleState``).

    Raises:
        CdrLayoutError: the type has a field without a fixed layout (named).
    """

    def __init__(self, message_type: Any) -> None:
        self.message_type = message_type
        self.type_name = _type_name(message_type)
        self._leaves = tuple(_leaves(message_type))
        #: Dotted names of the leaf values, in encode's argument order.
        self.leaf_names = tuple(leaf.name for leaf in self._leaves)
        self._strings = tuple(i for i, leaf in enumerate(self._leaves) if leaf.code == "s")
        self._encoders: dict[tuple[int, ...], struct.Struct] = {}
        self._decoders: dict[tuple[int, ...], struct.Struct] = {}
        self._length_offsets: dict[tuple[int, ...], int] = {}
        self.view_type = _view_class(message_type, self._leaves)
        getter = attrgetter(*self.leaf_names)
        self._attributes: Callable[[Any], Any] = (
            getter if len(self.leaf_names) > 1 else lambda message: (getter(message),)
        )
        #: One string (a Header's frame_id): its index and its length word's offset in the
        #: buffer are fixed, so encode / decode skip the general walk.
        self._single = len(self._strings) == 1
        if self._single:
            self._string_index = self._strings[0]
            self._string_offset = _HEADER_SIZE + self._length_offset(())
        if not self._strings:
            self._fixed_encoder = self._encoder(())
            self._fixed_decoder = self._decoder(())
            #: Payload size of the fixed layout [bytes] (None when strings make it vary).
            self.fixed_size: int | None = self._fixed_encoder.size
        else:
            self.fixed_size = None

    # --- layouts --------------------------------------------------------------------------------
    def _encoder(self, lengths: tuple[int, ...]) -> struct.Struct:
        layout = self._encoders.get(lengths)
        if layout is None:
            layout = struct.Struct(_layout(self._leaves, lengths, decode=False))
            self._encoders[lengths] = layout
        return layout

    def _decoder(self, lengths: tuple[int, ...]) -> struct.Struct:
        layout = self._decoders.get(lengths)
        if layout is None:
            layout = struct.Struct(_layout(self._leaves, lengths, decode=True))
            self._decoders[lengths] = layout
        return layout

    def _length_offset(self, lengths: tuple[int, ...]) -> int:
        """Payload offset of the length word of string number ``len(lengths)``."""
        offset = self._length_offsets.get(lengths)
        if offset is None:
            stop = self._strings[len(lengths)]
            before = _layout(self._leaves[:stop], lengths, decode=True)
            offset = struct.calcsize(before)
            offset += -offset % 4
            self._length_offsets[lengths] = offset
        return offset

    # --- encode ---------------------------------------------------------------------------------
    def encode(self, *values: Any) -> bytes:
        """The serialised message (encapsulation header included) of the leaf values.

        Args:
            values: one value per leaf, in :attr:`leaf_names` order; strings as ``str`` or as
                their UTF-8 bytes (what :meth:`getter` reads from a view).

        Raises:
            CdrError: a wrong number of values, a value out of its type's range, or a bounded
                string too long.
        """
        try:
            if not self._strings:
                return ENCAPSULATION + self._fixed_encoder.pack(*values)
            if self._single and len(values) == len(self._leaves):
                i = self._string_index
                value = values[i]
                data = value if isinstance(value, bytes) else value.encode("utf-8")
                layout = self._encoders.get((len(data),))
                if layout is not None:  # a length met before (else: the general path)
                    return ENCAPSULATION + layout.pack(
                        *values[:i], len(data) + 1, data, *values[i + 1 :]
                    )
            arguments = list(values)
            lengths = []
            for index in reversed(self._strings):
                value = arguments[index]
                data = value if isinstance(value, bytes) else value.encode("utf-8")
                bound = self._leaves[index].max_length
                if bound is not None and len(data) > bound:
                    raise CdrError(
                        f"{self.type_name}: {self.leaf_names[index]} has {len(data)} bytes,"
                        f" more than its bound {bound}"
                    )
                arguments[index : index + 1] = (len(data) + 1, data)
                lengths.append(len(data))
            lengths.reverse()
            return ENCAPSULATION + self._encoder(tuple(lengths)).pack(*arguments)
        except (struct.error, IndexError, AttributeError, TypeError) as error:
            raise CdrError(
                f"{self.type_name}: cannot encode {len(values)} values as"
                f" ({', '.join(self.leaf_names)}): {error}"
            ) from None

    def encode_message(self, message: Any) -> bytes:
        """The serialised form of an rclpy message (or a view) of this type."""
        return self.encode(*self.values_of(message))

    def values_of(self, message: Any) -> tuple[Any, ...]:
        """The leaf values of an rclpy message or a view, in :attr:`leaf_names` order."""
        return tuple(self._attributes(message))

    # --- decode ---------------------------------------------------------------------------------
    def decode(self, data: bytes) -> Any:
        """A read-only view of the serialised message ``data`` (from a raw take).

        Returns a :attr:`view_type` (a :class:`MessageView` whose attributes are the message's
        fields; typed ``Any`` as those attributes are generated).

        Raises:
            CdrError: not CDR little endian, or too short for this type.
        """
        if data[:_HEADER_SIZE] != ENCAPSULATION:
            raise CdrError(
                f"{self.type_name}: encapsulation {bytes(data[:_HEADER_SIZE]).hex()} is not"
                f" CDR little endian ({ENCAPSULATION.hex()})"
            )
        try:
            if not self._strings:
                return self.view_type(self._fixed_decoder.unpack_from(data, _HEADER_SIZE))
            if self._single:
                (length,) = _LENGTH.unpack_from(data, self._string_offset)
                layout = self._decoders.get((length - 1,))
                if layout is not None:  # a length met before (else: the general path)
                    return self.view_type(layout.unpack_from(data, _HEADER_SIZE))
            lengths: tuple[int, ...] = ()
            for _ in self._strings:
                offset = _HEADER_SIZE + self._length_offset(lengths)
                (length,) = _LENGTH.unpack_from(data, offset)
                if length < 1:
                    raise CdrError(f"{self.type_name}: a string of length word {length}")
                lengths += (length - 1,)
            return self.view_type(self._decoder(lengths).unpack_from(data, _HEADER_SIZE))
        except struct.error as error:
            raise CdrError(
                f"{self.type_name}: {len(data)} bytes cannot be read ({error})"
            ) from None

    def getter(self, *names: str) -> Callable[[MessageView], Any]:
        """A C-level reader of some leaves of a view by their dotted names (one value, or a
        tuple for several): ``getter("header.stamp.sec", "header.stamp.nanosec")``. Strings come
        as their UTF-8 bytes. Faster than attribute access through nested views.

        Raises:
            CdrError: a name that is not a leaf of this type.
        """
        unknown = [name for name in names if name not in self.leaf_names]
        if unknown or not names:
            raise CdrError(f"{self.type_name}: no leaf {unknown or names} in {self.leaf_names}")
        return itemgetter(*(self.leaf_names.index(name) for name in names))

    def to_message(self, view: MessageView) -> Any:
        """The rclpy message holding a view's values (off the hot path: tests, tools)."""
        message = self.message_type()
        for name, value in zip(self.leaf_names, self.values_of(view), strict=True):
            *parents, leaf = name.split(".")
            target = message
            for parent in parents:
                target = getattr(target, parent)
            setattr(target, leaf, value)
        return message


_CODECS: dict[Any, MessageCodec] = {}


def codec(message_type: Any) -> MessageCodec:
    """The (cached) codec of a message type."""
    found = _CODECS.get(message_type)
    if found is None:
        found = _CODECS[message_type] = MessageCodec(message_type)
    return found
