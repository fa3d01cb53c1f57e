"""The envelope-robust design: certified over the shipped vertex file, re-checked with numpy.

docs/synthesis.md, "Envelope-robust design". The synthesis runs once per module (about 20 s);
the checks recompute every figure from the design's P, K and the stored linearisations.
"""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Callable
from importlib import resources
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy.optimize import brentq

from fairsep_common.control_law import INTEGRATOR_RULE
from fairsep_common.design import (
    EnvelopeReference,
    Integrator,
    LmiRegion,
    design_id,
    gain_set_message_fields,
)
from fairsep_common.errors import GainFileError
from fairsep_common.gains_file import load_gains_yaml, write_gains_yaml
from fairsep_control.core import envelope_synthesis
from fairsep_control.core.design_source import DesignSourceError, recheck, resolve_design
from fairsep_control.core.envelope import INTEGRAL_STATE, augment, load_envelope
from fairsep_control.core.envelope_certificate import (
    GAIN_MARGIN_FLOOR_DB,
    PHASE_MARGIN_FLOOR_DEG,
    Region,
    certify_envelope,
    decay_margins,
    sector_margins,
)
from fairsep_control.core.envelope_synthesis import EnvelopeDesign
from fairsep_control.core.errors import SynthesisError
from fairsep_control.core.loop_margins import loop_margins, sampled_loop
from fairsep_control.core.requests import (
    EnvelopeDesignRequest,
    load_design_request,
    load_named_request,
)
from fairsep_control.core.synthesis import paper_disk_design_request, synthesize_request
from fairsep_control.synthesize_cli import main

WINDOW_S = 0.15


@pytest.fixture(scope="module")
def robust(envelope_design: Callable[[str], EnvelopeDesign]) -> EnvelopeDesign:
    return envelope_design("envelope-robust")


def test_shipped_envelope_holds_vertices_and_interior_points() -> None:
    envelope = load_envelope("envelope-3000")
    assert envelope.mode_names == ("with_fairing", "without_fairing")
    assert envelope.state_order == ("omega_z", "alpha")
    counts = {mode.name: len(mode.vertex_a) for mode in envelope.modes}
    # with_fairing: CG, mass, inertia, cm_alpha, pitch damping, Mach, altitude; without_fairing
    # also cm_delta.
    assert counts == {"with_fairing": 128, "without_fairing": 256}
    for mode in envelope.modes:
        assert len(mode.interior_a) >= 1000
        low = np.array([envelope.box[name][0] for name in mode.parameters])
        high = np.array([envelope.box[name][1] for name in mode.parameters])
        assert np.all(mode.interior_values >= low) and np.all(mode.interior_values <= high)
        corners = {tuple(row) for row in mode.vertex_values}
        assert len(corners) == 2 ** len(mode.parameters)
    assert envelope.actuator_time_constant_s == (0.015, 0.025)
    assert envelope.control_period_s == pytest.approx(1e-3)


def test_robust_design_is_certified_over_every_vertex_and_the_interior(
    robust: EnvelopeDesign,
) -> None:
    design = robust.design
    assert design.status == "certified", design.message
    assert design.state_order == ("omega_z", "alpha", INTEGRAL_STATE)
    assert design.P is not None
    envelope = robust.envelope
    region = Region(robust.request.decay, robust.request.sector_half_angle_deg)
    W = np.linalg.inv(design.P)
    for mode in envelope.modes:
        K = design.gains[mode.name]
        assert K.shape == (1, 3)
        for A, B in ((mode.vertex_a, mode.vertex_b), (mode.interior_a, mode.interior_b)):
            A_a, B_a = augment(A, B)
            loops = A_a + B_a @ K
            assert np.all(decay_margins(loops, W, region.decay) > 0.0)
            assert np.all(sector_margins(loops, W, region.theta_rad) > 0.0)
            eigenvalues = np.linalg.eigvals(loops)
            assert np.all(eigenvalues.real < -region.decay)
            damping = -eigenvalues.real / np.abs(eigenvalues)
            assert np.all(damping >= math.cos(region.theta_rad) - 1e-12)


def test_robust_design_certifies_both_mismatch_directions(robust: EnvelopeDesign) -> None:
    design = robust.design
    assert design.mismatch is not None
    assert {(p.plant_mode, p.gain_mode) for p in design.mismatch.pairs} == {(1, 2), (2, 1)}
    assert design.mismatch.tau_max_s >= WINDOW_S * (1 - 1e-9)
    assert robust.certificate is not None
    for pair in ("1|2", "2|1"):
        assert robust.certificate.figures[f"tau_max_s:{pair}"] >= WINDOW_S * (1 - 1e-9)


