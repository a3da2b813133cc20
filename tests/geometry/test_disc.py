import numpy as np
import pytest

from clothsim.geometry.disc import build_disc
from clothsim.geometry.mesh import triangle_areas, triangle_normals
from clothsim.geometry.topology import mesh_edges


def corner_angles_and_edges(x, triangles):
    """Return every corner angle [deg], shape (T, 3), and every edge length [m], shape (T, 3)."""
    corners = x[triangles]
    edges = np.roll(corners, -1, axis=1) - corners  # edge c runs from corner c to corner c + 1
    length = np.linalg.norm(edges, axis=2)
    outgoing, incoming = edges, -np.roll(edges, 1, axis=1)
    cosine = np.sum(outgoing * incoming, axis=2) / (length * np.roll(length, 1, axis=1))
    return np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0))), length


@pytest.mark.parametrize("rings", [1, 2, 5, 12])
def test_vertex_and_triangle_counts(rings):
    mesh = build_disc(0.5, rings)
    assert mesh.vertex_count == 1 + 3 * rings * (rings + 1)
    assert len(mesh.triangles) == 6 * rings**2
    assert mesh.grid_resolution is None


@pytest.mark.parametrize("rings", [1, 3, 10, 40])
def test_area_is_the_inscribed_polygon_and_converges_to_the_circle(rings):
    # the boundary is the regular 6r-gon inscribed in the circle: A = 3 r R^2 sin(pi / 3r), and
    # sin(t) >= t - t^3 / 6 bounds the gap by 0 < pi R^2 - A <= pi^3 R^2 / (54 r^2)
    radius = 0.7
    mesh = build_disc(radius, rings)
    area = triangle_areas(mesh.x, mesh.triangles).sum()
    np.testing.assert_allclose(area, 3 * rings * radius**2 * np.sin(np.pi / (3 * rings)), rtol=1e-12)
    gap = np.pi * radius**2 - area
    assert 0.0 < gap <= np.pi**3 * radius**2 / (54 * rings**2)


def test_triangles_are_counter_clockwise_seen_from_plus_z():
    mesh = build_disc(1.0, 9)
    normals = triangle_normals(mesh.x, mesh.triangles)
    np.testing.assert_allclose(normals[:, :2], 0.0, atol=1e-15)
    assert np.all(normals[:, 2] > 0.0)


@pytest.mark.parametrize("rings", [1, 2, 6, 30])
def test_triangles_are_isotropic(rings):
    # the worst triangle is a right triangle with legs h and about pi h / 3: its smallest angle falls to
    # atan(3 / pi) = 43.68 deg and its longest / shortest edge rises to sqrt(1 + pi^2 / 9) = 1.448; a
    # zipper that ignores shape gives slivers far below these bounds
    mesh = build_disc(1.0, rings)
    angles, length = corner_angles_and_edges(mesh.x, mesh.triangles)
    np.testing.assert_allclose(angles.sum(axis=1), 180.0, atol=1e-9)
    assert angles.min() > 43.6
    assert length.max() / length.min() < 1.45
    if rings == 1:
        np.testing.assert_allclose(angles, 60.0)  # the centre hexagon is six equilateral triangles


def test_mesh_is_a_topological_disc():
    mesh = build_disc(1.0, 7)
    edges = mesh_edges(mesh.triangles)
    assert mesh.vertex_count - len(edges) + len(mesh.triangles) == 1  # Euler characteristic of a disc
    sorted_half_edges = np.sort(mesh.triangles[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
    _, uses = np.unique(sorted_half_edges, axis=0, return_counts=True)
    assert set(uses.tolist()) == {1, 2}
    # the edges used once form the boundary: one closed loop through the 6r outer vertices
    boundary = edges[uses == 1]
    outer = np.flatnonzero(np.isclose(np.linalg.norm(mesh.x, axis=1), 1.0))
    assert len(boundary) == len(outer) == 6 * 7
    assert set(boundary.ravel().tolist()) == set(outer.tolist())
    assert np.all(np.bincount(boundary.ravel())[outer] == 2)
    assert len(np.unique(np.sort(mesh.triangles, axis=1), axis=0)) == len(mesh.triangles)


def test_boundary_vertices_lie_on_the_circle_and_uv_spans_the_unit_square():
    radius, rings = 0.3, 8
    mesh = build_disc(radius, rings)
    outer = mesh.x[-6 * rings :]
    np.testing.assert_allclose(np.linalg.norm(outer, axis=1), radius, rtol=1e-14)
    np.testing.assert_allclose(mesh.x[:, 2], 0.0)
    np.testing.assert_allclose(mesh.uv, mesh.x[:, :2] / (2 * radius) + 0.5, atol=1e-15)
    np.testing.assert_allclose(mesh.uv[0], (0.5, 0.5))


def test_rotation_and_center_are_applied():
    flat = build_disc(1.0, 3)
    mesh = build_disc(1.0, 3, center=(1.0, 2.0, 3.0), rotation=(90.0, 90.0, 0.0))
    np.testing.assert_allclose(mesh.x[0], (1.0, 2.0, 3.0), atol=1e-15)
    # disc +x goes to -z (about y), disc +y to +z (about x) and then to +x (about y), as in build_grid
    on_x = np.flatnonzero(np.isclose(flat.x[:, 0], 1.0))[0]
    on_y = np.flatnonzero(np.isclose(flat.x[:, 1], np.sqrt(3) / 2) & np.isclose(flat.x[:, 0], 0.5))[0]
    np.testing.assert_allclose(mesh.x[on_x] - mesh.x[0], (0.0, 0.0, -1.0), atol=1e-12)
    np.testing.assert_allclose(mesh.x[on_y] - mesh.x[0], (np.sqrt(3) / 2, 0.0, -0.5), atol=1e-12)
    np.testing.assert_array_equal(mesh.uv, flat.uv)  # uv belongs to the disc, not to the world
    np.testing.assert_array_equal(mesh.triangles, flat.triangles)


@pytest.mark.parametrize("radius, rings", [(0.0, 3), (-1.0, 3), (np.inf, 3), (np.nan, 3), (1.0, 0), (1.0, 2.5)])
def test_bad_arguments_raise(radius, rings):
    with pytest.raises(ValueError, match="disc"):
        build_disc(radius, rings)
