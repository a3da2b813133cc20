"""Exact proximity queries between triangle-mesh features, compiled.

Closest points point-triangle, segment-segment and segment-triangle, a triangle-triangle overlap test, the
list of self-intersecting triangle pairs of a mesh (uniform-grid broad phase), a count of segments crossing
a mesh's triangles, and the exact signed distance to a mesh (by every triangle, for checks). The closest-point
kernels take and return scalars so that they inline into other kernels; all arithmetic is float64.
"""

import numpy as np
from numba import njit, prange

_SLIVER = 1e-8
"""Squared sine of a triangle's angle below which ``point_triangle_closest`` stops trusting the region
classification (whose weights lose about ``eps / sin^2``) and takes the best of plane and edges."""

_PARALLEL = 1e-6
"""Squared sine of the angle between two segments below which ``segment_segment_closest`` also tries
the four sides of the (s, t) square, where the interior solve loses its accuracy."""

_DEGENERATE = 1e-20
"""Squared sine of a triangle's angle below which ``triangles_intersect`` treats it as its three edges."""

_COPLANAR = 1e-12
"""Distances to a plane below this fraction of the pair's extent count as on the plane (round-off)."""


@njit(cache=True, inline="always")
def _clamp01(value):
    return min(max(value, 0.0), 1.0)


@njit(cache=True, inline="always")
def point_segment_closest(px, py, pz, ax, ay, az, bx, by, bz):
    """Return ``(distance_squared, t)`` from p to the segment a + t (b - a), t in [0, 1]."""
    ux, uy, uz = bx - ax, by - ay, bz - az
    length2 = ux * ux + uy * uy + uz * uz
    t = 0.0
    if length2 > 0.0:
        t = _clamp01(((px - ax) * ux + (py - ay) * uy + (pz - az) * uz) / length2)
    dx, dy, dz = px - (ax + t * ux), py - (ay + t * uy), pz - (az + t * uz)
    return dx * dx + dy * dy + dz * dz, t


@njit(cache=True, inline="always")
def _point_triangle_edges(px, py, pz, ax, ay, az, bx, by, bz, cx, cy, cz):
    """Closest point on the boundary of triangle abc: ``(distance_squared, wa, wb, wc)``."""
    best, t = point_segment_closest(px, py, pz, ax, ay, az, bx, by, bz)
    wa, wb, wc = 1.0 - t, t, 0.0
    d2, t = point_segment_closest(px, py, pz, bx, by, bz, cx, cy, cz)
    if d2 < best:
        best, wa, wb, wc = d2, 0.0, 1.0 - t, t
    d2, t = point_segment_closest(px, py, pz, cx, cy, cz, ax, ay, az)
    if d2 < best:
        best, wa, wb, wc = d2, t, 0.0, 1.0 - t
    return best, wa, wb, wc


@njit(cache=True, inline="always")
def point_triangle_closest(px, py, pz, ax, ay, az, bx, by, bz, cx, cy, cz):
    """Closest point of the closed triangle abc to the point p.

    Ericson's region method (Real-Time Collision Detection, 5.1.5): the point's Voronoi region (a
    vertex, an edge or the face) decides where the closest point lies. Degenerate triangles (zero
    area: collinear or coincident corners) are the union of their edges, so the closest edge point
    is returned; slivers take the best of the face projection and the edges.

    Args:
        px, py, pz: The point [m].
        ax, ay, az, bx, by, bz, cx, cy, cz: The triangle's corners a, b, c [m].

    Returns:
        ``(distance_squared, wa, wb, wc)``: the squared distance [m^2] and the barycentric weights of
        the closest point ``wa a + wb b + wc c``, each in [0, 1], summing to 1.
    """
    abx, aby, abz = bx - ax, by - ay, bz - az
    acx, acy, acz = cx - ax, cy - ay, cz - az
    nx = aby * acz - abz * acy
    ny = abz * acx - abx * acz
    nz = abx * acy - aby * acx
    area2 = nx * nx + ny * ny + nz * nz  # (2 area)^2 = |ab|^2 |ac|^2 sin^2
    scale = (abx * abx + aby * aby + abz * abz) * (acx * acx + acy * acy + acz * acz)
    if not area2 > _SLIVER * scale:
        best, wa, wb, wc = _point_triangle_edges(px, py, pz, ax, ay, az, bx, by, bz, cx, cy, cz)
        if area2 > 0.0:
            # the plane projection, weights from cross products (error eps / sin, not eps / sin^2)
            apx, apy, apz = px - ax, py - ay, pz - az
            vb = (nx * (apy * acz - apz * acy) + ny * (apz * acx - apx * acz) + nz * (apx * acy - apy * acx)) / area2
            vc = (nx * (aby * apz - abz * apy) + ny * (abz * apx - abx * apz) + nz * (abx * apy - aby * apx)) / area2
            va = 1.0 - vb - vc
            if va >= 0.0 and vb >= 0.0 and vc >= 0.0:
                dx = px - (va * ax + vb * bx + vc * cx)
                dy = py - (va * ay + vb * by + vc * cy)
                dz = pz - (va * az + vb * bz + vc * cz)
                d2 = dx * dx + dy * dy + dz * dz
                if d2 < best:
                    return d2, va, vb, vc
        return best, wa, wb, wc

    apx, apy, apz = px - ax, py - ay, pz - az
    d1 = abx * apx + aby * apy + abz * apz
    d2 = acx * apx + acy * apy + acz * apz
    if d1 <= 0.0 and d2 <= 0.0:
        return apx * apx + apy * apy + apz * apz, 1.0, 0.0, 0.0
    bpx, bpy, bpz = px - bx, py - by, pz - bz
    d3 = abx * bpx + aby * bpy + abz * bpz
    d4 = acx * bpx + acy * bpy + acz * bpz
    if d3 >= 0.0 and d4 <= d3:
        return bpx * bpx + bpy * bpy + bpz * bpz, 0.0, 1.0, 0.0
    wa, wb, wc = -1.0, -1.0, -1.0
    vc = d1 * d4 - d3 * d2
    if vc <= 0.0 and d1 >= 0.0 and d3 <= 0.0:
        v = _clamp01(d1 / (d1 - d3)) if d1 - d3 > 0.0 else 0.0
        wa, wb, wc = 1.0 - v, v, 0.0
    else:
        cpx, cpy, cpz = px - cx, py - cy, pz - cz
        d5 = abx * cpx + aby * cpy + abz * cpz
        d6 = acx * cpx + acy * cpy + acz * cpz
        if d6 >= 0.0 and d5 <= d6:
            return cpx * cpx + cpy * cpy + cpz * cpz, 0.0, 0.0, 1.0
        vb = d5 * d2 - d1 * d6
        va = d3 * d6 - d5 * d4
        if vb <= 0.0 and d2 >= 0.0 and d6 <= 0.0:
            w = _clamp01(d2 / (d2 - d6)) if d2 - d6 > 0.0 else 0.0
            wa, wb, wc = 1.0 - w, 0.0, w
        elif va <= 0.0 and d4 - d3 >= 0.0 and d5 - d6 >= 0.0:
            e = (d4 - d3) + (d5 - d6)
            w = _clamp01((d4 - d3) / e) if e > 0.0 else 0.0
            wa, wb, wc = 0.0, 1.0 - w, w
        else:
            # face region; va + vb + vc = |ab x ac|^2 > 0 here
            inv = 1.0 / (va + vb + vc)
            wb, wc = _clamp01(vb * inv), _clamp01(vc * inv)
            wa = max(1.0 - wb - wc, 0.0)
    dx = px - (wa * ax + wb * bx + wc * cx)
    dy = py - (wa * ay + wb * by + wc * cy)
    dz = pz - (wa * az + wb * bz + wc * cz)
    return dx * dx + dy * dy + dz * dz, wa, wb, wc


