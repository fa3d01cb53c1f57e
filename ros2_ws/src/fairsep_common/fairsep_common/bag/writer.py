"""Writing a rosbag2 bag with MCAP storage from raw CDR messages, crash-safe chunk by chunk.

The MCAP file uses the ``ros2`` profile: schemas are ``ros2msg`` concatenated definitions (see
:mod:`fairsep_common.bag.definitions`), channels carry ``cdr`` messages and the
``offered_qos_profiles`` / ``topic_type_hash`` metadata rosbag2 writes; ``metadata.yaml`` comes
from :mod:`fairsep_common.bag.metadata`.

Own writer on mcap's: rosbags' rosbag2 Writer fixes chunks at 1 MiB, cannot flush a partial
chunk on demand and stores publish_time = log_time, so it can neither bound what SIGKILL loses
nor keep the publisher's stamp.

Crash safety: messages go into chunks of about ``chunk_size_bytes``; every finished chunk (and
the chunk in progress at each :meth:`BagWriter.flush`) is handed to the OS at once, so a writer
killed with SIGKILL leaves a file whose complete chunks
:func:`~fairsep_common.bag.recovery.recover_bag` reads back. ``metadata.yaml`` is written only by
:meth:`BagWriter.close`; its absence marks an unfinished bag.
"""

from __future__ import annotations

import collections
import contextlib
import os
import struct
import sys
import threading
import time
from array import array
from collections.abc import Callable, Mapping, Sequence
from importlib.metadata import PackageNotFoundError, version
from itertools import chain
from pathlib import Path
from typing import IO, Any, NamedTuple

import yaml
from mcap.opcode import Opcode
from mcap.records import MessageIndex
from mcap.writer import CompressionType, Writer

from fairsep_common.bag.metadata import (
    MISSING_KEY,
    PARTIAL_KEY,
    ROS_DISTRO,
    BagError,
    BagSummary,
    TopicSpec,
    TopicSummary,
    dump_qos,
    metadata_dict,
    write_metadata,
)

__all__ = ["DEFAULT_CHUNK_SIZE_BYTES", "BackgroundBagWriter", "BagWriter", "MessageBlock"]

DEFAULT_CHUNK_SIZE_BYTES = 1024 * 1024
#: Bytes of an MCAP Message record besides its data (opcode, length, channel, seq, two times).
_MESSAGE_RECORD_OVERHEAD = 1 + 8 + 2 + 4 + 8 + 8
#: Messages written per lock hold by the background writer.
_DRAIN_BATCH = 1000
#: An MCAP Message record's fixed part: opcode, record length, channel id, sequence, log time,
#: publish time (the layout mcap's ``Message.write`` produces).
_MESSAGE_HEADER = struct.Struct("<BQHIQQ")
_MESSAGE_OPCODE = int(Opcode.MESSAGE)


class _PackedMessageIndex(MessageIndex):
    """mcap's MessageIndex written with one pack of all its entries (mcap writes two integers
    at a time: ~2 ms per chunk of a second's messages); the same bytes."""

    def write(self, stream: Any) -> None:
        """The MessageIndex record of this chunk and channel (mcap's layout)."""
        if sys.byteorder != "little":  # pragma: no cover - every supported host is little endian
            super().write(stream)
            return
        stream.start_record(Opcode.MESSAGE_INDEX)
        stream.write2(self.channel_id)
        stream.write4(len(self.records) * 16)
        stream.write(array("Q", chain.from_iterable(self.records)).tobytes())
        stream.finish_record()


class MessageBlock(NamedTuple):
    """Messages written together (:meth:`BagWriter.write_many`), e.g. one record batch."""

    channel_ids: Sequence[int]
    log_times_ns: Sequence[int]
    publish_times_ns: Sequence[int]
    datas: Sequence[bytes]


