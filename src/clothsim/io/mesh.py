"""Reading triangle meshes (OBJ, STL, PLY) with trimesh."""

from pathlib import Path

import numpy as np

from clothsim.core.errors import SceneError
from clothsim.geometry.distance_field import mesh_problem


def read_mesh(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Return ``(vertices (V, 3) float64 [file units], triangles (T, 3) int32)`` of a mesh file.

    Polygons are triangulated and duplicate vertices merged (so that a closed OBJ with UV seams is
    recognised as closed).

    Raises:
        SceneError: The file is missing, unreadable, holds no triangles, or has a degenerate or
            non-manifold triangle; the message names the file and the triangle.
    """
    import trimesh

    try:
        mesh = trimesh.load(Path(path), force="mesh", process=True)
    except Exception as error:  # trimesh raises many kinds for malformed files
        raise SceneError(f"{path}: cannot read mesh: {error}") from None
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise SceneError(f"{path}: the file holds no triangles")
    vertices = np.asarray(mesh.vertices, dtype=np.float64)
    triangles = np.asarray(mesh.faces, dtype=np.int32)
    if not np.isfinite(vertices).all():
        bad = int(np.flatnonzero(~np.isfinite(vertices).all(axis=1))[0])
        raise SceneError(f"{path}: vertex {bad} is not finite")
    problem = mesh_problem(vertices, triangles)
    if problem:
        raise SceneError(f"{path}: {problem}")
    return vertices, triangles
