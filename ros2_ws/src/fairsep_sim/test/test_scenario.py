"""Scenario files: the shipped ones load; invalid ones fail naming the file and the key."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import pytest
import yaml

from fairsep_common.phases import SeparationPhase
from fairsep_sim.core.scenario import SCENARIO_NAMES, ScenarioError, list_scenarios, load_scenario


def test_shipped_scenarios_load() -> None:
    assert set(SCENARIO_NAMES) <= set(list_scenarios())
    default = load_scenario()
    assert default.name == "separation-nonlinear"
    assert default.model == "nonlinear"
    assert default.switch_phase == SeparationPhase.CLEAR_OF_BODY
    linear = load_scenario("paper-3.1-linear")
    assert linear.plant is not None and linear.plant.name == "paper-3.1"
    assert math.isclose(linear.initial_omega_z_rad_s, math.radians(1.0))
    assert linear.disturbance is None
    uncertain = load_scenario("paper-3.2-linear-uncertain")
    assert uncertain.disturbance is not None
    assert uncertain.uncertainty.profile == "constant"


def _write_variant(tmp_path: Path, edit: object) -> Path:
    data = yaml.safe_load(
        (
            Path(__file__).parents[4]
            / "ros2_ws/src/fairsep_sim/fairsep_sim/data/scenarios"
            / "paper-3.2-linear-uncertain.yaml"
        ).read_text()
    )
    assert callable(edit)
    edit(data)
    path = tmp_path / "variant.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


@pytest.mark.parametrize(
    ("edit", "key", "problem"),
    [
        (lambda d: d.update(colour="red"), "colour", "unknown key"),
        (lambda d: d["timing"].update(t_end=3), "timing.t_end", "unknown key"),
        (lambda d: d.pop("flight_condition"), "flight_condition", "missing"),
        (lambda d: d["timing"].pop("duration_s"), "timing.duration_s", "missing"),
        (lambda d: d["timing"].update(duration_s=-1.0), "timing.duration_s", "> 0"),
        (lambda d: d["timing"].update(separation_time_s=99.0), "timing.separation_time_s", "<="),
        (lambda d: d["flight_condition"].update(mach="fast"), "flight_condition.mach", "number"),
        (lambda d: d.update(model="quantum"), "model", "one of"),
        (lambda d: d["separation"].update(switch_phase="later"), "separation.switch_phase", ""),
        (lambda d: d["uncertainty"].update(value=[[1.5]]), "uncertainty.value", "<= 1"),
        (lambda d: d["uncertainty"].update(profile="vertex"), "uncertainty.sign", "missing"),
        (
            lambda d: d.update(actuator={"time_constant_s": 0.0}),
            "actuator.time_constant_s",
            "> 0",
        ),
        (lambda d: d["initial_perturbation"].update(alpha_rad=0.0), "initial_perturbation", ""),
    ],
)
def test_invalid_scenarios_name_file_and_key(
    tmp_path: Path, edit: object, key: str, problem: str
) -> None:
    path = _write_variant(tmp_path, edit)
    with pytest.raises(ScenarioError) as info:
        load_scenario(str(path))
    message = str(info.value)
    assert str(path) in message
    assert f"'{key}" in message
    assert problem in message


def test_bad_shared_separation_file_is_named(tmp_path: Path) -> None:
    separation = tmp_path / "sep.yaml"
    separation.write_text(
        yaml.safe_dump(
            {
                "timeline": {
                    "forward_push_s": 0.01,
                    "clear_of_body_s": 0.005,
                    "safe_distance_s": 0.2,
                    "lateral_push_done_s": 0.3,
                    "forward_acceleration_m_s2": 1.0,
                    "lateral_acceleration_m_s2": 1.0,
                },
            }
        )
    )
    path = _write_variant(tmp_path, lambda d: d["separation"].update(sequence=str(separation)))
    with pytest.raises(ScenarioError, match=r"sep\.yaml: key 'timeline\.clear_of_body_s'"):
        load_scenario(str(path))


def test_unknown_scenario_name_lists_known_ones() -> None:
    with pytest.raises(ScenarioError, match=r"unknown scenarios 'nope'.*paper-3\.1-linear"):
        load_scenario("nope")


def _plant_file(tmp_path: Path, **changes: object) -> Path:
    """paper-3.2 as a user plant file, with top-level keys or mode 2's D/E replaced."""
    plant: dict[str, Any] = {
        "name": "user-plant",
        "state_order": ["omega_z", "alpha"],
        "modes": [
            {
                "name": "with_fairing",
                "A": [[-0.3563, -23.7567], [1.0, -0.0955]],
                "B": [[-25.4341], [0.0]],
                "D": [[2.5], [0.01]],
                "E": [[0.0, 1.0]],
            },
            {
                "name": "without_fairing",
                "A": [[-0.3632, -9.2644], [1.0, -0.2039]],
                "B": [[-74.0901], [-0.0355]],
                "D": [[2.0], [0.009]],
                "E": [[0.0, 1.0]],
            },
        ],
    }
    mode_2 = changes.pop("mode_2", {})
    assert isinstance(mode_2, dict)
    plant["modes"][1].update(mode_2)
    plant.update(changes)
    path = tmp_path / "plant.yaml"
    path.write_text(yaml.safe_dump(plant))
    return path


def test_linear_scenario_flies_the_common_plant_loader(tmp_path: Path) -> None:
    user = _write_variant(tmp_path, lambda d: d.update(plant=str(_plant_file(tmp_path))))
    plant = load_scenario(str(user)).plant
    assert plant is not None and plant.name == "user-plant" and plant.uncertainty_shape == (1, 1)
    nominal = _write_variant(
        tmp_path, lambda d: (d.update(plant="paper-3.2-nominal"), d.pop("uncertainty"))
    )
    plant = load_scenario(str(nominal)).plant
    assert plant is not None and plant.name == "paper-3.2-nominal"
    assert plant.uncertainty_shape == (0, 0)


@pytest.mark.parametrize(
    ("changes", "problem"),
    [
        ({"state_order": ["alpha", "omega_z"]}, r"state_order must be \['omega_z', 'alpha'\]"),
        ({"state_order": None}, r"state_order must be \['omega_z', 'alpha'\], got \['x1', 'x2'\]"),
        (
            {"mode_2": {"D": [[2.5, 0.0], [0.01, 0.0]], "E": [[0.0, 1.0], [1.0, 0.0]]}},
            "modes disagree on the uncertainty shape",
        ),
        ({"mode_2": {"B": [[0.0], [0.0]], "A": [[1.0, 0.0], [0.0, 1.0]]}}, "cannot be stabilised"),
    ],
)
def test_simulator_plant_requirements(
    tmp_path: Path, changes: dict[str, object], problem: str
) -> None:
    plant = _plant_file(tmp_path, **changes)
    path = _write_variant(tmp_path, lambda d: d.update(plant=str(plant)))
    with pytest.raises(ScenarioError, match=problem) as info:
        load_scenario(str(path))
    assert "key 'plant'" in str(info.value)
