"""numba's disk cache keyed on every source a compiled module inlines, not only its own file.

numba keys the cache of a ``cache=True`` function on the content of the file that defines it.
A function that inlines or calls code compiled from other files (the batch kernel compiles
fairsep_common's law, trim interpolation and settling rule, and the compiled plant) would load a
stale cache after those files change: :func:`key_cache_on` makes the cache of one module's
functions stale whenever any of the named sources changes too (its stamp is the pair of numba's
own stamp and a SHA-256 over the sources), wherever numba keeps the cache (``NUMBA_CACHE_DIR``,
the module's ``__pycache__`` or the user-wide directory, in numba's order).
"""

from __future__ import annotations

import hashlib
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from numba.core import caching

__all__ = ["key_cache_on", "sources_digest"]


def sources_digest(paths: Sequence[str | os.PathLike[str]]) -> str:
    """SHA-256 (hex) over the bytes of ``paths``, in order."""
    digest = hashlib.sha256()
    for path in paths:
        content = Path(path).read_bytes()
        digest.update(len(content).to_bytes(8, "little"))
        digest.update(content)
    return digest.hexdigest()


def key_cache_on(module_file: str | os.PathLike[str], sources: Sequence[Any]) -> None:
    """Make the disk cache of ``module_file``'s functions depend on ``sources`` as well.

    Call it in the module before its ``numba.njit(cache=True)`` decorations (the locator is
    chosen when a function is decorated). Functions of other files are not affected.

    Args:
        module_file: the module whose cached functions compile the sources (its ``__file__``).
        sources: the files (paths, or modules with a ``__file__``) whose code they compile.
    """
    target = os.path.abspath(module_file)
    paths = tuple(
        os.path.abspath(source.__file__ if hasattr(source, "__file__") else source)
        for source in sources
    )

    def keyed(base: Any) -> Any:
        class Keyed(base):  # type: ignore[misc]
            """numba's locator of ``base`` for ``target``, with the sources in its stamp."""

            @classmethod
            def from_function(cls, py_func: Any, py_file: str) -> Any:
                if os.path.abspath(py_file) != target:
                    return None
                return super().from_function(py_func, py_file)

            def get_source_stamp(self) -> Any:
                return (super().get_source_stamp(), sources_digest(paths))

        Keyed.__name__ = Keyed.__qualname__ = f"SourceKeyed{base.__name__}"
        return Keyed

    bases = (
        caching.UserProvidedCacheLocator,
        caching.InTreeCacheLocator,
        caching.UserWideCacheLocator,
    )
    locators: list[Any] = caching.CacheImpl._locator_classes  # numba's registry (internal)
    locators[:0] = [keyed(base) for base in bases]
