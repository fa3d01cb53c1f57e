"""Read a recorded fairsep flight (rosbag2 + MCAP) into arrays, and summarise it.

ROS-free: the bag is read with rosbags' ``AnyReader``, which decodes the fairsep types from the
message definitions stored in the bag itself, so no colcon build is needed to analyse a flight.
The per-step streams (state, command, disturbance, status) are not deserialised message by
message: their fields are read as numpy columns straight from the CDR bytes
(:mod:`fairsep_common.bag.columns`), laid out from the bag's own schemas; the few latched
messages are deserialised by the same typestore. A bag without ``metadata.yaml`` (an unfinished
recording) or whose ``.mcap`` is truncated or corrupt is read through
:class:`~fairsep_common.bag.recovery.SalvageStream` up to the first bad record and marked partial.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from mcap.records import Channel, Message, Schema
from numpy.typing import NDArray
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from fairsep_common.bag.batch import RECORD_NAMESPACE
from fairsep_common.bag.chunk_reader import ChunkReadError, read_messages
from fairsep_common.bag.columns import FieldSpecError, check_fields, extract_columns
from fairsep_common.bag.metadata import METADATA_FILE, BagError, find_mcap_file, read_metadata
from fairsep_common.bag.recovery import SalvageStream, recovered_partial_reason

STATE_TYPE = "fairsep_msgs/msg/VehicleState"
COMMAND_TYPE = "fairsep_msgs/msg/ElevatorCommand"
DISTURBANCE_TYPE = "fairsep_msgs/msg/AeroDisturbance"
SEPARATION_TYPE = "fairsep_msgs/msg/SeparationEvent"
STATUS_TYPE = "fairsep_msgs/msg/ControllerStatus"
GAIN_SET_TYPE = "fairsep_msgs/msg/GainSet"
CLOCK_TYPE = "rosgraph_msgs/msg/Clock"
NEEDED_TYPES = (
    STATE_TYPE,
    COMMAND_TYPE,
    DISTURBANCE_TYPE,
    SEPARATION_TYPE,
    STATUS_TYPE,
    GAIN_SET_TYPE,
    CLOCK_TYPE,
)
_STAMP = {"header.stamp.sec": "int32", "header.stamp.nanosec": "uint32"}
#: Fields read as columns, with the type the current fairsep_msgs definitions give them.
STATE_FIELDS = {
    **_STAMP,
    "step": "uint64",
    "omega_z": "float64",
    "alpha": "float64",
    "delta_e": "float64",
    "configuration": "uint8",
    "mach": "float64",
    "dynamic_pressure": "float64",
}
#: State fields read when the bag's definition has them: the command the simulator flew over
#: the interval ending at the state, and whether it was a held one (late or missing answer).
STATE_OPTIONAL_FIELDS = {
    "separation_phase": "uint8",
    "flown_command_step": "uint64",
    "flown_command_held": "bool",
}
COMMAND_FIELDS = {
    **_STAMP,
    "step": "uint64",
    "delta_e": "float64",
    "delta_e_unsaturated": "float64",
    "mode": "uint8",
    "hold": "bool",
}
DISTURBANCE_FIELDS = {
    **_STAMP,
    "step": "uint64",
    "delta_c_l": "float64",
    "delta_c_d": "float64",
    "delta_c_y": "float64",
    "delta_c_mz": "float64",
    "moment_z": "float64",
    "bolt_torque": "float64",
    "uncertainty_factor": "float64[]",
    "uncertainty_rows": "uint32",
    "uncertainty_cols": "uint32",
}
#: Disturbance fields read when the bag's definition has them (the loads' state rates, added for
#: the input-to-state bound; a bag without them has ``disturbance_state_rates_recorded`` False).
DISTURBANCE_OPTIONAL_FIELDS = {
    "state_rate_omega_z": "float64",
    "state_rate_alpha": "float64",
}
STATUS_FIELDS = {
    **_STAMP,
    "active_mode": "uint8",
    "lyapunov_value": "float64",
    "saturated": "bool",
    "late_steps": "uint64",
    "missed_steps": "uint64",
    "rejected_states": "uint64",
    "switch_count": "uint64",
    "separation_phase": "uint8",
}
#: Status fields read when the bag's definition has them (zeros otherwise).
STATUS_OPTIONAL_FIELDS = {
    "gain_set_id": "string",
    "integrator_state": "float64[]",
    "states_answered": "uint64",
    "refused_foreign": "uint64",
    "refused_out_of_order": "uint64",
    "refused_phase": "uint64",
}
#: ``custom_data`` key under which the recorder stores what it never received (per topic).
RECORDER_UNSEEN_KEY = "fairsep.recorder.unseen"
#: ``custom_data`` key of the foreign messages the recorder counted and kept out of the flight's
#: topics: JSON ``{topic: {"<node namespace/name or 'unknown'> <publisher GID hex prefix>":
#: count}}``, ``{}`` when there were none; absent in bags of recorders without provenance.
RECORDER_FOREIGN_KEY = "fairsep.recorder.foreign"
#: ``custom_data`` key of the reliability the recorder subscribed the volatile streams with.
RECORDER_RELIABILITY_KEY = "fairsep.recorder.stream_reliability"
#: Clock fields read as columns (the simulator's /clock; foreign ones are flagged).
CLOCK_FIELDS = {"clock.sec": "int32", "clock.nanosec": "uint32"}
#: Fields of the few latched messages that the analysis uses (deserialised one by one).
SEPARATION_FIELDS = {**_STAMP, "phase": "uint8"}
GAIN_SET_FIELDS = {
    "n_states": "uint32",
    "n_inputs": "uint32",
    "gains": "float64[]",
    "p": "float64[]",
    "decay_rate": "float64",
    "x_trim": "float64[]",
    "u_trim": "float64[]",
    "u_limit": "float64",
}

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


class FlightLogError(BagError):
    """A bag that cannot be read as a fairsep flight (missing, damaged, wrong topics)."""


def _stamp(header: Any) -> float:
    return float(header.stamp.sec) + 1e-9 * float(header.stamp.nanosec)


def _empty_float() -> FloatArray:
    return np.zeros(0)


def _empty_int() -> IntArray:
    return np.zeros(0, dtype=np.int64)


def _empty_bool() -> NDArray[np.bool_]:
    return np.zeros(0, dtype=bool)


@dataclass
class FlightLog:
    """A flight as arrays (SI units, radians), one row per message, in recorded order.

    ``partial_reason`` is empty for a bag that was closed cleanly; otherwise it says why the
    bag is incomplete (no ``metadata.yaml``, truncated or corrupt ``.mcap``) and the arrays hold
    what could be read up to that point.
    """

    bag_dir: Path
    state_t_s: FloatArray
    state_step: IntArray
    omega_z_rad_s: FloatArray
    alpha_rad: FloatArray
    delta_e_rad: FloatArray
    configuration: IntArray
    command_t_s: FloatArray
    command_step: IntArray
    command_delta_e_rad: FloatArray
    command_unsaturated_rad: FloatArray
    command_mode: IntArray
    command_hold: NDArray[np.bool_]
    disturbance_t_s: FloatArray
    delta_c_mz: FloatArray
    moment_z_nm: FloatArray
    bolt_torque_nm: FloatArray
    separation_events: list[tuple[int, float]] = field(default_factory=list)
    gain_sets: list[Any] = field(default_factory=list)
    last_status: Any = None
    message_counts: dict[str, int] = field(default_factory=dict)
    disturbance_step: IntArray = field(default_factory=_empty_int)
    delta_c_l: FloatArray = field(default_factory=_empty_float)
    delta_c_d: FloatArray = field(default_factory=_empty_float)
    delta_c_y: FloatArray = field(default_factory=_empty_float)
    #: F(t) of Delta A = D F E per disturbance message, row-major (zero-padded) [-].
    uncertainty_factor: FloatArray = field(default_factory=lambda: np.zeros((0, 0)))
    uncertainty_rows: IntArray = field(default_factory=_empty_int)
    uncertainty_cols: IntArray = field(default_factory=_empty_int)
    #: The loads' direct contribution to d omega_z/dt [rad/s^2] and d alpha/dt [rad/s] per
    #: disturbance message (AeroDisturbance.state_rate_*; zeros when not recorded).
    disturbance_state_rate_omega_z: FloatArray = field(default_factory=_empty_float)
    disturbance_state_rate_alpha: FloatArray = field(default_factory=_empty_float)
    #: Whether the bag's AeroDisturbance definition carries the state rates (False: older bag).
    disturbance_state_rates_recorded: bool = False
    status_t_s: FloatArray = field(default_factory=_empty_float)
    status_mode: IntArray = field(default_factory=_empty_int)
    status_lyapunov: FloatArray = field(default_factory=_empty_float)
    status_saturated: NDArray[np.bool_] = field(default_factory=_empty_bool)
    status_late_steps: IntArray = field(default_factory=_empty_int)
    status_missed_steps: IntArray = field(default_factory=_empty_int)
    status_rejected_states: IntArray = field(default_factory=_empty_int)
    status_switch_count: IntArray = field(default_factory=_empty_int)
    status_separation_phase: IntArray = field(default_factory=_empty_int)
    #: States answered per ControllerStatus (all zero in bags whose definition lacks it).
    status_states_answered: IntArray = field(default_factory=_empty_int)
    #: Messages the controller refused (foreign + out of order + phase), per ControllerStatus.
    status_refused: IntArray = field(default_factory=_empty_int)
    #: Samples the recorder's per-publisher sequence numbers say it never received, per topic.
    recorder_unseen: dict[str, int] = field(default_factory=dict)
    #: ``best_effort`` or ``reliable`` (None: an older recorder, whose streams were reliable).
    recorder_stream_reliability: str | None = None
    partial_reason: str = ""
    #: Messages that had to be deserialised one by one (not laid out as columns).
    slow_path_messages: int = 0
    #: Serialized messages per type, in recorded order (only with ``keep_raw=True``).
    raw_messages: dict[str, list[bytes]] = field(default_factory=dict)
    #: (phase, stamp [s]) of every recorded SeparationEvent in recorded order, latched repeats
    #: included: entry k decodes ``raw_messages[SEPARATION_TYPE][k]``.
    separation_messages: list[tuple[int, float]] = field(default_factory=list)
    #: VehicleState.mach / dynamic_pressure [Pa] per state (what a trim schedule is flown at).
    state_mach: FloatArray = field(default_factory=_empty_float)
    state_dynamic_pressure_pa: FloatArray = field(default_factory=_empty_float)
    #: VehicleState.separation_phase per state: the simulator's phase (empty: older bag).
    state_separation_phase: IntArray = field(default_factory=_empty_int)
    #: VehicleState.flown_command_step / flown_command_held per state (empty: older bag).
    state_flown_command_step: IntArray = field(default_factory=_empty_int)
    state_flown_command_held: NDArray[np.bool_] = field(default_factory=_empty_bool)
    #: ControllerStatus.gain_set_id per status ("" where the bag's definition lacks it).
    status_gain_set_id: NDArray[Any] = field(default_factory=lambda: np.zeros(0, dtype=object))
    #: ControllerStatus.integrator_state per status (n_status, n_aug); (n, 0) for 2-state designs.
    status_integrator_state: FloatArray = field(default_factory=lambda: np.zeros((0, 0)))
    #: Publish times [ns] of each state / command (the publisher's stamp; empty when unknown).
    state_publish_ns: IntArray = field(default_factory=_empty_int)
    command_publish_ns: IntArray = field(default_factory=_empty_int)
    #: /clock times [s] in recorded order (empty when the bag has no /clock).
    clock_t_s: FloatArray = field(default_factory=_empty_float)
    #: Messages the recorder kept off the loop topics, {topic: {"<node> <gid>": count}}.
    recorder_foreign: dict[str, dict[str, int]] = field(default_factory=dict)

    @property
    def partial(self) -> bool:
        """True when the bag is unfinished or damaged and only a prefix could be read."""
        return bool(self.partial_reason)

    @property
    def switch_time_s(self) -> float:
        """When the gains switched, located from the separation events (nan if they never did).

        The first ControllerStatus in the without-fairing mode names the phase the controller
        switched on; the switch is the first state at or after that phase's SeparationEvent
        (the controller answers it with the new gains). Without such a status or event: the
        stamp of the first command in another mode than the first one. Commands alone can place
        the switch late (a restarted controller, commands the recorder never received).
        """
        switched = np.nonzero(self.status_mode == 2)[0]
        if switched.size and self.status_separation_phase.size == self.status_mode.size:
            event_s = self.event_time_s(int(self.status_separation_phase[switched[0]]))
            after = self.state_t_s[self.state_t_s >= event_s - 1e-9]
            if math.isfinite(event_s) and after.size:
                return float(np.min(after))
        if not self.command_mode.size:
            return math.nan
        changed = np.nonzero(self.command_mode != self.command_mode[0])[0]
        return float(self.command_t_s[changed[0]]) if changed.size else math.nan

    def phase_entry_s(self, phase: int) -> float:
        """Stamp of the first of the simulator's states in ``phase`` or later
        (``VehicleState.separation_phase``; nan if none, or a bag recorded before the field)."""
        phases = self.state_separation_phase
        if phases.size != self.state_t_s.size or not phases.size:
            return math.nan
        entered = np.nonzero(phases >= phase)[0]
        return float(np.min(self.state_t_s[entered])) if entered.size else math.nan

    def event_time_s(self, phase: int) -> float:
        """When ``phase`` began: the stamp of its separation event.

        The simulator's states say where the phase began (:meth:`phase_entry_s`): of the
        stamps recorded for the phase (forged events in a bag recorded without provenance) the
        one within a control period of that state; none such (the genuine event lost to a
        flood of forged ones before the recorder took it), that state's stamp. A bag whose
        states do not carry the phase: the first stamp recorded. nan if neither tells.
        """
        times = sorted({t for p, t in self.separation_events if p == phase})
        entered = self.phase_entry_s(phase)
        if not math.isfinite(entered):
            return times[0] if times else math.nan
        steps = np.diff(np.sort(self.state_t_s))
        period = float(np.median(steps[steps > 0])) if np.any(steps > 0) else 0.0
        near = [t for t in times if abs(t - entered) <= period + 1e-9]
        return min(near, key=lambda t: abs(t - entered)) if near else entered


@dataclass
class _RawBag:
    """The needed messages of a bag, still serialized, plus how to decode them."""

    fielddefs: Mapping[str, Any]
    deserialize: Callable[[bytes, str], Any]
    raws: dict[str, list[bytes]]
    counts: dict[str, int]
    types_present: set[str]
    partial_reason: str = ""
    #: Publish times [ns] per type, in the order of ``raws`` (only from the one-pass reader).
    publish_ns: dict[str, IntArray] = field(default_factory=dict)
    #: The metadata's ``custom_data`` ({} without readable metadata: a partial bag).
    custom_data: dict[str, Any] = field(default_factory=dict)


def _typestore(schemas: Mapping[str, str], where: Path) -> Any:
    """A typestore of the bag's own stored definitions (``ros2msg`` schemas)."""
    typestore = get_typestore(Stores.EMPTY)
    for name, text in schemas.items():
        try:
            typestore.register(get_types_from_msg(text, name))
        except Exception as error:
            raise FlightLogError(
                f"{where}: cannot parse the stored definition of {name}: {error}"
            ) from None
    return typestore


