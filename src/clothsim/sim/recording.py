"""A recorded run: the cloth's frames and the colliders' shapes and poses, as writers and pictures need it."""

from dataclasses import dataclass

import numpy as np

from clothsim.geometry.colliders import ColliderBase, ColliderDeformingMesh
from clothsim.geometry.weld import Weld, weld
from clothsim.sim.bodies import BodyBase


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
        bodies_x: Each rigid body's centre of mass [m] at each state, shape (frames + 1, B, 3).
        bodies_q: Each rigid body's orientation (w, x, y, z), shape (frames + 1, B, 4).
        vertex_class: Each particle's least stitched particle, itself included (``Model.vertex_class``), shape (N,);
            exports weld each such set into one vertex. None: nothing is stitched.
    """

    x: np.ndarray
    t: np.ndarray
    triangles: np.ndarray
    x_rest: np.ndarray
    uv: np.ndarray
    scene: str
    colliders_x: np.ndarray
    colliders_q: np.ndarray
    bodies_x: np.ndarray
    bodies_q: np.ndarray
    vertex_class: np.ndarray | None = None

    @property
    def welded(self) -> Weld:
        """The cloth as exports write it: stitched particles merged (``clothsim.geometry.weld``)."""
        classes = np.arange(len(self.x_rest)) if self.vertex_class is None else self.vertex_class
        return weld(self.triangles, classes)

    @property
    def frame_count(self) -> int:
        """Frames simulated: one less than the number of states."""
        return len(self.x) - 1


@dataclass(frozen=True)
class ColliderShape:
    """One collider's or rigid body's surface in its own frame; its pose per frame is in the trajectory.

    Attributes:
        name: A name unique in the run, e.g. ``sphere_0`` or ``body_sphere_0``.
        vertices: Surface vertices in the shape's frame [m], shape (V, 3).
        triangles: Counter-clockwise seen from outside, shape (T, 3), int32.
        index: Column of ``colliders_x`` and ``colliders_q`` (or of ``bodies_x`` and ``bodies_q``) in the trajectory.
        body: Whether the shape is a rigid body.
        frames: A deforming mesh's vertices in its frame [m] at each state of the trajectory, shape (frames + 1, V, 3);
            None for a rigid shape, whose vertices are ``vertices`` throughout.
    """

    name: str
    vertices: np.ndarray
    triangles: np.ndarray
    index: int
    body: bool = False
    frames: np.ndarray | None = None


@dataclass(frozen=True)
class Animation:
    """Everything an exporter or a preview needs.

    Attributes:
        name: The scene's name.
        trajectory: The cloth's frames and the colliders' poses.
        fps: Frames per second [1/s].
        colliders: The colliders' surfaces, scene order, then the rigid bodies'.
    """

    name: str
    trajectory: Trajectory
    fps: float
    colliders: tuple[ColliderShape, ...]

    def shape_x(self, shape: ColliderShape) -> np.ndarray:
        """Return the shape's centre [m] at every state, shape (frames + 1, 3)."""
        return (self.trajectory.bodies_x if shape.body else self.trajectory.colliders_x)[:, shape.index]

    def shape_q(self, shape: ColliderShape) -> np.ndarray:
        """Return the shape's orientation (w, x, y, z) at every state, shape (frames + 1, 4)."""
        return (self.trajectory.bodies_q if shape.body else self.trajectory.colliders_q)[:, shape.index]

    @property
    def is_static(self) -> list[bool]:
        """Per shape: True when it neither moves nor deforms during the run."""
        return [
            bool(
                np.ptp(self.shape_x(c), axis=0).max(initial=0.0) == 0.0
                and np.ptp(self.shape_q(c), axis=0).max(initial=0.0) == 0.0
                and not self.is_deforming(c)
            )
            for c in self.colliders
        ]

    @staticmethod
    def is_deforming(shape: ColliderShape) -> bool:
        """Whether the shape's vertices move in its own frame during the run."""
        return shape.frames is not None and bool(np.ptp(shape.frames, axis=0).max(initial=0.0) > 0.0)

    def shape_vertices(self, shape: ColliderShape, frame: int) -> np.ndarray:
        """Return the shape's vertices in its own frame at ``frame`` [m], shape (V, 3)."""
        return shape.vertices if shape.frames is None else shape.frames[frame]

    def collider_world(self, shape: ColliderShape, frame: int) -> np.ndarray:
        """Return the shape's vertices in the world at ``frame`` [m], shape (V, 3)."""
        from scipy.spatial.transform import Rotation

        w, x, y, z = self.shape_q(shape)[frame]
        rotation = Rotation.from_quat([x, y, z, w]).as_matrix()
        return self.shape_vertices(shape, frame) @ rotation.T + self.shape_x(shape)[frame]


def shapes_of(
    colliders: tuple[ColliderBase, ...],
    kinds: list[str],
    bodies: tuple[BodyBase, ...] = (),
    body_kinds: list[str] = (),
    *,
    times: np.ndarray | None = None,
) -> tuple[ColliderShape, ...]:
    """Return the surfaces of a scene's colliders, named ``<type>_<k>``, then of its bodies, ``body_<type>_<k>``; a
    deforming mesh's with its vertices at each of the trajectory's ``times`` [s]."""
    shapes = []
    for k, (collider, kind) in enumerate(zip(colliders, kinds)):
        vertices, triangles = collider.surface()
        deforming = isinstance(collider, ColliderDeformingMesh)
        frames = collider.vertices_at(np.zeros(1) if times is None else times) if deforming else None
        shapes.append(ColliderShape(name=f"{kind}_{k}", vertices=np.asarray(vertices, float),
                                    triangles=np.asarray(triangles, np.int32), index=k, frames=frames))  # fmt: skip
    for k, (body, kind) in enumerate(zip(bodies, body_kinds)):
        vertices, triangles = body.surface()
        shapes.append(ColliderShape(name=f"body_{kind}_{k}", vertices=np.asarray(vertices, float),
                                    triangles=np.asarray(triangles, np.int32), index=k, body=True))  # fmt: skip
    return tuple(shapes)
