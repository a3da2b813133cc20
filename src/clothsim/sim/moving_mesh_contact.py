"""Contact of cloth particles with the moving triangles of a deforming mesh collider, swept over each step.

Per step, each deforming collider's vertices are placed at the step's start and end (its samples interpolated
linearly in time, then its pose), and every triangle's swept box goes into a spatial hash. Each free particle's
step p0 -> p1 is then tested against the triangles whose boxes it meets:

- crossing: the particle and the triangle both move linearly over the step, so the particle is in the
  triangle's plane where the cubic ``f(s) = (p(s) - a(s)) . ((b(s) - a(s)) x (c(s) - a(s)))`` changes sign.
  Its sign is tested at 9 points of [0, 1] and the first change from the particle's side bisected; if the
  particle is inside the triangle there, it has passed through, and it goes back to the point with the same
  barycentric coordinates on the triangle at the step's end, ``thickness`` out along the normal. (Between
  two of the 9 points f can only cross twice, in and out again: the step then ends on the right side.)
- proximity: a particle ending closer than ``thickness`` to a triangle is put at ``thickness`` from it, on its
  side.

The side is outside (where the normals face) on a closed mesh, and the particle's side at the step's start on
an open one. A pushed particle takes the surface's velocity (its vertices' interpolated over the step) plus its
own relative velocity without the part into the surface, less Coulomb friction. So no particle ends a step on
the wrong side of a triangle it met, however fast the mesh moves. An edge or corner of the mesh passing between
the particles is the cloth's triangles' contact with its convex edges (``clothsim.sim.moving_mesh_edges``), which
runs next. Rigid bodies meet the moving triangles in ``clothsim.sim.bodies.find_mesh_contacts``.
"""

import numpy as np
from numba import njit, prange

from clothsim.geometry.motion import place_vertices
from clothsim.geometry.proximity import point_triangle_closest
from clothsim.geometry.swept_hash import bucket_of, cell_of, first_shared_cell, hash_triangles, swept_box
from clothsim.sim.model import Model
from clothsim.sim.moving_mesh_edges import MovingEdges, resolve_moving_mesh_edges

SIGN_SAMPLES = 8  # subintervals of the step in which f's sign is tested
BISECTIONS = 24
INSIDE_TOLERANCE = 1e-6  # barycentric slack: a crossing on a shared edge belongs to both triangles


class MovingMeshWorkspace:
    """Buffers of one deforming collider, made once: its vertices at a step's ends and its spatial hash."""

    def __init__(self, collider, model: Model) -> None:
        first, triangles = collider.samples[0], np.ascontiguousarray(collider.triangles, dtype=np.int64)
        self.triangles = triangles
        self.start = np.zeros_like(first)
        self.end = np.zeros_like(first)
        self.end_time = np.nan  # the time ``end`` holds the vertices at
        edges = np.linalg.norm(first[triangles] - first[np.roll(triangles, 1, axis=1)], axis=2)
        self.cell = max(float(edges.mean()), 2.0 * collider.thickness, 1e-6)
        self.buckets = 1 << int(np.ceil(np.log2(max(4 * len(triangles), 64))))
        self.bucket_start = np.zeros(self.buckets + 1, dtype=np.int64)
        self.entries = np.zeros(8 * len(triangles), dtype=np.int64)
        self.times = np.ascontiguousarray(collider.times, dtype=np.float64)
        self.samples = np.ascontiguousarray(collider.samples, dtype=np.float64)
        self.closed = collider.closed
        self.pushed = np.zeros(model.particle_count, dtype=np.bool_)
        self.edges = MovingEdges(triangles, collider.closed, model)


def place_moving_meshes(model: Model, t_in: float, t_out: float, pose_in, pose_out, workspaces) -> None:
    """Place each deforming collider's vertices at ``t_in`` and ``t_out`` [s] and hash its swept triangles.
    ``workspaces`` pairs collider indices with their ``MovingMeshWorkspace``."""
    for c, work in workspaces:
        if t_in == work.end_time:  # the last step ended where this one starts (not after a retaken frame)
            work.start, work.end = work.end, work.start
        else:
            place_vertices(work.times, work.samples, t_in, pose_in[c], work.start)
        place_vertices(work.times, work.samples, t_out, pose_out[c], work.end)
        work.end_time = t_out
        margin = model.collider_thickness[c]
        needed = hash_triangles(work.start, work.end, work.triangles, margin, work.cell, work.bucket_start,
                                work.entries)  # fmt: skip
        if needed > len(work.entries):  # the mesh moved far this step: room for every entry, then again
            work.entries = np.zeros(2 * needed, dtype=np.int64)
            hash_triangles(work.start, work.end, work.triangles, margin, work.cell, work.bucket_start, work.entries)


