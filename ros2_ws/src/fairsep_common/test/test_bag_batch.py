"""RecordBatch CDR (fairsep_common.bag.batch) against rclpy's own serialiser, both ways; the
buffer's per-topic accounting; the writer's partial mark after a write error."""

from __future__ import annotations

import errno
import io
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from mcap.reader import make_reader
from rclpy.serialization import deserialize_message, serialize_message

from fairsep_common.bag.batch import (
    BatchBuffer,
    BatchError,
    decode_batch,
    encode_batch,
    foreign_topic,
)
from fairsep_common.bag.metadata import (
    MISSING_KEY,
    PARTIAL_KEY,
    BagError,
    TopicSpec,
    read_metadata,
)
from fairsep_common.bag.reader import recorder_foreign
from fairsep_common.bag.recovery import recovered_partial_reason
from fairsep_common.bag.writer import BackgroundBagWriter, BagWriter, MessageBlock
from fairsep_msgs.msg import RecordBatch

ENTRIES: dict[str, Any] = {
    "topics": ["/clock", "/fairsep/state"],
    "topic_first": [3, 0],
    "topic_index": [0, 1, 0],
    "log_time_ns": [1_000_000, 1_000_000, -5],
    "publish_time_ns": [17, 18, 2**62],
    "messages": [b"\x00\x01\x00\x00abcd", b"\x00\x01\x00\x00xyz\x00zz", b""],
}


def rclpy_batch() -> RecordBatch:
    message = RecordBatch()
    message.sequence = 7
    message.topics = ENTRIES["topics"]
    message.topic_first = ENTRIES["topic_first"]
    message.topic_index = ENTRIES["topic_index"]
    message.log_time_ns = ENTRIES["log_time_ns"]
    message.publish_time_ns = ENTRIES["publish_time_ns"]
    message.size = [len(m) for m in ENTRIES["messages"]]
    message.data = b"".join(ENTRIES["messages"])
    return message


def ours() -> bytes:
    return encode_batch(
        7,
        ENTRIES["topics"],
        topic_first=ENTRIES["topic_first"],
        topic_index=ENTRIES["topic_index"],
        log_time_ns=ENTRIES["log_time_ns"],
        publish_time_ns=ENTRIES["publish_time_ns"],
        messages=ENTRIES["messages"],
    )


def test_the_encoding_is_rclpys_but_for_unwritten_padding() -> None:
    theirs = serialize_message(rclpy_batch())
    mine = ours()
    # rmw's serialiser leaves alignment padding unwritten (whatever the buffer held); ours
    # writes zeros there: equal everywhere else.
    assert len(mine) == len(theirs)
    assert all(b in (a, 0) for a, b in zip(theirs, mine, strict=True))
    assert sum(a != b for a, b in zip(theirs, mine, strict=True)) <= 8


def test_rclpy_reads_our_bytes_and_we_read_rclpys() -> None:
    message = deserialize_message(ours(), RecordBatch)
    assert list(message.topics) == ENTRIES["topics"]
    assert list(message.log_time_ns) == ENTRIES["log_time_ns"]
    assert bytes(message.data) == b"".join(ENTRIES["messages"])
    decoded = decode_batch(serialize_message(rclpy_batch()))
    assert decoded.sequence == 7 and decoded.topics == tuple(ENTRIES["topics"])
    assert list(decoded.messages) == ENTRIES["messages"]
    assert list(decoded.publish_time_ns) == ENTRIES["publish_time_ns"]


@pytest.mark.parametrize("cut", [3, 10, 40])
def test_truncated_or_inconsistent_batches_are_refused(cut: int) -> None:
    with pytest.raises(BatchError):
        decode_batch(ours()[:cut])
    message = rclpy_batch()
    message.size = [1, 2, 3]  # not what data holds
    with pytest.raises(BatchError, match="add up"):
        decode_batch(serialize_message(message))


def test_the_buffer_counts_what_it_drops_so_the_reader_sees_the_gap() -> None:
    buffer = BatchBuffer(("/a", "/b"))
    assert buffer.take() is None
    buffer.append(0, 1, 1, b"x", keep=False)  # no recorder listened
    buffer.append(0, 2, 2, b"y", keep=False)
    assert buffer.take() is None
    buffer.append(0, 3, 3, b"z")
    buffer.append(1, 3, 3, b"w")
    first = decode_batch(buffer.take() or b"")
    assert first.sequence == 1 and first.topic_first == (2, 0) and first.messages == (b"z", b"w")
    buffer.append(1, 4, 4, b"v")
    second = decode_batch(buffer.take() or b"")
    assert second.sequence == 2 and second.topic_first == (3, 1) and second.topic_index == (1,)


