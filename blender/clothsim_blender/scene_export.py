"""Blender's objects as a clothsim scene folder: scene.toml, cloth.obj and colliders/*.obj.

Blender and clothsim share a frame: Z up, metres. The cloth is written in world coordinates with its vertex
order kept (clothsim keeps an OBJ's vertex order), so particle k is Blender's vertex k. Colliders are written in
their own frame with their scale applied, placed by `translate` and `rotation`; an object that moves gets a
keyframe at every frame of the scene's range. The folder runs by itself: `clothsim run scene.toml`.
"""

import re
import shlex
import tempfile
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import bpy
import numpy as np
import tomli_w
from mathutils import Matrix

from . import shapes
from .files import atomic_write, write_pc2

SCENE_FILE = "scene.toml"
CLOTH_FILE = "cloth.obj"
DEFAULT_TOLERANCE = 1e-3
"""clothsim's solver.tolerance, written only when another is asked for."""
PIN_WEIGHT = 0.5
"""A vertex is pinned when its weight in the pin group is at least this."""


class ExportError(Exception):
    """The Blender scene cannot be baked: the message says which object and why, in one line."""


@dataclass
class BakePlan:
    """What a bake wrote, and what loading its result needs."""

    folder: Path
    scene: Path
    cloth: bpy.types.Object
    cloth_matrix: np.ndarray  # (4, 4) world matrix of the cloth when baked
    bodies: list = field(default_factory=list)  # [(object, rest world matrix (4, 4), centre in world (3,))]
    warnings: list[str] = field(default_factory=list)


def bake_folder(context, cloth) -> Path:
    """The cloth's folder in the scene's cache directory (a temporary one while the .blend is unsaved)."""
    directory = context.scene.clothsim.directory or "//clothsim"
    if directory.startswith("//") and not bpy.data.filepath:
        base = Path(tempfile.gettempdir()) / "clothsim"
    else:
        base = Path(bpy.path.abspath(directory))
    return base / _file_name(cloth.name)


def write_scene(context, cloth) -> BakePlan:
    """Write the scene folder for ``cloth`` (the active mesh) and the objects that take part, as they are at
    the first frame of the scene's range.

    Raises:
        ExportError: the cloth is not a mesh with faces, a setting cannot be expressed, or an override is malformed.
    """
    if cloth is None or cloth.type != "MESH":
        raise ExportError("make the cloth, a mesh object, the active object")
    if cloth.clothsim.role in ("COLLIDER", "BODY", "IGNORE"):
        role = dict(COLLIDER="a collider", BODY="a rigid body", IGNORE="ignored")[cloth.clothsim.role]
        raise ExportError(f"the active object {cloth.name!r} is marked as {role}: make the cloth the active object")
    current = context.scene.frame_current
    try:
        return _write_scene(context, cloth)
    finally:
        context.scene.frame_set(current)


def _write_scene(context, cloth) -> BakePlan:
    scene = context.scene
    settings = scene.clothsim
    folder = bake_folder(context, cloth)
    (folder / "colliders").mkdir(parents=True, exist_ok=True)

    colliders = [obj for obj in scene.objects if obj is not cloth and obj.type == "MESH" and _is_collider(obj)]
    bodies = [obj for obj in scene.objects if obj is not cloth and obj.type == "MESH" and obj.clothsim.role == "BODY"]
    fps = scene.render.fps / scene.render.fps_base
    frames = scene.frame_end - scene.frame_start
    if frames < 1:
        raise ExportError(f"the scene's frame range {scene.frame_start}-{scene.frame_end} holds no frame to simulate")
    matrices, deformed = _sample_motion(context, colliders + bodies)
    scene.frame_set(scene.frame_start)
    plan = BakePlan(folder=folder, scene=folder / SCENE_FILE, cloth=cloth, cloth_matrix=_matrix(cloth))

    description = {
        "name": _file_name(cloth.name),
        "description": f"baked in Blender from {Path(bpy.data.filepath).name or 'an unsaved file'}",
        "gravity": list(scene.gravity) if scene.use_gravity else [0.0, 0.0, 0.0],
        "cloth": _cloth(cloth, folder / CLOTH_FILE),
        "material": _material(cloth.clothsim),
        "solver": _solver(settings),
        "colliders": [],
        "bodies": [],
        "output": {"fps": fps, "frames": frames, "formats": ["npz"]},
    }
    if any(settings.wind):
        description["forces"] = [{"type": "wind", "velocity": list(settings.wind)}]
    shapes = _sample_shapes(context, [obj for obj in colliders if obj.name in deformed])
    for obj in colliders:
        description["colliders"].append(_collider(context, obj, folder, matrices[obj.name], fps, shapes.get(obj.name)))
    for obj in bodies:
        if obj.name in deformed:
            plan.warnings.append(f"rigid body {obj.name!r} deforms; it is baked with its shape at frame "
                                 f"{scene.frame_start}")  # fmt: skip
        body, centre = _body(context, obj)
        description["bodies"].append(body)
        plan.bodies.append((obj, _matrix(obj), centre))
    if not description["colliders"]:
        del description["colliders"]
    if not description["bodies"]:
        del description["bodies"]
    description = _tidy(description)
    _override(description, settings.overrides)
    atomic_write(plan.scene, tomli_w.dumps(description).encode())
    return plan


