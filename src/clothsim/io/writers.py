"""Export formats, keyed by the names ``output.formats`` and ``clothsim export --format`` use.

A writer is ``write(out_dir, animation) -> list[Path]``: it writes every file atomically and returns
their paths. Formats whose library is an optional extra import it inside the writer and name the
extra when it is missing.
"""

import importlib.util
from collections.abc import Callable
from pathlib import Path

from clothsim.io.alembic import write_alembic
from clothsim.io.gltf import write_glb
from clothsim.io.obj import write_obj_sequence
from clothsim.io.pointcache import write_mdd, write_pc2
from clothsim.io.usd import write_usd
from clothsim.sim.recording import Animation

Writer = Callable[[Path, Animation], list[Path]]

WRITERS: dict[str, Writer] = {
    "obj": write_obj_sequence,
    "usd": lambda out, animation: write_usd(out, animation, suffix=".usdc"),
    "usda": lambda out, animation: write_usd(out, animation, suffix=".usda"),
    "usdz": lambda out, animation: write_usd(out, animation, suffix=".usdz"),
    "glb": write_glb,
    "abc": write_alembic,
    "pc2": write_pc2,
    "mdd": write_mdd,
}

LIBRARIES: dict[str, tuple[str, str]] = {
    "usd": ("pxr", "export"), "usda": ("pxr", "export"), "usdz": ("pxr", "export"),
    "glb": ("pygltflib", "export"), "abc": ("alembic3d", "alembic"),
}  # fmt: skip
"""The optional library each export format needs, and the extra that installs it."""


def missing_library(name: str) -> str | None:
    """Why export format ``name`` cannot be written here (its library and extra), or None when it can."""
    module, extra = LIBRARIES.get(name, (None, None))
    if module is None or importlib.util.find_spec(module) is not None:
        return None
    return f"{module} is not installed: pip install 'clothsim[{extra}]'"
