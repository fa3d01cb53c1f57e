"""The design id covers every field the law and its certificate read; the pre-flight re-check
certifies the exact index mapping the law flies."""

from __future__ import annotations

import copy
import dataclasses
from collections.abc import Iterator
from typing import Any

import pytest

from fairsep_common.design import (
    NON_LAW_FIELDS,
    Design,
    design_from_dict,
    design_id,
    design_to_dict,
)
from fairsep_common.errors import DesignError
from fairsep_control.core.design_source import DesignSourceError, recheck
from fairsep_control.core.synthesis import paper_disk_design_request, synthesize_request


@pytest.fixture(scope="module")
def design() -> Design:
    result = synthesize_request(paper_disk_design_request())
    assert result.status == "certified", result.message
    return result


def leaves(mapping: dict[str, Any], prefix: tuple[str, ...] = ()) -> Iterator[tuple[str, ...]]:
    for key, value in mapping.items():
        if isinstance(value, dict):
            yield from leaves(value, (*prefix, key))
        else:
            yield (*prefix, key)


def perturbed(value: Any) -> Any:
    """A different value of the same type that still parses (the layout is kept)."""
    if isinstance(value, bool):
        return not value
    if isinstance(value, float):
        return value * (1.0 + 1e-12) + 1e-300 if value else 1e-3
    if isinstance(value, int):
        return value + 1
    if isinstance(value, str):
        return value + "x"
    if isinstance(value, list) and value and isinstance(value[0], float):
        return [value[0] * (1.0 + 1e-12) + 1e-300, *value[1:]]
    if isinstance(value, list):
        return list(reversed(value))
    raise AssertionError(f"no perturbation for {value!r}")


def edited(mapping: dict[str, Any], path: tuple[str, ...]) -> dict[str, Any]:
    copied = copy.deepcopy(mapping)
    node = copied
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = perturbed(node[path[-1]])
    return copied


#: Leaves whose edit is refused before the id is compared (the layout itself breaks).
LAYOUT = {("n_states",), ("n_inputs",), ("status",), ("region", "has_region")}


def test_every_law_leaf_is_covered_by_the_id(design: Design) -> None:
    """Edit any leaf outside NON_LAW_FIELDS by one ulp or one character: the id no longer fits."""
    mapping = design_to_dict(design)
    covered = [p for p in leaves(mapping) if p[0] not in NON_LAW_FIELDS and p not in LAYOUT]
    assert {p[0] for p in covered} >= {"K", "P", "W", "mode_names", "decay_rate", "u_max"}
    assert {p[0] for p in covered} >= {"region", "plant", "state_order", "theorem", "mismatch"}
    for path in covered:
        with pytest.raises(DesignError, match=r"field id \w+ does not match the contents"):
            design_from_dict(edited(mapping, path))
    for path in LAYOUT:
        with pytest.raises(DesignError):
            design_from_dict(edited(mapping, path))


def test_non_law_fields_do_not_change_the_id(design: Design) -> None:
    """The solver's report and the check results are not the law (recomputed before flight)."""
    mapping = design_to_dict(design)
    for path in leaves(mapping):
        if path[0] in NON_LAW_FIELDS - {"id"} and path != ("checks", "passed"):
            assert design_from_dict(edited(mapping, path)).id == design.id


def test_a_new_field_is_covered_by_construction(design: Design) -> None:
    """design_id hashes design_to_dict: a field added to the mapping changes the id."""
    assert set(design_to_dict(design)) - NON_LAW_FIELDS  # non-empty: something is hashed
    other = dataclasses.replace(design, formulation=design.formulation + " (edited)")
    assert design_id(other) != design_id(design)


def test_recheck_refuses_the_wrong_mode_order_even_with_a_recomputed_id(design: Design) -> None:
    swapped = dataclasses.replace(design, mode_names=tuple(reversed(design.mode_names)))
    swapped = dataclasses.replace(swapped, id=design_id(swapped))
    loaded = design_from_dict(design_to_dict(swapped))  # the hash fits: only the re-check can tell
    with pytest.raises(DesignSourceError, match="field mode_names"):
        recheck(loaded)
    assert recheck(design) is design


def test_recheck_refuses_edited_mismatch_rates_even_with_a_recomputed_id(design: Design) -> None:
    assert design.mismatch is not None
    pairs = tuple(
        dataclasses.replace(pair, growth_rate=0.5 * pair.growth_rate)
        for pair in design.mismatch.pairs
    )
    lowered = dataclasses.replace(
        design, mismatch=dataclasses.replace(design.mismatch, pairs=pairs)
    )
    lowered = dataclasses.replace(lowered, id=design_id(lowered))
    with pytest.raises(DesignSourceError, match=r"field mismatch\.growth_rates"):
        recheck(lowered)
