"""Model: everything that stays fixed during a run, built once by ``build_model``."""

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from clothsim.core.types import FloatArray, IndexArray, Vec3Array, frozen
from clothsim.geometry.colliders import ColliderBase, pack_colliders
from clothsim.geometry.mesh import TriangleMesh
from clothsim.geometry.stencil import Springs
from clothsim.sim.forces import Force, pack_forces


@dataclass(frozen=True)
class Model:
    """A cloth and its world, with read-only arrays.

    Attributes:
        x_rest: Rest positions [m], shape (particle_count, 3).
        mass: Particle masses [kg], shape (particle_count,).
        inv_mass: Inverse masses [1/kg], 0 for pinned particles, shape (particle_count,).
        triangles: Vertex indices, counter-clockwise from the front, shape (triangle_count, 3), int32.
        uv: Texture coordinates, shape (particle_count, 2).
        springs: Particle pairs (p, q), p < q, shape (spring_count, 2), int32.
        rest_length: Spring rest lengths [m], shape (spring_count,).
        stiffness: Spring constants [N/m], shape (spring_count,).
        spring_class: ``SpringClass`` of each spring, shape (spring_count,), int8.
        neighbour_offset: CSR row starts: the springs of particle p are entries
            ``neighbour_offset[p]:neighbour_offset[p + 1]``, shape (particle_count + 1,), int32.
        neighbour: The particle at the other end of each CSR entry, shape (2 spring_count,), int32.
        neighbour_spring: The spring of each CSR entry, shape (2 spring_count,), int32.
        neighbour_rest_length: ``rest_length`` in CSR order [m], shape (2 spring_count,): kernels read
            it in sequence instead of through ``neighbour_spring``.
        neighbour_stiffness: ``stiffness`` in CSR order [N/m], shape (2 spring_count,).
        vertex_triangle_offset: CSR row starts of each particle's incident triangles, shape (particle_count + 1,).
        vertex_triangle: The incident triangles, shape (3 triangle_count,), int32.
        gravity: Gravitational acceleration [m/s^2], shape (3,).
        damping: Mass-proportional air damping coefficient [1/s].
        colliders: The colliders in scene order.
        collider_kind: Shape kind of each collider (``clothsim.geometry.sdf``), shape (collider_count,), int32.
        collider_params: Shape parameters in the collider's frame, shape (collider_count, COLLIDER_PARAM_WIDTH).
        collider_data: Distance-field samples of mesh colliders, concatenated, shape (D,).
        collider_rest_pose: Pose at t = 0: centre [m] and rotation, shape (collider_count, 12).
        collider_motion: Velocities and keyframe rows, shape (collider_count, MOTION_WIDTH).
        collider_keyframes: Keyframes of every collider, shape (K, KEYFRAME_WIDTH).
        collider_thickness: Contact offsets [m], shape (collider_count,).
        collider_friction: Static and kinetic Coulomb coefficients [-], shape (collider_count, 2).
        forces: The external forces.
        force_kind: Kind of each force (``clothsim.sim.forces``), shape (force_count,), int32.
        force_params: Packed parameters, shape (force_count, FORCE_PARAM_WIDTH).
        force_gusts: Gust modes of every wind, shape (G, GUST_WIDTH).
        grid_resolution: ``(nx, ny)`` when the cloth is a grid, else None.
    """

    x_rest: Vec3Array
    mass: FloatArray
    inv_mass: FloatArray
    triangles: IndexArray
    uv: FloatArray
    springs: IndexArray
    rest_length: FloatArray
    stiffness: FloatArray
    spring_class: np.ndarray
    neighbour_offset: IndexArray
    neighbour: IndexArray
    neighbour_spring: IndexArray
    neighbour_rest_length: FloatArray
    neighbour_stiffness: FloatArray
    vertex_triangle_offset: IndexArray
    vertex_triangle: IndexArray
    gravity: FloatArray
    damping: float
    colliders: tuple[ColliderBase, ...]
    collider_kind: IndexArray
    collider_params: FloatArray
    collider_data: FloatArray
    collider_rest_pose: FloatArray
    collider_motion: FloatArray
    collider_keyframes: FloatArray
    collider_thickness: FloatArray
    collider_friction: FloatArray
    forces: tuple[Force, ...]
    force_kind: IndexArray
    force_params: FloatArray
    force_gusts: FloatArray
    grid_resolution: tuple[int, int] | None

    @property
    def particle_count(self) -> int:
        return len(self.x_rest)

    @property
    def spring_count(self) -> int:
        return len(self.springs)

    @property
    def triangle_count(self) -> int:
        return len(self.triangles)

    @property
    def pinned(self) -> IndexArray:
        """Indices of the pinned particles."""
        return np.flatnonzero(self.inv_mass == 0.0).astype(np.int32)


