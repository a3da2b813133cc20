"""Scene -> Simulation: the one place where a validated scene becomes a Model, its initial State and a Solver.

The cloth's mesh and material, its springs, pins, colliders, rigid bodies and forces are all made here, from the
scene's sections; a finished run's colliders and bodies are rebuilt by the same functions (``outputs``).
"""

import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from clothsim.core.errors import SceneError
from clothsim.core.linalg import rotation_matrix_xyz
from clothsim.geometry.colliders import (
    COLLIDERS,
    ColliderBase,
    ColliderDeformingMesh,
    ColliderMesh,
    Keyframe,
    Motion,
)
from clothsim.geometry.disc import build_disc
from clothsim.geometry.distance_field import build_distance_field, is_closed
from clothsim.geometry.grid import build_grid
from clothsim.geometry.mesh import TriangleMesh, lumped_vertex_area
from clothsim.geometry.panels import Panel, Seam, build_garment
from clothsim.geometry.pins import select_pinned
from clothsim.geometry.stencil import NO_SPRINGS, SpringClass, Springs, grid_springs
from clothsim.io.animated_mesh import ANIMATED_MESH_SUFFIXES, read_animated_mesh
from clothsim.io.collider_animation import check_animation, read_collider_animation
from clothsim.io.fabrics import preset
from clothsim.io.mesh import read_cloth_mesh, read_mesh, read_mesh_in_file_order
from clothsim.io.schema import ClothSection, DragSection, MeshSection, Scene, WindSection
from clothsim.io.schema import ColliderBase as ColliderSectionBase
from clothsim.sim.bodies import BODIES, BodyBase, body_volume
from clothsim.sim.forces import Force, ForceDrag, ForceWind, Gust
from clothsim.sim.handle_driver import held
from clothsim.sim.handles import TARGET_BODY, TARGET_COLLIDER, Handle, attached_handle, keyframed_handle
from clothsim.sim.material import Material, spring_stiffness
from clothsim.sim.model import Model, build_model
from clothsim.sim.state import State, initial_state
from clothsim.sim.steps import StepPlan
from clothsim.solvers import Solver, make_solver


@dataclass(frozen=True)
class Simulation:
    """What a scene resolves to before anything runs."""

    model: Model
    state: State
    solver: Solver
    frame_dt: float
    substeps: StepPlan
    frame_count: int


@dataclass(frozen=True)
class Cloth:
    """The cloth's mesh as its builder made it, with what the rest of the scene refers to.

    Attributes:
        mesh: Rest positions [m] (where the run starts), triangles and uv.
        corner_uv: A mesh file's texture coordinates per triangle corner, shape (T, 3, 2); their u gives the warp.
        flat: A garment's panels laid flat [m], shape (N, 3): the rest shape of its elastic terms.
        seams: A garment's seam vertex pairs, shape (S, 2), and each pair's sewing time [s], shape (S,).
        outline_edges: A garment's vertices on each panel's outline edges, by panel name (``outline:PANEL:K``).
    """

    mesh: TriangleMesh
    corner_uv: np.ndarray | None = None
    flat: np.ndarray | None = None
    seams: tuple[np.ndarray, np.ndarray] = (np.zeros((0, 2), dtype=np.int64), np.zeros(0))
    outline_edges: dict[str, list[np.ndarray]] | None = None

    def select(self, selectors: list[str]) -> np.ndarray:
        """The particles that pin selectors name (``clothsim.geometry.pins.select_pinned``).

        Raises:
            ValueError: A selector is malformed or out of range.
        """
        mesh = self.mesh
        return select_pinned(selectors, mesh.grid_resolution, mesh.vertex_count, x_rest=mesh.x,
                             outline_edges=self.outline_edges)  # fmt: skip


