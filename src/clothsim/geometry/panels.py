"""Garments from sewing patterns: flat panels triangulated by Shewchuk's Triangle, placed in space, and the
matching vertices of their seams.

A panel is a closed polygon in pattern space [m], counter-clockwise seen from its front (the garment's outside).
Its boundary is split into segments of about the edge length, a seamed edge into as many as its partner, and
Triangle fills the inside with quality triangles (no angle under 30 deg) of about that edge length, adding no
point on the boundary (``Y``), so each seam's points are the mesh's vertices. The panel's flat shape is the rest
shape of the cloth (``Garment.flat``, the warp along the panel's grain); its placement (an optional wrap around a
cylinder, a rotation and the centre) is where the simulation starts.
"""

import math
from dataclasses import dataclass

import numpy as np
import triangle

from clothsim.core.linalg import rotation_matrix_xyz
from clothsim.geometry.mesh import TriangleMesh

AREA_PER_EDGE_SQUARED = 1.5 * math.sqrt(3.0) / 4.0
"""Triangle's area limit over edge_length^2. An equilateral triangle's area is sqrt(3)/4 h^2; Triangle's
refinement leaves triangles smaller than the limit, and 1.5 times that area gives a mean edge of about h
(1.03 h measured on a square, edges from 0.75 h to 1.65 h)."""

SEAM_LENGTH_TOLERANCE = 0.01
"""Two edges sewn together may differ in length by this fraction of the longer [-]."""


@dataclass(frozen=True)
class Panel:
    """One flat piece of a garment.

    Attributes:
        name: Unique among the garment's panels; seams name edges as ``name:k``.
        outline: Corners in pattern space [m], counter-clockwise, shape (K, 2); edge k runs from
            corner k to corner k + 1 (the last back to the first).
        center: Where the outline's area centroid goes [m].
        rotation: Rotation about x, then y, then z [deg], about the centroid; the panel's front faces +z before it.
        grain: Direction of the warp in pattern space, from the pattern's x axis towards its y axis [deg].
        wrap_radius: Radius [m] of a cylinder the panel is bent around (isometrically) before the rotation; its
            sides curl towards the panel's back (-z). None: flat.
        wrap_axis: The pattern axis ("x" or "y") the cylinder runs along.
    """

    name: str
    outline: np.ndarray
    center: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rotation: tuple[float, float, float] = (0.0, 0.0, 0.0)
    grain: float = 0.0
    wrap_radius: float | None = None
    wrap_axis: str = "y"


@dataclass(frozen=True)
class Seam:
    """Two panel edges sewn together: edge ``a_edge`` of panel ``a_panel`` with edge ``b_edge`` of ``b_panel``.

    Points are paired from each edge's start (corner k) to its end (corner k + 1); ``reverse`` pairs a's start
    with b's end.
    """

    a_panel: str
    a_edge: int
    b_panel: str
    b_edge: int
    reverse: bool = False


@dataclass(frozen=True)
class Garment:
    """The triangulated panels as one cloth mesh.

    Attributes:
        mesh: Placed positions [m], triangles counter-clockwise from the front, uv = pattern coordinates [m].
        flat: Rest positions [m], shape (N, 3): every panel laid flat in z = 0 with its grain along x, so the
            warp of each triangle is world x (``clothsim.geometry.material_frame``).
        seam_pairs: The seams' matching vertices, shape (S, 2), seam by seam from each edge's start.
        seam_of_pair: The seam each pair belongs to, shape (S,).
        panel_of_vertex: Each vertex's panel (its index in the panel list), shape (N,).
        outline_edges: Each panel's outline edges as vertex indices from start to end corner, by panel name.
    """

    mesh: TriangleMesh
    flat: np.ndarray
    seam_pairs: np.ndarray
    seam_of_pair: np.ndarray
    panel_of_vertex: np.ndarray
    outline_edges: dict[str, list[np.ndarray]]


