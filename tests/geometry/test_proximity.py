"""Closest points and triangle overlap against independent references.

Closest points: the returned weights or parameters must name a point pair at the returned distance
(so the distance is never too small), and that distance must be no larger than the best of a dense
sample (point-triangle: also the exact best of the plane projection and the edges; segments: the
sample refined by a bounded optimiser). Triangle overlap: two non-coplanar triangles meet iff an edge
of one meets the other, tested here by solving the 3 x 3 system of the segment parameter and the
barycentrics. Self-intersection lists: a brute-force loop over all triangle pairs.
"""

import time

import numpy as np
import pytest
from scipy.optimize import minimize
from scipy.spatial.transform import Rotation

from clothsim.geometry.proximity import (
    count_segment_crossings,
    count_self_intersections,
    intersecting_triangle_pairs,
    point_triangle_closest,
    segment_segment_closest,
    segment_triangle_closest,
    triangles_intersect,
)

RNG = np.random.default_rng(20240611)


# --------------------------------------------------------------------------- point-triangle


def closest_on_segment(p, a, b):
    """Exact closest point of segment ab to p, by projection and clipping."""
    u = b - a
    length2 = u @ u
    t = 0.0 if length2 == 0.0 else np.clip((p - a) @ u / length2, 0.0, 1.0)
    return a + t * u


def reference_point_triangle(p, a, b, c):
    """Squared distance: the plane projection where it lands inside, else the best edge point."""
    candidates = [closest_on_segment(p, a, b), closest_on_segment(p, b, c), closest_on_segment(p, c, a)]
    basis = np.column_stack([b - a, c - a])
    if np.linalg.matrix_rank(basis, tol=1e-9 * max(np.abs(basis).max(), 1e-300)) == 2:
        (v, w), *_ = np.linalg.lstsq(basis, p - a, rcond=None)
        if v >= 0.0 and w >= 0.0 and v + w <= 1.0:
            candidates.append(a + v * (b - a) + w * (c - a))
    return min(float((p - q) @ (p - q)) for q in candidates)


def sampled_point_triangle(p, a, b, c, n=120):
    """Squared distance to a dense barycentric sample of the triangle (an upper bound)."""
    i, j = np.meshgrid(np.arange(n + 1), np.arange(n + 1))
    keep = i + j <= n
    v, w = i[keep] / n, j[keep] / n
    q = a + v[:, None] * (b - a) + w[:, None] * (c - a)
    return float(np.min(np.sum((q - p) ** 2, axis=1)))


def check_point_triangle(p, a, b, c, tolerance=1e-12):
    """Assert the kernel's answer is consistent and optimal; return its weights."""
    d2, wa, wb, wc = point_triangle_closest(*p, *a, *b, *c)
    assert min(wa, wb, wc) >= 0.0 and abs(wa + wb + wc - 1.0) <= 1e-12
    q = wa * a + wb * b + wc * c
    scale = max(np.abs(np.concatenate([p, a, b, c])).max(), 1.0)
    assert abs(float((p - q) @ (p - q)) - d2) <= 1e-12 * scale**2  # the weights name the distance
    reference = reference_point_triangle(p, a, b, c)
    assert d2 <= reference + tolerance * scale**2
    assert abs(d2 - reference) <= tolerance * scale**2
    return np.array([wa, wb, wc])


def random_triangle():
    return RNG.normal(size=3), RNG.normal(size=3), RNG.normal(size=3)


def test_point_triangle_random_points_reach_every_region():
    regions = {}
    for _ in range(400):
        a, b, c = random_triangle()
        p = (a + b + c) / 3.0 + 2.0 * RNG.normal(size=3)
        weights = check_point_triangle(p, a, b, c)
        regions[tuple(weights > 0.0)] = regions.get(tuple(weights > 0.0), 0) + 1
    # 3 vertices, 3 edges and the face
    assert len(regions) == 7 and min(regions.values()) >= 5, regions


