"""Rigid bodies: spheres and boxes that fall, hit the colliders and each other, and push the cloth and are pushed back.

A body's state is its centre x [m], orientation q (unit quaternion w, x, y, z, body frame to world),
velocity v [m/s] and angular velocity w [rad/s] (world axes). Per step (``advance_bodies``), symplectic
Euler: ``v += dt g``, ``x += dt v``; the angular momentum ``L = R I R^T w`` is kept (torque-free
motion) and ``q`` turns by ``dt w``. Contacts are then resolved by sequential impulses (Mirtich 1996,
"Impulse-based dynamic simulation of rigid body systems"; Catto 2005, "Iterative dynamics with temporal
coherence") at each contact point with normal n and offset r from the centre, each sweep adding::

    dj_n = (u_target - u . n) / (1/M + n . (I_w^-1 (r x n)) x r)

to the point's accumulated normal impulse, kept >= 0, and cancelling the tangential slip with an
accumulated friction impulse kept within ``|j_t| <= mu j_n``; u is the relative velocity of the
contact points, and ``u_target = e`` times the approach speed (restitution e, applied only to impacts
faster than what gravity adds in two steps, so that resting contact does not jitter). Then each body
is pushed out along the normals. Against the colliders and each other, a sphere contacts at its
nearest point and a box at 26 points of its surface (corners, edge midpoints, face centres): boxes
resting on other shapes by a face or an edge are resolved, a sharp collider point poking into a box
face between them is not. A deforming mesh collider's moving triangles are met the same way, at the step's end,
each body point against the triangle nearest it, relative to the surface's own velocity there
(``find_mesh_contacts``).

The cloth meets the bodies particle by particle (``couple_cloth``): each particle's step is swept in the
body's frame (no tunnelling), the particle is kept ``thickness / 2`` off the surface, and the impulse
it receives, with the effective mass of particle and body, is taken from the body: what the cloth
receives, the body loses, so linear momentum balances to round-off. A particle the body presses against a
collider (inside its offset, the collider's normal against the body's) is pinched: it does not give way, so the
body stops on it as on the collider, and Coulomb friction with it can take up to ``mu j_n`` of the body's slip
(a box on a tablecloth is dragged by it as it would be; a particle's own mass would allow only its momentum).
The particle goes back to the collider's side, and the body gives way at the step's end (``yield_bodies``).
"""

from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numba import njit

from clothsim.core.linalg import quaternion_from_matrix, rotation_matrix_xyz
from clothsim.core.types import FloatArray
from clothsim.geometry import sdf
from clothsim.geometry.collider_meshes import collider_surface
from clothsim.geometry.colliders import Vec3, shape_row
from clothsim.geometry.motion import surface_velocity, to_local, to_world, to_world_direction
from clothsim.geometry.proximity import point_triangle_closest, unit_normal
from clothsim.geometry.swept_hash import bucket_of, cell_of
from clothsim.sim.contacts import clears, project_out, sweep

BODY_STATE_WIDTH = 13
"""Floats per body of ``Model.body_initial``: x [m], q (w, x, y, z), v [m/s], w [rad/s]."""
CONTACT_ITERATIONS = 10  # sequential-impulse sweeps over the bodies' contacts per step
SLOP = 1e-6  # [m]: contact points this far outside still take part, so resting contact is held at every point


