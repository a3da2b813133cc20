"""Spring forces, gathered per particle over its CSR row so that kernels need no atomics."""

import numpy as np
from numba import njit


@njit(cache=True, inline="always")
def spring_force(p, x, neighbour_offset, neighbour, neighbour_rest_length, neighbour_stiffness):
    """Return the spring force on particle p [N]: ``sum_q k (L - L0) d / L`` with ``d = x_q - x_p``.

    Hooke springs along each spring's current direction; a spring of zero current length pulls nowhere.
    """
    fx = 0.0
    fy = 0.0
    fz = 0.0
    for entry in range(neighbour_offset[p], neighbour_offset[p + 1]):
        q = neighbour[entry]
        dx = x[q, 0] - x[p, 0]
        dy = x[q, 1] - x[p, 1]
        dz = x[q, 2] - x[p, 2]
        length = np.sqrt(dx * dx + dy * dy + dz * dz)
        if length > 0.0:
            scale = neighbour_stiffness[entry] * (length - neighbour_rest_length[entry]) / length
            fx += scale * dx
            fy += scale * dy
            fz += scale * dz
    return fx, fy, fz
