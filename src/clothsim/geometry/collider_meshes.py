"""Triangle meshes of colliders in their own frame, for pictures and for export (not for contact)."""

import numpy as np

from clothsim.geometry import sdf


def _lattice(u_count: int, v_count: int, point, *, wrap_v: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Triangulate ``point(u, v)`` over u in [0, 1] (open) x v in [0, 1) (periodic when ``wrap_v``)."""
    u = np.linspace(0.0, 1.0, u_count)
    v = np.linspace(0.0, 1.0, v_count, endpoint=not wrap_v)
    uu, vv = np.meshgrid(u, v, indexing="ij")
    vertices = point(uu.ravel(), vv.ravel())
    i, j = np.meshgrid(np.arange(u_count - 1), np.arange(v_count if wrap_v else v_count - 1), indexing="ij")
    a = i * v_count + j
    b = i * v_count + (j + 1) % v_count
    c, d = a + v_count, b + v_count
    triangles = np.concatenate([np.stack([a, c, d], -1).reshape(-1, 3), np.stack([a, d, b], -1).reshape(-1, 3)])
    return vertices, triangles.astype(np.int32)


def _revolve(profile_r, profile_z, segments: int = 48) -> tuple[np.ndarray, np.ndarray]:
    """A surface of revolution about z from a profile (radius, height) sampled bottom to top."""
    r, z = np.asarray(profile_r, float), np.asarray(profile_z, float)

    def point(u, v):
        k = np.rint(u * (len(r) - 1)).astype(int)
        angle = 2 * np.pi * v
        return np.stack([r[k] * np.cos(angle), r[k] * np.sin(angle), z[k]], axis=1)

    vertices, triangles = _lattice(len(r), segments, point)
    return vertices, triangles[:, [0, 2, 1]]  # outward for a profile that runs bottom to top


def collider_surface(kind: int, params: np.ndarray, *, extent: float = 2.0) -> tuple[np.ndarray, np.ndarray]:
    """Return ``(vertices (V, 3) [m], triangles (T, 3) int32)`` of a collider shape in its own frame.

    Triangles face outwards (counter-clockwise seen from outside). A plane, being infinite, is shown
    as a square of side ``2 extent`` [m]. A mesh collider's own triangles come from the collider.
    """
    if kind == sdf.KIND_PLANE:
        e = extent
        vertices = np.array([[-e, -e, 0.0], [e, -e, 0.0], [e, e, 0.0], [-e, e, 0.0]])
        return vertices, np.array([[0, 1, 2], [0, 2, 3]], dtype=np.int32)
    if kind == sdf.KIND_SPHERE:
        polar = np.linspace(np.pi, 0.0, 25)
        return _revolve(params[0] * np.sin(polar), params[0] * np.cos(polar))
    if kind == sdf.KIND_BOX:
        corners = np.array([[x, y, z] for z in (-1, 1) for y in (-1, 1) for x in (-1, 1)], dtype=float) * params[:3]
        faces = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]]
        triangles = [tri for a, b, c, d in faces for tri in ((a, b, c), (a, c, d))]
        return corners, np.array(triangles, dtype=np.int32)
    if kind == sdf.KIND_CYLINDER:
        r, h = params[0], params[1]
        return _revolve([0.0, r, r, 0.0], [-h, -h, h, h])
    if kind == sdf.KIND_CAPSULE:
        r, h = params[0], params[1]
        lower, upper = np.linspace(np.pi, np.pi / 2, 13), np.linspace(np.pi / 2, 0.0, 13)
        return _revolve(
            np.concatenate([r * np.sin(lower), r * np.sin(upper)]),
            np.concatenate([r * np.cos(lower) - h, r * np.cos(upper) + h]),
        )
    if kind == sdf.KIND_TORUS:
        big, small = params[0], params[1]

        def point(u, v):
            tube, ring = 2 * np.pi * u, 2 * np.pi * v
            radius = big + small * np.cos(tube)
            return np.stack([radius * np.cos(ring), radius * np.sin(ring), small * np.sin(tube)], axis=1)

        vertices, triangles = _lattice(25, 64, point)
        return vertices, triangles[:, [0, 2, 1]]
    raise ValueError(f"no surface for collider kind {kind}; mesh colliders carry their own")
