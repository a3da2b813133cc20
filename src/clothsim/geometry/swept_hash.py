"""A spatial hash of a moving mesh's triangles by the boxes they sweep over a step, rebuilt every step in place.

Cells are cubes ``cell`` wide; each triangle enters every cell its box (its vertices at the step's start and end,
grown by a margin) meets, into a table of ``len(bucket_start) - 1`` buckets (a power of two) of flat entries.
A query walks the cells its own box meets and tests a pair once, in the first cell both boxes share.
"""

import numpy as np
from numba import njit


@njit(cache=True, inline="always")
def cell_of(value, cell):
    """The index of the cell ``cell`` [m] wide holding the coordinate ``value`` [m]."""
    return int(np.floor(value / cell))


@njit(cache=True, inline="always")
def swept_box(start, end, triangles, t):
    """The box of triangle t's vertices at the step's start and end."""
    x0 = y0 = z0 = np.inf
    x1 = y1 = z1 = -np.inf
    for corner in range(3):
        v = triangles[t, corner]
        x0, y0, z0 = min(x0, start[v, 0], end[v, 0]), min(y0, start[v, 1], end[v, 1]), min(z0, start[v, 2], end[v, 2])
        x1, y1, z1 = max(x1, start[v, 0], end[v, 0]), max(y1, start[v, 1], end[v, 1]), max(z1, start[v, 2], end[v, 2])
    return x0, y0, z0, x1, y1, z1


@njit(cache=True, inline="always")
def bucket_of(ix, iy, iz, buckets):
    """The bucket of cell (ix, iy, iz) in a table of ``buckets`` (a power of two)."""
    return ((ix * 73856093) ^ (iy * 19349663) ^ (iz * 83492791)) & (buckets - 1)


@njit(cache=True, inline="always")
def first_shared_cell(ix0, iy0, iz0, x0, y0, z0, cell):
    """The cell where a query whose box starts in cell (ix0, iy0, iz0) tests an entry whose box starts at
    (x0, y0, z0) [m]: the first cell both boxes meet."""
    return max(ix0, cell_of(x0, cell)), max(iy0, cell_of(y0, cell)), max(iz0, cell_of(z0, cell))


@njit(cache=True)
def hash_triangles(start, end, triangles, margin, cell, bucket_start, entries):
    """Put each triangle in the buckets of the cells its swept box (grown by ``margin``) meets; return how many
    entries that takes (when more than ``entries`` holds, only the counts are right)."""
    buckets = bucket_start.shape[0] - 1
    bucket_start[:] = 0
    for pass_ in range(2):
        for t in range(triangles.shape[0]):
            x0, y0, z0, x1, y1, z1 = swept_box(start, end, triangles, t)
            ix0, iy0, iz0 = cell_of(x0 - margin, cell), cell_of(y0 - margin, cell), cell_of(z0 - margin, cell)
            ix1, iy1, iz1 = cell_of(x1 + margin, cell), cell_of(y1 + margin, cell), cell_of(z1 + margin, cell)
            for ix in range(ix0, ix1 + 1):
                for iy in range(iy0, iy1 + 1):
                    for iz in range(iz0, iz1 + 1):
                        b = bucket_of(ix, iy, iz, buckets)
                        if pass_ == 0:
                            bucket_start[b + 1] += 1
                        else:
                            entries[bucket_start[b]] = t
                            bucket_start[b] += 1
        if pass_ == 0:
            for b in range(buckets):
                bucket_start[b + 1] += bucket_start[b]
            if bucket_start[buckets] > entries.shape[0]:
                return bucket_start[buckets]
    # the fill pass advanced each start to the next bucket's: shift back
    for b in range(buckets, 0, -1):
        bucket_start[b] = bucket_start[b - 1]
    bucket_start[0] = 0
    return bucket_start[buckets]
