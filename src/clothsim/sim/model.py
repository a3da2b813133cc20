"""Model: everything that stays fixed during a run, built once by ``build_model``."""

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from clothsim.core.types import FloatArray, IndexArray, Vec3Array, frozen
from clothsim.geometry.colliders import ColliderBase, pack_colliders
from clothsim.geometry.material_frame import material_coordinates, rest_shape_matrices
from clothsim.geometry.mesh import TriangleMesh, lumped_vertex_area
from clothsim.geometry.sdf import COLLIDER_PARAM_WIDTH
from clothsim.geometry.stencil import Springs
from clothsim.geometry.topology import colour_groups, edge_quads, feature_owners
from clothsim.sim.bending import fibre_elements, hinge_angle_to_warp, hinge_weights
from clothsim.sim.bodies import BODY_STATE_WIDTH, BodyBase
from clothsim.sim.forces import Force, pack_forces
from clothsim.sim.handles import Handle
from clothsim.sim.material import Material

# A stitch is this many times stiffer than the cloth's stiffest in-plane term: under a tension T [N/m] across a
# seam of stitch spacing h the solve leaves it open by T h / k, a tenth of what one edge of cloth stretches
STITCH_STIFFNESS_RATIO = 10.0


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
        material: The cloth's SI material, or None for a bare spring network.
        membrane_dm_inv: Inverse rest edge matrix of each triangle in its material frame (warp first)
            [1/m], shape (triangle_count, 2, 2); empty without a continuum membrane (``clothsim.sim.membrane``).
        membrane_area: Rest area of each triangle [m^2], shape (triangle_count,) or (0,).
        membrane_matrix: Voigt membrane stiffness C on (G11, G22, 2 G12) [N/m], shape (3, 3).
        bend_element: Bending elements of up to four particles: fibres and twists on a grid, hinges
            (v0, v1, v2, v3 across edge v0-v1) on other meshes, shape (bend_count, 4), int32; empty
            without continuum bending (``clothsim.sim.bending``).
        bend_weight: The element weights K [-], shape (bend_count, 4).
        bend_stiffness: The element constants k of ``k |sum K_i x_i|^2 / 2`` [N/m], shape (bend_count,).
        vertex_bend_offset: CSR row starts of each particle's bending elements, shape (particle_count + 1,).
        vertex_bend: The bending elements of each particle, each once, int32.
        spring_colours, triangle_colours, bend_colours: ``(order, offsets)`` graph colourings: the
            elements ``order[offsets[c]:offsets[c + 1]]`` share no particle, so Gauss-Seidel solvers
            update them concurrently (``clothsim.geometry.topology.colour_groups``).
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
        collider_feature_offset: Collider c's convex edges are rows ``[offset[c], offset[c + 1])`` of
            ``collider_features``, shape (collider_count + 1,), int32.
        collider_features: Every collider's convex edges in its frame (``clothsim.geometry.collider_features``),
            shape (F, FEATURE_WIDTH) [m].
        forces: The external forces.
        force_kind: Kind of each force (``clothsim.sim.forces``), shape (force_count,), int32.
        force_params: Packed parameters, shape (force_count, FORCE_PARAM_WIDTH).
        force_gusts: Gust modes of every wind, shape (G, GUST_WIDTH).
        grid_resolution: ``(nx, ny)`` when the cloth is a grid, else None.
        edges: Every mesh edge once, (a, b) with a < b, shape (E, 2), int32.
        triangle_edges: The edge from corner c to corner c + 1 of each triangle, shape (T, 3), int32.
        vertex_owner, edge_owner: The triangle through which each vertex and edge takes part in
            self-collision pairs, shapes (particle_count,) and (E,), int32 (``feature_owners``).
        edge_neighbour_offset, edge_neighbour: CSR of the vertices joined to each vertex by a mesh edge.
        stitches: Particle pairs pulled together and held (``clothsim.sim.stitches``), shape (S, 2), int32.
        stitch_gap: Their distances at rest [m], shape (S,).
        stitch_sewing: The time over which each is pulled closed [s], shape (S,).
        stitch_stiffness: Spring constant of a stitch inside implicit solves [N/m]: ``STITCH_STIFFNESS_RATIO``
            times the cloth's stiffest in-plane term (a spring's constant, or the membrane's largest modulus).
        vertex_class: The least particle stitched to each particle, itself included, shape (particle_count,), int32:
            self-collision takes stitched particles for one vertex.
        mean_edge_length: Mean rest edge length [m].
        self_collision: Whether the cloth is kept from passing through itself (``clothsim.sim.self_collision``).
        thickness: The cloth's thickness [m]: layers are kept this far apart, bodies half of it.
        self_friction: Coulomb coefficient between layers of the cloth [-].
        bodies: The rigid bodies in scene order (``clothsim.sim.bodies``).
        body_kind: Shape kind of each body (sphere or box), shape (body_count,), int32.
        body_params: Shape parameters in the body frame, shape (body_count, COLLIDER_PARAM_WIDTH).
        body_mass: Masses [kg], shape (body_count,).
        body_inertia: Principal moments of inertia [kg m^2] on the body axes, shape (body_count, 3).
        body_friction: Coulomb coefficients [-], shape (body_count,).
        body_restitution: Coefficients of restitution [-], shape (body_count,).
        body_initial: x [m], q, v [m/s], w [rad/s] at t = 0, shape (body_count, BODY_STATE_WIDTH).
        handles: Particles moved by keyframes or by a collider or body (``clothsim.sim.handles``), pinned
            (inverse mass 0) while held; added by ``clothsim.sim.handle_driver.held``.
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
    material: Material | None
    membrane_dm_inv: FloatArray
    membrane_area: FloatArray
    membrane_matrix: FloatArray
    bend_element: IndexArray
    bend_weight: FloatArray
    bend_stiffness: FloatArray
    vertex_bend_offset: IndexArray
    vertex_bend: IndexArray
    spring_colours: tuple[IndexArray, IndexArray]
    triangle_colours: tuple[IndexArray, IndexArray]
    bend_colours: tuple[IndexArray, IndexArray]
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
    collider_feature_offset: IndexArray
    collider_features: FloatArray
    forces: tuple[Force, ...]
    force_kind: IndexArray
    force_params: FloatArray
    force_gusts: FloatArray
    grid_resolution: tuple[int, int] | None
    edges: IndexArray
    triangle_edges: IndexArray
    vertex_owner: IndexArray
    edge_owner: IndexArray
    edge_neighbour_offset: IndexArray
    edge_neighbour: IndexArray
    stitches: IndexArray
    stitch_gap: FloatArray
    stitch_sewing: FloatArray
    stitch_stiffness: float
    vertex_class: IndexArray
    mean_edge_length: float
    self_collision: bool
    thickness: float
    self_friction: float
    bodies: tuple[BodyBase, ...]
    body_kind: IndexArray
    body_params: FloatArray
    body_mass: FloatArray
    body_inertia: FloatArray
    body_friction: FloatArray
    body_restitution: FloatArray
    body_initial: FloatArray
    handles: tuple[Handle, ...] = ()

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
    def bend_count(self) -> int:
        return len(self.bend_element)

    @property
    def body_count(self) -> int:
        return len(self.bodies)

    @property
    def continuum(self) -> bool:
        """Whether the cloth has a membrane and bending elements instead of (or besides) springs."""
        return len(self.membrane_area) > 0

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
    material: Material | None = None,
    continuum: bool = False,
    corner_uv: npt.ArrayLike | None = None,
    flat: npt.ArrayLike | None = None,
    self_collision: bool = False,
    thickness: float = 0.003,
    self_friction: float = 0.3,
    bodies: tuple[BodyBase, ...] = (),
    stitches: npt.ArrayLike = (),
    sewing_time: npt.ArrayLike = 0.0,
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
        material: The SI material; required with ``continuum``.
        continuum: Add the membrane and bending energies of ``material`` on the mesh's triangles.
        corner_uv: Texture coordinates of each triangle corner, shape (T, 3, 2), whose u gives the warp;
            default: the mesh's per-vertex uv.
        flat: Rest positions of the continuum terms [m], shape (N, 3), where the cloth does not start at rest (a
            garment's panels laid flat, warp along x); default: the mesh's.
        self_collision: Keep the cloth from passing through itself.
        thickness: The cloth's thickness [m], > 0.
        self_friction: Coulomb coefficient between layers [-], >= 0.
        bodies: Rigid bodies, coupled both ways with the cloth.
        stitches: Particle pairs (a, b) joined at zero length, shape (S, 2).
        sewing_time: Time over which each stitch closes from its rest distance [s], one per stitch or one for all.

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
    stitch_pairs = np.asarray(stitches, dtype=np.int64).reshape(-1, 2)
    sewing = np.broadcast_to(np.asarray(sewing_time, dtype=np.float64), (len(stitch_pairs),))
    if stitch_pairs.size and (stitch_pairs.min() < 0 or stitch_pairs.max() >= count):
        raise ValueError("stitch indices must lie in 0..particle_count-1")
    if np.any(stitch_pairs[:, 0] == stitch_pairs[:, 1]):
        raise ValueError("a stitch joins two different particles")
    if not np.all(np.isfinite(sewing) & (sewing >= 0.0)):
        raise ValueError("sewing times must be finite and >= 0 [s]")

    if not (np.isfinite(thickness) and thickness > 0.0):
        raise ValueError(f"cloth thickness must be finite and > 0 [m], got {thickness}")
    if not (np.isfinite(self_friction) and self_friction >= 0.0):
        raise ValueError(f"self-collision friction must be finite and >= 0, got {self_friction}")
    if continuum and material is None:
        raise ValueError("a continuum cloth needs a material")

    inv_mass = 1.0 / mass_all
    inv_mass[pinned_idx] = 0.0
    offset, neighbour, neighbour_spring = _neighbour_csr(springs.pairs, count)
    triangle_offset, triangle_of_vertex = _vertex_element_csr(mesh.triangles, count)
    packed = pack_colliders(tuple(colliders))
    if flat is not None:
        flat = np.asarray(flat, dtype=np.float64).reshape(-1, 3)
        if flat.shape != mesh.x.shape or not np.all(np.isfinite(flat)):
            raise ValueError(f"flat rest positions must be finite, shape {mesh.x.shape}")
    rest = mesh if flat is None else TriangleMesh(x=flat, triangles=mesh.triangles, uv=flat[:, :2])  # warp along x
    elastic = _continuum_terms(rest, material, corner_uv) if continuum else _no_continuum_terms(count)
    force_kind, force_params, force_gusts = pack_forces(tuple(forces))
    edges, triangle_edges, vertex_owner, edge_owner = feature_owners(mesh.triangles, count)
    edge_length = np.linalg.norm(mesh.x[edges[:, 1]] - mesh.x[edges[:, 0]], axis=1)
    edge_offset, edge_neighbour, _ = _neighbour_csr(edges, count)
    bodies = tuple(bodies)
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
        material=material,
        **elastic,
        spring_colours=_frozen_colours(springs.pairs.reshape(-1, 2)),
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
        collider_feature_offset=frozen(packed.feature_offset, np.int32),
        collider_features=frozen(packed.features, np.float64),
        forces=tuple(forces),
        force_kind=frozen(force_kind, np.int32),
        force_params=frozen(force_params, np.float64),
        force_gusts=frozen(force_gusts, np.float64),
        grid_resolution=mesh.grid_resolution,
        edges=frozen(edges, np.int32),
        triangle_edges=frozen(triangle_edges, np.int32),
        vertex_owner=frozen(vertex_owner, np.int32),
        edge_owner=frozen(edge_owner, np.int32),
        edge_neighbour_offset=frozen(edge_offset, np.int32),
        edge_neighbour=frozen(edge_neighbour, np.int32),
        stitches=frozen(stitch_pairs, np.int32).reshape(-1, 2),
        stitch_gap=frozen(np.linalg.norm(mesh.x[stitch_pairs[:, 1]] - mesh.x[stitch_pairs[:, 0]], axis=1), np.float64),
        stitch_sewing=frozen(sewing, np.float64),
        stitch_stiffness=STITCH_STIFFNESS_RATIO * max(float(stiffness_all.max(initial=0.0)),
                                                      float(np.abs(elastic["membrane_matrix"]).max())),
        vertex_class=frozen(_stitched_classes(stitch_pairs, count), np.int32),
        mean_edge_length=float(edge_length.mean()) if edge_length.size else 0.0,
        self_collision=bool(self_collision),
        thickness=float(thickness),
        self_friction=float(self_friction),
        bodies=bodies,
        body_kind=frozen(np.array([b.kind for b in bodies], dtype=np.int32), np.int32),
        body_params=frozen(np.array([b.shape_params() for b in bodies]).reshape(-1, COLLIDER_PARAM_WIDTH), np.float64),
        body_mass=frozen(np.array([b.mass for b in bodies], dtype=np.float64), np.float64),
        body_inertia=frozen(np.array([b.inertia() for b in bodies]).reshape(-1, 3), np.float64),
        body_friction=frozen(np.array([b.friction for b in bodies], dtype=np.float64), np.float64),
        body_restitution=frozen(np.array([b.restitution for b in bodies], dtype=np.float64), np.float64),
        body_initial=frozen(np.array([b.initial_state() for b in bodies]).reshape(-1, BODY_STATE_WIDTH), np.float64),
    )


