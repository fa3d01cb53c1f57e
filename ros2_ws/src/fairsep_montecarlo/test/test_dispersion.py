"""Dispersed runs: the tables, the reference path, the batch path, the refly files."""

from __future__ import annotations

import dataclasses
import importlib.resources
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from fairsep_common.feedback import SwitchingStateFeedback
from fairsep_common.gains_file import load_gains_yaml
from fairsep_common.phases import MODE_WITHOUT_FAIRING
from fairsep_common.settling import SETTLING_BAND, settling_time
from fairsep_common.supervisor import DEFAULT_U_LIMIT_RAD, SwitchingSupervisor
from fairsep_common.trim_schedule import OperatingPoints, load_trim_schedule
from fairsep_montecarlo.batch_case import BatchCase, nominal_values
from fairsep_montecarlo.batch_flight import fly_batch
from fairsep_montecarlo.dispersion_errors import DispersionError, RunError
from fairsep_montecarlo.dispersion_parameters import PARAMETERS
from fairsep_montecarlo.reference_flight import fly_batch_reference, fly_one
from fairsep_montecarlo.refly_files import refly_parameters
from fairsep_montecarlo.run_metrics import METRICS
from fairsep_sim.core.scenario import load_scenario
from fairsep_sim.core.simulation import RunResult, simulate_closed_loop
from fairsep_sim.core.vehicle import load_vehicle

GAINS = str(Path(__file__).parent / "data" / "gains_default.yaml")
#: The envelope-robust design with integral action (synthesize --design envelope-robust --out).
ROBUST_GAINS = str(Path(__file__).parent / "data" / "gains_envelope_robust.yaml")
NONLINEAR = "separation-nonlinear"
LINEAR = "paper-3.2-linear-uncertain"
# A short flight: separation at 1 s, 1.6 s in all (the loads, the switch, part of the recovery).
SHORT = {"separation_time_s": 1.0}
SHORT_S = 1.6


def _case(scenario: str = NONLINEAR, **options: object) -> BatchCase:
    return BatchCase(scenario, GAINS, duration_s=SHORT_S, **options)  # type: ignore[arg-type]


def _band_settling(t_s: Any, omega: Any, alpha_dev: Any, t0_s: float) -> float:
    """The settling time into 0.5 deg/s and 0.5 deg after t0, computed here with numpy."""
    after = t_s >= t0_s
    inside = (np.abs(omega) <= math.radians(0.5)) & (np.abs(alpha_dev) <= math.radians(0.5))
    outside = np.nonzero(after & ~inside)[0]
    if outside.size and outside[-1] == t_s.size - 1:
        return math.inf
    start = outside[-1] + 1 if outside.size else int(np.nonzero(after)[0][0])
    return float(t_s[start] - t0_s)


def _span_distance(alpha: Any, alpha0_1: Any, alpha0_2: Any, after: Any) -> float:
    """max over the states after t0 of alpha's distance from [min, max] of the two points."""
    low, high = np.minimum(alpha0_1, alpha0_2), np.maximum(alpha0_1, alpha0_2)
    return float(np.max(np.clip(np.maximum(alpha - high, low - alpha), 0.0, None)[after]))


def _metrics_of(result: RunResult, t0_s: float, points: OperatingPoints) -> dict[str, float]:
    """The peak metrics of a simulate_closed_loop run, computed here independently.

    alpha is measured about the operating point of the configuration the airframe is in at each
    state, at the state's Mach and q (the trim schedule of the scenario); its peak is the
    distance from the span of the two configurations' points.
    """
    after = result.t_s >= t0_s
    both = np.array(
        [
            [points.at(c, float(m), float(q))[0][1] for c in (1, 2)]
            for m, q in zip(result.mach, result.dynamic_pressure_pa, strict=True)
        ]
    )
    alpha_dev = result.alpha_rad - both[np.arange(result.t_s.size), result.configuration - 1]
    return {
        "peak_omega_z_rad_s": float(np.max(np.abs(result.omega_z_rad_s[after]))),
        "peak_alpha_dev_rad": _span_distance(result.alpha_rad, both[:, 0], both[:, 1], after),
        "final_alpha_dev_rad": float(alpha_dev[-1]),
        "final_omega_z_rad_s": float(result.omega_z_rad_s[-1]),
        "settling_time_s": _band_settling(result.t_s, result.omega_z_rad_s, alpha_dev, t0_s),
        "settling_time_relative_s": settling_time(
            result.t_s, result.omega_z_rad_s, t0_s, SETTLING_BAND
        )[0],
    }


