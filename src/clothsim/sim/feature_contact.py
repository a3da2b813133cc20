"""Contact between the cloth's triangles and the colliders' sharp features (``clothsim.geometry.collider_features``).

The particles keep off every collider's offset surface (``clothsim.sim.contacts``); that keeps whole triangles
off every face and smooth part (outside the offset surface is locally convex there), but not off a convex
edge, which can pass between the particles. So after each step, every cloth triangle is kept at least the
collider's thickness from every feature segment, in the collider's frame at the step's end:

- the closest points p of the triangle and q of the segment are found exactly (``segment_triangle_closest``);
- if p lies beside the segment (not past an end) and behind both faces that meet at it (``g = p - q`` with
  ``g . n1 <= 0`` and ``g . n2 <= 0``; a segment crossing the triangle has g = 0), the triangle is inside the
  solid there and is pushed along the faces' mean normal by the thickness plus its depth
  ``max(g . n1, g . n2)``; otherwise its distance is |g|, and if below the thickness it is pushed along g to it;
- a push moves the triangle's corners by their weights at p times their inverse masses (the collider does
  not move), Gauss-Seidel over the pairs for ``FEATURE_ITERATIONS`` sweeps, with Coulomb friction taking up
  to the collider's kinetic coefficient times the push from the tangential motion of p relative to the
  collider's surface over the step. With equal masses a free triangle's corners move at most 1.4 times the
  push; one whose pinned corners would make a free corner swing more than ``FEATURE_LEVER`` times the push
  is left to its pins (a cloth clamped right at an edge, as in the Cusick test, bends there). A moved corner
  is then projected off every collider's offset surface (``project_out``): a push along p - q may point into
  a face for a corner across the edge from p;
- a dynamic solver's velocity at p loses its part towards the feature (relative to the collider's surface,
  with Coulomb friction), as a particle's does on a face; the push itself adds none.

Checking the step's end is enough: outside a solid is well defined, so a triangle out of it at the end of the
step is out of it, whatever it crossed on the way (its particles were swept, and cannot have crossed).

Broad phase: a feature can be within the thickness of a point of a triangle only if the triangle's first
corner is within ``thickness + longest edge`` of it. The features are entered once, in their collider's frame,
into a spatial hash of cells ``thickness + STRETCH * longest rest edge`` wide, each in every cell its box grown
by that much touches; a triangle looks up only its first corner's cell. A triangle stretched past STRETCH is
tested against all its collider's features. The cost follows the triangles near a feature, not the cloth.
"""

import numpy as np
from numba import njit, prange

from clothsim.geometry.motion import surface_velocity, to_local, to_world, to_world_direction
from clothsim.geometry.proximity import count_segment_crossings, point_segment_closest, segment_triangle_closest
from clothsim.sim.contacts import coulomb_share, friction_limited_push, project_out

FEATURE_ITERATIONS = 4  # Gauss-Seidel sweeps over the triangle-feature pairs
FEATURE_SLACK = 0.01  # pairs closer than the thickness by less than this fraction of it are left alone
STRETCH = 1.5  # the hash's cells allow triangles this many times their longest rest edge
CROSSING = 1e-9  # m: a triangle and a segment closer than this meet (their closest points are rounding apart)
FEATURE_LEVER = 4.0  # a pair whose push would move a corner more than this many times the push is left alone


class FeatureContactWorkspace:
    """One cloth's hash of its colliders' features and the pair list it reuses from step to step.

    Attributes:
        contacts: Triangle-feature pairs pushed apart in the last step.
    """

    def __init__(self, model) -> None:
        self.features = model.collider_features
        self.feature_collider = np.repeat(np.arange(len(model.collider_kind), dtype=np.int32),
                                          np.diff(model.collider_feature_offset))  # fmt: skip
        longest = float(np.max(np.linalg.norm(model.x_rest[model.edges[:, 1]] - model.x_rest[model.edges[:, 0]],
                                              axis=1), initial=0.0))  # fmt: skip
        self.reach = STRETCH * longest
        self.cell = model.collider_thickness + self.reach  # per collider [m]
        self.table_size, self.bucket_offset, self.entry_cell, self.entry_feature = _hash_features(
            self.features, self.feature_collider, self.cell)
        self.has_features = np.diff(model.collider_feature_offset) > 0
        self.vertex_bucket = np.zeros((model.particle_count, len(model.collider_kind)), dtype=np.int64)
        self.vertex_near = np.zeros(model.particle_count, dtype=np.bool_)
        self.feature_lo, self.feature_hi = _feature_boxes(self.features, model.collider_feature_offset, self.cell)
        self.world_lo, self.world_hi = np.zeros_like(self.feature_lo), np.zeros_like(self.feature_hi)
        self.count = np.zeros(model.triangle_count, dtype=np.int64)
        self.offset = np.zeros(model.triangle_count + 1, dtype=np.int64)
        self.pairs = np.zeros((64, 2), dtype=np.int32)
        self.contacts = 0