@dataclass(frozen=True, kw_only=True)
class BodyBase:
    """What every rigid body has.

    Attributes:
        center: Centre of mass at t = 0 [m].
        rotation: Orientation at t = 0, rotations about x, then y, then z [deg].
        mass: Mass [kg], > 0.
        velocity: Velocity at t = 0 [m/s].
        angular_velocity: Angular velocity at t = 0 [rad/s], world axes.
        friction: Coulomb coefficient [-] against the cloth; against colliders and other bodies the
            geometric mean of both coefficients.
        restitution: Coefficient of restitution [-] of impacts with colliders and bodies (0: no bounce).
    """

    center: Vec3 = (0.0, 0.0, 1.0)
    rotation: Vec3 = (0.0, 0.0, 0.0)
    mass: float = 1.0
    velocity: Vec3 = (0.0, 0.0, 0.0)
    angular_velocity: Vec3 = (0.0, 0.0, 0.0)
    friction: float = 0.3
    restitution: float = 0.2
    kind: ClassVar[int]

    def __post_init__(self) -> None:
        if not (np.isfinite(self.mass) and self.mass > 0.0):
            raise ValueError(f"body mass must be finite and > 0 [kg], got {self.mass}")

    def shape_params(self) -> FloatArray:
        """Return the shape's parameters for ``shape_sdf``, shape (COLLIDER_PARAM_WIDTH,)."""
        raise NotImplementedError

    def inertia(self) -> FloatArray:
        """Return the principal moments of inertia about the centre [kg m^2], body axes, shape (3,)."""
        raise NotImplementedError

    def surface(self) -> tuple[np.ndarray, np.ndarray]:
        """Return a triangle mesh of the body in its own frame: (vertices (V, 3) [m], triangles (T, 3))."""
        return collider_surface(self.kind, self.shape_params())

    def initial_state(self) -> FloatArray:
        """Return x, q, v, w at t = 0, shape (BODY_STATE_WIDTH,)."""
        q = quaternion_from_matrix(rotation_matrix_xyz(self.rotation))
        return np.concatenate([self.center, q, self.velocity, self.angular_velocity]).astype(np.float64)


@dataclass(frozen=True, kw_only=True)
class BodySphere(BodyBase):
    """A solid sphere of uniform density."""

    radius: float = 0.1
    kind: ClassVar[int] = sdf.KIND_SPHERE

    def shape_params(self):
        return shape_row(self.radius)

    def inertia(self):
        return np.full(3, 0.4 * self.mass * self.radius**2)


@dataclass(frozen=True, kw_only=True)
class BodyBox(BodyBase):
    """A solid box of uniform density; ``size`` [m] are its full edge lengths along its own axes."""

    size: Vec3 = (0.2, 0.2, 0.2)
    kind: ClassVar[int] = sdf.KIND_BOX

    def shape_params(self):
        return shape_row(*(0.5 * np.asarray(self.size, dtype=np.float64)))

    def inertia(self):
        a, b, c = np.asarray(self.size, dtype=np.float64) ** 2
        return self.mass / 12.0 * np.array([b + c, a + c, a + b])


BODIES: dict[str, type] = {"sphere": BodySphere, "box": BodyBox}


def body_volume(kind: str, *, radius: float = 0.0, size: Vec3 = (0.0, 0.0, 0.0)) -> float:
    """Return the volume [m^3] of a body type, for a mass given as a density."""
    return 4.0 / 3.0 * np.pi * radius**3 if kind == "sphere" else float(np.prod(size))


@njit(cache=True, inline="always")
def _rotation(q, out):
    """Write the row-major rotation matrix of the unit quaternion q = (w, x, y, z) into out[0:9]."""
    w, x, y, z = q[0], q[1], q[2], q[3]
    out[0], out[1], out[2] = 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)
    out[3], out[4], out[5] = 2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)
    out[6], out[7], out[8] = 2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)


@njit(cache=True)
def body_poses(x, q, v, w, pose):
    """Write each body's pose row (POSE_WIDTH, ``clothsim.geometry.motion``) from its state."""
    for b in range(x.shape[0]):
        pose[b, 0:3] = x[b]
        _rotation(q[b], pose[b, 3:12])
        pose[b, 12:15] = v[b]
        pose[b, 15:18] = w[b]


@njit(cache=True, inline="always")
def world_inverse_inertia(pose, inertia, out):
    """out = R diag(1 / I) R^T [1/(kg m^2)], shape (3, 3)."""
    for i in range(3):
        for j in range(3):
            total = 0.0
            for k in range(3):
                total += pose[3 + 3 * i + k] * pose[3 + 3 * j + k] / inertia[k]
            out[i, j] = total


