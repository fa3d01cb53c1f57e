"""`montecarlo refly` over real ROS: a campaign's worst run re-flown by the scenario runner's
recorder, controller and simulator processes matches its batch row within the stated tolerance."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
import yaml

from ros_harness import INSTALL_DIR

pytestmark = [pytest.mark.ros, pytest.mark.slow]

MONTECARLO = INSTALL_DIR / "fairsep_montecarlo" / "lib" / "fairsep_montecarlo" / "montecarlo"
GAINS = (
    Path(__file__).resolve().parents[2]
    / "ros2_ws/src/fairsep_montecarlo/test/data/gains_default.yaml"
)


def _campaign(path: Path) -> Path:
    data: dict[str, Any] = {
        "name": "refly-unit",
        "runs": 3,
        "master_seed": 5,
        "batch_size": 3,
        "case": {"scenario": "separation-nonlinear", "gains": str(GAINS), "duration_s": 1.2},
        "dispersions": {
            "separation_time_s": {"distribution": "uniform", "low": 0.4, "high": 0.5},
            "disturbance.scale": {"distribution": "uniform", "low": 0.8, "high": 1.3},
            "aero.without_fairing.cm_alpha_factor": {
                "distribution": "uniform",
                "low": 0.9,
                "high": 1.1,
            },
            "mass.without_fairing.mass_factor": {
                "distribution": "uniform",
                "low": 0.97,
                "high": 1.03,
            },
        },
        "requirements": {"peak_omega_z_rad_s": {"max": 0.2}},
    }
    path.write_text(yaml.safe_dump(data))
    return path


def test_the_worst_run_reflown_on_ros_matches_the_batch(tmp_path: Path) -> None:
    out = tmp_path / "campaign"
    run = subprocess.run(
        [str(MONTECARLO), "run", "--campaign", str(_campaign(tmp_path / "c.yaml")),
         "--out", str(out), "--workers", "1", "--no-progress"],
        capture_output=True, text=True, timeout=600, check=False,
    )  # fmt: skip
    assert run.returncode == 0, run.stderr
    refly = subprocess.run(
        [str(MONTECARLO), "refly", str(out), "--worst", "1"],
        capture_output=True, text=True, timeout=600, check=False,
    )  # fmt: skip
    report = json.loads((out / "refly" / "refly.json").read_text())
    assert len(report["runs"]) == 1, report
    entry = report["runs"][0]
    worst = json.loads((out / "summary.json").read_text())["worst_runs"][0]
    assert entry["run"] == worst
    assert entry.get("error") is None and entry["scenario_exit_code"] == 0, entry
    assert entry["not_reflown"] == []
    peak = entry["peak_omega_z_rad_s"]
    assert peak["ros"] is not None and math.isfinite(peak["ros"])
    assert abs(peak["ros"] - peak["batch"]) <= peak["tolerance"], entry
    assert entry["within_tolerance"], entry
    assert refly.returncode == 0, refly.stdout + refly.stderr
    assert f"run {worst}:" in refly.stdout and "within tolerance" in refly.stdout
    bag = Path(entry["flight"]) / "bag"
    assert bag.is_dir() and any(bag.glob("*.mcap"))


if __name__ == "__main__":
    sys.exit(pytest.main([__file__, "-q"]))
