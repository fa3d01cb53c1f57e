"""Property-based fuzzing of fairsep_common's loaders.

Every input either loads or raises a FairsepError subclass with one line naming the file or
the key: never another exception. Plant files (mapping and bytes), the gains-file and design
mapping parser (:func:`design_from_dict`), ``gain_set.*`` parameters, trim schedule files and bag
``metadata.yaml``.
"""

from __future__ import annotations

import tempfile
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from hypothesis import given
from hypothesis import strategies as st

from fairsep_common.bag.metadata import METADATA_FILE, find_mcap_file, read_metadata
from fairsep_common.design import design_from_dict
from fairsep_common.gains_file import design_from_parameters, load_gains_yaml
from fairsep_common.plant import load_plant, plant_from_mapping
from fairsep_common.trim_schedule import OperatingPoints, load_trim_schedule, schedule_file_text
from fuzz_strategies import FUZZ, documents, loads_or_refuses, values, yaml_bytes

SRC = Path(__file__).resolve().parents[2] / "ros2_ws" / "src"
PLANTS = SRC / "fairsep_common" / "fairsep_common" / "data" / "plants"
PLANT_TEXT = (PLANTS / "paper-3.2.yaml").read_text()
PLANT = yaml.safe_load(PLANT_TEXT)
#: A gain set in the layout of design_to_dict (paper-3.1, theorem 2; the numbers are not a
#: certified design, which the fuzzing does not need: the parser is what is fuzzed).
GAIN_SET: dict[str, Any] = {
    "id": "0123456789abcdef",
    "status": "certified",
    "theorem": "2",
    "formulation": "fuzz",
    "plant": "paper-3.1",
    "state_order": ["omega_z", "alpha"],
    "mode_names": ["with_fairing", "without_fairing"],
    "n_states": 2,
    "n_inputs": 1,
    "K": {"with_fairing": [0.1, 1.0], "without_fairing": [0.04, 0.16]},
    "P": [0.18, 0.21, 0.21, 0.36],
    "W": [17.8, -10.5, -10.5, 8.9],
    "region": {"has_region": True, "d": 1.0, "r": 2.0},
    "decay_rate": 2.0,
    "u_max": 0.0,
    "solver": {"name": "CLARABEL", "status": "optimal", "solve_time_s": 0.01},
    "checks": {"names": ["a"], "passed": [True], "margins": [0.1]},
    "mismatch": {
        "plant_modes": [1, 2],
        "gain_modes": [2, 1],
        "growth_rates": [4.3, 13.7],
        "window_factor": 2.718281828459045,
        "required_window_s": 0.0,
    },
}


@FUZZ
@given(documents(PLANT))
def test_plant_mapping_loads_or_refuses(document: Any) -> None:
    loads_or_refuses(lambda: plant_from_mapping(document, "fuzz", "fuzz-plant"), "fuzz-plant")


@FUZZ
@given(st.one_of(yaml_bytes(PLANT_TEXT), st.binary(max_size=200)))
def test_plant_file_loads_or_refuses(content: bytes) -> None:
    with tempfile.TemporaryDirectory() as directory:
        path = Path(directory) / "plant.yaml"
        path.write_bytes(content)
        loads_or_refuses(lambda: load_plant(str(path)), str(path))


@FUZZ
@given(documents(GAIN_SET))
def test_design_mapping_loads_or_refuses(mapping: Any) -> None:
    loads_or_refuses(lambda: design_from_dict(mapping, "fuzz.yaml"), "fuzz.yaml")


@FUZZ
@given(documents(GAIN_SET))
def test_gains_file_loads_or_refuses(gain_set: Any) -> None:
    with tempfile.TemporaryDirectory() as directory:
        path = Path(directory) / "gains.yaml"
        path.write_text(yaml.safe_dump({"/**": {"ros__parameters": {"gain_set": gain_set}}}))
        loads_or_refuses(lambda: load_gains_yaml(path), str(path))


@FUZZ
@given(st.one_of(yaml_bytes(yaml.safe_dump({"/**": {"ros__parameters": {"gain_set": GAIN_SET}}})),
                 st.binary(max_size=200)))  # fmt: skip
def test_gains_file_bytes_load_or_refuse(content: bytes) -> None:
    with tempfile.TemporaryDirectory() as directory:
        path = Path(directory) / "gains.yaml"
        path.write_bytes(content)
        loads_or_refuses(lambda: load_gains_yaml(path), str(path))


@FUZZ
@given(st.dictionaries(st.text(max_size=30).map(lambda s: "gain_set." + s), values, max_size=6))
def test_gain_set_parameters_load_or_refuse(parameters: dict[str, Any]) -> None:
    loads_or_refuses(lambda: design_from_parameters(parameters), "gain_set")


#: A small valid trim schedule (2 Mach x 2 q nodes, two modes) as its file text and mapping.
SCHEDULE_TEXT = schedule_file_text(
    OperatingPoints(
        ("with_fairing", "without_fairing"),
        np.array([5.0, 6.0]),
        np.array([8.0e4, 1.0e5]),
        np.array([[[[0.0, 0.06], [0.0, 0.05]], [[0.0, 0.055], [0.0, 0.045]]]] * 2),
        np.array([[[-0.05, -0.04], [-0.045, -0.035]]] * 2),
        "fuzz",
        "fuzz tables",
    )
)
SCHEDULE = yaml.safe_load(SCHEDULE_TEXT)


@FUZZ
@given(documents(SCHEDULE))
def test_trim_schedule_file_loads_or_refuses(document: Any) -> None:
    with tempfile.TemporaryDirectory() as directory:
        path = Path(directory) / "schedule.yaml"
        path.write_text(yaml.safe_dump(document))
        loads_or_refuses(lambda: load_trim_schedule(str(path)), str(path))


@FUZZ
@given(st.one_of(yaml_bytes(SCHEDULE_TEXT), st.binary(max_size=200)))
def test_trim_schedule_bytes_load_or_refuse(content: bytes) -> None:
    with tempfile.TemporaryDirectory() as directory:
        path = Path(directory) / "schedule.yaml"
        path.write_bytes(content)
        loads_or_refuses(lambda: load_trim_schedule(str(path)), str(path))


METADATA = {
    "rosbag2_bagfile_information": {
        "version": 9,
        "storage_identifier": "mcap",
        "relative_file_paths": ["bag_0.mcap"],
        "topics_with_message_count": [
            {"topic_metadata": {"name": "/fairsep/state", "type": "x"}, "message_count": 3}
        ],
    }
}


@FUZZ
@given(st.one_of(documents(METADATA), st.binary(max_size=100).map(lambda b: {"raw": b})))
def test_bag_metadata_loads_or_refuses(document: Any) -> None:
    with tempfile.TemporaryDirectory() as directory:
        bag = Path(directory)
        raw = document.get("raw") if isinstance(document, dict) else None
        if isinstance(raw, bytes):
            (bag / METADATA_FILE).write_bytes(raw)
        else:
            (bag / METADATA_FILE).write_text(yaml.safe_dump(document))
        (bag / "bag_0.mcap").write_bytes(b"")
        loads_or_refuses(lambda: read_metadata(bag), str(bag))
        loads_or_refuses(lambda: find_mcap_file(bag), str(bag))