def test_foreign_topics_live_under_the_record_namespace() -> None:
    assert foreign_topic("/fairsep/gain_set") == "/fairsep/record/foreign/gain_set"


def test_the_foreign_record_reader() -> None:
    key = "fairsep.recorder.foreign"
    assert recorder_foreign({}) is None
    assert recorder_foreign({key: "{}"}) == {}
    assert recorder_foreign({key: '{"/fairsep/state": {"/x 0a": 3}}'}) == {
        "/fairsep/state": {"/x 0a": 3}
    }
    assert recorder_foreign({key: '{"/fairsep/state": {"/x 0a": -1}}'}) is None
    assert recorder_foreign({key: "not json"}) is None


class FailingWriter(BagWriter):
    """A bag writer whose file fills up after ``room`` messages (ENOSPC)."""

    room = 50

    def write(
        self, channel_id: int, log_time_ns: int, data: bytes, publish_time_ns: int = 0
    ) -> None:
        if self.room <= 0:
            raise OSError(errno.ENOSPC, "No space left on device")
        self.room -= 1
        super().write(channel_id, log_time_ns, data, publish_time_ns)


def test_a_write_error_is_reported_at_once_and_leaves_a_readable_bag_marked_partial(
    tmp_path: Path,
) -> None:
    writer = FailingWriter(tmp_path / "bag", chunk_size_bytes=200)
    channel = writer.add_topic(
        TopicSpec(name="/t", type="std_msgs/msg/String", message_definition="")
    )
    errors: list[BaseException] = []
    background = BackgroundBagWriter(writer, poll_period_s=0.001, on_error=errors.append)
    for index in range(100):
        background.put((channel, index, index, b"\x00\x01\x00\x00" + bytes(20)))
    for _ in range(1000):
        if errors:
            break
        background._stop.wait(0.005)
    assert errors and "No space left" in str(errors[0])  # reported by the thread, when it failed
    with pytest.raises(Exception, match="No space left"):
        background.close()
    custom = read_metadata(tmp_path / "bag")["custom_data"]
    assert custom[PARTIAL_KEY] == "true" and "writing failed" in custom[MISSING_KEY]
    assert recovered_partial_reason(custom).startswith("partial: writing failed")
    counts = {
        e["topic_metadata"]["name"]: e["message_count"]
        for e in read_metadata(tmp_path / "bag")["topics_with_message_count"]
    }
    assert 0 < counts["/t"] <= 50  # what the flushed chunks hold, not what was queued


def one_topic_bag(tmp_path: Path) -> tuple[BagWriter, int]:
    """A bag in ``tmp_path`` with one topic, /t, and that topic's channel id."""
    writer = BagWriter(tmp_path / "bag")
    return writer, writer.add_topic(
        TopicSpec(name="/t", type="std_msgs/msg/String", message_definition="")
    )


def polled_writer(
    writer: BagWriter,
    poll: Callable[[], int],
    after_cycle: Callable[[bool], None],
    *,
    durable_period_s: float = 10.0,
    quiet_period_s: float = 0.0,
) -> BackgroundBagWriter:
    """A flush-after-poll BackgroundBagWriter polling ``poll`` every 5 ms (the recorder's
    batch-path configuration, with the test's periods), not started: ``poll`` may name it."""
    return BackgroundBagWriter(
        writer,
        poll_period_s=0.005,
        poll=poll,
        autostart=False,
        flush_after_poll=True,
        durable_period_s=durable_period_s,
        quiet_period_s=quiet_period_s,
        after_cycle=after_cycle,
    )


def test_a_streaming_poll_is_flushed_once_per_durable_period_and_at_once_when_it_pauses(
    tmp_path: Path,
) -> None:
    """flush_after_poll: while every round brings messages, the chunk is closed at most every
    ``durable_period_s`` (each chunk costs memory until the file is finished); a round that
    brings nothing closes it at once; ``after_cycle`` says durable only for what is flushed."""
    writer, channel = one_topic_bag(tmp_path)
    rounds = {"left": 60}
    cycles: list[tuple[int, int, bool]] = []  # (round, chunks flushed, durable)

    def poll() -> int:
        if rounds["left"] <= 0:
            return 0
        rounds["left"] -= 1
        background.put((channel, rounds["left"], 0, b"\x00\x01\x00\x00" + bytes(20)))
        return 1

    def after_cycle(durable: bool) -> None:
        cycles.append((60 - rounds["left"], writer.chunks_flushed, durable))

    background = polled_writer(writer, poll, after_cycle, durable_period_s=0.1)
    background.start()
    for _ in range(400):
        if rounds["left"] <= 0 and cycles and cycles[-1][2]:
            break
        background._stop.wait(0.01)
    background.close()
    streaming = [c for c in cycles if c[0] < 60]
    # 60 rounds of >= 5 ms: 0.3 s or more, at most one flush per 0.1 s while streaming.
    assert streaming and streaming[-1][1] <= 0.3 / 0.1 + 1, streaming[-1]
    assert any(not durable for _, _, durable in streaming)  # taken, not yet flushed
    paused = [c for c in cycles if c[0] == 60]
    assert paused and paused[-1][2]  # the first quiet round flushed what was left
    assert writer.summary().topics[0].message_count == 60