def test_robust_design_margins_at_the_elevator(robust: EnvelopeDesign) -> None:
    assert robust.certificate is not None
    margins = robust.certificate.margins
    envelope = robust.envelope
    vertices = sum(len(mode.vertex_a) for mode in envelope.modes)
    assert len(margins) == 2 * vertices  # both ends of the actuator lag range
    assert {entry["actuator_time_constant_s"] for entry in margins} == {0.015, 0.025}
    for entry in margins:
        assert entry["gain_margin_db"] >= GAIN_MARGIN_FLOOR_DB
        assert entry["phase_margin_deg"] >= PHASE_MARGIN_FLOOR_DEG
        assert entry["closed_loop_radius"] < 1.0


def _sampled_radius(A: np.ndarray, B: np.ndarray, K: np.ndarray, lag: float) -> float:
    Phi, Gamma = sampled_loop(A, B, lag, 1e-3)
    K_row = np.zeros((1, Phi.shape[0]))
    K_row[0, : K.size] = K.ravel()
    return float(np.max(np.abs(np.linalg.eigvals(Phi + Gamma @ K_row))))


def test_gain_margins_are_where_the_sampled_loop_loses_stability(robust: EnvelopeDesign) -> None:
    assert robust.certificate is not None
    checked = 0
    for mode in robust.envelope.modes:
        mode_name = mode.name
        entries = [e for e in robust.certificate.margins if e["mode"] == mode_name]
        worst = min(
            entries,
            key=lambda e: math.inf if e["gain_margin_db"] is None else e["gain_margin_db"],
        )
        A, B = augment(mode.vertex_a[worst["vertex"]], mode.vertex_b[worst["vertex"]])
        K = robust.design.gains[mode_name]
        lag = worst["actuator_time_constant_s"]
        for key, sign in (("upper_gain_margin_db", 1.0), ("lower_gain_margin_db", -1.0)):
            if worst[key] is None:
                continue
            factor = 10.0 ** (sign * worst[key] / 20.0)
            inside, outside = factor ** (1 - 1e-3), factor ** (1 + 1e-3)
            assert _sampled_radius(A, B, inside * K, lag) < 1.0
            assert _sampled_radius(A, B, outside * K, lag) > 1.0
            checked += 1
    assert checked >= 2


def test_vertex_recheck_fails_for_a_gain_certified_on_the_nominal_plant_only() -> None:
    nominal = synthesize_request(paper_disk_design_request())
    assert nominal.status == "certified"  # certified for its own (paper-3.2) plant
    assert nominal.P is not None and nominal.W is not None
    envelope = load_envelope("envelope-3000")
    # Its own certified decay and the loosest sector: the envelope, not the region, fails it.
    region = Region(0.5 * nominal.decay_rate, 89.0)
    certificate = certify_envelope(
        envelope, nominal.gains, nominal.P, nominal.W, region, with_margins=False
    )
    failed = {check.name for check in certificate.checks if not check.passed}
    assert "decay_vertices:without_fairing" in failed
    assert "poles_in_region_vertices:without_fairing" in failed
    # and at some vertex the closed loop is not even stable (the aft-CG corners)
    mode = envelope.modes[1]
    loops = mode.vertex_a + mode.vertex_b @ nominal.gains["without_fairing"]
    assert np.max(np.linalg.eigvals(loops).real) > 0.0


