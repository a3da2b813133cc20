"""Discrete bending: the quadratic isometric bending energy on the hinges of a triangle mesh.

Every interior edge (v0, v1) with opposite corners v2 and v3 is a hinge. Its energy is
``E = k |sum_i K_i x_i|^2 / 2`` where the weights K annihilate every affine function of the flat rest
hinge (so a flat cloth, and any rigid motion of it, stores nothing) and ``k = B / (A0 + A1)``
with the hinge's triangle areas A0, A1 and bending rigidity B [N*m]. For a surface bent
isometrically with curvature kappa the sum over hinges converges to ``B kappa^2 / 2`` per unit area
as the mesh is refined (checked on right-triangle grids and equilateral meshes, along both axes:
tests/sim/test_bending.py; the paper's weight 3/(A0 + A1) belongs to its own scaling of K). Bergou, Wardetzky, Harmon, Zorin, Grinspun 2006, "A quadratic bending model
for inextensible surfaces" (SGP), and Wardetzky et al. 2007, "Discrete quadratic curvature energies".

The energy is quadratic in x with a constant Hessian ``k K K^T`` (x) I3: linear forces, exact
momentum conservation, and a constant matrix for implicit solvers. Cloth is woven flat, so the rest
state of bending is flat whatever the rest shape of the mesh.

Anisotropy: each hinge takes the rigidity of the direction it bends, ``B(phi)`` with phi the angle
between the warp and the in-plane normal of the edge (``Material.bending_rigidity``). On a regular
grid only the edges across the warp bend when a warp strip bends, so B_warp and B_weft are exact there.
"""

import numpy as np
from numba import njit

from clothsim.core.types import FloatArray, IndexArray, Vec3Array


def hinge_weights(x_rest: Vec3Array, quads: IndexArray) -> tuple[FloatArray, FloatArray]:
    """Return ``(K (Q, 4), area (Q,))``: the hinge weights and the summed area of its two triangles [m^2].

    The hinge is unfolded flat about its edge: v2 at height h0 on one side, v3 at h1 on the other.
    ``K2 = -|e|^2 / (2 A0)``, ``K3 = -|e|^2 / (2 A1)`` and K0, K1 follow from
    ``sum K_i = 0`` and ``sum K_i p_i = 0`` for the flat positions p.
    """
    x0, x1, x2, x3 = (x_rest[quads[:, corner]] for corner in range(4))
    edge = x1 - x0
    length_squared = np.einsum("ij,ij->i", edge, edge)
    along2 = np.einsum("ij,ij->i", x2 - x0, edge) / length_squared  # position along the edge, in edge lengths
    along3 = np.einsum("ij,ij->i", x3 - x0, edge) / length_squared
    area0 = 0.5 * np.linalg.norm(np.cross(edge, x2 - x0), axis=1)
    area1 = 0.5 * np.linalg.norm(np.cross(edge, x3 - x0), axis=1)
    k2 = -length_squared / (2.0 * area0)
    k3 = -length_squared / (2.0 * area1)
    # along the edge: K1 |e| + K2 a2 |e| + K3 a3 |e| = 0; and sum K = 0
    k1 = -(k2 * along2 + k3 * along3)
    k0 = -(k1 + k2 + k3)
    return np.stack([k0, k1, k2, k3], axis=1), area0 + area1


def hinge_angle_to_warp(x_rest: Vec3Array, quads: IndexArray, warp: Vec3Array) -> FloatArray:
    """Return the angle [rad] in [0, pi/2] between the warp and each hinge's in-plane edge normal.

    Args:
        x_rest: Rest positions [m], shape (N, 3).
        quads: Hinges (v0, v1, v2, v3), shape (Q, 4).
        warp: Unit warp direction at each hinge, in the rest configuration, shape (Q, 3).
    """
    edge = x_rest[quads[:, 1]] - x_rest[quads[:, 0]]
    cos_edge = np.abs(np.einsum("ij,ij->i", edge, warp)) / np.linalg.norm(edge, axis=1)
    return np.arcsin(np.clip(cos_edge, 0.0, 1.0))  # the normal is 90 degrees from the edge


@njit(cache=True, inline="always")
def hinge_vector(x, quad, weight):
    """Return ``sum_i K_i x_i`` of one hinge [m]: zero when flat, ``|e| theta`` for a small fold theta."""
    cx = 0.0
    cy = 0.0
    cz = 0.0
    for corner in range(4):
        p = quad[corner]
        cx += weight[corner] * x[p, 0]
        cy += weight[corner] * x[p, 1]
        cz += weight[corner] * x[p, 2]
    return cx, cy, cz
