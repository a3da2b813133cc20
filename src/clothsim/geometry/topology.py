"""Mesh connectivity: unique edges, bending hinges, and element colourings for parallel Gauss-Seidel."""

import numpy as np
from numba import njit

from clothsim.core.types import IndexArray

MAX_COLOURS = 256
"""Most colours ``colour_groups`` tracks (4 bitmask words per vertex); a parallel sweep over more
colours than this would be mostly synchronisation, so such a mesh is rejected."""


def _half_edges(triangles: IndexArray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Return ``(tail, head, opposite)`` of every directed triangle edge, each shape (3T,), int64.

    Half-edge ``3 t + c`` runs from corner c to corner c + 1 of triangle t; ``opposite`` is corner c + 2.
    """
    triangles = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    tail = triangles.ravel()
    head = triangles[:, [1, 2, 0]].ravel()
    opposite = triangles[:, [2, 0, 1]].ravel()
    return tail, head, opposite


def mesh_edges(triangles: IndexArray) -> IndexArray:
    """Return every undirected edge of a triangle mesh once.

    Args:
        triangles: Vertex indices, shape (T, 3), int.

    Returns:
        Edges ``(a, b)`` with a < b, sorted lexicographically, shape (E, 2), int32.
    """
    tail, head, _ = _half_edges(triangles)
    low, high = np.minimum(tail, head), np.maximum(tail, head)
    # one int64 key per edge sorts by (a, b) in a single pass
    width = int(high.max()) + 1 if high.size else 1
    keys = np.unique(low * width + high)
    return np.stack([keys // width, keys % width], axis=1).astype(np.int32)


def feature_owners(triangles: IndexArray, vertex_count: int) -> tuple[IndexArray, IndexArray, IndexArray, IndexArray]:
    """Return each triangle's edges and one owning triangle per vertex and per edge.

    Collision pairs found triangle pair by triangle pair are then counted once: a vertex (or edge)
    takes part only from its owner, the lowest-index triangle that contains it.

    Returns:
        ``(edges (E, 2), triangle_edges (T, 3), vertex_owner (vertex_count,), edge_owner (E,))``, int32;
        ``triangle_edges[t, c]`` is the edge from corner c to corner c + 1; a vertex in no triangle owns -1.
    """
    edges = mesh_edges(triangles)
    tail, head, _ = _half_edges(triangles)
    width = int(edges.max()) + 1 if edges.size else 1
    keys = edges[:, 0].astype(np.int64) * width + edges[:, 1]
    triangle_edges = np.searchsorted(keys, np.minimum(tail, head) * width + np.maximum(tail, head))
    triangle_of = np.arange(len(tail)) // 3
    vertex_owner = np.full(vertex_count, np.iinfo(np.int32).max, dtype=np.int64)
    np.minimum.at(vertex_owner, tail, triangle_of)
    vertex_owner[vertex_owner == np.iinfo(np.int32).max] = -1
    edge_owner = np.full(len(edges), np.iinfo(np.int32).max, dtype=np.int64)
    np.minimum.at(edge_owner, triangle_edges, triangle_of)
    return (edges, triangle_edges.reshape(-1, 3).astype(np.int32), vertex_owner.astype(np.int32),
            edge_owner.astype(np.int32))  # fmt: skip


def edge_quads(triangles: IndexArray) -> IndexArray:
    """Return the hinge ``(v0, v1, v2, v3)`` of every edge shared by exactly two triangles.

    v0 -> v1 is the edge as it runs in the counter-clockwise order of the first (lower-index) triangle,
    v2 is that triangle's opposite vertex and v3 the other triangle's, which runs v1 -> v0. For a flat
    mesh seen from its front, v2 lies left of v0 -> v1 and v3 right of it. Boundary edges (one
    triangle) have no hinge. These are the hinges of the discrete bending energy.

    Args:
        triangles: Vertex indices, counter-clockwise seen from the front, shape (T, 3), int.

    Returns:
        Hinges sorted by their edge ``(min(v0, v1), max(v0, v1))``, shape (Q, 4), int32.

    Raises:
        ValueError: An edge belongs to more than two triangles (non-manifold), or two triangles run
            along it in the same direction (inconsistent orientation); the message names the edge.
    """
    tail, head, opposite = _half_edges(triangles)
    if tail.size == 0:
        return np.zeros((0, 4), dtype=np.int32)
    low, high = np.minimum(tail, head), np.maximum(tail, head)
    width = int(high.max()) + 1
    keys = low * width + high
    # stable: the two half-edges of an edge come in triangle order
    order = np.argsort(keys, kind="stable")
    sorted_keys = keys[order]
    starts = np.flatnonzero(np.r_[True, sorted_keys[1:] != sorted_keys[:-1]])
    counts = np.diff(np.r_[starts, len(sorted_keys)])

    crowded = np.flatnonzero(counts > 2)
    if crowded.size:
        edge = order[starts[crowded[0]]]
        raise ValueError(f"edge ({low[edge]}, {high[edge]}) is shared by {counts[crowded[0]]} triangles (non-manifold)")
    first = order[starts[counts == 2]]
    second = order[starts[counts == 2] + 1]
    same_way = np.flatnonzero(tail[first] == tail[second])
    if same_way.size:
        edge = first[same_way[0]]
        raise ValueError(
            f"edge ({low[edge]}, {high[edge]}) runs the same way in triangles {edge // 3} and "
            f"{second[same_way[0]] // 3} (inconsistent orientation)"
        )
    return np.stack([tail[first], head[first], opposite[first], opposite[second]], axis=1).astype(np.int32)


def colour_groups(elements: IndexArray) -> tuple[IndexArray, IndexArray]:
    """Colour elements greedily so that no two elements of one colour share a vertex.

    Elements are visited in index order and each takes the lowest colour that none of its vertices
    has used yet (a per-vertex bitmask of used colours). Elements of one colour can then be updated
    concurrently by a parallel Gauss-Seidel sweep. Greedy colouring needs at most
    ``k (d - 1) + 1`` colours, d being the most elements around one vertex.

    Args:
        elements: Vertex indices per element, shape (M, k), int: springs (k = 2), triangles (k = 3),
            hinges (k = 4).

    Returns:
        ``(order (M,), offsets (C + 1,))``, int32: the elements of colour c are
        ``order[offsets[c]:offsets[c + 1]]``, ascending within a colour.

    Raises:
        ValueError: A vertex index is negative, or the greedy colouring needs more than
            ``MAX_COLOURS`` colours.
    """
    elements = np.ascontiguousarray(elements, dtype=np.int64)
    if elements.ndim != 2:
        raise ValueError(f"elements must have shape (M, k), got {elements.shape}")
    if elements.size == 0:
        return np.zeros(0, dtype=np.int32), np.zeros(1, dtype=np.int32)
    if elements.min() < 0:
        raise ValueError(f"element {int(np.flatnonzero((elements < 0).any(axis=1))[0])} has a negative vertex index")
    # enough 64-bit words for the greedy bound, capped so that memory stays (vertex_count, 4) at most
    most_around_vertex = int(np.bincount(elements.ravel()).max())
    bound = min(elements.shape[1] * (most_around_vertex - 1) + 1, MAX_COLOURS)
    words = (bound + 63) // 64
    colour = _greedy_colours(elements, int(elements.max()) + 1, words)
    if colour[0] < 0:
        raise ValueError(
            f"the elements need more than {MAX_COLOURS} colours ({most_around_vertex} elements share one vertex)"
        )
    counts = np.bincount(colour)
    order = np.argsort(colour, kind="stable").astype(np.int32)
    offsets = np.concatenate([[0], np.cumsum(counts)]).astype(np.int32)
    return order, offsets


@njit(cache=True)
def _greedy_colours(elements, vertex_count, words):
    """Return the lowest free colour of each element in turn, shape (M,), int64; all -1 if out of words."""
    used = np.zeros((vertex_count, words), dtype=np.uint64)
    colour = np.empty(elements.shape[0], dtype=np.int64)
    one = np.uint64(1)
    for e in range(elements.shape[0]):
        chosen = -1
        for w in range(words):
            taken = np.uint64(0)
            for c in range(elements.shape[1]):
                taken |= used[elements[e, c], w]
            if taken != np.uint64(0xFFFFFFFFFFFFFFFF):
                # lowest clear bit of the word
                free = ~taken & (taken + one)
                bit = 0
                while (free >> np.uint64(bit)) != one:
                    bit += 1
                chosen = 64 * w + bit
                for c in range(elements.shape[1]):
                    used[elements[e, c], w] |= free
                break
        if chosen < 0:
            colour[:] = -1
            return colour
        colour[e] = chosen
    return colour
