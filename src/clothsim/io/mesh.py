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
    mesh = _load(path, process=True)
    vertices = np.asarray(mesh.vertices, dtype=np.float64)
    triangles = np.asarray(mesh.faces, dtype=np.int32)
    problem = mesh_problem(vertices, triangles)
    if problem:
        raise SceneError(f"{path}: {problem}")
    return vertices, triangles


def read_mesh_in_file_order(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Return ``(vertices (V, 3), triangles (T, 3) int32)`` with every vertex the file lists, in its order (the
    order a point cache of the mesh follows); polygons triangulated, nothing merged.

    Raises:
        SceneError: as ``read_mesh``.
    """
    mesh = _load(path, process=False, maintain_order=True)
    return np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.int32)


def read_cloth_mesh(path: str | Path) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """Return the cloth in a mesh file (OBJ with or without vt, STL, PLY) with its per-corner UVs.

    Polygons are triangulated and vertices merged by exact position, so a UV seam (one position with
    two texture coordinates) does not split the cloth; the texture coordinates stay per corner. Merged
    vertices keep the order in which the file first lists them.

    Returns:
        ``(vertices (V, 3) float64 [file units], triangles (T, 3) int32, corner_uv (T, 3, 2) float64)``;
        ``corner_uv`` is None when the file has no texture coordinates.

    Raises:
        SceneError: The file is missing, unreadable, holds no triangles, or has a non-finite vertex or a
            degenerate or non-manifold triangle; the message names the file and the triangle (as
            ``read_mesh``).
    """
    mesh = _load(path, process=False)  # unprocessed: trimesh's own merging would throw the uv away
    file_vertices = np.asarray(mesh.vertices, dtype=np.float64)
    faces = np.asarray(mesh.faces, dtype=np.int64)
    uv = getattr(mesh.visual, "uv", None)
    corner_uv = None
    if uv is not None and len(uv) == len(file_vertices):
        corner_uv = np.asarray(uv, dtype=np.float64)[faces]

    # merge by position (+ 0.0 makes -0.0 and 0.0 one position), numbered by first appearance
    _, first, inverse = np.unique(file_vertices + 0.0, axis=0, return_index=True, return_inverse=True)
    rank = np.empty(len(first), dtype=np.int64)
    rank[np.argsort(first, kind="stable")] = np.arange(len(first))
    vertices = file_vertices[np.sort(first)]
    triangles = rank[inverse.ravel()][faces].astype(np.int32)
    problem = mesh_problem(vertices, triangles)
    if problem:
        raise SceneError(f"{path}: {problem}")
    return vertices, triangles, corner_uv


def _load(path: str | Path, *, process: bool, maintain_order: bool = False):
    """Return the trimesh of a mesh file with at least one triangle and finite vertices.

    Raises:
        SceneError: The file is missing or unreadable, holds no triangles, or has a non-finite vertex.
    """
    import trimesh

    try:
        # an OBJ's texture seams would split its vertices unless it keeps the file's order
        order = {"maintain_order": True} if maintain_order and Path(path).suffix.lower() == ".obj" else {}
        mesh = trimesh.load(Path(path), force="mesh", process=process, **order)
    except Exception as error:  # trimesh raises many kinds for malformed files
        raise SceneError(f"{path}: cannot read mesh: {error}") from None
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise SceneError(f"{path}: the file holds no triangles")
    vertices = np.asarray(mesh.vertices)
    if not np.isfinite(vertices).all():
        bad = int(np.flatnonzero(~np.isfinite(vertices).all(axis=1))[0])
        raise SceneError(f"{path}: vertex {bad} is not finite")
    return mesh