@njit(cache=True)
def advance_bodies(x_in, q_in, v_in, w_in, x_out, q_out, v_out, w_out, inertia, gravity, dt, pose):
    """Free motion over dt [s]: gravity, translation, and torque-free rotation keeping ``L = I_w w``.

    ``pose`` (B, POSE_WIDTH) is scratch on entry and the bodies' new poses on return.
    """
    inverse = np.empty((3, 3))
    for b in range(x_in.shape[0]):
        for k in range(3):
            v_out[b, k] = v_in[b, k] + dt * gravity[k]
            x_out[b, k] = x_in[b, k] + dt * v_out[b, k]
        # angular momentum at the start, L = R I R^T w
        _rotation(q_in[b], pose[b, 3:12])
        local = np.zeros(3)
        for k in range(3):
            for i in range(3):
                local[k] += pose[b, 3 + 3 * i + k] * w_in[b, i]
            local[k] *= inertia[b, k]
        angular = np.zeros(3)
        for i in range(3):
            for k in range(3):
                angular[i] += pose[b, 3 + 3 * i + k] * local[k]
        # turn by dt w (exact exponential map of the start's w), then w = I_w^-1 L in the new pose
        wx, wy, wz = w_in[b, 0] * dt, w_in[b, 1] * dt, w_in[b, 2] * dt
        angle = np.sqrt(wx * wx + wy * wy + wz * wz)
        s = np.sin(0.5 * angle) / angle if angle > 0.0 else 0.5
        dw, dx, dy, dz = np.cos(0.5 * angle), s * wx, s * wy, s * wz
        a0, a1, a2, a3 = q_in[b, 0], q_in[b, 1], q_in[b, 2], q_in[b, 3]
        n0 = dw * a0 - dx * a1 - dy * a2 - dz * a3
        n1 = dw * a1 + dx * a0 + dy * a3 - dz * a2
        n2 = dw * a2 - dx * a3 + dy * a0 + dz * a1
        n3 = dw * a3 + dx * a2 - dy * a1 + dz * a0
        norm = np.sqrt(n0 * n0 + n1 * n1 + n2 * n2 + n3 * n3)
        q_out[b, 0], q_out[b, 1], q_out[b, 2], q_out[b, 3] = n0 / norm, n1 / norm, n2 / norm, n3 / norm
        pose[b, 0:3] = x_out[b]
        _rotation(q_out[b], pose[b, 3:12])
        world_inverse_inertia(pose[b], inertia[b], inverse)
        for i in range(3):
            w_out[b, i] = inverse[i, 0] * angular[0] + inverse[i, 1] * angular[1] + inverse[i, 2] * angular[2]
        pose[b, 12:15] = v_out[b]
        pose[b, 15:18] = w_out[b]


@njit(cache=True, inline="always")
def _effective_inverse_mass(inverse, rx, ry, rz, nx, ny, nz):
    """n . (I_w^-1 (r x n)) x r [1/kg]: the rotational part of a body's response at offset r along n."""
    cx, cy, cz = ry * nz - rz * ny, rz * nx - rx * nz, rx * ny - ry * nx
    ax = inverse[0, 0] * cx + inverse[0, 1] * cy + inverse[0, 2] * cz
    ay = inverse[1, 0] * cx + inverse[1, 1] * cy + inverse[1, 2] * cz
    az = inverse[2, 0] * cx + inverse[2, 1] * cy + inverse[2, 2] * cz
    return cx * ax + cy * ay + cz * az


@njit(cache=True, inline="always")
def apply_impulse(b, v, w, inverse, inv_mass, rx, ry, rz, jx, jy, jz):
    """Add the impulse j [N s] applied at offset r [m] to body b's velocity and angular velocity."""
    v[b, 0] += inv_mass * jx
    v[b, 1] += inv_mass * jy
    v[b, 2] += inv_mass * jz
    tx, ty, tz = ry * jz - rz * jy, rz * jx - rx * jz, rx * jy - ry * jx
    w[b, 0] += inverse[0, 0] * tx + inverse[0, 1] * ty + inverse[0, 2] * tz
    w[b, 1] += inverse[1, 0] * tx + inverse[1, 1] * ty + inverse[1, 2] * tz
    w[b, 2] += inverse[2, 0] * tx + inverse[2, 1] * ty + inverse[2, 2] * tz


@njit(cache=True, inline="always")
def _point_velocity(b, v, w, pose, px, py, pz):
    rx, ry, rz = px - pose[b, 0], py - pose[b, 1], pz - pose[b, 2]
    return (
        v[b, 0] + w[b, 1] * rz - w[b, 2] * ry,
        v[b, 1] + w[b, 2] * rx - w[b, 0] * rz,
        v[b, 2] + w[b, 0] * ry - w[b, 1] * rx,
    )


