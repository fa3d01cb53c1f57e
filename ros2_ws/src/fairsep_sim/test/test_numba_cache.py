"""numba's disk cache of a module is stale once a source it compiles changes (key_cache_on)."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path
from typing import Any, cast

import pytest

from fairsep_sim.core import batch_kernel, numba_cache

# Each call compiles in a fresh interpreter (numba's cache is per process).
pytestmark = pytest.mark.timeout(600)

_RUN = textwrap.dedent(
    """
    import sys
    sys.path.insert(0, {directory!r})
    from fairsep_sim.core.numba_cache import key_cache_on
    import law
    key_cache_on({module!r}, [law])
    import kernel
    stats = kernel.flown.stats
    print(kernel.flown(2.0), sum(stats.cache_hits.values()), sum(stats.cache_misses.values()))
    """
)


def _fly(directory: Path, cache: Path) -> tuple[float, int, int]:
    """(flown(2), cache hits, cache misses) of kernel.py in a fresh interpreter."""
    code = _RUN.format(directory=str(directory), module=str(directory / "kernel.py"))
    out = subprocess.run(
        [sys.executable, "-c", code],
        check=True,
        capture_output=True,
        text=True,
        env={**os.environ, "NUMBA_CACHE_DIR": str(cache)},
    ).stdout.split()
    return float(out[0]), int(out[1]), int(out[2])


def test_an_edit_of_a_compiled_source_recompiles_the_cached_caller(tmp_path: Path) -> None:
    (tmp_path / "law.py").write_text("def gain(x):\n    return 3.0 * x\n")
    (tmp_path / "kernel.py").write_text(
        "import numba\nimport law\n"
        "_gain = numba.njit(inline='always')(law.gain)\n"
        "@numba.njit(cache=True)\ndef flown(x):\n    return _gain(x) + 1.0\n"
    )
    cache = tmp_path / "cache"
    assert _fly(tmp_path, cache) == (7.0, 0, 1)  # compiled and saved
    assert _fly(tmp_path, cache) == (7.0, 1, 0)  # loaded from the disk cache
    (tmp_path / "law.py").write_text("def gain(x):\n    return 5.0 * x\n")
    assert _fly(tmp_path, cache) == (11.0, 0, 1)  # the law changed: recompiled, not stale


def test_the_batch_kernel_is_keyed_on_the_law_and_the_plant() -> None:
    from numba.core.caching import FunctionCache  # noqa: PLC0415

    from fairsep_common import control_law  # noqa: PLC0415
    from fairsep_sim.core import compiled_plant  # noqa: PLC0415

    py_func = cast(Any, batch_kernel._fly_batch).py_func
    locator = FunctionCache(py_func)._impl.locator  # type: ignore[no-untyped-call]
    stamp = locator.get_source_stamp()
    assert type(locator).__name__.startswith("SourceKeyed")
    sources = [control_law.__file__, compiled_plant.__file__]
    assert all(Path(source).is_file() for source in sources)
    assert isinstance(stamp, tuple) and len(stamp[1]) == 64
    assert numba_cache.sources_digest(sources) != numba_cache.sources_digest(sources[:1])
