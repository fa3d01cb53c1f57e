"""Operating points: bilinear edge-clamped interpolation, the schedule file's id, the supervisor."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from fairsep_common.supervisor import SwitchingSupervisor
from fairsep_common.trim_schedule import (
    OperatingPoints,
    TrimScheduleError,
    bracket,
    interpolate,
    load_trim_schedule,
    schedule_file_text,
)

MACH = np.array([5.0, 5.5, 6.0])
Q_PA = np.array([8.0e4, 1.0e5])
#: v = 2 M + 1e-5 q: bilinear interpolation of a bilinear function is exact.
TABLE = 2.0 * MACH[:, None] + 1.0e-5 * Q_PA[None, :]


def test_nodes_are_reproduced_to_the_bit_and_between_them_bilinearly() -> None:
    for i, mach in enumerate(MACH):
        for k, q in enumerate(Q_PA):
            assert interpolate(TABLE, MACH, Q_PA, float(mach), float(q)) == TABLE[i, k]
    assert interpolate(TABLE, MACH, Q_PA, 5.25, 9.0e4) == pytest.approx(2 * 5.25 + 0.9)
    assert interpolate(TABLE, MACH, Q_PA, 5.8, 8.5e4) == pytest.approx(2 * 5.8 + 0.85)


def test_outside_the_grid_the_edge_is_flown_not_extrapolated() -> None:
    assert interpolate(TABLE, MACH, Q_PA, 4.0, 5.0e4) == TABLE[0, 0]
    assert interpolate(TABLE, MACH, Q_PA, 7.0, 2.0e5) == TABLE[-1, -1]
    assert interpolate(TABLE, MACH, Q_PA, 5.25, 2.0e5) == pytest.approx(2 * 5.25 + 1.0)
    assert bracket(MACH, math.nan) == (0, 0, 0.0)
    assert bracket(np.zeros(0), 3.0) == (0, 0, 0.0)


def _schedule() -> OperatingPoints:
    x0 = np.zeros((2, MACH.size, Q_PA.size, 2))
    x0[0, :, :, 1] = 0.01 * TABLE
    x0[1, :, :, 1] = 0.002 * TABLE
    u0 = np.stack((-0.001 * TABLE, -0.0002 * TABLE))
    return OperatingPoints(
        ("with_fairing", "without_fairing"), MACH, Q_PA, x0, u0, "test", "linear test tables"
    )


def test_every_value_grid_node_and_the_mode_order_change_the_id() -> None:
    base = _schedule()
    ids = {base.id}
    x0 = np.array(base.x0)
    x0[1, 2, 1, 1] += 1e-12
    ids.add(OperatingPoints(base.mode_names, MACH, Q_PA, x0, base.u0_rad).id)
    u0 = np.array(base.u0_rad)
    u0[0, 0, 0] += 1e-12
    ids.add(OperatingPoints(base.mode_names, MACH, Q_PA, base.x0, u0).id)
    ids.add(
        OperatingPoints(
            base.mode_names, MACH + np.array([0, 1e-9, 0]), Q_PA, base.x0, base.u0_rad
        ).id
    )
    swapped = OperatingPoints(base.mode_names, MACH, Q_PA, base.x0[::-1], base.u0_rad[::-1])
    ids.add(swapped.id)
    renamed = OperatingPoints(base.mode_names[::-1], MACH, Q_PA, base.x0, base.u0_rad)
    ids.add(renamed.id)
    assert len(ids) == 6


def test_the_file_round_trips_and_a_tampered_file_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "schedule.yaml"
    path.write_text(schedule_file_text(_schedule(), "test"), encoding="utf-8")
    loaded = load_trim_schedule(str(path))
    assert loaded.id == _schedule().id
    np.testing.assert_array_equal(loaded.x0, _schedule().x0)

    def tampered(edit: object) -> str:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
        edit(data["trim_schedule"])  # type: ignore[operator]
        bad = tmp_path / "bad.yaml"
        bad.write_text(yaml.safe_dump(data), encoding="utf-8")
        with pytest.raises(TrimScheduleError) as raised:
            load_trim_schedule(str(bad))
        message = str(raised.value)
        assert "\n" not in message and str(bad) in message
        return message

    def value(body: dict) -> None:  # type: ignore[type-arg]
        body["modes"][1]["alpha_rad"][0][0] += 1e-6

    def grid(body: dict) -> None:  # type: ignore[type-arg]
        body["mach"][1] = 5.4

    def swap(body: dict) -> None:  # type: ignore[type-arg]
        body["modes"] = body["modes"][::-1]

    def rename(body: dict) -> None:  # type: ignore[type-arg]
        body["modes"][0]["name"], body["modes"][1]["name"] = "without_fairing", "with_fairing"

    for edit in (value, grid, swap, rename):
        assert "field id" in tampered(edit)

    def short_row(body: dict) -> None:  # type: ignore[type-arg]
        body["modes"][0]["delta_e_rad"][0] = body["modes"][0]["delta_e_rad"][0][:1]

    assert "modes[0].delta_e_rad" in tampered(short_row)


def test_a_schedule_for_other_modes_is_refused() -> None:
    with pytest.raises(TrimScheduleError, match="field mode_names"):
        _schedule().with_mode_names(("without_fairing", "with_fairing"), "schedule.yaml")


def test_the_shipped_schedule_loads_and_matches_its_id() -> None:
    schedule = load_trim_schedule("default")
    assert schedule.mode_names == ("with_fairing", "without_fairing")
    assert schedule.scheduled and schedule.x0.shape[1:] == (8, 17, 2)
    assert np.all(schedule.x0[:, :, :, 0] == 0.0)  # level trim: no pitch rate


def test_at_is_interpolate_of_every_table_to_the_bit() -> None:
    # at() finds the two brackets once for all tables; the values must be interpolate()'s.
    schedule = load_trim_schedule("default")
    mach_grid, q_grid = schedule.mach_grid, schedule.dynamic_pressure_grid_pa
    rng = np.random.default_rng(7)
    machs = [*mach_grid, *rng.uniform(mach_grid[0] - 0.5, mach_grid[-1] + 0.5, 40), math.nan]
    qs = [*q_grid[::4], *rng.uniform(q_grid[0] * 0.8, q_grid[-1] * 1.2, 10), math.inf]
    for mode in (1, 2):
        j = mode - 1
        for mach in machs:
            for q in qs:
                x0, u0 = schedule.at(mode, float(mach), float(q))
                expected = [
                    interpolate(schedule.x0[j, :, :, n], mach_grid, q_grid, float(mach), float(q))
                    for n in range(schedule.x0.shape[3])
                ]
                assert x0.tolist() == expected
                assert u0 == interpolate(schedule.u0_rad[j], mach_grid, q_grid, mach, q)


class _Law:
    """u = K x with K = [1, 2] in every mode; V = |x|^2 (a stand-in for the certified law)."""

    has_integrator = False
    integrator_period_s = math.nan
    p_integral_row = np.zeros(3)

    def gain(self, mode_index: int) -> np.ndarray:
        return np.array([[1.0, 2.0]])

    def lyapunov(self, x: np.ndarray) -> float:
        return float(x @ x)


def test_the_supervisor_flies_the_scheduled_point_of_the_state() -> None:
    schedule = _schedule()
    supervisor = SwitchingSupervisor(law=_Law(), operating_points=schedule)
    mach, q = 5.3, 9.2e4
    x0, u0 = schedule.at(1, mach, q)
    assert x0[1] == pytest.approx(0.01 * (2 * mach + 1e-5 * q))
    decision = supervisor.decide(
        np.array([0.001, 0.1]), 0, 0.0, None, mach=mach, dynamic_pressure_pa=q
    )
    assert decision.delta_e_rad == pytest.approx(u0 + 0.001 + 2.0 * (0.1 - x0[1]))
    assert decision.lyapunov_value == pytest.approx(0.001**2 + (0.1 - x0[1]) ** 2)
    batch = supervisor.decide_batch(
        np.array([[0.001, 0.1]]),
        1,
        0.001,
        None,
        mach=np.array([mach]),
        dynamic_pressure_pa=np.array([q]),
    )
    assert batch.delta_e_rad[0] == decision.delta_e_rad
    held = supervisor.decide(
        np.array([0.001, 0.1]), 2, 0.002, None, mach=math.nan, dynamic_pressure_pa=q
    )
    assert held.hold and "flight condition" in held.reason


def test_fixed_points_ignore_the_flight_condition_and_are_bound_too() -> None:
    fixed = OperatingPoints.fixed([0.0, 0.06, 0.0, 0.03], [-0.05, -0.004], 2)
    assert not fixed.scheduled
    assert fixed.at(2, 5.0, 1e5)[1] == -0.004 == fixed.at(2, math.nan, math.nan)[1]
    assert OperatingPoints.fixed([0.0, 0.06, 0.0, 0.031], [-0.05, -0.004], 2).id != fixed.id