def test_point_triangle_region_by_region_against_sampling():
    for _ in range(30):
        a, b, c = random_triangle()
        normal = np.cross(b - a, c - a)
        normal /= np.linalg.norm(normal)
        height = RNG.normal()
        reach = RNG.uniform(0.1, 2.0)

        def unit(v):
            return v / np.linalg.norm(v)

        def beyond_corner(o, u, v):  # against both edges from o
            return o - reach * (unit(u - o) + unit(v - o))

        def beyond_edge(o, u, v):  # from the edge's midpoint, in the plane, away from v
            along = unit(u - o)
            out = (o - v) - ((o - v) @ along) * along
            return (o + u) / 2 + reach * unit(out)

        targets = {
            (True, False, False): beyond_corner(a, b, c),
            (False, True, False): beyond_corner(b, c, a),
            (False, False, True): beyond_corner(c, a, b),
            (True, True, False): beyond_edge(a, b, c),
            (False, True, True): beyond_edge(b, c, a),
            (True, False, True): beyond_edge(c, a, b),
            (True, True, True): (a + b + c) / 3.0,
        }
        for region, target in targets.items():
            p = target + height * normal
            weights = check_point_triangle(p, a, b, c)
            assert tuple(weights > 0.0) == region
            d2, *_ = point_triangle_closest(*p, *a, *b, *c)
            sampled = sampled_point_triangle(p, a, b, c)
            gap = max(np.linalg.norm(b - a), np.linalg.norm(c - a), np.linalg.norm(c - b)) / 120
            assert d2 <= sampled + 1e-12
            assert np.sqrt(sampled) - np.sqrt(d2) <= gap


def test_point_triangle_points_on_the_plane():
    for _ in range(200):
        a, b, c = random_triangle()
        v, w = RNG.uniform(-0.5, 1.5, size=2)
        p = a + v * (b - a) + w * (c - a)
        check_point_triangle(p, a, b, c)
        if v >= 1e-6 and w >= 1e-6 and v + w <= 1.0 - 1e-6:
            d2, wa, wb, wc = point_triangle_closest(*p, *a, *b, *c)
            assert d2 <= 1e-24
            np.testing.assert_allclose([wb, wc], [v, w], atol=1e-10)
    # the corners themselves
    a, b, c = random_triangle()
    for corner, expected in ((a, [1, 0, 0]), (b, [0, 1, 0]), (c, [0, 0, 1])):
        d2, *weights = point_triangle_closest(*corner, *a, *b, *c)
        assert d2 == 0.0
        np.testing.assert_allclose(weights, expected, atol=1e-12)


@pytest.mark.parametrize(
    "a, b, c",
    [
        ([0.0, 0.0, 0.0], [1.0, 1.0, 0.5], [0.3, 0.3, 0.15]),  # collinear, c between a and b
        ([0.0, 0.0, 0.0], [1.0, 1.0, 0.5], [-2.0, -2.0, -1.0]),  # collinear, a between b and c
        ([0.2, -0.1, 0.4], [0.2, -0.1, 0.4], [1.0, 0.5, -0.3]),  # a = b
        ([0.2, -0.1, 0.4], [1.0, 0.5, -0.3], [1.0, 0.5, -0.3]),  # b = c
        ([0.5, 0.5, 0.5], [0.5, 0.5, 0.5], [0.5, 0.5, 0.5]),  # a point
    ],
)
def test_point_triangle_degenerate_triangles(a, b, c):
    a, b, c = (np.asarray(v) for v in (a, b, c))
    for _ in range(60):
        p = RNG.normal(size=3)
        d2, wa, wb, wc = point_triangle_closest(*p, *a, *b, *c)
        assert np.isfinite(d2) and min(wa, wb, wc) >= 0.0 and abs(wa + wb + wc - 1.0) <= 1e-12
        q = wa * a + wb * b + wc * c
        assert abs(float((p - q) @ (p - q)) - d2) <= 1e-12
        edges = [closest_on_segment(p, a, b), closest_on_segment(p, b, c), closest_on_segment(p, c, a)]
        reference = min(float((p - e) @ (p - e)) for e in edges)
        assert abs(d2 - reference) <= 1e-12


