"""Sampled distance fields of triangle meshes: exact distances at grid nodes, sign by winding number."""

from dataclasses import dataclass

import numpy as np
from numba import njit, prange

from clothsim.core.types import FloatArray, IndexArray


@dataclass(frozen=True, eq=False)
class DistanceField:
    """Distances to a mesh sampled on a regular grid in the mesh's frame.

    Attributes:
        values: Distance at node (i, j, k) [m], shape (nx, ny, nz); negative inside when ``signed``.
        origin: Position of node (0, 0, 0) [m].
        spacing: Node spacing [m]. Between nodes the field is interpolated trilinearly: its error is at
            most about half the spacing near sharp edges and far less on smooth parts.
        signed: True for a closed mesh (inside is negative), False for an open one (distance >= 0,
            collided from both sides).
        margin: Distance from the grid's boundary to the mesh's bounding box [m].
    """

    values: FloatArray
    origin: FloatArray
    spacing: float
    signed: bool
    margin: float


def is_closed(triangles: IndexArray) -> bool:
    """Return True when every edge is shared by exactly two triangles (a watertight mesh)."""
    edges = np.sort(np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    return bool(len(counts)) and bool(np.all(counts == 2))


def build_distance_field(
    vertices: FloatArray, triangles: IndexArray, *, resolution: int = 64, margin: float | None = None
) -> DistanceField:
    """Sample the distance to a mesh on a grid of about ``resolution`` nodes along its longest side.

    Args:
        vertices: Vertex positions [m], shape (V, 3).
        triangles: Vertex indices, shape (T, 3); a closed mesh gets a signed field.
        resolution: Nodes along the longest side of the bounding box (>= 8).
        margin: Empty space kept around the bounding box [m]; default 4 node spacings.
    """
    vertices = np.ascontiguousarray(vertices, dtype=np.float64)
    triangles = np.ascontiguousarray(triangles, dtype=np.int64)
    low, high = vertices.min(axis=0), vertices.max(axis=0)
    spacing = float(np.max(high - low)) / (max(resolution, 8) - 1)
    if not spacing > 0.0:
        raise ValueError("the mesh has no extent")
    margin = 4.0 * spacing if margin is None else float(margin)
    origin = low - margin
    shape = tuple(int(n) for n in np.ceil((high - low + 2.0 * margin) / spacing).astype(int) + 1)
    signed = is_closed(triangles)
    values = np.empty(shape)
    _sample_kernel(vertices, triangles, origin, spacing, signed, values)
    return DistanceField(values=values, origin=origin, spacing=spacing, signed=signed, margin=margin)


@njit(cache=True)
def point_triangle_distance_squared(px, py, pz, a, b, c):
    """Squared distance from p to triangle (a, b, c), by the Voronoi regions of Ericson (2004) 5.1.5."""
    abx, aby, abz = b[0] - a[0], b[1] - a[1], b[2] - a[2]
    acx, acy, acz = c[0] - a[0], c[1] - a[1], c[2] - a[2]
    apx, apy, apz = px - a[0], py - a[1], pz - a[2]
    d1 = abx * apx + aby * apy + abz * apz
    d2 = acx * apx + acy * apy + acz * apz
    if d1 <= 0.0 and d2 <= 0.0:
        qx, qy, qz = a[0], a[1], a[2]
    else:
        bpx, bpy, bpz = px - b[0], py - b[1], pz - b[2]
        d3 = abx * bpx + aby * bpy + abz * bpz
        d4 = acx * bpx + acy * bpy + acz * bpz
        cpx, cpy, cpz = px - c[0], py - c[1], pz - c[2]
        d5 = abx * cpx + aby * cpy + abz * cpz
        d6 = acx * cpx + acy * cpy + acz * cpz
        vc = d1 * d4 - d3 * d2
        vb = d5 * d2 - d1 * d6
        va = d3 * d6 - d5 * d4
        if d3 >= 0.0 and d4 <= d3:
            qx, qy, qz = b[0], b[1], b[2]
        elif d6 >= 0.0 and d5 <= d6:
            qx, qy, qz = c[0], c[1], c[2]
        elif vc <= 0.0 and d1 >= 0.0 and d3 <= 0.0:
            v = d1 / (d1 - d3)
            qx, qy, qz = a[0] + v * abx, a[1] + v * aby, a[2] + v * abz
        elif vb <= 0.0 and d2 >= 0.0 and d6 <= 0.0:
            w = d2 / (d2 - d6)
            qx, qy, qz = a[0] + w * acx, a[1] + w * acy, a[2] + w * acz
        elif va <= 0.0 and (d4 - d3) >= 0.0 and (d5 - d6) >= 0.0:
            w = (d4 - d3) / ((d4 - d3) + (d5 - d6))
            qx, qy, qz = b[0] + w * (c[0] - b[0]), b[1] + w * (c[1] - b[1]), b[2] + w * (c[2] - b[2])
        else:
            denom = 1.0 / (va + vb + vc)
            v, w = vb * denom, vc * denom
            qx = a[0] + abx * v + acx * w
            qy = a[1] + aby * v + acy * w
            qz = a[2] + abz * v + acz * w
    dx, dy, dz = px - qx, py - qy, pz - qz
    return dx * dx + dy * dy + dz * dz


@njit(cache=True)
def solid_angle(px, py, pz, a, b, c):
    """Signed solid angle of triangle (a, b, c) seen from p [sr]. Van Oosterom and Strackee (1983)."""
    ax, ay, az = a[0] - px, a[1] - py, a[2] - pz
    bx, by, bz = b[0] - px, b[1] - py, b[2] - pz
    cx, cy, cz = c[0] - px, c[1] - py, c[2] - pz
    la = np.sqrt(ax * ax + ay * ay + az * az)
    lb = np.sqrt(bx * bx + by * by + bz * bz)
    lc = np.sqrt(cx * cx + cy * cy + cz * cz)
    triple = ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)
    denominator = (
        la * lb * lc
        + (ax * bx + ay * by + az * bz) * lc
        + (ax * cx + ay * cy + az * cz) * lb
        + (bx * cx + by * cy + bz * cz) * la
    )
    return 2.0 * np.arctan2(triple, denominator)


@njit(cache=True, parallel=True)
def _sample_kernel(vertices, triangles, origin, spacing, signed, values):
    """Exact distance (and winding-number sign) at every node, by brute force over the triangles."""
    nx, ny, nz = values.shape
    for flat in prange(nx * ny * nz):
        i, rest = flat % nx, flat // nx
        j, k = rest % ny, rest // ny
        px, py, pz = origin[0] + i * spacing, origin[1] + j * spacing, origin[2] + k * spacing
        best = np.inf
        winding = 0.0
        for t in range(triangles.shape[0]):
            a, b, c = vertices[triangles[t, 0]], vertices[triangles[t, 1]], vertices[triangles[t, 2]]
            best = min(best, point_triangle_distance_squared(px, py, pz, a, b, c))
            if signed:
                winding += solid_angle(px, py, pz, a, b, c)
        distance = np.sqrt(best)
        values[i, j, k] = -distance if signed and abs(winding) > 2.0 * np.pi else distance
