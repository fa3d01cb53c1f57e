"""LMI synthesis: properties of the designs (never particular gain values; the design is not
unique). Every certified design is re-checked here from scratch with plain numpy."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, cast

import numpy as np
import pytest
from scipy.linalg import expm

from fairsep_common.design import Design, Disk
from fairsep_common.errors import DesignError
from fairsep_common.plant import SwitchedPlant, load_plant
from fairsep_control.core.errors import SynthesisError
from fairsep_control.core.synthesis import (
    Synthesizer,
    paper_disk_design_request,
    synthesize,
    synthesize_request,
)

RandomPlant = Callable[..., SwitchedPlant]
X0_PAPER = [np.deg2rad(1.0), 0.0]  # omega_z = 1 deg/s, alpha = 0 (section 3)


def assert_properties(design: Design, plant: SwitchedPlant) -> None:
    """Poles in the region and Lyapunov decrease, recomputed without the package's checks."""
    assert design.status == "certified", design.message
    assert design.P is not None and design.W is not None
    P = design.P
    assert np.all(np.linalg.eigvalsh(P) > 0)
    np.testing.assert_allclose(P @ design.W, np.eye(plant.n_states), atol=1e-8)
    decay_d = design.decay_rate / 2.0
    for mode in plant.modes:
        K = design.gains[mode.name]
        assert K.shape == (plant.n_inputs, plant.n_states)
        samples = [np.zeros((1, 1))]
        if mode.D is not None and mode.E is not None:
            samples += [np.array([[-1.0]]), np.array([[1.0]])]
        for F in samples:
            D = mode.D if mode.D is not None else np.zeros((plant.n_states, 1))
            E = mode.E if mode.E is not None else np.zeros((1, plant.n_states))
            L = mode.A + D @ F @ E + mode.B @ K
            eigenvalues = np.linalg.eigvals(L)
            if design.region is None:
                assert np.max(eigenvalues.real) < 0
            else:
                centre = -(design.region.d + design.region.r)
                assert np.max(np.abs(eigenvalues - centre)) < design.region.r
            assert np.max(np.linalg.eigvalsh(L.T @ P + P @ L + 2 * decay_d * P)) < 0


@pytest.mark.parametrize(
    ("theorem", "disk"),
    [("1", None), ("2", Disk(2.0, 0.5)), ("2", Disk(0.5, 2.0))],
)
@pytest.mark.parametrize("objective", ["feasibility", "min-gain"])
def test_paper_3_1_nominal_theorems(theorem: str, disk: Disk | None, objective: str) -> None:
    plant = load_plant("paper-3.1")
    design = synthesize(plant, theorem, disk, objective)
    assert_properties(design, plant)
    assert design.decay_rate == pytest.approx(0.0 if disk is None else 2 * disk.d)
    assert design.mode_names == ("with_fairing", "without_fairing")


@pytest.mark.parametrize(
    ("theorem", "disk"),
    [("3", None), ("4-corrected", Disk(0.5, 2.0))],
)
def test_paper_3_2_robust_theorems(theorem: str, disk: Disk | None) -> None:
    plant = load_plant("paper-3.2")
    design = synthesize(plant, theorem, disk, "min-gain")
    assert_properties(design, plant)
    assert any(check.name.startswith("robust_lyapunov_all_F") for check in design.checks)


def test_c_2_0_5_read_as_d2_r05_is_infeasible_for_corrected_theorem_4() -> None:
    plant = load_plant("paper-3.2")
    design = synthesize(plant, "4-corrected", Disk(2.0, 0.5))
    assert design.status == "infeasible"
    assert design.gains == {} and design.P is None
    radius = design.smallest_feasible_radius
    assert radius is not None and 0.5 < radius <= 2.5
    # What is reported as achievable really is: same centre -2.5, the reported radius.
    achievable = synthesize(plant, "4-corrected", Disk(2.5 - radius, radius))
    assert_properties(achievable, plant)
    # ... and a slightly smaller radius is not.
    smaller = synthesize(plant, "4-corrected", Disk(2.5 - 0.98 * radius, 0.98 * radius))
    assert smaller.status == "infeasible"


def test_theorem_4_as_printed_is_reported_not_raised() -> None:
    design = synthesize("paper-3.2", "4", Disk(0.5, 2.0))
    assert design.status in {"infeasible", "certified", "uncertified"}
    if design.status == "infeasible":
        assert design.solver.status.startswith("infeasible")
        assert "infeasible" in design.message