def _bulk_state(writer: Writer) -> tuple[Any, Any] | None:
    """mcap's chunk builder and statistics of ``writer``, which :meth:`BagWriter.write_many`
    appends to directly; None if this mcap version keeps them otherwise (then one by one)."""
    chunk = getattr(writer, "_Writer__chunk_builder", None)
    statistics = getattr(writer, "_Writer__statistics", None)
    chunk_fields = ("record_writer", "message_indices", "num_messages", "message_start_time")
    statistics_fields = ("channel_message_counts", "message_count", "message_start_time")
    if chunk is None or statistics is None:
        return None
    if not all(hasattr(chunk, name) for name in chunk_fields):
        return None
    if not all(hasattr(statistics, name) for name in statistics_fields):
        return None
    return chunk, statistics


_COMPRESSION = {
    "zstd": CompressionType.ZSTD,
    "lz4": CompressionType.LZ4,
    "none": CompressionType.NONE,
}


def _describe(error: BaseException) -> str:
    return f"{type(error).__name__}: {error}" if str(error) else type(error).__name__


def _library() -> str:
    try:
        return f"fairsep_common.bag; mcap-{version('mcap')}"
    except PackageNotFoundError:  # pragma: no cover - mcap is a dependency
        return "fairsep_common.bag"


def _prepare_new_bag_dir(bag_dir: Path) -> None:
    if bag_dir.exists():
        if not bag_dir.is_dir():
            raise BagError(f"{bag_dir} exists and is not a directory; choose another output_dir")
        if any(bag_dir.iterdir()):
            raise BagError(
                f"{bag_dir} already exists and is not empty; refusing to overwrite a recording "
                "(choose another output_dir or remove it)"
            )
    try:
        bag_dir.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise BagError(f"cannot create bag directory {bag_dir}: {error}") from error


