"""The messages of a complete MCAP file in one pass, with their log and publish times (ROS-free).

A flight's bag is read once for everything the analysis needs: the serialized messages of the
wanted channels, their log and publish times (the state->command latency needs the latter,
:mod:`fairsep_common.bag.latency`), the schemas and the message count of every topic. The file
is read into memory, its top-level records walked, every chunk decompressed (mcap's own
decompressors, CRC checked when the chunk carries one) and its records walked with
``struct``, one record header per message and no object per record: this costs a fraction of
a general-purpose reader's record objects. Only complete, well-formed files are read: anything
unexpected (no footer, a record running past the end, a CRC mismatch) raises
:class:`ChunkReadError` and the caller falls back to a general reader (rosbags, then
:class:`~fairsep_common.bag.recovery.SalvageStream`).

MCAP format: https://mcap.dev/spec (records: opcode uint8, length uint64, body).
"""

from __future__ import annotations

import struct
from collections.abc import Callable, Collection
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from mcap.records import Chunk
from mcap.stream_reader import get_chunk_data_stream
from numpy.typing import NDArray

from fairsep_common.bag.metadata import BagError
from fairsep_common.bag.recovery import MCAP_MAGIC

__all__ = ["ChunkReadError", "MessagesByType", "read_messages"]

_FOOTER, _SCHEMA, _CHANNEL, _MESSAGE, _CHUNK = 0x02, 0x03, 0x04, 0x05, 0x06
_RECORD = struct.Struct("<BQ")  # opcode, body length
_MESSAGE_HEAD = struct.Struct("<HIQQ")  # channel id, sequence, log time, publish time
_U16 = struct.Struct("<H")
_U32 = struct.Struct("<I")
_U64 = struct.Struct("<Q")
_CHUNK_HEAD = struct.Struct("<QQQI")  # start time, end time, uncompressed size, crc


class ChunkReadError(BagError):
    """The file is not a complete, well-formed MCAP file (read it with a general reader)."""


@dataclass
class MessagesByType:
    """The wanted messages of one file, by message type, in log-time order (ties: file order).

    Attributes:
        schemas: type name -> stored definition text (``ros2msg``), every schema of the file.
        raws: type -> serialized messages (CDR, encapsulation header included).
        log_times_ns / publish_times_ns: type -> (n,) int64 times of those messages [ns].
        topics: type -> the topic of each of those messages.
        counts: topic -> messages of that topic in the file (every topic).
        types_present: every type some channel of the file carries.
    """

    schemas: dict[str, str] = field(default_factory=dict)
    raws: dict[str, list[bytes]] = field(default_factory=dict)
    log_times_ns: dict[str, NDArray[np.int64]] = field(default_factory=dict)
    publish_times_ns: dict[str, NDArray[np.int64]] = field(default_factory=dict)
    topics: dict[str, list[str]] = field(default_factory=dict)
    counts: dict[str, int] = field(default_factory=dict)
    types_present: set[str] = field(default_factory=set)


def _string(buf: bytes, pos: int) -> tuple[str, int]:
    (length,) = _U32.unpack_from(buf, pos)
    end = pos + 4 + length
    if end > len(buf):
        raise ChunkReadError("a string runs past its record")
    return buf[pos + 4 : end].decode("utf-8"), end


