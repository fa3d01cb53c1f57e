"""Salvaging an unfinished or damaged MCAP file, and making a killed recording readable again.

:class:`SalvageStream` is the one loop that reads an ``.mcap`` file without its index or footer,
record by record in file order, up to the first truncated, corrupt or inconsistent record. Both
:func:`recover_bag` (which rewrites what it salvaged as a new bag) and the flight reader
(:mod:`fairsep_common.bag.reader`, for a bag rosbags cannot open) read through it. Own loop over
mcap's ``StreamReader``: mcap's ``make_reader`` and rosbags' ``AnyReader`` raise at a truncated or
corrupt record and lose the iteration; this keeps every record before it.
"""

from __future__ import annotations

import os
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path

from mcap.records import Channel, Footer, Message, Schema
from mcap.stream_reader import StreamReader

from fairsep_common.bag.metadata import (
    METADATA_FILE,
    MISSING_KEY,
    PARTIAL_KEY,
    BagError,
    TopicSpec,
    find_mcap_file,
    load_qos,
    read_metadata,
)
from fairsep_common.bag.writer import BagWriter

#: The first bytes of every MCAP file (its magic and major version).
MCAP_MAGIC = b"\x89MCAP0\r\n"

__all__ = [
    "MISSING_KEY",
    "PARTIAL_KEY",
    "RECOVERED_FROM_KEY",
    "RecoveryReport",
    "SalvageStream",
    "recover_bag",
    "recovered_partial_reason",
]

#: Why a salvage stopped when the file simply ends before its footer.
END_BEFORE_FOOTER = "end of file before the footer"
#: ``custom_data`` keys a recovered bag's metadata.yaml carries (the reader marks it partial).
RECOVERED_FROM_KEY = "fairsep.recovered_from"


def _describe(error: BaseException) -> str:
    return f"{type(error).__name__}: {error}" if str(error) else type(error).__name__


@dataclass
class SalvageStream:
    """The schemas, channels and messages of an MCAP file in file order, up to the first bad one.

    Iterating reads the file once from the start in streaming mode (no index or footer needed)
    and yields every :class:`Schema`, :class:`Channel` and :class:`Message` record; it ends
    quietly at the footer, at the end of the file, or at the first incomplete, corrupt
    (CRC mismatch, undecodable chunk) record or message on an unknown channel, and says why.

    Attributes:
        path: the ``.mcap`` file.
        schemas: schema records met so far, by id.
        channels: channel records met so far, by id.
        complete: the footer was reached.
        stopped_reason: why reading ended early (``""`` if it did not).
        records_read: records of any kind read so far (the file's header included).
    """

    path: Path
    schemas: dict[int, Schema] = field(default_factory=dict)
    channels: dict[int, Channel] = field(default_factory=dict)
    complete: bool = False
    stopped_reason: str = ""
    records_read: int = 0

    def __iter__(self) -> Iterator[Schema | Channel | Message]:
        try:
            with self.path.open("rb") as stream:
                for record in StreamReader(stream, validate_crcs=True).records:
                    self.records_read += 1
                    if isinstance(record, Message):
                        if record.channel_id not in self.channels:
                            self.stopped_reason = f"message on unknown channel {record.channel_id}"
                            return
                        yield record
                    elif isinstance(record, Schema):
                        self.schemas[record.id] = record
                        yield record
                    elif isinstance(record, Channel):
                        self.channels[record.id] = record
                        yield record
                    elif isinstance(record, Footer):
                        self.complete = True
        except Exception as error:  # truncation, CRC mismatch, undecodable chunk: stop here
            self.stop(error)

    def stop(self, error: BaseException) -> None:
        """End the salvage here because of ``error`` (e.g. a record the consumer cannot take)."""
        self.stopped_reason = _describe(error)

    @property
    def end_reason(self) -> str:
        """Why the salvage ended before the footer (``""`` once the footer was read)."""
        return "" if self.complete else (self.stopped_reason or END_BEFORE_FOOTER)

    def check_readable(self, error_type: type[BagError] = BagError) -> None:
        """Raise ``error_type`` when not even the file's first record could be read."""
        if not self.records_read and self.stopped_reason:
            raise error_type(f"{self.path}: not a readable MCAP file ({self.stopped_reason})")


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


