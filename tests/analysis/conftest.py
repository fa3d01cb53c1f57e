"""Real flights for the analysis tests: short runs of the installed ``scenario``, made once."""

from __future__ import annotations

import shutil
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from mcap.reader import make_reader
from rosbags.typesys import Stores, get_types_from_msg, get_typestore
from scipy.linalg import expm

from fairsep_common.bag.definitions import MessageDefinitionSource
from fairsep_common.bag.metadata import TopicSpec
from fairsep_common.bag.reader import COMMAND_TYPE, DISTURBANCE_TYPE, GAIN_SET_TYPE, STATE_TYPE
from fairsep_common.bag.writer import BagWriter
from fairsep_common.design import Design, gain_set_message_fields
from fairsep_common.plant import load_plant
from fairsep_common.ros.topics import (
    AERO_DISTURBANCE_TOPIC,
    ELEVATOR_COMMAND_TOPIC,
    GAIN_SET_TOPIC,
    STATE_TOPIC,
)
from fairsep_control.core.synthesis import paper_disk_design_request, synthesize_request
from ros_harness import INSTALL_DIR, fly_scenario

ANALYZE = INSTALL_DIR / "fairsep_analysis" / "lib" / "fairsep_analysis" / "analyze"
NONLINEAR = "separation-nonlinear"


def fly(runs: Path, scenario: str, duration_s: float, separation_s: float) -> Path:
    """Fly ``scenario`` with the installed stack; return the run directory."""
    return fly_scenario(runs, scenario, duration_s, separation_s)