@njit(cache=True, inline="always")
def _segment_pair_distance2(rx, ry, rz, ux, uy, uz, vx, vy, vz, s, t):
    """Squared distance between p0 + s u and q0 + t v, with r = p0 - q0."""
    dx, dy, dz = rx + s * ux - t * vx, ry + s * uy - t * vy, rz + s * uz - t * vz
    return dx * dx + dy * dy + dz * dz


@njit(cache=True, inline="always")
def segment_segment_closest(p0x, p0y, p0z, p1x, p1y, p1z, q0x, q0y, q0z, q1x, q1y, q1z):
    """Closest points of the segments p0 p1 and q0 q1.

    Ericson's clamped solve (Real-Time Collision Detection, 5.1.9). A zero-length segment is its
    point; for (nearly) parallel segments, where the minimum is not unique or the interior solve is
    ill-conditioned, the best of that solve and the four sides of the (s, t) square is returned (the
    minimum of the convex distance over the square lies on its boundary unless it is interior).

    Args:
        p0x, p0y, p0z, p1x, p1y, p1z: First segment's ends [m].
        q0x, q0y, q0z, q1x, q1y, q1z: Second segment's ends [m].

    Returns:
        ``(distance_squared, s, t)``: the squared distance [m^2] between the closest points
        ``p0 + s (p1 - p0)`` and ``q0 + t (q1 - q0)``, s and t in [0, 1].
    """
    ux, uy, uz = p1x - p0x, p1y - p0y, p1z - p0z
    vx, vy, vz = q1x - q0x, q1y - q0y, q1z - q0z
    rx, ry, rz = p0x - q0x, p0y - q0y, p0z - q0z
    a = ux * ux + uy * uy + uz * uz
    e = vx * vx + vy * vy + vz * vz
    f = vx * rx + vy * ry + vz * rz
    if a <= 0.0 and e <= 0.0:
        return rx * rx + ry * ry + rz * rz, 0.0, 0.0
    if a <= 0.0:
        t = _clamp01(f / e)
        return _segment_pair_distance2(rx, ry, rz, ux, uy, uz, vx, vy, vz, 0.0, t), 0.0, t
    c = ux * rx + uy * ry + uz * rz
    if e <= 0.0:
        s = _clamp01(-c / a)
        return _segment_pair_distance2(rx, ry, rz, ux, uy, uz, vx, vy, vz, s, 0.0), s, 0.0
    b = ux * vx + uy * vy + uz * vz
    denom = a * e - b * b  # |u|^2 |v|^2 sin^2, >= 0 up to round-off
    s = _clamp01((b * f - c * e) / denom) if denom > 0.0 else 0.0
    t = (b * s + f) / e
    if t < 0.0:
        t = 0.0
        s = _clamp01(-c / a)
    elif t > 1.0:
        t = 1.0
        s = _clamp01((b - c) / a)
    best = _segment_pair_distance2(rx, ry, rz, ux, uy, uz, vx, vy, vz, s, t)
    if denom > _PARALLEL * a * e:
        return best, s, t
    # nearly parallel: the four sides of the square, each a well-conditioned 1D problem
    for side in range(4):
        if side == 0:
            ss, tt = 0.0, _clamp01(f / e)
        elif side == 1:
            ss, tt = 1.0, _clamp01((b + f) / e)
        elif side == 2:
            ss, tt = _clamp01(-c / a), 0.0
        else:
            ss, tt = _clamp01((b - c) / a), 1.0
        d2 = _segment_pair_distance2(rx, ry, rz, ux, uy, uz, vx, vy, vz, ss, tt)
        if d2 < best:
            best, s, t = d2, ss, tt
    return best, s, t


