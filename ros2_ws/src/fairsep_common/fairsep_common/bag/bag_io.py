"""rosbag2 bags with MCAP storage: writing, metadata.yaml, recovering a killed recording.

A bag is a directory holding ``<name>_0.mcap`` and ``metadata.yaml`` (rosbag2 format version 9,
what ``ros2 bag info`` of Jazzy/Kilted reads). The MCAP file uses the ``ros2`` profile: schemas
are ``ros2msg`` concatenated definitions (see :mod:`message_definitions`), channels carry
``cdr`` messages and the ``offered_qos_profiles`` / ``topic_type_hash`` metadata rosbag2 writes.

Crash safety: messages go into chunks of about ``chunk_size_bytes``; every finished chunk (and
the chunk in progress at each :meth:`BagWriter.flush`) is handed to the OS at once, so a writer
killed with SIGKILL leaves a file whose complete chunks :func:`recover_bag` reads back.
``metadata.yaml`` is written only by :meth:`BagWriter.close`; its absence marks an unfinished bag.
"""

from __future__ import annotations

import collections
import os
import threading
import time
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path
from typing import IO, Any

import yaml
from mcap.records import Channel, Footer, Message, Schema
from mcap.stream_reader import StreamReader
from mcap.writer import CompressionType, Writer

__all__ = [
    "METADATA_FILE",
    "ROSBAG2_VERSION",
    "BackgroundBagWriter",
    "BagError",
    "BagSummary",
    "BagWriter",
    "QosRecord",
    "RecoveryReport",
    "TopicSpec",
    "TopicSummary",
    "find_mcap_file",
    "metadata_dict",
    "read_metadata",
    "recover_bag",
    "write_metadata",
]

ROSBAG2_VERSION = 9
METADATA_FILE = "metadata.yaml"
DEFAULT_CHUNK_SIZE_BYTES = 1024 * 1024
ROS_DISTRO = "kilted"
#: Bytes of an MCAP Message record besides its data (opcode, length, channel, seq, two times).
_MESSAGE_RECORD_OVERHEAD = 1 + 8 + 2 + 4 + 8 + 8
#: Messages written per lock hold by the background writer.
_DRAIN_BATCH = 1000
_COMPRESSION = {
    "zstd": CompressionType.ZSTD,
    "lz4": CompressionType.LZ4,
    "none": CompressionType.NONE,
}


class BagError(Exception):
    """A bag that cannot be created, written, read or recovered; the message names the file."""


def _library() -> str:
    try:
        return f"fairsep_common bag_io; mcap-{version('mcap')}"
    except PackageNotFoundError:  # pragma: no cover - mcap is a dependency
        return "fairsep_common bag_io"


