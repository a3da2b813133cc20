"""clothsim: particle-and-spring cloth simulation in SI units.

The public library surface: build a model, pick a solver, iterate ``simulate``.
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("clothsim")
except PackageNotFoundError:  # running from a source tree without installing
    __version__ = "0.0.0"

from clothsim.core import kernel_cache

kernel_cache.install()  # before any kernel module is imported

__all__ = ["__version__"]
