"""Optional dependencies: imported where they are used, with the extra that installs them named."""

import importlib
from types import ModuleType

from clothsim.core.errors import SceneError


def require(module: str, extra: str) -> ModuleType:
    """Import ``module``, or fail with ``pip install 'clothsim[extra]'`` in the message."""
    try:
        return importlib.import_module(module)
    except ImportError:
        raise SceneError(f"{module} is not installed: pip install 'clothsim[{extra}]'") from None
