"""Re-fly a campaign's worst runs through the real ROS processes and compare with the batch.

For each of the K worst runs: ``fairsep_montecarlo.refly_files.refly_parameters`` writes the
dispersed scenario (and vehicle) files and gives the simulator's and controller's parameters;
the ``scenario`` executable of fairsep_bringup flies them as separate recorder, controller and
simulator processes (lockstep, recorded to an MCAP bag); ``analyze`` measures the bag; the peak
|omega_z| after the switch and analyze's 2 % settling time (the row's
``settling_time_relative_s``, the same rule) are compared with the run's row of the table
within a stated tolerance (:data:`PEAK_RELATIVE_TOLERANCE`, :data:`SETTLING_TOLERANCE_S`).
Parameters the nodes cannot fly (sensor noise/bias, switch delay:
``ParameterSpec.reflyable = False``) are flown at nominal and reported; such a run is compared
anyway, marked ``partial`` (its difference is expected).
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

from fairsep_montecarlo.batch_execution import NOISE_SEED, noise_seeds
from fairsep_montecarlo.campaign import CampaignError
from fairsep_montecarlo.campaign_output import GAINS_FILE, load_output
from fairsep_montecarlo.campaign_run import batch_case
from fairsep_montecarlo.results import worst_runs
from fairsep_montecarlo.sampling import sample_run

__all__ = ["PEAK_RELATIVE_TOLERANCE", "SETTLING_TOLERANCE_S", "refly"]

#: |peak_ros - peak_batch| <= this * peak_batch (+ PEAK_ABSOLUTE_TOLERANCE) passes.
PEAK_RELATIVE_TOLERANCE = 0.01
PEAK_ABSOLUTE_TOLERANCE = 1e-6
#: |settling_ros - settling_batch| <= this passes (5 control periods at 1 kHz).
SETTLING_TOLERANCE_S = 0.005


def _executable(package: str, name: str) -> Path:
    from ament_index_python.packages import (  # noqa: PLC0415
        PackageNotFoundError,
        get_package_prefix,
    )

    try:
        prefix = Path(get_package_prefix(package))
    except PackageNotFoundError:
        raise CampaignError(
            f"package {package!r} is not in the ament index: source tools/env.sh"
        ) from None
    path = prefix / "lib" / package / name
    if not os.access(path, os.X_OK):
        raise CampaignError(f"{path}: executable {name!r} of {package!r} not found")
    return path


def _param_text(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, list | tuple):
        return "[" + ",".join(repr(float(v)) for v in value) + "]"
    if isinstance(value, int | float):
        return repr(value)
    return str(value)


def _compare(batch_value: float, ros: float | None, tolerance: float) -> dict[str, Any]:
    batch = batch_value if math.isfinite(batch_value) else None  # JSON: null, not NaN
    if ros is None or batch is None:
        same = ros is None and batch is None
        return {
            "batch": batch,
            "ros": ros,
            "difference": None,
            "tolerance": tolerance,
            "within": same,
        }
    difference = ros - batch
    return {
        "batch": batch,
        "ros": ros,
        "difference": difference,
        "tolerance": tolerance,
        "within": abs(difference) <= tolerance,
    }


def refly(
    out_dir: Path, worst: int, domain_id: int | None = None, timeout_s: float = 900.0
) -> dict[str, Any]:
    """Re-fly the ``worst`` worst runs of a campaign on ROS; write and return ``refly.json``.

    Raises:
        CampaignError: not a dispersion campaign directory, or the executables are missing.
    """
    campaign, table = load_output(out_dir)
    if campaign.mode != "dispersion":
        raise CampaignError(f"{out_dir}: refly needs a dispersion campaign, not {campaign.mode}")
    from fairsep_montecarlo.refly_files import refly_parameters  # noqa: PLC0415

    scenario_exe = _executable("fairsep_bringup", "scenario")
    analyze_exe = _executable("fairsep_analysis", "analyze")
    case = batch_case(campaign, out_dir / GAINS_FILE)
    root = out_dir / "refly"
    root.mkdir(exist_ok=True)
    env = dict(os.environ)
    if domain_id is not None:
        env["ROS_DOMAIN_ID"] = str(domain_id)
    results = []
    for run in worst_runs(table, worst):
        row = table.row(run)
        entry: dict[str, Any] = {"run": run, "seed": row["seed"]}
        if row["error"] is not None:
            entry.update(skipped=f"the batch run failed: {row['error']}")
            results.append(entry)
            continue
        values = sample_run(campaign.dispersions, int(row["seed"]))
        values[NOISE_SEED] = float(noise_seeds([int(row["seed"])])[0])
        run_dir = root / f"run-{run:06d}"
        parameters = refly_parameters(case, values, run_dir / "inputs")
        simulator, controller = parameters.simulator, parameters.controller
        argv = [
            str(scenario_exe),
            "--scenario", str(simulator["scenario"]),
            "--gains", str(controller["gains_file"]),
            "--control-rate-hz", repr(float(simulator["control_rate_hz"])),
            "--substeps", str(int(simulator["substeps"])),
            "--separation-time-s", repr(float(simulator["separation_time_s"])),
            "--duration-s", repr(float(simulator["duration_s"])),
            "--runs-dir", str(run_dir),
        ]  # fmt: skip
        # The nominal operating points (the schedule by name, or fixed trims with their id),
        # not the ones `scenario` would compute from the dispersed vehicle.
        trims = ("trim_schedule", "x_trim", "u_trim_rad", "trim_id")
        for name in (*(n for n in trims if n in controller), "trigger_phase", "u_limit_rad"):
            argv += ["--controller-param", f"{name}:={_param_text(controller[name])}"]
        print(f"montecarlo refly: run {run} -> {run_dir}", file=sys.stderr, flush=True)
        flown = subprocess.run(
            argv, capture_output=True, text=True, env=env, timeout=timeout_s, check=False
        )
        (run_dir / "scenario.log").write_text(flown.stdout + flown.stderr, encoding="utf-8")
        flights = sorted(p for p in run_dir.iterdir() if (p / "bag").is_dir())
        # the noise seed (set by the campaign) matters only with a dispersed noise, listed itself
        entry["not_reflown"] = [name for name in parameters.not_reflown if name != NOISE_SEED]
        entry["scenario_exit_code"] = flown.returncode
        if flown.returncode != 0 or not flights:
            entry["error"] = f"scenario exited {flown.returncode}: {flown.stderr.strip()[-400:]}"
            results.append(entry)
            continue
        flight = flights[-1]
        analysed = subprocess.run(
            [str(analyze_exe), str(flight), "--no-figures", "--quiet"],
            capture_output=True, text=True, env=env, timeout=timeout_s, check=False,
        )  # fmt: skip
        metrics_file = flight / "report" / "metrics.json"
        if analysed.returncode != 0 or not metrics_file.is_file():
            entry["error"] = f"analyze exited {analysed.returncode}: {analysed.stderr.strip()}"
            results.append(entry)
            continue
        metrics = json.loads(metrics_file.read_text(encoding="utf-8"))
        peak_ros = metrics["separation"]["peak_abs_omega_z_after_switch_rad_s"]
        settle_ros = metrics["phases"]["post"]["settling_time_s"]
        peak_batch = float(row["peak_omega_z_rad_s"])
        entry["flight"] = str(flight)
        entry["peak_omega_z_rad_s"] = _compare(
            peak_batch,
            peak_ros,
            PEAK_RELATIVE_TOLERANCE * abs(peak_batch) + PEAK_ABSOLUTE_TOLERANCE,
        )
        entry["settling_time_s"] = _compare(
            float(row["settling_time_relative_s"]), settle_ros, SETTLING_TOLERANCE_S
        )
        entry["partial"] = bool(entry["not_reflown"])
        entry["within_tolerance"] = bool(
            entry["peak_omega_z_rad_s"]["within"] and entry["settling_time_s"]["within"]
        )
        results.append(entry)
    report = {
        "campaign": campaign.name,
        "worst": worst,
        "tolerance": {
            "peak_omega_z_relative": PEAK_RELATIVE_TOLERANCE,
            "peak_omega_z_absolute_rad_s": PEAK_ABSOLUTE_TOLERANCE,
            "settling_time_s": SETTLING_TOLERANCE_S,
        },
        "note": "batch peak is max |omega_z| for t >= t0, analyze's is after the switch: equal"
        " when the trigger is BOLT_FIRED (t0)",
        "runs": results,
    }
    (root / "refly.json").write_text(json.dumps(report, indent=2) + "\n", encoding="utf-8")
    return report


def format_refly(report: dict[str, Any]) -> str:
    """The refly comparison as text lines for people."""
    tolerance = report["tolerance"]
    lines = [
        f"refly of the {report['worst']} worst runs of {report['campaign']} (tolerance: peak"
        f" {100 * tolerance['peak_omega_z_relative']:g} %, settling"
        f" {tolerance['settling_time_s']:g} s)",
    ]
    for entry in report["runs"]:
        if "skipped" in entry or "error" in entry:
            lines.append(f"  run {entry['run']}: {entry.get('skipped') or entry.get('error')}")
            continue
        peak, settle = entry["peak_omega_z_rad_s"], entry["settling_time_s"]

        def text(value: Any, scale: float = 1.0) -> str:
            return "–" if value is None or not math.isfinite(value) else f"{value * scale:.5g}"

        lines.append(
            f"  run {entry['run']}: peak |omega_z| batch {text(peak['batch'], 57.29577951308232)}"
            f" / ROS {text(peak['ros'], 57.29577951308232)} deg/s;"
            f" 2 % settling batch {text(settle['batch'])} / ROS {text(settle['ros'])} s;"
            f" {'within' if entry['within_tolerance'] else 'OUTSIDE'} tolerance"
            + (f" (not reflown: {', '.join(entry['not_reflown'])})" if entry["not_reflown"] else "")
        )
    return "\n".join(lines)