def count_feature_crossings(model, x, collider_pose) -> int:
    """Number of (collider feature, cloth triangle) pairs at positions ``x`` [m] and collider poses
    ``collider_pose`` (``State.collider_pose``) where the feature's segment meets the triangle, by the exact test
    of ``count_segment_crossings``: zero when no collider edge cuts the cloth."""
    owner = np.repeat(np.arange(len(model.collider_kind)), np.diff(model.collider_feature_offset))
    rotation = collider_pose[owner, 3:12].reshape(-1, 3, 3)
    a = np.einsum("fij,fj->fi", rotation, model.collider_features[:, 0:3]) + collider_pose[owner, 0:3]
    b = np.einsum("fij,fj->fi", rotation, model.collider_features[:, 3:6]) + collider_pose[owner, 0:3]
    return count_segment_crossings(x, model.triangles, a, b)


def _feature_boxes(features, feature_offset, cell):
    """Each collider's box [m] around its features grown by its cell width, in its frame (empty: inverted)."""
    lo, hi = np.full((len(cell), 3), np.inf), np.full((len(cell), 3), -np.inf)
    for c in range(len(cell)):
        rows = features[feature_offset[c] : feature_offset[c + 1]]
        if len(rows):
            lo[c] = np.minimum(rows[:, 0:3], rows[:, 3:6]).min(axis=0) - cell[c]
            hi[c] = np.maximum(rows[:, 0:3], rows[:, 3:6]).max(axis=0) + cell[c]
    return lo, hi


def _hash_features(features, feature_collider, cell):
    """Enter each feature in the hash cells (of its collider's size) that its box grown by a cell touches."""
    cells, owners = [], []
    for f, row in enumerate(features):
        size = cell[feature_collider[f]]
        lo = np.floor((np.minimum(row[0:3], row[3:6]) - size) / size).astype(np.int64)
        hi = np.floor((np.maximum(row[0:3], row[3:6]) + size) / size).astype(np.int64)
        grid = np.stack(np.meshgrid(*[np.arange(a, b + 1) for a, b in zip(lo, hi)], indexing="ij"), axis=-1)
        cells.append(grid.reshape(-1, 3))
        owners.append(np.full(len(cells[-1]), f, dtype=np.int32))
    entry_cell = np.concatenate(cells) if cells else np.zeros((0, 3), dtype=np.int64)
    entry_feature = np.concatenate(owners) if owners else np.zeros(0, dtype=np.int32)
    table_size = max(64, 2 * len(entry_feature))
    buckets = _buckets(entry_cell, feature_collider[entry_feature], table_size)
    order = np.argsort(buckets, kind="stable")
    bucket_offset = np.zeros(table_size + 1, dtype=np.int64)
    np.cumsum(np.bincount(buckets, minlength=table_size), out=bucket_offset[1:])
    return table_size, bucket_offset, np.ascontiguousarray(entry_cell[order]), entry_feature[order]


def _buckets(entry_cell, collider, table_size):
    return np.array([_bucket(i, j, k, c, table_size) for (i, j, k), c in zip(entry_cell, collider)], dtype=np.int64)


@njit(cache=True, inline="always")
def _bucket(i, j, k, c, table_size):
    return ((i * 73856093) ^ (j * 19349663) ^ (k * 83492791) ^ (c * 2654435761)) % table_size


