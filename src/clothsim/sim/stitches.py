"""Stitches: pairs of particles pulled together and then held at zero distance (``[[cloth.stitches]]``).

After every solver's step, before the contacts (``clothsim.sim.collision``, so that they see the stitched cloth),
each pair farther apart than its allowed gap is brought to it along the line between its particles, each moved in
proportion to its inverse mass, so linear momentum is kept; a dynamic solver's velocities change by ``dx / dt``.
The allowed gap shrinks linearly from the pair's rest distance to zero over its sewing time (at once when that is
0), then stays zero. A pulled particle is then put back on the colliders' side (the pull moves a pair to a point
between them, which lies inside a convex collider when both rest on it: a seam across a hip). One Gauss-Seidel
sweep per step, in order: a particle in several stitches is settled over a few steps. Self-collision takes stitched
particles for one vertex (``Model.vertex_class``): the triangles around a closed stitch meet there as a mesh's
triangles meet at a shared vertex.
"""

import numpy as np
from numba import njit

from clothsim.sim.contacts import project_out


@njit(cache=True)
def pull_stitches(x, v, inv_mass, pairs, gap, sewing, t, dt, dynamic, kind, params, data, pose, thickness):
    """Bring each stitch's particles within its allowed gap at time ``t`` [s] (module docstring), then out of the
    colliders (``kind`` .. ``thickness`` as ``Model.collider_*``, ``pose`` at t), in place; return how many pairs
    were pulled."""
    pulled = 0
    for s in range(pairs.shape[0]):
        a, b = pairs[s, 0], pairs[s, 1]
        wa, wb = inv_mass[a], inv_mass[b]
        if wa + wb == 0.0:
            continue
        allowed = gap[s] * max(0.0, 1.0 - t / sewing[s]) if sewing[s] > 0.0 else 0.0
        dx, dy, dz = x[b, 0] - x[a, 0], x[b, 1] - x[a, 1], x[b, 2] - x[a, 2]
        length = np.sqrt(dx * dx + dy * dy + dz * dz)
        if length <= allowed:
            continue
        share = (length - allowed) / (length * (wa + wb))
        for p, w in ((a, wa * share), (b, -wb * share)):
            if w == 0.0:
                continue
            px, py, pz = project_out(x[p, 0] + w * dx, x[p, 1] + w * dy, x[p, 2] + w * dz, kind, params, data, pose,
                                     thickness)  # fmt: skip
            if dynamic:
                v[p, 0] += (px - x[p, 0]) / dt
                v[p, 1] += (py - x[p, 1]) / dt
                v[p, 2] += (pz - x[p, 2]) / dt
            x[p, 0], x[p, 1], x[p, 2] = px, py, pz
        pulled += 1
    return pulled
