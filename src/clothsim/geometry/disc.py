"""The round cloth builder: concentric rings of near-equilateral triangles."""

import math

import numpy as np
from numba import njit

from clothsim.core.linalg import rotation_matrix_xyz
from clothsim.geometry.mesh import TriangleMesh


def build_disc(
    radius: float,
    resolution: int,
    *,
    center: tuple[float, float, float] = (0.0, 0.0, 0.0),
    rotation: tuple[float, float, float] = (0.0, 0.0, 0.0),
) -> TriangleMesh:
    """Build a flat disc of ``resolution`` concentric rings with isotropic triangles.

    Ring k (k = 0..resolution) lies at radius ``k * radius / resolution`` and holds 6k vertices at
    angles ``2 pi m / (6k)``, m = 0..6k-1 (ring 0 is the centre vertex), so the arc between neighbours
    stays close to the ring spacing: ``1 + 3 r (r + 1)`` vertices and ``6 r^2`` triangles for r rings.
    Neighbouring rings are stitched by a zipper that always adds the better-shaped of its two candidate
    triangles (the one with the larger smallest angle). Every ring starts at angle 0: a ring of 6k - 6
    vertices next to one of 6k passes through every relative offset six times, so rotating alternate
    rings only moves the worst triangle, and rotating by half a step makes it worse (42.7 deg against
    44.1 deg at 32 rings). The worst triangle sits where an outer vertex lines up radially with an inner
    one: a right triangle with legs h (the ring spacing) and about pi h / 3 (the arc), so the smallest
    angle falls from 60 deg (one ring) towards atan(3 / pi) = 43.68 deg and the longest / shortest edge
    rises towards sqrt(1 + pi^2 / 9) = 1.448 as the rings grow in number.

    Vertex positions are built in the z = 0 plane, rotated about x, then y, then z by ``rotation``
    [deg] and moved to ``center`` [m]. Triangles are counter-clockwise seen from +z before rotation.
    ``uv = (x / (2 radius) + 0.5, y / (2 radius) + 0.5)`` before rotation, so u (the warp) runs along
    the disc's own x axis.

    Args:
        radius: Radius of the outermost ring [m], > 0; the boundary is the regular 6r-gon inscribed
            in that circle.
        resolution: Number of rings r around the centre vertex, >= 1.
        center: Where the disc's centre goes [m].
        rotation: Rotation angles about x, y, z [deg].

    Raises:
        ValueError: ``radius`` is not a positive finite number or ``resolution`` < 1.
    """
    if not (math.isfinite(radius) and radius > 0.0):
        raise ValueError(f"disc radius must be a positive finite number [m], got {radius}")
    if int(resolution) != resolution or resolution < 1:
        raise ValueError(f"disc resolution must be an integer >= 1, got {resolution}")
    rings = int(resolution)

    # ring vertices, centre first, each ring counter-clockwise from angle 0
    ring = np.concatenate([[0], np.repeat(np.arange(1, rings + 1), 6 * np.arange(1, rings + 1))])
    ring_first = np.concatenate([[0], 1 + 3 * np.arange(rings) * np.arange(1, rings + 1)]).astype(np.int64)
    step = np.arange(len(ring)) - ring_first[ring]
    angle = 2.0 * np.pi * step / np.maximum(6 * ring, 1)
    distance = ring * (radius / rings)
    flat = np.zeros((len(ring), 3))
    flat[:, 0] = distance * np.cos(angle)
    flat[:, 1] = distance * np.sin(angle)

    triangles = _zip_rings(flat, ring_first, rings)
    uv = flat[:, :2] / (2.0 * radius) + 0.5
    x = flat @ rotation_matrix_xyz(rotation).T + np.asarray(center, dtype=np.float64)
    return TriangleMesh(x=x, triangles=triangles, uv=uv, grid_resolution=None)


@njit(cache=True)
def _largest_cosine(flat, a, b, c):
    """Return the cosine of the triangle's smallest angle (the shape measure: lower is better)."""
    abx, aby = flat[b, 0] - flat[a, 0], flat[b, 1] - flat[a, 1]
    bcx, bcy = flat[c, 0] - flat[b, 0], flat[c, 1] - flat[b, 1]
    cax, cay = flat[a, 0] - flat[c, 0], flat[a, 1] - flat[c, 1]
    ab, bc, ca = math.hypot(abx, aby), math.hypot(bcx, bcy), math.hypot(cax, cay)
    cos_a = -(abx * cax + aby * cay) / (ab * ca)
    cos_b = -(abx * bcx + aby * bcy) / (ab * bc)
    cos_c = -(bcx * cax + bcy * cay) / (bc * ca)
    return max(cos_a, cos_b, cos_c)


@njit(cache=True)
def _zip_rings(flat, ring_first, rings):
    """Return the (6 r^2, 3) int32 triangles stitching each ring to the next, counter-clockwise."""
    triangles = np.empty((6 * rings * rings, 3), dtype=np.int32)
    # centre fan
    for m in range(6):
        triangles[m] = (0, 1 + m, 1 + (m + 1) % 6)
    count = 6
    for k in range(2, rings + 1):
        inner_first, inner_count = ring_first[k - 1], 6 * (k - 1)
        outer_first, outer_count = ring_first[k], 6 * k
        i = 0
        j = 0
        # zipper: each step adds a triangle on the current rung (inner i, outer j) and moves one end on
        while i < inner_count or j < outer_count:
            a = inner_first + i % inner_count
            b = outer_first + j % outer_count
            next_outer = outer_first + (j + 1) % outer_count
            next_inner = inner_first + (i + 1) % inner_count
            if i == inner_count:
                advance_outer = True
            elif j == outer_count:
                advance_outer = False
            else:
                advance_outer = _largest_cosine(flat, a, b, next_outer) <= _largest_cosine(flat, a, b, next_inner)
            if advance_outer:
                triangles[count] = (a, b, next_outer)
                j += 1
            else:
                triangles[count] = (a, b, next_inner)
                i += 1
            count += 1
    return triangles
