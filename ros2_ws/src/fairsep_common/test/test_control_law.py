"""The law u = sat(u0_j + K_j (x - x0_j)) with its hold, the gains K_j and V = x^T P x."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from fairsep_common import control_law
from fairsep_common.design import Check, Design, Integrator, SolverInfo
from fairsep_common.errors import FairsepError
from fairsep_common.feedback import SwitchingStateFeedback
from fairsep_common.supervisor import (
    BatchDecision,
    SupervisorError,
    SwitchingSupervisor,
    WatchdogLimits,
)


def _design() -> Design:
    return Design(
        status="certified",
        mode_names=("with_fairing", "without_fairing"),
        gains={"with_fairing": np.array([[2.0, -1.0]]), "without_fairing": np.array([[0.5, 0.0]])},
        P=np.array([[2.0, 0.0], [0.0, 3.0]]),
        W=np.diag([0.5, 1 / 3]),
        region=None,
        decay_rate=0.0,
        u_max=None,
        theorem="1",
        formulation="test",
        plant="test",
        state_order=("omega_z", "alpha"),
        solver=SolverInfo("CLARABEL", "optimal", 0.0),
        checks=(Check("P_positive_definite", True, 1.0),),
        id="test",
    )


def test_gain_per_mode_and_lyapunov() -> None:
    law = SwitchingStateFeedback(_design(), None)
    out = law.command([0.1, 0.2], 1)
    assert out.delta_e_rad == pytest.approx(2 * 0.1 - 0.2)
    assert not out.saturated
    assert law.command(np.array([0.1, 0.2]), 2).delta_e_rad == pytest.approx(0.05)
    assert law.lyapunov([1.0, 2.0]) == pytest.approx(2 + 12)
    assert law.n_modes == 2


def test_saturation_keeps_the_unsaturated_value() -> None:
    law = SwitchingStateFeedback(_design(), 0.349)
    out = law.command([1.0, 0.0], 1)
    assert out.saturated
    assert out.delta_e_rad == pytest.approx(0.349)
    assert out.delta_e_unsaturated_rad == pytest.approx(2.0)
    assert law.command([-1.0, 0.0], 1).delta_e_rad == pytest.approx(-0.349)


@pytest.mark.parametrize("mode_index", [0, 3])
def test_bad_mode_index(mode_index: int) -> None:
    with pytest.raises(FairsepError, match="mode index"):
        SwitchingStateFeedback(_design(), None).command([0.0, 0.0], mode_index)


def test_bad_state_and_limit() -> None:
    with pytest.raises(FairsepError, match="2 entries"):
        SwitchingStateFeedback(_design(), None).command([0.0, 0.0, 0.0], 1)
    with pytest.raises(FairsepError, match="positive"):
        SwitchingStateFeedback(_design(), 0.0)


def test_from_gains_flies_bare_gains_without_a_lyapunov_function() -> None:
    law = SwitchingStateFeedback.from_gains([[[2.0, -1.0]], [0.5, 0.0]], 0.349)
    assert law.n_modes == 2 and law.mode_names == ("mode1", "mode2")
    assert law.command([0.1, 0.2], 1).delta_e_rad == pytest.approx(0.0)
    assert law.command([1.0, 0.0], 1).saturated
    assert math.isnan(law.lyapunov([1.0, 2.0]))
    with pytest.raises(FairsepError, match="same shape"):
        SwitchingStateFeedback.from_gains([[[2.0, -1.0]], [[0.5]]])
    with pytest.raises(FairsepError, match="finite"):
        SwitchingStateFeedback.from_gains([[[math.nan, 1.0]]])


def test_gain_is_k_j_read_only() -> None:
    law = SwitchingStateFeedback(_design(), None)
    np.testing.assert_array_equal(law.gain(1), [[2.0, -1.0]])
    np.testing.assert_array_equal(law.gain(2), [[0.5, 0.0]])
    with pytest.raises(ValueError, match="read-only"):
        law.gain(1)[0, 0] = 1.0
    with pytest.raises(FairsepError, match="mode index"):
        law.gain(3)


def _two_state(  # noqa: PLR0917 (the law's arguments)
    omega: float,
    alpha: float,
    x0_omega: float,
    x0_alpha: float,
    u0: float,
    gain: Any,
    limit: float,
    fault: int,
    last_good: float,
) -> tuple[float, float]:
    """(u, u_unsat) of control_law.decide for a two-state design (no integrator, no transfer)."""
    u, u_unsat, xi, xi_next = control_law.decide(
        omega,
        alpha,
        x0_omega,
        x0_alpha,
        u0,
        gain,
        limit,
        fault,
        last_good,
        0.0,
        math.nan,
        (0.0, 0.0, 1.0),
        1e-3,
    )
    assert xi == xi_next == 0.0
    return u, u_unsat


def test_the_law_is_u0_plus_k_times_the_deviation_saturated() -> None:
    gain = (2.0, -1.0)
    u, u_unsat = _two_state(0.3, 0.25, 0.1, 0.05, 0.01, gain, 0.349, 0, math.nan)
    assert u_unsat == (2.0 * (0.3 - 0.1) + -1.0 * (0.25 - 0.05)) + 0.01
    assert u == u_unsat  # inside the limit
    u, u_unsat = _two_state(1.0, 0.0, 0.0, 0.0, 0.0, gain, 0.349, 0, math.nan)
    assert (u, u_unsat) == (0.349, 2.0)
    u, u_unsat = _two_state(-1.0, 0.0, 0.0, 0.0, 0.0, gain, 0.349, 0, math.nan)
    assert (u, u_unsat) == (-0.349, -2.0)
    assert _two_state(1.0, 0.0, 0.0, 0.0, 0.0, gain, math.inf, 0, math.nan) == (2.0, 2.0)
    # The sum runs in state order, each product rounded, then added. numpy's dot of a row agrees
    # to rounding only: on an AVX-512 host it fuses a multiply-add and differed in the last bit.
    rng = np.random.default_rng(3)
    eps = np.finfo(float).eps
    for row, x in zip(rng.normal(size=(500, 2)), rng.normal(size=(500, 2)), strict=True):
        first, second = float(row[0]) * float(x[0]), float(row[1]) * float(x[1])
        value = control_law.feedback(row, x)
        assert value == first + second
        assert abs(value - float(row @ x)) <= 2 * eps * (abs(first) + abs(second))


def test_a_rejected_state_holds_the_last_good_command_or_u0() -> None:
    gain = (2.0, -1.0)
    for fault in range(1, 6):
        assert _two_state(0.1, 0.0, 0.0, 0.0, 0.02, gain, 0.3, fault, math.nan) == (0.02, 0.02)
        held = _two_state(0.1, 0.0, 0.0, 0.0, 0.02, gain, 0.3, fault, -0.07)
        assert held == (-0.07, -0.07)


def test_the_watchdog_names_the_first_fault() -> None:
    def fault(
        omega: float,
        alpha: float,
        mach: float = 5.6,
        scheduled: bool = True,
        age_s: float = math.nan,
    ) -> int:
        return control_law.state_fault(omega, alpha, mach, 1e5, scheduled, 3.0, 0.6, age_s, 0.05)

    assert fault(0.1, 0.1) == control_law.ACCEPTED
    assert fault(3.0, 0.6) == control_law.ACCEPTED  # the limits themselves are inside
    assert fault(math.nan, 0.1) == control_law.NON_FINITE_STATE
    assert fault(0.1, math.inf, mach=math.nan) == control_law.NON_FINITE_STATE
    assert fault(0.1, 0.1, mach=math.nan) == control_law.NON_FINITE_CONDITION
    assert fault(0.1, 0.1, mach=math.nan, scheduled=False) == control_law.ACCEPTED
    assert fault(-3.5, 0.1) == control_law.OMEGA_OUT_OF_RANGE
    assert fault(-3.5, 0.7) == control_law.OMEGA_OUT_OF_RANGE
    assert fault(0.1, -0.7, age_s=1.0) == control_law.ALPHA_OUT_OF_RANGE
    assert fault(0.1, 0.1, age_s=0.06) == control_law.STALE_STATE
    assert fault(0.1, 0.1, age_s=0.05) == control_law.ACCEPTED


def test_the_supervisor_flies_the_law_to_the_bit() -> None:
    rng = np.random.default_rng(7)
    supervisor = SwitchingSupervisor(
        law=SwitchingStateFeedback(_design(), None),
        x_trim=np.array([[0.0, 0.06], [0.0, 0.03]]),
        u_trim_rad=np.array([-0.05, -0.004]),
        u_limit_rad=0.1,
    )
    for step, x in enumerate(rng.normal(size=(300, 2)) * [0.05, 0.02]):
        decision = supervisor.decide(x, step, 0.001 * step)
        u, u_unsat = _two_state(x[0], x[1], 0.0, 0.06, -0.05, (2.0, -1.0), 0.1, 0, math.nan)
        assert (decision.delta_e_rad, decision.delta_e_unsaturated_rad) == (u, u_unsat)
        assert decision.saturated == (u != u_unsat)
    with pytest.raises(SupervisorError, match="omega_z, alpha"):
        supervisor.decide(np.zeros(3), 400, 0.4)


def test_decide_batch_is_decide_per_row() -> None:
    rng = np.random.default_rng(5)
    states = rng.normal(size=(400, 2)) * [0.2, 0.05]
    states[7] = [4.0, 0.0]  # out of the watchdog's range
    states[8] = [0.0, math.nan]  # non-finite
    states[9] = [1.0, 0.0]  # saturates
    states[10] = [0.0, 0.7]  # out of range at first, then back in (its hold is u0_j, then u)
    rows = [states[n] for n in range(len(states))]

    def supervisor() -> SwitchingSupervisor:
        return SwitchingSupervisor(
            law=SwitchingStateFeedback(_design(), None),
            x_trim=np.array([[0.0, 0.06], [0.0, 0.03]]),
            u_trim_rad=np.array([-0.05, -0.004]),
            u_limit_rad=0.1,
        )

    singles = [supervisor() for _ in rows]
    batch = supervisor()
    last: np.ndarray | None = None
    for step, phase in enumerate((0, 1, 2)):
        for one in [*singles, batch]:
            one.on_separation_phase(phase)
        decided = [one.decide(x, step, 0.1 * step) for one, x in zip(singles, rows, strict=True)]
        together = batch.decide_batch(states, step, 0.1 * step, last)
        np.testing.assert_array_equal(together.delta_e_rad, [d.delta_e_rad for d in decided])
        np.testing.assert_array_equal(
            together.delta_e_unsaturated_rad, [d.delta_e_unsaturated_rad for d in decided]
        )
        np.testing.assert_array_equal(together.saturated, [d.saturated for d in decided])
        np.testing.assert_array_equal(together.hold, [d.hold for d in decided])
        assert together.mode == decided[0].mode == (1 if phase == 0 else 2)
        assert together.switched == decided[0].switched == (phase == 1)
        last = together.last_good_u_rad
        states = states + 0.01  # the runs move on; the held rows keep their last good command
        states[10] = [0.0, 0.0] if step == 0 else [4.0, 0.0]
        rows = [states[n] for n in range(len(states))]
    assert np.any(together.saturated) and np.any(together.hold)
    assert batch.rejected_states == sum(one.rejected_states for one in singles)
    assert batch.switch_count == 1


def test_retune_changes_saturation_and_watchdog_from_the_next_state() -> None:
    supervisor = SwitchingSupervisor(
        law=SwitchingStateFeedback(_design(), None),
        x_trim=np.array([[0.0, 0.06], [0.0, 0.03]]),
        u_trim_rad=np.array([-0.05, -0.004]),
        u_limit_rad=0.1,
    )
    x = np.array([1.0, 0.06])
    assert abs(supervisor.decide(x, 0, 0.0).delta_e_rad) == pytest.approx(0.1)
    supervisor.retune(0.08, WatchdogLimits(max_abs_omega_z_rad_s=0.5))
    held = supervisor.decide(x, 1, 0.001)  # |omega_z| 1.0 > 0.5 now
    assert held.hold and "exceeds 0.5 rad/s" in held.reason
    small = supervisor.decide(np.array([0.4, 0.06]), 2, 0.002)
    assert not small.hold and abs(small.delta_e_rad) <= 0.08
    with pytest.raises(SupervisorError, match="outside the limit"):
        supervisor.retune(0.04, WatchdogLimits())  # inside |u_trim| = 0.05
    with pytest.raises(SupervisorError, match="finite and > 0"):
        supervisor.check_u_limit(math.inf)
    assert supervisor.u_limit_rad == 0.08  # a refused retune changes nothing


def test_the_law_loads_no_compiler() -> None:
    # The controller node flies these modules uncompiled: only the batch side imports numba.
    import subprocess  # noqa: PLC0415
    import sys  # noqa: PLC0415

    code = (
        "import sys, fairsep_common.supervisor, fairsep_common.control_law,"
        " fairsep_common.settling, fairsep_common.trim_schedule;"
        " assert 'numba' not in sys.modules, 'numba loaded'"
    )
    subprocess.run([sys.executable, "-c", code], check=True)


def _integral_design() -> Design:
    """A three-state design [omega_z, alpha, alpha_integral] (values for the tests only)."""
    P = np.array([[2.0, 0.3, 0.5], [0.3, 4.0, -1.2], [0.5, -1.2, 3.0]])
    return Design(
        status="certified",
        mode_names=("with_fairing", "without_fairing"),
        gains={
            "with_fairing": np.array([[0.05, -0.4, -2.0]]),
            "without_fairing": np.array([[0.04, -0.6, -3.0]]),
        },
        P=P,
        W=np.linalg.inv(P),
        region=None,
        decay_rate=2.0,
        u_max=None,
        theorem="envelope-robust",
        formulation="test",
        plant="test",
        state_order=("omega_z", "alpha", "alpha_integral"),
        solver=SolverInfo("CLARABEL", "optimal", 0.0),
        checks=(Check("P_positive_definite", True, 1.0),),
        id="test3",
        integrator=Integrator("alpha_integral", 1e-3),
    )


def _v(P: np.ndarray, d_omega: float, d_alpha: float, xi: float) -> float:
    z = np.array([d_omega, d_alpha, xi])
    return float(z @ P @ z)


def test_the_integrator_reset_never_raises_v_and_is_bumpless_inside_its_interval() -> None:
    rng = np.random.default_rng(41)
    clamped = bumpless = 0
    for _ in range(2000):
        root = rng.normal(size=(3, 3))
        P = root @ root.T + 0.1 * np.eye(3)
        gain = rng.normal(size=3) * [0.1, 1.0, 3.0]
        d_omega, d_alpha = rng.normal(size=2) * [0.2, 0.05]
        xi_before = float(rng.normal() * 0.05)
        u_target = float(rng.normal() * 0.2)
        xi = control_law.reset_integrator(
            u_target, d_omega, d_alpha, 0.0, 0.0, 0.0, gain, xi_before, P[2]
        )
        before = _v(P, d_omega, d_alpha, xi_before)
        assert _v(P, d_omega, d_alpha, xi) <= before * (1 + 1e-12) + 1e-15
        low, high = control_law.lyapunov_interval(xi_before, d_omega, d_alpha, P[2])
        assert low <= xi <= high
        u = control_law.command(d_omega, d_alpha, 0.0, 0.0, 0.0, gain, xi)
        if math.isclose(u, u_target, rel_tol=1e-9, abs_tol=1e-12):
            bumpless += 1
        else:  # the continuing xi would raise V: clamped to an end of the interval
            clamped += 1
            assert xi in (low, high)
    assert bumpless > 100 and clamped > 100
    # without an integral gain nothing is reset
    assert control_law.reset_integrator(0.1, 0.0, 0.0, 0.0, 0.0, 0.0, (1.0, 1.0), 0.3, P[2]) == 0.3


def test_conditional_integration_stops_on_a_hold_and_into_saturation() -> None:
    gain = (0.0, 0.0, -2.0)  # u = -2 xi
    row = (0.0, 0.0, 1.0)
    step = control_law.decide(
        0.0, 0.05, 0.0, 0.01, 0.0, gain, 0.3, 0, math.nan, 0.1, math.nan, row, 1e-3
    )
    assert step == (-0.2, -0.2, 0.1, 0.1 + 1e-3 * (0.05 - 0.01))
    # saturated low (u_unsat = -0.4 < -0.3): alpha above alpha0 would push it lower: kept
    assert (
        control_law.decide(
            0.0, 0.05, 0.0, 0.0, 0.0, gain, 0.3, 0, math.nan, 0.2, math.nan, row, 1e-3
        )[3]
        == 0.2
    )
    # ... but the error that pulls it back out of saturation is integrated
    assert (
        control_law.decide(
            0.0, -0.05, 0.0, 0.0, 0.0, gain, 0.3, 0, math.nan, 0.2, math.nan, row, 1e-3
        )[3]
        == 0.2 - 5e-5
    )
    # a hold keeps xi
    held = control_law.decide(
        0.0, 0.05, 0.0, 0.0, 0.0, gain, 0.3, 1, -0.1, 0.2, math.nan, row, 1e-3
    )
    assert held == (-0.1, -0.1, 0.2, 0.2)


def test_the_supervisor_flies_the_integrator_about_the_airframes_point() -> None:
    design = _integral_design()
    law = SwitchingStateFeedback(design, None)
    x_trim = np.array([[0.0, 0.06], [0.0, 0.03]])
    u_trim = np.array([-0.05, -0.004])
    supervisor = SwitchingSupervisor(law=law, x_trim=x_trim, u_trim_rad=u_trim, u_limit_rad=0.3)
    x = np.array([0.01, 0.07])
    first = supervisor.decide(x, 0, 0.0, configuration=1)
    assert first.integrator_state == (0.0,)
    assert first.delta_e_rad == pytest.approx(-0.05 + 0.05 * 0.01 - 0.4 * 0.01)
    assert supervisor.integrator == pytest.approx(1e-3 * 0.01)
    for step in range(1, 50):
        supervisor.decide(x, step, 1e-3 * step, configuration=1)
    xi = supervisor.integrator
    assert xi == pytest.approx(50 * 1e-3 * 0.01)
    before = supervisor.decide(x, 50, 0.05, configuration=1)
    # the gains switch on the event; the airframe is still with its fairing: point 1 flown
    supervisor.on_separation_phase(1)
    switched = supervisor.decide(x, 51, 0.051, configuration=1)
    assert switched.mode == 2 and switched.switched
    z_before = np.array([*(x - x_trim[0]), before.integrator_state[0] + 1e-3 * 0.01])
    assert switched.lyapunov_value <= law.lyapunov(z_before) + 1e-15
    # bumpless where the V interval allows it; the airframe's point, not the mode's
    reset = switched.integrator_state[0]
    expected = control_law.command(x[0], x[1], 0.0, 0.06, -0.05, law.gain(2)[0], reset)
    assert switched.delta_e_unsaturated_rad == expected
    # the configuration changes: the point moves to configuration 2, V does not rise
    xi_next = supervisor.integrator
    moved = supervisor.decide(x, 52, 0.052, configuration=2)
    z = np.array([*(x - x_trim[1]), xi_next])
    assert moved.lyapunov_value <= law.lyapunov(z) + 1e-15
    expected = control_law.command(
        x[0], x[1], 0.0, 0.03, -0.004, law.gain(2)[0], moved.integrator_state[0]
    )
    assert moved.delta_e_unsaturated_rad == expected
    # a hold neither integrates nor transfers
    held = supervisor.decide(np.array([5.0, 0.0]), 53, 0.053, configuration=2)
    assert held.hold and supervisor.integrator == moved.integrator_state[0] + 1e-3 * (0.07 - 0.03)


def test_a_three_state_design_needs_its_integrator() -> None:
    from dataclasses import replace  # noqa: PLC0415

    with pytest.raises(FairsepError, match="no integrator"):
        SwitchingStateFeedback(replace(_integral_design(), integrator=None), None)
    with pytest.raises(FairsepError, match="2 columns"):
        SwitchingStateFeedback.from_gains([[1.0, 2.0, 3.0]])


def test_decide_batch_flies_the_integrator_per_row() -> None:
    rng = np.random.default_rng(43)
    n = 40
    states = rng.normal(size=(n, 2)) * [0.05, 0.02] + [0.0, 0.05]
    states[3] = [4.0, 0.0]  # held: keeps xi and defers its transfer

    def supervisor() -> SwitchingSupervisor:
        return SwitchingSupervisor(
            law=SwitchingStateFeedback(_integral_design(), None),
            x_trim=np.array([[0.0, 0.06], [0.0, 0.03]]),
            u_trim_rad=np.array([-0.05, -0.004]),
            u_limit_rad=0.06,
        )

    singles = [supervisor() for _ in range(n)]
    batch = supervisor()
    previous: BatchDecision | None = None
    for step in range(12):
        phase = 1 if step >= 4 else 0
        configuration = np.where(np.arange(n) % 3 == 0, 1, 2 if step >= 7 else 1)
        for one in [*singles, batch]:
            one.on_separation_phase(phase)
        decided = [
            one.decide(states[i], step, 0.1 * step, configuration=int(configuration[i]))
            for i, one in enumerate(singles)
        ]
        previous = batch.decide_batch(
            states,
            step,
            0.1 * step,
            None if previous is None else previous.last_good_u_rad,
            configuration=configuration,
            previous=previous,
        )
        np.testing.assert_array_equal(previous.delta_e_rad, [d.delta_e_rad for d in decided])
        np.testing.assert_array_equal(previous.integrator, [one.integrator for one in singles])
        states = states + rng.normal(size=(n, 2)) * 0.002
        states[3] = [4.0, 0.0] if step < 8 else [0.0, 0.05]
    assert previous is not None
    assert np.any(previous.saturated) and np.any(previous.integrator != 0.0)
