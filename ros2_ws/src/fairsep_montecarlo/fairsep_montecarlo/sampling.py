"""Seeds and dispersion sampling.

Run ``i`` of a campaign with master seed ``m`` has the seed sequence
``numpy.random.SeedSequence(m).spawn(n)[i]`` (equivalently ``SeedSequence(m, spawn_key=(i,))``);
its 64-bit run seed (saved in the table) is that sequence's first generated word pair. Each
dispersed parameter draws from its own stream ``SeedSequence(run_seed, spawn_key=(crc32(name),))``,
so a parameter's value in a run depends only on the run seed and the parameter's name: adding a
dispersion to a campaign does not change the values the others draw, a run re-flown from its seed
alone gets the same values, and a batch's composition does not matter.
"""

from __future__ import annotations

import zlib
from collections.abc import Sequence

import numpy as np
import numpy.typing as npt
from scipy import stats

from fairsep_montecarlo.campaign import Dispersion

__all__ = ["run_seeds", "sample_run", "sample_runs"]

FloatArray = npt.NDArray[np.float64]


def run_seeds(master_seed: int, n_runs: int) -> npt.NDArray[np.uint64]:
    """The 64-bit seed of every run: from ``SeedSequence(master_seed).spawn(n_runs)``."""
    children = np.random.SeedSequence(master_seed).spawn(n_runs)
    return np.array(
        [int(child.generate_state(1, dtype=np.uint64)[0]) for child in children], dtype=np.uint64
    )


def _uniform01(run_seed: int, parameter: str) -> float:
    stream = np.random.SeedSequence(int(run_seed), spawn_key=(zlib.crc32(parameter.encode()),))
    return float(np.random.default_rng(stream).random())


def sample_run(dispersions: Sequence[Dispersion], run_seed: int) -> dict[str, float]:
    """Every dispersed value of one run, from its seed alone (the same arithmetic as a batch)."""
    return {name: float(column[0]) for name, column in sample_runs(dispersions, [run_seed]).items()}


def sample_runs(
    dispersions: Sequence[Dispersion], seeds: Sequence[int] | npt.NDArray[np.uint64]
) -> dict[str, FloatArray]:
    """The dispersed values of many runs: one array per parameter (vectorised inverse CDF)."""
    values: dict[str, FloatArray] = {}
    for dispersion in dispersions:
        u = np.array([_uniform01(int(seed), dispersion.parameter) for seed in seeds])
        if dispersion.distribution == "uniform":
            column = dispersion.low + (dispersion.high - dispersion.low) * u
        elif dispersion.distribution == "normal":
            column = stats.norm.ppf(u, loc=dispersion.mean, scale=dispersion.std)
        else:
            a = (dispersion.low - dispersion.mean) / dispersion.std
            b = (dispersion.high - dispersion.mean) / dispersion.std
            column = stats.truncnorm.ppf(u, a, b, loc=dispersion.mean, scale=dispersion.std)
        column = np.asarray(column, dtype=np.float64)
        values[dispersion.parameter] = np.round(column) if dispersion.integer else column
    return values
