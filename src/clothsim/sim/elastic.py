"""Elastic forces and energy of a Model: springs, membrane triangles and bending hinges.

Forces are gathered per particle over its CSR rows (springs, triangles, hinges), recomputing each
element's force at that corner, so that parallel kernels need neither atomics nor scratch arrays.
"""

import numpy as np
from numba import njit, prange

from clothsim.sim.bending import bend_vector
from clothsim.sim.membrane import deformation_gradient, green_strain, membrane_stress
from clothsim.sim.model import Model
from clothsim.sim.springs import spring_force


@njit(cache=True, inline="always")
def corner_row(dm_inv, corner):
    """Return the row ``(d0, d1)`` of d F / d x_corner: a row of ``dm_inv`` for corners 1, 2; minus their sum for 0."""
    if corner == 1:
        return dm_inv[0, 0], dm_inv[0, 1]
    if corner == 2:
        return dm_inv[1, 0], dm_inv[1, 1]
    return -(dm_inv[0, 0] + dm_inv[1, 0]), -(dm_inv[0, 1] + dm_inv[1, 1])


@njit(cache=True, inline="always")
def continuum_force(
    p, x, triangles, vertex_triangle_offset, vertex_triangle, membrane_dm_inv, membrane_area, membrane_matrix,
    bend_element, bend_weight, bend_stiffness, vertex_bend_offset, vertex_bend,
):  # fmt: skip
    """Return the membrane and bending force on particle p [N]: ``-dE/dx_p``."""
    fx = 0.0
    fy = 0.0
    fz = 0.0
    # membrane: f_corner = -A P (d0, d1) with the first Piola-Kirchhoff stress P = F S
    if membrane_area.shape[0]:
        for entry in range(vertex_triangle_offset[p], vertex_triangle_offset[p + 1]):
            t = vertex_triangle[entry]
            a, b, c = triangles[t, 0], triangles[t, 1], triangles[t, 2]
            corner = 0 if p == a else (1 if p == b else 2)
            f0x, f0y, f0z, f1x, f1y, f1z = deformation_gradient(x, a, b, c, membrane_dm_inv[t])
            e0, e1, e2 = green_strain(f0x, f0y, f0z, f1x, f1y, f1z)
            s11, s22, s12 = membrane_stress(e0, e1, e2, membrane_matrix)
            d0, d1 = corner_row(membrane_dm_inv[t], corner)
            area = membrane_area[t]
            # P[:, 0] = f0 s11 + f1 s12, P[:, 1] = f0 s12 + f1 s22
            g0 = s11 * d0 + s12 * d1
            g1 = s12 * d0 + s22 * d1
            fx -= area * (f0x * g0 + f1x * g1)
            fy -= area * (f0y * g0 + f1y * g1)
            fz -= area * (f0z * g0 + f1z * g1)
    # bending: f_corner = -k K_corner sum_i K_i x_i
    for entry in range(vertex_bend_offset[p], vertex_bend_offset[p + 1]):
        h = vertex_bend[entry]
        cx, cy, cz = bend_vector(x, bend_element[h], bend_weight[h])
        for corner in range(4):
            if bend_element[h, corner] == p:
                scale = bend_stiffness[h] * bend_weight[h, corner]
                fx -= scale * cx
                fy -= scale * cy
                fz -= scale * cz
    return fx, fy, fz


@njit(cache=True, parallel=True)
def _elastic_force_kernel(
    x, f_out, neighbour_offset, neighbour, neighbour_rest_length, neighbour_stiffness,
    triangles, vertex_triangle_offset, vertex_triangle, membrane_dm_inv, membrane_area, membrane_matrix,
    bend_element, bend_weight, bend_stiffness, vertex_bend_offset, vertex_bend,
):  # fmt: skip
    for p in prange(x.shape[0]):
        fx, fy, fz = spring_force(p, x, neighbour_offset, neighbour, neighbour_rest_length, neighbour_stiffness)
        gx, gy, gz = continuum_force(
            p, x, triangles, vertex_triangle_offset, vertex_triangle, membrane_dm_inv, membrane_area,
            membrane_matrix, bend_element, bend_weight, bend_stiffness, vertex_bend_offset, vertex_bend,
        )  # fmt: skip
        f_out[p, 0] = fx + gx
        f_out[p, 1] = fy + gy
        f_out[p, 2] = fz + gz


def elastic_forces(model: Model, x: np.ndarray, f_out: np.ndarray | None = None) -> np.ndarray:
    """Return the elastic force on every particle [N], shape (N, 3): springs, membrane and bending."""
    f = np.empty_like(x) if f_out is None else f_out
    _elastic_force_kernel(
        x, f, model.neighbour_offset, model.neighbour, model.neighbour_rest_length, model.neighbour_stiffness,
        model.triangles, model.vertex_triangle_offset, model.vertex_triangle,
        model.membrane_dm_inv, model.membrane_area, model.membrane_matrix,
        model.bend_element, model.bend_weight, model.bend_stiffness, model.vertex_bend_offset, model.vertex_bend,
    )  # fmt: skip
    return f


@njit(cache=True)
def _elastic_energy_kernel(
    x, springs, rest_length, stiffness, triangles, membrane_dm_inv, membrane_area, membrane_matrix,
    bend_element, bend_weight, bend_stiffness,
):  # fmt: skip
    energy = 0.0
    for s in range(springs.shape[0]):
        p, q = springs[s, 0], springs[s, 1]
        dx, dy, dz = x[q, 0] - x[p, 0], x[q, 1] - x[p, 1], x[q, 2] - x[p, 2]
        stretch = np.sqrt(dx * dx + dy * dy + dz * dz) - rest_length[s]
        energy += 0.5 * stiffness[s] * stretch * stretch
    for t in range(membrane_area.shape[0]):
        f0x, f0y, f0z, f1x, f1y, f1z = deformation_gradient(
            x, triangles[t, 0], triangles[t, 1], triangles[t, 2], membrane_dm_inv[t]
        )
        e0, e1, e2 = green_strain(f0x, f0y, f0z, f1x, f1y, f1z)
        s0, s1, s2 = membrane_stress(e0, e1, e2, membrane_matrix)
        energy += 0.5 * membrane_area[t] * (e0 * s0 + e1 * s1 + e2 * s2)
    for h in range(bend_element.shape[0]):
        cx, cy, cz = bend_vector(x, bend_element[h], bend_weight[h])
        energy += 0.5 * bend_stiffness[h] * (cx * cx + cy * cy + cz * cz)
    return energy


def elastic_energy(model: Model, x: np.ndarray) -> float:
    """Return the elastic energy of positions ``x`` [J]: springs, membrane and bending."""
    return float(
        _elastic_energy_kernel(
            x,
            model.springs,
            model.rest_length,
            model.stiffness,
            model.triangles,
            model.membrane_dm_inv,
            model.membrane_area,
            model.membrane_matrix,
            model.bend_element,
            model.bend_weight,
            model.bend_stiffness,
        )  # fmt: skip
    )
