"""A finished run as exporters and previews see it: the cloth's frames and the colliders' shapes and poses."""

import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from clothsim.core.errors import SceneError
from clothsim.geometry.colliders import ColliderBase
from clothsim.io.trajectory import Trajectory, read_trajectory

AXES_Y_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
"""Z-up world to Y-up formats: (x, y, z) -> (x, z, -y), a proper rotation."""


@dataclass(frozen=True)
class ColliderShape:
    """One collider's surface in its own frame; its pose per frame is in the trajectory.

    Attributes:
        name: A name unique in the run, e.g. ``sphere_0``.
        vertices: Surface vertices in the collider's frame [m], shape (V, 3).
        triangles: Counter-clockwise seen from outside, shape (T, 3), int32.
        index: Column of ``colliders_x`` and ``colliders_q`` in the trajectory.
    """

    name: str
    vertices: np.ndarray
    triangles: np.ndarray
    index: int


@dataclass(frozen=True)
class Animation:
    """Everything an exporter or a preview needs.

    Attributes:
        name: The scene's name.
        trajectory: The cloth's frames and the colliders' poses.
        fps: Frames per second [1/s].
        colliders: The colliders' surfaces, scene order.
    """

    name: str
    trajectory: Trajectory
    fps: float
    colliders: tuple[ColliderShape, ...]

    @property
    def is_static(self) -> list[bool]:
        """Per collider: True when it never moves during the run."""
        t = self.trajectory
        return [
            bool(
                np.ptp(t.colliders_x[:, c.index], axis=0).max(initial=0.0) == 0.0
                and np.ptp(t.colliders_q[:, c.index], axis=0).max(initial=0.0) == 0.0
            )
            for c in self.colliders
        ]

    def collider_world(self, shape: ColliderShape, frame: int) -> np.ndarray:
        """Return the collider's vertices in the world at ``frame`` [m], shape (V, 3)."""
        from scipy.spatial.transform import Rotation

        w, x, y, z = self.trajectory.colliders_q[frame, shape.index]
        rotation = Rotation.from_quat([x, y, z, w]).as_matrix()
        return shape.vertices @ rotation.T + self.trajectory.colliders_x[frame, shape.index]


def shapes_of(colliders: tuple[ColliderBase, ...], kinds: list[str]) -> tuple[ColliderShape, ...]:
    """Return the surfaces of a scene's colliders, named ``<type>_<k>``."""
    shapes = []
    for k, (collider, kind) in enumerate(zip(colliders, kinds)):
        vertices, triangles = collider.surface()
        shapes.append(ColliderShape(name=f"{kind}_{k}", vertices=np.asarray(vertices, float),
                                    triangles=np.asarray(triangles, np.int32), index=k))  # fmt: skip
    return tuple(shapes)


def load_animation(run_dir: str | Path) -> Animation:
    """Read ``run_dir/trajectory.npz`` and rebuild the colliders from the scene recorded in it.

    Raises:
        SceneError: The folder holds no readable trajectory, or its scene no longer builds (e.g. a
            mesh file has moved).
    """
    from clothsim.io.scene import validate_scene
    from clothsim.io.scene_objects import colliders_from_scene

    path = Path(run_dir) / "trajectory.npz"
    try:
        trajectory = read_trajectory(path)
    except FileNotFoundError:
        raise SceneError(f"{path}: no such file: give the folder of a finished run") from None
    except (OSError, KeyError, ValueError) as error:
        raise SceneError(f"{path}: not a clothsim trajectory: {error}") from None
    scene = validate_scene(tomllib.loads(trajectory.scene), label=f"{path} (its scene)")
    colliders = colliders_from_scene(scene)
    return Animation(name=scene.name, trajectory=trajectory, fps=scene.output.fps,
                     colliders=shapes_of(colliders, [c.type for c in scene.colliders]))  # fmt: skip
