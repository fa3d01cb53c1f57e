"""Independent certificates: they catch bad designs and agree with each other."""

from __future__ import annotations

import numpy as np
import pytest

from fairsep_common.plant import load_plant, plant_from_mapping
from fairsep_control.core.certificates import (
    certify,
    lyapunov_margin,
    pole_margin,
    robust_lyapunov_margin,
    uncertainty_samples,
)


def test_zero_gain_on_the_unstable_airframe_fails_with_the_right_margin() -> None:
    plant = load_plant("paper-3.1")
    gains = {name: np.zeros((1, 2)) for name in plant.mode_names}
    checks = {c.name: c for c in certify(plant, gains, np.eye(2), np.eye(2), None, 0.0)}
    unstable = np.max(np.linalg.eigvals(plant.modes[0].A).real)
    failed = checks["poles_in_region:with_fairing"]
    assert not failed.passed
    assert failed.margin == pytest.approx(-unstable)
    assert not checks["lyapunov_decrease:with_fairing"].passed


def test_pole_margin_of_the_disk() -> None:
    L = np.diag([-2.0, -3.0])
    assert pole_margin(L, (1.0, 1.5)) == pytest.approx(1.5 - 0.5)  # centre -2.5, radius 1.5
    assert pole_margin(L, (2.5, 0.1)) < 0
    assert pole_margin(L, None) == pytest.approx(2.0)


@pytest.mark.parametrize("seed", range(20))
def test_lyapunov_margin_has_the_sign_of_the_raw_eigenvalue(seed: int) -> None:
    rng = np.random.default_rng(seed)
    L = rng.standard_normal((3, 3)) - 1.0 * np.eye(3)
    root = rng.standard_normal((3, 3))
    W = root @ root.T + 0.1 * np.eye(3)
    P = np.linalg.inv(W)
    d = 0.3
    raw = np.max(np.linalg.eigvalsh(L.T @ P + P @ L + 2 * d * P))
    margin = lyapunov_margin(L, W, d)
    assert np.sign(margin) == -np.sign(raw)


@pytest.mark.parametrize("seed", range(10))
def test_petersen_margin_equals_the_vertex_margin_for_scalar_uncertainty(seed: int) -> None:
    rng = np.random.default_rng(seed)
    L = rng.standard_normal((2, 2)) - 2.0 * np.eye(2)
    root = rng.standard_normal((2, 2))
    P = root @ root.T + 0.5 * np.eye(2)
    D = 0.5 * rng.standard_normal((2, 1))
    E = 0.5 * rng.standard_normal((1, 2))
    W = np.linalg.inv(P)
    vertices = min(lyapunov_margin(L + D * f @ E, W, 0.0) for f in (-1.0, 1.0))
    assert robust_lyapunov_margin(L, P, D, E, 0.0) == pytest.approx(vertices, abs=1e-6)


def test_petersen_margin_bounds_the_sampled_matrix_uncertainty() -> None:
    rng = np.random.default_rng(3)
    L = rng.standard_normal((3, 3)) - 3.0 * np.eye(3)
    P = np.eye(3)
    D = 0.4 * rng.standard_normal((3, 2))
    E = 0.4 * rng.standard_normal((2, 3))
    exact = robust_lyapunov_margin(L, P, D, E, 0.0)
    samples = uncertainty_samples(2, 2)
    assert all(np.linalg.norm(F, 2) <= 1 + 1e-12 for F in samples)
    sampled = min(lyapunov_margin(L + D @ F @ E, np.eye(3), 0.0) for F in samples)
    assert exact <= sampled + 1e-9
    assert sampled - exact < 0.2  # the samples come close to the worst case


def test_uncertain_plant_gets_robust_checks_and_u_max_checks() -> None:
    plant = plant_from_mapping(
        {
            "modes": [
                {
                    "name": "a",
                    "A": [[-1, 0], [0, -2]],
                    "B": [[1], [0]],
                    "D": [[0.1], [0]],
                    "E": [[1, 0]],
                }
            ]
        },
        "toy",
    )
    gains = {"a": np.array([[-1.0, 0.0]])}
    checks = {
        c.name: c
        for c in certify(
            plant, gains, np.eye(2), np.eye(2), None, 0.0, u_max=1.5, x0_set=[np.array([0.5, 0.5])]
        )
    }
    assert checks["robust_lyapunov_all_F:a"].passed
    assert checks["x0_in_ellipsoid"].margin == pytest.approx(0.5)
    # max |K x| on the unit ball = ||K|| = 1.
    assert checks["u_max_on_ellipsoid:a"].margin == pytest.approx(0.5)


def test_indefinite_p_stops_the_checks() -> None:
    plant = load_plant("paper-3.1")
    gains = {name: np.zeros((1, 2)) for name in plant.mode_names}
    checks = certify(plant, gains, -np.eye(2), -np.eye(2), None, 0.0)
    assert [c.name for c in checks] == ["P_positive_definite"]
    assert not checks[0].passed
