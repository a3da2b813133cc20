"""Write the mannequin the garment scenes dress (src/clothsim/scenes/meshes/mannequin*): a closed body mesh and its
animations. Run once; the files are committed. Needs scikit-image and fast-simplification besides clothsim.

The body is a smooth union of ellipsoids and capsules (pelvis, belly, chest, neck, head, arms, hands, legs, feet)
around a small skeleton, 1.75 m tall, standing on z = 0 and facing -y, arms 25 deg out from its sides. Its surface
is the zero level of that distance field (marching cubes, 1 cm cells), decimated to 3,000 triangles. Every
vertex is skinned to its nearest bones (linear-blend skinning, weights falling off as distance^-8 over the three
nearest), and each animation poses the skeleton at 30 samples a second for 3 s:
- ``idle``: breathing and a slow sway;
- ``walk``: standing for 0.5 s, then walking in place, a stride every 1.1 s (hips, knees, ankles, arms swinging against the legs, the pelvis
  bobbing and turning);
- ``raise_arms``: both arms raised from the sides to 70 deg above horizontal over 1.5 s, then held.

Files: ``mannequin.obj`` (the rest pose, vertices in cache order), ``mannequin_{idle,walk,raise_arms}.pc2`` and
``mannequin_walk.abc`` (the walk again, as the Alembic object ``/body``, Y up, as Alembic's writers do).
"""

import importlib
import shutil
import tempfile
from pathlib import Path

import numpy as np

from clothsim.core.linalg import rotation_matrix_xyz
from clothsim.io.animation import AXES_Y_UP
from clothsim.io.obj import write_obj
from clothsim.io.pointcache import write_pc2
from clothsim.sim.recording import Animation, Trajectory

OUT = Path(__file__).resolve().parent.parent / "src" / "clothsim" / "scenes" / "meshes"
FPS, DURATION, CELL, TRIANGLES, BLEND = 30, 3.0, 0.01, 3000, 0.025

# joints: name -> (parent, rest position [m])
JOINTS = {
    "pelvis": (None, (0.0, 0.0, 0.95)),
    "spine": ("pelvis", (0.0, 0.0, 1.1)),
    "chest": ("spine", (0.0, 0.0, 1.3)),
    "neck": ("chest", (0.0, 0.0, 1.47)),
    "head": ("neck", (0.0, 0.0, 1.58)),
    "crown": ("head", (0.0, 0.0, 1.72)),
}
for side, sign in (("l", 1.0), ("r", -1.0)):
    out = np.radians(25.0)
    shoulder = np.array([0.19 * sign, 0.0, 1.42])
    down = np.array([np.sin(out) * sign, 0.0, -np.cos(out)])
    JOINTS |= {
        f"shoulder_{side}": ("chest", tuple(shoulder)),
        f"elbow_{side}": (f"shoulder_{side}", tuple(shoulder + 0.29 * down)),
        f"wrist_{side}": (f"elbow_{side}", tuple(shoulder + 0.55 * down)),
        f"hip_{side}": ("pelvis", (0.09 * sign, 0.0, 0.9)),
        f"knee_{side}": (f"hip_{side}", (0.09 * sign, 0.0, 0.5)),
        f"ankle_{side}": (f"knee_{side}", (0.09 * sign, 0.0, 0.09)),
    }
# bones for skinning: (the joint that moves it, its start joint, its end joint)
BONES = [("pelvis", "pelvis", "spine"), ("spine", "spine", "chest"), ("chest", "chest", "neck"), ("neck", "neck", "head"),
         ("head", "head", "crown")]
for side in "lr":
    BONES += [(f"shoulder_{side}", f"shoulder_{side}", f"elbow_{side}"), (f"elbow_{side}", f"elbow_{side}", f"wrist_{side}"),
              (f"hip_{side}", f"hip_{side}", f"knee_{side}"), (f"knee_{side}", f"knee_{side}", f"ankle_{side}")]  # fmt: skip


def joint(name) -> np.ndarray:
    return np.array(JOINTS[name][1])


