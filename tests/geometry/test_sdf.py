"""Signed distances of every analytic collider against an independent reference.

The reference distance is the distance to a dense sample of the shape's surface (k-d tree), and the
reference sign is an inside test written independently of the SDF. Tolerance: the sampling gap.
"""

import numpy as np
import pytest
from scipy.spatial import cKDTree

from clothsim.core.linalg import rotation_between, rotation_matrix_xyz
from clothsim.geometry.colliders import ColliderBox, ColliderCapsule, ColliderCylinder, ColliderSphere, ColliderTorus

RNG = np.random.default_rng(11)


def grid2(n):
    u, v = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n))
    return u.ravel(), v.ravel()


def box_surface(h, n=240):
    u, v = grid2(n)
    faces = []
    for axis in range(3):
        a, b = (axis + 1) % 3, (axis + 2) % 3
        for sign in (-1.0, 1.0):
            p = np.zeros((len(u), 3))
            p[:, axis] = sign * h[axis]
            p[:, a] = (2 * u - 1) * h[a]
            p[:, b] = (2 * v - 1) * h[b]
            faces.append(p)
    return np.concatenate(faces)


def cylinder_surface(r, half, n=400):
    u, v = grid2(n)
    angle = 2 * np.pi * u
    side = np.stack([r * np.cos(angle), r * np.sin(angle), (2 * v - 1) * half], axis=1)
    radius = r * np.sqrt(v)
    caps = [
        np.stack([radius * np.cos(angle), radius * np.sin(angle), np.full_like(u, s * half)], axis=1) for s in (-1, 1)
    ]
    return np.concatenate([side, *caps])


def capsule_surface(r, half, n=400):
    u, v = grid2(n)
    angle = 2 * np.pi * u
    side = np.stack([r * np.cos(angle), r * np.sin(angle), (2 * v - 1) * half], axis=1)
    polar = np.arccos(1 - v)  # 0..pi/2 uniform in area
    caps = [
        np.stack(
            [r * np.sin(polar) * np.cos(angle), r * np.sin(polar) * np.sin(angle), s * (half + r * np.cos(polar))], 1
        )
        for s in (-1, 1)
    ]
    return np.concatenate([side, *caps])


def torus_surface(big, small, n=500):
    u, v = grid2(n)
    a, b = 2 * np.pi * u, 2 * np.pi * v
    return np.stack(
        [(big + small * np.cos(b)) * np.cos(a), (big + small * np.cos(b)) * np.sin(a), small * np.sin(b)], 1
    )


CAPSULE_HALF = 0.5 * np.linalg.norm((0.4, 0.1, 0.2))

CASES = {
    "box": (
        ColliderBox(center=(0.1, -0.2, 0.3), size=(0.6, 0.4, 0.2), rotation=(20.0, 35.0, -50.0)),
        lambda: box_surface((0.3, 0.2, 0.1)),
        lambda q: np.all(np.abs(q) < (0.3, 0.2, 0.1), axis=1),
    ),
    "cylinder": (
        ColliderCylinder(center=(0.0, 0.3, 0.1), radius=0.25, height=0.3, axis=(1.0, 1.0, 0.5)),
        lambda: cylinder_surface(0.25, 0.15),
        lambda q: (np.hypot(q[:, 0], q[:, 1]) < 0.25) & (np.abs(q[:, 2]) < 0.15),
    ),
    "capsule": (
        ColliderCapsule(p0=(-0.2, 0.0, 0.1), p1=(0.2, 0.1, 0.3), radius=0.1),
        lambda: capsule_surface(0.1, CAPSULE_HALF),
        lambda q: np.hypot(np.hypot(q[:, 0], q[:, 1]), q[:, 2] - np.clip(q[:, 2], -CAPSULE_HALF, CAPSULE_HALF)) < 0.1,
    ),
    "torus": (
        ColliderTorus(center=(0.2, 0.0, -0.1), major_radius=0.3, minor_radius=0.08, axis=(0.0, 1.0, 1.0)),
        lambda: torus_surface(0.3, 0.08),
        lambda q: (np.hypot(q[:, 0], q[:, 1]) - 0.3) ** 2 + q[:, 2] ** 2 < 0.08**2,
    ),
}