def build_garment(panels: list[Panel], seams: list[Seam], edge_length: float) -> Garment:
    """Triangulate and place ``panels`` and pair the vertices of ``seams``.

    Raises:
        ValueError: A panel's outline is clockwise, self-crossing or degenerate, two panels share a name, a seam
            names an unknown panel or edge, sews an edge twice, or joins edges whose lengths differ by more than
            ``SEAM_LENGTH_TOLERANCE``; the message says which, as ``panels[k]`` or ``seams[k]``.
    """
    if not (math.isfinite(edge_length) and edge_length > 0.0):
        raise ValueError(f"edge_length must be a positive finite number [m], got {edge_length}")
    index = {}
    for k, panel in enumerate(panels):
        if panel.name in index:
            raise ValueError(f"panels[{k}]: the name {panel.name!r} is taken by panels[{index[panel.name]}]")
        index[panel.name] = k
        _check_outline(np.asarray(panel.outline, dtype=np.float64), f"panels[{k}]")
    if not panels:
        raise ValueError("panels: give at least one panel")

    segments = [[max(1, round(length / edge_length)) for length in _edge_lengths(p.outline)] for p in panels]
    sewn = {}
    for k, seam in enumerate(seams):
        ends = []
        for side, name, edge in (("a", seam.a_panel, seam.a_edge), ("b", seam.b_panel, seam.b_edge)):
            if name not in index:
                raise ValueError(f"seams[{k}].{side}: no panel named {name!r} (panels: {', '.join(index)})")
            corners = len(panels[index[name]].outline)
            if not 0 <= edge < corners:
                raise ValueError(f"seams[{k}].{side}: {name} has edges 0..{corners - 1}, not {edge}")
            if (name, edge) in sewn:
                raise ValueError(f"seams[{k}].{side}: {name}:{edge} is already sewn by seams[{sewn[name, edge]}]")
            sewn[name, edge] = k
            ends.append((index[name], edge))
        (pa, ea), (pb, eb) = ends
        la, lb = _edge_lengths(panels[pa].outline)[ea], _edge_lengths(panels[pb].outline)[eb]
        if abs(la - lb) > SEAM_LENGTH_TOLERANCE * max(la, lb):
            raise ValueError(f"seams[{k}]: {seam.a_panel}:{ea} is {la:.4g} m long and {seam.b_panel}:{eb} "
                             f"{lb:.4g} m; a seam joins edges of equal length (within 1 %)")  # fmt: skip
        segments[pa][ea] = segments[pb][eb] = max(segments[pa][ea], segments[pb][eb])

    x, flat, uv, triangles, owner, edge_points = [], [], [], [], [], []
    first = 0
    for k, panel in enumerate(panels):
        pattern, faces, points = _triangulate(np.asarray(panel.outline, dtype=np.float64), segments[k], edge_length)
        x.append(_place(pattern, panel))
        grain = math.radians(panel.grain)
        along, across = np.array([math.cos(grain), math.sin(grain)]), np.array([-math.sin(grain), math.cos(grain)])
        flat.append(np.column_stack([pattern @ along, pattern @ across, np.zeros(len(pattern))]))
        uv.append(pattern)
        triangles.append(faces + first)
        owner.append(np.full(len(pattern), k))
        edge_points.append([p + first for p in points])
        first += len(pattern)

    pairs, seam_of_pair = [np.zeros((0, 2), dtype=np.int64)], [np.zeros(0, dtype=np.int64)]
    for k, seam in enumerate(seams):
        a = edge_points[index[seam.a_panel]][seam.a_edge]
        b = edge_points[index[seam.b_panel]][seam.b_edge]
        joined = np.stack([a, b[::-1] if seam.reverse else b], axis=1)
        joined = joined[joined[:, 0] != joined[:, 1]]  # a dart sews a corner to itself
        pairs.append(joined)
        seam_of_pair.append(np.full(len(joined), k))
    mesh = TriangleMesh(x=np.concatenate(x), triangles=np.concatenate(triangles), uv=np.concatenate(uv))
    return Garment(mesh=mesh, flat=np.concatenate(flat), seam_pairs=np.concatenate(pairs),
                   seam_of_pair=np.concatenate(seam_of_pair), panel_of_vertex=np.concatenate(owner),
                   outline_edges={panel.name: points for panel, points in zip(panels, edge_points)})  # fmt: skip


def outline_area(outline: np.ndarray) -> float:
    """Signed area of a polygon [m^2], positive when counter-clockwise (the shoelace formula)."""
    p = np.asarray(outline, dtype=np.float64)
    q = np.roll(p, -1, axis=0)
    return 0.5 * float(np.sum(p[:, 0] * q[:, 1] - q[:, 0] * p[:, 1]))


def _edge_lengths(outline: np.ndarray) -> np.ndarray:
    p = np.asarray(outline, dtype=np.float64)
    return np.linalg.norm(np.roll(p, -1, axis=0) - p, axis=1)


