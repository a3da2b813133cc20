"""Turn validated scene sections into the cloth's mesh and material, colliders and forces."""

import dataclasses

import numpy as np

from clothsim.core.errors import SceneError
from clothsim.core.linalg import rotation_matrix_xyz
from clothsim.geometry.colliders import COLLIDERS, ColliderBase, ColliderMesh, Keyframe, Motion
from clothsim.geometry.disc import build_disc
from clothsim.geometry.distance_field import build_distance_field
from clothsim.geometry.grid import build_grid
from clothsim.geometry.mesh import TriangleMesh
from clothsim.io.fabrics import preset
from clothsim.io.mesh import read_cloth_mesh, read_mesh
from clothsim.io.schema import ColliderBase as ColliderSectionBase
from clothsim.io.schema import DragSection, MeshSection, Scene, WindSection
from clothsim.sim.bodies import BODIES, BodyBase, body_volume
from clothsim.sim.forces import Force, ForceDrag, ForceWind, Gust
from clothsim.sim.material import Material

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


def cloth_from_scene(scene: Scene) -> tuple[TriangleMesh, np.ndarray | None]:
    """Build the cloth's rest mesh [m] and, for a mesh file with texture coordinates, its per-corner uv (T, 3, 2)."""
    cloth = scene.cloth
    if cloth.mesh is not None:
        vertices, triangles, corner_uv = read_cloth_mesh(cloth.mesh)
        center = np.zeros(3) if cloth.center is None else np.asarray(cloth.center)
        x = (vertices * cloth.scale) @ rotation_matrix_xyz(cloth.rotation).T + center
        uv = np.zeros((len(x), 2))
        if corner_uv is not None:
            uv[triangles.ravel()] = corner_uv.reshape(-1, 2)  # a seam vertex keeps one of its uvs (for exports)
        return TriangleMesh(x=x, triangles=triangles, uv=uv), corner_uv
    center = BUILDER_CENTER if cloth.center is None else cloth.center
    if cloth.shape == "disc":
        return build_disc(cloth.radius, cloth.disc_rings, center=center, rotation=cloth.rotation), None
    return build_grid(cloth.grid_resolution, cloth.size, center=center, rotation=cloth.rotation), None


_MOTION_KEYS = {"type", "velocity", "angular_velocity", "keyframes"}


def colliders_from_scene(scene: Scene) -> tuple[ColliderBase, ...]:
    """Build the scene's colliders in order; mesh files are read and their distance fields sampled."""
    return tuple(_collider(section, f"colliders[{k}]") for k, section in enumerate(scene.colliders))


def _collider(section: ColliderSectionBase, where: str) -> ColliderBase:
    motion = Motion(
        velocity=section.velocity,
        angular_velocity=section.angular_velocity,
        keyframes=tuple(Keyframe(t=key.t, center=key.center, rotation=key.rotation) for key in section.keyframes),
    )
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