def _continuum_terms(mesh: TriangleMesh, material: Material, corner_uv) -> dict:
    """Return the membrane and bending fields of a Model for ``material`` on ``mesh``."""
    uv = mesh.uv[mesh.triangles] if corner_uv is None else np.asarray(corner_uv, dtype=np.float64)
    coords = material_coordinates(mesh.x, mesh.triangles, corner_uv=uv)
    dm_inv, area = rest_shape_matrices(coords)
    # the warp in 3D: the first column of the rest deformation from material to world coordinates
    corners = mesh.x[mesh.triangles]
    edges = np.stack([corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]], axis=2)  # (T, 3, 2)
    warp = edges @ dm_inv[:, :, 0:1]
    if mesh.grid_resolution is not None:
        vertex_area = lumped_vertex_area(mesh.x, mesh.triangles)
        element, weight, stiffness = fibre_elements(mesh.grid_resolution, mesh.x, vertex_area, material.bend)
    else:
        element = edge_quads(mesh.triangles)
        weight, hinge_area = hinge_weights(mesh.x, element)
        hinge_warp = warp[_triangle_of_hinge(mesh.triangles, element), :, 0]
        stiffness = material.bending_rigidity(hinge_angle_to_warp(mesh.x, element, hinge_warp)) / hinge_area
    offset, of_vertex = _vertex_element_csr(element, mesh.vertex_count)
    return dict(
        membrane_dm_inv=frozen(dm_inv, np.float64),
        membrane_area=frozen(area, np.float64),
        membrane_matrix=frozen(material.membrane_matrix(), np.float64),
        bend_element=frozen(element, np.int32).reshape(-1, 4),
        bend_weight=frozen(weight, np.float64).reshape(-1, 4),
        bend_stiffness=frozen(stiffness, np.float64),
        vertex_bend_offset=frozen(offset, np.int32),
        vertex_bend=frozen(of_vertex, np.int32),
        triangle_colours=_frozen_colours(mesh.triangles),
        bend_colours=_frozen_colours(element.reshape(-1, 4)),
    )


