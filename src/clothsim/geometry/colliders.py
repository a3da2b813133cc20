"""Colliders: the objects the cloth cannot enter, as signed distances (negative inside).

Each collider is a frozen dataclass that knows its shape in its own frame (``kind`` and
``shape_params`` for ``clothsim.geometry.sdf.shape_sdf``), its pose at t = 0 (``rest_pose``), and
its ``motion``. ``pack_colliders`` flattens a scene's colliders into the arrays compiled kernels
loop over, with no Python in the loop.
"""

from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np
from numba import njit, prange

from clothsim.core.linalg import quaternion_from_matrix, rotation_between, rotation_matrix_xyz
from clothsim.core.types import FloatArray, Vec3Array
from clothsim.geometry import sdf
from clothsim.geometry.collider_features import FEATURE_WIDTH, mesh_features, shape_features
from clothsim.geometry.collider_meshes import collider_surface
from clothsim.geometry.distance_field import DistanceField
from clothsim.geometry.motion import (
    KEYFRAME_WIDTH,
    MOTION_WIDTH,
    POSE_WIDTH,
    collider_pose,
    place_vertices,
    to_local,
    to_world_direction,
)
from clothsim.geometry.proximity import mesh_signed_distance

Vec3 = tuple[float, float, float]
Z_AXIS = (0.0, 0.0, 1.0)


