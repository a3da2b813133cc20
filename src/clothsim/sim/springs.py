"""Spring forces, gathered per particle over its CSR row so that kernels need no atomics."""

import numpy as np
from numba import njit, uintp


# Compiled on its own (not inlined into the caller's IR) so that these flags stay on its instructions:
# "reassoc" lets LLVM vectorise the gather over a particle's springs (their sum is taken in another order,
# a rounding difference), "contract" fuses multiply-adds. NaN and infinity keep their IEEE meaning.
@njit(cache=True, fastmath={"reassoc", "contract"})
def spring_force(p, x, neighbour_offset, neighbour, neighbour_rest_length, neighbour_stiffness):
    """Return the spring force on particle p [N]: ``sum_q k (L - L0) d / L`` with ``d = x_q - x_p``.

    Hooke springs along each spring's current direction; a spring of zero current length pulls nowhere.
    """
    fx = 0.0
    fy = 0.0
    fz = 0.0
    px, py, pz = x[p, 0], x[p, 1], x[p, 2]
    # unsigned indices: numba then skips the negative-index wraparound on every access (2x on this loop)
    for entry in range(uintp(neighbour_offset[p]), uintp(neighbour_offset[p + 1])):
        q = uintp(neighbour[entry])
        dx = x[q, 0] - px
        dy = x[q, 1] - py
        dz = x[q, 2] - pz
        length = np.sqrt(dx * dx + dy * dy + dz * dz)
        if length > 0.0:
            scale = neighbour_stiffness[entry] * (length - neighbour_rest_length[entry]) / length
            fx += scale * dx
            fy += scale * dy
            fz += scale * dz
    return fx, fy, fz