def test_the_tables_cover_the_issue_list() -> None:
    for name in (
        "separation_time_s",
        "disturbance.scale",
        "disturbance.phase_delay_s.clear_of_body",
        "aero.with_fairing.cm_alpha_factor",
        "mass.without_fairing.mass_factor",
        "inertia.with_fairing.inertia_zz_factor",
        "cg.without_fairing.shift_m",
        "flight.mach",
        "flight.altitude_m",
        "actuator.time_constant_s",
        "actuator.rate_limit_rad_s",
        "sensor.omega_z.noise_rad_s",
        "sensor.omega_z.bias_rad_s",
        "sensor.alpha.noise_rad",
        "sensor.alpha.bias_rad",
        "controller.trigger_phase",
        "controller.switch_delay_s",
        "uncertainty.factor",
    ):
        assert name in PARAMETERS, name
        assert PARAMETERS[name].unit and PARAMETERS[name].description
    for name in ("peak_omega_z_rad_s", "peak_alpha_dev_rad", "time_saturated_s", "settling_time_s"):
        assert name in METRICS
    assert all(spec.name == name for name, spec in PARAMETERS.items())


def test_nominal_values_come_from_the_scenario() -> None:
    nominal = nominal_values(_case())
    scenario = load_scenario(NONLINEAR)
    assert nominal["separation_time_s"] == scenario.separation_time_s
    assert nominal["flight.mach"] == scenario.flight_condition.mach
    assert nominal["actuator.time_constant_s"] == scenario.actuator.time_constant_s
    assert "uncertainty.factor" not in nominal  # linear only
    assert nominal_values(_case(LINEAR))["uncertainty.factor"] == 1.0


def test_the_reference_path_is_the_ros_free_closed_loop() -> None:
    scenario = load_scenario(NONLINEAR)
    design = load_gains_yaml(GAINS)
    result = simulate_closed_loop(scenario, design, separation_time_s=1.0, duration_s=SHORT_S)
    case = _case()
    metrics = fly_one(case, SHORT)
    from fairsep_sim.core.simulation import Simulation  # noqa: PLC0415

    points = Simulation(scenario, duration_s=SHORT_S).controller_trim()
    assert points.scheduled  # the scenario flies its schedule: the reference must follow it
    expected = _metrics_of(result, 1.0, points)
    for name, value in expected.items():
        assert metrics[name] == value or (math.isnan(value) and math.isnan(metrics[name])), name
    assert metrics["switch_time_s"] == 1.0
    assert metrics["hold_steps"] == 0.0
    assert metrics["peak_omega_z_rad_s"] > math.radians(5.0)  # the separation did disturb it


def test_dispersions_change_the_physics() -> None:
    case = _case()
    nominal = fly_one(case, SHORT)
    calm = fly_one(case, {**SHORT, "disturbance.scale": 0.0})
    assert calm["peak_omega_z_rad_s"] < nominal["peak_omega_z_rad_s"]
    late = fly_one(case, {**SHORT, "controller.switch_delay_s": 0.05})
    assert late["switch_time_s"] == pytest.approx(1.05)
    heavy = fly_one(case, {**SHORT, "inertia.without_fairing.inertia_zz_factor": 1.5})
    assert heavy["peak_omega_z_rad_s"] != nominal["peak_omega_z_rad_s"]
    noisy = fly_one(case, {**SHORT, "sensor.omega_z.noise_rad_s": 0.01, "sensor.noise_seed": 5})
    assert noisy["peak_omega_z_rad_s"] != nominal["peak_omega_z_rad_s"]
    again = fly_one(case, {**SHORT, "sensor.omega_z.noise_rad_s": 0.01, "sensor.noise_seed": 5})
    assert again == noisy
    # the envelope-3000 campaign's further dispersions each reach the plant or the sensor
    for name, value in (
        ("aero.with_fairing.cm_damping_factor", 0.7),
        ("aero.without_fairing.cm_damping_factor", 0.7),
        ("cg.with_fairing.shift_m", 0.03),
        ("mass.with_fairing.mass_factor", 1.03),
        ("inertia.with_fairing.inertia_zz_factor", 1.05),
    ):
        moved = fly_one(case, {**SHORT, name: value})
        assert moved["peak_omega_z_rad_s"] != nominal["peak_omega_z_rad_s"], name
    weak = fly_one(case, {**SHORT, "aero.without_fairing.cm_damping_factor": 0.7})
    assert weak["peak_omega_z_rad_s"] > nominal["peak_omega_z_rad_s"]  # less damping, larger peak
    alpha_noise = fly_one(case, {**SHORT, "sensor.alpha.noise_rad": 1e-3, "sensor.noise_seed": 5})
    assert alpha_noise["peak_omega_z_rad_s"] != nominal["peak_omega_z_rad_s"]


