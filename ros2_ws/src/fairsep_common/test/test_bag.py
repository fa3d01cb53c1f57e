"""fairsep_common.bag without ROS: definitions, metadata, writing, salvaging and recovery."""

from __future__ import annotations

import json
import shutil
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from mcap.reader import make_reader
from mcap.records import Message
from mcap.stream_reader import StreamReader
from mcap_ros2.decoder import DecoderFactory
from rosbags.highlevel import AnyReader
from rosbags.interfaces import ConnectionExtRosbag2
from rosbags.rosbag2 import Reader as Rosbag2Reader
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from fairsep_common.bag.chunk_reader import ChunkReadError, read_messages
from fairsep_common.bag.definitions import (
    SEPARATOR,
    MessageDefinitionError,
    MessageDefinitionSource,
)
from fairsep_common.bag.metadata import (
    METADATA_FILE,
    BagError,
    TopicSpec,
    dump_qos,
    load_qos,
    qos_profile,
    read_metadata,
)
from fairsep_common.bag.reader import read_flight
from fairsep_common.bag.recovery import SalvageStream, recover_bag
from fairsep_common.bag.writer import BackgroundBagWriter, BagWriter

REPO = Path(__file__).resolve().parents[4]
FAIRSEP_MSG_INSTALLED = REPO / "ros2_ws" / "install" / "fairsep_msgs" / "share" / "fairsep_msgs"
#: The built share (with .json type descriptions) if the workspace is built, else the sources.
FAIRSEP_MSG_SHARE = (
    FAIRSEP_MSG_INSTALLED
    if FAIRSEP_MSG_INSTALLED.is_dir()
    else REPO / "ros2_ws" / "src" / "fairsep_msgs"
)
STATE = "fairsep_msgs/msg/VehicleState"
SEPARATION = "fairsep_msgs/msg/SeparationEvent"


def share_dir_of(package: str) -> Path | None:
    """fairsep_msgs from the source tree, the ROS 2 wheels' packages from the venv."""
    if package == "fairsep_msgs":
        return FAIRSEP_MSG_SHARE
    candidate = Path(sys.prefix) / "share" / package
    return candidate if candidate.is_dir() else None


@pytest.fixture(scope="module")
def definitions() -> MessageDefinitionSource:
    return MessageDefinitionSource(share_dir_of)


@pytest.fixture(scope="module")
def typestore(definitions: MessageDefinitionSource) -> Any:
    """A rosbags typestore with the fairsep types, registered from the .msg files."""
    store = get_typestore(Stores.ROS2_KILTED)
    for name in (STATE, SEPARATION):
        store.register(get_types_from_msg(definitions.msg_text(name), name))
    return store


