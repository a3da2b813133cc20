"""OBJ sequence: one Wavefront OBJ per state, with UVs and vertex normals."""

from pathlib import Path

import numpy as np

from clothsim.geometry.mesh import vertex_normals
from clothsim.io.atomic import atomic_write
from clothsim.sim.recording import Animation


def write_obj(path: Path, x: np.ndarray, triangles: np.ndarray, uv: np.ndarray, *, comment: str = "") -> Path:
    """Write one OBJ with positions [m] (Z up, as simulated), UVs and area-weighted vertex normals."""
    count = len(x)
    positions = np.asarray(x, dtype=np.float64)
    normals = vertex_normals(positions, triangles)
    corners = np.repeat(np.asarray(triangles, dtype=np.int64) + 1, 3, axis=1)  # 1-based v/vt/vn
    with atomic_write(path) as stream:
        stream.write(f"# {comment}\n" if comment else "")
        stream.write(("v %.6f %.6f %.6f\n" * count) % tuple(positions.ravel()))
        stream.write(("vt %.6f %.6f\n" * count) % tuple(np.asarray(uv, dtype=np.float64).ravel()))
        stream.write(("vn %.6f %.6f %.6f\n" * count) % tuple(normals.ravel()))
        stream.write(("f %d/%d/%d %d/%d/%d %d/%d/%d\n" * len(corners)) % tuple(corners.ravel()))
    return path


def write_obj_sequence(out_dir: str | Path, animation: Animation) -> list[Path]:
    """Write ``obj/frame_KKKK.obj`` for every state K = 0..frames (0 is the initial state).

    Faces are counter-clockwise from the front and index vertex, UV and normal alike (``f a/a/a``).
    """
    trajectory = animation.trajectory
    folder = Path(out_dir) / "obj"
    return [
        write_obj(
            folder / f"frame_{frame:04d}.obj",
            x,
            trajectory.triangles,
            trajectory.uv,
            comment=f"clothsim frame {frame}, t = {trajectory.t[frame]:.6f} s, units m, Z up",
        )  # fmt: skip
        for frame, x in enumerate(trajectory.x)
    ]
