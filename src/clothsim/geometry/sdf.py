"""Signed distances of the canonical collider shapes in their own frame, compiled.

Every shape sits at the origin of its frame with its axis along +z; ``shape_sdf`` returns the signed
distance [m] (negative inside) and the outward unit normal at a point of that frame. All but the
mesh are exact Euclidean distances (1-Lipschitz), so they can be sphere-traced.
"""

import numpy as np
from numba import njit

COLLIDER_PARAM_WIDTH = 10
"""Floats per collider row of ``Model.collider_params``."""

KIND_PLANE = 0  # the half-space z < 0
KIND_SPHERE = 1  # params: radius
KIND_BOX = 2  # params: half extents x, y, z
KIND_CYLINDER = 3  # params: radius, half height (capped, axis z)
KIND_CAPSULE = 4  # params: radius, half length of the axis segment (axis z)
KIND_TORUS = 5  # params: major radius, minor radius (ring in the xy plane)
KIND_MESH = 6  # params: data offset, nx, ny, nz, origin x, y, z, spacing, signed (1) or unsigned (0)
KIND_DEFORMING = 7  # a deforming mesh: no distance here; its moving triangles (clothsim.sim.moving_mesh_contact)
FAR = 1e30  # the distance of a deforming mesh: every point clears it


@njit(cache=True, inline="always")
def _sign(value):
    return 1.0 if value >= 0.0 else -1.0


@njit(cache=True, inline="always")
def _unit_or_z(x, y, z):
    length = np.sqrt(x * x + y * y + z * z)
    if length == 0.0:
        return 0.0, 0.0, 1.0
    return x / length, y / length, z / length


@njit(cache=True)
def box_sdf(hx, hy, hz, x, y, z):
    """Exact box distance: ``|max(q, 0)| + min(max_i q_i, 0)``, ``q = |p| - h``."""
    qx, qy, qz = abs(x) - hx, abs(y) - hy, abs(z) - hz
    ox, oy, oz = max(qx, 0.0), max(qy, 0.0), max(qz, 0.0)
    outside = np.sqrt(ox * ox + oy * oy + oz * oz)
    sx, sy, sz = _sign(x), _sign(y), _sign(z)
    if outside > 0.0:
        return outside, ox * sx / outside, oy * sy / outside, oz * sz / outside
    # inside: the nearest face is the one with the largest q
    if qx >= qy and qx >= qz:
        return qx, sx, 0.0, 0.0
    if qy >= qz:
        return qy, 0.0, sy, 0.0
    return qz, 0.0, 0.0, sz


@njit(cache=True)
def cylinder_sdf(radius, half_height, x, y, z):
    """Exact capped cylinder: ``d = (rho - r, |z| - h)``, ``min(max(d), 0) + |max(d, 0)|``."""
    rho = np.sqrt(x * x + y * y)
    ux, uy = (x / rho, y / rho) if rho > 0.0 else (1.0, 0.0)
    sz = _sign(z)
    dr, dz = rho - radius, abs(z) - half_height
    if dr > 0.0 and dz > 0.0:  # beyond the rim
        length = np.sqrt(dr * dr + dz * dz)
        return length, ux * dr / length, uy * dr / length, sz * dz / length
    if dr >= dz:  # side wall nearest (or outside the side)
        return dr, ux, uy, 0.0
    return dz, 0.0, 0.0, sz


@njit(cache=True)
def shape_sdf(kind, params, data, x, y, z):
    """Return ``(phi, nx, ny, nz)`` of shape ``kind`` at local point (x, y, z) [m]."""
    if kind == KIND_PLANE:
        return z, 0.0, 0.0, 1.0
    if kind == KIND_SPHERE:
        nx, ny, nz = _unit_or_z(x, y, z)
        return np.sqrt(x * x + y * y + z * z) - params[0], nx, ny, nz
    if kind == KIND_BOX:
        return box_sdf(params[0], params[1], params[2], x, y, z)
    if kind == KIND_CYLINDER:
        return cylinder_sdf(params[0], params[1], x, y, z)
    if kind == KIND_CAPSULE:
        dz = z - min(max(z, -params[1]), params[1])
        nx, ny, nz = _unit_or_z(x, y, dz)
        return np.sqrt(x * x + y * y + dz * dz) - params[0], nx, ny, nz
    if kind == KIND_TORUS:
        rho = np.sqrt(x * x + y * y)
        ux, uy = (x / rho, y / rho) if rho > 0.0 else (1.0, 0.0)
        qr, qz = rho - params[0], z
        length = np.sqrt(qr * qr + qz * qz)
        if length == 0.0:
            return -params[1], 0.0, 0.0, 1.0
        return length - params[1], ux * qr / length, uy * qr / length, qz / length
    if kind == KIND_DEFORMING:
        return FAR, 0.0, 0.0, 1.0
    return field_sdf(params, data, x, y, z)


@njit(cache=True, inline="always")
def shape_distance(kind, params, data, x, y, z):
    """Return phi of shape ``kind`` at local point (x, y, z) [m], without the normal.

    The plane and the sphere are inlined; the other shapes go through ``shape_sdf`` compiled on its own, so that
    a kernel's per-particle loop, which asks this of every collider, stays small (the explicit step's contact
    took 1.9x as long with every shape inlined).
    """
    if kind == KIND_PLANE:
        return z
    if kind == KIND_SPHERE:
        return np.sqrt(x * x + y * y + z * z) - params[0]
    return _shape_phi(kind, params, data, x, y, z)


@njit(cache=True)
def _shape_phi(kind, params, data, x, y, z):
    return shape_sdf(kind, params, data, x, y, z)[0]


@njit(cache=True)
def field_sdf(params, data, x, y, z):
    """Trilinear interpolation of a sampled distance field, with its analytic gradient as normal.

    Outside the sampled box the distance to the box plus the field's guaranteed margin is returned,
    a lower bound of the true distance (safe for sphere tracing).
    """
    offset = int(params[0])
    nx, ny, nz = int(params[1]), int(params[2]), int(params[3])
    ox, oy, oz, h = params[4], params[5], params[6], params[7]
    gx, gy, gz = (x - ox) / h, (y - oy) / h, (z - oz) / h
    cx = min(max(gx, 0.0), nx - 1.0)
    cy = min(max(gy, 0.0), ny - 1.0)
    cz = min(max(gz, 0.0), nz - 1.0)
    ex, ey, ez = (gx - cx) * h, (gy - cy) * h, (gz - cz) * h
    away = np.sqrt(ex * ex + ey * ey + ez * ez)
    if away > 0.0:
        return away + params[9], ex / away, ey / away, ez / away
    i, j, k = min(int(cx), nx - 2), min(int(cy), ny - 2), min(int(cz), nz - 2)
    fx, fy, fz = cx - i, cy - j, cz - k
    phi = 0.0
    dx = 0.0
    dy = 0.0
    dz = 0.0
    for corner in range(8):
        a, b, c = corner & 1, (corner >> 1) & 1, (corner >> 2) & 1
        value = data[offset + (i + a) + nx * ((j + b) + ny * (k + c))]
        wx = fx if a else 1.0 - fx
        wy = fy if b else 1.0 - fy
        wz = fz if c else 1.0 - fz
        phi += wx * wy * wz * value
        dx += (1.0 if a else -1.0) * wy * wz * value
        dy += (1.0 if b else -1.0) * wx * wz * value
        dz += (1.0 if c else -1.0) * wx * wy * value
    nx_, ny_, nz_ = _unit_or_z(dx, dy, dz)
    return phi, nx_, ny_, nz_
