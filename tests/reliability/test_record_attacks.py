"""Attacks on the record: forged messages in a bag, and what ``analyze`` makes of them.

A real 2 s flight is recorded once; each test copies its bag message by message with a plain
writer (no recorder, so no ``fairsep.recorder.foreign`` record) and adds forged messages the
way a hostile process on the loop topics would have had them recorded. The analysis must use
only the controller's GainSet and ControllerStatus and the simulator's states, separation
events and clock, give the genuine figures, and name what it set aside; ``analyze`` exits 4
where the verdict depends on it.
"""

from __future__ import annotations

import json
import subprocess
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from mcap.reader import make_reader
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from fairsep_analysis.analysis import analyze_flight
from fairsep_common.bag.metadata import TopicSpec
from fairsep_common.bag.reader import RECORDER_FOREIGN_KEY, format_summary, read_flight, summarise
from fairsep_common.bag.writer import BagWriter
from fairsep_common.exit_codes import EXIT_INCOMPLETE, EXIT_OK
from fairsep_common.ros.topics import (
    CLOCK_TOPIC,
    CONTROLLER_STATUS_TOPIC,
    GAIN_SET_TOPIC,
    SEPARATION_TOPIC,
    STATE_TOPIC,
)
from ros_harness import INSTALL_DIR, fly_scenario

ANALYZE = INSTALL_DIR / "fairsep_analysis" / "lib" / "fairsep_analysis" / "analyze"
NONLINEAR = "separation-nonlinear"
#: (topic, log time [ns], serialized message) of one message to write.
Record = tuple[str, int, bytes]
#: Called per recorded message with (topic, log time, data, typestore); returns what to write.
Inject = Callable[[str, int, bytes, Any], list[Record]]


