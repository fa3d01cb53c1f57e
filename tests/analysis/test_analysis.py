"""`analyze` on bags from real runs of the stack: columns, metrics, certificate, report."""

from __future__ import annotations

import dataclasses
import json
import math
import subprocess
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from rosbags.highlevel import AnyReader

from fairsep_analysis.analysis import AnalysisOptions, analyze_flight
from fairsep_common.bag.reader import read_flight, summarise

from .conftest import ANALYZE


def analyze(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [str(ANALYZE), *args], capture_output=True, text=True, timeout=120, check=False
    )


def deserialized(bag: Path, topic: str) -> list[Any]:
    with AnyReader([bag]) as reader:
        connections = [c for c in reader.connections if c.topic == topic]
        return [
            reader.deserialize(raw, c.msgtype)
            for c, _, raw in reader.messages(connections=connections)
        ]


def stamp(message: Any) -> float:
    return float(message.header.stamp.sec) + 1e-9 * float(message.header.stamp.nanosec)


@pytest.mark.parametrize("which", ["linear_run", "nonlinear_run"])
def test_columns_equal_rosbags_deserialisation(which: str, request: pytest.FixtureRequest) -> None:
    bag = request.getfixturevalue(which) / "bag"
    log = read_flight(bag)
    assert log.slow_path_messages == 0 and not log.partial
    states = deserialized(bag, "/fairsep/state")
    commands = deserialized(bag, "/fairsep/elevator_cmd")
    disturbances = deserialized(bag, "/fairsep/aero_disturbance")
    statuses = deserialized(bag, "/fairsep/controller_status")
    for name, field in (
        ("omega_z_rad_s", "omega_z"),
        ("alpha_rad", "alpha"),
        ("delta_e_rad", "delta_e"),
        ("state_step", "step"),
        ("configuration", "configuration"),
    ):
        assert np.array_equal(getattr(log, name), [getattr(m, field) for m in states]), name
    assert np.array_equal(log.state_t_s, [stamp(m) for m in states])
    assert np.array_equal(log.command_unsaturated_rad, [m.delta_e_unsaturated for m in commands])
    assert np.array_equal(log.command_hold, [m.hold for m in commands])
    assert np.array_equal(log.command_mode, [m.mode for m in commands])
    assert np.array_equal(log.delta_c_l, [m.delta_c_l for m in disturbances])
    assert np.array_equal(log.bolt_torque_nm, [m.bolt_torque for m in disturbances])
    factors = [list(m.uncertainty_factor) for m in disturbances]
    assert np.array_equal(log.uncertainty_factor, np.array(factors).reshape(len(factors), -1))
    assert np.array_equal(log.status_missed_steps, [m.missed_steps for m in statuses])
    assert np.array_equal(log.status_lyapunov, [m.lyapunov_value for m in statuses], equal_nan=True)