def resolve_feature_contacts(model, x_in, x_out, v_out, pose_in, pose_out, work: FeatureContactWorkspace,
                             *, dynamic: bool) -> None:  # fmt: skip
    """Keep the cloth's triangles ``x_out`` [m] off the colliders' features (module docstring), in place."""
    _world_boxes(pose_out, work.feature_lo, work.feature_hi, work.world_lo, work.world_hi)
    near = _vertex_buckets(x_out, pose_out, work.world_lo, work.world_hi, work.features, work.cell, work.table_size,
                           work.bucket_offset, work.entry_cell, work.entry_feature, work.feature_collider,
                           work.vertex_bucket, work.vertex_near)  # fmt: skip
    work.contacts = 0
    stretched = _stretched(x_out, model.triangles, work.reach)
    if not near and not stretched:
        return  # no triangle's first corner is near a feature, and none outgrew the cells
    args = (model.triangles, x_out, pose_out, model.collider_thickness, work.has_features, work.features,
            work.feature_collider, work.reach, stretched, work.bucket_offset, work.entry_cell, work.entry_feature,
            model.collider_feature_offset, work.vertex_bucket, work.vertex_near, work.cell, work.count,
            work.offset)  # fmt: skip
    _near_features(*args, work.pairs, False)
    total = int(work.offset[-1])
    if total == 0:
        return
    if total > len(work.pairs):
        work.pairs = np.zeros((int(1.5 * total) + 1, 2), dtype=np.int32)
    _near_features(*args, work.pairs, True)
    work.contacts = _push_off(work.pairs[:total], model.triangles, x_in, x_out, v_out, model.inv_mass, pose_in,
                              pose_out, model.collider_kind, model.collider_params, model.collider_data,
                              model.collider_thickness, model.collider_friction, work.features, work.feature_collider,
                              dynamic)  # fmt: skip


@njit(cache=True)
def _world_boxes(pose, lo, hi, world_lo, world_hi):
    """The world boxes [m] around the colliders' boxes ``lo``, ``hi`` in their frames (inverted stays inverted)."""
    for c in range(lo.shape[0]):
        world_lo[c, :], world_hi[c, :] = np.inf, -np.inf
        if lo[c, 0] > hi[c, 0]:
            continue
        for corner in range(8):
            px = hi[c, 0] if corner & 1 else lo[c, 0]
            py = hi[c, 1] if corner & 2 else lo[c, 1]
            pz = hi[c, 2] if corner & 4 else lo[c, 2]
            wx, wy, wz = to_world(pose[c], px, py, pz)
            world_lo[c, 0], world_hi[c, 0] = min(world_lo[c, 0], wx), max(world_hi[c, 0], wx)
            world_lo[c, 1], world_hi[c, 1] = min(world_lo[c, 1], wy), max(world_hi[c, 1], wy)
            world_lo[c, 2], world_hi[c, 2] = min(world_lo[c, 2], wz), max(world_hi[c, 2], wz)


@njit(cache=True, parallel=True)
def _vertex_buckets(x, pose, world_lo, world_hi, features, cell, table_size, bucket_offset, entry_cell, entry_feature,
                    feature_collider, vertex_bucket, vertex_near):  # fmt: skip
    """vertex_bucket[p, c] = the hash bucket of particle p's cell in collider c's frame if a feature of c entered
    there is within a cell's width (``thickness + reach``) of p, else -1; vertex_near[p] = whether any is.
    Return how many particles are near."""
    near = 0
    for p in prange(x.shape[0]):
        vertex_near[p] = False
        for c in range(world_lo.shape[0]):
            vertex_bucket[p, c] = -1
            if not (world_lo[c, 0] <= x[p, 0] <= world_hi[c, 0] and world_lo[c, 1] <= x[p, 1] <= world_hi[c, 1]
                    and world_lo[c, 2] <= x[p, 2] <= world_hi[c, 2]):  # fmt: skip
                continue  # far from every feature of c (and so for a collider with none)
            lx, ly, lz = to_local(pose[c], x[p, 0], x[p, 1], x[p, 2])
            i, j, k = _cell_of(lx, ly, lz, cell[c])
            b = _bucket(i, j, k, c, table_size)
            for entry in range(bucket_offset[b], bucket_offset[b + 1]):
                if _entry_matches(entry, i, j, k, c, entry_cell, entry_feature, feature_collider):
                    f = features[entry_feature[entry]]
                    if point_segment_closest(lx, ly, lz, f[0], f[1], f[2], f[3], f[4], f[5])[0] <= cell[c] * cell[c]:
                        vertex_bucket[p, c] = b
                        vertex_near[p] = True
                        break
        near += vertex_near[p]
    return near


@njit(cache=True, inline="always")
def _cell_of(x, y, z, size):
    return np.int64(np.floor(x / size)), np.int64(np.floor(y / size)), np.int64(np.floor(z / size))


