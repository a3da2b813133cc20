"""OBJ sequence: one Wavefront OBJ per state, with UVs and vertex normals."""

from pathlib import Path

import numpy as np

from clothsim.geometry.mesh import vertex_normals
from clothsim.io.atomic import atomic_write
from clothsim.io.trajectory import Trajectory


def write_obj_sequence(out_dir: str | Path, trajectory: Trajectory) -> list[Path]:
    """Write ``obj/frame_KKKK.obj`` for every state K = 0..frames (0 is the initial state).

    Positions are in metres, Z up, as simulated; faces are counter-clockwise from the front and
    index vertex, UV and normal alike (``f a/a/a``).
    """
    folder = Path(out_dir) / "obj"
    count = len(trajectory.x_rest)
    uv_block = ("vt %.6f %.6f\n" * count) % tuple(trajectory.uv.ravel())
    corners = np.repeat(trajectory.triangles.astype(np.int64) + 1, 3, axis=1)  # 1-based v/vt/vn
    face_block = ("f %d/%d/%d %d/%d/%d %d/%d/%d\n" * len(corners)) % tuple(corners.ravel())
    paths = []
    for frame, x in enumerate(trajectory.x):
        positions = x.astype(np.float64)
        normals = vertex_normals(positions, trajectory.triangles)
        path = folder / f"frame_{frame:04d}.obj"
        with atomic_write(path) as stream:
            stream.write(f"# clothsim frame {frame}, t = {trajectory.t[frame]:.6f} s, units m, Z up\n")
            stream.write(("v %.6f %.6f %.6f\n" * count) % tuple(positions.ravel()))
            stream.write(uv_block)
            stream.write(("vn %.6f %.6f %.6f\n" * count) % tuple(normals.ravel()))
            stream.write(face_block)
        paths.append(path)
    return paths