def _split_ns(nanoseconds: int) -> dict[str, int]:
    return {"sec": nanoseconds // 1_000_000_000, "nsec": nanoseconds % 1_000_000_000}


@dataclass(frozen=True)
class QosRecord:
    """One QoS profile as rosbag2 version 9 records it (lower-case policy names, times in ns)."""

    history: str = "keep_last"
    depth: int = 10
    reliability: str = "reliable"
    durability: str = "volatile"
    deadline_ns: int = 0
    lifespan_ns: int = 0
    liveliness: str = "system_default"
    liveliness_lease_duration_ns: int = 0
    avoid_ros_namespace_conventions: bool = False

    def to_rosbag2(self) -> dict[str, Any]:
        """The mapping rosbag2 v9 writes in ``offered_qos_profiles``."""
        return {
            "history": self.history,
            "depth": self.depth,
            "reliability": self.reliability,
            "durability": self.durability,
            "deadline": _split_ns(self.deadline_ns),
            "lifespan": _split_ns(self.lifespan_ns),
            "liveliness": self.liveliness,
            "liveliness_lease_duration": _split_ns(self.liveliness_lease_duration_ns),
            "avoid_ros_namespace_conventions": self.avoid_ros_namespace_conventions,
        }

    @classmethod
    def from_rosbag2(cls, entry: Mapping[str, Any]) -> QosRecord:
        """Parse one ``offered_qos_profiles`` entry written by :meth:`to_rosbag2` or rosbag2."""

        def ns(key: str) -> int:
            value = entry.get(key) or {}
            return int(value.get("sec", 0)) * 1_000_000_000 + int(value.get("nsec", 0))

        return cls(
            history=str(entry.get("history", "unknown")).lower(),
            depth=int(entry.get("depth", 0)),
            reliability=str(entry.get("reliability", "unknown")).lower(),
            durability=str(entry.get("durability", "unknown")).lower(),
            deadline_ns=ns("deadline"),
            lifespan_ns=ns("lifespan"),
            liveliness=str(entry.get("liveliness", "unknown")).lower(),
            liveliness_lease_duration_ns=ns("liveliness_lease_duration"),
            avoid_ros_namespace_conventions=bool(entry.get("avoid_ros_namespace_conventions")),
        )


def _dump_qos(profiles: Sequence[QosRecord]) -> str:
    """The YAML string of a QoS list, as rosbag2 stores it in MCAP channel metadata."""
    if not profiles:
        return ""
    return yaml.safe_dump([p.to_rosbag2() for p in profiles], sort_keys=False).strip()


def _load_qos(text: str) -> tuple[QosRecord, ...]:
    if not text.strip():
        return ()
    entries = yaml.safe_load(text)
    if not isinstance(entries, list):
        raise BagError(f"offered_qos_profiles is not a YAML list: {text[:80]!r}")
    return tuple(QosRecord.from_rosbag2(e) for e in entries)


@dataclass(frozen=True)
class TopicSpec:
    """What a bag records about one topic.

    Args:
        name: topic name, e.g. ``/fairsep/state``.
        type: ROS type name, e.g. ``fairsep_msgs/msg/VehicleState``.
        message_definition: concatenated ``ros2msg`` definition (main type first).
        type_description_hash: RIHS01 hash of the type (``""`` if unknown).
        offered_qos_profiles: QoS of the publishers (or the recorder's subscription).
        serialization_format: ``cdr`` for ROS 2 messages.
    """

    name: str
    type: str
    message_definition: str
    type_description_hash: str = ""
    offered_qos_profiles: tuple[QosRecord, ...] = ()
    serialization_format: str = "cdr"


@dataclass(frozen=True)
class TopicSummary:
    """A topic and how many of its messages a bag holds."""

    spec: TopicSpec
    message_count: int


@dataclass(frozen=True)
class BagSummary:
    """Contents of a finished bag, as written to ``metadata.yaml``."""

    bag_dir: Path
    mcap_file: str
    topics: tuple[TopicSummary, ...]
    start_time_ns: int
    end_time_ns: int
    custom_data: Mapping[str, str] = field(default_factory=dict)

    @property
    def message_count(self) -> int:
        """Messages over all topics."""
        return sum(t.message_count for t in self.topics)

    @property
    def counts(self) -> dict[str, int]:
        """Messages per topic name."""
        return {t.spec.name: t.message_count for t in self.topics}


def metadata_dict(summary: BagSummary) -> dict[str, Any]:
    """The ``rosbag2_bagfile_information`` mapping (rosbag2 format version 9) of a bag."""
    duration = max(0, summary.end_time_ns - summary.start_time_ns) if summary.topics else 0
    start = summary.start_time_ns if summary.message_count else 0
    count = summary.message_count
    return {
        "version": ROSBAG2_VERSION,
        "storage_identifier": "mcap",
        "duration": {"nanoseconds": duration},
        "starting_time": {"nanoseconds_since_epoch": start},
        "message_count": count,
        "topics_with_message_count": [
            {
                "topic_metadata": {
                    "name": t.spec.name,
                    "type": t.spec.type,
                    "serialization_format": t.spec.serialization_format,
                    "offered_qos_profiles": [q.to_rosbag2() for q in t.spec.offered_qos_profiles],
                    "type_description_hash": t.spec.type_description_hash,
                },
                "message_count": t.message_count,
            }
            for t in summary.topics
        ],
        # MCAP chunk compression is internal to the storage plugin: rosbag2 leaves these empty.
        "compression_format": "",
        "compression_mode": "",
        "relative_file_paths": [summary.mcap_file],
        "files": [
            {
                "path": summary.mcap_file,
                "starting_time": {"nanoseconds_since_epoch": start},
                "duration": {"nanoseconds": duration},
                "message_count": count,
            }
        ],
        "custom_data": dict(summary.custom_data),
        "ros_distro": ROS_DISTRO,
    }


def write_metadata(summary: BagSummary) -> Path:
    """Write ``metadata.yaml`` atomically (temporary file, then rename); return its path."""
    path = summary.bag_dir / METADATA_FILE
    text = yaml.safe_dump(
        {"rosbag2_bagfile_information": metadata_dict(summary)}, sort_keys=False, width=1000
    )
    temporary = path.with_suffix(".yaml.tmp")
    temporary.write_text(text, encoding="utf-8")
    temporary.replace(path)
    return path


def read_metadata(bag_dir: Path) -> dict[str, Any]:
    """The ``rosbag2_bagfile_information`` mapping of a bag's ``metadata.yaml``.

    Raises:
        BagError: the file is missing or not rosbag2 metadata.
    """
    path = Path(bag_dir) / METADATA_FILE
    try:
        loaded = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as error:
        raise BagError(f"{path}: cannot read rosbag2 metadata ({error})") from error
    if not isinstance(loaded, dict) or "rosbag2_bagfile_information" not in loaded:
        raise BagError(f"{path}: no rosbag2_bagfile_information mapping")
    info: dict[str, Any] = loaded["rosbag2_bagfile_information"]
    return info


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
        _allow_existing: bool = False,
    ) -> None:
        if chunk_size_bytes <= 0:
            raise BagError(f"chunk_size_bytes must be positive, got {chunk_size_bytes}")
        if compression not in _COMPRESSION:
            raise BagError(
                f"compression must be one of {sorted(_COMPRESSION)}, got {compression!r}"
            )
        self.bag_dir = Path(bag_dir)
        if not _allow_existing:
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
                "offered_qos_profiles": _dump_qos(spec.offered_qos_profiles),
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

    def flush(self) -> None:
        """Finish the chunk in progress (if it holds messages) and hand the file to the OS."""
        if self._pending_bytes:
            self.chunks_flushed += 1
        self._writer.flush()  # type: ignore[no-untyped-call]
        self._pending_bytes = 0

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
    publish_time_ns, data)`` (:attr:`put`). Alternatively (or as well) ``poll`` is called by the
    thread every cycle to pull messages from their source and :attr:`put` them; it returns how
    many it pulled. Each cycle the thread writes what is queued, then sleeps ``poll_period_s``
    (unless a backlog is left), and flushes the chunk in progress every ``flush_period_s``, so
    at most that much is lost on SIGKILL.

    Args:
        writer: the bag to write.
        flush_period_s: time between forced chunk flushes [s].
        poll_period_s: how long the thread sleeps between cycles [s].
        poll: pulls pending messages into :attr:`put`; returns their number.
        autostart: start the thread at once (else call :meth:`start`).
    """

    def __init__(
        self,
        writer: BagWriter,
        flush_period_s: float = 1.0,
        poll_period_s: float = 0.01,
        poll: Callable[[], int] | None = None,
        autostart: bool = True,
    ) -> None:
        if flush_period_s <= 0.0:
            raise BagError(f"flush_period_s must be positive, got {flush_period_s}")
        self.writer = writer
        self.flush_period_s = flush_period_s
        self.poll_period_s = poll_period_s
        self._poll = poll or (lambda: 0)
        self._queue: collections.deque[tuple[int, int, int, bytes]] = collections.deque()
        #: Hot path for producers: ``put((channel_id, log_time_ns, publish_time_ns, data))``.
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

    @property
    def queued(self) -> int:
        """Messages waiting to be written."""
        return len(self._queue)

    def _drain(self) -> int:
        written = 0
        queue = self._queue
        write = self.writer.write
        with self._lock:
            while queue and written < _DRAIN_BATCH:
                channel_id, log_ns, publish_ns, data = queue.popleft()
                write(channel_id, log_ns, data, publish_ns)
                written += 1
        return written

    def _run(self) -> None:
        last_flush = time.monotonic()
        try:
            while not self._stop.is_set():
                self._poll()
                backlog = self._drain() >= _DRAIN_BATCH
                now = time.monotonic()
                if now - last_flush >= self.flush_period_s:
                    with self._lock:
                        self.writer.flush()
                    last_flush = now
                if not backlog:  # sleep between rounds: few wake-ups, many messages each
                    self._stop.wait(self.poll_period_s)
        except BaseException as error:  # reported by close(); the recorder counts the loss
            self.error = error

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
            BagError: the writer thread failed (the bag is closed as far as possible).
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
        if before_finish is not None:
            before_finish()
        summary = self.writer.close()
        if self.error is not None:
            raise BagError(f"writing {self.writer.mcap_path} failed: {self.error}") from self.error
        return summary


def find_mcap_file(bag_dir: Path) -> Path:
    """The bag's ``.mcap`` file: from ``metadata.yaml`` if present, else the only ``*.mcap``.

    Raises:
        BagError: none or several candidates.
    """
    bag_dir = Path(bag_dir)
    if (bag_dir / METADATA_FILE).is_file():
        files = read_metadata(bag_dir).get("relative_file_paths") or []
        if len(files) == 1 and (bag_dir / files[0]).is_file():
            return bag_dir / str(files[0])
    candidates = sorted(bag_dir.glob("*.mcap"))
    if len(candidates) != 1:
        raise BagError(
            f"{bag_dir}: expected exactly one .mcap file, found {[c.name for c in candidates]}"
        )
    return candidates[0]


@dataclass(frozen=True)
class RecoveryReport:
    """Outcome of :func:`recover_bag`.

    Attributes:
        bag_dir: the bag that now holds the recovered recording.
        source: the file read (after recovery in place: the kept damaged copy).
        was_complete: the source had its footer (nothing was truncated).
        rewritten: a new ``.mcap`` + ``metadata.yaml`` were written.
        message_counts: messages recovered per topic.
        stopped_reason: why reading stopped before the footer (``""`` if it did not).
    """

    bag_dir: Path
    source: Path
    was_complete: bool
    rewritten: bool
    message_counts: Mapping[str, int]
    stopped_reason: str = ""

    @property
    def message_count(self) -> int:
        """Messages recovered over all topics."""
        return sum(self.message_counts.values())


def _stream_records(path: Path) -> Iterator[Any]:
    """Records of an MCAP file in file order, chunk by chunk, tolerating a truncated end."""
    with path.open("rb") as stream:
        yield from StreamReader(stream, validate_crcs=True).records


def recover_bag(bag_dir: Path | str, output_dir: Path | str | None = None) -> RecoveryReport:
    """Make a killed or unfinished recording readable again.

    Reads the bag's ``.mcap`` from the start in streaming mode (no footer or index needed)
    and keeps every record up to the first incomplete or corrupt one: every complete chunk the
    writer flushed survives. A bag that already has its footer and ``metadata.yaml`` is left
    alone.

    Args:
        bag_dir: the bag directory to recover.
        output_dir: write the recovered bag here (a new directory), leaving ``bag_dir``
            untouched. By default the bag is recovered in place: the damaged file is kept as
            ``<file>.damaged`` next to the rewritten ``.mcap`` and the new ``metadata.yaml``.

    Raises:
        BagError: no ``.mcap`` file, or not even the file's header is readable.
    """
    bag_dir = Path(bag_dir)
    source = find_mcap_file(bag_dir)
    has_metadata = (bag_dir / METADATA_FILE).is_file()
    if output_dir is None and has_metadata and _has_footer(source):
        counts = {
            t["topic_metadata"]["name"]: int(t["message_count"])
            for t in read_metadata(bag_dir).get("topics_with_message_count") or []
        }
        return RecoveryReport(bag_dir, source, True, False, counts)

    if output_dir is None:
        damaged = source.with_name(source.name + ".damaged")
        if damaged.exists():
            raise BagError(f"{damaged} exists: an earlier recovery was interrupted; move it away")
        source.rename(damaged)
        (bag_dir / METADATA_FILE).unlink(missing_ok=True)
        target_dir, read_from = bag_dir, damaged
        writer = BagWriter(target_dir, _allow_existing=True, custom_data=_recovery_note(source))
    else:
        target_dir, read_from = Path(output_dir), source
        writer = BagWriter(target_dir, custom_data=_recovery_note(source))

    schemas: dict[int, Schema] = {}
    channel_map: dict[int, int] = {}
    complete = False
    reason = ""
    seen_any = False
    try:
        for record in _stream_records(read_from):
            seen_any = True
            if isinstance(record, Schema):
                schemas[record.id] = record
            elif isinstance(record, Channel):
                channel_map[record.id] = writer.add_topic(_spec_of(record, schemas))
            elif isinstance(record, Message):
                new_id = channel_map.get(record.channel_id)
                if new_id is None:
                    reason = f"message on unknown channel {record.channel_id}"
                    break
                writer.write(new_id, record.log_time, record.data, record.publish_time)
            elif isinstance(record, Footer):
                complete = True
    except Exception as error:  # truncation, CRC mismatch, undecodable chunk: stop here
        reason = f"{type(error).__name__}: {error}" if str(error) else type(error).__name__
        if not seen_any:
            writer.close()
            raise BagError(f"{read_from}: not a readable MCAP file ({reason})") from error
    summary = writer.close()
    return RecoveryReport(
        bag_dir=target_dir,
        source=read_from,
        was_complete=complete,
        rewritten=True,
        message_counts=summary.counts,
        stopped_reason="" if complete else (reason or "end of file before the footer"),
    )


def _recovery_note(source: Path) -> dict[str, str]:
    return {"fairsep.recovered_from": source.name}


def _has_footer(path: Path) -> bool:
    magic = b"\x89MCAP0\r\n"
    try:
        with path.open("rb") as stream:
            stream.seek(0, os.SEEK_END)
            if stream.tell() < 2 * len(magic):
                return False
            stream.seek(-len(magic), os.SEEK_END)
            return stream.read() == magic
    except OSError:
        return False


def _spec_of(channel: Channel, schemas: Mapping[int, Schema]) -> TopicSpec:
    schema = schemas.get(channel.schema_id)
    if schema is None:
        raise BagError(f"channel {channel.topic} refers to unknown schema {channel.schema_id}")
    return TopicSpec(
        name=channel.topic,
        type=schema.name,
        message_definition=schema.data.decode("utf-8"),
        type_description_hash=channel.metadata.get("topic_type_hash", ""),
        offered_qos_profiles=_load_qos(channel.metadata.get("offered_qos_profiles", "")),
        serialization_format=channel.message_encoding,
    )