@njit(cache=True, inline="always")
def segment_triangle_closest(p0x, p0y, p0z, p1x, p1y, p1z, ax, ay, az, bx, by, bz, cx, cy, cz):
    """Closest points of the segment p0 p1 and the closed triangle abc.

    If the segment passes through the triangle (Moller-Trumbore), the crossing; otherwise the closest pair
    involves an end of the segment or an edge of the triangle (both are convex), so the best of the two ends
    against the triangle and the segment against the three edges.

    Returns:
        ``(distance_squared, s, wa, wb, wc)``: the squared distance [m^2] between ``p0 + s (p1 - p0)`` and the
        triangle's point ``wa a + wb b + wc c``, s in [0, 1], the weights >= 0 summing to 1.
    """
    ux, uy, uz = p1x - p0x, p1y - p0y, p1z - p0z
    e1x, e1y, e1z = bx - ax, by - ay, bz - az
    e2x, e2y, e2z = cx - ax, cy - ay, cz - az
    hx, hy, hz = uy * e2z - uz * e2y, uz * e2x - ux * e2z, ux * e2y - uy * e2x
    det = e1x * hx + e1y * hy + e1z * hz
    if det != 0.0:
        rx, ry, rz = p0x - ax, p0y - ay, p0z - az
        wb = (rx * hx + ry * hy + rz * hz) / det
        qx, qy, qz = ry * e1z - rz * e1y, rz * e1x - rx * e1z, rx * e1y - ry * e1x
        wc = (ux * qx + uy * qy + uz * qz) / det
        s = (e2x * qx + e2y * qy + e2z * qz) / det
        if wb >= 0.0 and wc >= 0.0 and wb + wc <= 1.0 and 0.0 <= s <= 1.0:
            return 0.0, s, 1.0 - wb - wc, wb, wc
    best, wa, wb, wc = point_triangle_closest(p0x, p0y, p0z, ax, ay, az, bx, by, bz, cx, cy, cz)
    s = 0.0
    d2, va, vb, vc = point_triangle_closest(p1x, p1y, p1z, ax, ay, az, bx, by, bz, cx, cy, cz)
    if d2 < best:
        best, s, wa, wb, wc = d2, 1.0, va, vb, vc
    d2, ss, t = segment_segment_closest(p0x, p0y, p0z, p1x, p1y, p1z, ax, ay, az, bx, by, bz)
    if d2 < best:
        best, s, wa, wb, wc = d2, ss, 1.0 - t, t, 0.0
    d2, ss, t = segment_segment_closest(p0x, p0y, p0z, p1x, p1y, p1z, bx, by, bz, cx, cy, cz)
    if d2 < best:
        best, s, wa, wb, wc = d2, ss, 0.0, 1.0 - t, t
    d2, ss, t = segment_segment_closest(p0x, p0y, p0z, p1x, p1y, p1z, cx, cy, cz, ax, ay, az)
    if d2 < best:
        best, s, wa, wb, wc = d2, ss, t, 0.0, 1.0 - t
    return best, s, wa, wb, wc


@njit(cache=True, inline="always")
def _triple(o, u, v, w):
    """``((u - o) x (v - o)) . (w - o)``: six times the signed volume of the tetrahedron (o, u, v, w)."""
    ax, ay, az = u[0] - o[0], u[1] - o[1], u[2] - o[2]
    bx, by, bz = v[0] - o[0], v[1] - o[1], v[2] - o[2]
    cx, cy, cz = w[0] - o[0], w[1] - o[1], w[2] - o[2]
    return (ay * bz - az * by) * cx + (az * bx - ax * bz) * cy + (ax * by - ay * bx) * cz


@njit(cache=True, inline="always")
def _normal(a, b, c):
    """Return ``(b - a) x (c - a)`` and ``|b - a|^2 |c - a|^2`` (the largest its squared norm can be)."""
    ux, uy, uz = b[0] - a[0], b[1] - a[1], b[2] - a[2]
    vx, vy, vz = c[0] - a[0], c[1] - a[1], c[2] - a[2]
    scale = (ux * ux + uy * uy + uz * uz) * (vx * vx + vy * vy + vz * vz)
    return uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx, scale


@njit(cache=True, inline="always")
def _plane_distance(p, o, nx, ny, nz, tolerance):
    """``(p - o) . n``, snapped to 0 within ``tolerance`` so that coplanar round-off reads as coplanar."""
    d = (p[0] - o[0]) * nx + (p[1] - o[1]) * ny + (p[2] - o[2]) * nz
    return 0.0 if abs(d) <= tolerance else d


@njit(cache=True, inline="always")
def _orient2d(a, b, c, i, j):
    """``(b - a) x (c - a)`` in the (i, j) coordinate plane: > 0 when a, b, c run counter-clockwise."""
    return (b[i] - a[i]) * (c[j] - a[j]) - (b[j] - a[j]) * (c[i] - a[i])


@njit(cache=True, inline="always")
def _within_box2d(a, b, p, i, j):
    """Whether p (collinear with a b) lies on the closed segment a b, in the (i, j) plane."""
    return min(a[i], b[i]) <= p[i] <= max(a[i], b[i]) and min(a[j], b[j]) <= p[j] <= max(a[j], b[j])


@njit(cache=True)
def _segments_meet2d(p0, p1, q0, q1, i, j):
    """Whether the closed segments p0 p1 and q0 q1 share a point, in the (i, j) plane."""
    d0 = _orient2d(q0, q1, p0, i, j)
    d1 = _orient2d(q0, q1, p1, i, j)
    d2 = _orient2d(p0, p1, q0, i, j)
    d3 = _orient2d(p0, p1, q1, i, j)
    if ((d0 > 0.0 and d1 < 0.0) or (d0 < 0.0 and d1 > 0.0)) and ((d2 > 0.0 and d3 < 0.0) or (d2 < 0.0 and d3 > 0.0)):
        return True
    # touching and collinear cases, including zero-length segments
    if d0 == 0.0 and _within_box2d(q0, q1, p0, i, j):
        return True
    if d1 == 0.0 and _within_box2d(q0, q1, p1, i, j):
        return True
    if d2 == 0.0 and _within_box2d(p0, p1, q0, i, j):
        return True
    return d3 == 0.0 and _within_box2d(p0, p1, q1, i, j)