def _no_continuum_terms(count: int) -> dict:
    empty_colours = (frozen(np.zeros(0), np.int32), frozen(np.zeros(1), np.int32))
    return dict(
        membrane_dm_inv=frozen(np.zeros((0, 2, 2)), np.float64),
        membrane_area=frozen(np.zeros(0), np.float64),
        membrane_matrix=frozen(np.zeros((3, 3)), np.float64),
        bend_element=frozen(np.zeros((0, 4)), np.int32),
        bend_weight=frozen(np.zeros((0, 4)), np.float64),
        bend_stiffness=frozen(np.zeros(0), np.float64),
        vertex_bend_offset=frozen(np.zeros(count + 1), np.int32),
        vertex_bend=frozen(np.zeros(0), np.int32),
        triangle_colours=empty_colours,
        bend_colours=empty_colours,
    )


def _frozen_colours(elements: np.ndarray) -> tuple[IndexArray, IndexArray]:
    order, offsets = colour_groups(elements)
    return frozen(order, np.int32), frozen(offsets, np.int32)


def _triangle_of_hinge(triangles: IndexArray, hinge: IndexArray) -> IndexArray:
    """Return the triangle (v0, v1, v2) of each hinge, found by its sorted corner triple."""
    width = np.int64(triangles.max()) + 1 if len(triangles) else 1
    key = np.sort(triangles.astype(np.int64), axis=1) @ np.array([width * width, width, 1])
    wanted = np.sort(hinge[:, :3].astype(np.int64), axis=1) @ np.array([width * width, width, 1])
    order = np.argsort(key)
    return order[np.searchsorted(key[order], wanted)]


