"""The elastic Hessian as a 3 x 3 block sparse matrix (BSR), assembled without allocation.

The block pattern (one block per pair of particles that share an element, and every diagonal block)
is built once per Model; each element knows the slots of its blocks. Assembly runs colour group by
colour group (elements of one colour share no particle, hence write disjoint block rows) in one
thread: a parallel region per colour cost more than the work on cloths of a few thousand particles.

Every contribution is positive semi-definite, so that Newton directions descend and conjugate
gradients apply: springs ``k (n n^T + max(0, 1 - L0/L) (I - n n^T))``; membrane triangles the
Gauss-Newton term ``A J^T C J`` plus the geometric term ``A (D S+ D^T) (x) I`` with the tensile part
S+ of the stress (Teran et al. 2005, "Robust quasistatic finite elements and flesh simulation");
bending hinges the exact, constant ``k K K^T (x) I``.
"""

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from numba import njit

from clothsim.sim.elastic import corner_row
from clothsim.sim.membrane import deformation_gradient, green_strain, membrane_stress, strain_gradient_row
from clothsim.sim.model import Model


@dataclass(frozen=True)
class BlockPattern:
    """Where each element's 3 x 3 blocks live in the block CSR matrix.

    Attributes:
        row_offset: Block row starts, shape (particle_count + 1,), int64.
        column: Block column of each stored block, shape (block_count,), int32.
        diagonal: Slot of each particle's diagonal block, shape (particle_count,), int64.
        spring_slot: Slots of the blocks (pp, pq, qp, qq) of each spring, shape (spring_count, 4).
        triangle_slot: Slots of block (a, b) at ``3 a + b`` of each membrane triangle, shape (T, 9).
        bend_slot: Slots of block (a, b) at ``4 a + b`` of each hinge, shape (bend_count, 16).
        stitch_slot: Slots of the blocks (aa, ab, ba, bb) of each stitch, shape (stitch_count, 4)
            (``clothsim.sim.stitches.add_stitch_hessian``).
        triangle_scratch: Strain gradients of each membrane triangle during assembly, shape (T, 3, 3, 3).
        triangle_rows: Rows of d F / d x of each membrane triangle during assembly, shape (T, 3, 2).
    """

    row_offset: np.ndarray
    column: np.ndarray
    diagonal: np.ndarray
    spring_slot: np.ndarray
    triangle_slot: np.ndarray
    bend_slot: np.ndarray
    stitch_slot: np.ndarray
    triangle_scratch: np.ndarray
    triangle_rows: np.ndarray

    @property
    def block_count(self) -> int:
        return len(self.column)


def block_pattern(model: Model) -> BlockPattern:
    """Return the block sparsity pattern of ``model``'s elastic Hessian."""
    count = model.particle_count
    element_sets = [
        model.springs.reshape(-1, 2),
        model.triangles if model.continuum else np.zeros((0, 3), np.int32),
        model.bend_element.reshape(-1, 4),
        model.stitches.reshape(-1, 2),
    ]
    keys = [np.arange(count, dtype=np.int64) * (count + 1)]
    for elements in element_sets:
        e = elements.astype(np.int64)
        keys.append((e[:, :, None] * count + e[:, None, :]).ravel())
    unique = np.unique(np.concatenate(keys))
    rows, columns = np.divmod(unique, count)
    row_offset = np.zeros(count + 1, dtype=np.int64)
    np.cumsum(np.bincount(rows, minlength=count), out=row_offset[1:])

    def slots(elements: np.ndarray) -> np.ndarray:
        e = elements.astype(np.int64)
        corners = e.shape[1]
        return np.searchsorted(unique, (e[:, :, None] * count + e[:, None, :]).reshape(-1, corners * corners))

    spring_slots, triangle_slots, hinge_slots, stitch_slots = (slots(elements) for elements in element_sets)
    return BlockPattern(
        row_offset=row_offset,
        column=columns.astype(np.int32),
        diagonal=np.searchsorted(unique, np.arange(count, dtype=np.int64) * (count + 1)),
        spring_slot=spring_slots[:, [0, 1, 2, 3]],
        triangle_slot=triangle_slots,
        bend_slot=hinge_slots,
        stitch_slot=stitch_slots,
        triangle_scratch=np.zeros((len(model.membrane_area), 3, 3, 3)),
        triangle_rows=np.zeros((len(model.membrane_area), 3, 2)),
    )


