"""Collider features: the convex edges of boxes, cylinders and closed meshes, against the shapes' own
distances and surfaces."""

import numpy as np
import pytest

from clothsim.geometry import sdf
from clothsim.geometry.collider_features import RIM_SEGMENTS, mesh_features, shape_features
from clothsim.geometry.collider_meshes import collider_surface


def shape_phi(kind, params, points):
    return np.array([sdf.shape_sdf(kind, params, np.zeros(0), *p)[0] for p in points])


def edge_set(features):
    return {tuple(sorted((tuple(np.round(r[0:3], 9)), tuple(np.round(r[3:6], 9))))) for r in features}


def test_box_edges_lie_on_the_box_with_its_face_normals():
    params = np.zeros(sdf.COLLIDER_PARAM_WIDTH)
    params[:3] = 0.5, 0.2, 0.05
    features = shape_features(sdf.KIND_BOX, params)
    assert features.shape == (12, 12)
    lengths = np.sort(np.linalg.norm(features[:, 3:6] - features[:, 0:3], axis=1))
    assert np.allclose(lengths, np.repeat([0.1, 0.4, 1.0], 4))
    for s in (0.0, 0.3, 1.0):
        points = features[:, 0:3] + s * (features[:, 3:6] - features[:, 0:3])
        assert np.allclose(shape_phi(sdf.KIND_BOX, params, points), 0.0, atol=1e-12)
    for row in features:
        middle = 0.5 * (row[0:3] + row[3:6])
        # each normal is that of a face through the edge: a step along it leaves the box by the step
        for normal in (row[6:9], row[9:12]):
            assert np.abs(normal).sum() == 1.0
            assert shape_phi(sdf.KIND_BOX, params, [middle + 1e-3 * normal - 1e-2 * (row[6:9] + row[9:12] - normal)])[
                0] == pytest.approx(1e-3)  # fmt: skip
        # and behind both faces is inside
        assert shape_phi(sdf.KIND_BOX, params, [middle - 1e-3 * (row[6:9] + row[9:12])])[0] < 0.0


def test_cylinder_rims_wrap_the_rim_from_outside():
    params = np.zeros(sdf.COLLIDER_PARAM_WIDTH)
    params[:2] = 0.5, 0.025
    features = shape_features(sdf.KIND_CYLINDER, params)
    assert features.shape == (2 * RIM_SEGMENTS, 12)
    ends = np.concatenate([features[:, 0:3], features[:, 3:6], 0.5 * (features[:, 0:3] + features[:, 3:6])])
    phi = shape_phi(sdf.KIND_CYLINDER, params, ends)
    assert phi.min() >= -1e-12  # never inside the solid
    assert phi.max() <= 3.1e-4 * 0.5  # and close to the circle
    assert np.allclose(np.abs(ends[:, 2]), 0.025)


@pytest.mark.parametrize("kind", [sdf.KIND_SPHERE, sdf.KIND_CAPSULE, sdf.KIND_TORUS, sdf.KIND_PLANE])
def test_smooth_shapes_have_no_features(kind):
    params = np.zeros(sdf.COLLIDER_PARAM_WIDTH)
    params[:2] = 0.4, 0.1
    assert shape_features(kind, params).shape == (0, 12)


def test_a_box_mesh_has_the_box_edges_and_its_face_diagonals_are_not_features():
    params = np.zeros(sdf.COLLIDER_PARAM_WIDTH)
    params[:3] = 0.5, 0.2, 0.05
    vertices, triangles = collider_surface(sdf.KIND_BOX, params)
    from_mesh = mesh_features(vertices, triangles, closed=True)
    analytic = shape_features(sdf.KIND_BOX, params)
    assert edge_set(from_mesh) == edge_set(analytic)
    # a mesh wound inside out has the same edges, still with outward normals
    inverted = mesh_features(vertices, triangles[:, ::-1], closed=True)
    assert edge_set(inverted) == edge_set(analytic)
    for features in (from_mesh, inverted):
        middle = 0.5 * (features[:, 0:3] + features[:, 3:6])
        outward = features[:, 6:9] + features[:, 9:12]
        assert np.all(shape_phi(sdf.KIND_BOX, params, middle + 1e-3 * outward) > 0.0)


def test_mesh_rims_are_features_and_gentle_folds_are_not():
    params = np.zeros(sdf.COLLIDER_PARAM_WIDTH)
    params[:2] = 0.3, 0.2
    vertices, triangles = collider_surface(sdf.KIND_CYLINDER, params)
    features = mesh_features(vertices, triangles, closed=True)
    assert len(features) == 2 * 48  # the two rims of the 48-sided cylinder, not its 7.5 deg wall folds
    assert np.allclose(np.abs(features[:, [2, 5]]), 0.2)
    sphere = collider_surface(sdf.KIND_SPHERE, params)
    assert len(mesh_features(*sphere, closed=True)) == 0
    assert len(mesh_features(vertices, triangles, closed=False)) == 0  # an open mesh has no outside
