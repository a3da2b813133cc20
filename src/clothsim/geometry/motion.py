"""Kinematic motion of colliders: pose and surface velocity at any time, compiled.

A collider's pose maps its own frame to the world: ``x_world = center + R x_local``. It moves with
a constant velocity and angular velocity (about its centre, world axes), or follows keyframes with
linear interpolation of the centre and spherical (slerp) interpolation of the rotation.

Packed layouts (one row per collider):
    rest pose (12): centre [m], R row-major.
    motion (8): velocity [m/s], angular velocity [rad/s], first keyframe row, keyframe count.
    keyframe (8): t [s], centre [m], rotation quaternion (w, x, y, z) applied on top of the rest R.
    pose (18): centre [m], R row-major, velocity [m/s], angular velocity [rad/s].
"""

import numpy as np
from numba import njit

POSE_WIDTH = 18
MOTION_WIDTH = 8
KEYFRAME_WIDTH = 8


@njit(cache=True, inline="always")
def _quat_multiply(a0, a1, a2, a3, b0, b1, b2, b3):
    return (
        a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
        a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
        a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
        a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0,
    )


@njit(cache=True)
def _write_rotation(w, x, y, z, rest, out):
    """out[3:12] = R(q) @ R_rest for a unit quaternion q = (w, x, y, z)."""
    r00, r01, r02 = 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)
    r10, r11, r12 = 2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)
    r20, r21, r22 = 2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)
    for b in range(3):
        c0, c1, c2 = rest[3 + b], rest[6 + b], rest[9 + b]  # column b of R_rest
        out[3 + b] = r00 * c0 + r01 * c1 + r02 * c2
        out[6 + b] = r10 * c0 + r11 * c1 + r12 * c2
        out[9 + b] = r20 * c0 + r21 * c1 + r22 * c2


@njit(cache=True)
def collider_pose(t, rest, motion, keyframes, out):
    """Write the pose row (POSE_WIDTH) of one collider at time ``t`` [s] into ``out``."""
    count = int(motion[7])
    if count == 0:
        # constant velocity and spin about the centre
        for a in range(3):
            out[a] = rest[a] + motion[a] * t
            out[12 + a] = motion[a]
            out[15 + a] = motion[3 + a]
        wx, wy, wz = motion[3] * t, motion[4] * t, motion[5] * t
        angle = np.sqrt(wx * wx + wy * wy + wz * wz)
        if angle == 0.0:
            _write_rotation(1.0, 0.0, 0.0, 0.0, rest, out)
        else:
            s = np.sin(0.5 * angle) / angle
            _write_rotation(np.cos(0.5 * angle), s * wx, s * wy, s * wz, rest, out)
        return
    first = int(motion[6])
    last = first + count - 1
    if t <= keyframes[first, 0] or count == 1:
        k0, k1, u = first, first, 0.0
    elif t >= keyframes[last, 0]:
        k0, k1, u = last, last, 0.0
    else:
        k0 = first
        while keyframes[k0 + 1, 0] < t:
            k0 += 1
        k1 = k0 + 1
        u = (t - keyframes[k0, 0]) / (keyframes[k1, 0] - keyframes[k0, 0])
    a_key, b_key = keyframes[k0], keyframes[k1]
    span = b_key[0] - a_key[0]
    for a in range(3):
        out[a] = (1.0 - u) * a_key[1 + a] + u * b_key[1 + a]
        out[12 + a] = (b_key[1 + a] - a_key[1 + a]) / span if span > 0.0 else 0.0
    # slerp along the shorter arc
    q0 = (a_key[4], a_key[5], a_key[6], a_key[7])
    q1 = (b_key[4], b_key[5], b_key[6], b_key[7])
    dot = q0[0] * q1[0] + q0[1] * q1[1] + q0[2] * q1[2] + q0[3] * q1[3]
    sign = 1.0 if dot >= 0.0 else -1.0
    q1 = (sign * q1[0], sign * q1[1], sign * q1[2], sign * q1[3])
    # relative rotation q1 q0^-1 = exp(theta axis): angular velocity theta axis / span
    rw, rx, ry, rz = _quat_multiply(q1[0], q1[1], q1[2], q1[3], q0[0], -q0[1], -q0[2], -q0[3])
    half = np.arctan2(np.sqrt(rx * rx + ry * ry + rz * rz), rw)
    vector = np.sqrt(rx * rx + ry * ry + rz * rz)
    scale = 2.0 * half / vector / span if vector > 0.0 and span > 0.0 else 0.0
    out[15], out[16], out[17] = scale * rx, scale * ry, scale * rz
    # q(u) = exp(u theta axis) q0
    if vector > 0.0:
        s = np.sin(u * half) / vector
        ew, ex, ey, ez = np.cos(u * half), s * rx, s * ry, s * rz
    else:
        ew, ex, ey, ez = 1.0, 0.0, 0.0, 0.0
    qw, qx, qy, qz = _quat_multiply(ew, ex, ey, ez, q0[0], q0[1], q0[2], q0[3])
    _write_rotation(qw, qx, qy, qz, rest, out)