def test_written_gains_pass_a_numpy_recheck_of_the_raw_envelope_file(
    robust: EnvelopeDesign, tmp_path: Path
) -> None:
    """The decay, sector and mismatch figures recomputed from the written P and K and the
    shipped file's (A, B) with numpy and PyYAML alone, none of fairsep's functions."""
    path = tmp_path / "gains.yaml"
    write_gains_yaml(robust.design, path)
    gain_set = yaml.safe_load(path.read_text(encoding="utf-8"))["/**"]["ros__parameters"]
    gain_set = gain_set["gain_set"]
    n = int(gain_set["n_states"])
    P = np.array(gain_set["P"], dtype=float).reshape(n, n)
    K = {name: np.array(row, dtype=float).reshape(1, n) for name, row in gain_set["K"].items()}
    text = (
        resources.files("fairsep_control")
        .joinpath("data", "envelopes", "envelope-3000.yaml")
        .read_text(encoding="utf-8")
    )
    document = yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    values, vectors = np.linalg.eigh(np.linalg.inv(P))
    root = vectors @ np.diag(np.sqrt(values)) @ vectors.T  # W^(1/2)
    inverse_root = vectors @ np.diag(1.0 / np.sqrt(values)) @ vectors.T
    decay, theta = robust.request.decay, math.radians(robust.request.sector_half_angle_deg)
    s, c = math.sin(theta), math.cos(theta)
    names = document["mode_names"]
    for index, name in enumerate(names):
        vertices = document["configurations"][name]["vertices"]
        A = np.zeros((len(vertices), n, n))
        B = np.zeros((len(vertices), n, 1))
        A[:, :2, :2] = [vertex["A"] for vertex in vertices]
        B[:, :2, :] = [vertex["B"] for vertex in vertices]
        A[:, 2, 1] = 1.0  # alpha_integral' = alpha - alpha0
        scaled = inverse_root @ (A + B @ K[name]) @ root
        symmetric = scaled + np.swapaxes(scaled, 1, 2)
        skew = scaled - np.swapaxes(scaled, 1, 2)
        decay_residual = np.linalg.eigvalsh(symmetric + 2 * decay * np.eye(n)).max()
        sector = np.block([[s * symmetric, c * skew], [-c * skew, s * symmetric]])
        assert decay_residual < 0.0 and np.linalg.eigvalsh(sector).max() < 0.0, name
        mismatched = inverse_root @ (A + B @ K[names[1 - index]]) @ root
        beta = np.linalg.eigvalsh(mismatched + np.swapaxes(mismatched, 1, 2)).max()
        assert 1.0 / beta >= WINDOW_S * (1 - 1e-9), name  # tau_max of plant `name`, other gains


def test_three_state_gain_set_round_trips_through_the_gains_file(
    robust: EnvelopeDesign, tmp_path: Path
) -> None:
    path = tmp_path / "gains.yaml"
    write_gains_yaml(robust.design, path)
    loaded = load_gains_yaml(path)
    assert loaded.id == robust.design.id
    assert loaded.state_order == ("omega_z", "alpha", INTEGRAL_STATE)
    for name, K in robust.design.gains.items():
        np.testing.assert_array_equal(loaded.gains[name], K)


def test_loop_margins_match_an_integrator_with_lag_and_hold() -> None:
    k, lag, period = 5.0, 0.02, 1e-3
    result = loop_margins(np.zeros((1, 1)), np.ones((1, 1)), [[-k]], lag, period)
    # L(s) = k / (s (lag s + 1)) with the hold's exact phase lag w T / 2 (and its sinc droop).

    def magnitude(w: float) -> float:
        droop = abs(math.sin(w * period / 2) / (w * period / 2))
        return k * droop / (w * math.hypot(1.0, w * lag)) - 1.0

    def phase(w: float) -> float:
        return math.pi / 2 + math.atan(w * lag) + w * period / 2

    crossover = brentq(magnitude, 0.1, 100.0)
    expected_pm = math.degrees(math.pi - phase(crossover))
    # the discretised integrator's phase differs from 1/s by a term of order (w T)^2
    assert result.phase_margin_deg == pytest.approx(expected_pm, abs=0.2)
    assert result.crossover_rad_s == pytest.approx(crossover, rel=1e-3)
    w180 = brentq(lambda w: phase(w) - math.pi, 1.0, 3000.0)
    expected_gm = -20 * math.log10(magnitude(w180) + 1.0)
    assert result.upper_gain_margin_db == pytest.approx(expected_gm, abs=0.3)
    assert result.closed_loop_radius < 1.0


def test_loop_margins_see_a_static_divergence_at_zero_frequency() -> None:
    # x' = -x + u under u = 0.5 x: stable (pole -0.5) until the gain doubles (pole at 0), where
    # L(z = 1) = -0.5 sits on the negative real axis without crossing it.
    result = loop_margins(-np.ones((1, 1)), np.ones((1, 1)), [[0.5]], 0.02, 1e-3)
    assert result.upper_gain_margin_db == pytest.approx(20 * math.log10(2.0), abs=1e-6)
    assert result.closed_loop_radius < 1.0