def assemble(model: Model, pattern: BlockPattern, x: np.ndarray, values: np.ndarray) -> None:
    """Write the elastic Hessian at ``x`` [N/m] into ``values``, shape (block_count, 3, 3)."""
    _assemble_kernel(
        x, values, model.springs, model.rest_length, model.stiffness, model.spring_colours[0],
        model.spring_colours[1], pattern.spring_slot, model.triangles, model.membrane_dm_inv, model.membrane_area,
        model.membrane_matrix, model.triangle_colours[0], model.triangle_colours[1], pattern.triangle_slot,
        model.bend_weight, model.bend_stiffness, model.bend_colours[0], model.bend_colours[1], pattern.bend_slot,
        pattern.triangle_scratch, pattern.triangle_rows,
    )  # fmt: skip


def to_scipy(pattern: BlockPattern, values: np.ndarray) -> sp.bsr_matrix:
    """Return the assembled blocks as a SciPy BSR matrix, shape (3N, 3N)."""
    count = len(pattern.row_offset) - 1
    column = pattern.column.astype(np.int64)  # SciPy's kernels need one index dtype for indices and indptr
    return sp.bsr_matrix((values.copy(), column, pattern.row_offset), shape=(3 * count, 3 * count))


@njit(cache=True)
def _assemble_kernel(
    x, values, springs, rest_length, stiffness, spring_order, spring_offsets, spring_slot,
    triangles, dm_inv, area, membrane_matrix, triangle_order, triangle_offsets, triangle_slot,
    bend_weight, bend_stiffness, bend_order, bend_offsets, bend_slot, scratch, rows,
):  # fmt: skip
    values[:] = 0.0
    # springs
    for colour in range(spring_offsets.shape[0] - 1):
        for entry in range(spring_offsets[colour], spring_offsets[colour + 1]):
            s = spring_order[entry]
            p, q = springs[s, 0], springs[s, 1]
            length = np.sqrt((x[q, 0] - x[p, 0]) ** 2 + (x[q, 1] - x[p, 1]) ** 2 + (x[q, 2] - x[p, 2]) ** 2)
            if length == 0.0:
                continue
            transverse = max(0.0, 1.0 - rest_length[s] / length)
            for a in range(3):
                for b in range(3):
                    nn = (x[q, a] - x[p, a]) * (x[q, b] - x[p, b]) / (length * length)
                    block = stiffness[s] * (nn + transverse * ((1.0 if a == b else 0.0) - nn))
                    values[spring_slot[s, 0], a, b] += block
                    values[spring_slot[s, 1], a, b] -= block
                    values[spring_slot[s, 2], a, b] -= block
                    values[spring_slot[s, 3], a, b] += block
    # membrane triangles: Gauss-Newton plus the tensile geometric term
    for colour in range(triangle_offsets.shape[0] - 1):
        for entry in range(triangle_offsets[colour], triangle_offsets[colour + 1]):
            t = triangle_order[entry]
            f0x, f0y, f0z, f1x, f1y, f1z = deformation_gradient(
                x, triangles[t, 0], triangles[t, 1], triangles[t, 2], dm_inv[t]
            )
            e0, e1, e2 = green_strain(f0x, f0y, f0z, f1x, f1y, f1z)
            s11, s22, s12 = membrane_stress(e0, e1, e2, membrane_matrix)
            p11, p22, p12 = tensile_part(s11, s22, s12)
            # strain gradients per corner, component and axis, and the rows of d F / d x, in scratch
            for corner in range(3):
                d0, d1 = corner_row(dm_inv[t], corner)
                rows[t, corner, 0], rows[t, corner, 1] = d0, d1
                g0x, g0y, g0z, g1x, g1y, g1z, g2x, g2y, g2z = strain_gradient_row(f0x, f0y, f0z, f1x, f1y, f1z, d0, d1)
                scratch[t, corner, 0, 0], scratch[t, corner, 0, 1], scratch[t, corner, 0, 2] = g0x, g0y, g0z
                scratch[t, corner, 1, 0], scratch[t, corner, 1, 1], scratch[t, corner, 1, 2] = g1x, g1y, g1z
                scratch[t, corner, 2, 0], scratch[t, corner, 2, 1], scratch[t, corner, 2, 2] = g2x, g2y, g2z
            for i in range(3):
                for j in range(3):
                    slot = triangle_slot[t, 3 * i + j]
                    geometric = area[t] * (
                        p11 * rows[t, i, 0] * rows[t, j, 0] + p22 * rows[t, i, 1] * rows[t, j, 1]
                        + p12 * (rows[t, i, 0] * rows[t, j, 1] + rows[t, i, 1] * rows[t, j, 0])
                    )  # fmt: skip
                    for a in range(3):
                        values[slot, a, a] += geometric
                        for b in range(3):
                            total = 0.0
                            for k in range(3):
                                for n in range(3):
                                    total += membrane_matrix[k, n] * scratch[t, i, k, a] * scratch[t, j, n, b]
                            values[slot, a, b] += area[t] * total
    # bending elements: constant k K K^T (x) I
    for colour in range(bend_offsets.shape[0] - 1):
        for entry in range(bend_offsets[colour], bend_offsets[colour + 1]):
            h = bend_order[entry]
            for i in range(4):
                for j in range(4):
                    block = bend_stiffness[h] * bend_weight[h, i] * bend_weight[h, j]
                    slot = bend_slot[h, 4 * i + j]
                    for a in range(3):
                        values[slot, a, a] += block