@pytest.mark.parametrize("sine", [1e-3, 1e-5, 1e-7, 1e-10])
def test_point_triangle_slivers(sine):
    a = np.array([0.0, 0.0, 0.0])
    b = np.array([1.0, 0.0, 0.0])
    c = np.array([0.5, sine, 0.0])
    inside_count = 0
    for _ in range(200):
        p = np.array([RNG.uniform(-0.5, 1.5), RNG.uniform(-0.5, 1.0) * sine, RNG.normal()])
        d2, wa, wb, wc = point_triangle_closest(*p, *a, *b, *c)
        q = wa * a + wb * b + wc * c
        assert min(wa, wb, wc) >= 0.0 and abs(float((p - q) @ (p - q)) - d2) <= 1e-12
        # above the sliver the distance is the height over z = 0, which the edges alone miss by ~sine^2
        inside = p[1] >= 0.0 and p[1] <= sine * (1.0 - abs(2.0 * p[0] - 1.0))
        inside_count += inside
        reference = p[2] ** 2 if inside else reference_point_triangle(p, a, b, c)
        assert abs(d2 - reference) <= 1e-13 * reference
    assert inside_count >= 20


# --------------------------------------------------------------------------- segment-segment


def reference_segment_segment(p0, p1, q0, q1, n=101):
    """Squared distance: the best of a dense (s, t) sample, refined by a bounded optimiser."""
    u, v, r = p1 - p0, q1 - q0, p0 - q0

    def distance2(st):
        d = r + st[0] * u - st[1] * v
        return float(d @ d)

    grid = np.linspace(0.0, 1.0, n)
    s, t = np.meshgrid(grid, grid, indexing="ij")
    d = r + s[..., None] * u - t[..., None] * v
    field = np.sum(d * d, axis=-1)
    best = np.unravel_index(np.argmin(field), field.shape)
    start = np.array([grid[best[0]], grid[best[1]]])
    result = minimize(distance2, start, bounds=[(0, 1), (0, 1)], method="L-BFGS-B", options={"ftol": 1e-15})
    return min(float(field.min()), float(result.fun))


def check_segments(p0, p1, q0, q1):
    p0, p1, q0, q1 = (np.asarray(v, dtype=np.float64) for v in (p0, p1, q0, q1))
    d2, s, t = segment_segment_closest(*p0, *p1, *q0, *q1)
    assert 0.0 <= s <= 1.0 and 0.0 <= t <= 1.0
    gap = p0 + s * (p1 - p0) - (q0 + t * (q1 - q0))
    assert abs(float(gap @ gap) - d2) <= 1e-12  # (s, t) name the distance
    reference = reference_segment_segment(p0, p1, q0, q1)
    assert d2 <= reference + 1e-12  # and no point pair is closer
    return d2, s, t


def test_segments_random():
    for _ in range(200):
        check_segments(*RNG.normal(size=(4, 3)))


def test_segments_parallel_and_collinear():
    u = RNG.normal(size=3)
    offset = np.cross(u, RNG.normal(size=3))
    for shift in (-2.0, -1.0, -0.5, 0.0, 0.3, 1.0, 1.7):
        base = RNG.normal(size=3)
        # parallel, same and opposite direction, overlapping or not
        d2, _, _ = check_segments(base, base + u, base + offset + shift * u, base + offset + (shift + 1.2) * u)
        if -1.2 <= shift <= 1.0:
            assert abs(d2 - offset @ offset) <= 1e-12
        check_segments(base, base + u, base + offset + (shift + 1.2) * u, base + offset + shift * u)
        # collinear
        d2, _, _ = check_segments(base, base + u, base + shift * u, base + (shift + 0.5) * u)
        if -0.5 <= shift <= 1.0:
            assert d2 <= 1e-24