def _read_one_pass(path: Path) -> _RawBag:
    """A complete bag in one pass (:mod:`fairsep_common.bag.chunk_reader`).

    Raises:
        ChunkReadError: anything unexpected (the caller reads the bag with rosbags instead).
    """
    try:
        mcap_path = find_mcap_file(path)
    except BagError as error:
        raise ChunkReadError(str(error)) from None
    found = read_messages(mcap_path, NEEDED_TYPES, keep_topic=_flight_topic)
    needed = {kind for kind in NEEDED_TYPES if kind in found.types_present}
    if not needed <= set(found.schemas):
        raise ChunkReadError("a needed type has no ros2msg schema")
    typestore = _typestore(found.schemas, mcap_path)
    return _RawBag(
        fielddefs=typestore.fielddefs,
        deserialize=typestore.deserialize_cdr,
        raws=found.raws,
        counts=found.counts,
        types_present=found.types_present,
        publish_ns=found.publish_times_ns,
    )


def _flight_topic(topic: str) -> bool:
    """False for the recorder's own topics (a foreign publisher's messages kept apart)."""
    return not topic.startswith(RECORD_NAMESPACE + "/")


def _read_with_rosbags(path: Path) -> _RawBag:
    # imported here: only a bag the one-pass reader cannot take comes this way (~70 ms import)
    from rosbags.highlevel import AnyReader  # noqa: PLC0415

    raws: dict[str, list[bytes]] = {kind: [] for kind in NEEDED_TYPES}
    with AnyReader([path]) as reader:
        connections = [
            c for c in reader.connections if c.msgtype in raws and _flight_topic(c.topic)
        ]
        counts: dict[str, int] = {}
        for connection in reader.connections:
            counts[connection.topic] = counts.get(connection.topic, 0) + connection.msgcount
        append = {c.id: raws[c.msgtype].append for c in connections}
        for connection, _log_time, raw in reader.messages(connections=connections):
            append[connection.id](raw)
        typestore = reader.typestore
        return _RawBag(
            fielddefs=typestore.fielddefs,
            deserialize=typestore.deserialize_cdr,
            raws=raws,
            counts=counts,
            types_present={c.msgtype for c in reader.connections},
        )


