"""Output formats besides trajectory.npz, keyed by the names ``output.formats`` uses.

A writer is ``write(out_dir, trajectory) -> list[Path]`` and writes every file atomically.
"""

from collections.abc import Callable
from pathlib import Path

from clothsim.io.obj import write_obj_sequence
from clothsim.io.trajectory import Trajectory

Writer = Callable[[Path, Trajectory], list[Path]]

WRITERS: dict[str, Writer] = {"obj": write_obj_sequence}
