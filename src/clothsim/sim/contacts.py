"""Contact with colliders: projection onto the surface plus thickness, and a Coulomb velocity response."""

from numba import njit

from clothsim.geometry.colliders import collider_sdf


@njit(cache=True, inline="always")
def project_out(px, py, pz, collider_kind, collider_params, collider_thickness):
    """Move a point [m] to ``phi >= thickness`` of every collider in turn (scene order)."""
    for c in range(collider_kind.shape[0]):
        phi, nx, ny, nz = collider_sdf(collider_kind[c], collider_params[c], px, py, pz)
        depth = collider_thickness[c] - phi
        if depth > 0.0:
            px += depth * nx
            py += depth * ny
            pz += depth * nz
    return px, py, pz


@njit(cache=True, inline="always")
def resolve_contact(px, py, pz, vx, vy, vz, dt, collider_kind, collider_params, collider_thickness, collider_friction):
    """Project a point out of every collider and apply the contact impulse to its velocity.

    ``(px, py, pz)`` is the position predicted with velocity ``v`` over the step ``dt`` [s]. The
    velocity component into the collider, ``v_n = dot(v, n) < 0``, is removed; friction then removes
    up to ``mu |v_n|`` of the tangential velocity (Coulomb: tangential impulse at most mu times the
    normal impulse), stopping it entirely inside the friction cone. The tangential change is applied
    to this step's displacement too, so that a particle held by static friction does not creep.
    Colliders are static here.

    Returns:
        ``(px, py, pz, vx, vy, vz)``: position [m] and velocity [m/s] after contact.
    """
    for c in range(collider_kind.shape[0]):
        phi, nx, ny, nz = collider_sdf(collider_kind[c], collider_params[c], px, py, pz)
        depth = collider_thickness[c] - phi
        if depth <= 0.0:
            continue
        px += depth * nx
        py += depth * ny
        pz += depth * nz
        normal_speed = vx * nx + vy * ny + vz * nz
        if normal_speed >= 0.0:
            continue
        # normal impulse
        vx -= normal_speed * nx
        vy -= normal_speed * ny
        vz -= normal_speed * nz
        # Coulomb friction
        tangential_speed = (vx * vx + vy * vy + vz * vz) ** 0.5
        slowdown = -collider_friction[c] * normal_speed
        removed = 1.0 if tangential_speed <= slowdown else slowdown / tangential_speed
        px -= dt * removed * vx
        py -= dt * removed * vy
        pz -= dt * removed * vz
        vx -= removed * vx
        vy -= removed * vy
        vz -= removed * vz
    return px, py, pz, vx, vy, vz