def test_cli_json_reports_margins_and_region(
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
    envelope_design: Callable[[str], EnvelopeDesign],
) -> None:
    """The CLI's report of a synthesis; the synthesis itself is the session's one of the same
    request (test_shipped_designs certifies it), not solved again."""

    def session_synthesis(request: EnvelopeDesignRequest) -> EnvelopeDesign:
        assert request == load_named_request(request.name)  # the shipped request, unchanged
        return envelope_design(request.name)

    monkeypatch.setattr(envelope_synthesis, "synthesize_envelope", session_synthesis)
    status = main(["--design", "envelope-robust-proportional", "--json"])
    output = json.loads(capsys.readouterr().out)
    assert status == 0
    assert output["status"] == "certified"
    assert output["theorem"] == "envelope-robust"
    assert output["region"]["kind"] == "decay+sector"
    assert output["margins"] and all(
        entry["gain_margin_db"] >= GAIN_MARGIN_FLOOR_DB for entry in output["margins"]
    )
    assert {check["name"] for check in output["checks"]} >= {
        "gain_margin:without_fairing",
        "phase_margin:without_fairing",
        "mismatch_window:1|2",
        "mismatch_window:2|1",
    }


def test_cli_refuses_paper_options_on_an_envelope_design(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main(["--design", "envelope-robust", "--theorem", "2"]) == 2
    assert "--theorem" in capsys.readouterr().err


def test_the_paper_theorem_loader_refuses_an_envelope_design_by_name() -> None:
    with pytest.raises(SynthesisError, match="envelope-robust"):
        load_design_request("envelope-robust")


def test_the_gains_file_carries_what_the_law_and_its_recheck_need(
    robust: EnvelopeDesign, tmp_path: Path
) -> None:
    path = tmp_path / "gains.yaml"
    write_gains_yaml(robust.design, path)
    loaded = load_gains_yaml(path)
    assert loaded.integrator == Integrator(INTEGRAL_STATE, robust.envelope.control_period_s)
    assert loaded.integrator.rule == INTEGRATOR_RULE
    assert loaded.lmi_region == LmiRegion(1.0, 45.0)
    assert loaded.envelope == EnvelopeReference("envelope-3000", robust.envelope.sha256)
    assert len(robust.envelope.sha256) == 64
    # the controller's source: the file, re-checked against the envelope with numpy alone
    flown, source = resolve_design({}, str(path), "default")
    assert flown.id == robust.design.id and str(path) in source
    fields = gain_set_message_fields(loaded)
    assert fields["integrator_state"] == INTEGRAL_STATE
    assert fields["integrator_period"] == robust.envelope.control_period_s
    assert fields["integrator_rule"] == INTEGRATOR_RULE
    assert fields["has_lmi_region"] and fields["region_decay"] == 1.0
    assert fields["region_sector_half_angle_deg"] == 45.0
    assert fields["envelope_id"] == "envelope-3000"
    assert fields["envelope_sha256"] == robust.envelope.sha256


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        ("period_s: 0.001", "period_s: 0.002", "was edited"),
        ("decay: 1.0", "decay: 1.5", "was edited"),
        ("sector_half_angle_deg: 45.0", "sector_half_angle_deg: 60.0", "was edited"),
        ("name: envelope-3000", "name: other", "was edited"),
        ("rule: conditional-integration", "rule: clamping", "not the law's"),
    ],
)
def test_edited_integrator_region_or_envelope_fields_are_refused(
    robust: EnvelopeDesign, tmp_path: Path, old: str, new: str, message: str
) -> None:
    path = tmp_path / "gains.yaml"
    write_gains_yaml(robust.design, path)
    text = path.read_text(encoding="utf-8")
    assert old in text
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    with pytest.raises(GainFileError, match=message):
        load_gains_yaml(path)


def test_the_recheck_refuses_another_envelope_file(robust: EnvelopeDesign) -> None:
    other = dataclasses.replace(
        robust.design, envelope=EnvelopeReference("envelope-3000", "0" * 64), id=""
    )
    other = dataclasses.replace(other, id=design_id(other))
    with pytest.raises(DesignSourceError, match="vertex file changed"):
        recheck(other)
    detuned = dict(robust.design.gains)
    detuned["without_fairing"] = -detuned["without_fairing"]
    bad = dataclasses.replace(robust.design, gains=detuned, id="")
    with pytest.raises(DesignSourceError, match="independent check"):
        recheck(dataclasses.replace(bad, id=design_id(bad)))
