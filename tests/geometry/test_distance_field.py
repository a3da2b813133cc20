"""Mesh colliders against the closed forms of the shapes their meshes approximate."""

import numpy as np
import pytest
import trimesh

from clothsim.geometry.colliders import ColliderBox, ColliderMesh, ColliderSphere
from clothsim.geometry.distance_field import build_distance_field, is_closed

RNG = np.random.default_rng(5)


def mesh_collider(mesh, resolution=48, **pose):
    field = build_distance_field(mesh.vertices, mesh.faces, resolution=resolution)
    return ColliderMesh(field=field, **pose)


def near_surface_points(exact, count=4000, spread=0.3):
    points = RNG.uniform(-spread, spread, size=(count, 3))
    phi, normal = exact.signed_distance(points)
    # pull half of them to within a few centimetres of the surface
    half = count // 2
    points[:half] -= (phi[:half] - RNG.uniform(-0.02, 0.03, half))[:, None] * normal[:half]
    return points


def test_box_mesh_matches_the_box():
    size = (0.4, 0.3, 0.2)
    mesh = trimesh.creation.box(extents=size)
    collider = mesh_collider(mesh, translate=(0.1, 0.0, 0.2), rotation=(10.0, 0.0, 30.0))
    exact = ColliderBox(center=(0.1, 0.0, 0.2), size=size, rotation=(10.0, 0.0, 30.0))
    points = near_surface_points(exact) + (0.1, 0.0, 0.2)
    phi, normal = collider.signed_distance(points)
    phi_exact, normal_exact = exact.signed_distance(points)
    spacing = collider.field.spacing
    assert collider.field.signed
    band = np.abs(phi_exact) < 2 * spacing  # the exactly sampled band (farther: a lower bound)
    np.testing.assert_allclose(phi[band], phi_exact[band], atol=0.5 * spacing)
    assert np.all(phi[~band] * np.sign(phi_exact[~band]) <= np.abs(phi_exact[~band]) + 0.5 * spacing)
    assert np.all(np.sign(phi[np.abs(phi_exact) > spacing]) == np.sign(phi_exact[np.abs(phi_exact) > spacing]))
    faces = band & (np.abs(phi_exact) > spacing)  # away from the sampled kink of the surface
    flat = np.sum(normal * normal_exact, axis=1)
    assert np.median(flat[faces]) > 0.999 and np.mean(flat[faces] > 0.9) > 0.95


def test_sphere_mesh_matches_the_sphere():
    mesh = trimesh.creation.icosphere(subdivisions=4, radius=0.25)
    collider = mesh_collider(mesh, resolution=64)
    exact = ColliderSphere(center=(0.0, 0.0, 0.0), radius=0.25)
    points = near_surface_points(exact)
    phi, normal = collider.signed_distance(points)
    phi_exact, normal_exact = exact.signed_distance(points)
    facet_sag = 0.25 * (1 - np.cos(np.radians(2.5)))  # icosphere level 4: edges span about 5 degrees
    band = np.abs(phi_exact) < 2 * collider.field.spacing
    np.testing.assert_allclose(phi[band], phi_exact[band], atol=0.25 * collider.field.spacing + facet_sag)
    assert np.all(np.sum(normal[band] * normal_exact[band], axis=1) > 0.99)


def test_far_points_get_a_safe_lower_bound():
    mesh = trimesh.creation.box(extents=(0.2, 0.2, 0.2))
    collider = mesh_collider(mesh, resolution=16)
    points = np.array([[5.0, 0.0, 0.0], [0.0, 0.5, 0.0], [0.3, 0.3, 0.3]])
    phi, _ = collider.signed_distance(points)
    exact, _ = ColliderBox(size=(0.2, 0.2, 0.2)).signed_distance(points)
    assert np.all(phi <= exact + 1e-12) and np.all(phi > 0.0)


def test_open_mesh_is_unsigned_and_closed_detection():
    box = trimesh.creation.box(extents=(0.3, 0.3, 0.3))
    assert is_closed(box.faces)
    lid_off = box.faces[np.abs(box.face_normals[:, 2] - 1.0) > 1e-9]  # drop the two +z triangles
    assert not is_closed(lid_off)
    field = build_distance_field(box.vertices, lid_off, resolution=32)
    collider = ColliderMesh(field=field)
    assert not field.signed
    phi, _ = collider.signed_distance(RNG.uniform(-0.3, 0.3, size=(500, 3)))
    assert phi.min() >= 0.0
    assert 0.0 < collider.signed_distance([[0.0, 0.0, 0.0]])[0][0] <= 0.15  # deep: a lower bound
    near_wall = collider.signed_distance([[0.13, 0.0, 0.0]])[0][0]  # inside the open box, 2 cm from a wall
    assert near_wall == pytest.approx(0.02, abs=0.5 * field.spacing)


def test_degenerate_meshes_are_refused():
    with pytest.raises(ValueError, match="no triangle with area"):
        build_distance_field(np.zeros((3, 3)), np.array([[0, 1, 2]]))
