import numpy as np
import pytest

from clothsim.geometry.grid import build_grid
from clothsim.geometry.mesh import triangle_normals, vertex_normals


def test_vertex_order_and_rest_positions():
    nx, ny, sx, sy = 5, 3, 2.0, 0.5
    mesh = build_grid((nx, ny), (sx, sy), center=(1.0, 2.0, 3.0))
    for j in range(ny):
        for i in range(nx):
            expected = ((i / (nx - 1) - 0.5) * sx + 1.0, (j / (ny - 1) - 0.5) * sy + 2.0, 3.0)
            np.testing.assert_allclose(mesh.x[i + nx * j], expected, atol=1e-15)
    assert mesh.grid_resolution == (nx, ny)
    np.testing.assert_allclose(mesh.uv[nx * (ny - 1) + nx - 1], (1.0, 1.0))


def test_two_counter_clockwise_triangles_per_cell():
    mesh = build_grid((4, 6), (1.0, 1.0))
    assert mesh.triangles.shape == (2 * 3 * 5, 3)
    normals = triangle_normals(mesh.x, mesh.triangles)
    np.testing.assert_allclose(normals[:, :2], 0.0, atol=1e-15)
    assert np.all(normals[:, 2] > 0.0)
    np.testing.assert_allclose(0.5 * normals[:, 2].sum(), 1.0)  # areas tile the square
    assert len(np.unique(np.sort(mesh.triangles, axis=1), axis=0)) == len(mesh.triangles)


def test_rotation_about_x_then_y_then_z():
    # +y of the grid goes to +z about x by 90, then that +z goes to +x about y by 90
    mesh = build_grid((2, 3), (1.0, 1.0), rotation=(90.0, 90.0, 0.0))
    top_middle = mesh.x[0 + 2 * 2] - mesh.x[0]  # (i=0, j=2) - (i=0, j=0): the grid's +y edge
    np.testing.assert_allclose(top_middle, (1.0, 0.0, 0.0), atol=1e-12)
    first_edge = mesh.x[1] - mesh.x[0]  # the grid's +x edge: x -> x (about x), then x -> -z (about y)
    np.testing.assert_allclose(first_edge, (0.0, 0.0, -1.0), atol=1e-12)


def test_rotated_normals_follow_rotation():
    mesh = build_grid((4, 4), (1.0, 1.0), rotation=(90.0, 0.0, 0.0))
    np.testing.assert_allclose(vertex_normals(mesh.x, mesh.triangles), np.tile((0.0, -1.0, 0.0), (16, 1)), atol=1e-12)


def test_arrays_are_read_only():
    mesh = build_grid((3, 3), (1.0, 1.0))
    with pytest.raises(ValueError):
        mesh.x[0, 0] = 1.0


@pytest.mark.parametrize("resolution", [(1, 4), (4, 1)])
def test_grid_needs_two_points_per_side(resolution):
    with pytest.raises(ValueError, match="at least 2 x 2"):
        build_grid(resolution, (1.0, 1.0))