@njit(cache=True, inline="always")
def tensile_part(s11, s22, s12):
    """Return the positive semi-definite part of the symmetric 2 x 2 stress [[s11, s12], [s12, s22]]."""
    mean = 0.5 * (s11 + s22)
    radius = np.sqrt(0.25 * (s11 - s22) ** 2 + s12 * s12)
    high, low = mean + radius, mean - radius
    if low >= 0.0:
        return s11, s22, s12
    if high <= 0.0:
        return 0.0, 0.0, 0.0
    # keep the eigenvector of the positive eigenvalue: high u u^T
    if radius == 0.0:
        return 0.0, 0.0, 0.0
    ux, uy = s12, high - s11
    if abs(ux) + abs(uy) < 1e-300:
        ux, uy = high - s22, s12
    norm = ux * ux + uy * uy
    return high * ux * ux / norm, high * uy * uy / norm, high * ux * uy / norm


@njit(cache=True, inline="always")
def block_multiply(row_offset, column, values, vector, out):
    """``out = A vector`` for the block CSR matrix A, both vectors of shape (N, 3)."""
    for i in range(row_offset.shape[0] - 1):
        ox = oy = oz = 0.0
        for slot in range(row_offset[i], row_offset[i + 1]):
            j = column[slot]
            vx, vy, vz = vector[j, 0], vector[j, 1], vector[j, 2]
            ox += values[slot, 0, 0] * vx + values[slot, 0, 1] * vy + values[slot, 0, 2] * vz
            oy += values[slot, 1, 0] * vx + values[slot, 1, 1] * vy + values[slot, 1, 2] * vz
            oz += values[slot, 2, 0] * vx + values[slot, 2, 1] * vy + values[slot, 2, 2] * vz
        out[i, 0], out[i, 1], out[i, 2] = ox, oy, oz
