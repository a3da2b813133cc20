"""An automatic camera that frames a whole run, and the matrices OpenGL wants."""

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Camera:
    """A perspective camera.

    Attributes:
        eye: Camera position [m].
        target: The point looked at [m].
        fov: Vertical field of view [deg].
        up: World up (Z).
    """

    eye: np.ndarray
    target: np.ndarray
    fov: float = 35.0
    up: tuple[float, float, float] = (0.0, 0.0, 1.0)

    def view(self) -> np.ndarray:
        return look_at(self.eye, self.target, np.asarray(self.up, dtype=float))

    def projection(self, aspect: float, near: float, far: float) -> np.ndarray:
        return perspective(self.fov, aspect, near, far)


def frame_points(points: np.ndarray, *, azimuth: float = -55.0, elevation: float = 22.0, fov: float = 35.0,
                 aspect: float = 16 / 9) -> Camera:  # fmt: skip
    """Return a camera that sees every point [m], looking from ``azimuth`` and ``elevation`` [deg]."""
    low, high = points.min(axis=0), points.max(axis=0)
    center = 0.5 * (low + high)
    radius = max(0.5 * float(np.linalg.norm(high - low)), 1e-3)
    half = np.radians(fov) / 2
    half_width = np.arctan(np.tan(half) * aspect)
    distance = radius / np.sin(min(half, half_width)) * 1.05
    a, e = np.radians(azimuth), np.radians(elevation)
    direction = np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    return Camera(eye=center + distance * direction, target=center, fov=fov)


def look_at(eye: np.ndarray, target: np.ndarray, up: np.ndarray) -> np.ndarray:
    """Return the 4x4 view matrix (row-major, column vectors)."""
    forward = target - eye
    forward = forward / np.linalg.norm(forward)
    side = np.cross(forward, up)
    if np.linalg.norm(side) < 1e-9:  # looking straight along up
        side = np.cross(forward, (0.0, 1.0, 0.0))
    side = side / np.linalg.norm(side)
    true_up = np.cross(side, forward)
    view = np.eye(4)
    view[0, :3], view[1, :3], view[2, :3] = side, true_up, -forward
    view[:3, 3] = -view[:3, :3] @ eye
    return view


def perspective(fov: float, aspect: float, near: float, far: float) -> np.ndarray:
    f = 1.0 / np.tan(np.radians(fov) / 2)
    return np.array([[f / aspect, 0, 0, 0], [0, f, 0, 0],
                     [0, 0, (far + near) / (near - far), 2 * far * near / (near - far)], [0, 0, -1, 0]])  # fmt: skip


def orthographic(half_width: float, near: float, far: float) -> np.ndarray:
    s = 1.0 / half_width
    return np.array([[s, 0, 0, 0], [0, s, 0, 0], [0, 0, -2 / (far - near), -(far + near) / (far - near)], [0, 0, 0, 1]])
