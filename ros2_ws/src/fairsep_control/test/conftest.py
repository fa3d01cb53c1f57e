"""Fixtures of the control-core tests: seeded random stabilisable plants, shipped designs."""

from __future__ import annotations

import contextlib
import functools
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np
import pytest

from fairsep_common.plant import SwitchedPlant, plant_from_mapping

if TYPE_CHECKING:
    from fairsep_control.core.envelope_synthesis import EnvelopeDesign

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


@pytest.fixture(scope="session")
def envelope_design() -> Callable[[str], EnvelopeDesign]:
    """envelope_design(name): a shipped envelope-robust design, synthesised once per session
    (each takes seconds: hundreds of vertex LMIs and the margins at every vertex).

    The synthesis runs inside the design source's ``synthesise_named_design``, so a certified
    design also lands in the design cache, where later tests that need only the design (the
    fairsep_montecarlo envelope tests) read it instead of solving it again.
    """

    # Lazy: cvxpy only for the tests that synthesise.
    from fairsep_control.core import envelope_synthesis  # noqa: PLC0415
    from fairsep_control.core.design_source import (  # noqa: PLC0415
        DesignSourceError,
        synthesise_named_design,
    )
    from fairsep_control.core.requests import (  # noqa: PLC0415
        EnvelopeDesignRequest,
        load_named_request,
    )

    synthesize_envelope = envelope_synthesis.synthesize_envelope

    @functools.cache
    def synthesise(name: str) -> EnvelopeDesign:
        request = load_named_request(name)
        assert isinstance(request, EnvelopeDesignRequest)
        made: list[EnvelopeDesign] = []

        def kept(asked: EnvelopeDesignRequest) -> EnvelopeDesign:
            made.append(synthesize_envelope(asked))
            return made[-1]

        with pytest.MonkeyPatch.context() as patch:
            patch.setattr(envelope_synthesis, "synthesize_envelope", kept)
            with contextlib.suppress(DesignSourceError):  # uncertified: the tests say so
                synthesise_named_design(name)
        # A cache hit gives only the design: the tests need the whole synthesis.
        return made[-1] if made else synthesize_envelope(request)

    return synthesise