def _read_stream(path: Path, why: str) -> _RawBag:
    """Read the .mcap record by record (no index or footer needed) up to the first bad record."""
    try:
        mcap_path = find_mcap_file(path)
    except BagError as error:
        raise FlightLogError(str(error)) from None
    typestore = get_typestore(Stores.EMPTY)
    registered: set[str] = set()
    kinds: dict[int, tuple[str, str]] = {}  # channel id -> (topic, type)
    raws: dict[str, list[bytes]] = {kind: [] for kind in NEEDED_TYPES}
    counts: dict[str, int] = {}
    salvage = SalvageStream(mcap_path)
    for record in salvage:
        if isinstance(record, Message):
            topic, kind = kinds[record.channel_id]
            counts[topic] += 1
            if kind in raws and _flight_topic(topic):
                raws[kind].append(record.data)
        elif isinstance(record, Schema):
            if record.name not in registered and record.encoding == "ros2msg":
                try:
                    typestore.register(get_types_from_msg(record.data.decode("utf-8"), record.name))
                except Exception as error:
                    raise FlightLogError(
                        f"{mcap_path}: cannot parse the stored definition of {record.name}: {error}"
                    ) from None
                registered.add(record.name)
        elif isinstance(record, Channel):
            schema = salvage.schemas.get(record.schema_id)
            kinds[record.id] = (record.topic, schema.name if schema is not None else "")
            counts.setdefault(record.topic, 0)
    salvage.check_readable(FlightLogError)
    reasons = [why] if why else []
    if not salvage.complete:
        total = sum(counts.values())
        reasons.append(f"{mcap_path.name} ends early after {total} messages ({salvage.end_reason})")
    return _RawBag(
        fielddefs=typestore.fielddefs,
        deserialize=typestore.deserialize_cdr,
        raws=raws,
        counts=counts,
        types_present={kind for _, kind in kinds.values()},
        partial_reason="; ".join(reasons),
    )