@njit(cache=True, inline="always")
def _entry_matches(entry, i, j, k, c, entry_cell, entry_feature, feature_collider):
    return (feature_collider[entry_feature[entry]] == c and entry_cell[entry, 0] == i and entry_cell[entry, 1] == j
            and entry_cell[entry, 2] == k)  # fmt: skip


@njit(cache=True, parallel=True)
def _stretched(x, triangles, reach):
    """Whether some triangle has an edge longer than ``reach`` [m]."""
    count = 0
    for t in prange(triangles.shape[0]):
        a, b, c = triangles[t, 0], triangles[t, 1], triangles[t, 2]
        count += _longest_edge(x[a, 0], x[a, 1], x[a, 2], x[b, 0], x[b, 1], x[b, 2], x[c, 0], x[c, 1], x[c, 2]) > reach
    return count > 0


@njit(cache=True, inline="always")
def _local_triangle(pose, x, triangles, t):
    a, b, c = triangles[t, 0], triangles[t, 1], triangles[t, 2]
    ax, ay, az = to_local(pose, x[a, 0], x[a, 1], x[a, 2])
    bx, by, bz = to_local(pose, x[b, 0], x[b, 1], x[b, 2])
    cx, cy, cz = to_local(pose, x[c, 0], x[c, 1], x[c, 2])
    return ax, ay, az, bx, by, bz, cx, cy, cz


@njit(cache=True, inline="always")
def feature_gap(feature, ax, ay, az, bx, by, bz, cx, cy, cz):
    """The triangle's clearance from a feature: ``(gap [m], nx, ny, nz, wa, wb, wc, qx, qy, qz)`` with the push
    direction n and the triangle's point (weights w) and the feature's point q, in the collider's frame."""
    s, wa, wb, wc = segment_triangle_closest(feature[0], feature[1], feature[2], feature[3], feature[4],
                                                 feature[5], ax, ay, az, bx, by, bz, cx, cy, cz)[1:]  # fmt: skip
    qx = feature[0] + s * (feature[3] - feature[0])
    qy = feature[1] + s * (feature[4] - feature[1])
    qz = feature[2] + s * (feature[5] - feature[2])
    gx, gy, gz = wa * ax + wb * bx + wc * cx - qx, wa * ay + wb * by + wc * cy - qy, wa * az + wb * bz + wc * cz - qz
    along_1 = gx * feature[6] + gy * feature[7] + gz * feature[8]
    along_2 = gx * feature[9] + gy * feature[10] + gz * feature[11]
    # past an end of the segment the solid is not the two faces' wedge (a box's corner has a third face)
    ux, uy, uz = feature[3] - feature[0], feature[4] - feature[1], feature[5] - feature[2]
    axial = (gx + qx - feature[0]) * ux + (gy + qy - feature[1]) * uy + (gz + qz - feature[2]) * uz
    beside = 0.0 <= axial <= ux * ux + uy * uy + uz * uz
    d = np.sqrt(gx * gx + gy * gy + gz * gz)
    crossing = d <= CROSSING  # g is rounding, its direction (and the signs along the normals) noise
    if crossing or (beside and along_1 <= 0.0 and along_2 <= 0.0):  # behind both faces: inside the solid
        mx, my, mz = feature[6] + feature[9], feature[7] + feature[10], feature[8] + feature[11]
        length = np.sqrt(mx * mx + my * my + mz * mz)
        gap = 0.0 if crossing else max(along_1, along_2)
        return gap, mx / length, my / length, mz / length, wa, wb, wc, qx, qy, qz
    return d, gx / d, gy / d, gz / d, wa, wb, wc, qx, qy, qz


@njit(cache=True, inline="always")
def _overlaps(feature, ax, ay, az, bx, by, bz, cx, cy, cz, pad):
    """Whether the triangle's box grown by ``pad`` [m] overlaps the feature segment's box."""
    return (min(ax, bx, cx) - pad <= max(feature[0], feature[3])
            and max(ax, bx, cx) + pad >= min(feature[0], feature[3])
            and min(ay, by, cy) - pad <= max(feature[1], feature[4])
            and max(ay, by, cy) + pad >= min(feature[1], feature[4])
            and min(az, bz, cz) - pad <= max(feature[2], feature[5])
            and max(az, bz, cz) + pad >= min(feature[2], feature[5]))  # fmt: skip


