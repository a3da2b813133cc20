import numpy as np
import pytest

from clothsim.geometry.disc import build_disc
from clothsim.geometry.grid import build_grid
from clothsim.geometry.material_frame import material_coordinates, rest_shape_matrices

RIGHT_TRIANGLE = np.array([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 1.0, 0.0]])


def corner_lengths(points):
    """Return the three edge lengths of each triangle, shape (T, 3), from (T, 3, d) corners."""
    return np.linalg.norm(np.roll(points, -1, axis=1) - points, axis=2)


def signed_areas(coords):
    e1, e2 = coords[:, 1] - coords[:, 0], coords[:, 2] - coords[:, 0]
    return 0.5 * (e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])


@pytest.mark.parametrize("rotation", [(0.0, 0.0, 0.0), (90.0, 0.0, 0.0), (30.0, -50.0, 120.0), (0.0, 90.0, 0.0)])
def test_grid_lies_in_its_own_uv_frame(rotation):
    # warp = the grid's i direction: the flat grid's (uv * size) corner differences, to 1e-12
    size = np.array([1.5, 0.8])
    mesh = build_grid((5, 4), tuple(size), center=(0.3, -1.0, 2.0), rotation=rotation)
    coords = material_coordinates(mesh.x, mesh.triangles, corner_uv=mesh.uv[mesh.triangles])
    flat = mesh.uv[mesh.triangles] * size
    assert coords.shape == (len(mesh.triangles), 3, 2)
    np.testing.assert_allclose(coords, flat - flat[:, :1], atol=1e-12)
    if rotation == (0.0, 0.0, 0.0):
        # without uv the warp is world x, which is the unrotated grid's i direction
        np.testing.assert_allclose(material_coordinates(mesh.x, mesh.triangles), flat - flat[:, :1], atol=1e-12)


def test_edge_lengths_are_preserved_on_a_curved_mesh():
    rng = np.random.default_rng(7)
    disc = build_disc(1.0, 6)
    x = disc.x.copy()
    x[:, 2] = 0.4 * np.sin(2.0 * x[:, 0]) * np.cos(3.0 * x[:, 1]) + 0.01 * rng.standard_normal(len(x))
    corner_uv = rng.uniform(-1.0, 1.0, size=(len(disc.triangles), 3, 2))
    for uv in (corner_uv, None):
        coords = material_coordinates(x, disc.triangles, corner_uv=uv)
        np.testing.assert_allclose(corner_lengths(coords), corner_lengths(x[disc.triangles]), rtol=1e-12)
        np.testing.assert_array_equal(coords[:, 0], 0.0)  # corner 0 at the origin
        assert np.all(signed_areas(coords) > 0.0)  # counter-clockwise stays counter-clockwise


def test_flipped_triangles_stay_counter_clockwise_about_their_own_normal():
    x = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 0.0]])
    triangles = np.array([[0, 1, 2], [1, 2, 3]])  # the second faces -z
    coords = material_coordinates(x, triangles)
    assert np.all(signed_areas(coords) > 0.0)
    np.testing.assert_allclose(coords[1], [[0.0, 0.0], [-1.0, -1.0], [0.0, -1.0]], atol=1e-15)  # weft = -y


@pytest.mark.parametrize("degrees", [30.0, -75.0])
def test_rotating_the_uv_rotates_the_frame(degrees):
    # u = cos(a) x - sin(a) y grows fastest along (cos a, -sin a): the frame turns by -a, the coordinates by +a
    a = np.radians(degrees)
    turn = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    mesh = build_grid((3, 3), (1.0, 1.0))
    uv = mesh.x[:, :2] @ turn.T
    coords = material_coordinates(mesh.x, mesh.triangles, corner_uv=uv[mesh.triangles])
    relative = mesh.x[mesh.triangles][:, :, :2] - mesh.x[mesh.triangles][:, :1, :2]
    np.testing.assert_allclose(coords, relative @ turn.T, atol=1e-12)


def test_degenerate_uv_falls_back_to_world_x_then_world_y():
    # constant u (v still varies) gives no warp: fall back to world x in the plane
    tilted = RIGHT_TRIANGLE @ np.array([[1.0, 0.0, 0.0], [0.0, 0.6, 0.8], [0.0, -0.8, 0.6]]).T
    constant_u = np.array([[[0.5, 0.0], [0.5, 1.0], [0.5, 2.0]]])
    coords = material_coordinates(tilted, [[0, 1, 2]], corner_uv=constant_u)
    np.testing.assert_allclose(coords[0], [[0.0, 0.0], [2.0, 0.0], [0.0, 1.0]], atol=1e-15)
    # a triangle in the y-z plane has world x as its normal: world y is the warp
    side = RIGHT_TRIANGLE[:, [2, 0, 1]]  # corners (0,0,0), (0,2,0), (0,0,1): normal +x
    coords = material_coordinates(side, [[0, 1, 2]])
    np.testing.assert_allclose(coords[0], [[0.0, 0.0], [2.0, 0.0], [0.0, 1.0]], atol=1e-15)


def test_rest_shape_matrices_invert_the_edge_matrix():
    rng = np.random.default_rng(3)
    disc = build_disc(1.0, 4)
    x = disc.x + 0.05 * rng.standard_normal(disc.x.shape)
    coords = material_coordinates(x, disc.triangles, corner_uv=disc.uv[disc.triangles])
    inverse, area = rest_shape_matrices(coords)
    edges = np.stack([coords[:, 1] - coords[:, 0], coords[:, 2] - coords[:, 0]], axis=2)  # columns
    np.testing.assert_allclose(inverse @ edges, np.broadcast_to(np.eye(2), inverse.shape), atol=1e-12)
    world = x[disc.triangles]
    world_area = 0.5 * np.linalg.norm(np.cross(world[:, 1] - world[:, 0], world[:, 2] - world[:, 0]), axis=1)
    np.testing.assert_allclose(area, world_area, rtol=1e-12)
    inverse, area = rest_shape_matrices(material_coordinates(RIGHT_TRIANGLE, [[0, 1, 2]]))
    np.testing.assert_allclose(inverse[0], [[0.5, 0.0], [0.0, 1.0]])
    np.testing.assert_allclose(area, [1.0])


def test_degenerate_triangle_raises_naming_it():
    x = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [2.0, 0.0, 0.0]])
    triangles = [[0, 1, 2], [0, 1, 3]]  # the second is a line
    with pytest.raises(ValueError, match="triangle 1 is degenerate"):
        material_coordinates(x, triangles)
    flat = np.array([[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]], [[0.0, 0.0], [1.0, 0.0], [2.0, 1e-15]]])
    with pytest.raises(ValueError, match="triangle 1 is degenerate"):
        rest_shape_matrices(flat)
    with pytest.raises(ValueError, match="triangle 0"):
        rest_shape_matrices(flat[:1, [0, 2, 1]])  # clockwise


def test_corner_uv_shape_is_checked():
    with pytest.raises(ValueError, match="corner_uv must have shape"):
        material_coordinates(RIGHT_TRIANGLE, [[0, 1, 2]], corner_uv=np.zeros((3, 2)))