def test_a_failing_run_is_reported_and_the_others_fly() -> None:
    case = _case()
    result = fly_batch_reference(
        case,
        {
            "separation_time_s": np.array([1.0, 1.0]),
            "disturbance.phase_delay_s.clear_of_body": np.array([0.0, -0.2]),
        },
    )
    assert result.errors[0] is None
    assert result.errors[1] is not None and "increasing" in result.errors[1]
    assert math.isfinite(result.metrics["peak_omega_z_rad_s"][0])
    assert math.isnan(result.metrics["peak_omega_z_rad_s"][1])


def test_bad_names_and_models_are_refused() -> None:
    with pytest.raises(DispersionError, match="unknown dispersion parameter"):
        fly_one(_case(), {"no.such": 1.0})
    with pytest.raises(DispersionError, match="linear"):
        fly_one(_case(), {"uncertainty.factor": 0.5})
    with pytest.raises(RunError, match="trigger_phase"):
        fly_one(_case(), {"controller.trigger_phase": 2.5})


def test_refly_files_fly_the_same_run(tmp_path: Path) -> None:
    case = _case()
    values = {
        **SHORT,
        "disturbance.scale": 1.2,
        "mass.with_fairing.mass_factor": 1.03,
        "aero.without_fairing.cm_alpha_factor": 0.9,
        "cg.without_fairing.shift_m": 0.01,
        "flight.mach": 5.8,
        "actuator.time_constant_s": 0.025,
        "disturbance.phase_delay_s.clear_of_body": 0.01,
        "sensor.alpha.bias_rad": 1e-3,
    }
    refly = refly_parameters(case, values, tmp_path)
    assert refly.not_reflown == ("sensor.alpha.bias_rad",)
    scenario = load_scenario(refly.simulator["scenario"])
    vehicle = load_vehicle(scenario.vehicle)
    assert vehicle.configuration("with_fairing").mass_kg == pytest.approx(750.0 * 1.03, rel=1e-15)
    controller = refly.controller
    # The nominal trim schedule, by name, as the scenario runner passes it (not the dispersed
    # vehicle's: the flight computer carries the nominal one).
    assert controller["trim_schedule"] == "default" and "x_trim" not in controller
    design = load_gains_yaml(controller["gains_file"])
    supervisor = SwitchingSupervisor(
        law=SwitchingStateFeedback(design, None),
        operating_points=load_trim_schedule(controller["trim_schedule"]).with_mode_names(
            design.mode_names, "refly"
        ),
        u_limit_rad=controller["u_limit_rad"],
        trigger_phase=controller["trigger_phase"],
    )
    assert controller["u_limit_rad"] == DEFAULT_U_LIMIT_RAD
    result = simulate_closed_loop(
        scenario,
        supervisor,
        separation_time_s=refly.simulator["separation_time_s"],
        duration_s=refly.simulator["duration_s"],
    )
    without_bias = {k: v for k, v in values.items() if k != "sensor.alpha.bias_rad"}
    metrics = fly_one(case, without_bias)
    after = result.t_s >= 1.0
    assert float(np.max(np.abs(result.omega_z_rad_s[after]))) == metrics["peak_omega_z_rad_s"]
    assert supervisor.mode == MODE_WITHOUT_FAIRING