@dataclass(frozen=True)
class Keyframe:
    """A pose a collider passes through.

    Attributes:
        t: Time [s].
        center: Where the collider's centre is [m]; None keeps its scene position.
        rotation: Rotation about x, then y, then z [deg], applied about the centre on top of the
            collider's own orientation.
    """

    t: float
    center: Vec3 | None = None
    rotation: Vec3 = (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class Motion:
    """How a collider moves: constant velocities, or keyframes (not both).

    Attributes:
        velocity: Velocity of the centre [m/s].
        angular_velocity: Spin about the centre, world axes [rad/s].
        keyframes: Poses in increasing time; before the first and after the last the collider holds still.
    """

    velocity: Vec3 = (0.0, 0.0, 0.0)
    angular_velocity: Vec3 = (0.0, 0.0, 0.0)
    keyframes: tuple[Keyframe, ...] = ()

    def __post_init__(self) -> None:
        times = [key.t for key in self.keyframes]
        if any(b <= a for a, b in zip(times, times[1:])):
            raise ValueError("keyframe times must increase")
        if self.keyframes and (any(self.velocity) or any(self.angular_velocity)):
            raise ValueError("give keyframes or velocity/angular_velocity, not both")


@dataclass(frozen=True, kw_only=True)
class ColliderBase:
    """What every collider has.

    Attributes:
        thickness: Contact offset [m]: particles are kept at ``phi >= thickness``.
        friction: Static Coulomb coefficient [-]: contact sticks while |v_t| <= friction |dv_n|.
        kinetic_friction: Sliding Coulomb coefficient [-]; None means equal to ``friction``.
        motion: Kinematic motion; static by default.
    """

    thickness: float = 0.002
    friction: float = 0.3
    kinetic_friction: float | None = None
    motion: Motion = field(default_factory=Motion)
    kind: ClassVar[int]

    def rest_pose(self) -> tuple[FloatArray, FloatArray]:
        """Return the centre [m] (3,) and rotation matrix (3, 3) at t = 0."""
        raise NotImplementedError

    def shape_params(self) -> FloatArray:
        """Return the shape's parameters for ``shape_sdf``, shape (COLLIDER_PARAM_WIDTH,)."""
        raise NotImplementedError

    def features(self) -> FloatArray:
        """Return the shape's convex edges in its frame (``clothsim.geometry.collider_features``)."""
        return shape_features(self.kind, self.shape_params())

    def field_data(self) -> FloatArray:
        """Return the extra samples the shape reads (a distance field), flattened; empty for analytic shapes."""
        return np.zeros(0)

    def surface(self) -> tuple[np.ndarray, np.ndarray]:
        """Return a triangle mesh of the shape in its own frame: (vertices (V, 3) [m], triangles (T, 3))."""
        return collider_surface(self.kind, self.shape_params())

    def signed_distance(self, x: Vec3Array, t: float = 0.0) -> tuple[FloatArray, Vec3Array]:
        """Return ``(phi (N,) [m], normal (N, 3))`` at world points ``x`` [m] at time ``t`` [s]."""
        packed = pack_colliders((self,))
        pose = np.empty(POSE_WIDTH)
        collider_pose(t, packed.rest_pose[0], packed.motion[0], packed.keyframes, pose)
        points = np.ascontiguousarray(x, dtype=np.float64).reshape(-1, 3)
        phi, normal = np.empty(len(points)), np.empty_like(points)
        signed_distance_kernel(self.kind, packed.params[0], packed.data, pose, points, phi, normal)
        return phi, normal


def _axial_pose(center: Vec3, axis: Vec3) -> tuple[FloatArray, FloatArray]:
    """The pose of a shape built about +z: its centre, and the rotation taking +z onto ``axis``."""
    return np.asarray(center, dtype=np.float64), rotation_between(Z_AXIS, axis)


def shape_row(*values: float) -> FloatArray:
    """Return shape parameters padded to a row of ``Model.collider_params`` (colliders and bodies)."""
    out = np.zeros(sdf.COLLIDER_PARAM_WIDTH)
    out[: len(values)] = values
    return out


@dataclass(frozen=True, kw_only=True)
class ColliderPlane(ColliderBase):
    """The half-space behind a plane: ``dot(x - point, normal) < 0`` is solid."""

    point: Vec3 = (0.0, 0.0, 0.0)
    normal: Vec3 = Z_AXIS
    kind: ClassVar[int] = sdf.KIND_PLANE

    def __post_init__(self) -> None:
        if not np.linalg.norm(self.normal) > 0.0:
            raise ValueError("plane normal must be nonzero")

    def rest_pose(self):
        return np.asarray(self.point, dtype=np.float64), rotation_between(Z_AXIS, self.normal)

    def shape_params(self):
        return shape_row()


@dataclass(frozen=True, kw_only=True)
class ColliderSphere(ColliderBase):
    """A solid ball of ``radius`` [m] about ``center`` [m]."""

    center: Vec3 = (0.0, 0.0, 0.0)
    radius: float = 0.5
    kind: ClassVar[int] = sdf.KIND_SPHERE

    def rest_pose(self):
        return np.asarray(self.center, dtype=np.float64), np.eye(3)

    def shape_params(self):
        return shape_row(self.radius)


@dataclass(frozen=True, kw_only=True)
class ColliderBox(ColliderBase):
    """A solid box of full extents ``size`` [m] about ``center`` [m], turned by ``rotation`` [deg, x, y, z]."""

    center: Vec3 = (0.0, 0.0, 0.0)
    size: Vec3 = (1.0, 1.0, 1.0)
    rotation: Vec3 = (0.0, 0.0, 0.0)
    kind: ClassVar[int] = sdf.KIND_BOX

    def rest_pose(self):
        return np.asarray(self.center, dtype=np.float64), rotation_matrix_xyz(self.rotation)

    def shape_params(self):
        return shape_row(*(0.5 * np.asarray(self.size)))


@dataclass(frozen=True, kw_only=True)
class ColliderCylinder(ColliderBase):
    """A solid capped cylinder of ``radius`` and ``height`` [m] about ``center`` [m], along ``axis``."""

    center: Vec3 = (0.0, 0.0, 0.0)
    radius: float = 0.5
    height: float = 1.0
    axis: Vec3 = Z_AXIS
    kind: ClassVar[int] = sdf.KIND_CYLINDER

    def rest_pose(self):
        return _axial_pose(self.center, self.axis)

    def shape_params(self):
        return shape_row(self.radius, 0.5 * self.height)


@dataclass(frozen=True, kw_only=True)
class ColliderCapsule(ColliderBase):
    """All points within ``radius`` [m] of the segment from ``p0`` to ``p1`` [m]."""

    p0: Vec3 = (0.0, 0.0, -0.5)
    p1: Vec3 = (0.0, 0.0, 0.5)
    radius: float = 0.25
    kind: ClassVar[int] = sdf.KIND_CAPSULE

    def rest_pose(self):
        p0, p1 = np.asarray(self.p0, dtype=np.float64), np.asarray(self.p1, dtype=np.float64)
        axis = p1 - p0 if np.linalg.norm(p1 - p0) > 0.0 else np.array(Z_AXIS)
        return 0.5 * (p0 + p1), rotation_between(Z_AXIS, axis)

    def shape_params(self):
        return shape_row(self.radius, 0.5 * float(np.linalg.norm(np.subtract(self.p1, self.p0))))


@dataclass(frozen=True, kw_only=True)
class ColliderTorus(ColliderBase):
    """A solid ring: points within ``minor_radius`` of the circle of ``major_radius`` [m] about ``axis``."""

    center: Vec3 = (0.0, 0.0, 0.0)
    major_radius: float = 0.4
    minor_radius: float = 0.1
    axis: Vec3 = Z_AXIS
    kind: ClassVar[int] = sdf.KIND_TORUS

    def rest_pose(self):
        return _axial_pose(self.center, self.axis)

    def shape_params(self):
        return shape_row(self.major_radius, self.minor_radius)


@dataclass(frozen=True, kw_only=True)
class ColliderMesh(ColliderBase):
    """A triangle mesh, through a sampled distance field (signed if closed, unsigned if open).

    Attributes:
        field: The mesh's distance field in its own frame (vertices already scaled).
        vertices: The mesh's vertices in its own frame, scaled [m], shape (V, 3); for display and export.
        triangles: Its triangles, shape (T, 3).
        translate: Where the mesh frame's origin goes [m].
        rotation: Rotation of the mesh about its origin [deg, x then y then z].
    """

    field: DistanceField
    vertices: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    triangles: np.ndarray = field(default_factory=lambda: np.zeros((0, 3), dtype=np.int32))
    translate: Vec3 = (0.0, 0.0, 0.0)
    rotation: Vec3 = (0.0, 0.0, 0.0)
    kind: ClassVar[int] = sdf.KIND_MESH

    def rest_pose(self):
        return np.asarray(self.translate, dtype=np.float64), rotation_matrix_xyz(self.rotation)

    def shape_params(self):
        f = self.field
        return shape_row(0.0, *f.values.shape, *f.origin, f.spacing, float(f.signed), f.margin)

    def field_data(self):
        return f_order(self.field.values)

    def features(self):
        return mesh_features(self.vertices, self.triangles, self.field.signed)

    def surface(self) -> tuple[np.ndarray, np.ndarray]:
        return self.vertices, self.triangles


@dataclass(frozen=True)
class ColliderDeformingMesh(ColliderBase):
    """A triangle mesh whose vertices move: sampled positions over time, interpolated linearly.

    Contact is against its moving triangles (``clothsim.sim.moving_mesh_contact``), not a distance field:
    the distance kernels see it as far from everything. ``signed_distance`` is exact, triangle by triangle, for checks.

    Attributes:
        triangles: Its triangles, counter-clockwise seen from outside, shape (T, 3).
        times: Sample times [s], increasing, shape (F,).
        samples: Vertices at each sample in its own frame, scaled [m], shape (F, V, 3).
        closed: Whether every edge has two triangles: then outside is the side the normals face.
        translate: Where its frame's origin goes [m].
        rotation: Rotation of its frame about the origin [deg, x then y then z].
    """

    triangles: np.ndarray = field(default_factory=lambda: np.zeros((0, 3), dtype=np.int32))
    times: np.ndarray = field(default_factory=lambda: np.zeros(0))
    samples: np.ndarray = field(default_factory=lambda: np.zeros((0, 0, 3)))
    closed: bool = True
    translate: Vec3 = (0.0, 0.0, 0.0)
    rotation: Vec3 = (0.0, 0.0, 0.0)
    kind: ClassVar[int] = sdf.KIND_DEFORMING

    def rest_pose(self):
        return np.asarray(self.translate, dtype=np.float64), rotation_matrix_xyz(self.rotation)

    def shape_params(self):
        return np.zeros(sdf.COLLIDER_PARAM_WIDTH)

    def features(self):
        return np.zeros((0, FEATURE_WIDTH))

    def surface(self) -> tuple[np.ndarray, np.ndarray]:
        """The mesh as it is at t = 0; ``vertices_at`` follows its deformation."""
        return self.samples[0], self.triangles

    def vertices_at(self, times: FloatArray) -> FloatArray:
        """Return its vertices in its own frame [m] at each of ``times`` [s], shape (len(times), V, 3): the samples
        interpolated as contact sees them (``clothsim.geometry.motion.place_vertices``)."""
        identity = np.zeros(POSE_WIDTH)
        identity[3:12] = np.eye(3).ravel()
        samples, sample_times = np.asarray(self.samples, dtype=np.float64), np.asarray(self.times, dtype=np.float64)
        out = np.empty((len(times), samples.shape[1], 3))
        for k, t in enumerate(times):
            place_vertices(sample_times, samples, float(t), identity, out[k])
        return out

    def signed_distance(self, x: Vec3Array, t: float = 0.0) -> tuple[FloatArray, Vec3Array]:
        """Return ``(phi (N,) [m], normal (N, 3))`` at world points ``x`` [m] to the mesh as it is at ``t`` [s]: exact,
        by every triangle, negative inside a closed mesh (``clothsim.geometry.proximity.mesh_signed_distance``)."""
        packed = pack_colliders((self,))
        pose = np.empty(POSE_WIDTH)
        collider_pose(t, packed.rest_pose[0], packed.motion[0], packed.keyframes, pose)
        vertices = np.empty((self.samples.shape[1], 3))
        place_vertices(np.asarray(self.times, dtype=np.float64), np.asarray(self.samples, dtype=np.float64), t, pose,
                       vertices)  # fmt: skip
        return mesh_signed_distance(x, vertices, self.triangles, self.closed)


def f_order(values: np.ndarray) -> FloatArray:
    """Flatten (nx, ny, nz) samples so that index ``i + nx (j + ny k)`` finds sample (i, j, k)."""
    return np.asarray(values, dtype=np.float64).ravel(order="F")


COLLIDERS: dict[str, type] = {
    "plane": ColliderPlane,
    "sphere": ColliderSphere,
    "box": ColliderBox,
    "cylinder": ColliderCylinder,
    "capsule": ColliderCapsule,
    "torus": ColliderTorus,
    "mesh": ColliderMesh,
}


@dataclass(frozen=True)
class PackedColliders:
    """Colliders as flat arrays (one row each, scene order) for the kernels."""

    kind: np.ndarray  # (C,) int32
    params: FloatArray  # (C, COLLIDER_PARAM_WIDTH); a mesh's data offset is filled in
    data: FloatArray  # (D,) every mesh's distance samples, concatenated
    rest_pose: FloatArray  # (C, 12)
    motion: FloatArray  # (C, MOTION_WIDTH)
    keyframes: FloatArray  # (K, KEYFRAME_WIDTH)
    thickness: FloatArray  # (C,) [m]
    friction: FloatArray  # (C, 2) static and kinetic [-]
    feature_offset: np.ndarray  # (C + 1,) int32: collider c's features are rows feature_offset[c]:[c + 1]
    features: FloatArray  # (F, FEATURE_WIDTH) every collider's convex edges in its frame


def pack_colliders(colliders: tuple[ColliderBase, ...]) -> PackedColliders:
    """Flatten colliders into ``PackedColliders``."""
    count = len(colliders)
    params = np.zeros((count, sdf.COLLIDER_PARAM_WIDTH))
    rest_pose = np.zeros((count, 12))
    motion = np.zeros((count, MOTION_WIDTH))
    keyframes, data = [], []
    features = [collider.features() for collider in colliders]
    offset = 0
    for c, collider in enumerate(colliders):
        params[c] = collider.shape_params()
        samples = collider.field_data()
        if samples.size:
            params[c, 0] = offset
            data.append(samples)
            offset += samples.size
        center, rotation = collider.rest_pose()
        rest_pose[c, :3], rest_pose[c, 3:] = center, rotation.ravel()
        motion[c, :3], motion[c, 3:6] = collider.motion.velocity, collider.motion.angular_velocity
        motion[c, 6], motion[c, 7] = len(keyframes), len(collider.motion.keyframes)
        for key in collider.motion.keyframes:
            key_center = center if key.center is None else key.center
            keyframes.append([key.t, *key_center, *quaternion_from_matrix(rotation_matrix_xyz(key.rotation))])
    return PackedColliders(
        kind=np.array([c.kind for c in colliders], dtype=np.int32),
        params=params,
        data=np.concatenate(data) if data else np.zeros(0),
        rest_pose=rest_pose,
        motion=motion,
        keyframes=np.array(keyframes, dtype=np.float64).reshape(-1, KEYFRAME_WIDTH),
        thickness=np.array([c.thickness for c in colliders], dtype=np.float64),
        friction=np.array(
            [[c.friction, c.friction if c.kinetic_friction is None else c.kinetic_friction] for c in colliders],
            dtype=np.float64,
        ).reshape(-1, 2),
        feature_offset=np.cumsum([0] + [len(f) for f in features]).astype(np.int32),
        features=np.concatenate(features).reshape(-1, FEATURE_WIDTH) if features else np.zeros((0, FEATURE_WIDTH)),
    )


@njit(cache=True, parallel=True)
def signed_distance_kernel(kind, params, data, pose, x, phi_out, normal_out):
    """Fill ``phi_out (N,)`` [m] and world normals ``normal_out (N, 3)`` for world points ``x (N, 3)``."""
    for p in prange(x.shape[0]):
        lx, ly, lz = to_local(pose, x[p, 0], x[p, 1], x[p, 2])
        phi, nx, ny, nz = sdf.shape_sdf(kind, params, data, lx, ly, lz)
        phi_out[p] = phi
        normal_out[p, 0], normal_out[p, 1], normal_out[p, 2] = to_world_direction(pose, nx, ny, nz)