@njit(cache=True)
def _inside_triangle2d(p, a, b, c, i, j):
    """Whether p lies in the closed triangle abc (of non-zero area), in the (i, j) plane."""
    area = _orient2d(a, b, c, i, j)
    if area == 0.0:
        return False  # a zero-area triangle is its edges, which the edge tests cover
    o0, o1, o2 = _orient2d(a, b, p, i, j), _orient2d(b, c, p, i, j), _orient2d(c, a, p, i, j)
    if area > 0.0:
        return o0 >= 0.0 and o1 >= 0.0 and o2 >= 0.0
    return o0 <= 0.0 and o1 <= 0.0 and o2 <= 0.0


@njit(cache=True)
def _coplanar_intersect(a0, a1, a2, b0, b1, b2, nx, ny, nz):
    """Overlap of two triangles in a common plane of normal n, projected onto its dominant axis plane.

    Two closed triangles overlap iff an edge of one meets an edge of the other or one contains a
    corner of the other; this also holds when either has zero area.
    """
    ax, ay, az = abs(nx), abs(ny), abs(nz)
    if ax >= ay and ax >= az:
        i, j = 1, 2
    elif ay >= az:
        i, j = 2, 0
    else:
        i, j = 0, 1
    for ea in range(3):
        p0 = a0 if ea == 0 else (a1 if ea == 1 else a2)
        p1 = a1 if ea == 0 else (a2 if ea == 1 else a0)
        for eb in range(3):
            q0 = b0 if eb == 0 else (b1 if eb == 1 else b2)
            q1 = b1 if eb == 0 else (b2 if eb == 1 else b0)
            if _segments_meet2d(p0, p1, q0, q1, i, j):
                return True
    return _inside_triangle2d(a0, b0, b1, b2, i, j) or _inside_triangle2d(b0, a0, a1, a2, i, j)


@njit(cache=True)
def _segment_triangle_intersect(p, q, a, b, c, nx, ny, nz, tolerance):
    """Whether the closed segment p q meets the closed triangle abc of normal n (non-zero area)."""
    dp = _plane_distance(p, a, nx, ny, nz, tolerance)
    dq = _plane_distance(q, a, nx, ny, nz, tolerance)
    if (dp > 0.0 and dq > 0.0) or (dp < 0.0 and dq < 0.0):
        return False
    if dp == 0.0 and dq == 0.0:
        return _coplanar_intersect(p, q, q, a, b, c, nx, ny, nz)
    # the segment crosses the plane; its line passes through the triangle iff it passes every edge
    # on the same side (Ericson 5.3.4)
    u = _triple(p, q, c, b)
    v = _triple(p, q, a, c)
    w = _triple(p, q, b, a)
    return (u >= 0.0 and v >= 0.0 and w >= 0.0) or (u <= 0.0 and v <= 0.0 and w <= 0.0)


@njit(cache=True)
def _degenerate_intersect(a0, a1, a2, b0, b1, b2, degenerate_a, degenerate_b, na, nb, length):
    """Overlap when at least one triangle has zero area: test its edges against the other."""
    if degenerate_a and degenerate_b:
        # segments against segments: meeting means closest distance within round-off
        limit = (_COPLANAR * length) ** 2
        for ea in range(3):
            p0 = a0 if ea == 0 else (a1 if ea == 1 else a2)
            p1 = a1 if ea == 0 else (a2 if ea == 1 else a0)
            for eb in range(3):
                q0 = b0 if eb == 0 else (b1 if eb == 1 else b2)
                q1 = b1 if eb == 0 else (b2 if eb == 1 else b0)
                d2, _, _ = segment_segment_closest(
                    p0[0], p0[1], p0[2], p1[0], p1[1], p1[2], q0[0], q0[1], q0[2], q1[0], q1[1], q1[2]
                )
                if d2 <= limit:
                    return True
        return False
    if degenerate_a:
        s0, s1, s2, t0, t1, t2, normal = a0, a1, a2, b0, b1, b2, nb
    else:
        s0, s1, s2, t0, t1, t2, normal = b0, b1, b2, a0, a1, a2, na
    nx, ny, nz = normal
    tolerance = _COPLANAR * length * np.sqrt(nx * nx + ny * ny + nz * nz)
    for edge in range(3):
        p = s0 if edge == 0 else (s1 if edge == 1 else s2)
        q = s1 if edge == 0 else (s2 if edge == 1 else s0)
        if _segment_triangle_intersect(p, q, t0, t1, t2, nx, ny, nz, tolerance):
            return True
    return False


@njit(cache=True)
def _check_min_max(p1, q1, r1, p2, q2, r2):
    """Guigue-Devillers: with both triangles in canonical form, their intervals on the line of the
    planes' intersection overlap iff neither orientation predicate separates them."""
    if _triple(q1, p2, p1, q2) > 0.0:
        return False
    return not _triple(p1, p2, r1, r2) > 0.0


