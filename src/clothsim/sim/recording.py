"""A recorded run: the cloth's frames and the colliders' shapes and poses, as writers and pictures need it."""

from dataclasses import dataclass

import numpy as np

from clothsim.geometry.colliders import ColliderBase


@dataclass(frozen=True)
class Trajectory:
    """A finished (or partial) run.

    Attributes:
        x: Positions [m] of the initial state and after each frame, shape (frames + 1, N, 3), float32.
        t: Time of each state [s], shape (frames + 1,).
        triangles: Vertex indices, shape (T, 3), int32.
        x_rest: Rest positions [m], shape (N, 3).
        uv: Texture coordinates, shape (N, 2).
        scene: The fully resolved scene as TOML text.
        colliders_x: Each collider's centre [m] at each state, shape (frames + 1, C, 3).
        colliders_q: Each collider's orientation as a unit quaternion (w, x, y, z), shape (frames + 1, C, 4).
    """

    x: np.ndarray
    t: np.ndarray
    triangles: np.ndarray
    x_rest: np.ndarray
    uv: np.ndarray
    scene: str
    colliders_x: np.ndarray
    colliders_q: np.ndarray

    @property
    def frame_count(self) -> int:
        """Frames simulated: one less than the number of states."""
        return len(self.x) - 1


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