@pytest.mark.parametrize("angle", [1e-4, 1e-7, 1e-10])
def test_segments_nearly_parallel(angle):
    p0 = np.array([0.0, 0.0, 0.0])
    p1 = np.array([1.0, 0.0, 0.0])
    for _ in range(40):
        crossing = RNG.uniform(-0.5, 1.5)
        height = RNG.choice([0.0, 1e-3])
        q0 = np.array([crossing - 1.0, -angle, height])  # passes over (crossing, 0, 0) at height
        q1 = np.array([crossing + 1.0, angle, height])
        d2, _, _ = check_segments(p0, p1, q0, q1)
        if 0.0 <= crossing <= 1.0:
            assert abs(d2 - height**2) <= 1e-14
        else:
            # the nearer end of p0 p1 against the line q0 q1 (which reaches past it): exact
            end = p0 if crossing < 0.0 else p1
            v, w = q1 - q0, end - q0
            reference = np.cross(w, v) @ np.cross(w, v) / (v @ v)
            assert abs(d2 - reference) <= 1e-12 * reference


def test_segments_crossing():
    for _ in range(50):
        p0, p1, q0 = RNG.normal(size=(3, 3))
        s, t = RNG.uniform(0.05, 0.95, size=2)
        hit = p0 + s * (p1 - p0)
        q1 = q0 + (hit - q0) / t  # q0 + t (q1 - q0) = hit
        d2, s_found, t_found = check_segments(p0, p1, q0, q1)
        assert d2 <= 1e-20
        np.testing.assert_allclose([s_found, t_found], [s, t], atol=1e-6)


def test_segments_zero_length():
    p, q0, q1 = RNG.normal(size=(3, 3))
    d2, s, t = check_segments(p, p, q0, q1)
    assert s == 0.0
    d2b, s, t = check_segments(q0, q1, p, p)
    assert t == 0.0 and d2b == pytest.approx(d2, abs=1e-15)
    d2, s, t = check_segments(p, p, q0, q0)
    assert d2 == pytest.approx(float((p - q0) @ (p - q0)), rel=1e-15)
    d2, s, t = check_segments(p, p, p, p)
    assert d2 == 0.0


# --------------------------------------------------------------------------- segment-triangle


def sampled_segment_triangle(p0, p1, a, b, c, n=400):
    """Squared distance from a dense sample of the segment to the triangle (an upper bound)."""
    return min(reference_point_triangle(p0 + s * (p1 - p0), a, b, c) for s in np.linspace(0.0, 1.0, n + 1))


def check_segment_triangle(p0, p1, a, b, c):
    d2, s, wa, wb, wc = segment_triangle_closest(*p0, *p1, *a, *b, *c)
    assert 0.0 <= s <= 1.0 and min(wa, wb, wc) >= 0.0 and abs(wa + wb + wc - 1.0) <= 1e-12
    gap = p0 + s * (p1 - p0) - (wa * a + wb * b + wc * c)
    assert abs(float(gap @ gap) - d2) <= 1e-12  # the parameters name the distance
    assert d2 <= sampled_segment_triangle(p0, p1, a, b, c) + 1e-12
    return d2


def test_segment_triangle_random_against_sampling():
    for _ in range(60):
        a, b, c = random_triangle()
        p0, p1 = RNG.normal(size=3), RNG.normal(size=3)
        check_segment_triangle(p0, p1, a, b, c)


def test_segment_triangle_crossing_is_zero_and_misses_are_not():
    a, b, c = (np.array(v, dtype=np.float64) for v in FLAT)
    assert check_segment_triangle(np.array([0.0, 0.0, -1.0]), np.array([0.2, 0.1, 1.0]), a, b, c) == 0.0
    # ending 1 mm short of the face, beside it, and parallel to it 1 mm above
    short, above = np.array([0.0, 0.0, -1e-3]), np.array([-2.0, 0.0, 1e-3])
    assert check_segment_triangle(np.array([0.0, 0.0, -1.0]), short, a, b, c) == pytest.approx(1e-6)
    assert check_segment_triangle(np.array([1.5, 1.0, -1.0]), np.array([1.5, 1.0, 1.0]), a, b, c) > 0.0
    assert check_segment_triangle(above, np.array([2.0, 0.0, 1e-3]), a, b, c) == pytest.approx(1e-6)