def _read_raw(path: Path) -> _RawBag:
    if not path.exists():
        raise FlightLogError(f"{path}: no such bag directory")
    if path.is_file():
        raise FlightLogError(f"{path}: not a bag directory (give the directory, not a file)")
    if not (path / METADATA_FILE).is_file():
        return _read_stream(path, f"no {METADATA_FILE} (the recording did not finish cleanly)")
    try:
        custom_data = read_metadata(path).get("custom_data") or {}
    except BagError as error:
        return _read_stream(path, f"unreadable {METADATA_FILE} ({error})")
    if not isinstance(custom_data, dict):
        custom_data = {}
    recovered = recovered_partial_reason(custom_data)
    try:
        raw = _read_one_pass(path)
    except FlightLogError:
        raise
    except Exception:  # not complete and well-formed: rosbags (then the stream) says what is wrong
        pass
    else:
        if recovered:
            raw.partial_reason = recovered
        raw.custom_data = custom_data
        return raw
    try:
        raw = _read_with_rosbags(path)
    except FlightLogError:
        raise
    except Exception as error:  # damaged bag: read what the stream still gives
        reason = f"{type(error).__name__}: {error}" if str(error) else type(error).__name__
        why = f"rosbags cannot read the bag ({reason.splitlines()[0]})"
        return _read_stream(path, "; ".join(text for text in (recovered, why) if text))
    if recovered:  # a bag rewritten by recover-bag: complete file, incomplete recording
        raw.partial_reason = recovered
    raw.custom_data = custom_data
    return raw


