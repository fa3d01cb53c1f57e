"""Campaign files: the shipped ones load; a bad file gets one clear error naming the key."""

from __future__ import annotations

import copy
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
import yaml

from fairsep_montecarlo.campaign import CampaignError, campaign_names, load_campaign, parse_campaign
from fairsep_montecarlo.campaign_output import CAMPAIGN_FILE, TABLE_FILE, load_output

GAINS = str(Path(__file__).parent / "data" / "gains_default.yaml")
GOOD: dict[str, Any] = {
    "name": "unit",
    "runs": 4,
    "master_seed": 7,
    "case": {"scenario": "separation-nonlinear", "gains": GAINS, "duration_s": 0.5},
    "dispersions": {
        "separation_time_s": {"distribution": "uniform", "low": 0.1, "high": 0.2},
        "disturbance.scale": {
            "distribution": "truncated_normal",
            "mean": 1.0,
            "std": 0.2,
            "low": 0.5,
            "high": 1.5,
        },
        "initial.alpha_rad": {"distribution": "normal", "mean": 0.0, "std": 0.001},
    },
    "requirements": {"peak_omega_z_rad_s": {"max": 0.35}},
}


def _with(path: tuple[str, ...], value: Any) -> dict[str, Any]:
    data = copy.deepcopy(GOOD)
    target = data
    for key in path[:-1]:
        target = target[key]
    if value is KeyError:
        del target[path[-1]]
    else:
        target[path[-1]] = value
    return data


def test_the_shipped_campaigns_load_and_the_example_is_large_enough() -> None:
    assert {"example", "envelope-3000", "switching-stress"} <= set(campaign_names())
    example = load_campaign("example")
    assert example.mode == "dispersion" and example.case.model == "nonlinear"
    assert example.runs >= 1000
    assert len(example.dispersions) >= 10 and example.requirements
    envelope = load_campaign("envelope-3000")
    assert envelope.runs == 3000 and envelope.master_seed == example.master_seed
    assert envelope.requirements == example.requirements
    # the example's dispersions unchanged, plus the with-fairing CG, mass and inertia, the pitch
    # damping of both configurations and the sensor noise
    ours = {d.parameter: d for d in envelope.dispersions}
    assert all(ours[d.parameter] == d for d in example.dispersions)
    assert ours.keys() - {d.parameter for d in example.dispersions} == {
        "cg.with_fairing.shift_m",
        "mass.with_fairing.mass_factor",
        "inertia.with_fairing.inertia_zz_factor",
        "aero.with_fairing.cm_damping_factor",
        "aero.without_fairing.cm_damping_factor",
        "sensor.omega_z.noise_rad_s",
        "sensor.alpha.noise_rad",
    }
    stress = load_campaign("switching-stress")
    assert stress.mode == "switching_stress" and stress.switching is not None


def test_a_good_mapping_parses() -> None:
    campaign = parse_campaign(GOOD, "good.yaml")
    assert [d.parameter for d in campaign.dispersions] == list(GOOD["dispersions"])
    assert campaign.requirements[0].metric == "peak_omega_z_rad_s"
    assert campaign.with_runs(2).runs == 2


@pytest.mark.parametrize(
    ("path", "value", "expected"),
    [
        (("runs",), KeyError, "good.yaml: runs: missing"),
        (("runs",), 0, "good.yaml: runs: must be >= 1"),
        (("master_seed",), "x", "good.yaml: master_seed: must be an integer"),
        (("nmae",), "typo", "good.yaml: nmae: unknown key (did you mean 'name'?)"),
        (
            ("dispersions", "disturbance.sclae"),
            {"distribution": "uniform", "low": 0, "high": 1},
            "dispersions.disturbance.sclae: unknown parameter (did you mean 'disturbance.scale'?)",
        ),
        (
            ("dispersions", "separation_time_s", "distribution"),
            "lognormal",
            "dispersions.separation_time_s.distribution: 'lognormal' is not one of",
        ),
        (
            ("dispersions", "separation_time_s", "high"),
            0.05,
            "dispersions.separation_time_s.high: must be greater than low",
        ),
        (
            ("dispersions", "disturbance.scale", "low"),
            -1.0,
            "dispersions.disturbance.scale.low: -1 is below the parameter's minimum 0",
        ),
        (
            ("dispersions", "separation_time_s"),
            {"distribution": "normal", "mean": 0.1, "std": 0.01},
            "dispersions.separation_time_s.distribution: normal is unbounded",
        ),
        (
            ("dispersions", "uncertainty.factor"),
            {"distribution": "uniform", "low": -1, "high": 1},
            "dispersions.uncertainty.factor: applies to the linear model",
        ),
        (
            ("dispersions", "sensor.noise_seed"),
            {"distribution": "uniform", "low": 0, "high": 9},
            "dispersions.sensor.noise_seed: is set from each run's seed",
        ),
        (
            ("requirements", "peak_omega"),
            {"max": 1.0},
            "requirements.peak_omega: unknown metric",
        ),
        (("requirements", "peak_omega_z_rad_s"), {"max": "big"}, "must be a number"),
        (("case", "gains"), "/nonexistent/gains.yaml", "case.gains: /nonexistent/gains.yaml"),
        (("case", "scenario"), "no-such-scenario", "case.scenario:"),
    ],
)
def test_a_bad_campaign_names_the_key(path: tuple[str, ...], value: Any, expected: str) -> None:
    with pytest.raises(CampaignError) as error:
        parse_campaign(_with(path, value), "good.yaml")
    assert expected in str(error.value)
    assert "\n" not in str(error.value)


def test_the_cli_prints_one_line_and_exits_2_on_a_bad_campaign(tmp_path: Path) -> None:
    bad = _with(("dispersions", "flight.mach"), {"distribution": "uniform", "low": 6, "high": 5})
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(bad))
    run = subprocess.run(
        [sys.executable, "-m", "fairsep_montecarlo.cli", "run", "--campaign", str(path),
         "--out", str(tmp_path / "out")],
        capture_output=True,
        text=True,
        check=False,
    )  # fmt: skip
    assert run.returncode == 2, run.stderr
    lines = run.stderr.strip().splitlines()
    assert lines == [
        f"montecarlo: {path}: dispersions.flight.mach.high: must be greater than low (6), got 5"
    ]
    assert not (tmp_path / "out").exists()


def test_an_unknown_campaign_name_lists_the_shipped_ones() -> None:
    with pytest.raises(CampaignError, match=r"shipped: .*example"):
        load_campaign("no-such-campaign")


def test_a_campaign_directory_is_read_through_the_bounded_loader(tmp_path: Path) -> None:
    # An alias bomb in a finished campaign's campaign.yaml: a few hundred bytes that expand
    # to 10^8 nodes. It is refused by its expanded size before any value is built.
    (tmp_path / TABLE_FILE).write_bytes(b"")
    lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
    lines += [f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 10)}]" for i in range(1, 8)]
    (tmp_path / CAMPAIGN_FILE).write_text("\n".join(lines) + "\n", encoding="utf-8")
    with pytest.raises(CampaignError, match="expands to more than"):
        load_output(tmp_path)
