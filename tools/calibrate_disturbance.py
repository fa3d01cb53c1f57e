"""Calibrate the separation-disturbance magnitudes to the flight test's ~14 deg/s pitch-rate peak.

The paper reports (section 4, Figure 11) that the separation disturbs the vehicle with a pitch
rate of about 14 deg/s which the switching controller suppresses quickly. It gives no numbers for
the CFD increments. We keep the shapes of ``data/separation/<sequence>.yaml`` and their relative
sizes (our assumption) and find one common scale factor s such that the closed-loop peak
|omega_z| after t0 in the default scenario (nonlinear model, trim at Mach 5.6 / 21 km) equals the
target. The loads are a property of the vehicle, so they are calibrated once against one named
paper-theorem design (``--design``, default ``paper-3.2-disk``, the closest to the paper's own
controller; the flight stack's default design is not the anchor), about the fixed operating
point per configuration (``--operating-point fixed``, the paper's; ``schedule`` flies the
scenario's trim schedule), under the controller node's own law: a
``fairsep_common.supervisor.SwitchingSupervisor`` built as the node builds it (saturation at the
node's default limit) switching gains at the node's default trigger phase
(``fairsep_common.phases.DEFAULT_TRIGGER_PHASE``: BOLT_FIRED, t0) and flying the operating point
of the configuration the airframe is in (``fairsep_sim.core.simulation.simulate_closed_loop``).

Usage (from the repository root)::

    source tools/env.sh && .venv/bin/python tools/calibrate_disturbance.py [--write]

``--write`` rewrites the ``peak:`` / ``peak_nm:`` values of the separation file in the source
tree and its calibration comment (this script, the anchor design, the scale, the peak).
``--gains lqr`` uses a plain LQR on paper-3.2 for development only (the result is then never
written).
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import re
import sys
import time
from pathlib import Path

import numpy as np
import numpy.typing as npt
import scipy.linalg

from fairsep_common.cli_args import positive
from fairsep_common.design import Design
from fairsep_common.phases import DEFAULT_TRIGGER_PHASE
from fairsep_common.plant import load_plant
from fairsep_common.trim_schedule import OperatingPoints
from fairsep_control.core.requests import PAPER_DISK_DESIGN
from fairsep_sim.core.scenario import Scenario, load_scenario
from fairsep_sim.core.separation import DisturbanceProfile
from fairsep_sim.core.simulation import RunResult, Simulation, simulate_closed_loop

FloatArray = npt.NDArray[np.float64]
Law = Design | list[FloatArray]
CONTROLLER_TRIGGER = DEFAULT_TRIGGER_PHASE
REPO = Path(__file__).resolve().parents[1]
SEPARATION_DIR = REPO / "ros2_ws/src/fairsep_sim/fairsep_sim/data/separation"


def anchor_design(design_name: str) -> tuple[Design, str]:
    """The named certified paper-theorem design of fairsep_control, and a description."""
    from fairsep_control.core.synthesis import (  # noqa: PLC0415
        load_design_request,
        synthesize_request,
    )

    request = load_design_request(design_name)
    design = synthesize_request(request)
    if design.status != "certified":
        raise SystemExit(
            f"calibrate_disturbance: design {design_name!r} is {design.status}: {design.message}"
        )
    region = f"C(d={design.region.d}, r={design.region.r})" if design.region else "no region"
    text = (
        f"design {design_name!r} (theorem {design.theorem}, {region}, plant {design.plant}, "
        f"id {design.id[:12]}, certified)"
    )
    return design, text


def lqr_gains() -> tuple[list[FloatArray], str]:
    """Development-only LQR per mode of paper-3.2 (u = K x)."""
    plant = load_plant("paper-3.2")
    q = np.diag([1.0 / math.radians(5.0) ** 2, 1.0 / math.radians(1.0) ** 2])
    r = np.array([[1.0 / math.radians(5.0) ** 2]])
    gains = []
    for mode in plant.modes:
        p = scipy.linalg.solve_continuous_are(mode.A, mode.B, q, r)
        gains.append(-np.linalg.solve(r, mode.B.T @ p))
    return gains, "DEVELOPMENT LQR on paper-3.2 (not the project's design)"


def operating_points(scenario: Scenario, mode: str) -> OperatingPoints:
    """The points the calibration flies: fixed per configuration, or the trim schedule."""
    return Simulation(scenario, duration_s=0.001).controller_trim(fixed=mode == "fixed")


def fly(
    scenario: Scenario, law: Law, scale: float, window_s: float, points: OperatingPoints
) -> tuple[float, RunResult]:
    """Closed-loop run up to t0 + window with all magnitudes scaled; peak |omega_z| after t0."""
    assert scenario.disturbance is not None
    scaled = dataclasses.replace(scenario, disturbance=scenario.disturbance.scaled(scale))
    result = simulate_closed_loop(
        scaled,
        law,
        switch_phase=CONTROLLER_TRIGGER,
        operating_points=points,
        duration_s=scenario.separation_time_s + window_s,
    )
    after = result.t_s >= scenario.separation_time_s
    return float(np.max(np.abs(result.omega_z_rad_s[after]))), result


def find_scale(
    scenario: Scenario, law: Law, target_rad_s: float, window_s: float, points: OperatingPoints
) -> tuple[float, int]:
    """Secant iteration on s for peak(s) = target (peak is close to linear in s)."""
    s0, p0 = 0.0, 0.0
    s1 = 1.0
    p1, _ = fly(scenario, law, s1, window_s, points)
    evaluations = 1
    for _ in range(12):
        if abs(p1 - target_rad_s) <= 1e-4 * target_rad_s:
            break
        s2 = s1 + (target_rad_s - p1) * (s1 - s0) / (p1 - p0)
        s0, p0, s1 = s1, p1, s2
        p1, _ = fly(scenario, law, s1, window_s, points)
        evaluations += 1
        print(f"  scale {s1:.6g}: peak {math.degrees(p1):.4f} deg/s")
    return s1, evaluations


def settle_time_s(result: RunResult, t0_s: float, band_rad_s: float) -> float:
    """Time after t0 after which |omega_z| stays within the band."""
    outside = np.nonzero(np.abs(result.omega_z_rad_s) > band_rad_s)[0]
    if outside.size == 0:
        return 0.0
    return float(result.t_s[min(outside[-1] + 1, result.t_s.size - 1)] - t0_s)


def write_magnitudes(sequence_file: Path, profile: DisturbanceProfile, note: str) -> None:
    """Rewrite the peak values and the calibration comment of a separation file in place."""
    text = sequence_file.read_text(encoding="utf-8")
    for key, value in (
        ("delta_c_l", profile.c_l.peak),
        ("delta_c_d", profile.c_d.peak),
        ("delta_c_y", profile.c_y.peak),
        ("delta_c_mz", profile.c_mz.peak),
    ):
        text, count = re.subn(
            rf"(  {key}:\n    shape: [^\n]*\n    peak: )[^\n]*", rf"\g<1>{value:.6g}", text
        )
        if count != 1:
            raise SystemExit(f"calibrate_disturbance: cannot find {key}.peak in {sequence_file}")
    text, count = re.subn(
        r"(    peak_nm: )[^\n]*", rf"\g<1>{profile.bolt_torque_peak_nm:.6g}", text
    )
    if count != 1:
        raise SystemExit(
            f"calibrate_disturbance: cannot find bolt_torque.peak_nm in {sequence_file}"
        )
    text, count = re.subn(r"  # Peaks: [^\n]*(\n  #[^\n]*)*", "  # Peaks: " + note, text)
    if count != 1:
        raise SystemExit("calibrate_disturbance: cannot find the '# Peaks:' comment")
    sequence_file.write_text(text, encoding="utf-8")


def main() -> int:
    """Calibrate, print what was measured, optionally write the magnitudes."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="separation-nonlinear")
    parser.add_argument("--target-deg-s", type=positive(360.0), default=14.0)
    parser.add_argument(
        "--window-s", type=positive(600.0), default=3.0, help="seconds flown after t0"
    )
    parser.add_argument("--gains", choices=("design", "lqr"), default="design")
    parser.add_argument(
        "--design",
        default=PAPER_DISK_DESIGN,
        help="the anchor: a named paper-theorem design of fairsep_control",
    )
    parser.add_argument(
        "--operating-point",
        choices=("fixed", "schedule"),
        default="fixed",
        help="fly the fixed point per configuration (the paper's) or the trim schedule",
    )
    parser.add_argument("--sequence", default="paper-2.1", help="separation file to write")
    parser.add_argument("--write", action="store_true")
    args = parser.parse_args()

    scenario = load_scenario(args.scenario)
    if scenario.disturbance is None:
        print(f"calibrate_disturbance: {args.scenario} has no disturbance", file=sys.stderr)
        return 1
    law: Law
    if args.gains == "design":
        law, gains_text = anchor_design(args.design)
        gains = [law.gain(j) for j in range(1, len(law.mode_names) + 1)]
    else:
        gains, gains_text = lqr_gains()
        law = gains
    target = math.radians(args.target_deg_s)
    points = operating_points(scenario, args.operating_point)
    print(f"scenario {scenario.name} ({scenario.source}), t0 = {scenario.separation_time_s} s")
    print(f"anchor: {gains_text}")
    point_text = (
        "the fixed operating point per configuration"
        if args.operating_point == "fixed"
        else "the scenario's trim schedule"
    )
    print(f"operating points: {point_text}")
    for j, k in enumerate(gains, start=1):
        print(f"  K_{j} = {np.array2string(k, precision=5)}")
    base = scenario.disturbance
    print(
        f"file magnitudes: dC_L {base.c_l.peak:g}, dC_D {base.c_d.peak:g}, "
        f"dC_Y {base.c_y.peak:g}, dC_mz {base.c_mz.peak:g}, bolt {base.bolt_torque_peak_nm:g} N m"
    )
    started = time.perf_counter()
    scale, evaluations = find_scale(scenario, law, target, args.window_s, points)
    calibrated = base.scaled(scale)
    print(f"scale factor on the file's magnitudes: {scale:.6g} ({evaluations} runs)")

    # Verify on the full run (the scenario's own duration) with the calibrated magnitudes.
    final = dataclasses.replace(scenario, disturbance=calibrated)
    t_run = time.perf_counter()
    result = simulate_closed_loop(
        final, law, switch_phase=CONTROLLER_TRIGGER, operating_points=points
    )
    run_s = time.perf_counter() - t_run
    t0 = scenario.separation_time_s
    after = result.t_s >= t0
    k_peak = int(np.argmax(np.abs(result.omega_z_rad_s) * after))
    peak = float(result.omega_z_rad_s[k_peak])
    print("calibrated magnitudes (peak of each normalised shape):")
    print(
        f"  dC_L {calibrated.c_l.peak:.6g}, dC_D {calibrated.c_d.peak:.6g}, "
        f"dC_Y {calibrated.c_y.peak:.6g}, dC_mz {calibrated.c_mz.peak:.6g} "
        f"(most negative dC_mz {calibrated.c_mz.peak * min(calibrated.c_mz.shape):.6g}), "
        f"bolt torque {calibrated.bolt_torque_peak_nm:.6g} N m"
    )
    print(f"full run {result.t_s[-1]:.1f} s flown in {run_s:.2f} s wall time")
    print(
        f"closed-loop pitch-rate peak {math.degrees(peak):+.3f} deg/s at t0 + "
        f"{result.t_s[k_peak] - t0:.3f} s; before t0 max |omega_z| "
        f"{math.degrees(float(np.max(np.abs(result.omega_z_rad_s[~after])))):.2e} deg/s"
    )
    sim = Simulation(final, duration_s=0.001)
    trims = ", ".join(
        f"{math.degrees(p.alpha_rad):.3f} / {math.degrees(p.delta_e_rad):.3f}"
        for p in sim.operating_points
    )
    print(f"trim alpha / delta_e per configuration (deg): {trims}")
    alpha_after = np.degrees(result.alpha_rad[after])
    delta_after = np.degrees(result.delta_e_rad[after])
    print(
        f"after t0: alpha in [{alpha_after.min():.3f}, {alpha_after.max():.3f}] deg, "
        f"delta_e in [{delta_after.min():.3f}, {delta_after.max():.3f}] deg; "
        f"|omega_z| < 0.5 deg/s from t0 + {settle_time_s(result, t0, math.radians(0.5)):.3f} s"
    )
    quiet_peak, _ = fly(scenario, law, 0.0, args.window_s, points)
    print(
        "configuration change alone (all magnitudes 0): pitch-rate peak "
        f"{math.degrees(quiet_peak):.3f} deg/s"
    )
    linear = load_scenario("paper-3.2-linear-uncertain")
    linear = dataclasses.replace(linear, disturbance=calibrated)
    linear_result = simulate_closed_loop(linear, law, switch_phase=CONTROLLER_TRIGGER)
    linear_after = linear_result.t_s >= linear.separation_time_s
    print(
        "same magnitudes on paper-3.2-linear-uncertain (F = I): pitch-rate peak "
        f"{math.degrees(float(np.max(np.abs(linear_result.omega_z_rad_s[linear_after])))):.3f}"
        " deg/s"
    )
    print(f"calibration wall time {time.perf_counter() - started:.1f} s")

    if args.write:
        if args.gains != "design":
            print("calibrate_disturbance: refusing to write a development (LQR) calibration")
            return 1
        note = (
            "calibrated by tools/calibrate_disturbance.py: one common scale\n"
            f"  # ({scale:.6g} on the values before) so that {scenario.name}, flown by the\n"
            f"  # anchor {gains_text}\n"
            f"  # about {point_text} under the controller node's law (gains\n"
            "  # switched at t0, the operating point of the airframe's configuration), peaks at\n"
            f"  # {math.degrees(peak):+.2f} deg/s pitch rate (target {args.target_deg_s:g} deg/s,"
            " paper section 4)."
        )
        path = SEPARATION_DIR / f"{args.sequence}.yaml"
        write_magnitudes(path, calibrated, note)
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