@njit(cache=True)
def _contact_points(kind, params, out):
    """Write the body-frame points at which a body touches others (26 for a box, the centre for a sphere)."""
    if kind == sdf.KIND_SPHERE:
        out[0, 0] = out[0, 1] = out[0, 2] = 0.0
        return 1
    count = 0
    for i in range(-1, 2):
        for j in range(-1, 2):
            for k in range(-1, 2):
                if i == 0 and j == 0 and k == 0:
                    continue
                out[count, 0], out[count, 1], out[count, 2] = i * params[0], j * params[1], k * params[2]
                count += 1
    return count


# per contact: body a, body b (-1: collider c), point [m], normal, depth [m], mu, e, collider c, and the collider
# surface's velocity there [m/s] (0 against a body)
CONTACT_WIDTH = 15


@njit(cache=True)
def find_contacts(x, pose, kind, params, friction, restitution, collider_kind, collider_params, collider_data,
                   collider_pose, collider_thickness, collider_friction, out):  # fmt: skip
    """Write every touching contact point (depth > -SLOP) with the colliders and the other bodies into ``out`` rows
    (CONTACT_WIDTH); return the count. A deforming mesh is far from everything here (``find_mesh_contacts``).

    The normal points towards body a; the point lies on the surface it pushes (a sphere's, or the other shape's).
    """
    points = np.empty((26, 3))
    count = 0
    for a in range(x.shape[0]):
        point_count = _contact_points(kind[a], params[a], points)
        radius = params[a, 0] if kind[a] == sdf.KIND_SPHERE else 0.0
        # against the colliders
        for c in range(collider_kind.shape[0]):
            for i in range(point_count):
                px, py, pz = to_world(pose[a], points[i, 0], points[i, 1], points[i, 2])
                lx, ly, lz = to_local(collider_pose[c], px, py, pz)
                phi, nx, ny, nz = sdf.shape_sdf(collider_kind[c], collider_params[c], collider_data, lx, ly, lz)
                depth = collider_thickness[c] + radius - phi
                if depth <= -SLOP:
                    continue
                nx, ny, nz = to_world_direction(collider_pose[c], nx, ny, nz)
                row = out[count]
                row[0], row[1] = a, -1
                row[2], row[3], row[4] = px - radius * nx, py - radius * ny, pz - radius * nz
                row[5], row[6], row[7], row[8] = nx, ny, nz, depth
                row[9], row[10], row[11] = np.sqrt(friction[a] * collider_friction[c, 1]), restitution[a], c
                row[12], row[13], row[14] = surface_velocity(collider_pose[c], row[2], row[3], row[4])
                count += 1
        # against the bodies after it: a's points in b's shape, and b's in a's (once for two spheres)
        for b in range(a + 1, x.shape[0]):
            for side in range(2):
                first, second = (a, b) if side == 0 else (b, a)
                if side == 1 and kind[a] == sdf.KIND_SPHERE and kind[b] == sdf.KIND_SPHERE:
                    continue
                point_count = _contact_points(kind[first], params[first], points)
                radius = params[first, 0] if kind[first] == sdf.KIND_SPHERE else 0.0
                for i in range(point_count):
                    px, py, pz = to_world(pose[first], points[i, 0], points[i, 1], points[i, 2])
                    lx, ly, lz = to_local(pose[second], px, py, pz)
                    phi, nx, ny, nz = sdf.shape_sdf(kind[second], params[second], collider_data, lx, ly, lz)
                    depth = radius - phi
                    if depth <= -SLOP:
                        continue
                    nx, ny, nz = to_world_direction(pose[second], nx, ny, nz)
                    row = out[count]
                    row[0], row[1] = first, second
                    row[2], row[3], row[4] = px - radius * nx, py - radius * ny, pz - radius * nz
                    row[5], row[6], row[7], row[8] = nx, ny, nz, depth
                    row[9], row[10], row[11] = (
                        np.sqrt(friction[a] * friction[b]),
                        max(restitution[a], restitution[b]),
                        -1,
                    )
                    row[12] = row[13] = row[14] = 0.0
                    count += 1
    return count


