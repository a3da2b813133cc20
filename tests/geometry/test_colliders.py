import numpy as np
import pytest

from clothsim.geometry.colliders import ColliderPlane, ColliderSphere


def test_plane_signed_distance_and_normal():
    plane = ColliderPlane(point=(0.0, 0.0, 1.0), normal=(0.0, 3.0, 4.0))
    points = np.array([[0.0, 0.0, 1.0], [5.0, 0.6, 1.8], [0.0, -0.6, 0.2]])
    phi, normal = plane.signed_distance(points)
    np.testing.assert_allclose(phi, [0.0, 1.0, -1.0], atol=1e-15)
    np.testing.assert_allclose(normal, np.tile((0.0, 0.6, 0.8), (3, 1)))


def test_sphere_signed_distance_negative_inside():
    sphere = ColliderSphere(center=(1.0, 0.0, 0.0), radius=0.5)
    points = np.array([[3.0, 0.0, 0.0], [1.0, 0.25, 0.0], [1.0, 0.0, 0.0]])
    phi, normal = sphere.signed_distance(points)
    np.testing.assert_allclose(phi, [1.5, -0.25, -0.5])
    np.testing.assert_allclose(normal, [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])


def test_plane_normal_must_be_nonzero():
    with pytest.raises(ValueError, match="nonzero"):
        ColliderPlane(normal=(0.0, 0.0, 0.0))