def _tidy(value):
    """Blender's numbers are float32: write each as the shortest decimal that is the same float32 (0.3, not
    0.30000001192092896), and NumPy's scalars as Python's."""
    if isinstance(value, dict):
        return {key: _tidy(item) for key, item in value.items()}
    if isinstance(value, list | tuple):
        return [_tidy(item) for item in value]
    if isinstance(value, float | np.floating):
        return float(np.format_float_positional(np.float32(value), unique=True, trim="0"))
    return value


def _override(description: dict, overrides: str) -> None:
    """Apply ``key.path=value`` overrides (TOML values; anything else is a string), as clothsim's --set does."""
    try:
        words = shlex.split(overrides)
    except ValueError as error:
        raise ExportError(f"overrides: {error}") from None
    for word in words:
        key, equals, text = word.partition("=")
        if not equals or not key:
            raise ExportError(f"overrides: {word!r} is not key=value")
        try:
            value = tomllib.loads(f"value = {text}")["value"]
        except tomllib.TOMLDecodeError:
            value = text
        *parents, last = key.split(".")
        table = description
        for part in parents:
            table = table.setdefault(part, {})
            if not isinstance(table, dict):
                raise ExportError(f"overrides: {key} goes inside {part}, which is not a table")
        table[last] = value


def _is_collider(obj) -> bool:
    role = obj.clothsim.role
    return role == "COLLIDER" or (role == "AUTO" and obj.select_get())


def _file_name(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name).strip("._") or "cloth"


def _matrix(obj) -> np.ndarray:
    return np.array(obj.matrix_world, dtype=np.float64)


def _world(matrix: np.ndarray, points: np.ndarray) -> np.ndarray:
    return points @ matrix[:3, :3].T + matrix[:3, 3]


def _vertices(mesh) -> np.ndarray:
    co = np.empty(len(mesh.vertices) * 3, dtype=np.float32)
    mesh.vertices.foreach_get("co", co)
    return co.reshape(-1, 3).astype(np.float64)


def _triangles(mesh) -> tuple[np.ndarray, np.ndarray]:
    """Blender's own triangulation: vertex indices and loop indices per triangle, both (T, 3)."""
    mesh.calc_loop_triangles()
    count = len(mesh.loop_triangles)
    vertices = np.empty(count * 3, dtype=np.int64)
    loops = np.empty(count * 3, dtype=np.int64)
    mesh.loop_triangles.foreach_get("vertices", vertices)
    mesh.loop_triangles.foreach_get("loops", loops)
    return vertices.reshape(-1, 3), loops.reshape(-1, 3)


def _cloth(obj, path: Path) -> dict:
    mesh, settings = obj.data, obj.clothsim
    if len(mesh.polygons) == 0:
        raise ExportError(f"the cloth {obj.name!r} has no faces: clothsim simulates a surface")
    triangles, loops = _triangles(mesh)
    loose = len(mesh.vertices) - len(np.unique(triangles))
    if loose:
        raise ExportError(f"the cloth {obj.name!r} has {loose} vertices outside any face; "
                          "remove them (Mesh > Clean Up > Delete Loose)")  # fmt: skip
    x = _world(_matrix(obj), _vertices(mesh))
    lines = [f"v {a:.9g} {b:.9g} {c:.9g}" for a, b, c in x]
    if len(set(lines)) < len(lines):
        raise ExportError(f"the cloth {obj.name!r} has {len(lines) - len(set(lines))} vertices on top of others; "
                          "merge them (Mesh > Clean Up > Merge by Distance)")  # fmt: skip
    faces = triangles + 1
    if mesh.uv_layers.active is not None:
        uv = np.empty(len(mesh.loops) * 2, dtype=np.float32)
        mesh.uv_layers.active.data.foreach_get("uv", uv)
        lines += [f"vt {u:.9g} {v:.9g}" for u, v in uv.reshape(-1, 2)]
        corners = loops + 1
        lines += [f"f {a}/{ua} {b}/{ub} {c}/{uc}" for (a, b, c), (ua, ub, uc) in zip(faces, corners)]
    else:
        lines += [f"f {a} {b} {c}" for a, b, c in faces]
    atomic_write(path, ("\n".join(lines) + "\n").encode())

    cloth = {"mesh": path.name, "thickness": settings.thickness, "self_collision": settings.self_collision,
             "self_friction": settings.self_friction}  # fmt: skip
    if settings.pin_group:
        group = obj.vertex_groups.get(settings.pin_group)
        if group is None:
            raise ExportError(f"the cloth {obj.name!r} has no vertex group {settings.pin_group!r} to pin")
        cloth["pin"] = [
            f"index:{vertex.index}" for vertex in mesh.vertices
            if any(g.group == group.index and g.weight >= PIN_WEIGHT for g in vertex.groups)
        ]  # fmt: skip
    return cloth


