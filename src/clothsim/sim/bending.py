"""Discrete bending: quadratic energies ``E = k |sum_i K_i x_i|^2 / 2`` on small stencils of particles.

Each bending element is up to four particles with weights K that sum to zero and annihilate the flat
rest layout, so that a flat cloth and every rigid motion of it store nothing; the energy is quadratic
in x with the constant Hessian ``k K K^T (x) I3``: linear forces, exact momentum conservation, and a
constant matrix for implicit solvers. Cloth is woven flat, so bending's rest state is flat whatever
the rest shape of the mesh. Two families:

Fibres, on grids (i along the warp, j along the weft): the yarns of a woven cloth. Three particles
in a row (weights 1, -2, 1) bend like the heavy elastica's beam, ``|x_{i-1} - 2 x_i + x_{i+1}| = h^2 kappa``
for a fibre bent to curvature kappa, with ``k = B_warp A_i / hx^4`` (A_i the particle's lumped area);
likewise along columns with B_weft; and each cell's twist ``x_{i,j} - x_{i+1,j} - x_{i,j+1} + x_{i+1,j+1}
= hx hy kappa_12`` with ``k = 4 B_twist / (hx hy)``. Together: the orthotropic plate with no bending
Poisson coupling, ``E = 1/2 int B_warp k11^2 + B_weft k22^2 + 4 B_twist k12^2 dA``, whose strip along
a direction at 45 degrees has rigidity ``(B_warp + B_weft) / 4 + B_twist``, set equal to the measured
B_diagonal. A grid cantilever then is the finite-difference elastica and converges at second order.

Hinges, on any mesh. Every interior edge (v0, v1) with opposite corners v2 and v3 is a hinge. Its energy is
``E = k |sum_i K_i x_i|^2 / 2`` where the weights K annihilate every affine function of the flat rest
hinge (so a flat cloth, and any rigid motion of it, stores nothing) and ``k = B / (A0 + A1)``
with the hinge's triangle areas A0, A1 and bending rigidity B [N*m]. On equilateral meshes a
cylinder of curvature kappa stores ``B kappa^2 / 2`` per unit area in the limit (1 % at 65 rows,
first order); on other triangulations the weight is only approximate: the ring triangulation of
``build_disc`` stores up to 14 % more and the per-hinge anisotropy B(phi) is rough there
(tests/sim/test_bending.py measures both). Hinges give self-consistent drapes (Cusick: converged
under refinement); quantitative bending belongs on grids, whose fibres are exact.
Bergou, Wardetzky, Harmon, Zorin, Grinspun 2006, "A quadratic bending model for inextensible
surfaces" (SGP), and Wardetzky et al. 2007, "Discrete quadratic curvature energies".

The energy is quadratic in x with a constant Hessian ``k K K^T`` (x) I3: linear forces, exact
momentum conservation, and a constant matrix for implicit solvers. Cloth is woven flat, so the rest
state of bending is flat whatever the rest shape of the mesh.

Anisotropy: each hinge takes the rigidity of the direction it bends, ``B(phi)`` with phi the angle
between the warp and the in-plane normal of the edge (``Material.bending_rigidity``).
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


def fibre_elements(
    grid_resolution: tuple[int, int], x_rest: Vec3Array, area: FloatArray, bend: tuple[float, float, float]
) -> tuple[IndexArray, FloatArray, FloatArray]:
    """Return the fibre and twist elements of a grid: ``(element (S, 4), weight (S, 4), stiffness (S,))``.

    Three-particle elements repeat their centre particle in the fourth column with weight 0.

    Args:
        grid_resolution: ``(nx, ny)``; particle ``i + nx*j``.
        x_rest: Rest positions [m], shape (nx*ny, 3).
        area: Lumped rest area of each particle [m^2], shape (nx*ny,).
        bend: Bending rigidity (warp, diagonal, weft) [N*m].

    Raises:
        ValueError: If the diagonal rigidity is below ``(warp + weft) / 4`` (a negative twist rigidity).
    """
    warp, diagonal, weft = bend
    twist = diagonal - (warp + weft) / 4.0
    if twist < -1e-12 * max(bend):
        raise ValueError(f"bend {bend} [N*m]: the diagonal rigidity must be at least (warp + weft) / 4 on a grid")
    nx, ny = grid_resolution
    index = np.arange(nx * ny).reshape(ny, nx)
    elements, weights, stiffness = [], [], []
    # fibres: warp along rows, weft along columns
    for rigidity, previous, centre, following in (
        (warp, index[:, :-2], index[:, 1:-1], index[:, 2:]),
        (weft, index[:-2, :], index[1:-1, :], index[2:, :]),
    ):
        previous, centre, following = previous.ravel(), centre.ravel(), following.ravel()
        spacing = 0.5 * (np.linalg.norm(x_rest[following] - x_rest[centre], axis=1)
                         + np.linalg.norm(x_rest[centre] - x_rest[previous], axis=1))  # fmt: skip
        elements.append(np.stack([previous, centre, following, centre], axis=1))
        weights.append(np.tile([1.0, -2.0, 1.0, 0.0], (len(centre), 1)))
        stiffness.append(rigidity * area[centre] / spacing**4)
    # twist: the mixed difference of each cell
    a, b, c, d = index[:-1, :-1].ravel(), index[:-1, 1:].ravel(), index[1:, :-1].ravel(), index[1:, 1:].ravel()
    hx = np.linalg.norm(x_rest[b] - x_rest[a], axis=1)
    hy = np.linalg.norm(x_rest[c] - x_rest[a], axis=1)
    elements.append(np.stack([a, b, c, d], axis=1))
    weights.append(np.tile([1.0, -1.0, -1.0, 1.0], (len(a), 1)))
    stiffness.append(np.full(len(a), 4.0 * max(twist, 0.0)) / (hx * hy))
    return np.concatenate(elements).astype(np.int32), np.concatenate(weights), np.concatenate(stiffness)


@njit(cache=True, inline="always")
def bend_vector(x, element, weight):
    """Return ``sum_i K_i x_i`` of one bending element [m]: zero when flat, |e| theta for a hinge folded by theta."""
    cx = 0.0
    cy = 0.0
    cz = 0.0
    for corner in range(4):
        p = element[corner]
        cx += weight[corner] * x[p, 0]
        cy += weight[corner] * x[p, 1]
        cz += weight[corner] * x[p, 2]
    return cx, cy, cz