@njit(cache=True)
def find_mesh_contacts(x, pose, kind, params, friction, restitution, start, end, triangles, closed, cell,
                       bucket_start, entries, thickness, mesh_friction, collider, dt, out, count):  # fmt: skip
    """Write the contacts of every body's points with deforming collider ``collider``'s triangles at the step's end
    into ``out`` rows from ``count`` on; return the new count.

    ``start`` and ``end`` are its vertices at the step's ends, hashed by ``clothsim.geometry.swept_hash`` (cells
    ``cell`` wide). Each body point (a sphere's centre, a box's 26) takes the triangle nearest it within its reach
    (the sphere's radius plus ``thickness``): the normal runs from the nearest point to the body point, reversed
    where the point is behind the triangle of a closed mesh (inside it), and the other side's velocity is the
    surface's there over the step. A point deeper inside than its reach is not seen.
    """
    points = np.empty((26, 3))
    buckets = bucket_start.shape[0] - 1
    for a in range(x.shape[0]):
        point_count = _contact_points(kind[a], params[a], points)
        radius = params[a, 0] if kind[a] == sdf.KIND_SPHERE else 0.0
        reach = radius + thickness
        for i in range(point_count):
            px, py, pz = to_world(pose[a], points[i, 0], points[i, 1], points[i, 2])
            nearest, best, bu, bv, bw = reach * reach, -1, 0.0, 0.0, 0.0
            for ix in range(cell_of(px - reach, cell), cell_of(px + reach, cell) + 1):
                for iy in range(cell_of(py - reach, cell), cell_of(py + reach, cell) + 1):
                    for iz in range(cell_of(pz - reach, cell), cell_of(pz + reach, cell) + 1):
                        b = bucket_of(ix, iy, iz, buckets)
                        for e in range(bucket_start[b], bucket_start[b + 1]):
                            t = entries[e]
                            ta, tb, tc = triangles[t, 0], triangles[t, 1], triangles[t, 2]
                            squared, u, v_, w_ = point_triangle_closest(
                                px, py, pz, end[ta, 0], end[ta, 1], end[ta, 2], end[tb, 0], end[tb, 1], end[tb, 2],
                                end[tc, 0], end[tc, 1], end[tc, 2])  # fmt: skip
                            if squared < nearest:
                                nearest, best, bu, bv, bw = squared, t, u, v_, w_
            if best < 0:
                continue
            ta, tb, tc = triangles[best, 0], triangles[best, 1], triangles[best, 2]
            cx = bu * end[ta, 0] + bv * end[tb, 0] + bw * end[tc, 0]
            cy = bu * end[ta, 1] + bv * end[tb, 1] + bw * end[tc, 1]
            cz = bu * end[ta, 2] + bv * end[tb, 2] + bw * end[tc, 2]
            gx, gy, gz, has_face = unit_normal(end, ta, tb, tc)
            distance = np.sqrt(nearest)
            if distance > 0.0:
                nx, ny, nz = (px - cx) / distance, (py - cy) / distance, (pz - cz) / distance
            elif has_face:
                nx, ny, nz = gx, gy, gz
            else:
                continue
            signed = distance
            if closed and (px - cx) * gx + (py - cy) * gy + (pz - cz) * gz < 0.0:  # inside: out is the other way
                nx, ny, nz, signed = -nx, -ny, -nz, -distance
            depth = thickness + radius - signed
            if depth <= -SLOP:
                continue
            row = out[count]
            row[0], row[1] = a, -1
            row[2], row[3], row[4] = px - radius * nx, py - radius * ny, pz - radius * nz
            row[5], row[6], row[7], row[8] = nx, ny, nz, depth
            row[9], row[10], row[11] = np.sqrt(friction[a] * mesh_friction), restitution[a], collider
            for k in range(3):
                row[12 + k] = (bu * (end[ta, k] - start[ta, k]) + bv * (end[tb, k] - start[tb, k])
                               + bw * (end[tc, k] - start[tc, k])) / dt  # fmt: skip
            count += 1
    return count


@njit(cache=True, inline="always")
def _relative_velocity(contact, v, w, pose):
    """Velocity [m/s] of body a's material at the contact point relative to the other side's."""
    a, b = int(contact[0]), int(contact[1])
    px, py, pz = contact[2], contact[3], contact[4]
    ux, uy, uz = _point_velocity(a, v, w, pose, px, py, pz)
    if b >= 0:
        bx, by, bz = _point_velocity(b, v, w, pose, px, py, pz)
    else:
        bx, by, bz = contact[12], contact[13], contact[14]
    return ux - bx, uy - by, uz - bz


