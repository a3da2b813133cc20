"""The sharp features of colliders: edges along which a solid's surface folds outwards.

A cloth whose particles all keep off a collider's offset surface can still be cut between them, by a
collider edge passing through one of its triangles. Only convex features can: next to a concave edge, or
on a face, the region outside the offset surface is convex, so a triangle whose corners lie in it lies in it.
A box has twelve such edges (its corners are their ends), a capped cylinder its two rims, a closed mesh its
convex edges sharper than ``FEATURE_ANGLE``; spheres, capsules, tori and planes are smooth and have none.

Each feature is a segment in the collider's own frame with the outward normals of the two faces that meet
there, one row ``a (3), b (3), n1 (3), n2 (3)`` of ``FEATURE_WIDTH`` floats: near the edge the solid is the
points behind both faces.
"""

import numpy as np

from clothsim.core.types import FloatArray
from clothsim.geometry import sdf

FEATURE_WIDTH = 12
RIM_SEGMENTS = 128  # a rim is a polygon of this many sides drawn around the circle: at most 3.1e-4 radii outside it
FEATURE_ANGLE = np.radians(10.0)  # mesh edges whose faces turn less than this are left to the particles


def shape_features(kind: int, params: FloatArray) -> FloatArray:
    """Return the convex feature segments of an analytic shape in its frame, shape (F, FEATURE_WIDTH) [m]."""
    if kind == sdf.KIND_BOX:
        return _box_edges(params[0], params[1], params[2])
    if kind == sdf.KIND_CYLINDER:
        return np.concatenate([_rim(params[0], side * params[1], side) for side in (1.0, -1.0)])
    return np.zeros((0, FEATURE_WIDTH))


def mesh_features(vertices: FloatArray, triangles: np.ndarray, closed: bool) -> FloatArray:
    """Return the convex edges of a closed mesh whose faces turn by more than ``FEATURE_ANGLE``.

    Open meshes are collided from both sides and have no outside to keep the cloth on: none. Edges whose two
    triangles wind the same way round them (so that one faces in) are skipped: their outside is unknown.
    """
    if not closed or len(triangles) == 0:
        return np.zeros((0, FEATURE_WIDTH))
    triangles = np.asarray(triangles, dtype=np.int64)
    normals = np.cross(vertices[triangles[:, 1]] - vertices[triangles[:, 0]],
                       vertices[triangles[:, 2]] - vertices[triangles[:, 0]])  # fmt: skip
    area = np.linalg.norm(normals, axis=1)
    normals /= np.where(area > 0.0, area, 1.0)[:, None]  # a degenerate triangle's zero normal turns no edge
    if _signed_volume(vertices, triangles) < 0.0:
        normals = -normals  # wound inside out: the outside is the other way
    # each directed edge (i -> j) of each triangle; a consistently wound closed mesh has j -> i in the other
    directed = np.stack([triangles, np.roll(triangles, -1, axis=1)], axis=2).reshape(-1, 2)
    owner = np.repeat(np.arange(len(triangles)), 3)
    opposite = np.roll(triangles, 1, axis=1).reshape(-1)  # the corner off each directed edge
    forward = {(int(i), int(j)): k for k, (i, j) in enumerate(directed)}
    rows = []
    for k, (i, j) in enumerate(directed):
        back = forward.get((int(j), int(i)))
        if back is None or i > j:
            continue  # wound alike, open, or the same edge seen from its other triangle
        n1, n2 = normals[owner[k]], normals[owner[back]]
        if not (area[owner[k]] > 0.0 and area[owner[back]] > 0.0):
            continue
        angle = np.arccos(np.clip(n1 @ n2, -1.0, 1.0))
        beyond = vertices[opposite[back]] - vertices[i]
        if angle > FEATURE_ANGLE and beyond @ n1 < 0.0:  # the other face folds away behind this one's plane
            rows.append([*vertices[i], *vertices[j], *n1, *n2])
    return np.array(rows, dtype=np.float64).reshape(-1, FEATURE_WIDTH)


def _signed_volume(vertices: FloatArray, triangles: np.ndarray) -> float:
    a, b, c = vertices[triangles[:, 0]], vertices[triangles[:, 1]], vertices[triangles[:, 2]]
    return float(np.einsum("ij,ij->", a, np.cross(b, c))) / 6.0


def _box_edges(hx: float, hy: float, hz: float) -> FloatArray:
    half = np.array([hx, hy, hz])
    rows = []
    for axis in range(3):
        u, w = (axis + 1) % 3, (axis + 2) % 3
        for su in (-1.0, 1.0):
            for sw in (-1.0, 1.0):
                a, n1, n2 = np.zeros(3), np.zeros(3), np.zeros(3)
                a[u], a[w] = su * half[u], sw * half[w]
                n1[u], n2[w] = su, sw
                b = a.copy()
                a[axis], b[axis] = -half[axis], half[axis]
                rows.append([*a, *b, *n1, *n2])
    return np.array(rows)


def _rim(radius: float, z: float, side: float) -> FloatArray:
    """A cylinder's rim at height z as a polygon whose sides touch the circle (so it lies outside the solid)."""
    angles = np.linspace(0.0, 2.0 * np.pi, RIM_SEGMENTS + 1)
    corner = radius / np.cos(np.pi / RIM_SEGMENTS)
    points = np.stack([corner * np.cos(angles), corner * np.sin(angles), np.full_like(angles, z)], axis=1)
    middle = angles[:-1] + np.pi / RIM_SEGMENTS
    wall = np.stack([np.cos(middle), np.sin(middle), np.zeros_like(middle)], axis=1)
    cap = np.broadcast_to([0.0, 0.0, side], wall.shape)
    return np.concatenate([points[:-1], points[1:], wall, cap], axis=1)
