"""Small linear-algebra helpers."""

import numpy as np


def rotation_matrix_xyz(degrees: tuple[float, float, float]) -> np.ndarray:
    """Return the 3x3 matrix that rotates about x, then y, then z (fixed axes) by ``degrees`` [deg].

    A point p maps to ``Rz @ Ry @ Rx @ p``.
    """
    rx, ry, rz = np.radians(np.asarray(degrees, dtype=np.float64))
    cx, sx, cy, sy, cz, sz = np.cos(rx), np.sin(rx), np.cos(ry), np.sin(ry), np.cos(rz), np.sin(rz)
    about_x = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    about_y = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    about_z = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return about_z @ about_y @ about_x