@njit(cache=True)
def collider_poses(t, rest, motion, keyframes, out):
    """Write the poses of every collider at time ``t`` [s] into ``out`` (collider_count, POSE_WIDTH)."""
    for c in range(rest.shape[0]):
        collider_pose(t, rest[c], motion[c], keyframes, out[c])


@njit(cache=True, inline="always")
def to_local(pose, px, py, pz):
    """Return ``R^T (p - center)``: a world point in the collider's frame."""
    dx, dy, dz = px - pose[0], py - pose[1], pz - pose[2]
    return (
        pose[3] * dx + pose[6] * dy + pose[9] * dz,
        pose[4] * dx + pose[7] * dy + pose[10] * dz,
        pose[5] * dx + pose[8] * dy + pose[11] * dz,
    )


@njit(cache=True, inline="always")
def to_world_direction(pose, x, y, z):
    """Return ``R d``: a direction of the collider's frame in the world."""
    return (
        pose[3] * x + pose[4] * y + pose[5] * z,
        pose[6] * x + pose[7] * y + pose[8] * z,
        pose[9] * x + pose[10] * y + pose[11] * z,
    )


@njit(cache=True, inline="always")
def surface_velocity(pose, px, py, pz):
    """Return ``v + omega x (p - center)`` [m/s]: the velocity of the collider's material at p."""
    rx, ry, rz = px - pose[0], py - pose[1], pz - pose[2]
    wx, wy, wz = pose[15], pose[16], pose[17]
    return pose[12] + wy * rz - wz * ry, pose[13] + wz * rx - wx * rz, pose[14] + wx * ry - wy * rx


@njit(cache=True, inline="always")
def to_world(pose, x, y, z):
    """Return ``center + R x``: a point of the collider's frame in the world."""
    wx, wy, wz = to_world_direction(pose, x, y, z)
    return pose[0] + wx, pose[1] + wy, pose[2] + wz


@njit(cache=True)
def place_vertices(times, samples, t, pose, out):
    """Write the collider's vertices at time t [s] into ``out`` (V, 3), in the world."""
    last = len(times) - 1
    if t <= times[0]:
        k, u = 0, 0.0
    elif t >= times[last]:
        k, u = last - 1, 1.0
    else:
        low, high = 0, last
        while high - low > 1:  # times[low] <= t < times[high]
            middle = (low + high) // 2
            if times[middle] <= t:
                low = middle
            else:
                high = middle
        k, u = low, (t - times[low]) / (times[low + 1] - times[low])
    for i in range(out.shape[0]):
        lx = (1.0 - u) * samples[k, i, 0] + u * samples[k + 1, i, 0]
        ly = (1.0 - u) * samples[k, i, 1] + u * samples[k + 1, i, 1]
        lz = (1.0 - u) * samples[k, i, 2] + u * samples[k + 1, i, 2]
        out[i, 0], out[i, 1], out[i, 2] = to_world(pose, lx, ly, lz)