def build_simulation(scene: Scene) -> Simulation:
    """Resolve a validated scene into a Model, its initial State and a Solver.

    Raises:
        SceneError: The scene is valid key by key but inconsistent (e.g. a pin selector out of range).
    """
    cloth = cloth_from_scene(scene)
    mesh = cloth.mesh
    material = material_from_scene(scene)
    solver = make_solver(scene.solver.name, **_solver_parameters(scene))
    # springs need a grid's stencil: any other cloth is continuum unless the scene says otherwise
    on_grid = mesh.grid_resolution is not None
    default_model = solver.default_model if on_grid or solver.name == "relaxation" else "continuum"
    continuum = (scene.cloth.model or default_model) == "continuum"
    if not continuum and mesh.grid_resolution is None:
        raise SceneError('cloth.model: the springs model needs a grid cloth; use cloth.model = "continuum"')
    if continuum and solver.name == "relaxation":
        raise SceneError('cloth.model: the relaxation solver moves springs only; use cloth.model = "springs"')
    if scene.bodies and not solver.dynamic:
        raise SceneError(f"bodies: the {solver.name} solver has no dynamics to move rigid bodies; use another solver")
    springs, stiffness = _spring_network(scene, mesh, material) if not continuum else (NO_SPRINGS, 0.0)
    try:
        pinned = cloth.select(scene.cloth.pin)
    except ValueError as error:
        raise SceneError(f"cloth.pin: {error}") from None
    colliders = colliders_from_scene(scene)
    stitches, sewing = stitches_from_scene(scene, cloth)
    rest = mesh.x if cloth.flat is None else cloth.flat
    try:
        model = build_model(
            mesh,
            springs,
            stiffness=stiffness,
            mass=material.density * lumped_vertex_area(rest, mesh.triangles),
            pinned=pinned,
            gravity=scene.gravity,
            damping=material.damping,
            colliders=colliders,
            forces=forces_from_scene(scene),
            material=material,
            continuum=continuum,
            corner_uv=cloth.corner_uv,
            flat=cloth.flat,
            self_collision=scene.cloth.self_collision,
            thickness=scene.cloth.thickness,
            self_friction=scene.cloth.self_friction,
            bodies=bodies_from_scene(scene),
            stitches=stitches,
            sewing_time=sewing,
        )
    except ValueError as error:
        raise SceneError(f"{scene.name}: {error}") from None
    if scene.cloth.handles and not solver.dynamic:
        raise SceneError(f"cloth.handles: the {solver.name} solver has no time to move handles; use another solver")
    model = held(model, handles_from_scene(scene, model, cloth, pinned))
    frame_dt = 1.0 / scene.output.fps
    substeps = None if scene.solver.substeps == "auto" else scene.solver.substeps
    stable = solver.stable_time_step(model) if substeps is None and solver.dynamic else math.inf
    return Simulation(
        model=model,
        state=initial_state(model),
        solver=solver,
        frame_dt=frame_dt,
        substeps=StepPlan(model, frame_dt, substeps, stable_time_step=stable,
                          min_substeps=solver.min_substeps, dynamic=solver.dynamic),  # fmt: skip
        frame_count=scene.output.frames,
    )


def stitches_from_scene(scene: Scene, cloth: Cloth) -> tuple[np.ndarray, np.ndarray]:
    """Return the cloth's stitched pairs (S, 2), a garment's seams first, and their sewing times [s] (S,).

    Raises:
        SceneError: A selector is bad, the two sides differ in count, or a particle is on both sides.
    """
    pairs, sewing = [cloth.seams[0]], [cloth.seams[1]]
    for k, section in enumerate(scene.cloth.stitches):
        where = f"cloth.stitches[{k}]"
        sides = []
        for side in ("a", "b"):
            try:
                sides.append(cloth.select(getattr(section, side)))
            except ValueError as error:
                raise SceneError(f"{where}.{side}: {error}") from None
        a, b = sides[0], sides[1][::-1] if section.reverse else sides[1]
        if len(a) != len(b) or not len(a):
            raise SceneError(f"{where}: a selects {len(a)} particles and b {len(b)}; they must match, at least one")
        if (both := np.intersect1d(a, b)).size:
            raise SceneError(f"{where}: particle {both[0]} is on both sides")
        pairs.append(np.stack([a, b], axis=1))
        sewing.append(np.full(len(a), section.sewing_time))
    return np.concatenate(pairs), np.concatenate(sewing)


