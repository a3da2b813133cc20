"""OBJ sequence: one Wavefront OBJ per state, with UVs and vertex normals."""

from pathlib import Path

import numpy as np

from clothsim.geometry.mesh import vertex_normals
from clothsim.geometry.weld import Weld
from clothsim.io.atomic import atomic_write
from clothsim.sim.recording import Animation


def write_obj(
    path: Path, x: np.ndarray, triangles: np.ndarray, uv: np.ndarray, *, weld: Weld | None = None, comment: str = ""
) -> Path:
    """Write one OBJ with positions [m] (Z up, as simulated), UVs and area-weighted vertex normals.

    With ``weld``, each set of stitched particles is one ``v`` (and ``vn``) at their mean, while every particle
    keeps its own ``vt``: faces read ``f point/particle/point``.
    """
    triangles = np.asarray(triangles, dtype=np.int64)
    points = np.asarray(x, dtype=np.float64) if weld is None else weld.points(x)
    faces = triangles if weld is None else weld.faces
    normals = vertex_normals(points, faces)
    corners = np.stack([faces + 1, triangles + 1, faces + 1], axis=2)  # 1-based v/vt/vn
    with atomic_write(path) as stream:
        stream.write(f"# {comment}\n" if comment else "")
        stream.write(("v %.6f %.6f %.6f\n" * len(points)) % tuple(points.ravel()))
        stream.write(("vt %.6f %.6f\n" * len(uv)) % tuple(np.asarray(uv, dtype=np.float64).ravel()))
        stream.write(("vn %.6f %.6f %.6f\n" * len(points)) % tuple(normals.ravel()))
        stream.write(("f %d/%d/%d %d/%d/%d %d/%d/%d\n" * len(corners)) % tuple(corners.ravel()))
    return path


def write_obj_sequence(out_dir: str | Path, animation: Animation) -> list[Path]:
    """Write ``obj/frame_KKKK.obj`` for every state K = 0..frames (0 is the initial state).

    Faces are counter-clockwise from the front. Stitched particles are welded into one vertex, each keeping its
    own UV (``f v/vt/vn``; ``f a/a/a`` where nothing is stitched).
    """
    trajectory = animation.trajectory
    weld = trajectory.welded
    folder = Path(out_dir) / "obj"
    return [
        write_obj(
            folder / f"frame_{frame:04d}.obj",
            x,
            trajectory.triangles,
            trajectory.uv,
            weld=weld,
            comment=f"clothsim frame {frame}, t = {trajectory.t[frame]:.6f} s, units m, Z up",
        )  # fmt: skip
        for frame, x in enumerate(trajectory.x)
    ]