@pytest.mark.parametrize(("quiet_period_s", "paused_cycles_flushed"), [(0.0, True), (0.05, False)])
def test_a_source_that_delivers_every_other_cycle_is_paused_only_without_a_quiet_period(
    tmp_path: Path, quiet_period_s: float, paused_cycles_flushed: bool
) -> None:
    """A source that delivers every other cycle (a batch every 20 ms under a 10 ms poll) is not
    a pause once ``quiet_period_s`` outlasts its gaps: the chunk is then closed only every
    ``durable_period_s``; without it, each empty cycle closes one. After the source stops,
    ``quiet_period_s`` later what was left is flushed."""
    writer, channel = one_topic_bag(tmp_path)
    cycle = {"n": 0}
    delivered = 40

    def poll() -> int:
        cycle["n"] += 1
        if cycle["n"] % 2 or cycle["n"] > 2 * delivered:
            return 0
        background.put((channel, cycle["n"], 0, b"\x00\x01\x00\x00" + bytes(20)))
        return 1

    durable: list[bool] = []
    background = polled_writer(writer, poll, durable.append, quiet_period_s=quiet_period_s)
    background.start()
    for _ in range(400):
        if cycle["n"] > 2 * delivered and durable and durable[-1]:
            break
        background._stop.wait(0.01)
    streaming_chunks = writer.chunks_flushed
    background.close()
    assert writer.summary().topics[0].message_count == delivered
    if paused_cycles_flushed:
        assert streaming_chunks >= delivered // 2, streaming_chunks
    else:
        assert streaming_chunks == 1, streaming_chunks  # only after the source stopped


def test_an_awaited_batch_says_so_both_ways() -> None:
    """``awaited`` (the publisher waits for the recorder's progress past this batch) is read
    back by rclpy and by us, and a byte that is not a bool is refused."""
    message = rclpy_batch()
    message.awaited = True
    assert decode_batch(serialize_message(message)).awaited
    assert not decode_batch(serialize_message(rclpy_batch())).awaited
    buffer = BatchBuffer(("/a",))
    buffer.append(0, 1, 1, b"z")
    data = buffer.take(awaited=True) or b""
    assert deserialize_message(data, RecordBatch).awaited
    with pytest.raises(BatchError, match="not a bool"):
        decode_batch(data[:-1] + b"\x02")


def test_flush_soon_flushes_at_the_end_of_the_cycle_not_a_durable_period_later(
    tmp_path: Path,
) -> None:
    """A source that waits for the writer (flow control) has its batch flushed in the cycle
    that polled it, though ``durable_period_s`` (10 s here) has not passed."""
    writer, channel = one_topic_bag(tmp_path)
    cycles = {"n": 0}

    def poll() -> int:
        cycles["n"] += 1
        background.put((channel, cycles["n"], 0, b"\x00\x01\x00\x00" + bytes(20)))
        if cycles["n"] == 5:
            background.flush_soon()
        return 1  # a source that never pauses

    durable: list[bool] = []
    background = polled_writer(writer, poll, durable.append, quiet_period_s=10.0)
    background.start()
    for _ in range(200):
        if len(durable) >= 8:
            break
        background._stop.wait(0.01)
    background._stop.set()
    background._thread.join()
    writer.close()
    assert durable[:4] == [False] * 4  # streaming, well inside the durable period
    assert durable[4], durable[:8]  # the fifth cycle's poll asked: flushed in that cycle
    assert not any(durable[5:8]), durable[:8]  # and then nothing until the durable period