@njit(cache=True)
def _tri_tri_3d(p1, q1, r1, p2, q2, r2, dp2, dq2, dr2, nx, ny, nz):
    """Guigue-Devillers: permute T2 so that p2 is alone on its side of T1's plane, then compare."""
    if dp2 > 0.0:
        if dq2 > 0.0:
            return _check_min_max(p1, r1, q1, r2, p2, q2)
        if dr2 > 0.0:
            return _check_min_max(p1, r1, q1, q2, r2, p2)
        return _check_min_max(p1, q1, r1, p2, q2, r2)
    if dp2 < 0.0:
        if dq2 < 0.0:
            return _check_min_max(p1, q1, r1, r2, p2, q2)
        if dr2 < 0.0:
            return _check_min_max(p1, q1, r1, q2, r2, p2)
        return _check_min_max(p1, r1, q1, p2, q2, r2)
    if dq2 < 0.0:
        if dr2 >= 0.0:
            return _check_min_max(p1, r1, q1, q2, r2, p2)
        return _check_min_max(p1, q1, r1, p2, q2, r2)
    if dq2 > 0.0:
        if dr2 > 0.0:
            return _check_min_max(p1, r1, q1, p2, q2, r2)
        return _check_min_max(p1, q1, r1, q2, r2, p2)
    if dr2 > 0.0:
        return _check_min_max(p1, q1, r1, r2, p2, q2)
    if dr2 < 0.0:
        return _check_min_max(p1, r1, q1, r2, p2, q2)
    return _coplanar_intersect(p1, q1, r1, p2, q2, r2, nx, ny, nz)


@njit(cache=True, inline="always")
def _separates(a0, a1, a2, b0, b1, b2, dx, dy, dz, margin):
    """Whether the triangles' projections on direction d leave a gap wider than ``margin`` (times |d|) [m]."""
    norm = np.sqrt(dx * dx + dy * dy + dz * dz)
    if norm == 0.0:
        return False
    pa0, pa1, pa2 = (
        a0[0] * dx + a0[1] * dy + a0[2] * dz,
        a1[0] * dx + a1[1] * dy + a1[2] * dz,
        a2[0] * dx + a2[1] * dy + a2[2] * dz,
    )
    pb0, pb1, pb2 = (
        b0[0] * dx + b0[1] * dy + b0[2] * dz,
        b1[0] * dx + b1[1] * dy + b1[2] * dz,
        b2[0] * dx + b2[1] * dy + b2[2] * dz,
    )
    gap = max(min(pb0, pb1, pb2) - max(pa0, pa1, pa2), min(pa0, pa1, pa2) - max(pb0, pb1, pb2))
    return gap > margin * norm


@njit(cache=True)
def _clearly_apart(a0, a1, a2, b0, b1, b2, margin):
    """Separating axes: the two normals, the nine edge-edge crosses and the six in-plane edge normals.

    These 17 directions separate any two disjoint triangles, coplanar ones included; a gap wider than
    ``margin`` [m] on one of them proves the triangles apart whatever the round-off.
    """
    ea = ((a1[0] - a0[0], a1[1] - a0[1], a1[2] - a0[2]), (a2[0] - a1[0], a2[1] - a1[1], a2[2] - a1[2]),
          (a0[0] - a2[0], a0[1] - a2[1], a0[2] - a2[2]))  # fmt: skip
    eb = ((b1[0] - b0[0], b1[1] - b0[1], b1[2] - b0[2]), (b2[0] - b1[0], b2[1] - b1[1], b2[2] - b1[2]),
          (b0[0] - b2[0], b0[1] - b2[1], b0[2] - b2[2]))  # fmt: skip
    na = (ea[0][1] * ea[1][2] - ea[0][2] * ea[1][1], ea[0][2] * ea[1][0] - ea[0][0] * ea[1][2],
          ea[0][0] * ea[1][1] - ea[0][1] * ea[1][0])  # fmt: skip
    nb = (eb[0][1] * eb[1][2] - eb[0][2] * eb[1][1], eb[0][2] * eb[1][0] - eb[0][0] * eb[1][2],
          eb[0][0] * eb[1][1] - eb[0][1] * eb[1][0])  # fmt: skip
    if _separates(a0, a1, a2, b0, b1, b2, na[0], na[1], na[2], margin):
        return True
    if _separates(a0, a1, a2, b0, b1, b2, nb[0], nb[1], nb[2], margin):
        return True
    for i in range(3):
        u = ea[i]
        for j in range(3):
            v = eb[j]
            if _separates(a0, a1, a2, b0, b1, b2, u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                          u[0] * v[1] - u[1] * v[0], margin):  # fmt: skip
                return True
        # in-plane normals of each triangle's edges
        if _separates(a0, a1, a2, b0, b1, b2, na[1] * u[2] - na[2] * u[1], na[2] * u[0] - na[0] * u[2],
                      na[0] * u[1] - na[1] * u[0], margin):  # fmt: skip
            return True
        w = eb[i]
        if _separates(a0, a1, a2, b0, b1, b2, nb[1] * w[2] - nb[2] * w[1], nb[2] * w[0] - nb[0] * w[2],
                      nb[0] * w[1] - nb[1] * w[0], margin):  # fmt: skip
            return True
    return False