@pytest.fixture(scope="session")
def nonlinear_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A real 2 s flight of the nonlinear default scenario, separation at 0.5 s."""
    return fly(tmp_path_factory.mktemp("nonlinear"), NONLINEAR, 2.0, 0.5)


def copy_run(run: Path, target: Path) -> Path:
    """A copy of a run directory (bag and summary) to damage."""
    shutil.copytree(run, target)
    shutil.rmtree(target / "report", ignore_errors=True)
    return target


def rewrite_bag(
    source_bag: Path,
    target_bag: Path,
    drop_topics: Iterable[str] = (),
    edit_definition: Callable[[str, str], str] | None = None,
) -> Path:
    """Copy a bag message by message with fairsep's BagWriter, dropping topics or editing schemas.

    ``edit_definition(type_name, definition) -> definition`` rewrites stored definitions (to
    make a bag look like it came from another message version).
    """
    dropped = set(drop_topics)
    (mcap_path,) = sorted(source_bag.glob("*.mcap"))
    writer = BagWriter(target_bag)
    channels: dict[int, int] = {}
    with mcap_path.open("rb") as stream:
        for schema, channel, message in make_reader(stream).iter_messages(log_time_order=False):
            if channel.topic in dropped or schema is None:
                continue
            if channel.id not in channels:
                definition = schema.data.decode("utf-8")
                if edit_definition is not None:
                    definition = edit_definition(schema.name, definition)
                channels[channel.id] = writer.add_topic(
                    TopicSpec(
                        name=channel.topic,
                        type=schema.name,
                        message_definition=definition,
                        type_description_hash=channel.metadata.get("topic_type_hash", ""),
                    )
                )
            writer.write(channels[channel.id], message.log_time, message.data, message.publish_time)
    writer.close()
    return target_bag


@pytest.fixture(scope="module")
def design() -> Design:
    """The default design, certified, with its mismatch rates (synthetic-bag tests)."""
    result = synthesize_request(paper_disk_design_request())
    assert result.status == "certified" and result.mismatch is not None
    return result


@pytest.fixture(scope="module")
def definitions() -> MessageDefinitionSource:
    return MessageDefinitionSource()


@pytest.fixture(scope="module")
def typestore(definitions: MessageDefinitionSource) -> Any:
    store = get_typestore(Stores.ROS2_KILTED)
    for name in (STATE_TYPE, COMMAND_TYPE, DISTURBANCE_TYPE, GAIN_SET_TYPE):
        store.register(get_types_from_msg(definitions.msg_text(name), name))
    return store


class SyntheticBag:
    """A bag of a synthetic flight's four topics (state, command, disturbance, gain set),
    written with fairsep's BagWriter from rosbags messages.

    ``disturbance_definition``: the AeroDisturbance definition to store instead of the current
    one (a bag recorded with an older message).
    """

    def __init__(
        self,
        bag_dir: Path,
        definitions: MessageDefinitionSource,
        typestore: Any,
        disturbance_definition: str | None = None,
    ) -> None:
        self._writer = BagWriter(bag_dir)
        self._typestore = typestore
        self._channels: dict[str, int] = {}
        for topic, kind in (
            (STATE_TOPIC, STATE_TYPE),
            (ELEVATOR_COMMAND_TOPIC, COMMAND_TYPE),
            (AERO_DISTURBANCE_TOPIC, DISTURBANCE_TYPE),
            (GAIN_SET_TOPIC, GAIN_SET_TYPE),
        ):
            definition = definitions.definition(kind)
            if kind == DISTURBANCE_TYPE and disturbance_definition is not None:
                definition = disturbance_definition
            spec = TopicSpec(
                name=topic,
                type=kind,
                message_definition=definition,
                type_description_hash=definitions.type_hash(kind),
            )
            self._channels[kind] = self._writer.add_topic(spec)

    def write(self, kind: str, t_s: float, message: Any) -> None:
        """Write ``message`` of type ``kind`` logged and published at ``t_s``."""
        data = bytes(self._typestore.serialize_cdr(message, kind))
        self._writer.write(self._channels[kind], round(1e9 * t_s), data, round(1e9 * t_s))

    def close(self) -> None:
        """Finish the bag."""
        self._writer.close()

    def fly(
        self,
        design: Design,
        x0: np.ndarray,
        *,
        dt_s: float,
        end_s: float,
        switch_s: float,
        window_s: float,
        disturbance: Callable[[Any, int, float], Any],
        input_rate: Callable[[float], np.ndarray] | None = None,
    ) -> None:
        """Write a switching flight and finish the bag: the gain set, then per step the state,
        the command u = K_mode x and ``disturbance(header, step, t_s)``.

        Gains K_1 until ``switch_s``, K_2 from then; plant configuration 1 until
        ``switch_s + window_s`` (the mismatch window), 2 from then. x advances by the exact step
        of x' = L x (``input_rate`` None) or x' = L x + g with g = ``input_rate`` held at its
        mid-period value.
        """
        types = self._typestore.types
        plant = load_plant(design.plant)
        self.write(GAIN_SET_TYPE, 0.0, synthetic_gain_set(types, design))
        x = np.asarray(x0, dtype=float)
        for step in range(round(end_s / dt_s) + 1):
            t_s = step * dt_s
            mode = 1 if t_s < switch_s - 1e-9 else 2
            configuration = 1 if t_s < switch_s + window_s - 1e-9 else 2
            K = design.gain(mode)
            header = synthetic_header(types, t_s)
            state, command = synthetic_step(
                types, header, step, x, u=float((K @ x)[0]), mode=mode, configuration=configuration
            )
            self.write(STATE_TYPE, t_s, state)
            self.write(COMMAND_TYPE, t_s, command)
            self.write(DISTURBANCE_TYPE, t_s, disturbance(header, step, t_s))
            plant_mode = plant.modes[configuration - 1]
            L = plant_mode.A + plant_mode.B @ K
            if input_rate is None:
                x = expm(L * dt_s) @ x
                continue
            block = np.zeros((3, 3))
            block[:2, :2] = L * dt_s
            block[:2, 2] = input_rate(t_s + 0.5 * dt_s) * dt_s
            block = expm(block)
            x = block[:2, :2] @ x + block[:2, 2]
        self.close()


def synthetic_header(types: Any, t_s: float) -> Any:
    """A std_msgs/Header (rosbags type) stamped t_s, frame "body"."""
    ns = round(t_s * 1e9)
    stamp = types["builtin_interfaces/msg/Time"](sec=ns // 10**9, nanosec=ns % 10**9)
    return types["std_msgs/msg/Header"](stamp=stamp, frame_id="body")


def synthetic_step(
    types: Any, header: Any, step: int, x: Any, *, u: float, mode: int, configuration: int
) -> tuple[Any, Any]:
    """The VehicleState and ElevatorCommand (rosbags types) of one step of a synthetic flight:
    state ``x`` = (omega_z, alpha), command ``u`` in ``mode``, plant ``configuration``, at the
    default run's operating point."""
    state = types[STATE_TYPE](
        header=header, step=step, omega_z=float(x[0]), alpha=float(x[1]), pitch=0.0,
        flight_path_angle=0.0, speed=1655.9, altitude=21_000.0, downrange=0.0, mach=5.6,
        dynamic_pressure=103_800.0, delta_e=u, configuration=configuration,
        separation_phase=0 if mode == 1 else 1,
        flown_command_step=max(step - 1, 0), flown_command_held=False,
    )  # fmt: skip
    command = types[COMMAND_TYPE](
        header=header, step=step, delta_e=u, delta_e_unsaturated=u, mode=mode, hold=False
    )
    return state, command


def synthetic_gain_set(types: Any, design: Design) -> Any:
    """The GainSet (rosbags type) of ``design`` about zero trims, for synthetic bags."""
    fields = gain_set_message_fields(design)
    arrays = {
        "gains": np.float64,
        "p": np.float64,
        "w": np.float64,
        "check_margins": np.float64,
        "check_passed": np.bool_,
        "mismatch_plant_modes": np.uint32,
        "mismatch_gain_modes": np.uint32,
        "mismatch_growth_rates": np.float64,
    }
    for name, dtype in arrays.items():
        fields[name] = np.asarray(fields[name], dtype=dtype)
    return types[GAIN_SET_TYPE](
        header=synthetic_header(types, 0.0),
        x_trim=np.zeros(2),
        u_trim=np.zeros(1),
        trim_mach=np.zeros(0),
        trim_dynamic_pressure=np.zeros(0),
        u_limit=0.349,
        design_id=design.id,
        **fields,
    )
