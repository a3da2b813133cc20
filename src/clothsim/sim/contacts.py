"""Contact with colliders: projection onto the surface plus thickness, continuous detection by sphere
tracing, and a Coulomb velocity response relative to the (possibly moving) collider surface.

Collider arguments are the packed arrays of ``Model`` (kind, params, data, thickness, friction) and
pose rows of ``State.collider_pose`` (see ``clothsim.geometry.motion``).
"""

import numpy as np
from numba import njit, prange

from clothsim.geometry.motion import surface_velocity, to_local, to_world, to_world_direction
from clothsim.geometry.sdf import shape_distance, shape_sdf

TRACE_ITERATIONS = 48
TRACE_SAFETY = 0.9  # step this fraction of the distance bound: margin for sampled fields
# the trace stops this fraction of the thickness short of the offset surface: a grazing step closes the gap by
# a factor (1 - TRACE_SAFETY sin(angle)) per iteration, so an exact hit would cost every resting particle
# TRACE_ITERATIONS distance evaluations; the push to the surface below makes up the difference
TRACE_TOLERANCE = 0.001
PUSH_ITERATIONS = 3  # exact shapes need one push; sampled fields, whose gradient bends, a few


@njit(cache=True, inline="always")
def _push_out(kind, params, data, thickness, x, y, z):
    """Push a local point along the normal to ``phi = thickness`` if it is closer.

    Returns:
        ``(x, y, z, nx, ny, nz, touching)``: the point, the normal there, and whether it was pushed.
    """
    touching = False
    phi, nx, ny, nz = shape_sdf(kind, params, data, x, y, z)
    for _ in range(PUSH_ITERATIONS):
        if phi >= thickness:
            break
        touching = True
        x += (thickness - phi) * nx
        y += (thickness - phi) * ny
        z += (thickness - phi) * nz
        phi, nx, ny, nz = shape_sdf(kind, params, data, x, y, z)
    return x, y, z, nx, ny, nz, touching


@njit(cache=True, inline="always")
def project_out(px, py, pz, kind, params, data, pose, thickness):
    """Move a world point [m] to ``phi >= thickness`` of every collider in turn (scene order).

    Each collider pushes the point to its nearest surface point plus thickness: the original rule.
    """
    for c in range(kind.shape[0]):
        lx, ly, lz = to_local(pose[c], px, py, pz)
        if shape_distance(kind[c], params[c], data, lx, ly, lz) >= thickness[c]:
            continue  # clear of it: settled without the normal (most points, most colliders)
        lx, ly, lz, _, _, _, touching = _push_out(kind[c], params[c], data, thickness[c], lx, ly, lz)
        if touching:
            px, py, pz = to_world(pose[c], lx, ly, lz)
    return px, py, pz


@njit(cache=True, inline="always")
def clears(kind, params, data, thickness, bx, by, bz, step_squared):
    """Return whether a step of squared length ``step_squared`` [m^2] ending at local b cannot reach the offset
    surface: phi is 1-Lipschitz, so if b clears it by more than the step (with the trace's margin), so does the
    whole step."""
    clearance = (shape_distance(kind, params, data, bx, by, bz) - thickness) * TRACE_SAFETY
    return clearance >= 0.0 and clearance * clearance >= step_squared


@njit(cache=True, inline="always")
def sweep(kind, params, data, thickness, ax, ay, az, bx, by, bz):
    """Move local end point b out of the collider along the path from a, without tunnelling.

    Callers first settle the steps that ``clears`` the collider (most of them), which this does not repeat.
    If a starts clear of the offset surface ``phi = thickness``, the segment a -> b is sphere-traced
    to its first contact h (to within ``TRACE_TOLERANCE`` of the thickness); the part of the motion past the
    tangent plane at h is removed and b put on the offset surface. Then b is projected to the offset surface
    along the local normal if it is still inside.

    Returns:
        ``(bx, by, bz, nx, ny, nz, touching)``: the corrected local point, the contact normal (only
        meaningful when touching), and whether the point is in contact.
    """
    sx, sy, sz = bx - ax, by - ay, bz - az
    length = np.sqrt(sx * sx + sy * sy + sz * sz)
    phi_a, nx, ny, nz = shape_sdf(kind, params, data, ax, ay, az)
    touching = False
    if phi_a >= thickness and length > phi_a - thickness:
        # (nx, ny, nz) is the normal where the trace stands, the contact normal where it stops
        s, gap = 0.0, phi_a - thickness
        for _ in range(TRACE_ITERATIONS):
            if gap <= 1e-9 + TRACE_TOLERANCE * thickness:
                touching = True
                break
            s += TRACE_SAFETY * gap / length
            if s >= 1.0:
                break
            gap, nx, ny, nz = shape_sdf(kind, params, data, ax + s * sx, ay + s * sy, az + s * sz)
            gap -= thickness
        else:
            touching = True  # not resolved: treat as contact where the trace stopped
        if touching and s < 1.0:
            hx, hy, hz = ax + s * sx, ay + s * sy, az + s * sz
            past = (bx - hx) * nx + (by - hy) * ny + (bz - hz) * nz
            if past < 0.0:
                bx -= past * nx
                by -= past * ny
                bz -= past * nz
                # the trace stopped up to TRACE_TOLERANCE short of the surface: the step went into it, so end on it
                phi_b, nx, ny, nz = shape_sdf(kind, params, data, bx, by, bz)
                if phi_b < thickness * (1.0 + TRACE_TOLERANCE) + 1e-9:
                    bx += (thickness - phi_b) * nx
                    by += (thickness - phi_b) * ny
                    bz += (thickness - phi_b) * nz
    bx, by, bz, nx, ny, nz, pushed = _push_out(kind, params, data, thickness, bx, by, bz)
    return bx, by, bz, nx, ny, nz, touching or pushed