def _blocks_bag(path: Path, chunk_size_bytes: int, how: str) -> bytes:
    """A bag of three topics written in blocks of 1-40 messages (``how``: ``write`` one by one,
    ``write_many``, ``fallback``: write_many without mcap's internals, ``mixed``: some blocks'
    first message by ``write``, or ``background``: a BackgroundBagWriter fed blocks and single
    messages); returns the .mcap bytes."""
    writer = BagWriter(path / "bag", chunk_size_bytes=chunk_size_bytes)  # same name: same metadata
    if how == "fallback":
        writer._bulk = None
    channels = [
        writer.add_topic(
            TopicSpec(name=f"/t{i}", type="std_msgs/msg/String", message_definition="")
        )
        for i in range(3)
    ]
    background = BackgroundBagWriter(writer, poll_period_s=0.001) if how == "background" else None
    step = 0
    for block_index in range(60):
        size = 1 + (block_index * 7) % 40
        block = MessageBlock(
            [channels[(step + k) % 3] for k in range(size)],
            [10_000 * (step + k) + (k % 2) for k in range(size)],  # not monotonic inside
            [7 * (step + k) for k in range(size)],
            [bytes([k % 256]) * (1 + (step + k) % 90) for k in range(size)],
        )
        step += size
        if background is not None:
            if block_index % 5:
                background.put(block)
            else:  # some as single messages, between the blocks, in order
                for channel, log_ns, publish_ns, data in zip(*block, strict=True):
                    background.put((channel, log_ns, publish_ns, data))
        elif how == "write":
            for channel, log_ns, publish_ns, data in zip(*block, strict=True):
                writer.write(channel, log_ns, data, publish_ns)
        elif how == "mixed" and block_index % 3 == 0:  # mcap's own index first in the chunk
            ids, logs, publishes, datas = block
            writer.write(ids[0], logs[0], datas[0], publishes[0])
            writer.write_many(MessageBlock(ids[1:], logs[1:], publishes[1:], datas[1:]))
        else:
            writer.write_many(block)
        if background is None and block_index % 9 == 0:
            writer.flush()
    if background is not None:
        background.close()
    else:
        writer.close()
    return writer.mcap_path.read_bytes()


@pytest.mark.parametrize("chunk_size_bytes", [1 << 20, 700])
def test_write_many_writes_the_file_writing_one_by_one_writes(
    tmp_path: Path, chunk_size_bytes: int
) -> None:
    """Byte for byte, with chunks that fill up inside a block (700 B): the fast path appends to
    mcap's chunk exactly as mcap's own add_message would, and falls back to it."""
    one_by_one = _blocks_bag(tmp_path / "write", chunk_size_bytes, "write")
    assert _blocks_bag(tmp_path / "many", chunk_size_bytes, "write_many") == one_by_one
    assert _blocks_bag(tmp_path / "fallback", chunk_size_bytes, "fallback") == one_by_one
    assert _blocks_bag(tmp_path / "mixed", chunk_size_bytes, "mixed") == one_by_one
    reader = make_reader(io.BytesIO(one_by_one))
    messages = [
        (c.topic, m.log_time, m.sequence) for _, c, m in reader.iter_messages(log_time_order=False)
    ]
    assert len(messages) == sum(1 + (i * 7) % 40 for i in range(60))
    summary = reader.get_summary()
    assert summary is not None and summary.statistics is not None
    assert summary.statistics.message_count == len(messages)
    per_topic: dict[str, list[int]] = {}
    for topic, _, sequence in messages:
        per_topic.setdefault(topic, []).append(sequence)
    assert all(seq == list(range(len(seq))) for seq in per_topic.values())


def test_a_background_writer_keeps_blocks_and_single_messages_in_order(tmp_path: Path) -> None:
    background = _blocks_bag(tmp_path / "background", 1 << 20, "background")
    reader = make_reader(io.BytesIO(background))
    got = [
        (m.channel_id, m.log_time, m.data) for _, _, m in reader.iter_messages(log_time_order=False)
    ]
    expected_reader = make_reader(io.BytesIO(_blocks_bag(tmp_path / "write", 1 << 20, "write")))
    expected = [
        (m.channel_id, m.log_time, m.data)
        for _, _, m in expected_reader.iter_messages(log_time_order=False)
    ]
    assert got == expected


def test_write_many_refuses_a_block_whose_fields_differ_in_length(tmp_path: Path) -> None:
    writer = BagWriter(tmp_path / "bag")
    channel = writer.add_topic(
        TopicSpec(name="/t", type="std_msgs/msg/String", message_definition="")
    )
    with pytest.raises(BagError, match="differ in length"):
        writer.write_many(MessageBlock([channel, channel], [1, 2], [3], [b"a", b"b"]))
    assert writer.summary().topics[0].message_count == 0
    writer.close()
