"""Switching stress: the flight design stays bounded, per-mode pole placement need not."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import distributed
import numpy as np
import pytest

from fairsep_common.gains_file import load_gains_yaml
from fairsep_montecarlo.campaign import CampaignError, parse_campaign
from fairsep_montecarlo.campaign_run import rerun, run_campaign, same_to_rounding
from fairsep_montecarlo.switching import comparator_gains, make_case

DASK: Any = distributed  # partly typed: its calls are untyped
GAINS = str(Path(__file__).parent / "data" / "gains_default.yaml")


def _campaign(runs: int = 12, **stress: Any) -> Any:
    return parse_campaign(
        {
            "name": "stress-unit",
            "mode": "switching_stress",
            "runs": runs,
            "master_seed": 3,
            "batch_size": 5,
            "case": {"scenario": "paper-3.2-linear-uncertain", "gains": GAINS},
            "switching_stress": {
                "dwell_s": [0.05, 1.0],
                "duration_s": 20.0,
                "step_s": 0.001,
                "uncertainty": True,
                "bounded_growth": 100.0,
                "comparator_poles": {
                    "with_fairing": [[-0.2, 1.99]],
                    "without_fairing": [[-1.0, 9.95]],
                },
                **stress,
            },
        },
        "stress.yaml",
    )


def test_the_comparator_places_each_modes_poles() -> None:
    campaign = _campaign()
    case = make_case(campaign, load_gains_yaml(GAINS))
    assert campaign.switching is not None
    for mode, K in zip(
        case.plant.modes, comparator_gains(case.plant, campaign.switching), strict=True
    ):
        poles = np.sort_complex(np.linalg.eigvals(mode.A + mode.B @ K))
        wanted = np.sort_complex(np.array(campaign.switching.comparator_poles[mode.name]))
        assert np.allclose(poles, wanted, atol=1e-8)
        assert np.all(poles.real < 0)  # each configuration alone is stable


def test_unstable_comparator_poles_are_refused() -> None:
    with pytest.raises(CampaignError, match=r"comparator_poles\.with_fairing: every pole"):
        _campaign(comparator_poles={"with_fairing": [0.5, -1.0], "without_fairing": [-1, -2]})


@pytest.mark.slow
def test_the_flight_design_stays_bounded_and_the_comparator_does_not(tmp_path: Path) -> None:
    with DASK.Client(
        processes=False, n_workers=1, threads_per_worker=1, dashboard_address=":0"
    ) as client:
        output = run_campaign(_campaign(), tmp_path, client=client, progress=False)
    table, summary = output.table, output.summary
    flight, comparator = summary["bounded"]["flight"], summary["bounded"]["comparator"]
    assert flight["bounded_runs"] == 12 and flight["max_growth"] <= 1.5
    assert comparator["bounded_runs"] < 12 and comparator["max_growth"] > 100.0
    assert not table.failed.any()
    assert np.all(table.metrics["switches"] >= 19)  # 20 s of dwells of at most 1 s
    assert "Which design stays bounded" in (tmp_path / "report.md").read_text()
    assert (tmp_path / "switching_norms.png").is_file()
    for run in (0, 11):
        again, row = rerun(tmp_path, run), table.row(run)
        for name, value in row.items():
            assert same_to_rounding(value, again[name]), (name, value, again[name])
