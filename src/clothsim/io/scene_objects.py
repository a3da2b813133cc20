"""Turn validated scene sections into colliders and forces."""

import numpy as np

from clothsim.core.errors import SceneError
from clothsim.geometry.colliders import COLLIDERS, ColliderBase, ColliderMesh, Keyframe, Motion
from clothsim.geometry.distance_field import build_distance_field
from clothsim.io.mesh import read_mesh
from clothsim.io.schema import ColliderBase as ColliderSectionBase
from clothsim.io.schema import DragSection, MeshSection, Scene, WindSection
from clothsim.sim.forces import Force, ForceDrag, ForceWind, Gust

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
