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

Backward Euler (``implicit_euler``) also sees each stitch inside its solve, as a one-sided spring of
``Model.stitch_stiffness`` whose rest length is the allowed gap (``stitch_energy``, ``add_stitch_forces``,
``add_stitch_hessian``). Without it a seam is open while the solve runs: a tight band relaxes in one step by opening
at its seams, and the pressure with which it grips a body, and so its friction, is lost (a tube sewn around a
cylinder it squeezed by 5 % slid down it at 1 m/s, where the same tube made as one mesh stays). The pull then
closes what the spring leaves open. VBD and XPBD hold that tube without it
(``tests/validation/test_seam_grip.py``).
"""

import numpy as np
from numba import njit

from clothsim.sim.contacts import project_out


@njit(cache=True, inline="always")
def allowed_gap(gap, sewing, t):
    """The largest distance [m] a stitch of rest distance ``gap`` and sewing time ``sewing`` allows at time t."""
    return gap * max(0.0, 1.0 - t / sewing) if sewing > 0.0 else 0.0


@njit(cache=True)
def stitch_energy(x, pairs, gap, sewing, t, stiffness):
    """The stitches' spring energy ``sum k (L - allowed)^2 / 2`` over the pairs farther apart than allowed [J]."""
    energy = 0.0
    for s in range(pairs.shape[0]):
        a, b = pairs[s, 0], pairs[s, 1]
        length = np.sqrt((x[b, 0] - x[a, 0]) ** 2 + (x[b, 1] - x[a, 1]) ** 2 + (x[b, 2] - x[a, 2]) ** 2)
        stretch = length - allowed_gap(gap[s], sewing[s], t)
        if stretch > 0.0:
            energy += 0.5 * stiffness * stretch * stretch
    return energy


@njit(cache=True)
def add_stitch_forces(x, pairs, gap, sewing, t, stiffness, force):
    """Add the stitches' spring forces [N] to ``force``, shape (N, 3)."""
    for s in range(pairs.shape[0]):
        a, b = pairs[s, 0], pairs[s, 1]
        dx, dy, dz = x[b, 0] - x[a, 0], x[b, 1] - x[a, 1], x[b, 2] - x[a, 2]
        length = np.sqrt(dx * dx + dy * dy + dz * dz)
        stretch = length - allowed_gap(gap[s], sewing[s], t)
        if stretch <= 0.0 or length == 0.0:
            continue
        scale = stiffness * stretch / length
        force[a, 0] += scale * dx
        force[a, 1] += scale * dy
        force[a, 2] += scale * dz
        force[b, 0] -= scale * dx
        force[b, 1] -= scale * dy
        force[b, 2] -= scale * dz


@njit(cache=True)
def add_stitch_hessian(x, pairs, gap, sewing, t, stiffness, slot, values):
    """Add the stitches' spring Hessian ``k (n n^T + (1 - allowed / L) (I - n n^T))`` [N/m] to the blocks at
    ``slot`` (aa, ab, ba, bb per stitch, ``clothsim.sim.hessian.BlockPattern.stitch_slot``); nothing while a stitch
    is slack."""
    for s in range(pairs.shape[0]):
        a, b = pairs[s, 0], pairs[s, 1]
        d = (x[b, 0] - x[a, 0], x[b, 1] - x[a, 1], x[b, 2] - x[a, 2])
        length = np.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
        allowed = allowed_gap(gap[s], sewing[s], t)
        if allowed > 0.0 and length <= allowed:
            continue
        transverse = 1.0 - allowed / length if length > 0.0 else 1.0
        for i in range(3):
            for j in range(3):
                nn = d[i] * d[j] / (length * length) if length > 0.0 else 0.0
                block = stiffness * (nn + transverse * ((1.0 if i == j else 0.0) - nn))
                values[slot[s, 0], i, j] += block
                values[slot[s, 1], i, j] -= block
                values[slot[s, 2], i, j] -= block
                values[slot[s, 3], i, j] += block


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
        allowed = allowed_gap(gap[s], sewing[s], t)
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
