"""Signed-distance colliders: negative inside, with the outward unit normal.

Each collider is a frozen dataclass that packs itself into a row of ``COLLIDER_PARAM_WIDTH`` floats
under an integer ``kind``; ``collider_sdf`` dispatches on ``kind`` so that compiled solver kernels
can loop over every collider of a scene without Python in the loop.
"""

from dataclasses import dataclass
from typing import ClassVar, Protocol

import numpy as np
from numba import njit, prange

from clothsim.core.types import FloatArray, Vec3Array

COLLIDER_PARAM_WIDTH = 8

KIND_PLANE = 0
KIND_SPHERE = 1


class Collider(Protocol):
    """A static or moving object the cloth cannot enter.

    Attributes:
        thickness: Contact offset [m]: particles are kept at ``signed_distance >= thickness``.
        friction: Coulomb friction coefficient [-].
    """

    kind: ClassVar[int]
    thickness: float
    friction: float

    def params(self) -> FloatArray:
        """Return this collider's parameters packed for ``collider_sdf``, shape (COLLIDER_PARAM_WIDTH,)."""
        ...

    def signed_distance(self, x: Vec3Array, t: float = 0.0) -> tuple[FloatArray, Vec3Array]:
        """Return ``(phi (N,) [m], normal (N, 3))`` at points ``x`` [m] and time ``t`` [s]."""
        ...


def _signed_distance(collider: "Collider", x: Vec3Array) -> tuple[FloatArray, Vec3Array]:
    points = np.ascontiguousarray(x, dtype=np.float64).reshape(-1, 3)
    phi = np.empty(len(points))
    normal = np.empty_like(points)
    signed_distance_kernel(collider.kind, collider.params(), points, phi, normal)
    return phi, normal


@dataclass(frozen=True)
class ColliderPlane:
    """The half-space ``dot(x - point, normal) < 0`` is solid; ``normal`` is normalised here.

    Attributes:
        point: A point on the plane [m].
        normal: Outward normal (any length > 0).
        thickness: Contact offset [m].
        friction: Coulomb friction coefficient [-].
    """

    point: tuple[float, float, float] = (0.0, 0.0, 0.0)
    normal: tuple[float, float, float] = (0.0, 0.0, 1.0)
    thickness: float = 0.002
    friction: float = 0.3
    kind: ClassVar[int] = KIND_PLANE

    def __post_init__(self) -> None:
        length = float(np.linalg.norm(self.normal))
        if not length > 0.0:
            raise ValueError("plane normal must be nonzero")
        object.__setattr__(self, "normal", tuple(float(c) / length for c in self.normal))

    def params(self) -> FloatArray:
        out = np.zeros(COLLIDER_PARAM_WIDTH)
        out[0:3], out[3:6] = self.point, self.normal
        return out

    def signed_distance(self, x: Vec3Array, t: float = 0.0) -> tuple[FloatArray, Vec3Array]:
        return _signed_distance(self, x)


@dataclass(frozen=True)
class ColliderSphere:
    """A solid ball.

    Attributes:
        center: Centre [m].
        radius: Radius [m], > 0.
        thickness: Contact offset [m].
        friction: Coulomb friction coefficient [-].
    """

    center: tuple[float, float, float] = (0.0, 0.0, 0.0)
    radius: float = 0.5
    thickness: float = 0.002
    friction: float = 0.3
    kind: ClassVar[int] = KIND_SPHERE

    def params(self) -> FloatArray:
        out = np.zeros(COLLIDER_PARAM_WIDTH)
        out[0:3], out[3] = self.center, self.radius
        return out

    def signed_distance(self, x: Vec3Array, t: float = 0.0) -> tuple[FloatArray, Vec3Array]:
        return _signed_distance(self, x)


COLLIDERS: dict[str, type] = {"plane": ColliderPlane, "sphere": ColliderSphere}


@njit(cache=True, inline="always")
def collider_sdf(kind, params, px, py, pz):
    """Return ``(phi, nx, ny, nz)``: signed distance [m] and outward unit normal of one collider."""
    if kind == KIND_PLANE:
        nx, ny, nz = params[3], params[4], params[5]
        phi = (px - params[0]) * nx + (py - params[1]) * ny + (pz - params[2]) * nz
        return phi, nx, ny, nz
    # sphere: phi = |x - c| - r; the centre itself gets +z as its normal
    dx, dy, dz = px - params[0], py - params[1], pz - params[2]
    distance = np.sqrt(dx * dx + dy * dy + dz * dz)
    if distance == 0.0:
        return -params[3], 0.0, 0.0, 1.0
    return distance - params[3], dx / distance, dy / distance, dz / distance


@njit(cache=True, parallel=True)
def signed_distance_kernel(kind, params, x, phi_out, normal_out):
    """Fill ``phi_out (N,)`` [m] and ``normal_out (N, 3)`` for points ``x (N, 3)`` [m]."""
    for p in prange(x.shape[0]):
        phi, nx, ny, nz = collider_sdf(kind, params, x[p, 0], x[p, 1], x[p, 2])
        phi_out[p] = phi
        normal_out[p, 0], normal_out[p, 1], normal_out[p, 2] = nx, ny, nz
