"""Batches of serialized messages for the recorder: the CDR of ``fairsep_msgs/msg/RecordBatch``.

ROS-free. A node that publishes per-step topics already holds each sample's CDR bytes; it appends
(topic, log time, publish time, bytes) to a :class:`BatchBuffer` (a few list appends, well under
a microsecond) and hands the recorder one RecordBatch every few tens of milliseconds instead of
one delivery per sample (PX4's logger works this way). The recorder unpacks a batch
(:func:`decode_batch`) into the same bag channels, log times and message bytes a per-message
recording gets.

The bytes are written and read here with ``struct`` and ``array`` (XCDR1 little endian, as
rmw_fastrtps writes it: each primitive aligned to its size relative to the payload after the
4-byte encapsulation header); the tests check them against rclpy's own serialiser both ways.
"""

from __future__ import annotations

import struct
import sys
from array import array
from collections.abc import Sequence
from dataclasses import dataclass, field
from itertools import accumulate

from fairsep_common.errors import FairsepError

__all__ = [
    "FOREIGN_NAMESPACE",
    "RECORD_BATCH_TOPIC",
    "RECORD_NAMESPACE",
    "BatchBuffer",
    "BatchError",
    "DecodedBatch",
    "decode_batch",
    "encode_batch",
    "foreign_topic",
]

#: The recorder's own topics (never recorded as flight data): batches in, foreign copies out.
RECORD_NAMESPACE = "/fairsep/record"
#: Where the nodes hand the recorder their batches (fairsep_msgs/RecordBatch).
RECORD_BATCH_TOPIC = f"{RECORD_NAMESPACE}/batch"
#: Where the recorder writes latched loop messages of a foreign publisher (same type; the
#: flight reader never takes them for the flight's own).
FOREIGN_NAMESPACE = f"{RECORD_NAMESPACE}/foreign"


def foreign_topic(topic: str) -> str:
    """The bag topic of a foreign publisher's messages on ``topic`` (``/fairsep/gain_set`` ->
    ``/fairsep/record/foreign/gain_set``)."""
    return f"{FOREIGN_NAMESPACE}/{topic.rstrip('/').rsplit('/', 1)[-1]}"


_ENCAPSULATION = b"\x00\x01\x00\x00"
_U32 = struct.Struct("<I")
_U64 = struct.Struct("<Q")
_LITTLE = sys.byteorder == "little"


class BatchError(FairsepError):
    """Bytes that are not a RecordBatch this codec can read."""


def _pad(length: int, alignment: int) -> int:
    return -length % alignment


class _Writer:
    """Appends aligned CDR primitives and sequences to a payload (after the header)."""

    def __init__(self) -> None:
        self.parts: list[bytes] = []
        self.length = 0

    def _put(self, data: bytes, alignment: int) -> None:
        pad = _pad(self.length, alignment)
        if pad:
            self.parts.append(b"\x00" * pad)
        self.parts.append(data)
        self.length += pad + len(data)

    def u64(self, value: int) -> None:
        self._put(_U64.pack(value), 8)

    def sequence(self, typecode: str, values: Sequence[int] | array[int]) -> None:
        self._put(_U32.pack(len(values)), 4)
        if values:
            items = values if isinstance(values, array) else array(typecode, values)
            if not _LITTLE:  # pragma: no cover - every supported host is little endian
                items = array(typecode, items)
                items.byteswap()
            self._put(items.tobytes(), items.itemsize)

    def octets(self, data: bytes) -> None:
        self._put(_U32.pack(len(data)), 4)
        self._put(data, 1)

    def octet(self, value: int) -> None:
        self._put(bytes((value,)), 1)

    def strings(self, values: Sequence[str]) -> None:
        self._put(_U32.pack(len(values)), 4)
        for value in values:
            encoded = value.encode("utf-8")
            self._put(_U32.pack(len(encoded) + 1) + encoded + b"\x00", 4)


def encode_batch(
    sequence: int,
    topics: Sequence[str],
    *,
    topic_first: Sequence[int],
    topic_index: Sequence[int],
    log_time_ns: Sequence[int],
    publish_time_ns: Sequence[int],
    messages: Sequence[bytes],
    awaited: bool = False,
) -> bytes:
    """The CDR bytes of a RecordBatch (fields as in ``RecordBatch.msg``; ``size``/``data`` from
    ``messages``)."""
    writer = _Writer()
    writer.u64(sequence)
    writer.strings(topics)
    writer.sequence("Q", topic_first)
    writer.sequence("H", topic_index)
    writer.sequence("q", log_time_ns)
    writer.sequence("q", publish_time_ns)
    writer.sequence("I", [len(m) for m in messages])
    writer.octets(b"".join(messages))
    writer.octet(1 if awaited else 0)
    return _ENCAPSULATION + b"".join(writer.parts)


@dataclass(frozen=True)
class DecodedBatch:
    """A RecordBatch read back: its fields, and each entry's bytes (``messages``)."""

    sequence: int
    topics: tuple[str, ...]
    topic_first: tuple[int, ...]
    topic_index: tuple[int, ...]
    log_time_ns: tuple[int, ...]
    publish_time_ns: tuple[int, ...]
    messages: tuple[bytes, ...]
    awaited: bool = False

    def __len__(self) -> int:
        return len(self.messages)


