"""Flat tiles: parts of a grid cloth that provably cannot meet themselves during a step.

A tile is a block of ``TILE_CELLS x TILE_CELLS`` grid cells (tiles start every ``TILE_STRIDE`` cells, so any
feature pair spanning at most ``TILE_CELLS - TILE_STRIDE`` cells in each direction lies in a common tile).
Its rest region Q is a rectangle of the flat rest sheet: convex. At a step's start x_in the tile gets a frame:
the plane of its area-weighted normal (projection P onto it) and the rotation R of that plane closest to the
area-weighted mean of its triangles' 2 x 2 deformation gradients J_T (rest plane -> P x). The tile is flat
over the step ``x_in -> x_out`` when ``||J_T - R||_2 <= FLAT_LIMIT < 1`` for each of its triangles T at both
ends, in that one frame.

Why nothing in a flat tile can touch: the step is linear in time, so each J_T(t) is too, and the bound holds
at every t by convexity of the norm. The projected map phi_t = P X_t is piecewise linear on Q, so for any two
rest points a, b of Q (the segment between them lies in Q) ``|phi_t(a) - phi_t(b) - R (a - b)| <=
FLAT_LIMIT |a - b|``, and ``|X_t(a) - X_t(b)| >= |phi_t(a) - phi_t(b)| >= (1 - FLAT_LIMIT) |a - b| > 0``.
Two features of a tile that share no vertex are disjoint at rest, so at no time of the step do they touch,
and no vertex passes through a triangle of its own tile: the tile is one layer, whatever its curvature or
speed. (The bound also keeps every triangle's orientation: det J_T > 0.)

Only grid cloths (``Model.grid_resolution``, vertex ``i + nx j``) with a flat rest shape have tiles, and only when
they are fine next to their thickness (``FINE_EDGE``): a coarser cloth lists none of its own neighbours anyway,
and tiles there would only change which of its moves the step bound sees (measured: backward Euler's landed
32 x 32 drape took 10.3 Newton iterations a step with tiles, 8.3 without).
"""

from dataclasses import dataclass

import numpy as np
from numba import njit, prange

TILE_CELLS = 12  # cells along a tile's side
TILE_STRIDE = 6  # cells between the starts of neighbouring tiles
FLAT_LIMIT = 0.75  # the largest ||J_T - R||_2 of a flat tile's triangles [-], below 1 with room for round-off
LIST_LIMIT = 0.5  # the largest at a list: a tile is relied on only with room to bend before it stops being flat
REST_FLATNESS = 1e-9  # a rest sheet whose points leave its plane by more than this share of its size has no tiles
# tiles only where the cloth's own neighbours enter the self-collision list: its reach is at least three thicknesses,
# the least gap between a coarser cloth's features that share no vertex (about 0.7 of an edge) is farther
FINE_EDGE = 4.0  # a cloth has tiles when its mean rest edge is shorter than this many thicknesses