def _getter(
    deserialize: Callable[[bytes, str], Any], kind: str, wanted: Mapping[str, str]
) -> Callable[[bytes], Any]:
    def slow(raw: bytes) -> dict[str, Any]:
        message = deserialize(raw, kind)
        values: dict[str, Any] = {}
        for path in wanted:
            value = message
            for part in path.split("."):
                value = getattr(value, part)
            values[path] = value
        return values

    return slow


_FIELDS = {
    STATE_TYPE: STATE_FIELDS,
    COMMAND_TYPE: COMMAND_FIELDS,
    DISTURBANCE_TYPE: DISTURBANCE_FIELDS,
    STATUS_TYPE: STATUS_FIELDS,
    CLOCK_TYPE: CLOCK_FIELDS,
}
#: Fields read where the bag's definition has them (the rest of the analysis copes without).
_OPTIONAL_FIELDS = {
    STATE_TYPE: STATE_OPTIONAL_FIELDS,
    DISTURBANCE_TYPE: DISTURBANCE_OPTIONAL_FIELDS,
    STATUS_TYPE: STATUS_OPTIONAL_FIELDS,
}


def _present(fielddefs: Mapping[str, Any], kind: str, fields: Mapping[str, str]) -> dict[str, str]:
    """The subset of ``fields`` the bag's definition of ``kind`` has (with the expected type)."""
    present = {}
    for name, type_name in fields.items():
        try:
            check_fields(fielddefs, kind, {name: type_name})
        except FieldSpecError:
            continue
        present[name] = type_name
    return present


def _custom_data(custom_data: Mapping[str, object], key: str) -> str | None:
    """One ``custom_data`` entry of the bag's metadata (None: no such key, e.g. a partial bag)."""
    value = custom_data.get(key)
    return None if value is None else str(value)


def _recorder_unseen(custom_data: Mapping[str, object]) -> dict[str, int]:
    """Per topic, what the recorder never received (``custom_data``; {} if not recorded)."""
    text = _custom_data(custom_data, RECORDER_UNSEEN_KEY) or ""
    unseen = {}
    for item in filter(None, text.split(",")):
        topic, _, count = item.rpartition("=")
        if topic and count.isdigit():
            unseen[topic] = int(count)
    return unseen