def body_distance(p: np.ndarray) -> np.ndarray:
    """Signed distance (approximately) to the body's surface, negative inside [m]; p has shape (..., 3)."""
    shapes = [
        _ellipsoid(p, (0.0, 0.0, 0.93), (0.17, 0.12, 0.13)),  # pelvis
        _ellipsoid(p, (0.0, 0.0, 1.12), (0.14, 0.1, 0.15)),  # belly
        _ellipsoid(p, (0.0, 0.0, 1.32), (0.17, 0.11, 0.15)),  # chest
        _capsule(p, joint("neck") - (0, 0, 0.05), joint("head"), 0.05),
        _ellipsoid(p, (0.0, -0.01, 1.66), (0.08, 0.095, 0.115)),  # head
    ]
    for side in "lr":
        shapes += [
            _capsule(p, joint(f"shoulder_{side}"), joint(f"elbow_{side}"), 0.045),
            _capsule(p, joint(f"elbow_{side}"), joint(f"wrist_{side}"), 0.036),
            _ellipsoid(p, joint(f"wrist_{side}") + 0.08 * (joint(f"wrist_{side}") - joint(f"elbow_{side}")) / 0.26,
                       (0.03, 0.045, 0.07)),  # a hand  # fmt: skip
            _capsule(p, joint(f"hip_{side}"), joint(f"knee_{side}"), 0.075),
            _capsule(p, joint(f"knee_{side}"), joint(f"ankle_{side}"), 0.05),
            _capsule(p, joint(f"ankle_{side}") + (0, 0.02, -0.04), joint(f"ankle_{side}") + (0, -0.14, -0.05), 0.04),
        ]
    distance = shapes[0]
    for other in shapes[1:]:  # polynomial smooth minimum (Quilez): blends within BLEND of a seam
        h = np.clip(0.5 + 0.5 * (other - distance) / BLEND, 0.0, 1.0)
        distance = other + (distance - other) * h - BLEND * h * (1.0 - h)
    return distance


def _ellipsoid(p, center, radii):
    q = (p - np.asarray(center)) / np.asarray(radii)
    return (np.linalg.norm(q, axis=-1) - 1.0) * min(radii)


def _capsule(p, a, b, radius):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    s = np.clip(((p - a) @ (b - a)) / ((b - a) @ (b - a)), 0.0, 1.0)
    return np.linalg.norm(p - (a + s[..., None] * (b - a)), axis=-1) - radius


def surface() -> tuple[np.ndarray, np.ndarray]:
    from fast_simplification import simplify
    from skimage.measure import marching_cubes

    # the grid is offset so that no node lies on the surface: a vertex there comes out twice, and the decimation
    # then tears the mesh
    lo, hi = np.array([-0.5, -0.3, -0.1]) + 0.00123, np.array([0.5, 0.3, 1.85])
    axes = [np.arange(lo[k], hi[k] + CELL, CELL) for k in range(3)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1)
    vertices, faces, _, _ = marching_cubes(body_distance(grid), level=0.0, spacing=(CELL, CELL, CELL))
    vertices, faces = simplify(vertices + lo, faces.astype(np.int64), target_count=TRIANGLES)
    return np.asarray(vertices, dtype=np.float64), np.asarray(faces, dtype=np.int32)  # outward, as marching cubes


def skin_weights(vertices: np.ndarray) -> np.ndarray:
    """(V, bones): each vertex on its three nearest bones, weights ~ distance^-8 (sharp enough that raising an arm
    leaves the head), summing to 1."""
    distance = np.stack([_capsule(vertices, joint(a), joint(b), 0.0) for _, a, b in BONES], axis=1)
    order = np.argsort(distance, axis=1)
    weights = np.zeros_like(distance)
    rows = np.arange(len(vertices))[:, None]
    weights[rows, order[:, :3]] = np.maximum(distance[rows, order[:, :3]], 1e-3) ** -8.0
    weights[distance > 2.0 * distance.min(axis=1, keepdims=True) + 0.01] = 0.0  # a bone twice as far: none
    return weights / weights.sum(axis=1, keepdims=True)


def pose(angles: dict[str, tuple[float, float, float]], lift: float = 0.0) -> dict[str, np.ndarray]:
    """World 4x4 transform of every joint for local rotations [deg] (x, then y, then z) about the joints, the whole
    body raised by ``lift`` [m]."""
    world = {}
    for name, (parent, position) in JOINTS.items():
        local = np.eye(4)
        local[:3, :3] = rotation_matrix_xyz(angles.get(name, (0.0, 0.0, 0.0)))
        pivot = np.asarray(position)
        local[:3, 3] = pivot - local[:3, :3] @ pivot
        base = world[parent] if parent else np.eye(4)
        if parent is None:
            base = base.copy()
            base[2, 3] += lift
        world[name] = base @ local
    return world


def deform(vertices, weights, transforms) -> np.ndarray:
    moved = np.zeros_like(vertices)
    for b, (name, _, _) in enumerate(BONES):
        m = transforms[name]
        moved += weights[:, b : b + 1] * (vertices @ m[:3, :3].T + m[:3, 3])
    return moved


