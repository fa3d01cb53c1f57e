"""Vectorised extraction of message fields from raw CDR bytes (ROS-free, numpy only).

A flight is tens of thousands of messages of a handful of types whose layout does not change
from one message to the next (same frame_id, same sequence lengths). Deserialising each into a
Python object costs microseconds per message; here one sample message of a group is walked
against its definition (rosbags' ``fielddefs``, read from the bag's own schema) to find the byte
offset of every wanted field, and all messages of the same length whose length prefixes
(strings, sequences) are byte-identical to the sample's are read at once as strided numpy
columns. Messages that do not share the sample's layout get their own plan; big-endian or
otherwise unsupported messages fall back to the caller's per-message deserialiser.

Only plain CDR (XCDR1, ROS 2's encoding) is handled: primitives aligned to their size relative to
the payload start (after the 4-byte encapsulation header), strings and sequences as a uint32
count aligned to 4.

Own decoder beside rosbags' ``deserialize_cdr`` because it is the measured-fast path: numpy columns
over a whole flight instead of one Python object per message (see ``bench/analysis.py``).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from rosbags.interfaces import Nodetype

from fairsep_common.bag.metadata import BagError

__all__ = [
    "FieldSpecError",
    "LayoutError",
    "check_fields",
    "extract_columns",
    "plan_layout",
]

#: CDR little-endian encapsulation (``CDR_LE``), the first two bytes of every message.
CDR_LE = b"\x00\x01"
_HEADER_BYTES = 4

#: Size and little-endian numpy dtype of each CDR primitive (rosbags has no numpy dtype table).
_PRIMITIVES: dict[str, tuple[int, str]] = {
    "bool": (1, "u1"),
    "byte": (1, "u1"),
    "char": (1, "u1"),
    "int8": (1, "i1"),
    "uint8": (1, "u1"),
    "octet": (1, "u1"),
    "int16": (2, "<i2"),
    "uint16": (2, "<u2"),
    "int32": (4, "<i4"),
    "uint32": (4, "<u4"),
    "float32": (4, "<f4"),
    "int64": (8, "<i8"),
    "uint64": (8, "<u8"),
    "float64": (8, "<f8"),
}
FieldDefs = Mapping[str, Any]
#: The dtype tag of a string column (its bytes, NUL terminator included, at a fixed offset).
_STRING = "string"


class FieldSpecError(BagError):
    """A message definition lacks a wanted field or gives it another type (incompatible version)."""


class LayoutError(ValueError):
    """A message this module cannot lay out (big-endian, malformed, unsupported type)."""


@dataclass(frozen=True)
class Layout:
    """Where the wanted fields sit in messages of one shape.

    Attributes:
        size: total message length in bytes (encapsulation header included).
        fields: path -> (byte offset, numpy dtype, element count or -1 for a scalar).
        checks: (byte offset, bytes) that must match for a message to share this layout.
    """

    size: int
    fields: Mapping[str, tuple[int, str, int]]
    checks: tuple[tuple[int, bytes], ...]


def _fields_of(fielddefs: FieldDefs, msgtype: str) -> list[tuple[str, tuple[int, Any]]]:
    try:
        return list(fielddefs[msgtype][1])
    except KeyError:
        raise FieldSpecError(f"no definition of {msgtype} in the bag") from None


def _type_name(node: tuple[int, Any]) -> str:
    kind, detail = node
    if kind == Nodetype.BASE:
        return str(detail[0])
    if kind == Nodetype.NAME:
        return str(detail)
    inner = _type_name(detail[0])
    return f"{inner}[{detail[1]}]" if kind == Nodetype.ARRAY else f"{inner}[]"


def check_fields(fielddefs: FieldDefs, msgtype: str, wanted: Mapping[str, str]) -> None:
    """Check that every wanted dotted path exists with the expected type.

    Args:
        fielddefs: rosbags ``Typestore.fielddefs`` (types registered from the bag's schemas).
        msgtype: e.g. ``fairsep_msgs/msg/VehicleState``.
        wanted: dotted path -> expected type (``float64``, ``uint64``, ``float64[]``, ...).

    Raises:
        FieldSpecError: a path is missing or has another type; the message names both.
    """
    for path, expected in wanted.items():
        current = msgtype
        node: tuple[int, Any] | None = None
        for part in path.split("."):
            entries = dict(_fields_of(fielddefs, current))
            if part not in entries:
                raise FieldSpecError(
                    f"{msgtype} in the bag has no field '{path}' (recorded with an incompatible"
                    " message version)"
                )
            node = entries[part]
            if node[0] == Nodetype.NAME:
                current = str(node[1])
        assert node is not None
        found = _type_name(node)
        if found != expected:
            raise FieldSpecError(
                f"{msgtype} in the bag has field '{path}' of type {found}, expected {expected}"
                " (recorded with an incompatible message version)"
            )


class _Walker:
    """Walks one message against its definition, recording offsets and length prefixes."""

    def __init__(self, fielddefs: FieldDefs, raw: bytes, wanted: Mapping[str, str]) -> None:
        self.fielddefs = fielddefs
        self.raw = raw
        self.wanted = wanted
        self.pos = 0  # relative to the payload start
        self.fields: dict[str, tuple[int, str, int]] = {}
        self.checks: list[tuple[int, bytes]] = [(0, CDR_LE)]

    def _align(self, size: int) -> None:
        self.pos += -self.pos % size

    def _count(self) -> int:
        self._align(4)
        start = _HEADER_BYTES + self.pos
        if start + 4 > len(self.raw):
            raise LayoutError("message shorter than its definition")
        prefix = self.raw[start : start + 4]
        self.checks.append((start, prefix))
        self.pos += 4
        return int.from_bytes(prefix, "little")

    def _primitive(self, name: str, path: str, count: int) -> None:
        if name in ("string", "wstring"):
            if name == "wstring":
                raise LayoutError("wstring fields are not supported")
            if path in self.wanted and count >= 0:
                raise LayoutError(f"string sequence '{path}' cannot be a column")
            for _ in range(max(count, 1)):
                length = self._count()  # moves pos past the prefix first
                if path in self.wanted:  # same prefix, same length: a fixed-width bytes column
                    self.fields[path] = (_HEADER_BYTES + self.pos, _STRING, length)
                self.pos += length
            return
        size, dtype = _PRIMITIVES[name]
        self._align(size)
        if path in self.wanted:
            self.fields[path] = (_HEADER_BYTES + self.pos, dtype, count)
        self.pos += size * max(count, 1) if count >= 0 else size

    def walk(self, msgtype: str, prefix: str = "") -> None:
        for name, node in _fields_of(self.fielddefs, msgtype):
            self.node(node, prefix + name)

    def node(self, node: tuple[int, Any], path: str) -> None:
        kind, detail = node
        if kind == Nodetype.BASE:
            self._primitive(str(detail[0]), path, -1)
        elif kind == Nodetype.NAME:
            self.walk(str(detail), path + ".")
        else:
            inner, length = detail
            count = int(length) if kind == Nodetype.ARRAY else self._count()
            if inner[0] == Nodetype.BASE:
                if count == 0:
                    if path in self.wanted:
                        self.fields[path] = (_HEADER_BYTES + self.pos, "<f8", 0)
                    return
                self._primitive(str(inner[1][0]), path, count)
            else:
                for index in range(count):
                    self.node(inner, f"{path}.{index}")


def plan_layout(
    fielddefs: FieldDefs, msgtype: str, raw: bytes, wanted: Mapping[str, str]
) -> Layout:
    """Lay out one message: offsets of the wanted fields and the length prefixes met.

    Raises:
        LayoutError: not little-endian CDR, or the bytes do not fit the definition.
    """
    if raw[:2] != CDR_LE:
        raise LayoutError("not little-endian CDR")
    walker = _Walker(fielddefs, raw, wanted)
    walker.walk(msgtype)
    end = _HEADER_BYTES + walker.pos
    # serializers pad the payload to a multiple of 4 (or 8) bytes
    if not end <= len(raw) <= end + 7:
        raise LayoutError(f"message is {len(raw)} bytes, its definition needs {end}")
    return Layout(len(raw), walker.fields, tuple(walker.checks))


def _strings(buf: NDArray[np.uint8], offset: int, length: int) -> NDArray[Any]:
    """The strings of a fixed-width bytes column (decoded once per distinct value)."""
    out = np.empty(buf.shape[0], dtype=object)
    if length <= 1:
        out[:] = ""
        return out
    block = np.ascontiguousarray(buf[:, offset : offset + length - 1])  # without the NUL
    values, inverse = np.unique(block.view(f"V{length - 1}").reshape(-1), return_inverse=True)
    decoded = np.array([bytes(v).decode("utf-8", "replace") for v in values], dtype=object)
    out[:] = decoded[inverse.reshape(-1)]
    return out


def _column(buf: NDArray[np.uint8], offset: int, dtype: str, count: int) -> NDArray[Any]:
    if dtype == _STRING:
        return _strings(buf, offset, count)
    width = np.dtype(dtype).itemsize * max(count, 1)
    if count == 0:
        return np.zeros((buf.shape[0], 0))
    block = np.ascontiguousarray(buf[:, offset : offset + width]).view(dtype)
    return block.reshape(buf.shape[0]) if count < 0 else block.reshape(buf.shape[0], count)


def extract_columns(
    raws: Sequence[bytes],
    fielddefs: FieldDefs,
    msgtype: str,
    wanted: Mapping[str, str],
    slow: Callable[[bytes], Mapping[str, Any]],
) -> tuple[dict[str, NDArray[Any]], int]:
    """Columns of the wanted fields over ``raws`` (in order).

    Scalars give 1-D arrays (float64 for floats, int64 for integers, bool for bools, object
    arrays of str for strings); ``T[]`` fields give 2-D float64 arrays padded with zeros to the
    longest sequence.

    Args:
        raws: serialized messages of one type.
        fielddefs: rosbags ``Typestore.fielddefs`` holding ``msgtype``.
        msgtype: the messages' type.
        wanted: dotted path -> type, as for :func:`check_fields`.
        slow: per-message fallback, raw -> {path: value}, for messages that cannot be laid out.

    Returns:
        (columns by path, number of messages that took the slow path).
    """
    check_fields(fielddefs, msgtype, wanted)
    n = len(raws)
    pieces: dict[str, list[tuple[NDArray[np.int64], NDArray[Any]]]] = {p: [] for p in wanted}
    slow_rows: list[int] = []
    if n:
        lengths = np.fromiter((len(r) for r in raws), dtype=np.int64, count=n)
        for length in np.unique(lengths):
            rows = np.nonzero(lengths == length)[0]
            joined = b"".join(raws[int(i)] for i in rows) if rows.size < n else b"".join(raws)
            buf = np.frombuffer(joined, dtype=np.uint8).reshape(rows.size, int(length))
            remaining = np.arange(rows.size)
            while remaining.size:
                sample = raws[int(rows[remaining[0]])]
                try:
                    layout = plan_layout(fielddefs, msgtype, sample, wanted)
                except LayoutError:
                    slow_rows.append(int(rows[remaining[0]]))
                    remaining = remaining[1:]
                    continue
                sub = buf[remaining]
                match = np.ones(remaining.size, dtype=bool)
                for offset, expected in layout.checks:
                    want = np.frombuffer(expected, dtype=np.uint8)
                    match &= np.all(sub[:, offset : offset + len(expected)] == want, axis=1)
                chosen = sub[match]
                for path, (offset, dtype, count) in layout.fields.items():
                    pieces[path].append(
                        (rows[remaining[match]], _column(chosen, offset, dtype, count))
                    )
                remaining = remaining[~match]
    slow_values = [slow(raws[i]) for i in slow_rows]
    slow_index = np.asarray(slow_rows, dtype=np.int64)
    columns: dict[str, NDArray[Any]] = {}
    for path, kind in wanted.items():
        is_sequence = kind.endswith("[]")
        base = kind[:-2] if is_sequence else kind
        out_type: Any = bool if base == "bool" else np.float64 if "float" in base else np.int64
        if kind == _STRING:
            out = np.full(n, "", dtype=object)
            for index, array in pieces[path]:
                out[index] = array
            for row, values in zip(slow_rows, slow_values, strict=True):
                out[row] = str(values[path])
        elif is_sequence:
            arrays = [a for _, a in pieces[path]] + [
                np.asarray(v[path], dtype=float).reshape(1, -1) for v in slow_values
            ]
            width = max((a.shape[1] for a in arrays), default=0)
            out = np.zeros((n, width), dtype=np.float64)
            for index, array in pieces[path]:
                out[index, : array.shape[1]] = array
            for row, values in zip(slow_rows, slow_values, strict=True):
                sequence = np.asarray(values[path], dtype=float).reshape(-1)
                out[row, : sequence.size] = sequence
        else:
            out = np.zeros(n, dtype=out_type)
            for index, array in pieces[path]:
                out[index] = array
            if slow_rows:
                out[slow_index] = [v[path] for v in slow_values]
        columns[path] = out
    return columns, len(slow_rows)