def test_nominal_design_on_uncertain_plant_is_checked_against_the_uncertainty() -> None:
    # Theorem 2 ignores D F E; on paper-3.2 its design is checked at F = +-1 all the same.
    design = synthesize("paper-3.2", "2", Disk(2.0, 0.5))
    names = [check.name for check in design.checks]
    assert "robust_lyapunov_vertices:with_fairing" in names
    if design.status == "uncertified":
        assert design.failed_checks
        assert "by" in design.message


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize(("n_states", "n_inputs"), [(2, 1), (3, 2)])
def test_random_plants_theorem_1_and_2(
    random_plant: RandomPlant, seed: int, n_states: int, n_inputs: int
) -> None:
    plant = random_plant(seed, n_states, n_inputs)
    design = synthesize(plant, "1", objective="min-gain")
    assert_properties(design, plant)  # these seeds all have a common quadratic Lyapunov function
    disk = Disk(0.2, 2.0)
    region = synthesize(plant, "2", disk)
    if region.status == "certified":
        assert_properties(region, plant)
    else:
        assert region.status == "infeasible"
        if region.smallest_feasible_radius is not None:
            r = region.smallest_feasible_radius
            assert_properties(synthesize(plant, "2", Disk(2.2 - r, r)), plant)
    # A tiny disk far left: infeasible (or a solver failure, reported as uncertified); what is
    # reported as achievable at that centre must be certifiable.
    tiny = synthesize(plant, "2", Disk(3.0, 1e-2))
    assert tiny.status in {"infeasible", "uncertified", "certified"}
    if tiny.status != "certified" and tiny.smallest_feasible_radius is not None:
        r = tiny.smallest_feasible_radius
        assert r > 1e-2
        assert_properties(synthesize(plant, "2", Disk(3.01 - r, r)), plant)


@pytest.mark.parametrize("seed", range(3))
@pytest.mark.parametrize(("n_states", "n_inputs"), [(2, 1), (3, 2)])
def test_random_uncertain_plants_robust_theorems(
    random_plant: RandomPlant, seed: int, n_states: int, n_inputs: int
) -> None:
    plant = random_plant(100 + seed, n_states, n_inputs, uncertain=True)
    for theorem, disk in [("3", None), ("4-corrected", Disk(0.1, 3.0))]:
        design = synthesize(plant, theorem, disk)
        assert design.status in {"certified", "infeasible"}, design.message
        if design.status == "certified":
            assert_properties(design, plant)


def test_corrected_theorem_4_contains_the_schur_form_solutions() -> None:
    # Any disk feasible for theorem 2 on the nominal part and robust (theorem 3 style) is at
    # least as feasible for 4-corrected: check the disk where theorem 3-level robustness holds.
    plant = load_plant("paper-3.2")
    assert synthesize(plant, "4-corrected", Disk(0.5, 2.0)).status == "certified"
    assert synthesize(plant, "4-corrected", Disk(0.0, 5.0)).status == "certified"


def test_max_decay_grows_with_the_gain_bound() -> None:
    plant = load_plant("paper-3.1")
    small = synthesize(plant, "1", objective="max-decay", max_gain_norm=2.0)
    large = synthesize(plant, "1", objective="max-decay", max_gain_norm=8.0)
    for design, bound in [(small, 2.0), (large, 8.0)]:
        assert_properties(design, plant)
        assert design.decay_rate > 0
        for K in design.gains.values():
            assert np.linalg.norm(K, 2) <= bound * (1 + 1e-6)
    assert large.decay_rate >= small.decay_rate * (1 - 2e-3)


def _simulate_switched(design: Design, plant: SwitchedPlant, x0: np.ndarray) -> tuple[float, bool]:
    """Peak |u| and whether V never increased, switching 1 -> 2 at t = 1 s and back at 2 s."""
    assert design.P is not None
    dt, x, v_prev, peak, monotone = 1e-3, x0.copy(), np.inf, 0.0, True
    gains = [design.gains[mode.name] for mode in plant.modes]
    steps = [expm((m.A + m.B @ K) * dt) for m, K in zip(plant.modes, gains, strict=True)]
    for step in range(3000):
        j = 0 if step < 1000 or step >= 2000 else 1
        peak = max(peak, float(np.max(np.abs(gains[j] @ x))))
        v = float(x @ design.P @ x)
        monotone &= v <= v_prev * (1 + 1e-9)
        v_prev = v
        x = steps[j] @ x
    return peak, monotone


