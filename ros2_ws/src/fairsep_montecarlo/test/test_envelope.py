"""The airframe envelope of a campaign, and the envelope-robust gain on the nonlinear model.

The shipped vertex file (fairsep_control data/envelopes/envelope-3000.yaml) is what the builder
writes for the envelope-3000 campaign, whose airframe box contains the example campaign's; the
fairing-less vehicle under the robust gain stays stable far beyond the campaigns' CG range,
where the nominal-plant default design does not.
"""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pytest
import yaml

from fairsep_control.core.design_source import synthesise_named_design
from fairsep_control.core.envelope import augment, load_envelope
from fairsep_control.core.requests import EnvelopeDesignRequest, load_named_request
from fairsep_control.core.synthesis import paper_disk_design_request, synthesize_request
from fairsep_montecarlo.campaign import load_campaign
from fairsep_montecarlo.dispersion_parameters import PARAMETERS
from fairsep_montecarlo.envelope import airframe_box, build_envelope, linearise_dispersed, main
from fairsep_sim.core.vehicle import load_vehicle

#: Twice the campaigns' +-3 cm fairing-less CG range, aft.
AFT_CG_M = 0.06
CORNERS = tuple(itertools.product((5.4, 5.8), (20000.0, 22000.0)))


def test_airframe_box_of_the_example_campaign() -> None:
    box = airframe_box(load_campaign("example"))
    assert box["cg.without_fairing.shift_m"] == (-0.03, 0.03)
    assert box["flight.mach"] == (5.4, 5.8)
    assert box["flight.altitude_m"] == (20000.0, 22000.0)
    assert "separation_time_s" not in box and "actuator.time_constant_s" not in box
    assert len(box) == 8


def test_envelope_campaign_box_contains_the_example_campaigns() -> None:
    example = airframe_box(load_campaign("example"))
    envelope = airframe_box(load_campaign("envelope-3000"))
    for name, (low, high) in example.items():
        assert envelope[name][0] <= low and high <= envelope[name][1], name
    # what the example leaves nominal (a factor 1, a shift 0) is inside the wider box too
    for name in envelope.keys() - example.keys():
        nominal = float(PARAMETERS[name].nominal)
        assert envelope[name][0] <= nominal <= envelope[name][1], name
    added = {
        "cg.with_fairing.shift_m",
        "mass.with_fairing.mass_factor",
        "inertia.with_fairing.inertia_zz_factor",
        "aero.with_fairing.cm_damping_factor",
        "aero.without_fairing.cm_damping_factor",
    }
    assert envelope.keys() - example.keys() == added


def test_shipped_vertex_file_is_what_the_builder_writes(tmp_path: Path) -> None:
    out = tmp_path / "envelope-3000.yaml"
    arguments = ["--campaign", "envelope-3000", "--interior-samples", "1000", "--out", str(out)]
    assert main(arguments) == 0
    written = yaml.safe_load(out.read_text(encoding="utf-8"))
    shipped = load_envelope("envelope-3000")
    rebuilt = load_envelope(str(out))
    assert written["box"] == {key: list(value) for key, value in shipped.box.items()}
    for ours, theirs in zip(rebuilt.modes, shipped.modes, strict=True):
        np.testing.assert_allclose(ours.vertex_a, theirs.vertex_a, rtol=1e-10, atol=1e-12)
        np.testing.assert_allclose(ours.vertex_b, theirs.vertex_b, rtol=1e-10, atol=1e-12)
        np.testing.assert_allclose(ours.interior_a, theirs.interior_a, rtol=1e-10, atol=1e-12)
        np.testing.assert_allclose(ours.interior_b, theirs.interior_b, rtol=1e-10, atol=1e-12)


def test_each_vertex_is_linearised_at_its_own_trim() -> None:
    document = build_envelope(
        "probe", "separation-nonlinear", {"flight.mach": (5.4, 5.8)}, interior_samples=0
    )
    vertices = document["configurations"]["without_fairing"]["vertices"]
    assert [v["trim"]["mach"] for v in vertices] == [5.4, 5.8]
    assert vertices[0]["trim"]["alpha_rad"] != vertices[1]["trim"]["alpha_rad"]
    assert vertices[0]["A"] != vertices[1]["A"]


def _fairingless_loop(K: np.ndarray, shift_m: float, mach: float, altitude_m: float) -> float:
    """Largest real part of the closed loop of the CG-shifted fairing-less vehicle at trim."""
    point = linearise_dispersed(
        load_vehicle("default"),
        "without_fairing",
        {
            "cg.without_fairing.shift_m": shift_m,
            "flight.mach": mach,
            "flight.altitude_m": altitude_m,
        },
        (mach, altitude_m),
    )
    A, B = np.array(point["A"]), np.array(point["B"])
    if K.shape[1] == 3:
        A, B = augment(A, B)
    return float(np.max(np.linalg.eigvals(A + B @ K).real))


@pytest.mark.parametrize("name", ["envelope-robust", "envelope-robust-proportional"])
def test_fairingless_vehicle_stays_stable_to_six_cm_aft_cg(name: str) -> None:
    assert isinstance(load_named_request(name), EnvelopeDesignRequest)
    # Through the design cache: the synthesis of these sources, solved once (the fairsep_control
    # tests' synthesis of the same request fills it when they ran first).
    design = synthesise_named_design(name)
    assert design.status == "certified"
    K = design.gains["without_fairing"]
    for mach, altitude in CORNERS:
        for shift in np.linspace(0.0, AFT_CG_M, 7):
            assert _fairingless_loop(K, float(shift), mach, altitude) < 0.0, (mach, altitude, shift)


def test_nominal_plant_default_design_loses_the_aft_cg_vehicle() -> None:
    K = synthesize_request(paper_disk_design_request()).gains["without_fairing"]
    worst = max(_fairingless_loop(K, AFT_CG_M, mach, altitude) for mach, altitude in CORNERS)
    assert worst > 0.0


def test_builder_refuses_a_parameter_that_does_not_change_the_airframe(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "envelope.yaml"
    arguments = ["--scenario", "separation-nonlinear", "--name", "probe", "--out", str(out)]
    assert main([*arguments, "--box", "separation_time_s", "19", "21"]) == 2
    assert "separation_time_s" in capsys.readouterr().err
    assert not out.exists()
