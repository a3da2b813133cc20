"""Reading a finished run back from its folder, and the axis change of Y-up formats."""

import tomllib
import zipfile
from pathlib import Path

import numpy as np

from clothsim.core.errors import SceneError
from clothsim.io.trajectory import read_trajectory
from clothsim.sim.recording import Animation, shapes_of

AXES_Y_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
"""Z-up world to Y-up formats: (x, y, z) -> (x, z, -y), a proper rotation."""


def load_animation(run_dir: str | Path) -> Animation:
    """Read ``run_dir/trajectory.npz`` and rebuild the colliders and bodies from the scene recorded in it.

    Raises:
        SceneError: The folder holds no readable trajectory, or its scene no longer builds (e.g. a
            mesh file has moved).
    """
    from clothsim.io.scene import validate_scene
    from clothsim.io.scene_objects import bodies_from_scene, colliders_from_scene

    path = Path(run_dir) / "trajectory.npz"
    try:
        trajectory = read_trajectory(path)
    except FileNotFoundError:
        raise SceneError(f"{path}: no such file: give the folder of a finished run") from None
    except (OSError, KeyError, ValueError, EOFError, zipfile.BadZipFile) as error:
        raise SceneError(f"{path}: not a clothsim trajectory: {error}") from None
    scene = validate_scene(tomllib.loads(trajectory.scene), label=f"{path} (its scene)")
    shapes = shapes_of(colliders_from_scene(scene), [c.type for c in scene.colliders], bodies_from_scene(scene),
                       [b.type for b in scene.bodies])  # fmt: skip
    return Animation(name=scene.name, trajectory=trajectory, fps=scene.output.fps, colliders=shapes)
