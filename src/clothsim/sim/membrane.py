"""Continuum membrane: anisotropic Saint Venant-Kirchhoff triangles on Green strain.

Each rest triangle is laid flat in its material frame (first axis the warp, ``clothsim.geometry.
material_frame``); ``dm_inv`` is the inverse of its rest edge matrix. With ``F = [x1 - x0, x2 - x0] dm_inv``
(3 x 2) the Green strain is ``G = (F^T F - I) / 2`` and, in Voigt form on ``e = (G11, G22, 2 G12)``,
the energy of a triangle of rest area A is ``A e^T C e / 2`` with the membrane matrix C [N/m]
(``clothsim.sim.material.Material.membrane_matrix``). It is invariant under rigid motions, zero at
rest, and its forces sum to zero with zero torque. Volino et al. 2009, "A simple approach to nonlinear
tensile stiffness for accurate cloth simulation", ACM TOG 28(4).

The kernels work on scalars so that compiled callers allocate nothing.
"""

from numba import njit


@njit(cache=True, inline="always")
def deformation_gradient(x, a, b, c, dm_inv):
    """Return the columns ``(f0, f1)`` of F = [x_b - x_a, x_c - x_a] dm_inv as six scalars."""
    e1x, e1y, e1z = x[b, 0] - x[a, 0], x[b, 1] - x[a, 1], x[b, 2] - x[a, 2]
    e2x, e2y, e2z = x[c, 0] - x[a, 0], x[c, 1] - x[a, 1], x[c, 2] - x[a, 2]
    d00, d01, d10, d11 = dm_inv[0, 0], dm_inv[0, 1], dm_inv[1, 0], dm_inv[1, 1]
    return (
        e1x * d00 + e2x * d10, e1y * d00 + e2y * d10, e1z * d00 + e2z * d10,
        e1x * d01 + e2x * d11, e1y * d01 + e2y * d11, e1z * d01 + e2z * d11,
    )  # fmt: skip


@njit(cache=True, inline="always")
def green_strain(f0x, f0y, f0z, f1x, f1y, f1z):
    """Return ``e = (G11, G22, 2 G12)``, the Voigt Green strain [-]."""
    return (
        0.5 * (f0x * f0x + f0y * f0y + f0z * f0z - 1.0),
        0.5 * (f1x * f1x + f1y * f1y + f1z * f1z - 1.0),
        f0x * f1x + f0y * f1y + f0z * f1z,
    )


@njit(cache=True, inline="always")
def strain_gradient_row(f0x, f0y, f0z, f1x, f1y, f1z, d0, d1):
    """Return d e / d x_j for a corner whose ``dm_inv`` row is ``(d0, d1)``: three 3-vectors, nine scalars.

    ``dG11/dx_j = d0 f0``, ``dG22/dx_j = d1 f1``, ``d(2 G12)/dx_j = d0 f1 + d1 f0``; corner 0 has row
    ``-(row 1 + row 2)``.
    """
    return (
        d0 * f0x, d0 * f0y, d0 * f0z,
        d1 * f1x, d1 * f1y, d1 * f1z,
        d0 * f1x + d1 * f0x, d0 * f1y + d1 * f0y, d0 * f1z + d1 * f0z,
    )  # fmt: skip


@njit(cache=True, inline="always")
def membrane_stress(e0, e1, e2, membrane_matrix):
    """Return the Voigt second Piola-Kirchhoff stress ``s = C e`` [N/m]."""
    c = membrane_matrix
    return (
        c[0, 0] * e0 + c[0, 1] * e1 + c[0, 2] * e2,
        c[1, 0] * e0 + c[1, 1] * e1 + c[1, 2] * e2,
        c[2, 0] * e0 + c[2, 1] * e1 + c[2, 2] * e2,
    )