def _material(settings) -> dict:
    if settings.preset != "CUSTOM":
        return {"preset": settings.preset, "damping": settings.damping}
    return {"density": settings.density, "stretch": settings.stretch, "shear": settings.shear, "bend": settings.bend,
            "damping": settings.damping}  # fmt: skip


def _solver(settings) -> dict:
    solver = {}
    if settings.solver != "DEFAULT":
        solver["name"] = settings.solver
    if settings.substeps:
        solver["substeps"] = settings.substeps
    if abs(settings.tolerance - DEFAULT_TOLERANCE) > 1e-12:
        solver["tolerance"] = settings.tolerance
    return solver


def _sample_motion(context, objects) -> tuple[dict[str, list[np.ndarray]], set[str]]:
    """Each object's world matrix at every frame of the range, and the names of those whose mesh deforms."""
    scene = context.scene
    matrices = {obj.name: [] for obj in objects}
    shapes_at_start, deformed = {}, set()
    frames = range(scene.frame_start, scene.frame_end + 1)
    probe = set(frames[:: max(1, len(frames) // 8)]) | {frames[-1]}
    for frame in frames:
        scene.frame_set(frame)
        depsgraph = context.evaluated_depsgraph_get()
        for obj in objects:
            matrices[obj.name].append(_matrix(obj))
            if frame in probe and obj.name not in deformed:
                co = _vertices(obj.evaluated_get(depsgraph).data)
                start = shapes_at_start.setdefault(obj.name, co)
                if start.shape != co.shape or np.abs(start - co).max(initial=0.0) > 1e-6:
                    deformed.add(obj.name)
    return matrices, deformed


def _sample_shapes(context, objects) -> dict[str, np.ndarray]:
    """The evaluated vertices (armature, shape keys, modifiers) of each object in its own frame at every frame
    of the range, shape (frames, V, 3)."""
    scene = context.scene
    shapes = {obj.name: [] for obj in objects}
    for frame in range(scene.frame_start, scene.frame_end + 1) if objects else ():
        scene.frame_set(frame)
        depsgraph = context.evaluated_depsgraph_get()
        for obj in objects:
            co = _vertices(obj.evaluated_get(depsgraph).data)
            if shapes[obj.name] and len(co) != len(shapes[obj.name][0]):
                raise ExportError(f"collider {obj.name!r} has {len(co)} vertices at frame {frame} and "
                                  f"{len(shapes[obj.name][0])} at frame {scene.frame_start}: a point cache needs "
                                  "the same vertices throughout")  # fmt: skip
            shapes[obj.name].append(co)
    scene.frame_set(scene.frame_start)
    return {name: np.stack(samples) for name, samples in shapes.items()}


def _rotation_and_scale(matrix: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    location, rotation, scale = Matrix(matrix.tolist()).decompose()
    return np.array(rotation.to_matrix(), dtype=np.float64), np.array(scale, dtype=np.float64)


def _degrees(rotation: np.ndarray) -> list[float]:
    """XYZ Euler angles [deg]: about x, then y, then z, as clothsim reads `rotation`."""
    return [float(np.degrees(angle)) for angle in Matrix(rotation.tolist()).to_euler("XYZ")]


def _collider(context, obj, folder: Path, matrices: list[np.ndarray], fps: float, deforming) -> dict:
    """The collider's scene entry; ``deforming`` holds its vertices at every frame (its own frame), or None."""
    settings = obj.clothsim
    evaluated = obj.evaluated_get(context.evaluated_depsgraph_get())
    rest = matrices[0]
    rotation, scale = _rotation_and_scale(rest)
    local = _vertices(evaluated.data) * scale
    if deforming is not None:
        shape = "MESH"
    else:
        shape = settings.shape if settings.shape != "AUTO" else shapes.recognise(local)
    low, high = local.min(axis=0), local.max(axis=0)
    centre_local = 0.5 * (low + high)
    centre = rest[:3, 3] + rotation @ centre_local
    extent = high - low
    entry = {"type": shape.lower(), "friction": settings.friction, "thickness": settings.collider_thickness}
    if shape == "MESH":
        path = folder / "colliders" / f"{_file_name(obj.name)}.obj"
        triangles, _ = _triangles(evaluated.data)
        if np.linalg.det(rest[:3, :3]) < 0:  # mirrored: keep the triangles facing out
            triangles = triangles[:, ::-1]
        lines = [f"v {a:.9g} {b:.9g} {c:.9g}" for a, b, c in local]
        lines += [f"f {a} {b} {c}" for a, b, c in triangles + 1]
        atomic_write(path, ("\n".join(lines) + "\n").encode())
        entry.update(path=f"colliders/{path.name}", rotation=_degrees(rotation), translate=list(rest[:3, 3]))
        centre = rest[:3, 3]
        if deforming is not None:  # the cache follows the rest OBJ's vertices, which are Blender's, in order
            write_pc2(path.with_suffix(".pc2"), deforming * scale)
            entry.update(animation=f"colliders/{path.stem}.pc2", animation_fps=fps)
    elif shape == "PLANE":
        axis = shapes.flat_axis(local)
        entry.update(point=list(centre), normal=list(rotation[:, axis]))
    elif shape == "SPHERE":
        radius = np.linalg.norm(local - centre_local, axis=1).max() if settings.shape == "AUTO" else extent.max() / 2
        entry.update(center=list(centre), radius=float(radius))
    elif shape == "BOX":
        entry.update(center=list(centre), size=list(extent), rotation=_degrees(rotation))
    else:
        entry.update(center=list(centre), radius=float(max(extent[0], extent[1]) / 2), height=float(extent[2]),
                     axis=list(rotation[:, 2]))  # fmt: skip
    if any(np.abs(matrix - rest).max() > 1e-9 for matrix in matrices):
        entry["keyframes"] = _keyframes(obj.name, matrices, centre, fps)
    return entry


def _keyframes(name: str, matrices: list[np.ndarray], centre: np.ndarray, fps: float) -> list[dict]:
    """A pose per frame: the centre carried by the object's motion, and the rotation since the first frame."""
    rest = matrices[0]
    rest_rotation, rest_scale = _rotation_and_scale(rest)
    offset = rest_rotation.T @ (centre - rest[:3, 3])  # the centre in the object's unscaled frame
    keys = []
    for k, matrix in enumerate(matrices):
        rotation, scale = _rotation_and_scale(matrix)
        if np.abs(scale - rest_scale).max() > 1e-6 * rest_scale.max():
            raise ExportError(f"collider {name!r}: its scale is animated, and clothsim's colliders keep their size")
        keys.append({"t": k / fps, "center": list(matrix[:3, 3] + rotation @ offset),
                     "rotation": _degrees(rotation @ rest_rotation.T)})  # fmt: skip
    return keys


def _body(context, obj) -> tuple[dict, np.ndarray]:
    settings = obj.clothsim
    rest = _matrix(obj)
    rotation, scale = _rotation_and_scale(rest)
    local = _vertices(obj.evaluated_get(context.evaluated_depsgraph_get()).data) * scale
    shape = settings.shape if settings.shape != "AUTO" else ("SPHERE" if shapes.recognise(local) == "SPHERE" else "BOX")
    if shape not in ("SPHERE", "BOX"):
        raise ExportError(f"rigid body {obj.name!r}: clothsim's bodies are spheres and boxes, not {shape.lower()}")
    low, high = local.min(axis=0), local.max(axis=0)
    centre = rest[:3, 3] + rotation @ (0.5 * (low + high))
    body = {"type": shape.lower(), "center": list(centre), "rotation": _degrees(rotation),
            "friction": settings.friction, "restitution": settings.restitution}  # fmt: skip
    if settings.mass > 0:
        body["mass"] = settings.mass
    if shape == "SPHERE":
        body["radius"] = float((high - low).max() / 2)
    else:
        body["size"] = list(high - low)
    return body, centre