def resolve_moving_mesh_contacts(model: Model, x_in, x_out, v_out, pose_out, dt: float, workspaces) -> int:
    """Keep every free particle on its side of each placed deforming collider's moving triangles over the step,
    then the cloth's triangles off its convex edges (``clothsim.sim.moving_mesh_edges``; ``pose_out``: every
    collider's pose at the step's end); return how many particles were pushed."""
    touching = 0
    for c, work in workspaces:
        touching += push_particles(x_in, x_out, v_out, model.inv_mass, work.start, work.end, work.triangles,
                                   model.collider_thickness[c], model.collider_friction[c, 1], work.closed,
                                   work.cell, work.bucket_start, work.entries, dt, work.pushed)  # fmt: skip
    resolve_moving_mesh_edges(model, x_in, x_out, v_out, pose_out, dt, workspaces)
    return touching


@njit(cache=True, inline="always")
def _at(start, end, s):
    """The point a fraction s of the way from start to end."""
    return start[0] + s * (end[0] - start[0]), start[1] + s * (end[1] - start[1]), start[2] + s * (end[2] - start[2])


@njit(cache=True, inline="always")
def _plane_side(s, p0, p1, a0, a1, b0, b1, c0, c1):
    """f(s): the particle's height over the triangle's plane at s in [0, 1], times twice the triangle's area."""
    px, py, pz = _at(p0, p1, s)
    ax, ay, az = _at(a0, a1, s)
    bx, by, bz = _at(b0, b1, s)
    cx, cy, cz = _at(c0, c1, s)
    ex, ey, ez = bx - ax, by - ay, bz - az
    fx, fy, fz = cx - ax, cy - ay, cz - az
    nx, ny, nz = ey * fz - ez * fy, ez * fx - ex * fz, ex * fy - ey * fx
    return (px - ax) * nx + (py - ay) * ny + (pz - az) * nz


@njit(cache=True, inline="always")
def _barycentric(px, py, pz, ax, ay, az, bx, by, bz, cx, cy, cz):
    """Barycentric coordinates (u, v, w) of p's projection on the plane of triangle abc."""
    e0x, e0y, e0z = bx - ax, by - ay, bz - az
    e1x, e1y, e1z = cx - ax, cy - ay, cz - az
    rx, ry, rz = px - ax, py - ay, pz - az
    d00 = e0x * e0x + e0y * e0y + e0z * e0z
    d01 = e0x * e1x + e0y * e1y + e0z * e1z
    d11 = e1x * e1x + e1y * e1y + e1z * e1z
    d20 = rx * e0x + ry * e0y + rz * e0z
    d21 = rx * e1x + ry * e1y + rz * e1z
    denominator = d00 * d11 - d01 * d01
    if denominator <= 0.0:
        return -1.0, -1.0, -1.0  # degenerate: nothing is inside
    v = (d11 * d20 - d01 * d21) / denominator
    w = (d00 * d21 - d01 * d20) / denominator
    return 1.0 - v - w, v, w