def recorder_foreign(custom_data: Mapping[str, object]) -> dict[str, dict[str, int]] | None:
    """The foreign messages a bag's recorder counted (RECORDER_FOREIGN_KEY), from its metadata
    ``custom_data``: {topic: {publisher: count}}; None when the bag does not say (an older
    recorder) or the entry is malformed."""
    text = custom_data.get(RECORDER_FOREIGN_KEY)
    if not isinstance(text, str):
        return None
    try:
        loaded = json.loads(text)
    except ValueError:
        return None
    if not isinstance(loaded, dict):
        return None
    foreign: dict[str, dict[str, int]] = {}
    for topic, publishers in loaded.items():
        if not isinstance(topic, str) or not isinstance(publishers, dict):
            return None
        counts = {str(who): n for who, n in publishers.items() if type(n) is int and n >= 0}
        if len(counts) != len(publishers):
            return None
        foreign[topic] = counts
    return foreign


def _stamp_order(group: dict[str, NDArray[Any]]) -> NDArray[np.int64]:
    """Indices that put a column group in header-stamp order (stable: ties keep arrival order)."""
    sec = group.get("header.stamp.sec")
    nanosec = group.get("header.stamp.nanosec")
    if sec is None or nanosec is None or not sec.size:
        return np.zeros(0, dtype=np.int64)
    stamp_ns = sec.astype(np.int64) * 1_000_000_000 + nanosec.astype(np.int64)
    return np.argsort(stamp_ns, kind="stable").astype(np.int64)


def _reordered(group: dict[str, NDArray[Any]], order: NDArray[np.int64]) -> dict[str, NDArray[Any]]:
    """Every per-message column of ``group`` taken in ``order`` (others unchanged)."""
    if not order.size or bool(np.all(order == np.arange(order.size))):
        return group
    return {
        name: column[order] if column.shape[:1] == order.shape else column
        for name, column in group.items()
    }