def _refuse_before_any_change(source: Path) -> None:
    """Refuse a ``.mcap`` that is a symlink or does not start with the MCAP magic, before any
    file is renamed or written: recovery renames and rewrites the bag's own file, and through a
    link it would act on a file elsewhere (or on a device such as /dev/zero)."""
    if source.is_symlink():
        raise BagError(
            f"{source} is a symlink: recover-bag rewrites only a regular file inside the bag"
            " (copy the target into the bag first)"
        )
    try:
        with source.open("rb") as stream:
            head = stream.read(len(MCAP_MAGIC))
    except OSError as error:
        raise BagError(f"cannot read {source}: {error.strerror or error}") from None
    if head != MCAP_MAGIC:
        raise BagError(f"{source}: not an MCAP file (no MCAP magic); nothing changed")


def recover_bag(bag_dir: Path | str, output_dir: Path | str | None = None) -> RecoveryReport:
    """Make a killed or unfinished recording readable again.

    Reads the bag's ``.mcap`` through :class:`SalvageStream` and keeps every record up to the
    first incomplete or corrupt one: every complete chunk the writer flushed survives. A bag
    that already has its footer and a readable ``metadata.yaml`` is left alone.

    The rewritten bag's ``metadata.yaml`` says what happened in its ``custom_data``:
    ``fairsep.recovered_from`` (the file read), ``fairsep.partial`` (``true`` when records were
    lost: the source ended before its footer) and ``fairsep.missing`` (what is missing: the
    records after the cut and why the read stopped; a lost or garbage ``metadata.yaml``). The
    flight reader marks such a bag partial (:func:`recovered_partial_reason`).

    Args:
        bag_dir: the bag directory to recover.
        output_dir: write the recovered bag here (a new directory), leaving ``bag_dir``
            untouched. By default the bag is recovered in place: the damaged file is kept as
            ``<file>.damaged`` next to the rewritten ``.mcap`` and the new ``metadata.yaml``.

    Raises:
        BagError: no ``.mcap`` file, a ``.mcap`` that is a symlink or not a regular file, or not
            even the file's header is readable; nothing in the bag is changed then.
    """
    bag_dir = Path(bag_dir)
    if not bag_dir.is_dir():
        raise BagError(f"{bag_dir}: not a bag directory")
    source = find_mcap_file(bag_dir)
    _refuse_before_any_change(source)
    metadata_problem = _metadata_problem(bag_dir, source)
    if output_dir is None and not metadata_problem and _has_footer(source):
        counts = _metadata_counts(bag_dir)
        assert counts is not None  # _metadata_problem checked them
        return RecoveryReport(bag_dir, source, True, False, counts)

    if output_dir is None:
        damaged = source.with_name(source.name + ".damaged")
        if damaged.exists():
            raise BagError(f"{damaged} exists: an earlier recovery was interrupted; move it away")
        source.rename(damaged)
        (bag_dir / METADATA_FILE).unlink(missing_ok=True)
        target_dir, read_from = bag_dir, damaged
        writer = BagWriter(target_dir, allow_existing=True, custom_data=_recovery_note(source))
    else:
        target_dir, read_from = Path(output_dir), source
        writer = BagWriter(target_dir, custom_data=_recovery_note(source))

    salvage = SalvageStream(read_from)
    channel_map: dict[int, int] = {}
    last_log_ns: dict[str, int] = {}
    try:
        for record in salvage:
            if isinstance(record, Channel):
                channel_map[record.id] = writer.add_topic(_spec_of(record, salvage.schemas))
            elif isinstance(record, Message):
                new_id = channel_map[record.channel_id]
                writer.write(new_id, record.log_time, record.data, record.publish_time)
                topic = salvage.channels[record.channel_id].topic
                last_log_ns[topic] = max(last_log_ns.get(topic, 0), record.log_time)
    except Exception as error:  # a record the new bag cannot take ends the salvage too
        salvage.stop(error)
    try:
        salvage.check_readable()
    except BagError:
        writer.close()
        raise
    # Partial = records were lost (no footer reached). A lost or garbage metadata.yaml alone
    # loses nothing the rewritten metadata does not restore; it is still noted.
    missing = [text for text in (metadata_problem, _missing_records(salvage, last_log_ns)) if text]
    writer.custom_data.update(
        {
            PARTIAL_KEY: "false" if salvage.complete else "true",
            MISSING_KEY: "; ".join(missing),
        }
    )
    summary = writer.close()
    return RecoveryReport(
        bag_dir=target_dir,
        source=read_from,
        was_complete=salvage.complete,
        rewritten=True,
        message_counts=summary.counts,
        stopped_reason=salvage.end_reason,
    )