@njit(cache=True, inline="always")
def _resolve(p0, p1, v, a0, a1, b0, b1, c0, c1, thickness, friction, closed, dt):
    """Keep one particle (step p0 -> p1, velocity v, both updated in place) on its side of one moving triangle;
    return whether it was pushed."""
    f0 = _plane_side(0.0, p0, p1, a0, a1, b0, b1, c0, c1)
    side = 1.0 if closed or f0 >= 0.0 else -1.0
    # the triangle's normal at the step's end
    ex, ey, ez = b1[0] - a1[0], b1[1] - a1[1], b1[2] - a1[2]
    fx, fy, fz = c1[0] - a1[0], c1[1] - a1[1], c1[2] - a1[2]
    nx, ny, nz = ey * fz - ez * fy, ez * fx - ex * fz, ex * fy - ey * fx
    length = np.sqrt(nx * nx + ny * ny + nz * nz)
    if length == 0.0:
        return False
    nx, ny, nz = nx / length, ny / length, nz / length
    u = vv = w = -1.0
    dx = dy = dz = 0.0
    if f0 * side > 0.0:  # crossing: the first change of f's sign from the particle's side
        low = 0.0
        for k in range(1, SIGN_SAMPLES + 1):
            high = k / SIGN_SAMPLES
            if _plane_side(high, p0, p1, a0, a1, b0, b1, c0, c1) * side > 0.0:
                low = high
                continue
            for _ in range(BISECTIONS):
                middle = 0.5 * (low + high)
                if _plane_side(middle, p0, p1, a0, a1, b0, b1, c0, c1) * side > 0.0:
                    low = middle
                else:
                    high = middle
            s = high
            px, py, pz = _at(p0, p1, s)
            ax, ay, az = _at(a0, a1, s)
            bx, by, bz = _at(b0, b1, s)
            cx, cy, cz = _at(c0, c1, s)
            u, vv, w = _barycentric(px, py, pz, ax, ay, az, bx, by, bz, cx, cy, cz)
            if min(u, vv, w) >= -INSIDE_TOLERANCE:
                dx, dy, dz = side * nx, side * ny, side * nz
            else:
                u = -1.0
            break
    if u < 0.0:  # no crossing: too close at the step's end?
        _, u, vv, w = point_triangle_closest(p1[0], p1[1], p1[2], a1[0], a1[1], a1[2], b1[0], b1[1], b1[2],
                                             c1[0], c1[1], c1[2])  # fmt: skip
        rx = p1[0] - (u * a1[0] + vv * b1[0] + w * c1[0])
        ry = p1[1] - (u * a1[1] + vv * b1[1] + w * c1[1])
        rz = p1[2] - (u * a1[2] + vv * b1[2] + w * c1[2])
        distance = np.sqrt(rx * rx + ry * ry + rz * rz)
        if distance >= thickness:
            return False
        height = (rx * nx + ry * ny + rz * nz) * side
        if min(u, vv, w) > INSIDE_TOLERANCE or height <= 0.0 or distance == 0.0:
            dx, dy, dz = side * nx, side * ny, side * nz  # over the face, or behind it: out along the normal
        else:
            dx, dy, dz = rx / distance, ry / distance, rz / distance  # beside an edge or a corner: away from it
    for a in range(3):
        q = u * a1[a] + vv * b1[a] + w * c1[a]
        p1[a] = q + thickness * (dx, dy, dz)[a]
    # the surface's velocity there, and the particle's relative to it without the part into the surface
    sx = (u * (a1[0] - a0[0]) + vv * (b1[0] - b0[0]) + w * (c1[0] - c0[0])) / dt
    sy = (u * (a1[1] - a0[1]) + vv * (b1[1] - b0[1]) + w * (c1[1] - c0[1])) / dt
    sz = (u * (a1[2] - a0[2]) + vv * (b1[2] - b0[2]) + w * (c1[2] - c0[2])) / dt
    rx, ry, rz = v[0] - sx, v[1] - sy, v[2] - sz
    normal = rx * dx + ry * dy + rz * dz
    if normal < 0.0:
        rx, ry, rz = rx - normal * dx, ry - normal * dy, rz - normal * dz
        slide = np.sqrt(rx * rx + ry * ry + rz * rz)
        keep = max(0.0, 1.0 - friction * -normal / slide) if slide > 0.0 else 0.0
        rx, ry, rz = rx * keep, ry * keep, rz * keep
    v[0], v[1], v[2] = sx + rx, sy + ry, sz + rz
    return True


@njit(cache=True, parallel=True)
def push_particles(x_in, x_out, v_out, inv_mass, start, end, triangles, thickness, friction, closed, cell,
                   bucket_start, entries, dt, pushed):  # fmt: skip
    """Resolve every free particle against the triangles hashed near its step (two sweeps: a push off one
    triangle can bring it near another); return how many were pushed."""
    buckets = bucket_start.shape[0] - 1
    for i in prange(x_in.shape[0]):
        pushed[i] = False
        if inv_mass[i] == 0.0:
            continue
        p0, p1, v = x_in[i], x_out[i], v_out[i]
        for _ in range(2):
            lx, ly, lz = min(p0[0], p1[0]) - thickness, min(p0[1], p1[1]) - thickness, min(p0[2], p1[2]) - thickness
            hx, hy, hz = max(p0[0], p1[0]) + thickness, max(p0[1], p1[1]) + thickness, max(p0[2], p1[2]) + thickness
            ix0, iy0, iz0 = cell_of(lx, cell), cell_of(ly, cell), cell_of(lz, cell)
            for ix in range(ix0, cell_of(hx, cell) + 1):
                for iy in range(iy0, cell_of(hy, cell) + 1):
                    for iz in range(iz0, cell_of(hz, cell) + 1):
                        b = bucket_of(ix, iy, iz, buckets)
                        for e in range(bucket_start[b], bucket_start[b + 1]):
                            t = entries[e]
                            x0, y0, z0, x1, y1, z1 = swept_box(start, end, triangles, t)
                            x0, y0, z0 = x0 - thickness, y0 - thickness, z0 - thickness
                            x1, y1, z1 = x1 + thickness, y1 + thickness, z1 + thickness
                            if x0 > hx or x1 < lx or y0 > hy or y1 < ly or z0 > hz or z1 < lz:
                                continue  # the boxes miss (a triangle hashed to this bucket from another cell)
                            first = first_shared_cell(ix0, iy0, iz0, x0, y0, z0, cell)
                            if (ix, iy, iz) != first:
                                continue  # tested in the first cell both boxes share
                            ta, tb, tc = triangles[t, 0], triangles[t, 1], triangles[t, 2]
                            if _resolve(p0, p1, v, start[ta], end[ta], start[tb], end[tb], start[tc], end[tc],
                                        thickness, friction, closed, dt):  # fmt: skip
                                pushed[i] = True
    return int(pushed.sum())