@njit(cache=True)
def triangles_intersect(a0, a1, a2, b0, b1, b2):
    """Whether two closed triangles share at least one point.

    Guigue and Devillers, "Fast and robust triangle-triangle overlap test using orientation
    predicates" (2003), in float64: each triangle must straddle the other's plane, then two
    orientation predicates compare the triangles' intervals on the line where the planes meet.
    Pairs with a clear gap on one of the 17 separating axes are apart (nearly coplanar neighbours, where
    round-off misleads the predicates). Coplanar triangles (corner distances to the other plane within
    1e-12 of the pair's extent) get a
    2D edge-and-containment test in the coordinate plane most nearly parallel to them; a triangle of
    zero area is tested as its three edges. Touching pairs may go either way under round-off.

    Args:
        a0, a1, a2: First triangle's corners, each shape (3,), float64 [m].
        b0, b1, b2: Second triangle's corners, each shape (3,), float64 [m].

    Returns:
        True when the triangles intersect or touch.
    """
    length = 0.0
    for k in range(3):
        lo = min(a0[k], a1[k], a2[k], b0[k], b1[k], b2[k])
        hi = max(a0[k], a1[k], a2[k], b0[k], b1[k], b2[k])
        length = max(length, hi - lo)
    # a clear gap on a separating axis settles it before the predicates, which round-off misleads when
    # the triangles are nearly coplanar
    if _clearly_apart(a0, a1, a2, b0, b1, b2, 1e-9 * length):
        return False
    # GD's normals: N1 = (q1 - p1) x (r1 - p1), N2 = (p2 - r2) x (q2 - r2), the same orientation
    n1x, n1y, n1z, scale1 = _normal(a0, a1, a2)
    n2x, n2y, n2z, scale2 = _normal(b2, b0, b1)
    degenerate_a = not n1x * n1x + n1y * n1y + n1z * n1z > _DEGENERATE * scale1
    degenerate_b = not n2x * n2x + n2y * n2y + n2z * n2z > _DEGENERATE * scale2
    if degenerate_a or degenerate_b:
        return _degenerate_intersect(
            a0, a1, a2, b0, b1, b2, degenerate_a, degenerate_b, (n1x, n1y, n1z), (n2x, n2y, n2z), length
        )

    # corners of T1 against the plane of T2
    tolerance = _COPLANAR * length * np.sqrt(n2x * n2x + n2y * n2y + n2z * n2z)
    dp1 = _plane_distance(a0, b2, n2x, n2y, n2z, tolerance)
    dq1 = _plane_distance(a1, b2, n2x, n2y, n2z, tolerance)
    dr1 = _plane_distance(a2, b2, n2x, n2y, n2z, tolerance)
    if (dp1 > 0.0 and dq1 > 0.0 and dr1 > 0.0) or (dp1 < 0.0 and dq1 < 0.0 and dr1 < 0.0):
        return False
    # corners of T2 against the plane of T1
    tolerance = _COPLANAR * length * np.sqrt(n1x * n1x + n1y * n1y + n1z * n1z)
    dp2 = _plane_distance(b0, a2, n1x, n1y, n1z, tolerance)
    dq2 = _plane_distance(b1, a2, n1x, n1y, n1z, tolerance)
    dr2 = _plane_distance(b2, a2, n1x, n1y, n1z, tolerance)
    if (dp2 > 0.0 and dq2 > 0.0 and dr2 > 0.0) or (dp2 < 0.0 and dq2 < 0.0 and dr2 < 0.0):
        return False

    # permute T1 so that p1 is alone on its side of T2's plane (swapping T2 to keep the orientation)
    p1, q1, r1, p2, q2, r2 = a0, a1, a2, b0, b1, b2
    if dp1 > 0.0:
        if dq1 > 0.0:
            return _tri_tri_3d(r1, p1, q1, p2, r2, q2, dp2, dr2, dq2, n1x, n1y, n1z)
        if dr1 > 0.0:
            return _tri_tri_3d(q1, r1, p1, p2, r2, q2, dp2, dr2, dq2, n1x, n1y, n1z)
        return _tri_tri_3d(p1, q1, r1, p2, q2, r2, dp2, dq2, dr2, n1x, n1y, n1z)
    if dp1 < 0.0:
        if dq1 < 0.0:
            return _tri_tri_3d(r1, p1, q1, p2, q2, r2, dp2, dq2, dr2, n1x, n1y, n1z)
        if dr1 < 0.0:
            return _tri_tri_3d(q1, r1, p1, p2, q2, r2, dp2, dq2, dr2, n1x, n1y, n1z)
        return _tri_tri_3d(p1, q1, r1, p2, r2, q2, dp2, dr2, dq2, n1x, n1y, n1z)
    if dq1 < 0.0:
        if dr1 >= 0.0:
            return _tri_tri_3d(q1, r1, p1, p2, r2, q2, dp2, dr2, dq2, n1x, n1y, n1z)
        return _tri_tri_3d(p1, q1, r1, p2, q2, r2, dp2, dq2, dr2, n1x, n1y, n1z)
    if dq1 > 0.0:
        if dr1 > 0.0:
            return _tri_tri_3d(p1, q1, r1, p2, r2, q2, dp2, dr2, dq2, n1x, n1y, n1z)
        return _tri_tri_3d(q1, r1, p1, p2, q2, r2, dp2, dq2, dr2, n1x, n1y, n1z)
    if dr1 > 0.0:
        return _tri_tri_3d(r1, p1, q1, p2, q2, r2, dp2, dq2, dr2, n1x, n1y, n1z)
    if dr1 < 0.0:
        return _tri_tri_3d(r1, p1, q1, p2, r2, q2, dp2, dr2, dq2, n1x, n1y, n1z)
    return _coplanar_intersect(p1, q1, r1, p2, q2, r2, n1x, n1y, n1z)


@njit(cache=True)
def _triangle_boxes(x, triangles):
    """Axis-aligned bounds of every triangle: ``(lo, hi)``, each shape (T, 3) [m]."""
    count = triangles.shape[0]
    lo = np.empty((count, 3))
    hi = np.empty((count, 3))
    for t in range(count):
        a, b, c = triangles[t, 0], triangles[t, 1], triangles[t, 2]
        for k in range(3):
            lo[t, k] = min(x[a, k], x[b, k], x[c, k])
            hi[t, k] = max(x[a, k], x[b, k], x[c, k])
    return lo, hi


@njit(cache=True, inline="always")
def _cell(value, origin, spacing):
    return int(np.floor((value - origin) / spacing))