def read_flight(bag_dir: Path | str, keep_raw: bool = False) -> FlightLog:
    """Read a fairsep bag directory (complete, or unfinished/damaged: then marked partial).

    Args:
        bag_dir: the rosbag2 directory.
        keep_raw: also keep the serialized messages (``raw_messages``; e.g. for replay).

    Raises:
        FlightLogError: the path is missing, is not a rosbag2/MCAP bag, nothing is readable,
            the state topic is absent or empty, or a needed type was recorded with a definition
            lacking a field the analysis needs (an incompatible message version).
    """
    path = Path(bag_dir)
    bag = _read_raw(path)
    if STATE_TYPE not in bag.types_present:
        raise FlightLogError(f"{path}: bag has no {STATE_TYPE} topic")
    columns: dict[str, dict[str, NDArray[Any]]] = {}
    slow_total = 0
    try:
        for kind, wanted in _FIELDS.items():
            if kind not in bag.types_present:
                columns[kind] = {
                    name: np.zeros((0, 0) if t.endswith("[]") else 0) for name, t in wanted.items()
                }
                continue
            fields = dict(wanted) | _present(bag.fielddefs, kind, _OPTIONAL_FIELDS.get(kind, {}))
            columns[kind], slow = extract_columns(
                bag.raws[kind], bag.fielddefs, kind, fields, _getter(bag.deserialize, kind, fields)
            )
            slow_total += slow
        for kind, wanted in (
            (SEPARATION_TYPE, SEPARATION_FIELDS),
            (GAIN_SET_TYPE, GAIN_SET_FIELDS),
        ):
            if kind in bag.types_present:
                check_fields(bag.fielddefs, kind, wanted)
        events = []
        for raw in bag.raws[SEPARATION_TYPE]:
            message = bag.deserialize(raw, SEPARATION_TYPE)
            events.append((int(message.phase), _stamp(message.header)))
        gain_sets = [bag.deserialize(raw, GAIN_SET_TYPE) for raw in bag.raws[GAIN_SET_TYPE]]
        # Time series in stamp order, not arrival order: a reliable sample repaired after a loss
        # arrives after newer ones (a loaded run's bag had a ControllerStatus 460 steps late,
        # which read in arrival order looked like a controller restart).
        status_order = _stamp_order(columns[STATUS_TYPE])
        columns[STATUS_TYPE] = _reordered(columns[STATUS_TYPE], status_order)
        columns[DISTURBANCE_TYPE] = _reordered(
            columns[DISTURBANCE_TYPE], _stamp_order(columns[DISTURBANCE_TYPE])
        )
        status_raws = bag.raws[STATUS_TYPE]
        last_index = (
            int(status_order[-1]) if status_raws and status_order.size == len(status_raws) else -1
        )
        last_status = bag.deserialize(status_raws[last_index], STATUS_TYPE) if status_raws else None
    except FieldSpecError as error:
        raise FlightLogError(f"{path}: {error}") from None
    except FlightLogError:
        raise
    except Exception as error:  # a message that does not decode with its own definition
        raise FlightLogError(
            f"{path}: a message does not match its stored definition ({type(error).__name__}:"
            f" {error})"
        ) from None
    state = columns[STATE_TYPE]
    clock = columns[CLOCK_TYPE]
    if not state["step"].size:
        reason = f" ({bag.partial_reason})" if bag.partial_reason else ""
        raise FlightLogError(f"{path}: no {STATE_TYPE} message could be read{reason}")
    command = columns[COMMAND_TYPE]
    disturbance = columns[DISTURBANCE_TYPE]
    status = columns[STATUS_TYPE]

    n_status = status["active_mode"].size
    zeros = np.zeros(n_status, dtype=np.int64)
    refused = sum(
        (status.get(name, zeros) for name in STATUS_OPTIONAL_FIELDS if name.startswith("refused")),
        start=zeros,
    )

    def seconds(group: dict[str, NDArray[Any]]) -> FloatArray:
        sec = group["header.stamp.sec"].astype(np.float64)
        return sec + 1e-9 * group["header.stamp.nanosec"].astype(np.float64)

    return FlightLog(
        bag_dir=path,
        state_t_s=seconds(state),
        state_step=state["step"],
        omega_z_rad_s=state["omega_z"],
        alpha_rad=state["alpha"],
        delta_e_rad=state["delta_e"],
        configuration=state["configuration"],
        command_t_s=seconds(command),
        command_step=command["step"],
        command_delta_e_rad=command["delta_e"],
        command_unsaturated_rad=command["delta_e_unsaturated"],
        command_mode=command["mode"],
        command_hold=command["hold"].astype(bool),
        disturbance_t_s=seconds(disturbance),
        delta_c_mz=disturbance["delta_c_mz"],
        moment_z_nm=disturbance["moment_z"],
        bolt_torque_nm=disturbance["bolt_torque"],
        separation_events=sorted(set(events), key=lambda e: (e[1], e[0])),
        gain_sets=gain_sets,
        last_status=last_status,
        message_counts=bag.counts,
        disturbance_step=disturbance["step"],
        delta_c_l=disturbance["delta_c_l"],
        delta_c_d=disturbance["delta_c_d"],
        delta_c_y=disturbance["delta_c_y"],
        uncertainty_factor=disturbance["uncertainty_factor"],
        uncertainty_rows=disturbance["uncertainty_rows"],
        uncertainty_cols=disturbance["uncertainty_cols"],
        disturbance_state_rate_omega_z=disturbance.get(
            "state_rate_omega_z", np.zeros(disturbance["step"].size)
        ),
        disturbance_state_rate_alpha=disturbance.get(
            "state_rate_alpha", np.zeros(disturbance["step"].size)
        ),
        disturbance_state_rates_recorded="state_rate_omega_z" in disturbance
        and "state_rate_alpha" in disturbance,
        status_t_s=seconds(status),
        status_mode=status["active_mode"],
        status_lyapunov=status["lyapunov_value"],
        status_saturated=status["saturated"].astype(bool),
        status_late_steps=status["late_steps"],
        status_missed_steps=status["missed_steps"],
        status_rejected_states=status["rejected_states"],
        status_switch_count=status["switch_count"],
        status_separation_phase=status["separation_phase"],
        status_states_answered=status.get("states_answered", zeros),
        status_refused=np.asarray(refused, dtype=np.int64),
        recorder_unseen=_recorder_unseen(bag.custom_data),
        recorder_stream_reliability=_custom_data(bag.custom_data, RECORDER_RELIABILITY_KEY),
        partial_reason=bag.partial_reason,
        slow_path_messages=slow_total,
        raw_messages=bag.raws if keep_raw else {},
        separation_messages=events,
        state_mach=state["mach"],
        state_dynamic_pressure_pa=state["dynamic_pressure"],
        state_separation_phase=state.get("separation_phase", _empty_int()),
        state_flown_command_step=state.get("flown_command_step", _empty_int()),
        state_flown_command_held=state.get("flown_command_held", _empty_bool()).astype(bool),
        status_gain_set_id=status.get("gain_set_id", np.full(n_status, "", dtype=object)),
        status_integrator_state=status.get("integrator_state", np.zeros((n_status, 0))),
        state_publish_ns=bag.publish_ns.get(STATE_TYPE, _empty_int()),
        command_publish_ns=bag.publish_ns.get(COMMAND_TYPE, _empty_int()),
        clock_t_s=clock["clock.sec"].astype(np.float64)
        + 1e-9 * clock["clock.nanosec"].astype(np.float64),
        recorder_foreign=recorder_foreign(bag.custom_data) or {},
    )