def _vertex_element_csr(elements: IndexArray, count: int) -> tuple[IndexArray, IndexArray]:
    """Return (offset, element): the elements around each vertex, each once, for per-vertex gathers."""
    vertex = elements.ravel().astype(np.int64)
    element = np.repeat(np.arange(len(elements)), elements.shape[1])
    pairs = np.unique(vertex * max(len(elements), 1) + element)  # a vertex listed twice in an element counts once
    vertex, element = np.divmod(pairs, max(len(elements), 1))
    offset = np.zeros(count + 1, dtype=np.int64)
    np.cumsum(np.bincount(vertex, minlength=count), out=offset[1:])
    return offset, element


def _stitched_classes(pairs: np.ndarray, count: int) -> np.ndarray:
    """Return the least particle joined to each particle by a chain of stitches (itself when unstitched)."""
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(count, count))
    _, label = connected_components(graph, directed=False)
    least = np.full(label.max(initial=0) + 1, count)
    np.minimum.at(least, label, np.arange(count))
    return least[label]


def _neighbour_csr(pairs: IndexArray, count: int) -> tuple[IndexArray, IndexArray, IndexArray]:
    """Return (offset, neighbour, spring): each particle's springs, so kernels gather without atomics."""
    spring = np.arange(len(pairs))
    ends = np.concatenate([pairs[:, 0], pairs[:, 1]])
    others = np.concatenate([pairs[:, 1], pairs[:, 0]])
    order = np.lexsort((others, ends))  # stable: neighbours in ascending order within each particle
    offset = np.zeros(count + 1, dtype=np.int64)
    np.cumsum(np.bincount(ends, minlength=count), out=offset[1:])
    return offset, others[order], np.concatenate([spring, spring])[order]
