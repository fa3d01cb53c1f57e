"""The input-to-state (ISS) bound on synthetic bags with a known additive input.

A linear flight of the default design's plant (exact discretisation of the closed loop with the
input held over each period), fixed operating points at 0, the controller switched early: plant
mode 1 under K_2 for a window, as `make run` flies it, with a load pulse over that window. The
pulse is a known state-rate input g_w, recorded in AeroDisturbance.state_rate_* (and flagged as
a load through delta_c_mz / moment_z). The analysis must:

- with the true input recorded: report the window's V growth above the disturbance-free bound
  exp(beta_12 tau) and within the ISS bound, and the ISS check hold on the matched stretches;
- with a recorded input far smaller than the one that acted: report the ISS bound violated;
- agree with a numpy recomputation of the ISS bound from P, r and the recorded g.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from fairsep_analysis.analysis import Analysis, analyze_flight
from fairsep_analysis.iss import EPS_GRID_1_S
from fairsep_analysis.report import render_markdown
from fairsep_common.bag.definitions import MessageDefinitionSource
from fairsep_common.bag.reader import (
    COMMAND_TYPE,
    DISTURBANCE_TYPE,
    GAIN_SET_TYPE,
    STATE_TYPE,
    read_flight,
)
from fairsep_common.design import Design

from .conftest import SyntheticBag

DT_S = 0.001
SWITCH_S = 0.3
WINDOW_S = 0.12
END_S = 1.2
#: The load pulse over the window: d omega_z' [rad/s^2], d alpha' [rad/s] (a half sine).
PULSE = np.array([-4.0, 0.02])


def pulse(t_s: float) -> np.ndarray:
    """The load's state-rate input at t_s: a half sine over the mismatch window."""
    if not SWITCH_S < t_s < SWITCH_S + WINDOW_S:
        return np.zeros(2)
    return PULSE * math.sin(math.pi * (t_s - SWITCH_S) / WINDOW_S)


_RATE_FIELDS = ("float64 state_rate_omega_z", "float64 state_rate_alpha")


def _without_rate_fields(text: str) -> str:
    """A definition as recorded before the state-rate fields were added."""
    return "\n".join(line for line in text.split("\n") if not line.startswith(_RATE_FIELDS))


def write_flight(  # noqa: PLR0917 - one synthetic flight, start to end
    bag_dir: Path,
    definitions: MessageDefinitionSource,
    typestore: Any,
    design: Design,
    recorded_fraction: float = 1.0,
    older_definition: bool = False,
) -> Path:
    """The flight of the module docstring; the recorded input is recorded_fraction x the true.

    ``older_definition``: AeroDisturbance as recorded before the state-rate fields existed.
    """
    if older_definition:
        typestore = get_typestore(Stores.ROS2_KILTED)
        for name in (STATE_TYPE, COMMAND_TYPE, GAIN_SET_TYPE):
            typestore.register(get_types_from_msg(definitions.msg_text(name), name))
        old = _without_rate_fields(definitions.msg_text(DISTURBANCE_TYPE))
        typestore.register(get_types_from_msg(old, DISTURBANCE_TYPE))
    types = typestore.types
    bag = SyntheticBag(
        bag_dir,
        definitions,
        typestore,
        disturbance_definition=_without_rate_fields(definitions.definition(DISTURBANCE_TYPE))
        if older_definition
        else None,
    )

    def load(header: Any, step: int, t_s: float) -> Any:
        g = pulse(t_s)
        loaded = float(g[0] != 0.0)
        recorded = recorded_fraction * g
        rates = (
            {}
            if older_definition
            else {"state_rate_omega_z": float(recorded[0]), "state_rate_alpha": float(recorded[1])}
        )
        return types[DISTURBANCE_TYPE](
            header=header, step=step, delta_c_l=0.0, delta_c_d=0.0, delta_c_y=0.0,
            delta_c_mz=0.01 * loaded, moment_z=100.0 * loaded, bolt_torque=0.0,
            uncertainty_factor=np.zeros(1), uncertainty_rows=1, uncertainty_cols=1, **rates,
        )  # fmt: skip

    bag.fly(
        design,
        np.array([math.radians(0.5), 0.0]),
        dt_s=DT_S,
        end_s=END_S,
        switch_s=SWITCH_S,
        window_s=WINDOW_S,
        disturbance=load,
        input_rate=pulse,
    )
    return bag_dir


@pytest.fixture(scope="module")
def flown(
    tmp_path_factory: pytest.TempPathFactory,
    definitions: MessageDefinitionSource,
    typestore: Any,
    design: Design,
) -> Analysis:
    bag = write_flight(tmp_path_factory.mktemp("iss") / "bag", definitions, typestore, design)
    return analyze_flight(read_flight(bag))