@njit(cache=True)
def _grid_entries(lo, hi, origin, spacing, nx, ny):
    """Every (cell key, triangle) pair with the triangle's box overlapping the cell: ``(keys, owners)``."""
    count = lo.shape[0]
    total = 0
    for t in range(count):
        extent = 1
        for k in range(3):
            extent *= _cell(hi[t, k], origin[k], spacing) - _cell(lo[t, k], origin[k], spacing) + 1
        total += extent
    keys = np.empty(total, dtype=np.int64)
    owners = np.empty(total, dtype=np.int64)
    n = 0
    for t in range(count):
        i0, i1 = _cell(lo[t, 0], origin[0], spacing), _cell(hi[t, 0], origin[0], spacing)
        j0, j1 = _cell(lo[t, 1], origin[1], spacing), _cell(hi[t, 1], origin[1], spacing)
        k0, k1 = _cell(lo[t, 2], origin[2], spacing), _cell(hi[t, 2], origin[2], spacing)
        for k in range(k0, k1 + 1):
            for j in range(j0, j1 + 1):
                for i in range(i0, i1 + 1):
                    keys[n] = i + nx * (j + ny * k)
                    owners[n] = t
                    n += 1
    return keys, owners


@njit(cache=True, inline="always")
def _boxes_overlap(lo, hi, s, t):
    for k in range(3):
        if lo[s, k] > hi[t, k] or lo[t, k] > hi[s, k]:
            return False
    return True


@njit(cache=True)
def _narrow_phase(x, triangles, lo, hi, keys, owners, origin, spacing, nx, ny):
    """Test the triangle pairs of each cell (keys sorted); return the intersecting pairs, shape (K, 2)."""
    out = np.empty((64, 2), dtype=np.int64)
    found = 0
    start = 0
    total = keys.shape[0]
    while start < total:
        stop = start + 1
        while stop < total and keys[stop] == keys[start]:
            stop += 1
        cell = keys[start]
        for m in range(start, stop):
            for n in range(m + 1, stop):
                s, t = min(owners[m], owners[n]), max(owners[m], owners[n])
                if s == t or not _boxes_overlap(lo, hi, s, t):
                    continue
                # the pair is tested only in the cell holding the low corner of the boxes' overlap
                i = _cell(max(lo[s, 0], lo[t, 0]), origin[0], spacing)
                j = _cell(max(lo[s, 1], lo[t, 1]), origin[1], spacing)
                k = _cell(max(lo[s, 2], lo[t, 2]), origin[2], spacing)
                if i + nx * (j + ny * k) != cell:
                    continue
                sa, sb, sc = triangles[s, 0], triangles[s, 1], triangles[s, 2]
                ta, tb, tc = triangles[t, 0], triangles[t, 1], triangles[t, 2]
                if sa == ta or sa == tb or sa == tc or sb == ta or sb == tb or sb == tc:
                    continue
                if sc == ta or sc == tb or sc == tc:
                    continue
                if not triangles_intersect(x[sa], x[sb], x[sc], x[ta], x[tb], x[tc]):
                    continue
                if found == out.shape[0]:
                    grown = np.empty((2 * found, 2), dtype=np.int64)
                    grown[:found] = out
                    out = grown
                out[found, 0], out[found, 1] = s, t
                found += 1
        start = stop
    return out[:found].copy()