@pytest.fixture(scope="module")
def flight(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A real 2 s flight of the default scenario, separation at 0.5 s (its bag directory)."""
    return fly_scenario(tmp_path_factory.mktemp("flight"), NONLINEAR, 2.0, 0.5) / "bag"


@pytest.fixture(scope="module")
def clean(flight: Path) -> dict[str, Any]:
    """The metrics of the untouched flight."""
    return analyze_flight(read_flight(flight)).metrics


def _messages(bag: Path) -> Iterator[tuple[Any, Any, Any]]:
    (mcap_path,) = sorted(bag.glob("*.mcap"))
    with mcap_path.open("rb") as stream:
        yield from make_reader(stream).iter_messages(log_time_order=True)


class Codec:
    """Reads messages with the source bag's definitions, writes them with the target's."""

    def __init__(self, definitions: dict[str, str], edited: dict[str, str]) -> None:
        self.read = get_typestore(Stores.EMPTY)
        self.write = get_typestore(Stores.EMPTY)
        for name, text in definitions.items():
            self.read.register(get_types_from_msg(text, name))
            self.write.register(get_types_from_msg(edited.get(name, text), name))
        self.types = self.write.types

    def deserialize_cdr(self, data: bytes, kind: str) -> Any:
        return self.read.deserialize_cdr(data, kind)

    def serialize_cdr(self, message: Any, kind: str) -> Any:
        return self.write.serialize_cdr(message, kind)


def forge(
    source: Path,
    target: Path,
    inject: Inject,
    edit_definition: dict[str, str] | None = None,
    custom_data: dict[str, str] | None = None,
) -> Path:
    """Copy ``source`` to ``target`` with a plain writer, ``inject`` deciding what is written;
    ``edit_definition`` {type: definition} stores (and writes with) other definitions."""
    definitions: dict[str, str] = {}
    for schema, _channel, _message in _messages(source):
        if schema is not None:
            definitions.setdefault(schema.name, schema.data.decode("utf-8"))
    edited = edit_definition or {}
    typestore = Codec(definitions, edited)
    writer = BagWriter(target, custom_data=custom_data)
    channels: dict[str, int] = {}
    for schema, channel, message in _messages(source):
        if channel.topic not in channels:
            channels[channel.topic] = writer.add_topic(
                TopicSpec(
                    name=channel.topic,
                    type=schema.name,
                    message_definition=edited.get(schema.name, definitions[schema.name]),
                    type_description_hash=channel.metadata.get("topic_type_hash", ""),
                )
            )
        for topic, log_time, data in inject(
            channel.topic, message.log_time, message.data, typestore
        ):
            writer.write(channels[topic], log_time, data, log_time)
    writer.close()
    return target


def _edit(typestore: Any, data: bytes, kind: str, **fields: Any) -> bytes:
    """``data`` deserialised, ``fields`` set, serialised again."""
    message = typestore.deserialize_cdr(data, kind)
    for name, value in fields.items():
        setattr(message, name, value)
    return bytes(typestore.serialize_cdr(message, kind))


def _stamp(typestore: Any, t_s: float) -> Any:
    ns = round(t_s * 1e9)
    return typestore.types["builtin_interfaces/msg/Time"](sec=ns // 10**9, nanosec=ns % 10**9)


def _analyze(bag: Path, out: Path) -> tuple[int, str]:
    result = subprocess.run(
        [str(ANALYZE), str(bag), "--out", str(out), "--no-figures"],
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    return result.returncode, result.stdout + result.stderr


def _findings(metrics: dict[str, Any]) -> dict[str, dict[str, Any]]:
    return {f["key"]: f for f in metrics["record"]["findings"]}


def test_a_forged_second_gain_set_is_not_the_certificate_checked(
    flight: Path, clean: dict[str, Any], tmp_path: Path
) -> None:
    """A latched GainSet with P = 0 published mid-run: the certificate stays the flown one."""
    forged_at: list[int] = []

    def inject(topic: str, log_time: int, data: bytes, typestore: Any) -> list[Record]:
        out = [(topic, log_time, data)]
        if topic == GAIN_SET_TOPIC and not forged_at:
            forged_at.append(log_time)
            message = typestore.deserialize_cdr(data, "fairsep_msgs/msg/GainSet")
            forged = _edit(
                typestore,
                data,
                "fairsep_msgs/msg/GainSet",
                id="f0f0f0f0f0f0f0f0",
                p=np.zeros_like(message.p),
            )
            out.append((topic, log_time + 1_000_000_000, forged))  # 1 s later, mid-run
        return out

    bag = forge(flight, tmp_path / "bag", inject)
    metrics = analyze_flight(read_flight(bag)).metrics
    certificate = metrics["certificate"]
    assert certificate["gain_set_id"] == clean["certificate"]["gain_set_id"]
    assert certificate["v_max"] == pytest.approx(clean["certificate"]["v_max"])
    assert certificate["bound_holds"] == clean["certificate"]["bound_holds"]
    finding = _findings(metrics)["gain_sets"]
    assert finding["disputes_verdict"] and "f0f0f0f0f0f0f0f0" in finding["text"]
    code, output = _analyze(bag, tmp_path / "report")
    assert code == EXIT_INCOMPLETE, output
    assert "gain-set ids" in output


def test_a_forged_only_gain_set_disagrees_with_the_controllers_v(
    flight: Path, tmp_path: Path
) -> None:
    """The genuine GainSet replaced by one with another P: V disagrees with lyapunov_value."""

    def inject(topic: str, log_time: int, data: bytes, typestore: Any) -> list[Record]:
        if topic != GAIN_SET_TOPIC:
            return [(topic, log_time, data)]
        message = typestore.deserialize_cdr(data, "fairsep_msgs/msg/GainSet")
        return [(topic, log_time, _edit(typestore, data, message.__msgtype__, p=2.0 * message.p))]

    metrics = analyze_flight(read_flight(forge(flight, tmp_path / "bag", inject))).metrics
    agreement = metrics["certificate"]["controller_lyapunov_agreement"]
    # every status but those at V = 0 (the exact trim, where 2 V = V)
    assert agreement["disagreeing"] >= 0.9 * agreement["compared"] > 0
    assert agreement["max_rel_diff"] == pytest.approx(1.0)
    assert _findings(metrics)["v_disagreement"]["disputes_verdict"]


def test_a_flood_of_forged_states_does_not_make_the_flight_calm(
    flight: Path, clean: dict[str, Any], tmp_path: Path
) -> None:
    """20 forged states at rest for every step after the switch, each recorded before the
    genuine one: the peak after the switch is the genuine one."""
    switch_s = clean["separation"]["switch_time_s"]
    forged_per_step = 20

    def inject(topic: str, log_time: int, data: bytes, typestore: Any) -> list[Record]:
        if topic != STATE_TOPIC:
            return [(topic, log_time, data)]
        state = typestore.deserialize_cdr(data, "fairsep_msgs/msg/VehicleState")
        t_s = state.header.stamp.sec + 1e-9 * state.header.stamp.nanosec
        if t_s < switch_s - 1e-9:
            return [(topic, log_time, data)]
        calm = _edit(
            typestore, data, "fairsep_msgs/msg/VehicleState", omega_z=0.0, alpha=0.0, delta_e=0.0
        )
        return [(topic, log_time - forged_per_step + i, calm) for i in range(forged_per_step)] + [
            (topic, log_time, data)
        ]

    bag = forge(flight, tmp_path / "bag", inject)
    metrics = analyze_flight(read_flight(bag)).metrics
    peak = clean["separation"]["peak_abs_omega_z_after_switch_rad_s"]
    assert peak > np.radians(1.0)
    assert metrics["separation"]["peak_abs_omega_z_after_switch_rad_s"] == pytest.approx(peak)
    assert metrics["phases"]["post"]["peak_abs_omega_z_rad_s"] == pytest.approx(
        clean["phases"]["post"]["peak_abs_omega_z_rad_s"]
    )
    states_after = metrics["record"]["states"]
    assert (
        states_after["states_set_aside"]
        == forged_per_step * states_after["steps_with_conflicting_states"]
        > 0
    )
    assert _findings(metrics)["foreign_states"]["disputes_verdict"]
    code, output = _analyze(bag, tmp_path / "report")
    assert code == EXIT_INCOMPLETE, output
    assert "foreign state(s)" in output


def test_forged_clock_jumps_make_no_phantom_restarts(
    flight: Path, clean: dict[str, Any], tmp_path: Path
) -> None:
    """/clock jumps to 1e6 s and back, and statuses stamped on that forged time line (as a
    controller on a jumped clock would): no controller restart, the counters of the flight."""
    jumped: list[int] = []

    def inject(topic: str, log_time: int, data: bytes, typestore: Any) -> list[Record]:
        out = [(topic, log_time, data)]
        if topic == CONTROLLER_STATUS_TOPIC and len(jumped) < 2:
            status = typestore.deserialize_cdr(data, "fairsep_msgs/msg/ControllerStatus")
            if status.states_answered > 300 * (len(jumped) + 1):
                jumped.append(log_time)
                header = typestore.types["std_msgs/msg/Header"](
                    stamp=_stamp(typestore, 1e6 + len(jumped)), frame_id=status.header.frame_id
                )
                out.append((topic, log_time + 1, _edit(typestore, data, status.__msgtype__,
                            header=header)))  # fmt: skip
                clock = typestore.types["rosgraph_msgs/msg/Clock"](clock=header.stamp)
                serialized = bytes(typestore.serialize_cdr(clock, "rosgraph_msgs/msg/Clock"))
                out.insert(0, (CLOCK_TOPIC, log_time - 1, serialized))
        return out

    bag = forge(flight, tmp_path / "bag", inject)
    assert len(jumped) == 2
    metrics = analyze_flight(read_flight(bag)).metrics
    assert metrics["lockstep"]["controller_restarts"] == 0
    for key in ("missed_steps", "late_steps", "rejected_states"):
        assert metrics["lockstep"][key] == clean["lockstep"][key]
    findings = _findings(metrics)
    assert findings["foreign_clock"]["count"] >= 1
    assert findings["foreign_statuses"]["count"] == 2
    code, output = _analyze(bag, tmp_path / "report")
    assert code == EXIT_INCOMPLETE, output
    assert "/clock" in output and "restart" not in output


def test_a_forged_status_changes_no_counter(
    flight: Path, clean: dict[str, Any], tmp_path: Path
) -> None:
    """Forged ControllerStatus messages at genuine stamps, naming the genuine gain set: one
    mid-run claiming a fresh controller, one beside the last claiming nothing was rejected or
    missed. The counters are the controller's own, no restart."""
    statuses = [
        m for s, c, m in _messages(flight) if c.topic == CONTROLLER_STATUS_TOPIC and s is not None
    ]
    middle, last = statuses[len(statuses) // 2].log_time, statuses[-1].log_time

    def inject(topic: str, log_time: int, data: bytes, typestore: Any) -> list[Record]:
        out = [(topic, log_time, data)]
        if topic == CONTROLLER_STATUS_TOPIC and log_time in (middle, last):
            forged = _edit(
                typestore, data, "fairsep_msgs/msg/ControllerStatus",
                states_answered=1, missed_steps=0, rejected_states=0, late_steps=0,
            )  # fmt: skip
            out.append((topic, log_time + 1, forged))
        return out

    bag = forge(flight, tmp_path / "bag", inject)
    metrics = analyze_flight(read_flight(bag)).metrics
    assert metrics["lockstep"]["controller_restarts"] == 0
    for key in ("missed_steps", "late_steps", "rejected_states", "refused_messages"):
        assert metrics["lockstep"][key] == clean["lockstep"][key]
    assert _findings(metrics)["foreign_statuses"]["count"] == 2
    code, output = _analyze(bag, tmp_path / "report")
    assert code == (EXIT_INCOMPLETE if clean["record"]["disputed"] else EXIT_OK), output
    assert "restart" not in output


#: What the simulator's states say about the command flown (appended to VehicleState).
FLOWN_FIELDS = (
    "uint64 flown_command_step     # step of the ElevatorCommand flown over the interval ending"
    " at this state\n"
    "bool flown_command_held       # that command was held: the answer to step - 1 was late or"
    " missing\n"
)


def test_holds_on_the_record_are_counted(flight: Path, tmp_path: Path) -> None:
    """States that say the simulator flew a held command (9 steps: the controller stopped):
    the verdict counts them."""
    held = range(600, 609)
    state_type = "fairsep_msgs/msg/VehicleState"
    (definition,) = {s.data.decode() for s, c, _ in _messages(flight) if c.topic == STATE_TOPIC}
    own, separator, dependencies = definition.partition("\n=====")
    if "flown_command_held" not in own:
        own = own.rstrip("\n") + "\n" + FLOWN_FIELDS
    edited = {state_type: own + separator + dependencies}

    def inject(topic: str, log_time: int, data: bytes, typestore: Any) -> list[Record]:
        if topic != STATE_TOPIC:
            return [(topic, log_time, data)]
        state = typestore.deserialize_cdr(data, state_type)
        step = int(state.step)
        flown = held.start - 1 if step - 1 in held else max(step - 1, 0)
        fields = {name: getattr(state, name) for name in state.__dataclass_fields__}
        fields |= {"flown_command_step": flown, "flown_command_held": step - 1 in held}
        message = typestore.types[state_type](**fields)
        return [(topic, log_time, bytes(typestore.serialize_cdr(message, state_type)))]

    bag = forge(flight, tmp_path / "bag", inject, edited)
    metrics = analyze_flight(read_flight(bag)).metrics
    lockstep = metrics["lockstep"]
    assert lockstep["steps_flown_on_held_command"] == len(held)
    assert sum(p["steps_flown_on_held_command"] for p in metrics["phases"].values()) == len(held)
    _, output = _analyze(bag, tmp_path / "report")
    assert f"{len(held)} step(s) flown on a held command" in output, output
    report = json.loads((tmp_path / "report" / "metrics.json").read_text())
    assert report["lockstep"]["steps_flown_on_held_command"] == len(held)


def test_what_the_recorder_kept_off_the_loop_topics_is_reported(
    flight: Path, clean: dict[str, Any], tmp_path: Path
) -> None:
    """A recorder with provenance kept 3 forged states and a GainSet out of the flight: the
    analysis names them, the verdict does not depend on them (exit as for the clean bag)."""
    foreign = {STATE_TOPIC: {"/intruder 01a2b3c4": 3}, GAIN_SET_TOPIC: {"unknown 0f0e0d0c": 1}}
    bag = forge(
        flight,
        tmp_path / "bag",
        lambda topic, log_time, data, _typestore: [(topic, log_time, data)],
        custom_data={RECORDER_FOREIGN_KEY: json.dumps(foreign)},
    )
    metrics = analyze_flight(read_flight(bag)).metrics
    finding = _findings(metrics)["recorder_foreign"]
    assert finding["count"] == 4 and not finding["disputes_verdict"]
    assert "/intruder 01a2b3c4 x3" in finding["text"]
    assert metrics["record"]["recorder_foreign"] == foreign
    code, output = _analyze(bag, tmp_path / "report")
    assert code == (EXIT_INCOMPLETE if clean["record"]["disputed"] else EXIT_OK), output


@pytest.mark.parametrize("forged_t0_s", [None, 0.2])
def test_a_lost_or_forged_bolt_fired_event_does_not_move_t0(
    flight: Path, clean: dict[str, Any], tmp_path: Path, forged_t0_s: float | None
) -> None:
    """The genuine events of phases 1-3 lost (a flood of forged events evicted them from the
    recorder's reader: the summary said t0 nan), and a forged BOLT_FIRED stamped 0.2 s in
    their place (a bag recorded without provenance: t0 0.2 s, for 0.5 s): the summary's and the
    analysis's t0 stay where the simulator's states enter the phase."""
    t0 = clean["separation"]["bolt_fired_time_s"]
    assert t0 is not None and abs(t0 - 0.2) > 0.1

    def inject(topic: str, log_time: int, data: bytes, typestore: Any) -> list[Record]:
        if topic != SEPARATION_TOPIC:
            return [(topic, log_time, data)]
        event = typestore.deserialize_cdr(data, "fairsep_msgs/msg/SeparationEvent")
        if event.phase not in (1, 2, 3):
            return [(topic, log_time, data)]
        if event.phase != 1 or forged_t0_s is None:
            return []
        header = typestore.types["std_msgs/msg/Header"](
            stamp=_stamp(typestore, forged_t0_s), frame_id=event.header.frame_id
        )
        return [(topic, log_time, _edit(typestore, data, event.__msgtype__, header=header))]

    log = read_flight(forge(flight, tmp_path / "bag", inject))
    assert [p for p, _ in log.separation_events].count(1) == (forged_t0_s is not None)
    summary = summarise(log)
    assert summary["bolt_fired_time_s"] == pytest.approx(t0)
    assert f"separation t0 (BOLT_FIRED) at {t0:.4f} s" in format_summary(summary)
    metrics = analyze_flight(log).metrics
    assert metrics["separation"]["bolt_fired_time_s"] == pytest.approx(t0)