# --- the batch path ---------------------------------------------------------------------------
# The first fly_batch of a fresh install compiles the batch kernel (~45 s of CPU, minutes of wall
# time on a loaded machine; numba caches it on disk): room beyond the suite's 300 s per test.
COMPILES = pytest.mark.timeout(900)


def _dispersed_values(scenario: str, n: int) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(11)
    values = {
        "separation_time_s": rng.uniform(0.9, 1.1, n),
        "disturbance.scale": rng.uniform(0.5, 1.5, n),
        "disturbance.duration_factor": rng.uniform(0.8, 1.2, n),
        "disturbance.phase_delay_s.clear_of_body": rng.uniform(-0.02, 0.02, n),
        "flight.mach": rng.uniform(5.4, 5.8, n),
        "actuator.time_constant_s": rng.uniform(0.015, 0.025, n),
        "actuator.rate_limit_rad_s": rng.uniform(1.0, 6.0, n),
        "mass.with_fairing.mass_factor": rng.uniform(0.95, 1.05, n),
        "inertia.without_fairing.inertia_zz_factor": rng.uniform(0.9, 1.1, n),
        "sensor.omega_z.noise_rad_s": rng.uniform(0.0, 2e-3, n),
        "sensor.alpha.bias_rad": rng.uniform(-1e-3, 1e-3, n),
        "sensor.noise_seed": np.arange(n, dtype=float),
        "controller.switch_delay_s": rng.uniform(0.0, 0.03, n),
        "controller.trigger_phase": rng.integers(1, 4, n).astype(float),
    }
    if scenario == LINEAR:
        values["uncertainty.factor"] = rng.uniform(-1.0, 1.0, n)
    else:
        values["aero.without_fairing.cm_alpha_factor"] = rng.uniform(0.8, 1.2, n)
        values["cg.with_fairing.shift_m"] = rng.uniform(-0.02, 0.02, n)
        # the envelope-3000 campaign's further airframe and sensor dispersions
        values["aero.with_fairing.cm_damping_factor"] = rng.uniform(0.7, 1.3, n)
        values["aero.without_fairing.cm_damping_factor"] = rng.uniform(0.7, 1.3, n)
        values["inertia.with_fairing.inertia_zz_factor"] = rng.uniform(0.95, 1.05, n)
        values["sensor.alpha.noise_rad"] = rng.uniform(0.0, 1e-3, n)
    return values


def assert_equal_to_rounding(actual: Any, desired: Any, err_msg: str = "") -> None:
    """Equal up to rounding (a few ulp): numpy's SIMD kernels for a batch and for one run may round
    differently (1 ulp, seen on an AVX-512 host, 2026-12-21); a wrong run differs by far more."""
    np.testing.assert_allclose(actual, desired, rtol=1e-12, atol=1e-15, err_msg=err_msg)


@COMPILES
@pytest.mark.parametrize("scenario", [NONLINEAR, LINEAR])
def test_the_batch_equals_the_reference_run_by_run(scenario: str) -> None:

    case = _case(scenario)
    values = _dispersed_values(scenario, 4)
    values["disturbance.phase_delay_s.clear_of_body"][2] = -0.5  # out of order: this run fails
    batch = fly_batch(case, values)
    reference = fly_batch_reference(case, values)
    assert batch.errors == reference.errors
    assert batch.errors[2] is not None
    for name in METRICS:
        assert_equal_to_rounding(batch.metrics[name], reference.metrics[name], err_msg=name)
    flown = [i for i, error in enumerate(batch.errors) if error is None]
    assert np.all(np.isfinite(batch.metrics["peak_omega_z_rad_s"][flown]))
    assert len(set(batch.metrics["peak_omega_z_rad_s"][flown])) == len(flown)  # all different


