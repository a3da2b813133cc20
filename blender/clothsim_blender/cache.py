"""A finished run back in Blender: the cloth as a Mesh Cache modifier (PC2), rigid bodies as keyframes.

Frame ``frame_start + k`` of the scene shows clothsim's frame k (k = 0: the cloth as it was baked).
"""

from pathlib import Path

import bpy
import numpy as np
from mathutils import Matrix, Quaternion

from .files import write_pc2
from .scene_export import BakePlan, ExportError

MODIFIER = "clothsim"
CACHE_FILE = "cloth.pc2"
REST_TOLERANCE = 1e-5
"""Largest distance [m] between a baked vertex and the run's particle at rest, for the two to be the same."""


def load_result(context, plan: BakePlan, run: Path) -> None:
    """Point the cloth at ``run``'s trajectory and keyframe the rigid bodies along theirs.

    Raises:
        ExportError: the run's particles are not the cloth's vertices (the mesh changed since it was baked).
    """
    with np.load(run / "trajectory.npz") as data:
        x, x_rest = data["x"], data["x_rest"]
        bodies_x, bodies_q = data["bodies_x"], data["bodies_q"]
    cloth = plan.cloth
    baked = plan.cloth_matrix
    vertices = len(cloth.data.vertices)
    if x.shape[1] != vertices:
        raise ExportError(f"the run has {x.shape[1]} particles but the cloth {cloth.name!r} has {vertices} vertices")
    co = np.empty(vertices * 3, dtype=np.float32)
    cloth.data.vertices.foreach_get("co", co)
    at_rest = co.reshape(-1, 3) @ baked[:3, :3].T + baked[:3, 3]
    if np.abs(at_rest - x_rest).max() > REST_TOLERANCE:
        raise ExportError(f"the cloth {cloth.name!r} changed since it was baked: bake it again")
    inverse = np.linalg.inv(baked)
    local = (x.astype(np.float64) @ inverse[:3, :3].T + inverse[:3, 3]).astype("<f4")
    path = plan.folder / CACHE_FILE
    write_pc2(path, local)
    _attach(context, cloth, path)
    for k, (obj, rest, centre) in enumerate(plan.bodies):
        _keyframe_body(context, obj, rest, centre, bodies_x[:, k], bodies_q[:, k])


def clear(cloth) -> None:
    """Remove the cloth's cache and every baked body's keyframes, restoring the poses they were baked from."""
    if cloth is not None and MODIFIER in cloth.modifiers:
        cloth.modifiers.remove(cloth.modifiers[MODIFIER])
    for obj in bpy.data.objects:
        settings = getattr(obj, "clothsim", None)
        if settings is None or not settings.baked_action:
            continue
        action = bpy.data.actions.get(settings.baked_action)
        previous = bpy.data.actions.get(settings.previous_action) if settings.previous_action else None
        if obj.animation_data is not None:
            obj.animation_data.action = previous
        if action is not None and action.users == 0:
            bpy.data.actions.remove(action)
        obj.matrix_world = Matrix(np.reshape(settings.rest_matrix, (4, 4)).tolist())
        settings.baked_action = settings.previous_action = ""


def _attach(context, cloth, path: Path) -> None:
    modifier = cloth.modifiers.get(MODIFIER) or cloth.modifiers.new(MODIFIER, "MESH_CACHE")
    modifier.cache_format = "PC2"
    modifier.filepath = bpy.path.relpath(str(path)) if bpy.data.filepath else str(path)
    modifier.time_mode = "FRAME"
    modifier.play_mode = "SCENE"
    modifier.frame_start = context.scene.frame_start
    modifier.frame_scale = 1.0
    modifier.deform_mode = "OVERWRITE"
    modifier.interpolation = "LINEAR"
    modifier.forward_axis, modifier.up_axis = "POS_Y", "POS_Z"  # clothsim's frame is Blender's
    cloth.modifiers.move(list(cloth.modifiers).index(modifier), 0)  # first: later modifiers apply on top
    cloth.data.update()


def _keyframe_body(context, obj, rest: np.ndarray, centre: np.ndarray, x: np.ndarray, q: np.ndarray) -> None:
    """Keyframe ``obj`` at every frame from the body's centre x (F, 3) and orientation q (F, 4: w, x, y, z)."""
    settings = obj.clothsim
    settings.rest_matrix = rest.ravel().tolist()
    animation = obj.animation_data or obj.animation_data_create()
    settings.previous_action = animation.action.name if animation.action is not None else ""
    action = bpy.data.actions.new(f"clothsim {obj.name}")
    animation.action = action
    settings.baked_action = action.name
    rest_rotation = Quaternion(Matrix(rest[:3, :3].tolist()).to_quaternion())
    offset = rest[:3, 3] - centre  # from the body's centre to the object's origin, in the world at rest
    scale = Matrix.Diagonal((*Matrix(rest.tolist()).to_scale(), 1.0))
    start = context.scene.frame_start
    path = "rotation_quaternion" if obj.rotation_mode == "QUATERNION" else "rotation_euler"
    for k in range(len(x)):
        turn = Quaternion(q[k]) @ Quaternion(q[0]).inverted()
        origin = np.asarray(x[k], dtype=np.float64) + np.array(turn.to_matrix(), dtype=np.float64) @ offset
        rotation = (turn @ rest_rotation).to_matrix().to_4x4()
        obj.matrix_world = Matrix.Translation(origin.tolist()) @ rotation @ scale
        obj.keyframe_insert("location", frame=start + k)
        obj.keyframe_insert(path, frame=start + k)