@njit(cache=True, inline="always")
def _pair_inverse_mass(contact, inverse, mass, pose, nx, ny, nz):
    """The effective inverse mass [1/kg] of the contact along direction n."""
    a, b = int(contact[0]), int(contact[1])
    px, py, pz = contact[2], contact[3], contact[4]
    k = 1.0 / mass[a] + _effective_inverse_mass(
        inverse[a], px - pose[a, 0], py - pose[a, 1], pz - pose[a, 2], nx, ny, nz
    )
    if b >= 0:
        k += 1.0 / mass[b] + _effective_inverse_mass(inverse[b], px - pose[b, 0], py - pose[b, 1], pz - pose[b, 2],
                                                     nx, ny, nz)  # fmt: skip
    return k


@njit(cache=True, inline="always")
def _push(contact, v, w, inverse, mass, pose, jx, jy, jz):
    """Apply the impulse j [N s] to body a at the contact point, and -j to body b."""
    a, b = int(contact[0]), int(contact[1])
    px, py, pz = contact[2], contact[3], contact[4]
    apply_impulse(a, v, w, inverse[a], 1.0 / mass[a], px - pose[a, 0], py - pose[a, 1], pz - pose[a, 2], jx, jy, jz)
    if b >= 0:
        apply_impulse(b, v, w, inverse[b], 1.0 / mass[b], px - pose[b, 0], py - pose[b, 1], pz - pose[b, 2],
                       -jx, -jy, -jz)  # fmt: skip


@njit(cache=True)
def collide_bodies(x, v, w, pose, mass, inertia, contacts, found, gravity, dt):
    """Resolve every body's first ``found`` contacts (rows of ``contacts``, from ``find_contacts`` and
    ``find_mesh_contacts``) at the end of a step, in place.

    Sequential impulses with accumulated, clamped totals per contact point (Catto 2005): the normal
    impulse stays >= 0 (a point pushed too hard gives it back), the friction impulse within the
    Coulomb cone ``|j_t| <= mu j_n``; then each body is pushed out along the normals by its depths.
    Returns the number of contact points.
    """
    count = x.shape[0]
    inverse = np.empty((count, 3, 3))
    for b in range(count):
        world_inverse_inertia(pose[b], inertia[b], inverse[b])
    bounce_speed = 2.0 * dt * np.sqrt(gravity[0] ** 2 + gravity[1] ** 2 + gravity[2] ** 2)
    normal_total = np.zeros(found)
    tangent_total = np.zeros((found, 3))
    target = np.zeros(found)
    for k in range(found):
        ux, uy, uz = _relative_velocity(contacts[k], v, w, pose)
        approach = -(ux * contacts[k, 5] + uy * contacts[k, 6] + uz * contacts[k, 7])
        target[k] = contacts[k, 10] * approach if approach > bounce_speed else 0.0  # the rebound speed
    for _ in range(CONTACT_ITERATIONS):
        for k in range(found):
            contact = contacts[k]
            nx, ny, nz = contact[5], contact[6], contact[7]
            ux, uy, uz = _relative_velocity(contact, v, w, pose)
            normal_speed = ux * nx + uy * ny + uz * nz
            total = max(normal_total[k] + (target[k] - normal_speed) / _pair_inverse_mass(contact, inverse, mass, pose,
                                                                                          nx, ny, nz), 0.0)  # fmt: skip
            j = total - normal_total[k]
            normal_total[k] = total
            _push(contact, v, w, inverse, mass, pose, j * nx, j * ny, j * nz)
            # friction: cancel the tangential slip, the accumulated impulse kept within the cone
            ux, uy, uz = _relative_velocity(contact, v, w, pose)
            normal_speed = ux * nx + uy * ny + uz * nz
            tx, ty, tz = ux - normal_speed * nx, uy - normal_speed * ny, uz - normal_speed * nz
            slip = np.sqrt(tx * tx + ty * ty + tz * tz)
            if slip == 0.0:
                continue
            kt = _pair_inverse_mass(contact, inverse, mass, pose, tx / slip, ty / slip, tz / slip)
            gx, gy, gz = tangent_total[k, 0] - tx / kt, tangent_total[k, 1] - ty / kt, tangent_total[k, 2] - tz / kt
            size = np.sqrt(gx * gx + gy * gy + gz * gz)
            limit = contact[9] * normal_total[k]
            if size > limit:
                gx, gy, gz = gx * limit / size, gy * limit / size, gz * limit / size
            _push(contact, v, w, inverse, mass, pose, gx - tangent_total[k, 0], gy - tangent_total[k, 1],
                  gz - tangent_total[k, 2])  # fmt: skip
            tangent_total[k, 0], tangent_total[k, 1], tangent_total[k, 2] = gx, gy, gz
    # push out: each contact's depth less what earlier pushes along its normal already removed
    moved = np.zeros((count, 3))
    for k in range(found):
        a, b = int(contacts[k, 0]), int(contacts[k, 1])
        nx, ny, nz = contacts[k, 5], contacts[k, 6], contacts[k, 7]
        relative = moved[a] if b < 0 else moved[a] - moved[b]
        depth = contacts[k, 8] - (relative[0] * nx + relative[1] * ny + relative[2] * nz)
        if depth <= 0.0:
            continue
        share = 1.0 if b < 0 else mass[b] / (mass[a] + mass[b])
        moved[a, 0] += share * depth * nx
        moved[a, 1] += share * depth * ny
        moved[a, 2] += share * depth * nz
        if b >= 0:
            moved[b, 0] -= (1.0 - share) * depth * nx
            moved[b, 1] -= (1.0 - share) * depth * ny
            moved[b, 2] -= (1.0 - share) * depth * nz
    for b in range(count):
        for c in range(3):
            x[b, c] += moved[b, c]
            pose[b, c] = x[b, c]
        pose[b, 12:15] = v[b]
        pose[b, 15:18] = w[b]
    return found


