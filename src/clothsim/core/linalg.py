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


def rotation_between(a: tuple[float, float, float], b: tuple[float, float, float]) -> np.ndarray:
    """Return the smallest rotation matrix taking the direction of ``a`` to that of ``b``."""
    u = np.asarray(a, dtype=np.float64) / np.linalg.norm(a)
    w = np.asarray(b, dtype=np.float64) / np.linalg.norm(b)
    axis = np.cross(u, w)
    sine, cosine = np.linalg.norm(axis), float(np.dot(u, w))
    if sine < 1e-12:
        if cosine > 0.0:
            return np.eye(3)
        # half turn about any axis perpendicular to u
        other = np.array([1.0, 0.0, 0.0]) if abs(u[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        k = np.cross(u, other)
        k /= np.linalg.norm(k)
        return 2.0 * np.outer(k, k) - np.eye(3)
    k = axis / sine
    cross = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + sine * cross + (1.0 - cosine) * cross @ cross


def quaternion_from_matrix(rotation: np.ndarray) -> np.ndarray:
    """Return the unit quaternion (w, x, y, z), w >= 0, of a rotation matrix."""
    from scipy.spatial.transform import Rotation

    x, y, z, w = Rotation.from_matrix(rotation).as_quat()
    q = np.array([w, x, y, z])
    return q if w >= 0.0 else -q