def _recovery_note(source: Path) -> dict[str, str]:
    return {RECOVERED_FROM_KEY: source.name}


#: Keys of rosbag2 metadata a reader needs (rosbags refuses the bag without them).
_REQUIRED_METADATA = (
    "version",
    "storage_identifier",
    "relative_file_paths",
    "duration",
    "starting_time",
    "message_count",
    "topics_with_message_count",
)


def _metadata_problem(bag_dir: Path, source: Path) -> str:
    """What is wrong with the bag's metadata.yaml (``""``: present, readable, describes source)."""
    if not (bag_dir / METADATA_FILE).is_file():
        return f"{METADATA_FILE} (the recorder did not finish; rewritten from what was read)"
    try:
        info = read_metadata(bag_dir)
    except BagError as error:
        return f"a readable {METADATA_FILE} ({error})"
    absent = [key for key in _REQUIRED_METADATA if key not in info]
    if absent:
        return f"a complete {METADATA_FILE} (no {', '.join(absent)}; rewritten)"
    if info["relative_file_paths"] != [source.name]:
        return f"a {METADATA_FILE} naming {source.name} (it names {info['relative_file_paths']!r})"
    if _metadata_counts(bag_dir) is None:
        return f"a {METADATA_FILE} with its topics' message counts (rewritten)"
    return ""


def _metadata_counts(bag_dir: Path) -> dict[str, int] | None:
    """Messages per topic as metadata.yaml lists them, or None when it does not say."""
    try:
        counts: dict[str, int] = {}
        for entry in read_metadata(bag_dir).get("topics_with_message_count") or []:
            counts[str(entry["topic_metadata"]["name"])] = int(entry["message_count"])
    except (BagError, KeyError, TypeError, ValueError, AttributeError):
        return None
    return counts


def _missing_records(salvage: SalvageStream, last_log_ns: Mapping[str, int]) -> str:
    """What the salvage could not read (``""`` when it reached the footer), and where each
    topic's recovered messages end (their latest log time)."""
    if salvage.complete:
        return ""
    text = (
        f"every record after the first {salvage.records_read} (the index, the footer and any"
        f" message written later): {salvage.end_reason}"
    )
    if last_log_ns:
        ends = ", ".join(f"{topic} {ns * 1e-9:.3f} s" for topic, ns in sorted(last_log_ns.items()))
        text += f"; the last message recovered was logged at, per topic: {ends}"
    return text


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
        offered_qos_profiles=load_qos(channel.metadata.get("offered_qos_profiles", "")),
        serialization_format=channel.message_encoding,
    )


def recovered_partial_reason(custom_data: Mapping[str, object]) -> str:
    """Why a bag written by :func:`recover_bag` is partial, from its metadata ``custom_data``.

    ``""`` for a bag that was not recovered, or whose source was complete (footer and
    metadata.yaml present). A recovered bag written before these keys existed counts as partial.
    A bag the recorder marked partial itself (its writing failed: ``fairsep.partial`` true
    without ``fairsep.recovered_from``) is partial too.
    """
    if RECOVERED_FROM_KEY not in custom_data:
        if str(custom_data.get(PARTIAL_KEY, "")).lower() == "true":
            return f"partial: {custom_data.get(MISSING_KEY) or 'what is missing is unknown'}"
        return ""
    if str(custom_data.get(PARTIAL_KEY, "true")).lower() == "false":
        return ""
    missing = str(custom_data.get(MISSING_KEY, "")) or "what followed the cut is unknown"
    return f"recovered from {custom_data[RECOVERED_FROM_KEY]}; missing: {missing}"
