"""TriangleMesh and free functions on plain (x, triangles) arrays."""

from dataclasses import dataclass

import numpy as np

from clothsim.core.types import FloatArray, IndexArray, Vec3Array, frozen


@dataclass(frozen=True)
class TriangleMesh:
    """A triangle mesh with read-only arrays.

    Attributes:
        x: Vertex positions [m], shape (N, 3), float64.
        triangles: Vertex indices, counter-clockwise seen from the front, shape (T, 3), int32.
        uv: Texture coordinates, shape (N, 2), float64; u runs along the cloth's warp.
        grid_resolution: ``(nx, ny)`` when the mesh is a grid with vertex ``i + nx*j``, else None.
    """

    x: Vec3Array
    triangles: IndexArray
    uv: FloatArray
    grid_resolution: tuple[int, int] | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "x", frozen(self.x, np.float64).reshape(-1, 3))
        object.__setattr__(self, "triangles", frozen(self.triangles, np.int32).reshape(-1, 3))
        object.__setattr__(self, "uv", frozen(self.uv, np.float64).reshape(-1, 2))

    @property
    def vertex_count(self) -> int:
        return len(self.x)


def triangle_normals(x: Vec3Array, triangles: IndexArray) -> Vec3Array:
    """Return each triangle's normal scaled by twice its area [m^2], shape (T, 3)."""
    a, b, c = x[triangles[:, 0]], x[triangles[:, 1]], x[triangles[:, 2]]
    return np.cross(b - a, c - a)


def triangle_areas(x: Vec3Array, triangles: IndexArray) -> FloatArray:
    """Return each triangle's area [m^2], shape (T,)."""
    return 0.5 * np.linalg.norm(triangle_normals(x, triangles), axis=1)


def vertex_normals(x: Vec3Array, triangles: IndexArray) -> Vec3Array:
    """Return area-weighted unit vertex normals, shape (N, 3); (0, 0, 1) where a vertex has no area."""
    weighted = triangle_normals(x, triangles)
    normals = np.zeros_like(x, dtype=np.float64)
    for corner in range(3):
        np.add.at(normals, triangles[:, corner], weighted)
    length = np.linalg.norm(normals, axis=1)
    normals[length == 0] = (0.0, 0.0, 1.0)
    length[length == 0] = 1.0
    return normals / length[:, None]


def lumped_vertex_area(x: Vec3Array, triangles: IndexArray) -> FloatArray:
    """Return a third of the area of every triangle around each vertex [m^2], shape (N,)."""
    area = np.zeros(len(x))
    third = triangle_areas(x, triangles) / 3.0
    for corner in range(3):
        np.add.at(area, triangles[:, corner], third)
    return area
