"""Which analytic collider an object is: Blender's plane, UV sphere, cube and cylinder, recognised from
their vertices, so that they collide as exact surfaces instead of as sampled meshes.

Everything here works on NumPy arrays in the object's own frame with its scale applied; nothing imports bpy.
"""

import numpy as np

RELATIVE_TOLERANCE = 1e-3
"""How far (relative to the object's size) a vertex may sit from the surface it is recognised as."""


def recognise(vertices: np.ndarray) -> str:
    """Return "PLANE", "SPHERE", "BOX", "CYLINDER" or "MESH" for scaled local vertices (V, 3)."""
    low, high = vertices.min(axis=0), vertices.max(axis=0)
    extent = high - low
    size = float(extent.max())
    if size == 0.0:
        return "MESH"
    tolerance = RELATIVE_TOLERANCE * size
    if np.count_nonzero(extent > tolerance) == 2:
        return "PLANE"
    offset = vertices - 0.5 * (low + high)
    at_face = np.isclose(np.abs(offset), 0.5 * extent, atol=tolerance)
    if at_face.all():  # every vertex a corner (a cube's are also all as far from its centre as a sphere's)
        return "BOX"
    radius = np.linalg.norm(offset, axis=1)
    if np.ptp(radius) < tolerance and abs(radius.max() - 0.5 * size) < tolerance:  # as far as the box reaches
        return "SPHERE"
    ring = np.linalg.norm(offset[:, :2], axis=1)
    on_cap = at_face[:, 2]
    on_side = np.isclose(ring, 0.5 * extent[0], atol=tolerance)
    round_section = abs(extent[0] - extent[1]) < tolerance
    if round_section and (on_side | (on_cap & (ring < tolerance))).all():
        return "CYLINDER"
    if at_face.any(axis=1).all():  # a subdivided cube
        return "BOX"
    return "MESH"


def flat_axis(vertices: np.ndarray) -> int:
    """The local axis (0, 1, 2) along which a plane's vertices do not extend."""
    return int(np.argmin(np.ptp(vertices, axis=0)))