def idle(t):
    breath, sway = np.sin(2 * np.pi * t / 4.0), np.sin(2 * np.pi * t / 3.0)
    return pose({"pelvis": (0.0, 1.5 * sway, 0.0), "spine": (-1.5 * breath, -1.0 * sway, 0.0),
                 "chest": (-1.0 * breath, 0.0, 0.0), "shoulder_l": (0.0, 2.0 * sway, 0.0),
                 "shoulder_r": (0.0, 2.0 * sway, 0.0)})  # fmt: skip


def walk(t, period=1.1, start=0.5):
    phase = 2 * np.pi * max(0.0, t - start) / period
    ramp = min(1.0, max(0.0, t - start) / 0.5)  # standing still for ``start`` [s], then into the stride over 0.5 s
    swing = ramp * np.sin(phase)
    angles = {"pelvis": (0.0, 0.0, 4.0 * swing), "chest": (0.0, 0.0, -6.0 * swing)}
    for side, sign in (("l", 1.0), ("r", -1.0)):
        s = sign * swing  # the left leg forward (-y) when swing > 0
        knee = ramp * 25.0 * (1.0 + np.sin(phase * sign + np.pi / 2 * sign))  # bends as the leg swings through
        angles |= {f"hip_{side}": (25.0 * s, 0.0, 0.0), f"knee_{side}": (-knee, 0.0, 0.0),
                   f"ankle_{side}": (0.5 * knee - 10.0 * s, 0.0, 0.0), f"shoulder_{side}": (-20.0 * s, 0.0, 0.0),
                   f"elbow_{side}": (10.0 * ramp + 10.0 * max(0.0, -s), 0.0, 0.0)}  # fmt: skip
    return pose(angles, lift=-0.015 * ramp * abs(np.sin(phase)))


def raise_arms(t):
    up = 0.5 - 0.5 * np.cos(np.pi * min(1.0, t / 1.5))  # eased from 0 to 1 over 1.5 s
    return pose({"shoulder_l": (0.0, -135.0 * up, 0.0), "shoulder_r": (0.0, 135.0 * up, 0.0),
                 "elbow_l": (0.0, -10.0 * up, 0.0), "elbow_r": (0.0, 10.0 * up, 0.0)})  # fmt: skip


def _alembic(path: Path, frames: np.ndarray, triangles: np.ndarray) -> None:
    from alembic3d import Abc, AbcCoreAbstract, AbcGeom

    imath = next(importlib.import_module(n) for n in ("imath", "Imath") if importlib.util.find_spec(n))
    archive = Abc.OArchive(str(path))
    sampling = archive.addTimeSampling(AbcCoreAbstract.TimeSampling(1.0 / FPS, 0.0))
    mesh = AbcGeom.OPolyMesh(archive.getTop(), "body", sampling)
    clockwise = triangles[:, [0, 2, 1]].ravel()
    indices, counts = imath.IntArray(len(clockwise)), imath.IntArray(len(triangles))
    for k, value in enumerate(clockwise.tolist()):
        indices[k] = value
    for k in range(len(triangles)):
        counts[k] = 3
    for x in frames:
        positions = imath.V3fArray(len(x))
        for k, (a, b, c) in enumerate((x @ AXES_Y_UP.T).tolist()):
            positions[k] = imath.V3f(a, b, c)
        mesh.getSchema().set(AbcGeom.OPolyMeshSchemaSample(positions, indices, counts))
    del mesh, archive


if __name__ == "__main__":
    OUT.mkdir(parents=True, exist_ok=True)
    vertices, triangles = surface()
    weights = skin_weights(vertices)
    write_obj(OUT / "mannequin.obj", vertices, triangles, np.zeros((len(vertices), 2)),
              comment="clothsim mannequin, rest pose, metres, Z up (scripts/make_mannequin.py)")  # fmt: skip
    times = np.arange(int(round(DURATION * FPS)) + 1) / FPS
    for name, clip in (("idle", idle), ("walk", walk), ("raise_arms", raise_arms)):
        frames = np.stack([deform(vertices, weights, clip(t)) for t in times]).astype(np.float32)
        none = np.zeros((len(times), 0, 3))
        trajectory = Trajectory(x=frames, t=times, triangles=triangles, x_rest=vertices, uv=np.zeros((len(vertices), 2)),
                                scene="", colliders_x=none, colliders_q=none[..., :0], bodies_x=none,
                                bodies_q=none[..., :0])  # fmt: skip
        with tempfile.TemporaryDirectory() as folder:
            pc2, _ = write_pc2(folder, Animation(name=f"mannequin_{name}", trajectory=trajectory, fps=FPS, colliders=()))
            shutil.copy(pc2, OUT / pc2.name)
        if name == "walk":
            _alembic(OUT / "mannequin_walk.abc", frames, triangles)
        print(f"{name}: {len(times)} samples")
    print(f"mannequin: {len(vertices)} vertices, {len(triangles)} triangles -> {OUT}")