def test_count_segment_crossings():
    x = np.array(FLAT + [[0.0, 3.0, 0.0]])
    triangles = np.array([[0, 1, 2], [2, 1, 3]])
    a = np.array([[0.0, 0.0, -1.0], [0.0, 0.0, 0.5], [0.2, 1.2, -1.0], [5.0, 5.0, -1.0]])
    b = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, 2.0], [0.2, 1.2, 1.0], [5.0, 5.0, 1.0]])
    # the first crosses triangle 0, the second stops above it, the third crosses triangle 1, the last misses
    assert count_segment_crossings(x, triangles, a, b) == 2
    assert count_segment_crossings(x, triangles, a[:1], b[:1]) == 1


# --------------------------------------------------------------------------- triangle-triangle


def intersect(a, b):
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return triangles_intersect(a[0], a[1], a[2], b[0], b[1], b[2])


def intersect_any_order(a, b):
    """The answer, asserted equal under swapping the triangles and permuting their corners."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    answers = set()
    for order in ([0, 1, 2], [1, 2, 0], [2, 0, 1], [0, 2, 1], [2, 1, 0], [1, 0, 2]):
        answers.add(intersect(a[order], b))
        answers.add(intersect(b, a[order]))
        answers.add(intersect(a, b[order]))
    assert len(answers) == 1, "answer depends on the corner order"
    return answers.pop()


FLAT = [[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [0.0, 1.0, 0.0]]


@pytest.mark.parametrize(
    "other, expected",
    [
        ([[0.0, -0.5, -1.0], [0.0, -0.5, 1.0], [0.0, 2.0, 0.0]], True),  # crossing through each other
        ([[0.1, 0.0, -0.5], [0.3, 2.0, 3.0], [-0.4, 3.0, 2.0]], True),  # pierced by one edge
        ([[0.1, 0.0, 1e-6], [0.3, 2.0, 3.0], [-0.4, 3.0, 2.0]], False),  # corner 1e-6 above the face
        ([[0.1, 0.0, -1e-6], [0.3, 2.0, 3.0], [-0.4, 3.0, 2.0]], True),  # corner 1e-6 below the face
        ([[-1.0, -1.0, 1e-6], [1.0, -1.0, 1e-6], [0.0, 1.0, 1e-6]], False),  # parallel copy 1e-6 above
        ([[-1.0, -1.0, -1e-6], [1.0, -1.0, -1e-6], [0.0, 1.0, -1e-6]], False),  # and 1e-6 below
        ([[0.0, 0.0, -1.0], [0.0, 0.5, -1.0], [0.2, 0.0, -1e-6]], False),  # below, its corner 1e-6 short
        ([[2.0, 2.0, -1.0], [3.0, 2.0, 1.0], [2.5, 3.0, 0.0]], False),  # straddles the plane, outside
        ([[-0.5, 1.5, 0.0], [0.5, 1.5, 0.0], [0.0, -0.5, 0.0]], True),  # coplanar, overlapping
        ([[-0.3, -0.5, 0.0], [0.3, -0.5, 0.0], [0.0, 0.2, 0.0]], True),  # coplanar, inside
        ([[-3.0, -3.0, 0.0], [3.0, -3.0, 0.0], [0.0, 4.0, 0.0]], True),  # coplanar, around
        ([[1.0, 1.0, 0.0], [0.6, 1.0, 0.0], [1.0, 0.6, 0.0]], False),  # coplanar, disjoint, boxes overlap
        ([[-3.0, 0.0, 0.0], [-2.0, 0.0, 0.0], [-2.5, 1.0, 0.0]], False),  # coplanar, far
        ([[-0.5, -1.0, 0.0], [0.5, -1.0, 0.0], [0.0, -2.0, 0.0]], True),  # coplanar, along a shared edge
        ([[-0.5, -1.0, 0.0], [0.5, -1.0, 0.0], [0.0, -1.5, 1.0]], True),  # tilted, resting on an edge
    ],
)
def test_triangles_intersect_hand_made(other, expected):
    assert intersect_any_order(FLAT, other) is expected


@pytest.mark.parametrize("case", range(6))
def test_triangles_intersect_near_coplanar_after_rotation(case):
    rotation = Rotation.random(random_state=case).as_matrix()
    shift = RNG.normal(size=3)
    flat = np.asarray(FLAT) @ rotation.T + shift
    for other, expected in [
        ([[1.0, 1.0, 0.0], [0.6, 1.0, 0.0], [1.0, 0.6, 0.0]], False),
        ([[-3.0, 0.0, 0.0], [-2.0, 0.0, 0.0], [-2.5, 1.0, 0.0]], False),
        ([[-0.5, 1.5, 0.0], [0.5, 1.5, 0.0], [0.0, -0.5, 0.0]], True),
        ([[-0.3, -0.5, 0.0], [0.3, -0.5, 0.0], [0.0, 0.2, 0.0]], True),
        ([[-0.3, -0.5, 1e-6], [0.3, -0.5, 1e-6], [0.0, 0.2, 1e-6]], False),
    ]:
        assert intersect_any_order(flat, np.asarray(other) @ rotation.T + shift) is expected


def test_triangles_intersect_degenerate():
    segment = [[0.0, 0.0, -1.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.5]]  # collinear: a segment through FLAT
    assert intersect_any_order(FLAT, segment) is True
    assert intersect_any_order(FLAT, np.asarray(segment) + [5.0, 0.0, 0.0]) is False
    lying = [[-0.5, -0.5, 0.0], [0.5, -0.5, 0.0], [0.0, -0.5, 0.0]]  # a segment in FLAT's plane
    assert intersect_any_order(FLAT, lying) is True
    assert intersect_any_order(FLAT, [[0.0, 0.0, 0.0]] * 3) is True  # a point on the face
    assert intersect_any_order(FLAT, [[0.0, 0.0, 1.0]] * 3) is False
    assert intersect_any_order(segment, [[-1.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 0.0, 0.0]]) is True
    assert intersect_any_order(segment, [[-1.0, 0.1, 0.0], [1.0, 0.1, 0.0], [1.0, 0.1, 0.0]]) is False
    assert intersect_any_order([[0.0, 0.0, 0.0]] * 3, [[1.0, 0.0, 0.0]] * 3) is False


def edge_meets_triangle(p, q, a, b, c):
    """Solve p + u (q - p) = a + v (b - a) + w (c - a); return (meets, margin to the boundary)."""
    system = np.column_stack([q - p, a - b, a - c])
    u, v, w = np.linalg.solve(system, a - p)
    margin = min(u, 1.0 - u, v, w, 1.0 - v - w)
    return margin >= 0.0, abs(margin)


def reference_intersect(a, b):
    """(meets, clear): meets iff an edge of one triangle meets the other; clear if no test is borderline."""
    meets, margin = False, np.inf
    for s, t in ((a, b), (b, a)):
        for k in range(3):
            hit, m = edge_meets_triangle(s[k], s[(k + 1) % 3], *t)
            meets |= hit
            margin = min(margin, m)
    return bool(meets), bool(margin > 1e-9)


@pytest.mark.parametrize("spread", [1.0, 0.3])
def test_triangles_intersect_random_against_edge_tests(spread):
    counts = {True: 0, False: 0}
    for _ in range(1500):
        a = RNG.uniform(size=(3, 3))
        b = a.mean(axis=0) + spread * RNG.normal(size=(3, 3))  # spread 0.3: small triangles near a
        expected, clear = reference_intersect(a, b)
        if not clear:
            continue
        assert intersect(a, b) is expected
        assert intersect(b, a) is expected
        counts[expected] += 1
    assert min(counts.values()) >= 200, counts


# --------------------------------------------------------------------------- self-intersection


def sheet(n, size=1.0):
    """An n x n vertex grid in z = 0, two triangles per cell: ``(x, triangles)``."""
    u, v = np.meshgrid(np.linspace(0.0, size, n), np.linspace(0.0, size, n))
    x = np.stack([u.ravel(), v.ravel(), np.zeros(n * n)], axis=1)
    i, j = np.meshgrid(np.arange(n - 1), np.arange(n - 1))
    a = (i + n * j).ravel()
    b, c, d = a + 1, a + n + 1, a + n
    triangles = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)]).astype(np.int32)
    return x, triangles


def brute_force_pairs(x, triangles):
    incidence = np.zeros((len(triangles), len(x)), dtype=np.int32)
    np.put_along_axis(incidence, np.asarray(triangles), 1, axis=1)
    shares_vertex = incidence @ incidence.T > 0
    pairs = []
    for i in range(len(triangles)):
        for j in range(i + 1, len(triangles)):
            if not shares_vertex[i, j] and triangles_intersect(*x[triangles[i]], *x[triangles[j]]):
                pairs.append((i, j))
    return np.array(pairs, dtype=np.int64).reshape(-1, 2)


def test_flat_and_wavy_sheets_have_no_intersections():
    x, triangles = sheet(20)
    assert count_self_intersections(x, triangles) == 0
    assert count_self_intersections(x @ Rotation.random(random_state=3).as_matrix().T + 0.7, triangles) == 0
    wavy = x.copy()
    wavy[:, 2] = 0.05 * np.sin(7.0 * x[:, 0]) * np.cos(5.0 * x[:, 1])
    assert count_self_intersections(wavy, triangles) == 0
    pairs = intersecting_triangle_pairs(wavy, triangles)
    assert pairs.shape == (0, 2) and pairs.dtype == np.int64


def test_folded_sheet_matches_brute_force():
    x, triangles = sheet(16)
    # fold the half x > 0.5 back over the other, twisted so that it passes through it along y = 0.5
    folded = x.copy()
    flap = x[:, 0] > 0.5
    folded[flap, 0] = 1.0 - x[flap, 0] + 0.013
    folded[flap, 2] = (x[flap, 0] - 0.5) * (2.0 * x[flap, 1] - 1.0)
    pairs = intersecting_triangle_pairs(folded, triangles)
    assert len(pairs) > 0
    assert np.all(pairs[:, 0] < pairs[:, 1])
    np.testing.assert_array_equal(pairs, brute_force_pairs(folded, triangles))
    assert count_self_intersections(folded, triangles) == len(pairs)


def test_triangle_soup_matches_brute_force():
    # triangles of very different sizes, many spanning several grid cells
    count = 220
    centers = RNG.uniform(size=(count, 1, 3))
    sizes = np.exp(RNG.normal(-2.5, 1.0, size=(count, 1, 1)))
    x = (centers + sizes * RNG.normal(size=(count, 3, 3))).reshape(-1, 3)
    triangles = np.arange(3 * count).reshape(-1, 3)
    pairs = intersecting_triangle_pairs(x, triangles)
    assert len(pairs) > 20
    np.testing.assert_array_equal(pairs, brute_force_pairs(x, triangles))


def fan(count=24):
    """A flat disc of triangles around vertex 0, each listing it in a random corner."""
    angle = np.linspace(0.0, 2.0 * np.pi, count, endpoint=False)
    x = np.concatenate([[[0.0, 0.0, 0.0]], np.stack([np.cos(angle), np.sin(angle), np.zeros(count)], 1)])
    ring = np.arange(1, count + 1)
    triangles = np.stack([ring, np.roll(ring, -1), np.zeros(count, dtype=np.int64)], axis=1)
    return x, np.array([np.roll(t, RNG.integers(3)) for t in triangles])


def sheet_and_big_triangles():
    """Large slanted triangles, each spanning many grid cells, cutting through a fine sheet."""
    x, triangles = sheet(12)
    big = np.array(
        [
            [[-0.2, 0.5, -0.5], [1.2, 0.45, 0.6], [0.5, 0.6, 0.8]],
            [[0.3, -0.2, 0.4], [0.35, 1.3, -0.4], [0.2, 0.5, 0.9]],
            [[-0.1, -0.1, -0.2], [1.1, 1.1, 0.2], [1.0, 0.9, 0.3]],
        ]
    ).reshape(-1, 3)
    extra = len(x) + np.arange(len(big)).reshape(-1, 3)
    return np.concatenate([x, big]), np.concatenate([triangles, extra])


def coplanar_sheets():
    """Two sheets in the plane z = 0, one shifted within it: many coplanar overlaps, boxes of zero height."""
    x, triangles = sheet(9)
    shifted = x + [0.31 / 8, 0.17 / 8, 0.0]
    return np.concatenate([x, shifted]), np.concatenate([triangles, triangles + len(x)])


@pytest.mark.parametrize("mesh", [fan, sheet_and_big_triangles, coplanar_sheets])
def test_broad_phase_corner_cases_match_brute_force(mesh):
    x, triangles = mesh()
    pairs = intersecting_triangle_pairs(x, triangles)
    np.testing.assert_array_equal(pairs, brute_force_pairs(x, triangles))
    if mesh is fan:
        assert len(pairs) == 0  # neighbours share the centre, so every pair is skipped
    else:
        assert len(pairs) > 20


def test_parallel_sheets_one_millimetre_apart():
    x, triangles = sheet(20)
    upper = x + [0.0, 0.0, 1e-3]
    both_x = np.concatenate([x, upper])
    both_triangles = np.concatenate([triangles, triangles + len(x)])
    assert count_self_intersections(both_x, both_triangles) == 0
    # and pushed through each other they do intersect
    upper[:, 2] = 1e-3 * np.sin(9.0 * x[:, 0])
    assert count_self_intersections(np.concatenate([x, upper]), both_triangles) > 0


def test_empty_and_invalid_input():
    assert intersecting_triangle_pairs(np.zeros((3, 3)), np.zeros((0, 3), dtype=np.int32)).shape == (0, 2)
    assert count_self_intersections(np.zeros((3, 3)), [[0, 1, 2]]) == 0
    with pytest.raises(ValueError, match="indices"):
        intersecting_triangle_pairs(np.zeros((3, 3)), [[0, 1, 2], [0, 1, 3]])
    with pytest.raises(ValueError, match="finite"):
        intersecting_triangle_pairs(np.full((6, 3), np.nan), [[0, 1, 2], [3, 4, 5]])


def test_twenty_thousand_triangles_well_under_a_second():
    x, triangles = sheet(101)
    x[:, 2] = 0.05 * np.sin(7.0 * x[:, 0]) * np.cos(5.0 * x[:, 1])
    count_self_intersections(*sheet(4))  # compiled
    start = time.perf_counter()
    found = count_self_intersections(x, triangles)
    elapsed = time.perf_counter() - start
    assert len(triangles) == 20000 and found == 0
    assert elapsed < 0.5, f"{elapsed:.3f} s"


def test_nearly_coplanar_neighbours_of_a_flat_sheet_do_not_intersect():
    """Two triangles of a falling, tilted grid, 22.8 mm apart in one plane up to round-off (a former false positive)."""
    a = np.array([[0.1972513013971768, 0.08881641405262929, 1.0299726472842547],
                  [0.22901929342982652, 0.09441796817092973, 1.0299726472842523],
                  [0.2280465937650861, 0.0999344220955193, 1.0617406393169075]])  # fmt: skip
    b = np.array([[0.19627860173243336, 0.0943328679772362, 1.0617406393169067],
                  [0.22707389410034, 0.10545087602014097, 1.093508631349557],
                  [0.19530590206768467, 0.09984932190187273, 1.0935086313495535]])  # fmt: skip
    assert not triangles_intersect(a[0], a[1], a[2], b[0], b[1], b[2])
    assert not triangles_intersect(b[0], b[1], b[2], a[0], a[1], a[2])
