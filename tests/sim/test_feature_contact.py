"""Cloth triangles against collider edges: a sheet folded over a box's edge, its particles all clear of the
box, its triangles cut by the edge, is pushed off the edge and nothing else moves."""

import numpy as np
import pytest

from clothsim.geometry.colliders import ColliderBox, ColliderSphere
from clothsim.geometry.proximity import count_segment_crossings, segment_triangle_closest
from clothsim.sim.feature_contact import (
    FEATURE_SLACK,
    FeatureContactWorkspace,
    count_feature_crossings,
    resolve_feature_contacts,
)
from clothsim.sim.state import initial_state
from tests.builders import grid_model

THICKNESS = 0.004  # m
BOX = ColliderBox(center=(0.1, -0.2, 0.3), size=(0.6, 0.6, 0.2), rotation=(0.0, 0.0, 30.0), thickness=THICKNESS)


def world_edges(model, state):
    """The colliders' feature segments in the world at the state's poses."""
    a, b = [], []
    for c in range(len(model.colliders)):
        pose = state.collider_pose[c]
        rotation = pose[3:12].reshape(3, 3)
        rows = model.collider_features[model.collider_feature_offset[c] : model.collider_feature_offset[c + 1]]
        a.append(rows[:, 0:3] @ rotation.T + pose[:3])
        b.append(rows[:, 3:6] @ rotation.T + pose[:3])
    return np.concatenate(a), np.concatenate(b)


def clearance(model, x, a, b):
    """The smallest distance [m] between a feature segment and a cloth triangle (brute force)."""
    best = np.inf
    for p0, p1 in zip(a, b):
        for i, j, k in model.triangles:
            best = min(best, segment_triangle_closest(*p0, *p1, *x[i], *x[j], *x[k])[0])
    return np.sqrt(best)


def folded_over_the_edge(model, corner_gap, twist):
    """The grid bent over the box's +x top edge: its first columns on the top, the rest down the side, each part
    ``1.2 THICKNESS`` off its face; the two columns at the fold are ``corner_gap`` [m] short of the edge, plus
    ``twist`` [m] times y over the half width: the triangles between them pass under the edge where that exceeds
    ``1.2 THICKNESS``, the edge itself crossing them where it is about that."""
    nx, ny = model.grid_resolution
    half = 0.5 * np.array(BOX.size)
    rest = model.x_rest - model.x_rest.min(axis=0)
    column = np.rint(rest[:, 0] / (rest[:, 0].max() / (nx - 1))).astype(int)
    spacing = rest[:, 0].max() / (nx - 1)
    fold = nx // 2
    local = np.zeros_like(rest)
    local[:, 1] = rest[:, 1] - 0.5 * rest[:, 1].max()
    gap = corner_gap + twist * local[:, 1] / local[:, 1].max()
    top = column < fold
    local[top, 0] = half[0] - gap[top] - (fold - 1 - column[top]) * spacing
    local[top, 2] = half[2] + 1.2 * THICKNESS
    local[~top, 0] = half[0] + 1.2 * THICKNESS
    local[~top, 2] = half[2] - gap[~top] - (column[~top] - fold) * spacing
    rotation = BOX.rest_pose()[1]
    return local @ rotation.T + np.array(BOX.center)


def folded_case(*, pinned=(), corner_gap=1.2 * THICKNESS, twist=0.01):
    model = grid_model((8, 6), size=(0.28, 0.2), colliders=(BOX,), pinned=pinned, gravity=(0.0, 0.0, 0.0))
    state = initial_state(model, x=folded_over_the_edge(model, corner_gap, twist))
    phi, _ = BOX.signed_distance(state.x)
    assert phi.min() >= THICKNESS  # the particles alone see nothing to do
    return model, state