def _check_outline(outline: np.ndarray, where: str) -> None:
    if outline.ndim != 2 or outline.shape[1] != 2 or len(outline) < 3:
        raise ValueError(f"{where}.outline: give at least 3 corners [x, y] [m]")
    if not np.all(np.isfinite(outline)):
        raise ValueError(f"{where}.outline: corners must be finite")
    lengths = _edge_lengths(outline)
    if lengths.min() <= 1e-9 * lengths.max():
        raise ValueError(f"{where}.outline: edge {int(lengths.argmin())} has no length (a corner is repeated)")
    count = len(outline)
    for i in range(count):
        for j in range(i + 1, count):
            if j == i + 1 or (i == 0 and j == count - 1):
                if _folds_back(outline, i, j):
                    raise ValueError(f"{where}.outline: edges {i} and {j} overlap")
                continue
            if _segments_meet(outline[i], outline[(i + 1) % count], outline[j], outline[(j + 1) % count]):
                raise ValueError(f"{where}.outline: edges {i} and {j} cross; the outline must not cross itself")
    if outline_area(outline) <= 0.0:
        raise ValueError(f"{where}.outline: the corners run clockwise; give them counter-clockwise")


def _cross(o, a, b) -> float:
    return float((a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]))


def _segments_meet(p, q, r, s) -> bool:
    """Whether the closed segments pq and rs share a point (touching counts)."""
    d1, d2, d3, d4 = _cross(r, s, p), _cross(r, s, q), _cross(p, q, r), _cross(p, q, s)
    if d1 * d2 < 0 and d3 * d4 < 0:
        return True

    def on(a, b, c, d):  # c on segment ab, given it is collinear (d == 0)
        return d == 0 and min(a[0], b[0]) <= c[0] <= max(a[0], b[0]) and min(a[1], b[1]) <= c[1] <= max(a[1], b[1])

    return on(r, s, p, d1) or on(r, s, q, d2) or on(p, q, r, d3) or on(p, q, s, d4)


def _folds_back(outline: np.ndarray, i: int, j: int) -> bool:
    """Whether consecutive edges i and j meet at their corner at an angle of zero (the outline retraces itself)."""
    count = len(outline)
    if (i + 1) % count != j:
        i, j = j, i
    corner = outline[j]
    a, b = outline[i] - corner, outline[(j + 1) % count] - corner
    return abs(a[0] * b[1] - a[1] * b[0]) <= 1e-12 * np.linalg.norm(a) * np.linalg.norm(b) and a @ b > 0


def _triangulate(outline: np.ndarray, segments: list[int], edge_length: float):
    """Return the panel's vertices in pattern space (boundary first, corner 0 first), its triangles, and each
    outline edge's vertex indices from its start corner to its end corner."""
    boundary, points = [], []
    for k, count in enumerate(segments):
        start, end = outline[k], outline[(k + 1) % len(outline)]
        first = len(boundary)
        boundary.extend(start + (end - start) * s / count for s in range(count))
        points.append(np.arange(first, first + count + 1))
    total = len(boundary)
    points[-1][-1] = 0  # the last edge ends at corner 0
    ring = np.arange(total)
    # the area limit in positional notation: Triangle reads "a1.6e-05" as a limit of 1.6 and then switch e
    area = np.format_float_positional(AREA_PER_EDGE_SQUARED * edge_length**2, trim="-")
    result = triangle.triangulate(
        {"vertices": np.asarray(boundary), "segments": np.column_stack([ring, np.roll(ring, -1)])},
        f"pYYq30a{area}Q",
    )
    vertices, faces = result["vertices"], result["triangles"].astype(np.int32)
    if len(vertices) < total or not np.array_equal(vertices[:total], np.asarray(boundary)):
        raise ValueError("Triangle moved the boundary points")  # Y forbids it; a guard against a changed library
    return vertices, faces, points


def _place(pattern: np.ndarray, panel: Panel) -> np.ndarray:
    """The panel's vertices in space [m]: centred on its area centroid, wrapped, rotated and moved to its centre."""
    local = np.column_stack([pattern - _centroid(np.asarray(panel.outline, dtype=np.float64)), np.zeros(len(pattern))])
    if panel.wrap_radius is not None:
        radius = panel.wrap_radius
        around = 0 if panel.wrap_axis == "y" else 1  # the pattern axis that runs round the cylinder
        angle = local[:, around] / radius
        local[:, around] = radius * np.sin(angle)
        local[:, 2] = radius * (np.cos(angle) - 1.0)
    return local @ rotation_matrix_xyz(panel.rotation).T + np.asarray(panel.center, dtype=np.float64)


def _centroid(outline: np.ndarray) -> np.ndarray:
    """The area centroid of a counter-clockwise polygon."""
    q = np.roll(outline, -1, axis=0)
    cross = outline[:, 0] * q[:, 1] - q[:, 0] * outline[:, 1]
    return ((outline + q) * cross[:, None]).sum(axis=0) / (3.0 * cross.sum())