@njit(cache=True, inline="always")
def _beyond_a_face(feature, ax, ay, az, bx, by, bz, cx, cy, cz, clearance):
    """Whether the triangle's corners all lie ``clearance`` [m] or more outside one of the two faces' planes, which
    hold the edge: then so does the whole triangle, clear of the edge and of the solid beside it. A sheet resting on
    a face, level with its edges, settles here without the exact test."""
    for k in (6, 9):
        nx, ny, nz = feature[k], feature[k + 1], feature[k + 2]
        least = min((ax - feature[0]) * nx + (ay - feature[1]) * ny + (az - feature[2]) * nz,
                    (bx - feature[0]) * nx + (by - feature[1]) * ny + (bz - feature[2]) * nz,
                    (cx - feature[0]) * nx + (cy - feature[1]) * ny + (cz - feature[2]) * nz)  # fmt: skip
        if least >= clearance:
            return True
    return False


@njit(cache=True, inline="always")
def too_close(feature, thickness, ax, ay, az, bx, by, bz, cx, cy, cz):
    limit = (1.0 - FEATURE_SLACK) * thickness
    return (_overlaps(feature, ax, ay, az, bx, by, bz, cx, cy, cz, thickness)
            and not _beyond_a_face(feature, ax, ay, az, bx, by, bz, cx, cy, cz, limit)
            and feature_gap(feature, ax, ay, az, bx, by, bz, cx, cy, cz)[0] < limit)  # fmt: skip


@njit(cache=True, inline="always")
def _longest_edge(ax, ay, az, bx, by, bz, cx, cy, cz):
    ab = (bx - ax) ** 2 + (by - ay) ** 2 + (bz - az) ** 2
    bc = (cx - bx) ** 2 + (cy - by) ** 2 + (cz - bz) ** 2
    ca = (ax - cx) ** 2 + (ay - cy) ** 2 + (az - cz) ** 2
    return np.sqrt(max(ab, bc, ca))


@njit(cache=True, parallel=True)
def _near_features(triangles, x, pose, thickness, has_features, features, feature_collider, reach, any_stretched,
                   bucket_offset, entry_cell, entry_feature, feature_offset, vertex_bucket, vertex_near, cell, count,
                   offset, pairs, fill):  # fmt: skip
    """Count (``fill`` False: into ``count``, running sums into ``offset``) or write (into ``pairs``, rows of
    triangle and feature) the triangle-feature pairs closer than the thickness."""
    for t in prange(triangles.shape[0]):
        first = triangles[t, 0]
        if (fill and count[t] == 0) or not (vertex_near[first] or any_stretched):
            if not fill:
                count[t] = 0
            continue
        found, at = 0, offset[t]
        i = j = k = np.int64(0)
        stretched = any_stretched and _longest_edge(
            x[first, 0], x[first, 1], x[first, 2], x[triangles[t, 1], 0], x[triangles[t, 1], 1], x[triangles[t, 1], 2],
            x[triangles[t, 2], 0], x[triangles[t, 2], 1], x[triangles[t, 2], 2]) > reach  # fmt: skip
        for c in range(has_features.shape[0]):
            b = vertex_bucket[first, c]
            if not has_features[c] or (b < 0 and not stretched):
                continue
            ax, ay, az, bx, by, bz, cx, cy, cz = _local_triangle(pose[c], x, triangles, t)
            if stretched:  # past the hash's reach: every feature
                start, stop = feature_offset[c], feature_offset[c + 1]
            else:
                start, stop = bucket_offset[b], bucket_offset[b + 1]
                i, j, k = _cell_of(ax, ay, az, cell[c])
            for entry in range(start, stop):
                if stretched:
                    f = entry
                elif _entry_matches(entry, i, j, k, c, entry_cell, entry_feature, feature_collider):
                    f = entry_feature[entry]
                else:
                    continue
                if too_close(features[f], thickness[c], ax, ay, az, bx, by, bz, cx, cy, cz):
                    if fill:
                        pairs[at + found, 0], pairs[at + found, 1] = t, f
                    found += 1
        if not fill:
            count[t] = found
    if not fill:
        offset[0] = 0
        for t in range(count.shape[0]):
            offset[t + 1] = offset[t] + count[t]