@COMPILES
def test_a_hold_free_dispersed_run_with_the_integrator_equals_its_batch_row() -> None:
    design = load_gains_yaml(ROBUST_GAINS)
    assert design.integrator is not None and design.state_order[-1] == "alpha_integral"
    case = BatchCase(NONLINEAR, design, duration_s=SHORT_S)
    values = _dispersed_values(NONLINEAR, 3)
    batch = fly_batch(case, values)
    for i in range(3):
        run = {name: float(column[i]) for name, column in values.items()}
        reference = fly_one(case, run)
        assert reference["hold_steps"] == 0 and batch.metrics["hold_steps"][i] == 0
        for name in METRICS:
            assert_equal_to_rounding(batch.metrics[name][i], reference[name], err_msg=name)
    # the integrator is flown on both paths: without its gain the same runs fly otherwise
    without = dataclasses.replace(
        design,
        gains={name: K * np.array([1.0, 1.0, 0.0]) for name, K in design.gains.items()},
    )
    plain = fly_batch(BatchCase(NONLINEAR, without, duration_s=SHORT_S), values)
    assert not np.allclose(
        plain.metrics["final_alpha_dev_rad"], batch.metrics["final_alpha_dev_rad"]
    )


@COMPILES
def test_the_undispersed_batch_run_is_the_closed_loop_the_node_flies() -> None:
    from fairsep_sim.core.simulation import Simulation  # noqa: PLC0415

    # The nominal scenario (separation at 20 s), flown to 20.5 s: the separation and its peak.
    scenario = load_scenario(NONLINEAR)
    duration_s = scenario.separation_time_s + 0.5
    case = BatchCase(NONLINEAR, GAINS, duration_s=duration_s)
    batch = fly_batch(case, {}, n_runs=2)
    result = simulate_closed_loop(scenario, load_gains_yaml(GAINS), duration_s=duration_s)
    points = Simulation(scenario, duration_s=duration_s).controller_trim()
    expected = _metrics_of(result, scenario.separation_time_s, points)
    for name, value in expected.items():
        np.testing.assert_array_equal(batch.metrics[name], [value, value], err_msg=name)
    # The scenario flies its trim schedule (docs/trim-schedule.md): peak 13.576 deg/s under these
    # gains (paper-3.2-disk). The loads (data/separation/paper-2.1.yaml) are calibrated to
    # 14.000 deg/s with the same gains about the fixed operating point per configuration.
    assert math.degrees(batch.metrics["peak_omega_z_rad_s"][0]) == pytest.approx(13.576, abs=5e-3)
    simulation = Simulation(scenario, duration_s=duration_s)
    fixed = simulate_closed_loop(
        scenario,
        load_gains_yaml(GAINS),
        duration_s=duration_s,
        operating_points=simulation.controller_trim(fixed=True),
    )
    after = fixed.t_s >= scenario.separation_time_s
    peak_fixed = math.degrees(float(np.max(np.abs(fixed.omega_z_rad_s[after]))))
    assert peak_fixed == pytest.approx(14.000, abs=5e-3)


