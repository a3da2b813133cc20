"""Sampled distance fields of triangle meshes: exact distances near the surface, sign by ray parity."""

from dataclasses import dataclass

import numpy as np
from numba import njit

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


def mesh_problem(vertices: FloatArray, triangles: IndexArray) -> str | None:
    """Return the first defect that makes a mesh unusable as a collider, naming the triangle, or None.

    Defects: an index out of range, a degenerate (zero-area) triangle, and a non-manifold edge (shared
    by more than two triangles), which leaves inside and outside undefined.
    """
    if triangles.size and (triangles.min() < 0 or triangles.max() >= len(vertices)):
        bad = int(np.flatnonzero((triangles < 0).any(axis=1) | (triangles >= len(vertices)).any(axis=1))[0])
        return f"triangle {bad} refers to a vertex that does not exist"
    a, b, c = vertices[triangles[:, 0]], vertices[triangles[:, 1]], vertices[triangles[:, 2]]
    twice_area = np.linalg.norm(np.cross(b - a, c - a), axis=1)
    scale = max(float(np.ptp(vertices, axis=0).max()), 1e-300)
    degenerate = np.flatnonzero(twice_area <= 1e-14 * scale**2)
    if degenerate.size:
        return f"triangle {int(degenerate[0])} is degenerate (zero area)"
    edges = np.sort(np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
    _, inverse, counts = np.unique(edges, axis=0, return_inverse=True, return_counts=True)
    crowded = np.flatnonzero(counts[inverse.ravel()] > 2)
    if crowded.size:
        edge, triangle = edges[crowded[0]], int(crowded[0] % len(triangles))
        return f"triangle {triangle} has an edge ({edge[0]}, {edge[1]}) shared by more than two triangles"
    return None


def is_closed(triangles: IndexArray) -> bool:
    """Return True when every edge is shared by exactly two triangles (a watertight mesh)."""
    edges = np.sort(np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    return bool(len(counts)) and bool(np.all(counts == 2))


def build_distance_field(
    vertices: FloatArray,
    triangles: IndexArray,
    *,
    resolution: int = 64,
    band: float = 0.0,
) -> DistanceField:
    """Sample the distance to a mesh on a grid of ``resolution`` nodes along its longest side.

    Distances are exact at every node within ``band + 3 spacings`` of the surface (each triangle
    visits the nodes of its widened bounding box); farther nodes hold that band distance, a lower
    bound, which is all sphere tracing needs. For a closed mesh the sign comes from the parity of
    ray crossings along x, y and z (majority vote, robust to a ray grazing an edge).

    Args:
        vertices: Vertex positions [m], shape (V, 3).
        triangles: Vertex indices, shape (T, 3); degenerate triangles are ignored.
        resolution: Nodes along the longest side of the bounding box (>= 8).
        band: Extra exact width [m], e.g. the collider's thickness.
    """
    vertices = np.ascontiguousarray(vertices, dtype=np.float64)
    triangles = np.ascontiguousarray(triangles, dtype=np.int64)
    edge_a = vertices[triangles[:, 1]] - vertices[triangles[:, 0]]
    edge_b = vertices[triangles[:, 2]] - vertices[triangles[:, 0]]
    triangles = triangles[np.linalg.norm(np.cross(edge_a, edge_b), axis=1) > 0.0]
    if len(triangles) == 0:
        raise ValueError("the mesh has no triangle with area")
    low, high = vertices.min(axis=0), vertices.max(axis=0)
    spacing = float(np.max(high - low)) / (max(resolution, 8) - 1)
    margin = 4.0 * spacing
    origin = low - margin
    shape = tuple(int(n) for n in np.ceil((high - low + 2.0 * margin) / spacing).astype(int) + 1)
    width = band + 3.0 * spacing
    values = np.full(shape, width)
    _band_distances(vertices, triangles, origin, spacing, width, values)
    signed = is_closed(triangles)
    if signed:
        inside = np.zeros(shape, dtype=np.int8)
        for axis in range(3):
            _ray_parity(vertices, triangles, origin, spacing, axis, inside)
        values[inside >= 2] *= -1.0
    return DistanceField(values=values, origin=origin, spacing=spacing, signed=signed, margin=margin)


@njit(cache=True)
def _band_distances(vertices, triangles, origin, spacing, width, values):
    """values = min(values, exact distance) at every node within ``width`` of each triangle's box."""
    nx, ny, nz = values.shape
    for t in range(triangles.shape[0]):
        a, b, c = vertices[triangles[t, 0]], vertices[triangles[t, 1]], vertices[triangles[t, 2]]
        lo = np.empty(3, dtype=np.int64)
        hi = np.empty(3, dtype=np.int64)
        limit = (nx - 1, ny - 1, nz - 1)
        for d in range(3):
            low = min(a[d], b[d], c[d]) - width
            high = max(a[d], b[d], c[d]) + width
            lo[d] = max(int(np.ceil((low - origin[d]) / spacing)), 0)
            hi[d] = min(int(np.floor((high - origin[d]) / spacing)), limit[d])
        for k in range(lo[2], hi[2] + 1):
            for j in range(lo[1], hi[1] + 1):
                for i in range(lo[0], hi[0] + 1):
                    px, py, pz = origin[0] + i * spacing, origin[1] + j * spacing, origin[2] + k * spacing
                    distance = np.sqrt(point_triangle_distance_squared(px, py, pz, a, b, c))
                    if distance < values[i, j, k]:
                        values[i, j, k] = distance


@njit(cache=True)
def _ray_crossing(vertices, triangle, u_axis, v_axis, axis, pu, pv):
    """Return where the ray through (pu, pv) along ``axis`` crosses the triangle, or NaN if it misses."""
    a, b, c = vertices[triangle[0]], vertices[triangle[1]], vertices[triangle[2]]
    au, av = a[u_axis] - pu, a[v_axis] - pv
    bu, bv = b[u_axis] - pu, b[v_axis] - pv
    cu, cv = c[u_axis] - pu, c[v_axis] - pv
    # barycentric weights of the ray's foot in the triangle projected along the axis
    wa = bu * cv - bv * cu
    wb = cu * av - cv * au
    wc = au * bv - av * bu
    if (wa > 0.0 and wb > 0.0 and wc > 0.0) or (wa < 0.0 and wb < 0.0 and wc < 0.0):
        return (wa * a[axis] + wb * b[axis] + wc * c[axis]) / (wa + wb + wc)
    return np.nan


@njit(cache=True)
def _ray_parity(vertices, triangles, origin, spacing, axis, inside):
    """Add 1 to ``inside`` at nodes with an odd number of surface crossings before them along ``axis``.

    Rays run through the node rows; each triangle is tested only against the rows its projected
    bounding box covers (two passes: count, then collect the crossings per row).
    """
    shape = inside.shape
    u_axis, v_axis = (axis + 1) % 3, (axis + 2) % 3
    count_u, count_v, count_w = shape[u_axis], shape[v_axis], shape[axis]
    # a tiny irrational offset keeps rays off vertices and edges of axis-aligned meshes
    jitter_u, jitter_v = 1.234567e-7 * spacing, 7.654321e-7 * spacing
    counts = np.zeros(count_u * count_v + 1, dtype=np.int64)
    for sweep in range(2):
        if sweep == 1:
            offsets = np.cumsum(counts)
            filled = np.zeros(count_u * count_v, dtype=np.int64)
            hits = np.empty(offsets[-1])
        for t in range(triangles.shape[0]):
            tri = triangles[t]
            lo_u = min(vertices[tri[0], u_axis], vertices[tri[1], u_axis], vertices[tri[2], u_axis])
            hi_u = max(vertices[tri[0], u_axis], vertices[tri[1], u_axis], vertices[tri[2], u_axis])
            lo_v = min(vertices[tri[0], v_axis], vertices[tri[1], v_axis], vertices[tri[2], v_axis])
            hi_v = max(vertices[tri[0], v_axis], vertices[tri[1], v_axis], vertices[tri[2], v_axis])
            for iu in range(max(int(np.floor((lo_u - origin[u_axis]) / spacing)), 0),
                            min(int(np.ceil((hi_u - origin[u_axis]) / spacing)), count_u - 1) + 1):  # fmt: skip
                pu = origin[u_axis] + iu * spacing + jitter_u
                for iv in range(max(int(np.floor((lo_v - origin[v_axis]) / spacing)), 0),
                                min(int(np.ceil((hi_v - origin[v_axis]) / spacing)), count_v - 1) + 1):  # fmt: skip
                    pv = origin[v_axis] + iv * spacing + jitter_v
                    crossing = _ray_crossing(vertices, tri, u_axis, v_axis, axis, pu, pv)
                    if np.isnan(crossing):
                        continue
                    row = iu * count_v + iv
                    if sweep == 0:
                        counts[row + 1] += 1
                    else:
                        hits[offsets[row] + filled[row]] = crossing
                        filled[row] += 1
    for iu in range(count_u):
        for iv in range(count_v):
            row = iu * count_v + iv
            row_hits = np.sort(hits[offsets[row] : offsets[row + 1]])
            passed = 0
            for iw in range(count_w):
                position = origin[axis] + iw * spacing
                while passed < row_hits.shape[0] and row_hits[passed] < position:
                    passed += 1
                if passed % 2:
                    if axis == 0:
                        inside[iw, iu, iv] += 1
                    elif axis == 1:
                        inside[iv, iw, iu] += 1
                    else:
                        inside[iu, iv, iw] += 1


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
