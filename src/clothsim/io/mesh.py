"""Reading triangle meshes (OBJ, STL, PLY) with trimesh."""

from pathlib import Path

import numpy as np

from clothsim.core.errors import SceneError


def read_mesh(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Return ``(vertices (V, 3) float64 [file units], triangles (T, 3) int32)`` of a mesh file.

    Polygons are triangulated and duplicate vertices merged (so that a closed OBJ with UV seams is
    recognised as closed).

    Raises:
        SceneError: The file is missing, unreadable, or holds no triangles; the message names it.
    """
    import trimesh

    try:
        mesh = trimesh.load(Path(path), force="mesh", process=True)
    except Exception as error:  # trimesh raises many kinds for malformed files
        raise SceneError(f"{path}: cannot read mesh: {error}") from None
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise SceneError(f"{path}: the file holds no triangles")
    vertices = np.asarray(mesh.vertices, dtype=np.float64)
    if not np.isfinite(vertices).all():
        raise SceneError(f"{path}: a vertex is not finite")
    return vertices, np.asarray(mesh.faces, dtype=np.int32)
