"""Property-based fuzzing of the scenario loader.

Mutations of every shipped scenario (and of their YAML bytes) either load or raise a
FairsepError naming the file (or the file it refers to) and the key, never another exception.
"""

from __future__ import annotations

import tempfile
from pathlib import Path
from typing import Any

import yaml
from hypothesis import given
from hypothesis import strategies as st

from fairsep_sim.core.scenario import load_scenario
from fairsep_sim.core.simulation import Simulation
from fuzz_strategies import FUZZ, documents, loads_or_refuses, yaml_bytes

SRC = Path(__file__).resolve().parents[2] / "ros2_ws" / "src"
DATA = SRC / "fairsep_sim" / "fairsep_sim" / "data"
SCENARIOS = {path.stem: path.read_text() for path in sorted((DATA / "scenarios").glob("*.yaml"))}
SEPARATION = (DATA / "separation" / "paper-2.1.yaml").read_text()


def _load_from(directory: str, content: bytes | str, name: str = "scenario.yaml") -> Path:
    path = Path(directory) / name
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content)
    return path


@FUZZ
@given(st.sampled_from(sorted(SCENARIOS)).flatmap(
    lambda name: documents(yaml.safe_load(SCENARIOS[name]))
))  # fmt: skip
def test_scenario_mapping_loads_or_refuses(document: Any) -> None:
    with tempfile.TemporaryDirectory() as directory:
        path = _load_from(directory, yaml.safe_dump(document))
        loads_or_refuses(lambda: load_scenario(str(path)), str(path), "fairsep_sim:data")


@FUZZ
@given(st.sampled_from(sorted(SCENARIOS)).flatmap(lambda name: yaml_bytes(SCENARIOS[name])))
def test_scenario_bytes_load_or_refuse(content: bytes) -> None:
    with tempfile.TemporaryDirectory() as directory:
        path = _load_from(directory, content)
        loads_or_refuses(lambda: load_scenario(str(path)), str(path), "fairsep_sim:data")


@FUZZ
@given(documents(yaml.safe_load(SEPARATION)))
def test_separation_file_loads_or_refuses(document: Any) -> None:
    """A scenario naming a mutated separation file: the error names that file."""
    scenario = yaml.safe_load(SCENARIOS["paper-3.2-linear-uncertain"])
    with tempfile.TemporaryDirectory() as directory:
        separation = _load_from(directory, yaml.safe_dump(document), "separation.yaml")
        scenario["separation"]["sequence"] = str(separation)
        path = _load_from(directory, yaml.safe_dump(scenario))
        loads_or_refuses(lambda: load_scenario(str(path)), str(path), str(separation))
        # (a timeline that no longer fits the scenario is reported against the scenario)


@FUZZ
@given(
    st.floats(allow_nan=True, allow_infinity=True),
    st.floats(allow_nan=True, allow_infinity=True),
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-5, max_value=20),
)
def test_simulation_options_load_or_refuse(
    rate_hz: float, duration_s: float, separation_s: float, substeps: int
) -> None:
    scenario = load_scenario("paper-3.1-linear")
    loads_or_refuses(
        lambda: Simulation(
            scenario,
            control_rate_hz=rate_hz,
            substeps=substeps,
            duration_s=duration_s,
            separation_time_s=separation_s,
        ),
        "control_rate_hz",
        "substeps",
        "duration_s",
        "separation_time_s",
    )
