"""Seeds and sampling: per-run seeds from SeedSequence spawn; values follow their distributions."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import stats

from fairsep_montecarlo.campaign import Dispersion
from fairsep_montecarlo.sampling import run_seeds, sample_run, sample_runs

UNIFORM = Dispersion("separation_time_s", "uniform", low=19.5, high=20.5)
NORMAL = Dispersion("initial.alpha_rad", "normal", mean=0.001, std=0.002)
TRUNCATED = Dispersion(
    "disturbance.scale", "truncated_normal", low=0.7, high=1.5, mean=1.0, std=0.2
)
N = 3000


def test_run_seeds_are_the_spawned_children_of_the_master_seed() -> None:
    seeds = run_seeds(123, 5)
    children = np.random.SeedSequence(123).spawn(5)
    assert seeds.dtype == np.uint64
    assert [int(s) for s in seeds] == [int(c.generate_state(1, np.uint64)[0]) for c in children]
    # run i's seed does not depend on how many runs the campaign has
    assert list(run_seeds(123, 3)) == list(seeds[:3])
    assert len(set(seeds.tolist())) == 5
    assert list(run_seeds(124, 5)) != list(seeds)


def test_a_run_samples_the_same_values_alone_as_in_a_batch() -> None:
    seeds = run_seeds(9, 20)
    batch = sample_runs((UNIFORM, NORMAL, TRUNCATED), seeds)
    for i in (0, 7, 19):
        alone = sample_run((UNIFORM, NORMAL, TRUNCATED), int(seeds[i]))
        assert alone == {name: float(column[i]) for name, column in batch.items()}
    # a parameter's value depends on its name and the seed only, not on the other dispersions
    assert np.array_equal(
        sample_runs((TRUNCATED,), seeds)["disturbance.scale"], batch["disturbance.scale"]
    )


@pytest.mark.parametrize(
    ("dispersion", "cdf"),
    [
        (UNIFORM, stats.uniform(loc=19.5, scale=1.0).cdf),
        (NORMAL, stats.norm(loc=0.001, scale=0.002).cdf),
        (TRUNCATED, stats.truncnorm(-1.5, 2.5, loc=1.0, scale=0.2).cdf),
    ],
)
def test_sampled_dispersions_follow_their_distributions(
    dispersion: Dispersion, cdf: object
) -> None:
    values = sample_runs((dispersion,), run_seeds(2022, N))[dispersion.parameter]
    assert stats.kstest(values, cdf).pvalue > 0.001
    if dispersion.distribution != "normal":
        assert values.min() >= dispersion.low and values.max() <= dispersion.high
    # the test has power: the same sample is rejected against a shifted distribution
    shifted = stats.norm(loc=np.mean(values) + 0.3 * np.std(values), scale=np.std(values)).cdf
    assert stats.kstest(values, shifted).pvalue < 1e-6


def test_integer_parameters_are_rounded() -> None:
    phase = Dispersion("controller.trigger_phase", "uniform", low=0.5, high=2.5, integer=True)
    values = sample_runs((phase,), run_seeds(1, 200))["controller.trigger_phase"]
    assert set(values.tolist()) == {1.0, 2.0}