@dataclass(frozen=True)
class FlatTiles:
    """The tiles of one grid cloth, fixed by its rest shape.

    Attributes:
        grid: ``[TILE_STRIDE, TILE_CELLS, tiles along i, tiles along j, nx, ny]``.
        vertex_ij: Each vertex's grid coordinates (i, j).
        triangle_ij: Each triangle's vertices' least and largest i and j: ``[i_low, i_high, j_low, j_high]``.
        triangle_offset, triangle: CSR of each tile's triangles.
        rest_inverse: Per triangle, the inverse of its rest edge matrix in the rest plane (2 x 2).
        rest_area: Per triangle, its rest area [m^2].
    """

    grid: np.ndarray
    vertex_ij: np.ndarray
    triangle_ij: np.ndarray
    triangle_offset: np.ndarray
    triangle: np.ndarray
    rest_inverse: np.ndarray
    rest_area: np.ndarray

    @property
    def count(self) -> int:
        return len(self.triangle_offset) - 1

    @property
    def members(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(triangle_offset, triangle, rest_inverse)``, as ``tile_frames`` and ``tiles_flat`` take them."""
        return self.triangle_offset, self.triangle, self.rest_inverse


def no_tiles() -> FlatTiles:
    """The tiles of a cloth that has none: ``common_flat_tile`` finds none."""
    none = np.zeros(0, dtype=np.int64)
    return FlatTiles(np.zeros(6, dtype=np.int64), none.reshape(0, 2), none.reshape(0, 4), np.zeros(1, dtype=np.int64),
                     none, np.zeros((0, 2, 2)), np.zeros(0))  # fmt: skip


def grid_tiles(model) -> FlatTiles:
    """Return the flat tiles of ``model``'s cloth, or ``no_tiles()`` where it is not a grid flat at rest."""
    if model.grid_resolution is None or model.triangle_count == 0 or model.mean_edge_length >= FINE_EDGE * (
            model.thickness):  # fmt: skip
        return no_tiles()
    nx, ny = model.grid_resolution
    x = model.x_rest
    centre = x.mean(axis=0)
    basis = np.linalg.svd(x - centre, full_matrices=False)[2]
    size = float(np.ptp(x, axis=0).max())
    if size == 0.0 or np.abs((x - centre) @ basis[2]).max() > REST_FLATNESS * size:
        return no_tiles()
    a, b, c = (x[model.triangles[:, k]] for k in range(3))
    first, second = basis[0], basis[1]
    winding = np.cross(b - a, c - a).sum(axis=0)
    if np.dot(np.cross(first, second), winding) < 0.0:
        second = -second  # the rest plane's basis turns as the triangles wind: rest triangles have det > 0
    rest = np.stack([(x - centre) @ first, (x - centre) @ second], axis=1)
    edges = np.stack([rest[model.triangles[:, 1]] - rest[model.triangles[:, 0]],
                      rest[model.triangles[:, 2]] - rest[model.triangles[:, 0]]], axis=2)  # fmt: skip
    area = 0.5 * np.abs(np.linalg.det(edges))
    if np.any(area <= 0.0):
        return no_tiles()
    index = np.arange(model.particle_count)
    vertex_ij = np.stack([index % nx, index // nx], axis=1)
    tiles_i, tiles_j = _tiles_along(nx), _tiles_along(ny)
    # a triangle lies in the tiles whose vertex ranges hold all three of its vertices
    corner = vertex_ij[model.triangles]  # (triangles, 3, 2)
    low, high = corner.min(axis=1), corner.max(axis=1)
    tile_of, member = [], []
    for di in range(-2, 1):  # a tile holding a triangle starts at most two strides before it
        for dj in range(-2, 1):
            ti, tj = low[:, 0] // TILE_STRIDE + di, low[:, 1] // TILE_STRIDE + dj
            holds = (ti >= 0) & (ti < tiles_i) & (tj >= 0) & (tj < tiles_j)
            holds &= _holds(ti, low[:, 0], high[:, 0], nx) & _holds(tj, low[:, 1], high[:, 1], ny)
            tile_of.append((ti + tiles_i * tj)[holds])
            member.append(np.flatnonzero(holds))
    tile_of, member = np.concatenate(tile_of), np.concatenate(member)
    order = np.lexsort((member, tile_of))
    offset = np.zeros(tiles_i * tiles_j + 1, dtype=np.int64)
    np.cumsum(np.bincount(tile_of, minlength=tiles_i * tiles_j), out=offset[1:])
    triangle = member[order].astype(np.int64)
    grid = np.array([TILE_STRIDE, TILE_CELLS, tiles_i, tiles_j, nx, ny], dtype=np.int64)
    bounds = np.stack([low[:, 0], high[:, 0], low[:, 1], high[:, 1]], axis=1).astype(np.int64)
    return FlatTiles(grid, vertex_ij.astype(np.int64), bounds, offset, triangle, np.linalg.inv(edges), area)


def _tiles_along(n: int) -> int:
    """How many tiles cover n vertices: the last one reaches vertex n - 1."""
    return max(1, -(-(n - 1 - TILE_CELLS) // TILE_STRIDE) + 1)


def _holds(tile: np.ndarray, low: np.ndarray, high: np.ndarray, n: int) -> np.ndarray:
    """Whether each tile's vertex range along one axis holds [low, high]."""
    return (tile * TILE_STRIDE <= low) & (high <= np.minimum(tile * TILE_STRIDE + TILE_CELLS, n - 1))


@njit(cache=True, inline="always")
def common_flat_tile(grid, vertex_ij, flat, used, a0, a1, a2, b0, b1, b2):
    """Whether vertices a0..b2 (two features', repeated where they have fewer) all lie in one tile that is flat
    this step; that tile is marked ``used``."""
    if vertex_ij.shape[0] == 0:
        return False
    i_low = i_high = vertex_ij[a0, 0]
    j_low = j_high = vertex_ij[a0, 1]
    for v in (a1, a2, b0, b1, b2):
        i_low, i_high = min(i_low, vertex_ij[v, 0]), max(i_high, vertex_ij[v, 0])
        j_low, j_high = min(j_low, vertex_ij[v, 1]), max(j_high, vertex_ij[v, 1])
    return flat_tile_around(grid, flat, used, i_low, i_high, j_low, j_high)


@njit(cache=True, inline="always")
def flat_tile_around(grid, flat, used, i_low, i_high, j_low, j_high):
    """Whether the grid vertices [i_low, i_high] x [j_low, j_high] lie in one tile that is flat this step; that
    tile is marked ``used``."""
    if flat.shape[0] == 0:
        return False
    stride, cells, tiles_i, tiles_j, nx, ny = grid[0], grid[1], grid[2], grid[3], grid[4], grid[5]
    ti, tj = min(i_low // stride, tiles_i - 1), min(j_low // stride, tiles_j - 1)  # the last tiles starting before
    if i_high > min(ti * stride + cells, nx - 1) or j_high > min(tj * stride + cells, ny - 1):
        return False
    tile = ti + tiles_i * tj
    if not flat[tile]:
        return False
    used[tile] = True
    return True


@njit(cache=True, parallel=True)
def tile_frames(x, triangles, tiles_offset, tiles_triangle, rest_inverse, rest_area, only, frame):
    """frame[k] = tile k's frame at x: ``[e1 (3), e2 (3), cos, sin]`` of its plane basis and rotation R (module
    docstring); zeros where its normal vanishes. Tiles with ``only[k]`` False are skipped."""
    for k in prange(tiles_offset.shape[0] - 1):
        if not only[k]:
            continue
        nx = ny = nz = 0.0
        for entry in range(tiles_offset[k], tiles_offset[k + 1]):
            t = tiles_triangle[entry]
            a, b, c = triangles[t, 0], triangles[t, 1], triangles[t, 2]
            ux, uy, uz = x[b, 0] - x[a, 0], x[b, 1] - x[a, 1], x[b, 2] - x[a, 2]
            vx, vy, vz = x[c, 0] - x[a, 0], x[c, 1] - x[a, 1], x[c, 2] - x[a, 2]
            nx += uy * vz - uz * vy
            ny += uz * vx - ux * vz
            nz += ux * vy - uy * vx
        length = np.sqrt(nx * nx + ny * ny + nz * nz)
        frame[k, :] = 0.0
        if length == 0.0:
            continue
        nx, ny, nz = nx / length, ny / length, nz / length
        # e1: the axis least along the normal, made orthogonal to it; e2 = n x e1 (so e1 x e2 = n)
        if abs(nx) <= abs(ny) and abs(nx) <= abs(nz):
            ax, ay, az = 1.0 - nx * nx, -nx * ny, -nx * nz
        elif abs(ny) <= abs(nz):
            ax, ay, az = -ny * nx, 1.0 - ny * ny, -ny * nz
        else:
            ax, ay, az = -nz * nx, -nz * ny, 1.0 - nz * nz
        norm = np.sqrt(ax * ax + ay * ay + az * az)
        ax, ay, az = ax / norm, ay / norm, az / norm
        bx, by, bz = ny * az - nz * ay, nz * ax - nx * az, nx * ay - ny * ax
        frame[k, 0], frame[k, 1], frame[k, 2], frame[k, 3], frame[k, 4], frame[k, 5] = ax, ay, az, bx, by, bz
        m00 = m01 = m10 = m11 = 0.0
        for entry in range(tiles_offset[k], tiles_offset[k + 1]):
            t = tiles_triangle[entry]
            j00, j01, j10, j11 = _gradient(x, triangles, rest_inverse, t, frame[k])
            m00 += rest_area[t] * j00
            m01 += rest_area[t] * j01
            m10 += rest_area[t] * j10
            m11 += rest_area[t] * j11
        angle = np.arctan2(m10 - m01, m00 + m11)  # the rotation closest to the mean gradient
        frame[k, 6], frame[k, 7] = np.cos(angle), np.sin(angle)


@njit(cache=True, parallel=True)
def tiles_flat(x, triangles, tiles_offset, tiles_triangle, rest_inverse, only, frame, flat, limit):
    """Clear flat[k] where a triangle of tile k is farther than ``limit`` (at most FLAT_LIMIT) from its frame's
    rotation at x, or the tile has no frame; only tiles with ``only[k]`` (and flat[k]) are looked at. Return how
    many were cleared."""
    cleared = 0
    for k in prange(tiles_offset.shape[0] - 1):
        if not only[k] or not flat[k]:
            continue
        c, s = frame[k, 6], frame[k, 7]
        if c == 0.0 and s == 0.0:
            flat[k] = False
            cleared += 1
            continue
        for entry in range(tiles_offset[k], tiles_offset[k + 1]):
            j00, j01, j10, j11 = _gradient(x, triangles, rest_inverse, tiles_triangle[entry], frame[k])
            a00, a01, a10, a11 = j00 - c, j01 + s, j10 - s, j11 - c
            frobenius = a00 * a00 + a01 * a01 + a10 * a10 + a11 * a11
            det = a00 * a11 - a01 * a10
            largest = 0.5 * (frobenius + np.sqrt(max(frobenius * frobenius - 4.0 * det * det, 0.0)))
            if largest > limit * limit:
                flat[k] = False
                cleared += 1
                break
    return cleared


@njit(cache=True, inline="always")
def _gradient(x, triangles, rest_inverse, t, frame):
    """Triangle t's 2 x 2 deformation gradient from the rest plane to the frame's plane, at x."""
    a, b, c = triangles[t, 0], triangles[t, 1], triangles[t, 2]
    ux, uy, uz = x[b, 0] - x[a, 0], x[b, 1] - x[a, 1], x[b, 2] - x[a, 2]
    vx, vy, vz = x[c, 0] - x[a, 0], x[c, 1] - x[a, 1], x[c, 2] - x[a, 2]
    p0 = ux * frame[0] + uy * frame[1] + uz * frame[2]
    p1 = ux * frame[3] + uy * frame[4] + uz * frame[5]
    q0 = vx * frame[0] + vy * frame[1] + vz * frame[2]
    q1 = vx * frame[3] + vy * frame[4] + vz * frame[5]
    r = rest_inverse[t]
    return (p0 * r[0, 0] + q0 * r[1, 0], p0 * r[0, 1] + q0 * r[1, 1],
            p1 * r[0, 0] + q1 * r[1, 0], p1 * r[0, 1] + q1 * r[1, 1])  # fmt: skip