def build_model(
    mesh: TriangleMesh,
    springs: Springs,
    *,
    stiffness: npt.ArrayLike,
    mass: npt.ArrayLike,
    pinned: npt.ArrayLike = (),
    gravity: npt.ArrayLike = (0.0, 0.0, -9.81),
    damping: float = 0.0,
    colliders: tuple[ColliderBase, ...] = (),
    forces: tuple[Force, ...] = (),
) -> Model:
    """Validate the inputs once and freeze them into a Model.

    Args:
        mesh: The cloth's rest geometry.
        springs: The spring network on the mesh's vertices.
        stiffness: Spring constants [N/m], one per spring or one for all.
        mass: Particle masses [kg], one per particle or one for all; each > 0.
        pinned: Indices of particles that never move (inverse mass 0).
        gravity: Gravitational acceleration [m/s^2].
        damping: Mass-proportional air damping [1/s], >= 0.
        colliders: Colliders in the order contacts are resolved.
        forces: External forces (wind, drag).

    Raises:
        ValueError: An input is out of range or not finite.
    """
    count = mesh.vertex_count
    mass_all = np.broadcast_to(np.asarray(mass, dtype=np.float64), (count,))
    stiffness_all = np.broadcast_to(np.asarray(stiffness, dtype=np.float64), (springs.spring_count,))
    pinned_idx = np.asarray(pinned, dtype=np.int64).ravel()
    gravity_vec = np.asarray(gravity, dtype=np.float64).reshape(3)

    if not np.all(np.isfinite(mesh.x)):
        raise ValueError("particle positions must be finite")
    if not np.all(np.isfinite(mass_all) & (mass_all > 0.0)):
        raise ValueError("particle masses must be finite and > 0 [kg]")
    if not np.all(np.isfinite(stiffness_all) & (stiffness_all >= 0.0)):
        raise ValueError("spring stiffness must be finite and >= 0 [N/m]")
    if not np.all(np.isfinite(gravity_vec)):
        raise ValueError("gravity must be finite [m/s^2]")
    if not (np.isfinite(damping) and damping >= 0.0):
        raise ValueError("damping must be finite and >= 0 [1/s]")
    if springs.spring_count and (springs.pairs.min() < 0 or springs.pairs.max() >= count):
        raise ValueError("spring indices must lie in 0..particle_count-1")
    if np.any(springs.rest_length <= 0.0):
        raise ValueError("spring rest lengths must be > 0 [m]: two particles share a rest position")
    if pinned_idx.size and (pinned_idx.min() < 0 or pinned_idx.max() >= count):
        raise ValueError("pinned indices must lie in 0..particle_count-1")

    inv_mass = 1.0 / mass_all
    inv_mass[pinned_idx] = 0.0
    offset, neighbour, neighbour_spring = _neighbour_csr(springs.pairs, count)
    triangle_offset, triangle_of_vertex = _vertex_triangle_csr(mesh.triangles, count)
    packed = pack_colliders(tuple(colliders))
    force_kind, force_params, force_gusts = pack_forces(tuple(forces))
    return Model(
        x_rest=mesh.x,
        mass=frozen(mass_all, np.float64),
        inv_mass=frozen(inv_mass, np.float64),
        triangles=mesh.triangles,
        uv=mesh.uv,
        springs=frozen(springs.pairs, np.int32).reshape(-1, 2),
        rest_length=frozen(springs.rest_length, np.float64),
        stiffness=frozen(stiffness_all, np.float64),
        spring_class=frozen(springs.spring_class, np.int8),
        neighbour_offset=frozen(offset, np.int32),
        neighbour=frozen(neighbour, np.int32),
        neighbour_spring=frozen(neighbour_spring, np.int32),
        neighbour_rest_length=frozen(springs.rest_length[neighbour_spring], np.float64),
        neighbour_stiffness=frozen(stiffness_all[neighbour_spring], np.float64),
        vertex_triangle_offset=frozen(triangle_offset, np.int32),
        vertex_triangle=frozen(triangle_of_vertex, np.int32),
        gravity=frozen(gravity_vec, np.float64),
        damping=float(damping),
        colliders=tuple(colliders),
        collider_kind=frozen(packed.kind, np.int32),
        collider_params=frozen(packed.params, np.float64),
        collider_data=frozen(packed.data, np.float64),
        collider_rest_pose=frozen(packed.rest_pose, np.float64),
        collider_motion=frozen(packed.motion, np.float64),
        collider_keyframes=frozen(packed.keyframes, np.float64),
        collider_thickness=frozen(packed.thickness, np.float64),
        collider_friction=frozen(packed.friction, np.float64),
        forces=tuple(forces),
        force_kind=frozen(force_kind, np.int32),
        force_params=frozen(force_params, np.float64),
        force_gusts=frozen(force_gusts, np.float64),
        grid_resolution=mesh.grid_resolution,
    )


def _vertex_triangle_csr(triangles: IndexArray, count: int) -> tuple[IndexArray, IndexArray]:
    """Return (offset, triangle): the triangles around each vertex, for per-vertex gathers."""
    corners = triangles.ravel()
    order = np.argsort(corners, kind="stable")
    offset = np.zeros(count + 1, dtype=np.int64)
    np.cumsum(np.bincount(corners, minlength=count), out=offset[1:])
    return offset, (order // 3)


def _neighbour_csr(pairs: IndexArray, count: int) -> tuple[IndexArray, IndexArray, IndexArray]:
    """Return (offset, neighbour, spring): each particle's springs, so kernels gather without atomics."""
    spring = np.arange(len(pairs))
    ends = np.concatenate([pairs[:, 0], pairs[:, 1]])
    others = np.concatenate([pairs[:, 1], pairs[:, 0]])
    order = np.lexsort((others, ends))  # stable: neighbours in ascending order within each particle
    offset = np.zeros(count + 1, dtype=np.int64)
    np.cumsum(np.bincount(ends, minlength=count), out=offset[1:])
    return offset, others[order], np.concatenate([spring, spring])[order]