class _Reader:
    def __init__(self, data: bytes) -> None:
        if len(data) < 4 or data[1] != 1:
            raise BatchError("not little-endian CDR (encapsulation header)")
        self.view = memoryview(data)[4:]
        self.offset = 0

    def _align(self, alignment: int) -> None:
        self.offset += _pad(self.offset, alignment)

    def _take(self, size: int) -> memoryview:
        end = self.offset + size
        if end > len(self.view):
            raise BatchError(f"RecordBatch truncated at byte {self.offset + 4}")
        chunk = self.view[self.offset : end]
        self.offset = end
        return chunk

    def u32(self) -> int:
        self._align(4)
        return int(_U32.unpack(self._take(4))[0])

    def u64(self) -> int:
        self._align(8)
        return int(_U64.unpack(self._take(8))[0])

    def sequence(self, typecode: str) -> tuple[int, ...]:
        count = self.u32()
        if not count:
            return ()
        size = array(typecode).itemsize
        self._align(size)
        return struct.unpack(f"<{count}{typecode}", self._take(count * size))

    def octets(self) -> memoryview:
        return self._take(self.u32())

    def octet(self) -> int:
        return int(self._take(1)[0])

    def strings(self) -> tuple[str, ...]:
        values = []
        for _ in range(self.u32()):
            raw = bytes(self.octets())
            if not raw.endswith(b"\x00"):
                raise BatchError("string without its terminating NUL")
            values.append(raw[:-1].decode("utf-8"))
        return tuple(values)


def decode_batch(data: bytes) -> DecodedBatch:
    """Read a RecordBatch's CDR bytes.

    Raises:
        BatchError: truncated, not little endian, or the per-entry fields disagree in length,
            name a topic index out of range or sizes that do not add up to ``data``.
    """
    reader = _Reader(data)
    try:
        sequence = reader.u64()
        topics = reader.strings()
        topic_first = reader.sequence("Q")
        topic_index = reader.sequence("H")
        log_time_ns = reader.sequence("q")
        publish_time_ns = reader.sequence("q")
        sizes = reader.sequence("I")
        payload = reader.octets()
        awaited = reader.octet()
    except (struct.error, UnicodeDecodeError) as error:
        raise BatchError(f"RecordBatch unreadable: {error}") from None
    count = len(topic_index)
    if not len(log_time_ns) == len(publish_time_ns) == len(sizes) == count:
        raise BatchError("RecordBatch per-entry fields differ in length")
    if len(topic_first) != len(topics) or (topic_index and max(topic_index) >= len(topics)):
        raise BatchError("RecordBatch names a topic it does not list")
    ends = tuple(accumulate(sizes))
    if (ends[-1] if ends else 0) != len(payload):
        raise BatchError("RecordBatch sizes do not add up to its data")
    blob = bytes(payload)
    messages = [blob[start:end] for start, end in zip((0, *ends), ends, strict=False)]
    if awaited > 1:
        raise BatchError(f"RecordBatch awaited is {awaited}, not a bool")
    return DecodedBatch(
        sequence,
        topics,
        topic_first,
        topic_index,
        log_time_ns,
        publish_time_ns,
        tuple(messages),
        bool(awaited),
    )


@dataclass
class BatchBuffer:
    """The entries of the batch in progress for a fixed set of topics.

    ``append`` is the per-sample path (four list appends); every append, kept or not, counts
    towards its topic's total, so the recorder sees samples dropped while no one listened
    (``keep=False``) as a gap (``topic_first``).

    Args:
        topics: the topics this publisher batches; entries name them by index.
    """

    topics: tuple[str, ...]
    sequence: int = 0
    counts: list[int] = field(default_factory=list)
    _first: list[int] = field(default_factory=list)
    _index: list[int] = field(default_factory=list)
    _log: list[int] = field(default_factory=list)
    _publish: list[int] = field(default_factory=list)
    _data: list[bytes] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.counts = [0] * len(self.topics)
        self._first = list(self.counts)

    def __len__(self) -> int:
        return len(self._data)

    def append(
        self, topic: int, log_time_ns: int, publish_time_ns: int, data: bytes, keep: bool = True
    ) -> None:
        """Add one sample of topic index ``topic`` (dropped but counted unless ``keep``)."""
        self.counts[topic] += 1
        if keep:
            self._index.append(topic)
            self._log.append(log_time_ns)
            self._publish.append(publish_time_ns)
            self._data.append(data)

    def take(self, awaited: bool = False) -> bytes | None:
        """The batch so far as RecordBatch CDR (None when empty); the buffer starts anew.
        ``awaited``: the publisher will wait for the recorder's progress past it."""
        if not self._data:
            self._first = list(self.counts)
            return None
        self.sequence += 1
        first = [self._first[i] for i in range(len(self.topics))]
        # Entries dropped (keep=False) after the last kept one count as before the next batch.
        encoded = encode_batch(
            self.sequence,
            self.topics,
            topic_first=first,
            topic_index=self._index,
            log_time_ns=self._log,
            publish_time_ns=self._publish,
            messages=self._data,
            awaited=awaited,
        )
        self._first = list(self.counts)
        self._index, self._log, self._publish, self._data = [], [], [], []
        return encoded