@njit(cache=True, inline="always")
def _pinched(px, py, pz, nx, ny, nz, collider_kind, collider_params, data, collider_pose, collider_thickness):
    """Whether a particle at p [m] pushed along n lies inside a collider's offset surface facing against n."""
    for c in range(collider_kind.shape[0]):
        lx, ly, lz = to_local(collider_pose[c], px, py, pz)
        if sdf.shape_distance(collider_kind[c], collider_params[c], data, lx, ly, lz) >= collider_thickness[c] + SLOP:
            continue
        _, cx, cy, cz = sdf.shape_sdf(collider_kind[c], collider_params[c], data, lx, ly, lz)
        cx, cy, cz = to_world_direction(collider_pose[c], cx, cy, cz)
        if cx * nx + cy * ny + cz * nz < 0.0:
            return True
    return False


@njit(cache=True)
def couple_cloth(x_in, x_out, v_out, inv_mass, thickness, body_x, body_v, body_w, pose_in, pose_out, kind, params,
                 data, mass, inertia, friction, dt, collider_kind, collider_params, collider_pose,
                 collider_thickness):  # fmt: skip
    """Cloth against bodies, particle by particle, with the reaction on the body (see the module docstring).

    Returns the number of particles in contact.
    """
    gap = 0.5 * thickness
    count = body_x.shape[0]
    inverse = np.empty((count, 3, 3))
    reach = np.empty(count)
    for b in range(count):
        world_inverse_inertia(pose_out[b], inertia[b], inverse[b])
        extent = (
            params[b, 0]
            if kind[b] == sdf.KIND_SPHERE
            else np.sqrt(params[b, 0] ** 2 + params[b, 1] ** 2 + params[b, 2] ** 2)
        )
        sx, sy, sz = pose_out[b, 0] - pose_in[b, 0], pose_out[b, 1] - pose_in[b, 1], pose_out[b, 2] - pose_in[b, 2]
        reach[b] = extent + gap + np.sqrt(sx * sx + sy * sy + sz * sz)
    contacts = 0
    for p in range(x_out.shape[0]):
        wp = inv_mass[p]
        if wp == 0.0:
            continue
        touched = False
        for b in range(count):
            px, py, pz = x_out[p, 0], x_out[p, 1], x_out[p, 2]
            dx, dy, dz = px - pose_out[b, 0], py - pose_out[b, 1], pz - pose_out[b, 2]
            ex, ey, ez = x_in[p, 0] - pose_out[b, 0], x_in[p, 1] - pose_out[b, 1], x_in[p, 2] - pose_out[b, 2]
            if min(dx * dx + dy * dy + dz * dz, ex * ex + ey * ey + ez * ez) > (reach[b] + np.sqrt(
                    (px - x_in[p, 0]) ** 2 + (py - x_in[p, 1]) ** 2 + (pz - x_in[p, 2]) ** 2)) ** 2:  # fmt: skip
                continue
            ax, ay, az = to_local(pose_in[b], x_in[p, 0], x_in[p, 1], x_in[p, 2])
            bx, by, bz = to_local(pose_out[b], px, py, pz)
            if clears(kind[b], params[b], data, gap, bx, by, bz, (bx - ax) ** 2 + (by - ay) ** 2 + (bz - az) ** 2):
                continue
            bx, by, bz, nx, ny, nz, touching = sweep(kind[b], params[b], data, gap, ax, ay, az, bx, by, bz)
            if not touching:
                continue
            touched = True
            px, py, pz = to_world(pose_out[b], bx, by, bz)
            nx, ny, nz = to_world_direction(pose_out[b], nx, ny, nz)
            x_out[p, 0], x_out[p, 1], x_out[p, 2] = px, py, pz
            # relative velocity at the contact, and the pair's effective inverse mass along n
            rx, ry, rz = px - nx * gap - body_x[b, 0], py - ny * gap - body_x[b, 1], pz - nz * gap - body_x[b, 2]
            sx, sy, sz = _point_velocity(b, body_v, body_w, pose_out, px - nx * gap, py - ny * gap, pz - nz * gap)
            ux, uy, uz = v_out[p, 0] - sx, v_out[p, 1] - sy, v_out[p, 2] - sz
            normal_speed = ux * nx + uy * ny + uz * nz
            if normal_speed >= 0.0:
                continue
            inv_body = 1.0 / mass[b]
            pinched = _pinched(px, py, pz, nx, ny, nz, collider_kind, collider_params, data, collider_pose,
                               collider_thickness)  # fmt: skip
            wq = 0.0 if pinched else wp
            if pinched:  # back to the collider's side; the body gives way at the step's end (yield_bodies)
                x_out[p, 0], x_out[p, 1], x_out[p, 2] = project_out(px, py, pz, collider_kind, collider_params, data,
                                                                    collider_pose, collider_thickness)  # fmt: skip
            k = wq + inv_body + _effective_inverse_mass(inverse[b], rx, ry, rz, nx, ny, nz)
            j = -normal_speed / k
            tx, ty, tz = ux - normal_speed * nx, uy - normal_speed * ny, uz - normal_speed * nz
            speed = np.sqrt(tx * tx + ty * ty + tz * tz)
            jtx = jty = jtz = 0.0
            if speed > 0.0:
                tx, ty, tz = tx / speed, ty / speed, tz / speed
                kt = wq + inv_body + _effective_inverse_mass(inverse[b], rx, ry, rz, tx, ty, tz)
                jt = min(speed / kt, friction[b] * j)
                jtx, jty, jtz = -jt * tx, -jt * ty, -jt * tz
            jx, jy, jz = j * nx + jtx, j * ny + jty, j * nz + jtz
            v_out[p, 0] += wq * jx
            v_out[p, 1] += wq * jy
            v_out[p, 2] += wq * jz
            # friction moves the particle with the surface over this step
            x_out[p, 0] += dt * wq * jtx
            x_out[p, 1] += dt * wq * jty
            x_out[p, 2] += dt * wq * jtz
            apply_impulse(b, body_v, body_w, inverse[b], inv_body, rx, ry, rz, -jx, -jy, -jz)
        contacts += touched
    return contacts


@njit(cache=True)
def yield_bodies(x, inv_mass, thickness, body_x, pose, kind, params, data):
    """Move each body back off the cloth particles left closer than ``thickness / 2`` to it (positions only).

    After self-collision has shortened a step (``clothsim.sim.self_collision``), a particle pushed by a
    body may not have followed it; the body then gives way instead of passing through the cloth. Its
    velocity, and so the momentum exchanged in ``couple_cloth``, is unchanged.
    """
    gap = 0.5 * thickness
    for p in range(x.shape[0]):
        if inv_mass[p] == 0.0:
            continue
        for b in range(body_x.shape[0]):
            lx, ly, lz = to_local(pose[b], x[p, 0], x[p, 1], x[p, 2])
            phi, nx, ny, nz = sdf.shape_sdf(kind[b], params[b], data, lx, ly, lz)
            if phi >= gap:
                continue
            nx, ny, nz = to_world_direction(pose[b], nx, ny, nz)
            depth = gap - phi
            body_x[b, 0] -= depth * nx
            body_x[b, 1] -= depth * ny
            body_x[b, 2] -= depth * nz
            pose[b, 0:3] = body_x[b]