def intersecting_triangle_pairs(x: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Every pair of triangles that share no vertex and intersect.

    Broad phase: a uniform grid of cubic cells about as wide as the mean triangle box, each triangle
    entered in every cell its bounding box overlaps, and each box-overlapping pair tested in just one
    cell. Narrow phase: ``triangles_intersect``. Pairs that share a vertex are skipped, since their
    closed triangles always meet.

    Args:
        x: Vertex positions, shape (N, 3), float [m], finite.
        triangles: Vertex indices, shape (T, 3), int.

    Returns:
        Pairs ``(i, j)`` of triangle indices, i < j, sorted lexicographically, shape (K, 2), int64.

    Raises:
        ValueError: ``x`` is not finite, or a triangle index is out of range.
    """
    x = np.ascontiguousarray(x, dtype=np.float64).reshape(-1, 3)
    triangles = np.ascontiguousarray(triangles, dtype=np.int64).reshape(-1, 3)
    if len(triangles) < 2:
        return np.zeros((0, 2), dtype=np.int64)
    if triangles.min() < 0 or triangles.max() >= len(x):
        raise ValueError(f"triangle indices must lie in [0, {len(x)}), got [{triangles.min()}, {triangles.max()}]")
    if not np.isfinite(x[np.unique(triangles)]).all():
        raise ValueError("vertex positions must be finite")
    lo, hi = _triangle_boxes(x, triangles)
    origin = lo.min(axis=0)
    top = hi.max(axis=0) - origin
    spacing = float(np.mean(np.max(hi - lo, axis=1)))
    if not spacing > 0.0:
        spacing = max(float(top.max()), 1.0)
    # keep the cell keys within int64, whatever outliers stretch the bounds
    while np.prod(np.floor(top / spacing) + 1.0) > 2.0**62:
        spacing *= 2.0
    # the same floor((hi - origin) / spacing) as the kernels, so that no cell index reaches nx or ny
    nx, ny = int(np.floor(top[0] / spacing)) + 1, int(np.floor(top[1] / spacing)) + 1
    keys, owners = _grid_entries(lo, hi, origin, spacing, nx, ny)
    order = np.argsort(keys, kind="stable")
    pairs = _narrow_phase(x, triangles, lo, hi, keys[order], owners[order], origin, spacing, nx, ny)
    return pairs[np.lexsort((pairs[:, 1], pairs[:, 0]))]


def count_self_intersections(x: np.ndarray, triangles: np.ndarray) -> int:
    """Number of intersecting triangle pairs that share no vertex (see ``intersecting_triangle_pairs``)."""
    return len(intersecting_triangle_pairs(x, triangles))


def count_segment_crossings(x: np.ndarray, triangles: np.ndarray, a: np.ndarray, b: np.ndarray) -> int:
    """Number of (segment, triangle) pairs where the closed segment ``a[k] b[k]`` meets the closed triangle.

    Args:
        x: Vertex positions, shape (N, 3) [m].
        triangles: Vertex indices, shape (T, 3).
        a, b: The segments' ends, shape (S, 3) [m].
    """
    x = np.ascontiguousarray(x, dtype=np.float64).reshape(-1, 3)
    triangles = np.ascontiguousarray(triangles, dtype=np.int64).reshape(-1, 3)
    a = np.ascontiguousarray(a, dtype=np.float64).reshape(-1, 3)
    b = np.ascontiguousarray(b, dtype=np.float64).reshape(-1, 3)
    return int(_segment_crossings(x, triangles, a, b))


@njit(cache=True, parallel=True)
def _segment_crossings(x, triangles, a, b):
    count = 0
    for t in prange(triangles.shape[0]):
        p0, p1, p2 = x[triangles[t, 0]], x[triangles[t, 1]], x[triangles[t, 2]]
        nx, ny, nz, scale = _normal(p0, p1, p2)
        if nx * nx + ny * ny + nz * nz <= _DEGENERATE * scale:
            continue
        for k in range(a.shape[0]):
            outside = False
            for axis in range(3):
                low = min(p0[axis], p1[axis], p2[axis])
                high = max(p0[axis], p1[axis], p2[axis])
                outside |= max(a[k, axis], b[k, axis]) < low or min(a[k, axis], b[k, axis]) > high
            if not outside and _segment_triangle_intersect(a[k], b[k], p0, p1, p2, nx, ny, nz, 0.0):
                count += 1
    return count


def mesh_signed_distance(x: np.ndarray, vertices: np.ndarray, triangles: np.ndarray, closed: bool):
    """Exact distance from each point to a triangle mesh, by every triangle (for checks, not the step path).

    Args:
        x: Points [m], shape (N, 3).
        vertices, triangles: The mesh [m], counter-clockwise seen from outside.
        closed: Whether the mesh is closed: then points inside it (generalised winding number above one half, Jacobson
            et al. 2013) get a negative distance; an open mesh has no inside.

    Returns:
        ``(phi (N,) [m], normal (N, 3))``: the signed distance and the unit direction from the nearest surface point
        to the point (outward inside too; the nearest face's normal for a point on the surface).
    """
    x = np.ascontiguousarray(x, dtype=np.float64).reshape(-1, 3)
    phi, normal = np.empty(len(x)), np.empty_like(x)
    _mesh_distance(x, np.ascontiguousarray(vertices, dtype=np.float64), np.ascontiguousarray(triangles, np.int64),
                   closed, phi, normal)  # fmt: skip
    return phi, normal


@njit(cache=True, parallel=True)
def _mesh_distance(x, vertices, triangles, closed, phi, normal):
    for p in prange(x.shape[0]):
        px, py, pz = x[p, 0], x[p, 1], x[p, 2]
        best, nearest, winding = np.inf, 0, 0.0
        cx = cy = cz = 0.0
        for t in range(triangles.shape[0]):
            a, b, c = vertices[triangles[t, 0]], vertices[triangles[t, 1]], vertices[triangles[t, 2]]
            d2, wa, wb, wc = point_triangle_closest(px, py, pz, a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2])
            if d2 < best:
                best, nearest = d2, t
                cx = wa * a[0] + wb * b[0] + wc * c[0]
                cy = wa * a[1] + wb * b[1] + wc * c[1]
                cz = wa * a[2] + wb * b[2] + wc * c[2]
            if closed:  # the solid angle of the triangle seen from p (Van Oosterom and Strackee 1983)
                ra, rb, rc = a - x[p], b - x[p], c - x[p]
                la, lb, lc = np.sqrt(ra @ ra), np.sqrt(rb @ rb), np.sqrt(rc @ rc)
                triple = ra[0] * (rb[1] * rc[2] - rb[2] * rc[1]) - ra[1] * (rb[0] * rc[2] - rb[2] * rc[0]) \
                    + ra[2] * (rb[0] * rc[1] - rb[1] * rc[0])  # fmt: skip
                below = la * lb * lc + (ra @ rb) * lc + (rb @ rc) * la + (rc @ ra) * lb
                winding += 2.0 * np.arctan2(triple, below)
        distance = np.sqrt(best)
        inside = closed and winding / (4.0 * np.pi) > 0.5
        phi[p] = -distance if inside else distance
        if distance > 0.0:
            sign = -1.0 if inside else 1.0
            normal[p, 0], normal[p, 1], normal[p, 2] = sign * (px - cx) / distance, sign * (py - cy) / distance, \
                sign * (pz - cz) / distance  # fmt: skip
        else:
            a, b, c = vertices[triangles[nearest, 0]], vertices[triangles[nearest, 1]], vertices[triangles[nearest, 2]]
            n = np.cross(b - a, c - a)
            normal[p] = n / np.sqrt(n @ n)


@njit(cache=True, inline="always")
def unit_normal(p, a, b, c):
    """The unit normal of triangle (a, b, c) of points p, counter-clockwise, and whether it has one."""
    ex, ey, ez = p[b, 0] - p[a, 0], p[b, 1] - p[a, 1], p[b, 2] - p[a, 2]
    fx, fy, fz = p[c, 0] - p[a, 0], p[c, 1] - p[a, 1], p[c, 2] - p[a, 2]
    nx, ny, nz = ey * fz - ez * fy, ez * fx - ex * fz, ex * fy - ey * fx
    length = np.sqrt(nx * nx + ny * ny + nz * nz)
    if length == 0.0:
        return 0.0, 0.0, 0.0, False
    return nx / length, ny / length, nz / length, True
