"""The cloth's triangles against the convex edges of a deforming mesh, at the end of each step.

The particles keep off the moving triangles (``clothsim.sim.moving_mesh_contact``), but where the mesh's surface
folds outwards its edges and corners can pass between them, through a cloth triangle: the walking mannequin's 4 cm
faces poked through the tight skirt of ``dress`` along up to 383 of its edges at once (270-380 in most frames). So
after the particles, each cloth triangle is kept at least the collider's thickness from each convex edge of each
closed deforming mesh, as the mesh is at the step's end, by the rule of the rigid colliders' edges
(``clothsim.sim.feature_contact``) but for what is inside: the exact closest points of the triangle and the edge; a
triangle the edge crosses is lifted off it along its own normal (turned to the side the faces' mean normal points
to), else pushed along the gap to the thickness; the push shared by the triangle's corners by their weights and
inverse masses, Gauss-Seidel over the pairs, with Coulomb friction against the edge's own motion over the step,
and the velocity towards the edge taken away relative to it. A push can bring a triangle to an edge it was not
near, so the pairs are listed and pushed up to ``EDGE_ROUNDS`` times.

Only convex edges can cut the cloth: beside a concave edge the region outside the offset surface is convex, so a
triangle whose corners are out of it is out of it. Which edges are convex is decided at every step from the vertices
then (an elbow that bends turns edges on its inside concave and on its outside convex). An edge's end is a corner of
the mesh: past it the closest point is that vertex, so a corner poking out is pushed off too. Checking the step's end
is enough: the particles were swept and end outside, and a triangle whose corners are outside a closed surface can
only meet the solid where an edge of the surface crosses it (the surface meets the triangle's plane along polygons
whose corners are on the surface's edges). So, unlike a rigid collider's few sharp edges, a triangle behind both
faces of an edge without crossing it is not pushed: on a body of many small faces that is most often the far side
of a thin part (a wrist, beside the hips), and where it is inside, some other edge crosses it. Open meshes, and
closed ones wound inconsistently, have no known outside: their edges are left to the particles.

Broad phase: the deforming mesh's triangles are already hashed by their swept boxes grown by the thickness; a cloth
triangle looks up the cells its box meets and tests the convex edges that each triangle found there owns (an edge
belongs to the lower-numbered of its two triangles), in the first cell the two boxes share. The cost follows the
cloth triangles near the mesh.
"""

import numpy as np
from numba import njit, prange

from clothsim.geometry.collider_features import FEATURE_WIDTH
from clothsim.geometry.proximity import unit_normal
from clothsim.geometry.swept_hash import bucket_of, cell_of, first_shared_cell, swept_box
from clothsim.geometry.topology import edge_quads, feature_owners
from clothsim.sim.contacts import friction_limited_push, project_out
from clothsim.sim.feature_contact import (
    FEATURE_ITERATIONS,
    FEATURE_LEVER,
    FEATURE_SLACK,
    feature_gap,
    stop_approach,
    too_close,
)
from clothsim.sim.model import Model

EDGE_ROUNDS = 3  # times the pairs are listed and pushed apart in one step


class MovingEdges:
    """A closed deforming mesh's hinges and the buffers its edge contact reuses from step to step.

    Attributes:
        hinges: ``(v0, v1, v2, v3)`` per edge (``clothsim.geometry.topology.edge_quads``), shape (E, 4).
        owned: Each mesh triangle's edges that it owns, -1 where another owns it, shape (T, 3).
        rows: Each edge at the step's end as a feature row (ends, the two faces' outward normals), (E, 12).
        convex: Whether each edge is convex at the step's end, shape (E,).
        partner: Each cloth particle's seam partner, moved with it once sewn, or -1, shape (N,).
        partner_sewn: When that stitch is sewn [s], shape (N,).
        contacts: Cloth triangle and edge pairs pushed apart in the last step.
    """

    def __init__(self, mesh_triangles: np.ndarray, closed: bool, model: Model) -> None:
        hinges = np.zeros((0, 4), dtype=np.int32)
        if closed:
            try:
                hinges = edge_quads(mesh_triangles)
            except ValueError:  # wound inconsistently: which side is out is unknown, as for an open mesh
                closed = False
        # a closed manifold mesh's hinges are its edges in the same order: triangle_edges index both
        _, triangle_edges, _, edge_owner = feature_owners(mesh_triangles, int(mesh_triangles.max(initial=-1)) + 1)
        mine = edge_owner[triangle_edges] == np.arange(len(mesh_triangles))[:, None]
        self.owned = np.where(mine & closed, triangle_edges, -1).astype(np.int64)
        self.hinges = np.ascontiguousarray(hinges, dtype=np.int64)
        self.rows = np.zeros((len(hinges), FEATURE_WIDTH))
        self.convex = np.zeros(len(hinges), dtype=np.bool_)
        self.count = np.zeros(model.triangle_count, dtype=np.int64)
        self.offset = np.zeros(model.triangle_count + 1, dtype=np.int64)
        # each particle in exactly one stitch: its partner and when their stitch is sewn; the others -1
        self.partner = np.full(model.particle_count, -1, dtype=np.int64)
        self.partner_sewn = np.zeros(model.particle_count)
        once = np.bincount(np.ravel(model.stitches), minlength=model.particle_count) == 1
        for (a, b), sewing in zip(model.stitches, model.stitch_sewing):
            if once[a] and once[b]:
                self.partner[a], self.partner[b] = b, a
                self.partner_sewn[a] = self.partner_sewn[b] = sewing
        self.pairs = np.zeros((64, 2), dtype=np.int64)
        self.contacts = 0


