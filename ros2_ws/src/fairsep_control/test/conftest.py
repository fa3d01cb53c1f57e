"""Fixtures of the control-core tests: seeded random stabilisable plants."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest

from fairsep_common.plant import SwitchedPlant, plant_from_mapping

RandomPlant = Callable[..., SwitchedPlant]


def make_random_plant(
    seed: int, n_states: int, n_inputs: int, n_modes: int = 2, uncertain: bool = False
) -> SwitchedPlant:
    """A seeded random switched plant; loading it checks that every mode is stabilisable.

    Entries are O(1) and the state matrices are shifted right so modes are often unstable.
    """
    rng = np.random.default_rng(seed)
    modes = []
    for j in range(n_modes):
        A = rng.standard_normal((n_states, n_states)) + 0.3 * np.eye(n_states)
        B = rng.standard_normal((n_states, n_inputs))
        mode: dict[str, object] = {"name": f"m{j + 1}", "A": A.tolist(), "B": B.tolist()}
        if uncertain:
            mode["D"] = (0.2 * rng.standard_normal((n_states, 1))).tolist()
            mode["E"] = (0.2 * rng.standard_normal((1, n_states))).tolist()
        modes.append(mode)
    return plant_from_mapping({"modes": modes}, f"random-{seed}")


@pytest.fixture
def random_plant() -> RandomPlant:
    """Factory fixture: random_plant(seed, n_states, n_inputs, n_modes=2, uncertain=False)."""
    return make_random_plant