class _Walk:
    """Collects schemas, channels and the wanted messages while records are walked."""

    def __init__(self, wanted: Collection[str], keep_topic: Callable[[str], bool]) -> None:
        self.wanted = set(wanted)
        self.keep_topic = keep_topic
        self.schema_names: dict[int, str] = {}
        self.schemas: dict[str, str] = {}
        self.channel_type: dict[int, str] = {}
        self.channel_topic: dict[int, str] = {}
        self.channel_counts: dict[int, int] = {}
        # channel id -> (data, log times, publish times) lists of a wanted channel
        self.sinks: dict[int, tuple[list[bytes], list[int], list[int]]] = {}

    def schema(self, buf: bytes, body: int) -> None:
        (schema_id,) = _U16.unpack_from(buf, body)
        name, pos = _string(buf, body + 2)
        encoding, pos = _string(buf, pos)
        (length,) = _U32.unpack_from(buf, pos)
        self.schema_names[schema_id] = name
        if encoding == "ros2msg":
            self.schemas[name] = buf[pos + 4 : pos + 4 + length].decode("utf-8")

    def channel(self, buf: bytes, body: int) -> None:
        channel_id, schema_id = struct.unpack_from("<HH", buf, body)
        topic, _ = _string(buf, body + 4)
        kind = self.schema_names.get(schema_id, "")
        self.channel_type[channel_id] = kind
        self.channel_topic[channel_id] = topic
        self.channel_counts.setdefault(channel_id, 0)
        if kind in self.wanted and channel_id not in self.sinks and self.keep_topic(topic):
            self.sinks[channel_id] = ([], [], [])

    def records(self, buf: bytes, pos: int, end: int, top_level: bool) -> int:
        """Walk records from ``pos`` to ``end``; return where a Footer was met (-1: none)."""
        unpack_record = _RECORD.unpack_from
        unpack_message = _MESSAGE_HEAD.unpack_from
        sinks = self.sinks
        counts = self.channel_counts
        while pos < end:
            if pos + 9 > end:
                raise ChunkReadError("a record header runs past the end")
            opcode, length = unpack_record(buf, pos)
            body = pos + 9
            pos = body + length
            if pos > end:
                raise ChunkReadError("a record runs past the end")
            if opcode == _MESSAGE:
                channel_id, _sequence, log_time, publish_time = unpack_message(buf, body)
                try:
                    counts[channel_id] += 1
                except KeyError:
                    raise ChunkReadError("a message on an unknown channel") from None
                sink = sinks.get(channel_id)
                if sink is not None:
                    sink[0].append(buf[body + 22 : pos])
                    sink[1].append(log_time)
                    sink[2].append(publish_time)
            elif opcode == _CHUNK and top_level:
                self.chunk(buf, body, pos)
            elif opcode == _SCHEMA:
                self.schema(buf, body)
            elif opcode == _CHANNEL:
                self.channel(buf, body)
            elif opcode == _FOOTER and top_level:
                return pos
        return -1

    def chunk(self, buf: bytes, body: int, end: int) -> None:
        start_time, end_time, size, crc = _CHUNK_HEAD.unpack_from(buf, body)
        compression, pos = _string(buf, body + 28)
        (compressed,) = _U64.unpack_from(buf, pos)
        if pos + 8 + compressed > end:
            raise ChunkReadError("chunk data runs past its record")
        chunk = Chunk(
            compression=compression,
            data=buf[pos + 8 : pos + 8 + compressed],
            message_end_time=end_time,
            message_start_time=start_time,
            uncompressed_crc=crc,
            uncompressed_size=size,
        )
        try:
            stream, length = get_chunk_data_stream(chunk, validate_crc=True)
            data = stream.read(length) if length else b""
        except Exception as error:
            raise ChunkReadError(f"chunk unreadable ({type(error).__name__}: {error})") from None
        if len(data) != size:
            raise ChunkReadError("chunk size mismatch")
        self.records(data, 0, len(data), top_level=False)


def read_messages(
    mcap_path: Path,
    wanted_types: Collection[str],
    keep_topic: Callable[[str], bool] | None = None,
) -> MessagesByType:
    """The messages of ``wanted_types`` in a complete MCAP file (module docstring).

    ``keep_topic``: only channels whose topic it accepts are kept (all are counted).

    Raises:
        ChunkReadError: not a complete, well-formed MCAP file.
    """
    try:
        buf = mcap_path.read_bytes()
    except OSError as error:
        raise ChunkReadError(f"{mcap_path}: {error}") from None
    if not (buf.startswith(MCAP_MAGIC) and buf.endswith(MCAP_MAGIC)):
        raise ChunkReadError(f"{mcap_path}: no MCAP magic at both ends")
    walk = _Walk(wanted_types, keep_topic or (lambda _topic: True))
    if walk.records(buf, len(MCAP_MAGIC), len(buf) - len(MCAP_MAGIC), top_level=True) < 0:
        raise ChunkReadError(f"{mcap_path}: no footer")
    result = MessagesByType(schemas=walk.schemas)
    for channel_id, count in walk.channel_counts.items():
        topic = walk.channel_topic[channel_id]
        result.counts[topic] = result.counts.get(topic, 0) + count
        result.types_present.add(walk.channel_type[channel_id])
    for kind in wanted_types:
        ids = [c for c in walk.sinks if walk.channel_type[c] == kind]
        data = [raw for c in ids for raw in walk.sinks[c][0]]
        log = np.array([t for c in ids for t in walk.sinks[c][1]], dtype=np.int64)
        publish = np.array([t for c in ids for t in walk.sinks[c][2]], dtype=np.int64)
        topics = [walk.channel_topic[c] for c in ids for _ in walk.sinks[c][0]]
        order = np.argsort(log, kind="stable")
        if order.size and not bool(np.all(order[1:] > order[:-1])):
            data = [data[int(i)] for i in order]
            topics = [topics[int(i)] for i in order]
            log, publish = log[order], publish[order]
        result.raws[kind] = data
        result.log_times_ns[kind] = log
        result.publish_times_ns[kind] = publish
        result.topics[kind] = topics
    return result
