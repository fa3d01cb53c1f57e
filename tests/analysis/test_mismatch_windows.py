"""Mismatch windows on synthetic bags: a linear flight with the controller switched early.

The bag is written with fairsep's BagWriter from messages built here: plant mode 1 flown with the
gains K_2 of the default design for a chosen window, exact discretisation (matrix exponential),
no separation loads. The analysis must report the window, meet the bound exp(beta_12 tau) and
flag a window longer than tau_max.
"""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from fairsep_analysis.analysis import analyze_flight
from fairsep_analysis.report import render_markdown
from fairsep_common.bag.definitions import MessageDefinitionSource
from fairsep_common.bag.reader import (
    DISTURBANCE_TYPE,
    read_flight,
)
from fairsep_common.design import Design

from .conftest import SyntheticBag

DT_S = 0.002
SWITCH_S = 0.5


def write_flight(  # noqa: PLR0917 - one synthetic flight, start to end
    bag_dir: Path,
    definitions: MessageDefinitionSource,
    typestore: Any,
    design: Design,
    window_s: float,
    end_s: float = 1.5,
) -> Path:
    """Mode 1 until SWITCH_S, gains K_2 from then, plant configuration 2 from SWITCH_S + window."""
    types = typestore.types

    def quiet(header: Any, step: int, _t_s: float) -> Any:
        return types[DISTURBANCE_TYPE](
            header=header, step=step, delta_c_l=0.0, delta_c_d=0.0, delta_c_y=0.0,
            delta_c_mz=0.0, moment_z=0.0, bolt_torque=0.0, uncertainty_factor=np.zeros(1),
            uncertainty_rows=1, uncertainty_cols=1, state_rate_omega_z=0.0,
            state_rate_alpha=0.0,
        )  # fmt: skip

    SyntheticBag(bag_dir, definitions, typestore).fly(
        design,
        np.array([math.radians(1.0), 0.0]),
        dt_s=DT_S,
        end_s=end_s,
        switch_s=SWITCH_S,
        window_s=window_s,
        disturbance=quiet,
    )
    return bag_dir


def test_window_longer_than_tau_max_is_flagged_and_its_bound_is_met(
    tmp_path: Path, definitions: MessageDefinitionSource, typestore: Any, design: Design
) -> None:
    assert design.mismatch is not None
    beta = design.mismatch.growth_rate(1, 2)
    tau_max_12 = 1.0 / beta  # V may grow by e
    window_s = round(2.0 * tau_max_12 / DT_S) * DT_S
    bag = write_flight(tmp_path / "bag", definitions, typestore, design, window_s)
    analysis = analyze_flight(read_flight(bag))
    (window,) = analysis.metrics["mismatch_windows"]
    assert (window["plant_mode"], window["gain_mode"]) == (1, 2)
    assert window["start_s"] == pytest.approx(SWITCH_S)
    assert window["duration_s"] == pytest.approx(window_s)
    assert window["growth_rate_1_s"] == pytest.approx(beta)
    assert window["bound"] == pytest.approx(math.exp(beta * window_s))
    assert not window["disturbed"]
    assert window["within_bound"] is True
    assert window["v_growth"] <= window["bound"]
    assert window["tau_max_s"] == pytest.approx(tau_max_12)
    assert window["longer_than_tau_max"] is True
    json.dumps(analysis.metrics)  # JSON-ready
    assert "### Mismatch windows" in render_markdown([analysis.metrics], ["synthetic"], [])
    # Mismatched steps are not decay-checked: the flight meets the decay bound elsewhere.
    assert analysis.metrics["certificate"]["bound_holds"]
    # Against a growth rate it does not satisfy, the window is outside its bound.
    log = read_flight(bag)
    gain_set = log.gain_sets[-1]
    log.gain_sets = [
        dataclasses.replace(
            gain_set, mismatch_growth_rates=np.asarray(gain_set.mismatch_growth_rates) * 0.0 - 1.0
        )
    ]
    (strict,) = analyze_flight(log).metrics["mismatch_windows"]
    assert strict["within_bound"] is False


def test_window_shorter_than_tau_max_is_not_flagged(
    tmp_path: Path, definitions: MessageDefinitionSource, typestore: Any, design: Design
) -> None:
    assert design.mismatch is not None
    bag = write_flight(tmp_path / "bag", definitions, typestore, design, 0.12)
    (window,) = analyze_flight(read_flight(bag)).metrics["mismatch_windows"]
    assert window["duration_s"] == pytest.approx(0.12)
    assert window["within_bound"] is True and window["longer_than_tau_max"] is False