def resolve_moving_mesh_edges(model: Model, x_in, x_out, v_out, pose_out, dt: float, workspaces) -> int:
    """Keep the cloth's triangles off the convex edges of each placed deforming collider (``workspaces`` as in
    ``clothsim.sim.moving_mesh_contact.resolve_moving_mesh_contacts``; ``pose_out``: every collider's pose at the
    step's end, whose offset surfaces a pushed corner is kept off); return how many pairs were pushed."""
    pushed = 0
    for c, work in workspaces:
        edges = work.edges
        edges.contacts = 0
        if not len(edges.hinges):
            continue
        thickness = model.collider_thickness[c]
        _edge_rows(work.end, edges.hinges, edges.rows, edges.convex)
        args = (model.triangles, x_out, thickness, work.start, work.end, work.triangles, edges.owned, edges.convex,
                edges.rows, work.cell, work.bucket_start, work.entries, edges.count, edges.offset)  # fmt: skip
        for _ in range(EDGE_ROUNDS):  # a push can bring a triangle to an edge it was not near: list them again
            _near_edges(*args, edges.pairs, False)
            total = int(edges.offset[-1])
            if total == 0:
                break
            if total > len(edges.pairs):
                edges.pairs = np.zeros((int(1.5 * total) + 1, 2), dtype=np.int64)
            _near_edges(*args, edges.pairs, True)
            edges.contacts += _push_off(edges.pairs[:total], model.triangles, x_in, x_out, v_out, model.inv_mass,
                                        edges.partner, edges.partner_sewn, work.end_time, work.start, work.end,
                                        edges.hinges, edges.rows, thickness, model.collider_friction[c], dt,
                                        model.collider_kind, model.collider_params, model.collider_data,
                                        model.collider_thickness, pose_out)  # fmt: skip
        pushed += edges.contacts
    return pushed


@njit(cache=True, inline="always")
def _outward_normal(x, i0, i1, i2, mx, my, mz):
    """The unit normal of cloth triangle (i0, i1, i2) on the side of the unit vector m, or m where it is edge-on to
    m (within 60 degrees of square to it) or degenerate."""
    nx, ny, nz, good = unit_normal(x, i0, i1, i2)
    along = nx * mx + ny * my + nz * mz
    if not good or abs(along) < 0.5:
        return mx, my, mz
    sign = 1.0 if along > 0.0 else -1.0
    return sign * nx, sign * ny, sign * nz


@njit(cache=True, parallel=True)
def _edge_rows(vertices, hinges, rows, convex):
    """Each hinge as a feature row at ``vertices``, and whether it is convex there: the second face's far corner
    behind the first face's plane."""
    for e in prange(hinges.shape[0]):
        v0, v1, v2, v3 = hinges[e, 0], hinges[e, 1], hinges[e, 2], hinges[e, 3]
        n1x, n1y, n1z, good_1 = unit_normal(vertices, v0, v1, v2)
        n2x, n2y, n2z, good_2 = unit_normal(vertices, v1, v0, v3)
        beyond = ((vertices[v3, 0] - vertices[v0, 0]) * n1x + (vertices[v3, 1] - vertices[v0, 1]) * n1y
                  + (vertices[v3, 2] - vertices[v0, 2]) * n1z)  # fmt: skip
        convex[e] = good_1 and good_2 and beyond < 0.0
        for a in range(3):
            rows[e, a], rows[e, 3 + a] = vertices[v0, a], vertices[v1, a]
        rows[e, 6], rows[e, 7], rows[e, 8] = n1x, n1y, n1z
        rows[e, 9], rows[e, 10], rows[e, 11] = n2x, n2y, n2z