def handles_from_scene(scene: Scene, model: Model, cloth: Cloth, pinned: np.ndarray) -> tuple[Handle, ...]:
    """Build the cloth's handles; an attached one takes its particles' offsets from its object's pose at t = 0.

    Raises:
        SceneError: A selector picks nothing or a particle already pinned or held, or an attach names no object.
    """
    if not scene.cloth.handles:
        return ()
    start = initial_state(model)
    holder = dict.fromkeys(pinned.tolist(), "cloth.pin")
    handles = []
    for k, section in enumerate(scene.cloth.handles):
        where = f"cloth.handles[{k}]"
        try:
            particles = cloth.select(section.pin)
        except ValueError as error:
            raise SceneError(f"{where}.pin: {error}") from None
        if not particles.size:
            raise SceneError(f"{where}.pin: selects no particle")
        for p in particles.tolist():
            if p in holder:
                raise SceneError(f"{where}.pin: particle {p} is also held by {holder[p]}")
            holder[p] = where
        release = math.inf if section.release is None else section.release
        if section.attach is None:
            keys = [(key.t, key.offset, key.rotation) for key in section.keyframes]
            handles.append(keyframed_handle(particles, model.x_rest, keys, release))
            continue
        group, index = section.attach.rstrip("]").split("[")
        bodies = group == "bodies"
        objects, poses = (model.bodies, start.body_pose) if bodies else (model.colliders, start.collider_pose)
        if int(index) >= len(objects):
            raise SceneError(f"{where}.attach: there is no {section.attach}; the scene has {len(objects)} {group}")
        target = TARGET_BODY if bodies else TARGET_COLLIDER
        handles.append(attached_handle(particles, model.x_rest, target, int(index), poses[int(index)], release))
    return tuple(handles)


def _solver_parameters(scene: Scene) -> dict:
    """Return the solver keys as the solver classes take them: ``auto`` iterations as None, unset caps left out."""
    parameters = scene.solver.model_dump(exclude={"name", "substeps"})
    if parameters["iterations"] == "auto":
        parameters["iterations"] = None
    if parameters["max_iterations"] is None:
        del parameters["max_iterations"]
    return parameters


def self_collision_warnings(model: Model) -> list[str]:
    """Warn when the cloth is fine for its thickness: self-collision then lists many of its own neighbours."""
    if not model.self_collision or model.mean_edge_length >= 2.0 * model.thickness:
        return []
    return [
        f"cloth.thickness = {model.thickness * 1e3:.3g} mm is more than half the mean edge length "
        f"({model.mean_edge_length * 1e3:.3g} mm): self-collision will be slow and may hold fast motion back; "
        "lower cloth.thickness or set cloth.self_collision = false for a cloth that never meets itself"
    ]