def local_frame(collider):
    center, rotation = collider.rest_pose()
    return center, rotation


@pytest.mark.parametrize("name", sorted(CASES))
def test_distance_sign_and_normal_against_an_independent_reference(name):
    collider, surface, inside = CASES[name]
    center, rotation = local_frame(collider)
    samples = surface()
    gap = 0.006  # the largest spacing of the surface samples [m]
    local = RNG.uniform(-0.45, 0.45, size=(3000, 3))
    # add points near the surface: edges, caps, rims and the torus hole
    near = samples[RNG.integers(len(samples), size=1500)] + RNG.normal(scale=0.01, size=(1500, 3))
    local = np.concatenate([local, near, [[0.0, 0.0, 0.0]]])
    world = center + local @ rotation.T
    phi, normal = collider.signed_distance(world)
    reference = cKDTree(samples).query(local)[0]
    np.testing.assert_allclose(np.abs(phi), reference, atol=gap)
    solid = inside(local)
    assert np.all(phi[solid] <= 1e-12) and np.all(phi[~solid] >= -1e-12)
    # the normal is the gradient of phi (central differences, away from kinks, where |grad| < 1)
    eps = 1e-5
    grad = np.stack(
        [(collider.signed_distance(world + eps * e)[0] - collider.signed_distance(world - eps * e)[0]) / (2 * eps)
         for e in np.eye(3)], axis=1,
    )  # fmt: skip
    smooth = np.abs(np.linalg.norm(grad, axis=1) - 1.0) < 1e-6
    assert smooth.mean() > 0.9
    np.testing.assert_allclose(normal[smooth], grad[smooth], atol=1e-4)
    np.testing.assert_allclose(np.linalg.norm(normal, axis=1), 1.0, atol=1e-12)


def test_closed_forms_at_chosen_points():
    torus = ColliderTorus(center=(0.0, 0.0, 0.0), major_radius=0.3, minor_radius=0.08)
    assert torus.signed_distance(np.zeros((1, 3)))[0][0] == pytest.approx(0.3 - 0.08)  # the hole's centre
    assert torus.signed_distance([[0.3, 0.0, 0.0]])[0][0] == pytest.approx(-0.08)  # the tube's centre line
    box = ColliderBox(center=(0.0, 0.0, 0.0), size=(2.0, 2.0, 2.0))
    assert box.signed_distance([[2.0, 2.0, 2.0]])[0][0] == pytest.approx(np.sqrt(3.0))  # past a corner
    np.testing.assert_allclose(box.signed_distance([[2.0, 2.0, 2.0]])[1][0], np.ones(3) / np.sqrt(3.0))
    cylinder = ColliderCylinder(radius=1.0, height=2.0)
    assert cylinder.signed_distance([[4.0, 0.0, 5.0]])[0][0] == pytest.approx(5.0)  # past the rim: 3-4-5
    assert ColliderSphere(radius=0.5).signed_distance([[0.0, 0.0, 0.1]])[0][0] == pytest.approx(-0.4)


def test_rotation_helpers():
    for target in ([0.0, 0.0, 1.0], [0.0, 0.0, -1.0], [1.0, 2.0, -0.5]):
        rotation = rotation_between((0.0, 0.0, 1.0), target)
        np.testing.assert_allclose(rotation @ (0.0, 0.0, 1.0), np.array(target) / np.linalg.norm(target), atol=1e-12)
        np.testing.assert_allclose(rotation @ rotation.T, np.eye(3), atol=1e-12)
    assert np.linalg.det(rotation_matrix_xyz((10.0, 20.0, 30.0))) == pytest.approx(1.0)