def state_message(typestore: Any, step: int) -> Any:
    types = typestore.types
    header = types["std_msgs/msg/Header"](
        stamp=types["builtin_interfaces/msg/Time"](sec=step // 1000, nanosec=step % 1000),
        frame_id="body",
    )
    values = {f: 0.001 * step + k for k, f in enumerate(["omega_z", "alpha", "pitch"])}
    return types[STATE](
        header=header,
        step=step,
        flight_path_angle=0.1,
        speed=1800.0,
        altitude=25_000.0,
        downrange=float(step),
        mach=6.0,
        dynamic_pressure=5.0e4,
        delta_e=-0.01,
        configuration=1 + step % 2,
        separation_phase=step % 6,
        flown_command_step=max(step - 1, 0),
        flown_command_held=step % 3 == 0,
        **values,
    )


def spec(definitions: MessageDefinitionSource, topic: str, type_name: str) -> TopicSpec:
    return TopicSpec(
        name=topic,
        type=type_name,
        message_definition=definitions.definition(type_name),
        type_description_hash=definitions.type_hash(type_name),
        offered_qos_profiles=(qos_profile(depth=10),),
    )


def write_states(
    bag_dir: Path,
    definitions: MessageDefinitionSource,
    typestore: Any,
    count: int,
    chunk_size_bytes: int = 4096,
) -> tuple[BagWriter, list[bytes]]:
    writer = BagWriter(bag_dir, chunk_size_bytes=chunk_size_bytes)
    channel = writer.add_topic(spec(definitions, "/fairsep/state", STATE))
    payloads = [typestore.serialize_cdr(state_message(typestore, k), STATE) for k in range(count)]
    for k, data in enumerate(payloads):
        writer.write(channel, 1_000_000_000 + k * 1_000_000, bytes(data), publish_time_ns=k)
    return writer, [bytes(p) for p in payloads]


def stream_messages(path: Path) -> list[bytes]:
    """Message payloads readable from an (unfinished) MCAP file, in file order."""
    found: list[bytes] = []
    try:
        with path.open("rb") as stream:
            for record in StreamReader(stream, validate_crcs=True).records:
                if isinstance(record, Message):
                    found.append(record.data)
    except Exception:
        pass
    return found


def test_definition_concatenates_dependencies_once(definitions: MessageDefinitionSource) -> None:
    text = definitions.definition(STATE)
    assert text.startswith(definitions.msg_text(STATE).rstrip("\n"))
    sections = text.split(SEPARATOR + "\n")
    assert [s.splitlines()[0] for s in sections[1:]] == [
        "MSG: std_msgs/Header",
        "MSG: builtin_interfaces/Time",
    ]
    diagnostics = definitions.definition("diagnostic_msgs/msg/DiagnosticArray")
    assert "MSG: diagnostic_msgs/DiagnosticStatus" in diagnostics
    assert "MSG: diagnostic_msgs/KeyValue" in diagnostics  # same-package type without prefix
    assert definitions.type_hash("rosgraph_msgs/msg/Clock").startswith("RIHS01_")


def installed_hash(share: Path, type_name: str) -> str:
    """The RIHS01 hash rosidl wrote into the installed ``.json`` type description."""
    name = type_name.rsplit("/", 1)[1]
    hashes = json.loads((share / "msg" / f"{name}.json").read_text())["type_hashes"]
    return next(str(h["hash_string"]) for h in hashes if h["type_name"] == type_name)


def test_type_hashes_are_the_installed_ones(definitions: MessageDefinitionSource) -> None:
    """rosbags' hash_rihs01 gives what rosidl installed (what ROS 2 tools compare against)."""
    shares = {"fairsep_msgs": FAIRSEP_MSG_INSTALLED}
    names = [
        "rosgraph_msgs/msg/Clock",
        "diagnostic_msgs/msg/DiagnosticArray",
        "std_msgs/msg/String",
    ]
    if FAIRSEP_MSG_INSTALLED.is_dir():
        names += [
            f"fairsep_msgs/msg/{p.stem}" for p in sorted(FAIRSEP_MSG_INSTALLED.glob("msg/*.json"))
        ]
    assert names
    for type_name in names:
        package = type_name.split("/")[0]
        share = shares.get(package) or Path(sys.prefix) / "share" / package
        assert definitions.type_hash(type_name) == installed_hash(share, type_name), type_name


def test_qos_text_round_trips() -> None:
    profiles = (
        qos_profile(depth=1, durability="TRANSIENT_LOCAL", deadline_ns=1_500_000_000),
        qos_profile(history="keep_all", reliability="best_effort"),
    )
    text = dump_qos(profiles)
    assert load_qos(text) == profiles
    first = yaml.safe_load(text)[0]
    assert first["durability"] == "transient_local"
    assert first["deadline"] == {"sec": 1, "nsec": 500_000_000}
    assert load_qos("") == ()
    with pytest.raises(BagError, match="offered_qos_profiles"):
        load_qos("- {depth: 3}")


def test_unknown_type_is_a_clear_error(definitions: MessageDefinitionSource) -> None:
    with pytest.raises(MessageDefinitionError, match="no_such_pkg"):
        definitions.definition("no_such_pkg/msg/Thing")
    with pytest.raises(MessageDefinitionError, match="not of the form"):
        definitions.definition("Thing")


def test_refuses_existing_non_empty_directory(tmp_path: Path) -> None:
    (tmp_path / "old.txt").write_text("keep me")
    with pytest.raises(BagError, match="not empty"):
        BagWriter(tmp_path)
    assert (tmp_path / "old.txt").read_text() == "keep me"


def test_bag_opens_with_three_readers(
    tmp_path: Path, definitions: MessageDefinitionSource, typestore: Any
) -> None:
    bag = tmp_path / "bag"
    writer, payloads = write_states(bag, definitions, typestore, 300)
    writer.add_topic(spec(definitions, "/fairsep/separation", SEPARATION))  # no messages
    summary = writer.close()
    assert summary.counts == {"/fairsep/state": 300, "/fairsep/separation": 0}

    # rosbags: the fairsep types come from the bag's own schemas, not the default store.
    default_store = get_typestore(Stores.ROS2_KILTED)
    assert STATE not in default_store.types
    with AnyReader([bag], default_typestore=default_store) as reader:
        raw_messages = [(c, bytes(raw)) for c, _, raw in reader.messages()]
        decoded: list[Any] = [reader.deserialize(raw, c.msgtype) for c, raw in raw_messages]
    assert [raw for _, raw in raw_messages] == payloads
    assert [m.step for m in decoded] == list(range(300))
    assert decoded[7].header.frame_id == "body"
    assert decoded[7].downrange == 7.0

    # mcap + mcap-ros2-support: decoding purely from the schemas in the file.
    with (bag / summary.mcap_file).open("rb") as stream:
        mcap = make_reader(stream, decoder_factories=[DecoderFactory()])
        header = mcap.get_header()
        stats = mcap.get_summary()
        steps = [m.step for _, _, _, m in mcap.iter_decoded_messages()]
    assert header.profile == "ros2"
    assert stats is not None and stats.statistics is not None
    assert stats.statistics.chunk_count > 1
    assert steps == list(range(300))

    # rosbags' rosbag2 reader parses metadata.yaml (version check, QoS, counts).
    with Rosbag2Reader(bag) as rosbag2_reader:
        assert rosbag2_reader.message_count == 300
        extension = rosbag2_reader.connections[0].ext
        assert isinstance(extension, ConnectionExtRosbag2)
        assert extension.offered_qos_profiles[0].depth == 10
        assert rosbag2_reader.duration == 299_000_000 + 1


def test_metadata_has_every_rosbag2_v9_field(
    tmp_path: Path, definitions: MessageDefinitionSource, typestore: Any
) -> None:
    """The fields rosbag2 (Jazzy/Kilted, version 9) requires when it parses metadata.yaml."""
    writer, _ = write_states(tmp_path / "bag", definitions, typestore, 10)
    writer.close()
    info = read_metadata(tmp_path / "bag")
    assert info["version"] == 9
    assert info["storage_identifier"] == "mcap"
    assert info["relative_file_paths"] == ["bag_0.mcap"]
    assert info["duration"] == {"nanoseconds": 9_000_000}
    assert info["starting_time"] == {"nanoseconds_since_epoch": 1_000_000_000}
    assert info["message_count"] == 10
    assert info["compression_format"] == "" and info["compression_mode"] == ""
    assert info["custom_data"] == {}
    assert info["ros_distro"] == "kilted"
    assert info["files"] == [
        {
            "path": "bag_0.mcap",
            "starting_time": {"nanoseconds_since_epoch": 1_000_000_000},
            "duration": {"nanoseconds": 9_000_000},
            "message_count": 10,
        }
    ]
    (topic,) = info["topics_with_message_count"]
    assert topic["message_count"] == 10
    metadata = topic["topic_metadata"]
    assert metadata["name"] == "/fairsep/state"
    assert metadata["type"] == STATE
    assert metadata["serialization_format"] == "cdr"
    assert metadata["type_description_hash"] == definitions.type_hash(STATE)
    (qos,) = metadata["offered_qos_profiles"]
    assert set(qos) == {
        "history",
        "depth",
        "reliability",
        "durability",
        "deadline",
        "lifespan",
        "liveliness",
        "liveliness_lease_duration",
        "avoid_ros_namespace_conventions",
    }
    assert qos["deadline"] == {"sec": 0, "nsec": 0}


def test_finished_chunks_reach_the_os_before_close(
    tmp_path: Path, definitions: MessageDefinitionSource, typestore: Any
) -> None:
    # 211 states: not a whole number of 4 kB chunks, so the last chunk is still open
    writer, payloads = write_states(tmp_path / "bag", definitions, typestore, 211)
    on_disk = stream_messages(writer.mcap_path)  # read while the writer still holds the file
    assert 0 < len(on_disk) < 211
    assert on_disk == payloads[: len(on_disk)]
    writer.flush()
    assert stream_messages(writer.mcap_path) == payloads
    writer.close()


def test_truncated_file_recovers_to_a_prefix(
    tmp_path: Path, definitions: MessageDefinitionSource, typestore: Any
) -> None:
    writer, payloads = write_states(tmp_path / "bag", definitions, typestore, 500)
    writer.flush()
    size = writer.mcap_path.stat().st_size
    recovered_counts = []
    for fraction in (0.3, 0.61, 0.97):
        killed = tmp_path / f"killed_{fraction}"
        killed.mkdir()
        data = writer.mcap_path.read_bytes()[: int(size * fraction)]
        (killed / "killed_0.mcap").write_bytes(data)
        report = recover_bag(killed)
        assert report.rewritten and not report.was_complete
        assert report.stopped_reason
        assert (killed / "killed_0.mcap.damaged").read_bytes() == data
        with AnyReader([killed]) as reader:
            got = [bytes(raw) for _, _, raw in reader.messages()]
        assert got == payloads[: len(got)]
        assert report.message_count == len(got)
        recovered_counts.append(len(got))
    assert 0 < recovered_counts[0] < recovered_counts[1] < recovered_counts[2] < 500
    writer.close()


def test_salvage_stream_reads_a_prefix_and_says_why_it_stopped(
    tmp_path: Path, definitions: MessageDefinitionSource, typestore: Any
) -> None:
    writer, payloads = write_states(tmp_path / "bag", definitions, typestore, 300)
    writer.flush()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(writer.mcap_path.read_bytes()[: writer.mcap_path.stat().st_size // 2])
    salvage = SalvageStream(cut)
    got = [r.data for r in salvage if isinstance(r, Message)]
    assert 0 < len(got) < 300 and got == payloads[: len(got)]
    assert not salvage.complete and salvage.end_reason
    assert [c.topic for c in salvage.channels.values()] == ["/fairsep/state"]
    writer.close()
    whole = SalvageStream(writer.mcap_path)
    assert sum(isinstance(r, Message) for r in whole) == 300
    assert whole.complete and whole.end_reason == ""
    garbage = tmp_path / "garbage.mcap"
    garbage.write_bytes(b"not an mcap file")
    unreadable = SalvageStream(garbage)
    assert list(unreadable) == []
    with pytest.raises(BagError, match="not a readable MCAP file"):
        unreadable.check_readable()


def test_complete_file_without_metadata_recovers_everything(
    tmp_path: Path, definitions: MessageDefinitionSource, typestore: Any
) -> None:
    writer, payloads = write_states(tmp_path / "bag", definitions, typestore, 50)
    writer.close()
    (tmp_path / "bag" / METADATA_FILE).unlink()
    out = tmp_path / "recovered"
    report = recover_bag(tmp_path / "bag", out)
    assert report.was_complete and report.message_count == 50
    assert not (tmp_path / "bag" / METADATA_FILE).exists()  # the source is left untouched
    with AnyReader([out]) as reader:
        assert [bytes(raw) for _, _, raw in reader.messages()] == payloads
    again = recover_bag(out)
    assert not again.rewritten and again.message_count == 50


def test_background_writer_writes_everything_put(
    tmp_path: Path, definitions: MessageDefinitionSource, typestore: Any
) -> None:
    background = BackgroundBagWriter(
        BagWriter(tmp_path / "bag", chunk_size_bytes=2048), flush_period_s=0.05
    )
    channel = background.add_topic(spec(definitions, "/fairsep/state", STATE))
    payloads = [
        bytes(typestore.serialize_cdr(state_message(typestore, k), STATE)) for k in range(1000)
    ]
    for k, data in enumerate(payloads):
        background.put((channel, k, 0, data))
    summary = background.close()
    assert summary.counts == {"/fairsep/state": 1000}
    with AnyReader([tmp_path / "bag"]) as reader:
        assert [bytes(raw) for _, _, raw in reader.messages()] == payloads
    metadata = yaml.safe_load((tmp_path / "bag" / METADATA_FILE).read_text())
    assert metadata["rosbag2_bagfile_information"]["message_count"] == 1000


def test_background_writer_reports_a_failed_write(
    tmp_path: Path, definitions: MessageDefinitionSource
) -> None:
    background = BackgroundBagWriter(BagWriter(tmp_path / "bag"), flush_period_s=0.05)
    background.add_topic(spec(definitions, "/fairsep/state", STATE))
    background.put((99, 0, 0, b"unknown channel"))
    with pytest.raises(BagError, match="failed"):
        background.close()
    shutil.rmtree(tmp_path / "bag")


def test_time_series_are_read_in_stamp_order_not_arrival_order(
    tmp_path: Path, definitions: MessageDefinitionSource, typestore: Any
) -> None:
    """A reliable sample repaired after a loss arrives after newer ones: read in arrival order,
    a ControllerStatus 460 steps late looked like a controller restart to ``analyze``."""
    status_type = "fairsep_msgs/msg/ControllerStatus"
    typestore.register(get_types_from_msg(definitions.msg_text(status_type), status_type))
    types = typestore.types
    writer, _ = write_states(tmp_path / "bag", definitions, typestore, 100)
    channel = writer.add_topic(spec(definitions, "/fairsep/controller_status", status_type))
    arrival = [10, 30, 20, 40]  # the status of step 20 arrives after the one of step 30
    for position, step in enumerate(arrival):
        time_type = types["builtin_interfaces/msg/Time"]
        status = types[status_type](
            header=types["std_msgs/msg/Header"](
                stamp=time_type(sec=0, nanosec=step * 1_000_000), frame_id=""
            ),
            active_mode=1,
            gain_set_id="x",
            lyapunov_value=float(step),
            saturated=False,
            mode_mismatch=False,
            late_steps=0,
            missed_steps=0,
            rejected_states=0,
            switch_count=0,
            separation_phase=0,
            last_switch_time=time_type(sec=0, nanosec=0),
            states_answered=step + 1,
            refused_foreign=0,
            refused_out_of_order=0,
            refused_phase=0,
            integrator_state=np.array([0.001 * step]),
        )
        data = bytes(typestore.serialize_cdr(status, status_type))
        writer.write(channel, 2_000_000_000 + position, data, publish_time_ns=position)
    writer.close()
    log = read_flight(tmp_path / "bag")
    assert log.status_states_answered.tolist() == [11, 21, 31, 41]
    assert log.status_lyapunov.tolist() == [10.0, 20.0, 30.0, 40.0]
    assert log.last_status is not None and int(log.last_status.states_answered) == 41


@pytest.mark.parametrize("compression", ["zstd", "lz4", "none"])
def test_the_one_pass_reader_gives_every_message_with_its_times(
    tmp_path: Path, definitions: MessageDefinitionSource, typestore: Any, compression: str
) -> None:
    """Across many chunks and each compression: the payloads, log and publish times written."""
    writer = BagWriter(tmp_path / "bag", chunk_size_bytes=4096, compression=compression)
    channel = writer.add_topic(spec(definitions, "/fairsep/state", STATE))
    other = writer.add_topic(spec(definitions, "/elsewhere/state", STATE))
    payloads = [
        bytes(typestore.serialize_cdr(state_message(typestore, k), STATE)) for k in range(300)
    ]
    for k, data in enumerate(payloads):
        writer.write(channel, 1_000_000_000 + k * 1_000_000, data, publish_time_ns=k)
        writer.write(other, 1_000_000_000 + k * 1_000_000, data, publish_time_ns=k)
    writer.close()
    (mcap_path,) = sorted((tmp_path / "bag").glob("*.mcap"))
    found = read_messages(mcap_path, [STATE], keep_topic=lambda topic: topic == "/fairsep/state")
    assert found.raws[STATE] == payloads
    assert found.publish_times_ns[STATE].tolist() == list(range(300))
    assert found.log_times_ns[STATE].tolist() == [1_000_000_000 + k * 1_000_000 for k in range(300)]
    assert found.counts == {"/fairsep/state": 300, "/elsewhere/state": 300}
    assert STATE in found.schemas and STATE in found.types_present
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(mcap_path.read_bytes()[: mcap_path.stat().st_size // 2])
    with pytest.raises(ChunkReadError):
        read_messages(cut, [STATE])