class BagWriter:
    """Writes one rosbag2 bag (MCAP storage) from raw CDR messages; not thread-safe.

    Args:
        bag_dir: directory to create; must not exist or be empty.
        chunk_size_bytes: a chunk is finished, compressed and handed to the OS once its
            uncompressed size reaches this.
        compression: ``zstd``, ``lz4`` or ``none`` (per chunk).
        custom_data: string pairs stored in ``metadata.yaml``'s ``custom_data``.
        allow_existing: write into an existing directory (recovery in place; the ``.mcap``
            file itself must still be new).

    Raises:
        BagError: the directory exists and is not empty, or the file cannot be created.
    """

    def __init__(
        self,
        bag_dir: Path | str,
        *,
        chunk_size_bytes: int = DEFAULT_CHUNK_SIZE_BYTES,
        compression: str = "zstd",
        custom_data: Mapping[str, str] | None = None,
        allow_existing: bool = False,
    ) -> None:
        if chunk_size_bytes <= 0:
            raise BagError(f"chunk_size_bytes must be positive, got {chunk_size_bytes}")
        if compression not in _COMPRESSION:
            raise BagError(
                f"compression must be one of {sorted(_COMPRESSION)}, got {compression!r}"
            )
        self.bag_dir = Path(bag_dir)
        if not allow_existing:
            _prepare_new_bag_dir(self.bag_dir)
        self.mcap_file = f"{self.bag_dir.resolve().name}_0.mcap"
        self.mcap_path = self.bag_dir / self.mcap_file
        try:
            self._file: IO[bytes] = self.mcap_path.open("xb")
        except OSError as error:
            raise BagError(f"cannot create {self.mcap_path}: {error}") from error
        self.chunk_size_bytes = chunk_size_bytes
        self.custom_data = dict(custom_data or {})
        # Chunks are closed here (not by mcap's size check) so each one is flushed to the OS.
        self._writer = Writer(self._file, chunk_size=2**62, compression=_COMPRESSION[compression])
        self._writer.start(profile="ros2", library=_library())
        self._writer.flush()  # type: ignore[no-untyped-call]
        self._bulk = _bulk_state(self._writer)
        self._schemas: dict[str, int] = {}
        self._topics: dict[str, tuple[int, TopicSpec]] = {}
        self._specs: dict[int, TopicSpec] = {}
        self._counts: dict[int, int] = {}
        self._pending_bytes = 0
        self._start_ns = 2**63 - 1
        self._end_ns = 0
        #: Chunks holding messages handed to the OS so far.
        self.chunks_flushed = 0
        self.closed = False
        #: Messages per channel, first and last log time, as of the last successful flush
        #: (what the file holds for sure if a later write fails).
        self._durable: tuple[dict[int, int], int, int] = ({}, self._start_ns, 0)

    def add_topic(self, spec: TopicSpec) -> int:
        """Register a topic (schema once per type); return its channel id for :meth:`write`.

        Raises:
            BagError: the topic is already registered with another type.
        """
        known = self._topics.get(spec.name)
        if known is not None:
            if known[1].type != spec.type:
                raise BagError(
                    f"topic {spec.name} already recorded as {known[1].type}, not {spec.type}"
                )
            return known[0]
        schema_id = self._schemas.get(spec.type)
        if schema_id is None:
            schema_id = self._writer.register_schema(
                name=spec.type, encoding="ros2msg", data=spec.message_definition.encode("utf-8")
            )
            self._schemas[spec.type] = schema_id
        channel_id: int = self._writer.register_channel(
            topic=spec.name,
            message_encoding=spec.serialization_format,
            schema_id=schema_id,
            metadata={
                "offered_qos_profiles": dump_qos(spec.offered_qos_profiles),
                "topic_type_hash": spec.type_description_hash,
            },
        )
        self._topics[spec.name] = (channel_id, spec)
        self._specs[channel_id] = spec
        self._counts[channel_id] = 0
        return channel_id

    def write(
        self, channel_id: int, log_time_ns: int, data: bytes, publish_time_ns: int = 0
    ) -> None:
        """Append one serialized message; finish and flush the chunk once it is full.

        Args:
            channel_id: from :meth:`add_topic`.
            log_time_ns: receive time (the bag's time axis) [ns].
            data: the CDR bytes as received.
            publish_time_ns: the publisher's send time, 0 if unknown [ns].
        """
        count = self._counts[channel_id]
        self._writer.add_message(
            channel_id=channel_id,
            log_time=log_time_ns,
            data=data,
            publish_time=publish_time_ns,
            sequence=count & 0xFFFFFFFF,
        )
        self._counts[channel_id] = count + 1
        self._start_ns = min(self._start_ns, log_time_ns)
        self._end_ns = max(self._end_ns, log_time_ns)
        self._pending_bytes += len(data) + _MESSAGE_RECORD_OVERHEAD
        if self._pending_bytes >= self.chunk_size_bytes:
            self.flush()

    def write_many(self, block: MessageBlock) -> None:
        """Append a block of messages, in order: the same file, byte for byte, as :meth:`write`
        called for each (the tests compare them), for about a fifth of the cost.

        The Message records are packed here and appended to mcap's chunk in progress in one
        write, with its message index, times and statistics updated as mcap's
        ``Writer.add_message`` does; a chunk that fills up is flushed where :meth:`write` would
        flush it. Without those mcap internals (another mcap version), one by one.
        """
        channel_ids, log_times, publish_times, datas = block
        count = len(datas)
        if not len(channel_ids) == len(log_times) == len(publish_times) == count:
            raise BagError("write_many: the block's fields differ in length")
        if self._bulk is None:
            for channel_id, log_ns, publish_ns, data in zip(
                channel_ids, log_times, publish_times, datas, strict=True
            ):
                self.write(channel_id, log_ns, data, publish_ns)
            return
        start = 0
        while start < count:
            start = self._append_records(block, start)
            if self._pending_bytes >= self.chunk_size_bytes:
                self.flush()

    def _append_records(self, block: MessageBlock, start: int) -> int:
        """Records of ``block`` from ``start`` into the chunk in progress, up to the one that
        fills it; returns the index after the last one appended."""
        assert self._bulk is not None
        chunk, statistics = self._bulk
        channel_ids, log_times, publish_times, datas = block
        counts = self._counts
        indices = chunk.message_indices
        per_channel = statistics.channel_message_counts
        pack = _MESSAGE_HEADER.pack
        position = chunk.record_writer.count
        pending = self._pending_bytes
        limit = self.chunk_size_bytes
        parts: list[bytes] = []
        low = 2**64
        high = 0
        end = start
        for end in range(start, len(datas)):
            channel_id = channel_ids[end]
            log_ns = log_times[end]
            data = datas[end]
            sequence = counts[channel_id]
            counts[channel_id] = sequence + 1
            parts.append(
                pack(
                    _MESSAGE_OPCODE,
                    22 + len(data),
                    channel_id,
                    sequence & 0xFFFFFFFF,
                    log_ns,
                    publish_times[end],
                )
            )
            parts.append(data)
            index = indices.get(channel_id)
            if index is None:
                index = indices[channel_id] = _PackedMessageIndex(channel_id=channel_id, records=[])
            index.records.append((log_ns, position))
            position += _MESSAGE_RECORD_OVERHEAD + len(data)
            per_channel[channel_id] += 1
            low = min(low, log_ns)
            high = max(high, log_ns)
            pending += len(data) + _MESSAGE_RECORD_OVERHEAD
            if pending >= limit:
                break
        end += 1
        chunk.record_writer.write(b"".join(parts))
        appended = end - start
        chunk.message_start_time = (
            low if chunk.num_messages == 0 else min(chunk.message_start_time, low)
        )
        chunk.message_end_time = max(chunk.message_end_time, high)
        chunk.num_messages += appended
        statistics.message_start_time = (
            low if statistics.message_count == 0 else min(statistics.message_start_time, low)
        )
        statistics.message_end_time = max(statistics.message_end_time, high)
        statistics.message_count += appended
        self._start_ns = min(self._start_ns, low)
        self._end_ns = max(self._end_ns, high)
        self._pending_bytes = pending
        return end

    def flush(self) -> None:
        """Finish the chunk in progress (if it holds messages) and hand the file to the OS."""
        if self._pending_bytes:
            self.chunks_flushed += 1
        self._writer.flush()  # type: ignore[no-untyped-call]
        self._pending_bytes = 0
        self._durable = (dict(self._counts), self._start_ns, self._end_ns)

    @property
    def counts(self) -> dict[str, int]:
        """Messages written so far per topic name."""
        return {self._specs[c].name: n for c, n in self._counts.items()}

    def summary(self) -> BagSummary:
        """What the bag holds so far."""
        return BagSummary(
            bag_dir=self.bag_dir,
            mcap_file=self.mcap_file,
            topics=tuple(TopicSummary(self._specs[c], n) for c, n in self._counts.items()),
            start_time_ns=self._start_ns if any(self._counts.values()) else 0,
            end_time_ns=self._end_ns,
            custom_data=self.custom_data,
        )

    def abandon(self, reason: str) -> BagSummary:
        """After a write error: close the file as it is and mark the bag partial.

        The file keeps every chunk flushed before the error (the flight reader and
        ``recover-bag`` read it up to the first incomplete record); ``metadata.yaml`` lists
        what those chunks hold, with ``fairsep.partial`` true and ``reason`` as
        ``fairsep.missing``, if it can still be written (else the bag has none, which marks it
        unfinished). Never raises.
        """
        self.closed = True
        with contextlib.suppress(OSError):  # what did not reach the file is lost either way
            self._file.close()
        counts, start_ns, end_ns = self._durable
        self.custom_data.update({PARTIAL_KEY: "true", MISSING_KEY: reason})
        summary = BagSummary(
            bag_dir=self.bag_dir,
            mcap_file=self.mcap_file,
            topics=tuple(TopicSummary(self._specs[c], counts.get(c, 0)) for c in self._specs),
            start_time_ns=start_ns if any(counts.values()) else 0,
            end_time_ns=end_ns,
            custom_data=self.custom_data,
        )
        with contextlib.suppress(OSError):  # a full disk: the bag stays without metadata.yaml
            write_metadata(summary)
        return summary

    def close(self) -> BagSummary:
        """Write the last chunk, the MCAP summary and footer, then ``metadata.yaml``."""
        if self.closed:
            return self.summary()
        self.flush()
        summary = self.summary()
        info = metadata_dict(summary)
        self._writer.add_metadata(
            "rosbag2",
            {
                "serialized_metadata": yaml.safe_dump(info, sort_keys=False, width=1000),
                "ROS_DISTRO": ROS_DISTRO,
            },
        )
        self._writer.finish()  # type: ignore[no-untyped-call]
        self._file.flush()
        os.fsync(self._file.fileno())
        self._file.close()
        self.closed = True
        write_metadata(summary)
        return summary


