"""Rest triangles laid flat in the cloth's material frame (warp, weft) for anisotropic membrane models."""

import numpy as np

from clothsim.core.types import FloatArray, IndexArray, Vec3Array

DEGENERATE_AREA = 1e-14
"""A triangle whose area is at most this times its longest edge squared is treated as degenerate."""


def material_coordinates(
    x_rest: Vec3Array,
    triangles: IndexArray,
    *,
    corner_uv: FloatArray | None = None,
) -> FloatArray:
    """Lay every rest triangle flat, isometrically, in a 2D frame whose first axis is the warp.

    The warp is the direction in the triangle's plane along which u grows fastest (the in-plane
    gradient of u); the second axis (the weft) is ``normal x warp``, so counter-clockwise corners stay
    counter-clockwise (positive signed area). Corner 0 goes to the origin and every edge keeps its
    length. Without ``corner_uv``, or where a triangle's u does not vary (degenerate uv), the warp is the
    world x axis projected onto the triangle's plane, or world y where x is within about 8 deg of the
    normal.

    Args:
        x_rest: Rest positions [m], shape (N, 3), float64.
        triangles: Vertex indices, counter-clockwise seen from the front, shape (T, 3), int.
        corner_uv: Texture coordinates of each triangle's corners, shape (T, 3, 2), float64; u runs
            along the warp. For per-vertex uv pass ``uv[triangles]``.

    Returns:
        Corner coordinates ``(warp, weft)`` [m], shape (T, 3, 2), float64.

    Raises:
        ValueError: A triangle is degenerate (area <= ``DEGENERATE_AREA`` * longest edge^2), or
            ``corner_uv`` has the wrong shape.
    """
    x_rest = np.asarray(x_rest, dtype=np.float64).reshape(-1, 3)
    triangles = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    corners = x_rest[triangles]
    edge_1, edge_2 = corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]
    twice_area = np.cross(edge_1, edge_2)
    area = 0.5 * np.linalg.norm(twice_area, axis=1)
    _check_areas(area, corners)
    normal = twice_area / (2.0 * area[:, None])

    # fallback warp: world x in the plane, or world y where x nearly runs along the normal
    axis = np.zeros_like(normal)
    near_normal = np.abs(normal[:, 0]) > 0.99
    axis[~near_normal, 0] = 1.0
    axis[near_normal, 1] = 1.0
    warp = axis - np.sum(axis * normal, axis=1, keepdims=True) * normal

    if corner_uv is not None:
        corner_uv = np.asarray(corner_uv, dtype=np.float64)
        if corner_uv.shape != (len(triangles), 3, 2):
            raise ValueError(f"corner_uv must have shape ({len(triangles)}, 3, 2), got {corner_uv.shape}")
        # grad u = a e1 + b e2 with grad u . e_i = u_i - u_0: solve the 2x2 Gram system per triangle
        du_1 = corner_uv[:, 1, 0] - corner_uv[:, 0, 0]
        du_2 = corner_uv[:, 2, 0] - corner_uv[:, 0, 0]
        g11, g12, g22 = (edge_1 * edge_1).sum(1), (edge_1 * edge_2).sum(1), (edge_2 * edge_2).sum(1)
        determinant = g11 * g22 - g12 * g12  # = |e1 x e2|^2 > 0 for a non-degenerate triangle
        a = (g22 * du_1 - g12 * du_2) / determinant
        b = (g11 * du_2 - g12 * du_1) / determinant
        gradient = a[:, None] * edge_1 + b[:, None] * edge_2
        # u varies across the triangle by |grad u| * edge length; negligible against the uv magnitude
        # means the uv is degenerate there and the fallback stays
        longest = np.sqrt(np.max(np.stack([g11, g22, ((edge_2 - edge_1) ** 2).sum(1)]), axis=0))
        uv_scale = np.maximum(np.abs(corner_uv).max(axis=(1, 2)), np.finfo(np.float64).tiny)
        varies = np.linalg.norm(gradient, axis=1) * longest > 1e-12 * uv_scale
        warp[varies] = gradient[varies]

    warp /= np.linalg.norm(warp, axis=1, keepdims=True)
    weft = np.cross(normal, warp)
    relative = corners - corners[:, :1]
    return np.stack([np.sum(relative * warp[:, None], axis=2), np.sum(relative * weft[:, None], axis=2)], axis=2)


def rest_shape_matrices(coords: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Return the inverse rest shape matrix and rest area of every flat triangle.

    ``Dm = [c1 - c0, c2 - c0]`` (edge vectors as columns); the deformation gradient of a deformed
    triangle is then ``F = Ds Dm^-1`` (Sifakis and Barbic 2012, FEM simulation of 3D deformable solids).

    Args:
        coords: Corner coordinates in the material frame [m], shape (T, 3, 2), float64, counter-clockwise.

    Returns:
        ``(Dm^-1 [1/m] shape (T, 2, 2), rest area [m^2] shape (T,))``, float64.

    Raises:
        ValueError: A triangle is degenerate or clockwise (signed area <= ``DEGENERATE_AREA`` * longest
            edge^2); the message names it.
    """
    coords = np.asarray(coords, dtype=np.float64).reshape(-1, 3, 2)
    edge_1, edge_2 = coords[:, 1] - coords[:, 0], coords[:, 2] - coords[:, 0]
    determinant = edge_1[:, 0] * edge_2[:, 1] - edge_1[:, 1] * edge_2[:, 0]
    area = 0.5 * determinant
    _check_areas(area, coords)
    inverse = np.empty((len(coords), 2, 2))
    # inverse of [[e1x, e2x], [e1y, e2y]]
    inverse[:, 0, 0] = edge_2[:, 1] / determinant
    inverse[:, 0, 1] = -edge_2[:, 0] / determinant
    inverse[:, 1, 0] = -edge_1[:, 1] / determinant
    inverse[:, 1, 1] = edge_1[:, 0] / determinant
    return inverse, area


def _check_areas(area: FloatArray, corners: np.ndarray) -> None:
    """Raise ValueError naming the first triangle with area <= DEGENERATE_AREA * longest edge^2."""
    longest_squared = np.max(np.sum((corners - np.roll(corners, 1, axis=1)) ** 2, axis=2), axis=1)
    degenerate = np.flatnonzero(~(area > DEGENERATE_AREA * longest_squared))
    if degenerate.size:
        t = int(degenerate[0])
        raise ValueError(f"triangle {t} is degenerate or inverted (area {area[t]:.3g} m^2)")