def _spring_network(scene: Scene, mesh: TriangleMesh, material: Material) -> tuple[Springs, np.ndarray]:
    """Return the grid's springs and their constants [N/m]: ``[material.springs]``, or derived from the SI material."""
    nx, ny = mesh.grid_resolution
    springs = grid_springs((nx, ny), mesh.x, scene.cloth.neighbourhood)
    constants = scene.material.springs
    if constants is not None:
        by_class = np.zeros(len(SpringClass))
        by_class[SpringClass.STRUCTURAL] = constants.structural
        by_class[SpringClass.SHEAR] = constants.shear
        by_class[SpringClass.BEND] = constants.bend
        return springs, by_class[springs.spring_class]
    p, q = springs.pairs[:, 0], springs.pairs[:, 1]
    offsets = np.stack([q % nx - p % nx, q // nx - p // nx], axis=1)
    spacing = (scene.cloth.size[0] / (nx - 1), scene.cloth.size[1] / (ny - 1))
    return springs, spring_stiffness(material, offsets, springs.spring_class, spacing)




DEFAULT_PRESET = "cotton"
"""The fabric whose values fill the material keys a scene leaves out, when it names no preset."""

_MATERIAL_KEYS = ("density", "stretch", "shear", "poisson", "bend", "damping")
BUILDER_CENTER = (0.0, 0.0, 1.0)


def material_from_scene(scene: Scene) -> Material:
    """Return the scene's SI material: its preset (or ``DEFAULT_PRESET``) with the keys it gives overriding."""
    section = scene.material
    changes = {key: getattr(section, key) for key in _MATERIAL_KEYS if getattr(section, key) is not None}
    try:
        return dataclasses.replace(preset(section.preset or DEFAULT_PRESET), **changes)
    except ValueError as error:
        raise SceneError(f"material: {error}") from None


def cloth_from_scene(scene: Scene) -> Cloth:
    """Build the cloth from its mesh file or its builder (grid, disc, or a garment's panels).

    Raises:
        SceneError: A garment's panels or seams do not fit together.
    """
    cloth = scene.cloth
    if cloth.mesh is not None:
        vertices, triangles, corner_uv = read_cloth_mesh(cloth.mesh)
        center = np.zeros(3) if cloth.center is None else np.asarray(cloth.center)
        x = (vertices * cloth.scale) @ rotation_matrix_xyz(cloth.rotation).T + center
        uv = np.zeros((len(x), 2))
        if corner_uv is not None:
            uv[triangles.ravel()] = corner_uv.reshape(-1, 2)  # a seam vertex keeps one of its uvs (for exports)
        return Cloth(TriangleMesh(x=x, triangles=triangles, uv=uv), corner_uv=corner_uv)
    if cloth.shape == "panels":
        return _garment(cloth)
    center = BUILDER_CENTER if cloth.center is None else cloth.center
    if cloth.shape == "disc":
        return Cloth(build_disc(cloth.radius, cloth.disc_rings, center=center, rotation=cloth.rotation))
    return Cloth(build_grid(cloth.grid_resolution, cloth.size, center=center, rotation=cloth.rotation))


def _garment(cloth: ClothSection) -> Cloth:
    panels = [
        Panel(name=p.name, outline=np.asarray(p.outline), center=p.center, rotation=p.rotation, grain=p.grain,
              wrap_radius=None if p.wrap is None else p.wrap.radius, wrap_axis="y" if p.wrap is None else p.wrap.axis)
        for p in cloth.panels
    ]  # fmt: skip
    seams = []
    for section in cloth.seams:
        (a_panel, a_edge), (b_panel, b_edge) = (side.rsplit(":", 1) for side in (section.a, section.b))
        seams.append(Seam(a_panel, int(a_edge), b_panel, int(b_edge), reverse=section.reverse))
    try:
        garment = build_garment(panels, seams, cloth.edge_length)
    except ValueError as error:
        raise SceneError(f"cloth.{error}") from None
    sewing = np.array([cloth.seams[k].sewing_time for k in garment.seam_of_pair.tolist()], dtype=np.float64)
    return Cloth(garment.mesh, flat=garment.flat, seams=(garment.seam_pairs, sewing),
                 outline_edges=garment.outline_edges)  # fmt: skip


_MOTION_KEYS = {"type", "velocity", "angular_velocity", "keyframes"}


def colliders_from_scene(scene: Scene) -> tuple[ColliderBase, ...]:
    """Build the scene's colliders in order; mesh files are read and their distance fields sampled, and a
    deforming mesh's animation read."""
    duration = scene.output.frames / scene.output.fps
    return tuple(_collider(section, f"colliders[{k}]", scene.output.fps, duration)
                 for k, section in enumerate(scene.colliders))  # fmt: skip


def _mesh_animation(section: MeshSection, where: str, fps: float, duration: float):
    """A deforming mesh's ``(triangles, times [s], positions (F, V, 3))``, or None for a rigid mesh."""
    if Path(section.path).suffix.lower() in ANIMATED_MESH_SUFFIXES:
        triangles, times, samples = read_animated_mesh(section.path, section.object, where=where)
        check_animation(times, samples, section.path, duration, where=where)
        return triangles, times, samples
    if section.animation is None:
        return None
    vertices, triangles = read_mesh_in_file_order(section.path)
    times, samples = read_collider_animation(section.animation, section.animation_fps or fps, len(vertices), duration,
                                             where=where)  # fmt: skip
    return triangles, times, samples


def _collider(section: ColliderSectionBase, where: str, fps: float, duration: float) -> ColliderBase:
    motion = Motion(
        velocity=section.velocity,
        angular_velocity=section.angular_velocity,
        keyframes=tuple(Keyframe(t=key.t, center=key.center, rotation=key.rotation) for key in section.keyframes),
    )
    animated = _mesh_animation(section, where, fps, duration) if isinstance(section, MeshSection) else None
    if animated is not None:
        triangles, times, samples = animated
        scale = np.asarray(section.scale)
        return ColliderDeformingMesh(
            triangles=triangles, times=times, samples=samples * scale,
            closed=is_closed(triangles), translate=section.translate, rotation=section.rotation,
            thickness=section.thickness, friction=section.friction, kinetic_friction=section.kinetic_friction,
            motion=motion,
        )  # fmt: skip
    if isinstance(section, MeshSection):
        vertices, triangles = read_mesh(section.path)
        vertices = vertices * np.asarray(section.scale)
        try:
            field = build_distance_field(vertices, triangles, resolution=section.resolution, band=section.thickness)
        except ValueError as error:
            raise SceneError(f"{where}.path: {section.path}: {error}") from None
        return ColliderMesh(
            field=field,
            vertices=vertices,
            triangles=triangles, translate=section.translate, rotation=section.rotation, thickness=section.thickness,
            friction=section.friction, kinetic_friction=section.kinetic_friction, motion=motion,
        )  # fmt: skip
    keys = section.model_dump(exclude=_MOTION_KEYS)
    return COLLIDERS[section.type](motion=motion, **keys)


DEFAULT_BODY_DENSITY = 1000.0
"""Density [kg/m^3] of a body that gives neither mass nor density."""


def bodies_from_scene(scene: Scene) -> tuple[BodyBase, ...]:
    """Build the scene's rigid bodies; a density gives the mass through the body's volume."""
    bodies = []
    for section in scene.bodies:
        keys = section.model_dump(exclude={"type", "mass", "density"})
        mass = section.mass
        if mass is None:
            density = DEFAULT_BODY_DENSITY if section.density is None else section.density
            mass = density * body_volume(section.type, radius=keys.get("radius", 0.0), size=keys.get("size", (0, 0, 0)))
        bodies.append(BODIES[section.type](mass=mass, **keys))
    return tuple(bodies)


def forces_from_scene(scene: Scene) -> tuple[Force, ...]:
    """Build the scene's external forces; gusts without a seed take the scene's."""
    forces: list[Force] = []
    for section in scene.forces:
        if isinstance(section, DragSection):
            forces.append(ForceDrag(coefficient=section.coefficient))
        elif isinstance(section, WindSection):
            gust = None
            if section.gust is not None:
                seed = scene.seed if section.gust.seed is None else section.gust.seed
                gust = Gust(amplitude=section.gust.amplitude, period=section.gust.period, seed=seed)
            keys = section.model_dump(exclude={"type", "gust"})
            forces.append(ForceWind(gust=gust, **keys))
    return tuple(forces)