def test_the_alpha_metrics_are_about_the_airframes_configuration(tmp_path: Path) -> None:
    """alpha about alpha0_c of the configuration c the airframe is in (scheduled: at (M, q))."""
    scenario = load_scenario(NONLINEAR)
    design = load_gains_yaml(GAINS)
    from fairsep_sim.core.simulation import Simulation  # noqa: PLC0415

    simulation = Simulation(scenario, duration_s=SHORT_S)
    fixed_points = simulation.controller_trim(fixed=True)
    shipped = importlib.resources.files("fairsep_sim") / "data" / "scenarios" / f"{NONLINEAR}.yaml"
    text = shipped.read_text(encoding="utf-8")
    assert "\ntrim_schedule: default" in text
    fixed_file = tmp_path / "separation-nonlinear-fixed.yaml"
    fixed_file.write_text(text.replace("\ntrim_schedule: default", "\n"), encoding="utf-8")
    fixed_metrics = fly_one(BatchCase(str(fixed_file), GAINS, duration_s=SHORT_S), SHORT)
    fixed_run = simulate_closed_loop(
        scenario, design, separation_time_s=1.0, duration_s=SHORT_S, operating_points=fixed_points
    )
    # Fixed points: alpha about the nominal fixed trim of the airframe's configuration, which
    # changes at t2 (clear of body), 0.12 s after the controller's switch at t0.
    # Its peak leaves out the step between the two points.
    x_trim, _ = simulation.controller_operating_points()
    after = fixed_run.t_s >= 1.0
    ones = np.ones_like(fixed_run.alpha_rad)
    peak = _span_distance(fixed_run.alpha_rad, x_trim[0, 1] * ones, x_trim[1, 1] * ones, after)
    assert fixed_metrics["peak_alpha_dev_rad"] == peak
    # Flown to 1.2 s, alpha is in transit from the first point to the second after t2: about the
    # controller's mode's point (2 from t0) the whole trim step (1.85 deg) counted, about the
    # airframe's point most of it; the span leaves it out (the overshoot beyond it is left).
    transit = fly_one(BatchCase(str(fixed_file), GAINS, duration_s=1.2), SHORT)
    in_transit = after & (fixed_run.t_s <= 1.2 + 1e-9)
    step = abs(x_trim[1, 1] - x_trim[0, 1])
    mode = np.where(fixed_run.t_s >= 1.0, 2, 1)
    by_mode = float(np.max(np.abs(fixed_run.alpha_rad - x_trim[mode - 1, 1])[in_transit]))
    configuration = fixed_run.configuration
    about = np.abs(fixed_run.alpha_rad - x_trim[configuration - 1, 1])
    assert by_mode > float(np.max(about[in_transit])) > 0.7 * step
    assert transit["peak_alpha_dev_rad"] < by_mode - 0.5 * step
    assert transit["peak_alpha_dev_rad"] == _span_distance(
        fixed_run.alpha_rad, x_trim[0, 1] * ones, x_trim[1, 1] * ones, in_transit
    )
    # Scheduled: the flown point moves with (M, q), so the fixed trim is not the reference.
    scheduled = fly_one(_case(), SHORT)
    run = simulate_closed_loop(scenario, design, separation_time_s=1.0, duration_s=SHORT_S)
    points = simulation.controller_trim()
    alpha0_end = points.at(2, float(run.mach[-1]), float(run.dynamic_pressure_pa[-1]))[0][1]
    assert alpha0_end != x_trim[1, 1]
    assert scheduled["final_alpha_dev_rad"] == run.alpha_rad[-1] - alpha0_end
    assert scheduled["final_alpha_dev_rad"] != run.alpha_rad[-1] - x_trim[1, 1]


@COMPILES
def test_the_batch_dispersions_change_the_physics() -> None:

    case = _case()
    result = fly_batch(
        case,
        {
            "separation_time_s": np.ones(3),
            "disturbance.scale": np.array([1.0, 0.0, 2.0]),
        },
    )
    peak = result.metrics["peak_omega_z_rad_s"]
    assert peak[1] < peak[0] < peak[2]
    slow = fly_batch(
        case,
        {"separation_time_s": np.ones(2), "actuator.rate_limit_rad_s": np.array([5.0, 0.05])},
    )
    assert slow.metrics["peak_omega_z_rad_s"][1] > slow.metrics["peak_omega_z_rad_s"][0]


@COMPILES
def test_a_run_that_leaves_the_model_fails_alike_on_both_paths() -> None:

    case = BatchCase(NONLINEAR, GAINS, duration_s=0.05)
    values = {"aero.with_fairing.cd_factor": np.array([1.0, 1e9])}  # absurd drag: V < 0 at once
    batch = fly_batch(case, values)
    reference = fly_batch_reference(case, values)
    assert batch.errors[0] is None
    assert batch.errors[1] is not None and "speed_m_s" in batch.errors[1]
    assert batch.errors == reference.errors
    assert math.isnan(batch.metrics["final_omega_z_rad_s"][1])
    assert batch.metrics["final_omega_z_rad_s"][0] == reference.metrics["final_omega_z_rad_s"][0]


@COMPILES
def test_a_watchdog_hold_counts_as_saturated() -> None:
    """A run the watchdog holds is not a run that never left the law's authority."""
    case = _case()
    values = {**SHORT, "sensor.alpha.bias_rad": 0.7}  # |alpha| fed > 0.6 rad: every state held
    held = fly_one(case, values)
    period_s = 1.0 / case.control_rate_hz
    assert held["hold_steps"] == round(SHORT_S / period_s)
    assert held["time_saturated_s"] == pytest.approx(held["hold_steps"] * period_s)
    assert held["time_saturated_s"] > 0.5  # fails the example campaign's requirement
    batch = fly_batch(case, {name: np.array([value]) for name, value in values.items()})
    assert batch.metrics["time_saturated_s"][0] == held["time_saturated_s"]
    assert batch.metrics["hold_steps"][0] == held["hold_steps"]