def test_elevator_limit_holds_along_switched_trajectories() -> None:
    plant = load_plant("paper-3.1")
    x0_set = [np.array([np.deg2rad(5.0), np.deg2rad(1.0)]), np.array([np.deg2rad(5.0), -0.02])]
    u_max = 0.05
    design = synthesize(plant, "2", Disk(0.5, 2.0), "min-gain", u_max=u_max, x0_set=x0_set)
    assert_properties(design, plant)
    assert design.P is not None and design.W is not None
    for x0 in x0_set:
        assert x0 @ design.P @ x0 <= 1.0
        peak, monotone = _simulate_switched(design, plant, x0)
        assert peak <= u_max
        assert monotone
    for K in design.gains.values():
        assert np.sqrt(np.max(np.linalg.eigvalsh(K @ design.W @ K.T))) <= u_max


def test_elevator_limit_too_small_is_infeasible() -> None:
    # The statically unstable airframe cannot be held from 30 deg/s with 1 milliradian.
    design = synthesize("paper-3.1", "1", u_max=1e-3, x0_set=[[np.deg2rad(30.0), np.deg2rad(5.0)]])
    assert design.status == "infeasible"


def test_compiled_path_matches_cvxpy_solve() -> None:
    plant = load_plant("paper-3.2")
    synth = Synthesizer(plant, "4-corrected", "min-gain")
    design = synth.design(Disk(0.5, 2.0))
    problem = synth.problem.problem
    cast(Any, problem).solve(solver="CLARABEL")
    assert problem.status == "optimal"
    assert design.W is not None
    reference = next(v for v in problem.variables() if v.name() == "w").value
    n = plant.n_states
    W_ref = np.zeros((n, n))
    W_ref[np.triu_indices(n)] = reference
    W_ref = W_ref + np.triu(W_ref, 1).T
    np.testing.assert_allclose(design.W, W_ref, rtol=1e-5, atol=1e-7)


def test_scs_is_selectable() -> None:
    plant = load_plant("paper-3.1")
    design = synthesize(plant, "2", Disk(0.5, 2.0), solver="SCS")
    assert design.solver.name == "SCS"
    assert_properties(design, plant)


def test_warm_path_reuses_one_problem_for_sweeps_and_plants(random_plant: RandomPlant) -> None:
    plant = load_plant("paper-3.1")
    synth = Synthesizer(plant, "2")
    problem = synth.problem
    designs = synth.sweep_radius(0.5, [1.0, 2.0, 3.0])
    assert synth.problem is problem
    for design in designs:
        assert_properties(design, plant)
    other = random_plant(7, 2, 1)
    rescheduled = synth.design(Disk(0.5, 2.0), plant=other)
    assert synth.problem is problem
    if rescheduled.status == "certified":
        assert_properties(rescheduled, other)


def test_paper_disk_design_is_certified() -> None:
    request = paper_disk_design_request()
    design = synthesize_request(request)
    plant = load_plant(request.plant)
    assert_properties(design, plant)
    assert design.u_max is not None and design.u_max <= 0.349
    assert design.P is not None
    for x0 in request.x0_set:
        assert np.asarray(x0) @ design.P @ np.asarray(x0) <= 1.0
    assert np.asarray(X0_PAPER) @ design.P @ np.asarray(X0_PAPER) <= 1.0


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"plant": "paper-3.1", "theorem": "3"}, "uncertain plants"),
        ({"plant": "paper-3.2", "theorem": "2"}, "disk"),
        ({"plant": "paper-3.1", "theorem": "1", "disk": Disk(1, 1)}, "no pole region"),
        ({"plant": "paper-3.1", "theorem": "5"}, "unknown theorem"),
        ({"plant": "paper-3.1", "theorem": "1", "objective": "max-decay"}, "bound"),
        ({"plant": "paper-3.1", "theorem": "1", "u_max": 0.3}, "x0"),
        ({"plant": "paper-3.1", "theorem": "1", "x0_set": [[1, 0]]}, "u_max"),
        ({"plant": "paper-3.1", "theorem": "1", "u_max": 0.3, "x0_set": [[1, 0, 0]]}, "2 finite"),
        ({"plant": "paper-3.1", "theorem": "1", "solver": "MOSEK"}, "unknown solver"),
    ],
)
def test_impossible_requests_raise(kwargs: dict[str, object], message: str) -> None:
    with pytest.raises(SynthesisError, match=message):
        synthesize(**kwargs)  # type: ignore[arg-type]


def test_disk_validation() -> None:
    with pytest.raises(DesignError, match="r > 0"):
        Disk(1.0, 0.0)
    with pytest.raises(DesignError, match="finite"):
        Disk(float("nan"), 1.0)