class BackgroundBagWriter:
    """A :class:`BagWriter` driven by its own thread, so producers only append to a queue.

    The producer's path per message is one ``deque.append`` of ``(channel_id, log_time_ns,
    publish_time_ns, data)`` (:attr:`put`), or of a :class:`MessageBlock` per many.
    Alternatively (or as well) ``poll`` is called by the thread every cycle to pull messages
    from their source and :attr:`put` them; it returns how many it pulled. Each cycle the
    thread writes what is queued, then sleeps ``poll_period_s`` (unless a backlog is left), and
    flushes the chunk in progress every ``flush_period_s``, so at most that much is lost on
    SIGKILL.

    Args:
        writer: the bag to write.
        flush_period_s: time between forced chunk flushes [s].
        poll_period_s: how long the thread sleeps between cycles [s].
        poll: pulls pending messages into :attr:`put`; returns their number.
        autostart: start the thread at once (else call :meth:`start`).
        flush_after_poll: flush the chunk in progress once ``poll`` has brought nothing for
            ``quiet_period_s`` (the source paused: e.g. a loop waiting for this writer's
            progress) or at least ``durable_period_s`` after the last flush, so a writer killed
            loses at most that much. Every flush ends a chunk, and each chunk leaves an index
            entry (about 1.3 kB with 11 channels) in memory until the file is finished: one
            flush per poll grew a 10-minute soak's recorder by 27 MB.
        durable_period_s: with ``flush_after_poll``, the longest time data polled stays
            unflushed while it streams in [s].
        quiet_period_s: with ``flush_after_poll``, how long ``poll`` must bring nothing before
            the source counts as paused [s]: longer than the gap between two deliveries of a
            running source (a source that delivers every 20 ms would otherwise look paused
            every other 10 ms cycle, and each pause would end a chunk).
        on_error: called from the thread with the error that stopped it (a write error, e.g.
            a full disk), when it happens; :meth:`close` then marks the bag partial.
        after_cycle: called by the thread at the end of every cycle, after what was polled is
            written, with ``True`` if it is also flushed (always, without ``flush_after_poll``;
            else from the cycle that flushed it on): e.g. to announce progress that a
            kill cannot take back.
    """

    def __init__(
        self,
        writer: BagWriter,
        flush_period_s: float = 1.0,
        poll_period_s: float = 0.01,
        poll: Callable[[], int] | None = None,
        autostart: bool = True,
        *,
        flush_after_poll: bool = False,
        durable_period_s: float = 0.25,
        quiet_period_s: float = 0.0,
        on_error: Callable[[BaseException], None] | None = None,
        after_cycle: Callable[[bool], None] | None = None,
    ) -> None:
        if flush_period_s <= 0.0:
            raise BagError(f"flush_period_s must be positive, got {flush_period_s}")
        self.writer = writer
        self.flush_period_s = flush_period_s
        self.poll_period_s = poll_period_s
        self._poll = poll or (lambda: 0)
        self.flush_after_poll = flush_after_poll
        self.durable_period_s = durable_period_s
        self.quiet_period_s = quiet_period_s
        self._on_error = on_error
        self._after_cycle = after_cycle or (lambda durable: None)
        #: Set by :meth:`flush_soon` (any thread), taken by the writer thread.
        self._flush_requested = False
        self._queue: collections.deque[tuple[int, int, int, bytes] | MessageBlock] = (
            collections.deque()
        )
        #: Hot path for producers: ``put((channel_id, log_time_ns, publish_time_ns, data))``,
        #: or ``put(MessageBlock(...))`` for many messages at once (written by
        #: :meth:`BagWriter.write_many`), in the order put.
        self.put = self._queue.append
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="bag-writer", daemon=True)
        self.error: BaseException | None = None
        if autostart:
            self.start()

    def start(self) -> None:
        """Start the writer thread (done by the constructor unless ``autostart=False``)."""
        self._thread.start()

    def add_topic(self, spec: TopicSpec) -> int:
        """Register a topic (thread-safe); see :meth:`BagWriter.add_topic`."""
        with self._lock:
            return self.writer.add_topic(spec)

    def flush_soon(self) -> None:
        """With ``flush_after_poll``: flush what this cycle's ``poll`` brought at the end of
        the cycle (a source waits for it), not ``durable_period_s`` later."""
        self._flush_requested = True

    @property
    def queued(self) -> int:
        """Messages waiting to be written."""
        queue = list(self._queue)
        return sum(len(item.datas) if isinstance(item, MessageBlock) else 1 for item in queue)

    def _drain(self) -> int:
        written = 0
        queue = self._queue
        write = self.writer.write
        write_many = self.writer.write_many
        with self._lock:
            while queue and written < _DRAIN_BATCH:
                item = queue.popleft()
                if isinstance(item, MessageBlock):
                    write_many(item)
                    written += len(item.datas)
                else:
                    channel_id, log_ns, publish_ns, data = item
                    write(channel_id, log_ns, data, publish_ns)
                    written += 1
        return written

    def _run(self) -> None:
        last_flush = last_polled = time.monotonic()
        unflushed = False  # flush_after_poll: polled messages written since the last flush
        try:
            while not self._stop.is_set():
                polled = self._poll()
                backlog = self._drain() >= _DRAIN_BATCH
                now = time.monotonic()
                if polled:
                    last_polled = now
                unflushed = unflushed or bool(polled)
                paused = not polled and now - last_polled >= self.quiet_period_s
                requested = self._flush_requested
                durable_due = (
                    self.flush_after_poll
                    and unflushed
                    and not backlog
                    and (paused or requested or now - last_flush >= self.durable_period_s)
                )
                if durable_due:
                    self._flush_requested = False
                if durable_due or now - last_flush >= self.flush_period_s:
                    with self._lock:
                        self.writer.flush()
                    last_flush = now
                    unflushed = unflushed and backlog
                if not backlog:  # everything polled is written
                    self._after_cycle(not (self.flush_after_poll and unflushed))
                if not backlog:  # sleep between rounds: few wake-ups, many messages each
                    self._stop.wait(self.poll_period_s)
        except BaseException as error:  # reported by close(); the recorder counts the loss
            self.error = error
            if self._on_error is not None:
                self._on_error(error)

    def close(
        self,
        settle_s: float = 0.1,
        timeout_s: float = 2.0,
        before_finish: Callable[[], None] | None = None,
    ) -> BagSummary:
        """Stop the thread, write what is queued (and what ``poll`` still brings) and finish.

        After the thread stopped, ``poll`` is called until it has brought nothing for
        ``settle_s`` (or ``timeout_s`` passed), so messages already on their way are kept.
        ``before_finish`` runs last before the file is finished (e.g. to add empty topics).

        Raises:
            BagError: writing failed (in the thread or while finishing): the bag is closed as
                far as possible and marked partial (:meth:`BagWriter.abandon`).
        """
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join()
        if self.error is None:
            try:
                deadline = time.monotonic() + timeout_s
                quiet_since = time.monotonic()
                while time.monotonic() < deadline:
                    if self._poll():
                        quiet_since = time.monotonic()
                    while self._drain():
                        pass
                    if time.monotonic() - quiet_since >= settle_s:
                        break
                    time.sleep(self.poll_period_s)
            except Exception as error:
                self.error = error
        try:
            if before_finish is not None:
                before_finish()
            if self.error is None:
                return self.writer.close()
        except Exception as error:
            self.error = self.error or error
        assert self.error is not None
        reason = f"writing failed ({_describe(self.error)}); messages after the last chunk written"
        self.writer.abandon(reason)
        raise BagError(
            f"writing {self.writer.mcap_path} failed: {_describe(self.error)}"
        ) from self.error
