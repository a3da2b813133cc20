"""The rectangular cloth grid builder."""

import numpy as np

from clothsim.core.linalg import rotation_matrix_xyz
from clothsim.geometry.mesh import TriangleMesh


def build_grid(
    resolution: tuple[int, int],
    size: tuple[float, float],
    *,
    center: tuple[float, float, float] = (0.0, 0.0, 0.0),
    rotation: tuple[float, float, float] = (0.0, 0.0, 0.0),
) -> TriangleMesh:
    """Build an ``nx x ny`` grid of particles with two triangles per cell.

    Vertex ``i + nx*j`` (i along x, j along y) sits at ``((i/(nx-1) - 0.5) sx, (j/(ny-1) - 0.5) sy, 0)``
    before it is rotated about x, then y, then z by ``rotation`` [deg] and moved to ``center`` [m].
    Each cell (i, j) gives triangles (a, b, c) and (a, c, d) with a = (i, j), b = (i+1, j),
    c = (i+1, j+1), d = (i, j+1): counter-clockwise seen from +z before rotation.

    Args:
        resolution: Particles along x and y, each >= 2.
        size: Side lengths along x and y [m].
        center: Where the grid's centre goes [m].
        rotation: Rotation angles about x, y, z [deg].
    """
    nx, ny = resolution
    if nx < 2 or ny < 2:
        raise ValueError(f"grid resolution must be at least 2 x 2, got {nx} x {ny}")
    u = np.linspace(0.0, 1.0, nx)
    v = np.linspace(0.0, 1.0, ny)
    uu, vv = np.meshgrid(u, v, indexing="xy")  # row j, column i -> flat index i + nx*j
    uv = np.stack([uu.ravel(), vv.ravel()], axis=1)
    flat = np.zeros((nx * ny, 3))
    flat[:, 0] = (uv[:, 0] - 0.5) * size[0]
    flat[:, 1] = (uv[:, 1] - 0.5) * size[1]
    x = flat @ rotation_matrix_xyz(rotation).T + np.asarray(center, dtype=np.float64)

    i, j = np.meshgrid(np.arange(nx - 1), np.arange(ny - 1), indexing="xy")
    a = (i + nx * j).ravel()
    b, c, d = a + 1, a + 1 + nx, a + nx
    triangles = np.stack([np.stack([a, b, c], 1), np.stack([a, c, d], 1)], axis=1).reshape(-1, 3)
    return TriangleMesh(x=x, triangles=triangles, uv=uv, grid_resolution=(nx, ny))
