"""Garment panels: Triangle's meshes of the outlines, their placement, and the seams' matching vertices."""

import math
import re

import numpy as np
import pytest

from clothsim.geometry.panels import Panel, Seam, build_garment, outline_area

SQUARE = np.array([[0.0, 0.0], [0.4, 0.0], [0.4, 0.4], [0.0, 0.4]])
L_SHAPE = np.array([[0.0, 0.0], [0.3, 0.0], [0.3, 0.1], [0.1, 0.1], [0.1, 0.3], [0.0, 0.3]])


def _edges(triangles):
    edges = np.sort(np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
    unique, counts = np.unique(edges, axis=0, return_counts=True)
    return unique, counts


def _angles(x, triangles):
    corners = x[triangles][:, :, :2]
    angles = []
    for k in range(3):
        a, b = corners[:, (k + 1) % 3] - corners[:, k], corners[:, (k + 2) % 3] - corners[:, k]
        cos = (a * b).sum(1) / np.linalg.norm(a, axis=1) / np.linalg.norm(b, axis=1)
        angles.append(np.degrees(np.arccos(np.clip(cos, -1, 1))))
    return np.concatenate(angles)


@pytest.mark.parametrize("h", [0.02, 0.005])  # m: the second's area limit, 1.6e-5 m^2, once went to Triangle as 1.6e-05
@pytest.mark.parametrize("outline", [SQUARE, L_SHAPE], ids=["square", "L"])
def test_a_panel_is_filled_with_quality_triangles_of_the_edge_length(outline, h):
    garment = build_garment([Panel("p", outline)], [], h)
    uv, triangles = garment.mesh.uv, garment.mesh.triangles
    np.testing.assert_array_equal(uv, garment.mesh.uv)
    corners = uv[triangles]
    e1, e2 = corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]
    signed = 0.5 * (e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    assert signed.min() > 0  # counter-clockwise seen from the front
    assert math.isclose(signed.sum(), outline_area(outline), rel_tol=1e-12)  # the outline is filled exactly
    assert _angles(uv, triangles).min() > 28.0  # Triangle's q30, to rounding
    edges, counts = _edges(triangles)
    lengths = np.linalg.norm(uv[edges[:, 1]] - uv[edges[:, 0]], axis=1)
    assert 0.9 * h < lengths.mean() < 1.15 * h and lengths.max() < 2.0 * h
    # the boundary is the outline, split evenly: every boundary edge lies on one outline edge
    boundary = edges[counts == 1]
    assert len(boundary) == sum(len(e) - 1 for e in garment.outline_edges["p"])
    for points in garment.outline_edges["p"]:
        steps = np.diff(uv[points], axis=0)
        np.testing.assert_allclose(np.linalg.norm(steps, axis=1), np.linalg.norm(steps, axis=1).mean(), rtol=1e-9)


def test_a_flat_panel_sits_centred_and_turned_and_its_rest_shape_follows_the_grain():
    panel = Panel("p", SQUARE, center=(1.0, 2.0, 3.0), rotation=(90.0, 0.0, 0.0), grain=30.0)
    garment = build_garment([panel], [], 0.05)
    mesh = garment.mesh
    np.testing.assert_allclose((mesh.x.max(axis=0) + mesh.x.min(axis=0)) / 2, (1.0, 2.0, 3.0), atol=1e-12)
    np.testing.assert_allclose(mesh.x[:, 1], 2.0, atol=1e-12)  # turned 90 deg about x: upright, facing -y
    # the flat rest shape is the pattern turned by -grain: its x axis is the warp
    g = math.radians(30.0)
    expected = mesh.uv @ np.array([[math.cos(g), -math.sin(g)], [math.sin(g), math.cos(g)]])
    np.testing.assert_allclose(garment.flat[:, :2], expected, atol=1e-12)
    np.testing.assert_array_equal(garment.flat[:, 2], 0.0)


def test_a_wrapped_panel_keeps_its_lengths_and_curls_towards_its_back():
    radius = 0.2
    garment = build_garment([Panel("p", SQUARE, wrap_radius=radius)], [], 0.02)
    mesh = garment.mesh
    edges, _ = _edges(mesh.triangles)
    flat = np.linalg.norm(garment.flat[edges[:, 1]] - garment.flat[edges[:, 0]], axis=1)
    placed = np.linalg.norm(mesh.x[edges[:, 1]] - mesh.x[edges[:, 0]], axis=1)
    # an arc of length s has chord 2 r sin(s / 2r): at most s^3 / 24 r^2 shorter
    assert np.all(flat - placed <= flat**3 / (24 * radius**2) + 1e-12) and np.all(placed <= flat + 1e-12)
    # every vertex on the cylinder of that radius whose axis runs along y, behind the panel (z = -r)
    np.testing.assert_allclose(np.hypot(mesh.x[:, 0], mesh.x[:, 2] + radius), radius, atol=1e-12)
    assert mesh.x[:, 2].max() <= 1.0 + 1e-12 and mesh.x[:, 2].min() < 1.0 - 0.05 * radius


def test_seams_pair_matching_vertices_from_each_edge_start_or_reversed():
    wide = np.array([[0.0, 0.0], [0.6, 0.0], [0.6, 0.3], [0.0, 0.3]])
    tall = np.array([[0.0, 0.0], [0.3, 0.0], [0.3, 0.6], [0.0, 0.6]])  # edge 1 is 0.6 m, as wide's edge 0
    for reverse in (False, True):
        garment = build_garment([Panel("a", wide), Panel("b", tall, center=(1, 0, 0))],
                                [Seam("a", 0, "b", 1, reverse=reverse)], 0.07)  # fmt: skip
        pairs, uv = garment.seam_pairs, garment.mesh.uv
        a_side, b_side = garment.outline_edges["a"][0], garment.outline_edges["b"][1]
        assert len(a_side) == len(b_side) == len(pairs) == 10  # 0.6 / 0.07 -> 9 segments, 10 points
        np.testing.assert_array_equal(pairs[:, 0], a_side)
        np.testing.assert_array_equal(pairs[:, 1], b_side[::-1] if reverse else b_side)
        along_a = uv[pairs[:, 0], 0] / 0.6  # a's edge 0 runs in +x
        along_b = uv[pairs[:, 1], 1] / 0.6  # b's edge 1 runs in +y
        np.testing.assert_allclose(along_b, 1 - along_a if reverse else along_a, atol=1e-12)
        assert np.all(garment.panel_of_vertex[pairs[:, 1]] == 1)


def test_a_dart_sews_two_edges_of_one_panel_without_joining_a_vertex_to_itself():
    notch = np.array([[0.0, 0.0], [0.4, 0.0], [0.4, 0.4], [0.2, 0.2], [0.0, 0.4]])  # edges 2 and 3 meet at the tip
    garment = build_garment([Panel("p", notch)], [Seam("p", 2, "p", 3, reverse=True)], 0.03)
    pairs = garment.seam_pairs
    assert len(pairs) == len(garment.outline_edges["p"][2]) - 1 and np.all(pairs[:, 0] != pairs[:, 1])


@pytest.mark.parametrize(
    "panels, seams, message",
    [
        ([Panel("p", SQUARE[::-1])], [], "panels[0].outline: the corners run clockwise"),
        ([Panel("p", np.array([[0, 0], [1, 1], [1, 0], [0, 1.0]]))], [], "panels[0].outline: edges 0 and 2 cross"),
        ([Panel("p", np.array([[0, 0], [1, 0], [1, 0], [0, 1.0]]))], [], "edge 1 has no length"),
        ([Panel("p", np.array([[0, 0], [1, 0], [0.5, 0], [0.5, 1.0]]))], [], "edges 0 and 1 overlap"),
        ([Panel("p", SQUARE[:2])], [], "give at least 3 corners"),
        ([Panel("p", SQUARE), Panel("p", SQUARE)], [], "panels[1]: the name 'p' is taken by panels[0]"),
        ([Panel("p", SQUARE)], [Seam("p", 0, "q", 1)], "seams[0].b: no panel named 'q' (panels: p)"),
        ([Panel("p", SQUARE)], [Seam("p", 4, "p", 1)], "seams[0].a: p has edges 0..3, not 4"),
        ([Panel("p", SQUARE)], [Seam("p", 0, "p", 2), Seam("p", 2, "p", 1)], "p:2 is already sewn by seams[0]"),
        ([Panel("p", SQUARE), Panel("q", L_SHAPE)], [Seam("p", 0, "q", 1)],
         "seams[0]: p:0 is 0.4 m long and q:1 0.1 m; a seam joins edges of equal length"),
    ],
)
def test_bad_patterns_say_what_is_wrong(panels, seams, message):
    with pytest.raises(ValueError, match=re.escape(message)):
        build_garment(panels, seams, 0.05)
