"""Hypothesis strategies for fuzzing fairsep's loaders: YAML-like values and mutated documents.

A loader is fuzzed with (a) arbitrary YAML-like values and (b) a valid document with a few of
its leaves or subtrees replaced, deleted or duplicated: (b) reaches the checks deep inside a
loader that (a) never gets past. :func:`loads_or_refuses` is the property every loader must have.
"""

from __future__ import annotations

import copy
from collections.abc import Callable
from typing import Any

from hypothesis import HealthCheck, settings
from hypothesis import strategies as st

from fairsep_common.errors import FairsepError

__all__ = ["FUZZ", "documents", "loads_or_refuses", "mutated", "values", "yaml_bytes"]

#: Bounded settings: the whole fuzz suite stays within seconds per loader.
FUZZ = settings(
    max_examples=150,
    deadline=None,
    suppress_health_check=list(HealthCheck),
    derandomize=True,
)

scalars = (
    st.none()
    | st.booleans()
    | st.integers(min_value=-3, max_value=3)
    | st.integers()
    | st.floats(allow_nan=True, allow_infinity=True)
    | st.sampled_from([0.0, -0.0, 1e308, -1e-320, 10**400])
    | st.text(max_size=12)
    | st.sampled_from(["", "nan", ".inf", "with_fairing", "without_fairing", "paper-3.1"])
)

#: Arbitrary YAML-like values (what ``yaml.safe_load`` can return, minus dates and bytes).
values: st.SearchStrategy[Any] = st.recursive(
    scalars,
    lambda children: (
        st.lists(children, max_size=4) | st.dictionaries(st.text(max_size=8), children, max_size=4)
    ),
    max_leaves=12,
)


def _paths(node: Any, prefix: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    found = [prefix]
    if isinstance(node, dict):
        for key, value in node.items():
            found += _paths(value, (*prefix, key))
    elif isinstance(node, list):
        for index, value in enumerate(node):
            found += _paths(value, (*prefix, index))
    return found


def _apply(document: Any, path: tuple[Any, ...], action: str, value: Any) -> Any:
    if not path:
        return value if action == "replace" else document
    parent = document
    for key in path[:-1]:
        parent = parent[key]
    key = path[-1]
    if action == "replace":
        parent[key] = value
    elif action == "delete":
        del parent[key]
    elif action == "duplicate" and isinstance(parent, list):
        parent.insert(key, copy.deepcopy(parent[key]))
    elif action == "wrap":
        parent[key] = [parent[key]]
    return document


@st.composite
def mutated(draw: st.DrawFn, document: Any, max_edits: int = 3) -> Any:
    """``document`` with 1..max_edits random edits (replace, delete, duplicate, wrap)."""
    result = copy.deepcopy(document)
    for _ in range(draw(st.integers(min_value=1, max_value=max_edits))):
        paths = _paths(result)
        path = draw(st.sampled_from(paths))
        action = draw(st.sampled_from(["replace", "replace", "delete", "duplicate", "wrap"]))
        result = _apply(result, path, action, draw(values))
    return result


def documents(document: Any) -> st.SearchStrategy[Any]:
    """Mutations of ``document`` and, a fifth of the time, arbitrary values."""
    return st.one_of(mutated(document), mutated(document), mutated(document), mutated(document),
                     values)  # fmt: skip


@st.composite
def yaml_bytes(draw: st.DrawFn, text: str) -> bytes:
    """The bytes of a valid YAML ``text`` with a few bytes overwritten, cut or inserted."""
    data = bytearray(text.encode("utf-8"))
    for _ in range(draw(st.integers(min_value=1, max_value=4))):
        if not data:
            break
        at = draw(st.integers(min_value=0, max_value=len(data) - 1))
        edit = draw(st.sampled_from(["overwrite", "cut", "insert", "truncate"]))
        chunk = draw(st.binary(min_size=1, max_size=8))
        if edit == "overwrite":
            data[at : at + len(chunk)] = chunk
        elif edit == "cut":
            del data[at : at + len(chunk)]
        elif edit == "insert":
            data[at:at] = chunk
        else:
            del data[at:]
    return bytes(data)


def loads_or_refuses(load: Callable[[], Any], *named: str) -> Any:
    """Run ``load``: it returns, or raises a FairsepError whose message names one of ``named``.

    Any other exception (TypeError, KeyError, RecursionError, ...) propagates and fails the
    property. Returns the loaded value, or None when refused.
    """
    try:
        return load()
    except FairsepError as error:
        message = str(error)
        assert message.strip(), f"{type(error).__name__} without a message"
        assert "\n" not in message.strip(), f"more than one line: {message}"
        if named:
            assert any(text in message for text in named), f"{named} not in: {message}"
        return None
