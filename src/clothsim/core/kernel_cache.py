"""Numba's on-disk kernel cache, keyed on every clothsim source file instead of only the caller's.

``@njit(cache=True)`` stamps a cached kernel with the source of the file that defines it. Solver
kernels inline helpers from other modules (``spring_force``, ``resolve_contact``, ``shape_sdf``), so
after an edit to a helper numba would go on loading stale machine code. ``install()`` puts three
locators in front of numba's own (honouring NUMBA_CACHE_DIR as numba does), for clothsim files only,
whose stamp hashes the sources of the layers that hold kernels: any edit there recompiles every
kernel once, and an edit to io, render, view, run or cli recompiles nothing. If a numba release renames
these internals, the default (per-file) caching stays in place.
"""

import functools
import hashlib
from pathlib import Path

from numba.core import caching

PACKAGE_DIR = Path(__file__).resolve().parent.parent
KERNEL_LAYERS = ("core", "geometry", "sim", "solvers")
"""The layers that hold kernels. A layer imports only from layers to its right (tests/test_layers.py), so a
kernel can inline code from these and from nothing else in the package."""


def sources_stamp(folder: Path, parts: tuple[str, ...] = (".",)) -> str:
    """Return a hash of the relative path and content of every ``.py`` file under ``folder / part``."""
    digest = hashlib.sha256()
    for path in sorted(path for part in parts for path in (folder / part).rglob("*.py")):
        digest.update(str(path.relative_to(folder)).encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


@functools.lru_cache(maxsize=1)
def package_stamp() -> str:
    """Return ``sources_stamp`` of the installed package's kernel layers, computed once per process."""
    return sources_stamp(PACKAGE_DIR, KERNEL_LAYERS)


def _package_wide(base: type) -> type:
    class PackageWideLocator(base):
        @classmethod
        def from_function(cls, py_func, py_file):
            if not Path(py_file).resolve().is_relative_to(PACKAGE_DIR):
                return None
            return super().from_function(py_func, py_file)

        def get_source_stamp(self):
            return package_stamp()

    PackageWideLocator.__name__ = f"PackageWide{base.__name__.lstrip('_')}"
    return PackageWideLocator


def _numba_internal(name: str):
    """Return numba's caching class ``name`` (older releases prefix it with an underscore) or None."""
    return getattr(caching, name, None) or getattr(caching, f"_{name}", None)


def install() -> None:
    """Put the package-wide locators first in numba's list (once).

    The stamp is taken now, at ``import clothsim``, next to when the kernels' modules are read: taken
    at the first compilation instead, sources edited while a process ran would stamp the old code
    with the new sources' hash, and later processes would load that stale code (seen during
    development with a long test run open).
    """
    package_stamp()
    impl = _numba_internal("CacheImpl")
    names = ("UserProvidedCacheLocator", "InTreeCacheLocator", "UserWideCacheLocator")  # numba's order
    bases = [_numba_internal(name) for name in names]
    if impl is None or None in bases or getattr(impl, "_clothsim_installed", False):
        return
    impl._locator_classes = [_package_wide(base) for base in bases] + list(impl._locator_classes)
    impl._clothsim_installed = True