def test_a_fold_cut_by_the_edge_is_pushed_off_it():
    model, state = folded_case()
    a, b = world_edges(model, state)
    assert count_segment_crossings(state.x, model.triangles, a, b) > 0
    assert count_feature_crossings(model, state.x, state.collider_pose) == count_segment_crossings(
        state.x, model.triangles, a, b)
    # everything moving towards the edge, 0.5 m/s
    rotation = BOX.rest_pose()[1]
    towards = -rotation @ np.array([1.0, 0.0, 1.0]) / np.sqrt(2.0)
    v_in = np.tile(0.5 * towards, (len(state.x), 1))
    x_in, x, v = state.x.copy(), state.x.copy(), v_in.copy()
    work = FeatureContactWorkspace(model)
    resolve_feature_contacts(model, x_in, x, v, state.collider_pose, state.collider_pose, work, dynamic=True)
    assert work.contacts > 0
    assert count_segment_crossings(x, model.triangles, a, b) == 0
    assert clearance(model, x, a, b) >= (1.0 - FEATURE_SLACK) * THICKNESS - 1e-9
    phi, _ = BOX.signed_distance(x)
    assert phi.min() >= THICKNESS * (1.0 - 1e-9)  # pushed outwards, into no face
    moved = np.linalg.norm(x - x_in, axis=1) > 0.0
    assert 0 < moved.sum() < len(x) // 2  # only the fold moved
    assert np.array_equal(v[~moved], v_in[~moved])
    # the fold stops approaching the edge (inelastic), and gains no speed from the push
    assert np.all(v[moved] @ -towards < 0.5 * (1.0 - 1e-3))
    assert np.all(np.linalg.norm(v, axis=1) <= 0.5 * (1.0 + 1e-12))


def test_pinned_particles_stay_and_the_fold_is_still_cleared():
    model, state = folded_case(pinned=np.arange(0, 48, 8))
    a, b = world_edges(model, state)
    x_in, x, v = state.x.copy(), state.x.copy(), np.zeros_like(state.x)
    resolve_feature_contacts(model, x_in, x, v, state.collider_pose, state.collider_pose,
                             FeatureContactWorkspace(model), dynamic=False)  # fmt: skip
    assert np.array_equal(x[model.pinned], x_in[model.pinned])
    assert np.all(v == 0.0)  # a quasi-static solver has none
    assert count_segment_crossings(x, model.triangles, a, b) == 0


@pytest.mark.parametrize("corner_gap", [-0.01, -0.005])
def test_a_fold_clear_of_the_edge_is_left_alone(corner_gap):
    # the fold columns beyond the edge (negative gap: the sheet wraps around it) are farther than the thickness
    model, state = folded_case(corner_gap=corner_gap, twist=0.0)
    a, b = world_edges(model, state)
    assert clearance(model, state.x, a, b) > THICKNESS
    x = state.x.copy()
    work = FeatureContactWorkspace(model)
    resolve_feature_contacts(model, state.x, x, np.zeros_like(x), state.collider_pose, state.collider_pose, work,
                             dynamic=True)  # fmt: skip
    assert work.contacts == 0 and np.array_equal(x, state.x)


def test_smooth_colliders_have_no_feature_pass():
    model = grid_model((4, 4), colliders=(ColliderSphere(center=(0.0, 0.0, 0.0), radius=0.5),))
    assert len(model.collider_features) == 0


def test_a_sheet_lying_over_a_corner_is_left_alone():
    # flat on the top's offset surface (within the slack), reaching past a corner: beyond the
    # vertical edge's upper end, where the top face, not that edge's two faces, bounds the solid
    model = grid_model((9, 9), size=(0.2, 0.2), colliders=(BOX,), gravity=(0.0, 0.0, 0.0))
    rest = model.x_rest - model.x_rest.mean(axis=0)
    half = 0.5 * np.array(BOX.size)
    height = np.full(len(rest), half[2] + 0.995 * THICKNESS)
    local = np.column_stack([rest[:, 0] + half[0], rest[:, 1] - half[1], height])
    state = initial_state(model, x=local @ BOX.rest_pose()[1].T + np.array(BOX.center))
    x = state.x.copy()
    work = FeatureContactWorkspace(model)
    resolve_feature_contacts(model, state.x, x, np.zeros_like(x), state.collider_pose, state.collider_pose, work,
                             dynamic=True)  # fmt: skip
    assert work.contacts == 0 and np.array_equal(x, state.x)