def test_a_known_input_breaks_the_disturbance_free_bound_and_meets_the_iss_bound(
    flown: Analysis, design: Design
) -> None:
    assert design.mismatch is not None
    (window,) = flown.metrics["mismatch_windows"]
    assert (window["plant_mode"], window["gain_mode"]) == (1, 2)
    assert window["duration_s"] == pytest.approx(WINDOW_S)
    assert window["disturbed"] is True
    # The load makes V grow beyond what the mismatch alone may (the disturbance-free bound)...
    beta = design.mismatch.growth_rate(1, 2)
    assert window["bound"] == pytest.approx(math.exp(beta * WINDOW_S))
    assert window["v_growth"] > 1.5 * window["bound"]
    assert window["checked_steps"] == 0  # no load-free step in the window: nothing compared
    # ... and within what the mismatch plus the recorded load may (the ISS bound).
    assert window["within_iss_bound"] is True
    assert window["iss_checked_steps"] == window["steps"] + 1
    assert window["v_growth"] <= window["iss_bound"]
    assert window["within_bound"] is True and window["within_bound_basis"] == "iss"
    iss = flown.metrics["certificate"]["iss"]
    assert iss["bound_holds"] is True and iss["violating_steps"] == 0
    assert iss["loads_input"].startswith("AeroDisturbance.state_rate")
    assert iss["eps_grid_1_s"] == list(EPS_GRID_1_S)
    assert iss["rate_1_s"] == pytest.approx(-design.decay_rate)
    # The disturbance-free decay check is unchanged beside it, and holds.
    assert flown.metrics["certificate"]["bound_holds"] is True
    markdown = render_markdown([flown.metrics], ["synthetic"], [])
    assert "ISS bound" in markdown


def test_growth_beyond_what_the_recorded_input_explains_fails_the_iss_check(
    tmp_path: Path, definitions: MessageDefinitionSource, typestore: Any, design: Design
) -> None:
    bag = write_flight(tmp_path / "bag", definitions, typestore, design, recorded_fraction=0.01)
    analysis = analyze_flight(read_flight(bag))
    (window,) = analysis.metrics["mismatch_windows"]
    assert window["disturbed"] is True
    assert window["within_iss_bound"] is False
    assert window["within_bound"] is False and window["within_bound_basis"] == "iss"
    assert window["v_growth"] > window["iss_bound"]
    assert np.any(analysis.series["iss_violation"])


def test_a_bag_without_the_state_rates_is_read_and_its_loaded_steps_not_iss_checked(
    tmp_path: Path, definitions: MessageDefinitionSource, typestore: Any, design: Design
) -> None:
    bag = write_flight(tmp_path / "bag", definitions, typestore, design, older_definition=True)
    log = read_flight(bag)
    assert log.disturbance_state_rates_recorded is False
    analysis = analyze_flight(log)
    (window,) = analysis.metrics["mismatch_windows"]
    assert window["disturbed"] is True
    assert window["within_iss_bound"] is None and window["iss_bound"] is None
    assert window["within_bound"] is None and window["within_bound_basis"] is None
    iss = analysis.metrics["certificate"]["iss"]
    assert iss["loads_input"].startswith("not recorded")
    assert iss["loaded_steps"] == 0 and iss["checked_steps"] > 0


def _numpy_iss(t: np.ndarray, v0: float, g: np.ndarray, P: np.ndarray, r: float) -> np.ndarray:
    """The closed form, summed directly: min over eps of e^{a (t_n - t_0)} V0 + (1/eps) sum_k
    e^{a (t_n - t_k+1)} h/2 (e^{a h} g_k^T P g_k + g_k+1^T P g_k+1), a = r + eps."""
    q = np.einsum("ki,ij,kj->k", g, P, g)
    h = np.diff(t)
    best = np.full(t.size, np.inf)
    with np.errstate(over="ignore", invalid="ignore"):
        for eps in EPS_GRID_1_S:
            a = r + eps
            pieces = 0.5 * h * (np.exp(a * h) * q[:-1] + q[1:]) / eps
            bound = np.empty(t.size)
            bound[0] = v0
            for n in range(1, t.size):
                weights = np.exp(a * (t[n] - t[1 : n + 1]))
                bound[n] = np.exp(a * (t[n] - t[0])) * v0 + float(np.sum(weights * pieces[:n]))
            best = np.fmin(best, bound)
    return best


def test_the_numpy_recomputation_of_the_iss_bound_agrees(flown: Analysis, design: Design) -> None:
    assert design.mismatch is not None
    t = flown.series["t_s"]
    v = flown.series["lyapunov"]
    first = int(np.searchsorted(t, SWITCH_S - 1e-9))
    end = int(np.searchsorted(t, SWITCH_S + WINDOW_S - 1e-9))  # the first matched state
    g = np.array([pulse(float(s)) for s in t[first : end + 1]])  # recorded; x0 fixed: no drift
    assert design.P is not None
    P = design.P
    window = _numpy_iss(
        t[first : end + 1], float(v[first]), g, P, design.mismatch.growth_rate(1, 2)
    )
    np.testing.assert_allclose(flown.series["iss_bound"][first:end], window[:-1], rtol=1e-9)
    (entry,) = flown.metrics["mismatch_windows"]
    assert entry["iss_v_bound_after"] == pytest.approx(window[-1], rel=1e-9)
    # The matched stretch after the window starts at V(t_2) (the load is over there).
    stretch = flown.metrics["certificate"]["iss"]["stretches"][-1]
    assert stretch["start_s"] == pytest.approx(t[end])
    tail = slice(end, t.size)
    g_tail = np.array([pulse(float(s)) for s in t[tail]])
    matched = _numpy_iss(t[tail][:300], float(v[end]), g_tail[:300], P, -design.decay_rate)
    np.testing.assert_allclose(flown.series["iss_bound"][tail][:300], matched, rtol=1e-9)