@njit(cache=True)
def _push_off(pairs, triangles, x_in, x, v, inv_mass, pose_in, pose_out, kind, params, data, thickness, friction,
              features, feature_collider, dynamic):  # fmt: skip
    """Push each listed triangle off its feature (module docstring); return how many pairs were pushed."""
    pushed = 0
    for sweep in range(FEATURE_ITERATIONS):
        for k in range(pairs.shape[0]):
            t, f = pairs[k, 0], pairs[k, 1]
            c = feature_collider[f]
            ax, ay, az, bx, by, bz, cx, cy, cz = _local_triangle(pose_out[c], x, triangles, t)
            gap, nx, ny, nz, wa, wb, wc, qx, qy, qz = feature_gap(features[f], ax, ay, az, bx, by, bz, cx, cy, cz)
            if gap >= (1.0 - FEATURE_SLACK) * thickness[c]:
                continue
            i0, i1, i2 = triangles[t, 0], triangles[t, 1], triangles[t, 2]
            w0, w1, w2 = inv_mass[i0], inv_mass[i1], inv_mass[i2]
            weight = wa * wa * w0 + wb * wb * w1 + wc * wc * w2
            if weight == 0.0 or max(wa * w0, wb * w1, wc * w2) > FEATURE_LEVER * weight:
                continue  # held by its pins: clearing p would swing a free corner many times the push
            pushed += sweep == 0
            nx, ny, nz = to_world_direction(pose_out[c], nx, ny, nz)
            push = thickness[c] - gap
            # the motion of p over the step relative to the collider's material at q (friction acts on its tangent)
            sx, sy, sz = to_world(pose_out[c], qx, qy, qz)
            rx, ry, rz = to_world(pose_in[c], qx, qy, qz)
            ux, uy, uz = rx - sx, ry - sy, rz - sz
            for i, w in ((i0, wa), (i1, wb), (i2, wc)):
                ux += w * (x[i, 0] - x_in[i, 0])
                uy += w * (x[i, 1] - x_in[i, 1])
                uz += w * (x[i, 2] - x_in[i, 2])
            dx, dy, dz = friction_limited_push(push, nx, ny, nz, ux, uy, uz, friction[c, 1], weight)
            for i, w, m in ((i0, wa, w0), (i1, wb, w1), (i2, wc, w2)):
                if m > 0.0:  # moved, then kept off every collider's offset surface as the particles are
                    x[i, 0], x[i, 1], x[i, 2] = project_out(x[i, 0] + w * m * dx, x[i, 1] + w * m * dy,
                                                            x[i, 2] + w * m * dz, kind, params, data, pose_out,
                                                            thickness)  # fmt: skip
            if dynamic:
                mx, my, mz = surface_velocity(pose_out[c], sx, sy, sz)
                stop_approach(v, i0, i1, i2, wa, wb, wc, w0, w1, w2, weight, mx, my, mz, nx, ny, nz, friction[c])
    return pushed


@njit(cache=True, inline="always")
def stop_approach(v, i0, i1, i2, wa, wb, wc, w0, w1, w2, weight, ux, uy, uz, nx, ny, nz, friction):
    """Take the velocity of the triangle's point p towards the feature away (inelastic), with Coulomb friction on
    its tangential part, relative to the feature's material moving at u [m/s]: the rule of particle contact
    (``clothsim.sim.contacts.resolve_contact``). The push itself becomes no velocity: it may be the whole
    thickness in one step, where the triangle came to the edge over many."""
    rx, ry, rz = -ux, -uy, -uz
    for i, w in ((i0, wa), (i1, wb), (i2, wc)):
        rx += w * v[i, 0]
        ry += w * v[i, 1]
        rz += w * v[i, 2]
    normal = rx * nx + ry * ny + rz * nz
    if normal >= 0.0:
        return
    tx, ty, tz = rx - normal * nx, ry - normal * ny, rz - normal * nz
    slide = np.sqrt(tx * tx + ty * ty + tz * tz)
    removed = coulomb_share(slide, -normal, friction[0], friction[1])
    dx, dy, dz = (-normal * nx - removed * tx) / weight, (-normal * ny - removed * ty) / weight, (
        -normal * nz - removed * tz) / weight  # fmt: skip
    for i, w, m in ((i0, wa, w0), (i1, wb, w1), (i2, wc, w2)):
        v[i, 0] += w * m * dx
        v[i, 1] += w * m * dy
        v[i, 2] += w * m * dz
