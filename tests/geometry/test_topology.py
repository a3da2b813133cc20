import numpy as np
import pytest

from clothsim.geometry.disc import build_disc
from clothsim.geometry.grid import build_grid
from clothsim.geometry.stencil import grid_springs
from clothsim.geometry.topology import MAX_COLOURS, colour_groups, edge_quads, mesh_edges

TWO_TRIANGLES = np.array([[0, 1, 2], [0, 2, 3]])  # the unit square split along (0, 2)


def colours_of(order, offsets):
    """Return each element's colour, shape (M,), from the grouped order."""
    colour = np.empty(len(order), dtype=np.int64)
    for c in range(len(offsets) - 1):
        colour[order[offsets[c] : offsets[c + 1]]] = c
    return colour


def assert_valid_colouring(elements, order, offsets):
    assert order.dtype == np.int32 and offsets.dtype == np.int32
    assert offsets[0] == 0 and offsets[-1] == len(elements) and np.all(np.diff(offsets) > 0)
    np.testing.assert_array_equal(np.sort(order), np.arange(len(elements)))  # every element exactly once
    for c in range(len(offsets) - 1):
        group = order[offsets[c] : offsets[c + 1]]
        assert np.all(np.diff(group) > 0)  # ascending within a colour
        vertices = elements[group].ravel()
        assert len(np.unique(vertices)) == len(vertices), f"colour {c} has two elements on one vertex"


def test_edges_of_two_triangles():
    edges = mesh_edges(TWO_TRIANGLES)
    np.testing.assert_array_equal(edges, [[0, 1], [0, 2], [0, 3], [1, 2], [2, 3]])
    assert edges.dtype == np.int32


@pytest.mark.parametrize("nx, ny", [(2, 2), (3, 5), (8, 4)])
def test_edge_count_of_a_grid(nx, ny):
    edges = mesh_edges(build_grid((nx, ny), (1.0, 1.0)).triangles)
    assert len(edges) == (nx - 1) * ny + nx * (ny - 1) + (nx - 1) * (ny - 1)
    assert np.all(edges[:, 0] < edges[:, 1])
    assert np.all(np.diff(edges[:, 0] * (nx * ny) + edges[:, 1]) > 0)  # strictly lexicographic: unique


def test_quad_of_two_triangles():
    np.testing.assert_array_equal(edge_quads(TWO_TRIANGLES), [[2, 0, 1, 3]])  # (0, 1, 2) runs 2 -> 0


@pytest.mark.parametrize("nx, ny", [(2, 2), (4, 3), (6, 6)])
def test_grid_quads_are_interior_edges_with_left_and_right_wings(nx, ny):
    mesh = build_grid((nx, ny), (1.0, 0.5), rotation=(0.0, 0.0, 30.0))
    quads = edge_quads(mesh.triangles)
    interior = (nx - 2) * (ny - 1) + (nx - 1) * (ny - 2) + (nx - 1) * (ny - 1)
    assert quads.shape == (interior, 4) and quads.dtype == np.int32
    keys = np.sort(quads[:, :2], axis=1)
    assert np.all(np.diff(keys[:, 0] * (nx * ny) + keys[:, 1]) > 0)  # sorted by edge, each edge once

    def side(k):  # z of (v1 - v0) x (vk - v0): > 0 left of v0 -> v1 seen from +z
        edge, wing = mesh.x[quads[:, 1]] - mesh.x[quads[:, 0]], mesh.x[quads[:, k]] - mesh.x[quads[:, 0]]
        return np.cross(edge, wing)[:, 2]

    assert np.all(side(2) > 0.0) and np.all(side(3) < 0.0)
    # the wings are the opposite corners of two real triangles
    triangles = {tuple(sorted(t)) for t in mesh.triangles.tolist()}
    for v0, v1, v2, v3 in quads.tolist():
        assert tuple(sorted((v0, v1, v2))) in triangles and tuple(sorted((v0, v1, v3))) in triangles


def test_non_manifold_edge_raises_naming_it():
    fin = np.concatenate([TWO_TRIANGLES, [[2, 0, 4]]])  # a third triangle on edge (0, 2)
    with pytest.raises(ValueError, match=r"edge \(0, 2\) is shared by 3 triangles"):
        edge_quads(fin)


def test_inconsistent_orientation_raises_naming_the_edge():
    flipped = np.array([[0, 1, 2], [0, 3, 2]])  # the second is clockwise: it runs 2 -> 0 like the first
    with pytest.raises(ValueError, match=r"edge \(0, 2\) runs the same way"):
        edge_quads(flipped)


def test_colouring_of_two_triangles():
    order, offsets = colour_groups(TWO_TRIANGLES)
    np.testing.assert_array_equal(order, [0, 1])
    np.testing.assert_array_equal(offsets, [0, 1, 2])


@pytest.mark.parametrize("kind, most", [("triangles", 7), ("quads", 14), ("springs", 24)])
def test_colourings_of_a_64_grid_are_conflict_free_and_small(kind, most):
    # greedy in index order gives 7 colours for grid triangles (>= 6 meet at a vertex), 14 for hinges and
    # 24 for the 24-neighbour springs (optimal: 24 springs meet at an interior vertex)
    mesh = build_grid((64, 64), (1.0, 1.0))
    elements = {
        "triangles": mesh.triangles,
        "quads": edge_quads(mesh.triangles),
        "springs": grid_springs((64, 64), mesh.x, 24).pairs,
    }[kind]
    order, offsets = colour_groups(elements)
    assert_valid_colouring(elements, order, offsets)
    assert len(offsets) - 1 == most


def test_colouring_is_deterministic_and_greedy_on_a_disc():
    triangles = build_disc(1.0, 10).triangles
    order, offsets = colour_groups(triangles)
    assert_valid_colouring(triangles, order, offsets)
    again = colour_groups(triangles.copy())
    np.testing.assert_array_equal(order, again[0])
    np.testing.assert_array_equal(offsets, again[1])
    # greedy: each element takes the lowest colour not used by an earlier neighbour
    colour = colours_of(order, offsets)
    assert colour[0] == 0
    for e in range(1, len(triangles)):
        earlier = np.flatnonzero(np.isin(triangles[:e], triangles[e]).any(axis=1))
        assert colour[e] == min(set(range(len(offsets))) - set(colour[earlier].tolist()))


def test_colouring_past_64_colours_uses_more_words_and_past_the_cap_raises():
    star = np.stack([np.zeros(100, dtype=np.int64), np.arange(1, 101)], axis=1)  # 100 springs on vertex 0
    order, offsets = colour_groups(star)
    assert len(offsets) - 1 == 100
    assert_valid_colouring(star, order, offsets)
    crowded = np.stack([np.zeros(MAX_COLOURS + 1, dtype=np.int64), np.arange(1, MAX_COLOURS + 2)], axis=1)
    with pytest.raises(ValueError, match="more than 256 colours"):
        colour_groups(crowded)


def test_empty_colouring():
    order, offsets = colour_groups(np.zeros((0, 2), dtype=np.int32))
    assert len(order) == 0 and offsets.tolist() == [0]