def test_analyze_writes_metrics_report_and_figures(linear_run: Path) -> None:
    result = analyze(str(linear_run))
    assert result.returncode == 0, result.stderr
    report = linear_run / "report"
    metrics = json.loads((report / "metrics.json").read_text())
    states = deserialized(linear_run / "bag", "/fairsep/state")
    t = np.array([stamp(m) for m in states])
    omega = np.array([m.omega_z for m in states])
    alpha = np.array([m.alpha for m in states])
    t0, t4 = 0.5, 0.8  # BOLT_FIRED and LATERAL_PUSH_DONE (t0 + 0.30 s)
    windows = {"pre": t < t0 - 1e-9, "separation": (t >= t0 - 1e-9) & (t <= t4 + 1e-9)}
    windows["post"] = t > t4 + 1e-9
    for phase, mask in windows.items():
        entry = metrics["phases"][phase]
        assert entry["steps"] == int(np.count_nonzero(mask))
        assert entry["peak_abs_omega_z_rad_s"] == pytest.approx(np.max(np.abs(omega[mask])))
        assert entry["peak_abs_alpha_rad"] == pytest.approx(np.max(np.abs(alpha[mask])))
        assert entry["peak_abs_delta_e_rad"] > 0.0
    # the paper's initial state is 1 deg/s; the separation hits much harder
    assert metrics["phases"]["pre"]["peak_abs_omega_z_rad_s"] == pytest.approx(math.radians(1.0))
    assert metrics["phases"]["separation"]["peak_abs_omega_z_rad_s"] > math.radians(5.0)
    assert "settling_time_s" in metrics["phases"]["post"]
    separation = metrics["separation"]
    assert separation["bolt_fired_time_s"] == pytest.approx(t0)
    assert separation["switch_time_s"] == pytest.approx(t0)
    assert separation["switch_delay_after_bolt_fired_steps"] == 0
    assert metrics["lockstep"]["states_without_command"] == 0
    assert metrics["phases"]["separation"]["disturbance"]["peak_abs_bolt_torque_nm"] > 0.0
    assert metrics["phases"]["pre"]["disturbance"]["peak_abs_bolt_torque_nm"] == 0.0
    assert not metrics["partial"]
    for name in ("fig5_disturbance", "fig8_response", "fig11_separation", "elevator", "lyapunov"):
        assert (report / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert f"({name}.png)" in (report / "report.md").read_text()


def test_decay_bound_on_the_linear_flight(linear_run: Path) -> None:
    log = read_flight(linear_run / "bag")
    certificate = analyze_flight(log).metrics["certificate"]
    assert certificate["evaluated"]
    assert certificate["max_rel_diff_vs_controller_lyapunov"] < 1e-9
    stretches = certificate["stretches"]
    after = [s for s in stretches if s["start_s"] > 0.5 and s["steps"] > 100]
    assert after, stretches  # the flight after the separation loads is checked
    assert all(s["violating_steps"] == 0 for s in after), after
    # the same flight against a certificate it does not satisfy: ten times the decay rate
    faster = dataclasses.replace(log.gain_sets[-1], decay_rate=10.0 * log.gain_sets[-1].decay_rate)
    log.gain_sets = [faster]
    strict = analyze_flight(log).metrics["certificate"]
    assert not strict["bound_holds"]
    assert strict["violating_steps"] > 100
    assert strict["violations"][0]["max_excess"] > 0.0


def test_uncertainty_as_disturbance_leaves_nothing_to_check_with_constant_f(
    linear_run: Path,
) -> None:
    log = read_flight(linear_run / "bag")
    metrics = analyze_flight(log, AnalysisOptions(uncertainty_as_disturbance=True)).metrics
    assert metrics["phases"]["pre"]["disturbance"]["peak_uncertainty_norm"] == pytest.approx(1.0)
    assert metrics["certificate"]["checked_steps"] == 0  # F = I throughout this scenario


def test_nonlinear_flight_reports_the_switch_against_the_configuration_change(
    nonlinear_run: Path,
) -> None:
    metrics = analyze_flight(read_flight(nonlinear_run / "bag")).metrics
    separation = metrics["separation"]
    events = separation["event_times_s"]
    assert separation["configuration_change_time_s"] == pytest.approx(events["CLEAR_OF_BODY"])
    assert separation["switch_minus_configuration_change_s"] == pytest.approx(
        events["BOLT_FIRED"] - events["CLEAR_OF_BODY"]
    )
    certificate = metrics["certificate"]
    assert certificate["evaluated"] and certificate["checked_steps"] > 0
    assert certificate["violation_count"] == len(certificate["violations"])


def test_compare_puts_two_runs_side_by_side(linear_run: Path, nonlinear_run: Path) -> None:
    out = linear_run.parent / "compare-report"
    result = analyze(str(linear_run), "--compare", str(nonlinear_run), "--out", str(out))
    assert result.returncode == 0, result.stderr
    metrics = json.loads((out / "metrics.json").read_text())
    assert set(metrics) == {"run", "compare"}
    assert metrics["compare"]["bag"].startswith(str(nonlinear_run))
    text = (out / "report.md").read_text()
    assert "## Side by side" in text and nonlinear_run.name in text


def test_summary_of_the_scenario_tool_still_reads(linear_run: Path) -> None:
    summary = summarise(read_flight(linear_run / "bag"))
    recorded = json.loads((linear_run / "summary.json").read_text())
    assert summary["states"] == recorded["states"]
    assert summary["after_switch"] == recorded["after_switch"]