@njit(cache=True, parallel=True)
def _near_edges(triangles, x, thickness, start, end, mesh_triangles, owned, convex, rows, cell, bucket_start, entries,
                count, offset, pairs, fill):  # fmt: skip
    """Count (``fill`` False: into ``count``, running sums into ``offset``) or write (into ``pairs``, rows of cloth
    triangle and mesh edge) the pairs closer than the thickness."""
    buckets = bucket_start.shape[0] - 1
    for t in prange(triangles.shape[0]):
        if fill and count[t] == 0:
            continue
        i0, i1, i2 = triangles[t, 0], triangles[t, 1], triangles[t, 2]
        ax, ay, az = x[i0, 0], x[i0, 1], x[i0, 2]
        bx, by, bz = x[i1, 0], x[i1, 1], x[i1, 2]
        cx, cy, cz = x[i2, 0], x[i2, 1], x[i2, 2]
        lx, ly, lz = min(ax, bx, cx) - thickness, min(ay, by, cy) - thickness, min(az, bz, cz) - thickness
        hx, hy, hz = max(ax, bx, cx) + thickness, max(ay, by, cy) + thickness, max(az, bz, cz) + thickness
        found, at = 0, offset[t]
        ix0, iy0, iz0 = cell_of(lx, cell), cell_of(ly, cell), cell_of(lz, cell)
        for ix in range(ix0, cell_of(hx, cell) + 1):
            for iy in range(iy0, cell_of(hy, cell) + 1):
                for iz in range(iz0, cell_of(hz, cell) + 1):
                    b = bucket_of(ix, iy, iz, buckets)
                    for entry in range(bucket_start[b], bucket_start[b + 1]):
                        f = entries[entry]
                        x0, y0, z0, x1, y1, z1 = swept_box(start, end, mesh_triangles, f)
                        x0, y0, z0 = x0 - thickness, y0 - thickness, z0 - thickness
                        x1, y1, z1 = x1 + thickness, y1 + thickness, z1 + thickness
                        if x0 > hx or x1 < lx or y0 > hy or y1 < ly or z0 > hz or z1 < lz:
                            continue
                        first = first_shared_cell(ix0, iy0, iz0, x0, y0, z0, cell)
                        if (ix, iy, iz) != first:
                            continue  # tested in the first cell both boxes share
                        for k in range(3):
                            e = owned[f, k]
                            if e < 0 or not convex[e]:
                                continue
                            if too_close(rows[e], thickness, ax, ay, az, bx, by, bz, cx, cy, cz):
                                if fill:
                                    pairs[at + found, 0], pairs[at + found, 1] = t, e
                                found += 1
        if not fill:
            count[t] = found
    if not fill:
        offset[0] = 0
        for t in range(count.shape[0]):
            offset[t + 1] = offset[t] + count[t]


@njit(cache=True, inline="always")
def _sewn(partner, partner_sewn, time, i):
    """Whether particle i has a seam partner and their stitch is sewn at ``time`` [s]: they move as one."""
    return partner[i] >= 0 and time >= partner_sewn[i]


@njit(cache=True, inline="always")
def _joined_inverse_mass(inv_mass, partner, partner_sewn, time, i):
    """Particle i's inverse mass, or, sewn, that of the one welded particle it makes with its partner."""
    if not _sewn(partner, partner_sewn, time, i):
        return inv_mass[i]
    j = partner[i]
    total = inv_mass[i] + inv_mass[j]
    return inv_mass[i] * inv_mass[j] / total if total > 0.0 else 0.0


@njit(cache=True, inline="always")
def _move(x, i, dx, dy, dz, kind, params, data, pose, collider_thickness):
    """Move particle i by d [m], then off every collider's offset surface (``project_out``)."""
    x[i, 0], x[i, 1], x[i, 2] = project_out(x[i, 0] + dx, x[i, 1] + dy, x[i, 2] + dz, kind, params, data, pose,
                                            collider_thickness)  # fmt: skip