def _peak(values: FloatArray, mask: NDArray[np.bool_]) -> float:
    selected = values[mask] if values.size == mask.size else np.empty(0)
    return float(np.max(np.abs(selected))) if selected.size else math.nan


def summarise(log: FlightLog) -> dict[str, Any]:
    """Peaks before/after the switch, switch time, steps and late/missed counts (SI units).

    Returns:
        A JSON-ready mapping; keys carry their units.
    """
    switch_s = log.switch_time_s
    t = log.state_t_s
    before = t < switch_s if math.isfinite(switch_s) else np.ones(t.size, dtype=bool)
    after = ~before
    status = log.last_status
    summary: dict[str, Any] = {
        "states": int(t.size),
        "commands": int(log.command_t_s.size),
        "last_step": int(log.state_step[-1]) if log.state_step.size else -1,
        "duration_s": float(t[-1] - t[0]) if t.size else 0.0,
        "switch_time_s": switch_s,
        "bolt_fired_time_s": log.event_time_s(1),
        "holds": int(np.count_nonzero(log.command_hold)),
        "late_steps": int(status.late_steps) if status is not None else None,
        "missed_steps": int(status.missed_steps) if status is not None else None,
        "rejected_states": int(status.rejected_states) if status is not None else None,
        "gain_set_id": log.gain_sets[-1].id if log.gain_sets else None,
        # The gains file's own id (GainSet.design_id; absent from bags recorded before it).
        "design_id": getattr(log.gain_sets[-1], "design_id", "") or None if log.gain_sets else None,
        # Samples the recorder never received (its publishers' sequence numbers), per topic:
        # with best-effort recording (the default) this is where any recording loss shows.
        "recorder_unseen": dict(log.recorder_unseen),
        "recorder_stream_reliability": log.recorder_stream_reliability,
        # Steps the simulator flew on a held (late or missing) command, from its states
        # (VehicleState.flown_command_held; None: a bag recorded before the field).
        "steps_flown_on_held_command": int(np.count_nonzero(log.state_flown_command_held))
        if log.state_flown_command_held.size == t.size and t.size
        else None,
        # What the recorder kept off the loop topics: {topic: {publisher: count}}.
        "recorder_foreign": {topic: dict(who) for topic, who in log.recorder_foreign.items()},
    }
    for label, mask in (("before_switch", before), ("after_switch", after)):
        summary[label] = {
            "peak_abs_omega_z_rad_s": _peak(log.omega_z_rad_s, mask),
            "peak_abs_alpha_rad": _peak(log.alpha_rad, mask),
            "peak_abs_delta_e_rad": _peak(log.delta_e_rad, mask),
        }
    return summary


def format_summary(summary: dict[str, Any]) -> str:
    """A short human-readable rendering of :func:`summarise` (degrees for angles)."""
    lines = [
        f"states {summary['states']}, commands {summary['commands']},"
        f" duration {summary['duration_s']:.3f} s",
        f"separation t0 (BOLT_FIRED) at {summary['bolt_fired_time_s']:.4f} s;"
        f" gains switched at {summary['switch_time_s']:.4f} s",
        f"late steps {summary['late_steps']}, missed steps {summary['missed_steps']},"
        f" rejected states {summary['rejected_states']}, hold commands {summary['holds']}",
    ]
    held = summary.get("steps_flown_on_held_command")
    if held:
        lines.append(f"HELD: {held} step(s) flown on a held (late or missing) command")
    foreign = summary.get("recorder_foreign") or {}
    for topic, publishers in sorted(foreign.items()):
        lines.append(
            f"FOREIGN: {topic}: {sum(publishers.values())} message(s) kept off the record from "
            + ", ".join(f"{who} x{count}" for who, count in sorted(publishers.items())[:8])
        )
    unseen = summary.get("recorder_unseen") or {}
    if unseen:
        lines.append(
            f"NOT RECORDED: {sum(unseen.values())} published message(s) the recorder never"
            f" received ({summary.get('recorder_stream_reliability') or 'unknown'} streams): "
            + ", ".join(f"{topic} {count}" for topic, count in sorted(unseen.items()))
        )
    for label in ("before_switch", "after_switch"):
        peaks = summary[label]
        lines.append(
            f"{label.replace('_', ' '):>13}: |omega_z| <= "
            f"{math.degrees(peaks['peak_abs_omega_z_rad_s']):.3f} deg/s, |alpha| <= "
            f"{math.degrees(peaks['peak_abs_alpha_rad']):.3f} deg, |delta_e| <= "
            f"{math.degrees(peaks['peak_abs_delta_e_rad']):.3f} deg"
        )
    return "\n".join(lines)