@njit(cache=True, inline="always")
def coulomb_share(slide, normal, static, kinetic):
    """The share of a tangential motion of size ``slide`` that Coulomb friction removes, given the normal change
    ``normal`` >= 0 in the same units (a speed, or a distance over the step): all of it while it sticks
    (``slide <= static * normal``), else up to ``kinetic * normal``."""
    if slide <= static * normal:
        return 1.0
    return min(1.0, kinetic * normal / slide)


@njit(cache=True, inline="always")
def friction_limited_push(push, nx, ny, nz, ux, uy, uz, kinetic, weight):
    """The move [m] of a contact pushed ``push`` along the unit normal n, less what Coulomb friction (up to
    ``kinetic`` times the push) takes from the tangential part of its relative motion u over the step, divided by
    ``weight`` (the contact's inverse mass): a pair's share of the push, for its points to scale."""
    normal = ux * nx + uy * ny + uz * nz
    tx, ty, tz = ux - normal * nx, uy - normal * ny, uz - normal * nz
    removed = coulomb_share(np.sqrt(tx * tx + ty * ty + tz * tz), push, 0.0, kinetic)
    return (push * nx - removed * tx) / weight, (push * ny - removed * ty) / weight, (push * nz - removed * tz) / weight


@njit(cache=True, inline="always")
def resolve_contact(
    x0, y0, z0, px, py, pz, vx, vy, vz, dt, kind, params, data, pose_in, pose_out, thickness, friction
):  # fmt: skip
    """Resolve one particle's step from (x0, y0, z0) to the predicted (px, py, pz) [m] against every collider.

    Per collider, in scene order: the step is swept in the collider's frame (``sweep``); on contact
    the relative velocity ``v - v_surface`` loses its component into the collider, and Coulomb
    friction removes its tangential part entirely while ``|v_t| <= mu_s |dv_n|`` (sticking, with
    this step's tangential displacement undone so that a resting particle never creeps) or by
    ``mu_k |dv_n|`` when sliding.

    Returns:
        ``(px, py, pz, vx, vy, vz)``: position [m] and velocity [m/s] after contact.
    """
    for c in range(kind.shape[0]):
        ax, ay, az = to_local(pose_in[c], x0, y0, z0)
        bx, by, bz = to_local(pose_out[c], px, py, pz)
        # the step in the collider's frame: a moving collider may pass a resting particle
        sx, sy, sz = bx - ax, by - ay, bz - az
        if clears(kind[c], params[c], data, thickness[c], bx, by, bz, sx * sx + sy * sy + sz * sz):
            continue  # most particles, most colliders
        bx, by, bz, nx, ny, nz, touching = sweep(kind[c], params[c], data, thickness[c], ax, ay, az, bx, by, bz)
        if not touching:
            continue
        px, py, pz = to_world(pose_out[c], bx, by, bz)
        nx, ny, nz = to_world_direction(pose_out[c], nx, ny, nz)
        # velocity relative to the collider's surface
        sx, sy, sz = surface_velocity(pose_out[c], px, py, pz)
        rx, ry, rz = vx - sx, vy - sy, vz - sz
        normal_speed = rx * nx + ry * ny + rz * nz
        if normal_speed < 0.0:
            # normal impulse
            rx -= normal_speed * nx
            ry -= normal_speed * ny
            rz -= normal_speed * nz
            # Coulomb friction, static then kinetic
            tangential_speed = np.sqrt(rx * rx + ry * ry + rz * rz)
            removed = coulomb_share(tangential_speed, -normal_speed, friction[c, 0], friction[c, 1])
            px -= dt * removed * rx
            py -= dt * removed * ry
            pz -= dt * removed * rz
            rx -= removed * rx
            ry -= removed * ry
            rz -= removed * rz
        vx, vy, vz = sx + rx, sy + ry, sz + rz
    return px, py, pz, vx, vy, vz


@njit(cache=True)
def count_touching(x, kind, params, data, pose, thickness, tolerance):
    """Return how many points of x (N, 3) [m] lie within ``thickness + tolerance`` [m] of some collider."""
    count = 0
    for p in range(x.shape[0]):
        for c in range(kind.shape[0]):
            lx, ly, lz = to_local(pose[c], x[p, 0], x[p, 1], x[p, 2])
            if shape_sdf(kind[c], params[c], data, lx, ly, lz)[0] < thickness[c] + tolerance:
                count += 1
                break
    return count


@njit(cache=True, parallel=True)
def finish_step(x_in, x_out, v_out, inv_mass, dt, collider_kind, collider_params, collider_data, pose_in, pose_out,
            collider_thickness, collider_friction):  # fmt: skip
    """v' = (x' - x) / dt, then contact along the step: how backward Euler and VBD end a step."""
    for p in prange(x_in.shape[0]):
        if inv_mass[p] == 0.0:  # kinematic: no contact
            for k in range(3):
                v_out[p, k] = (x_out[p, k] - x_in[p, k]) / dt
            continue
        vx = (x_out[p, 0] - x_in[p, 0]) / dt
        vy = (x_out[p, 1] - x_in[p, 1]) / dt
        vz = (x_out[p, 2] - x_in[p, 2]) / dt
        px, py, pz, vx, vy, vz = resolve_contact(
            x_in[p, 0], x_in[p, 1], x_in[p, 2], x_out[p, 0], x_out[p, 1], x_out[p, 2], vx, vy, vz, dt,
            collider_kind, collider_params, collider_data, pose_in, pose_out, collider_thickness, collider_friction,
        )  # fmt: skip
        x_out[p, 0], x_out[p, 1], x_out[p, 2] = px, py, pz
        v_out[p, 0], v_out[p, 1], v_out[p, 2] = vx, vy, vz