@njit(cache=True)
def _push_off(pairs, triangles, x_in, x, v, inv_mass, partner, partner_sewn, time, start, end, hinges, rows, thickness,
              friction, dt, kind, params, data, collider_thickness, pose):  # fmt: skip
    """Push each listed cloth triangle off its mesh edge (module docstring); return how many pairs were pushed."""
    pushed = 0
    limit = (1.0 - FEATURE_SLACK) * thickness
    for sweep in range(FEATURE_ITERATIONS):
        for k in range(pairs.shape[0]):
            t, e = pairs[k, 0], pairs[k, 1]
            i0, i1, i2 = triangles[t, 0], triangles[t, 1], triangles[t, 2]
            ax, ay, az, bx, by, bz, cx, cy, cz = x[i0, 0], x[i0, 1], x[i0, 2], x[i1, 0], x[i1, 1], x[i1, 2], x[i2, 0], \
                x[i2, 1], x[i2, 2]  # fmt: skip
            gap, nx, ny, nz, wa, wb, wc, qx, qy, qz = feature_gap(rows[e], ax, ay, az, bx, by, bz, cx, cy, cz)
            if gap >= limit or gap < 0.0:
                continue  # clear of it; or behind both faces without crossing it: past a thin part, or another's
            if gap == 0.0:  # crossing: lift the triangle straight off it, along its own normal turned outwards
                nx, ny, nz = _outward_normal(x, i0, i1, i2, nx, ny, nz)
            w0 = _joined_inverse_mass(inv_mass, partner, partner_sewn, time, i0)
            w1 = _joined_inverse_mass(inv_mass, partner, partner_sewn, time, i1)
            w2 = _joined_inverse_mass(inv_mass, partner, partner_sewn, time, i2)
            weight = wa * wa * w0 + wb * wb * w1 + wc * wc * w2
            if weight == 0.0 or max(wa * w0, wb * w1, wc * w2) > FEATURE_LEVER * weight:
                continue  # held by its pins: clearing the point would swing a free corner many times the push
            pushed += sweep == 0
            # the edge's material at q moved from its place at the step's start
            v0, v1 = hinges[e, 0], hinges[e, 1]
            ux, uy, uz = end[v1, 0] - end[v0, 0], end[v1, 1] - end[v0, 1], end[v1, 2] - end[v0, 2]
            length2 = ux * ux + uy * uy + uz * uz
            s = ((qx - end[v0, 0]) * ux + (qy - end[v0, 1]) * uy + (qz - end[v0, 2]) * uz) / length2 if length2 else 0.0
            mx = (1.0 - s) * (end[v0, 0] - start[v0, 0]) + s * (end[v1, 0] - start[v1, 0])
            my = (1.0 - s) * (end[v0, 1] - start[v0, 1]) + s * (end[v1, 1] - start[v1, 1])
            mz = (1.0 - s) * (end[v0, 2] - start[v0, 2]) + s * (end[v1, 2] - start[v1, 2])
            rx, ry, rz = -mx, -my, -mz  # the triangle's point's motion relative to it
            for i, w in ((i0, wa), (i1, wb), (i2, wc)):
                rx += w * (x[i, 0] - x_in[i, 0])
                ry += w * (x[i, 1] - x_in[i, 1])
                rz += w * (x[i, 2] - x_in[i, 2])
            dx, dy, dz = friction_limited_push(thickness - gap, nx, ny, nz, rx, ry, rz, friction[1], weight)
            for i, w, m in ((i0, wa, w0), (i1, wb, w1), (i2, wc, w2)):
                if m > 0.0:  # moved, then kept off the other colliders' offset surfaces as the particles are
                    _move(x, i, w * m * dx, w * m * dy, w * m * dz, kind, params, data, pose, collider_thickness)
                    if _sewn(partner, partner_sewn, time, i):
                        _move(x, partner[i], w * m * dx, w * m * dy, w * m * dz, kind, params, data, pose,
                              collider_thickness)  # fmt: skip
            # a sewn corner's partner takes the same velocity change (kept as scalars: no allocation per pair)
            a0, a1, a2 = v[i0, 0], v[i0, 1], v[i0, 2]
            b0, b1, b2 = v[i1, 0], v[i1, 1], v[i1, 2]
            c0, c1, c2 = v[i2, 0], v[i2, 1], v[i2, 2]
            stop_approach(v, i0, i1, i2, wa, wb, wc, w0, w1, w2, weight, mx / dt, my / dt, mz / dt, nx, ny, nz,
                          friction)  # fmt: skip
            for i, o0, o1, o2 in ((i0, a0, a1, a2), (i1, b0, b1, b2), (i2, c0, c1, c2)):
                if _sewn(partner, partner_sewn, time, i):
                    j = partner[i]
                    v[j, 0] += v[i, 0] - o0
                    v[j, 1] += v[i, 1] - o1
                    v[j, 2] += v[i, 2] - o2
    return pushed
