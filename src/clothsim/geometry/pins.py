"""Pin selectors: which particles of a grid never move."""

import re

import numpy as np

from clothsim.core.types import IndexArray

_EDGES = {"left", "right", "bottom", "top"}
_RANGE = re.compile(r"^(\d+)(?:-(\d+))?$")

SELECTOR_HELP = (
    '"edge:left|right|bottom|top", "corner:left-bottom|right-bottom|left-top|right-top", "i:A-B", "j:A-B", '
    '"index:K", "within:R" or "outline:PANEL:K"'
)


def select_pinned(
    selectors: list[str],
    resolution: tuple[int, int] | None,
    count: int,
    *,
    x_rest: np.ndarray | None = None,
    outline_edges: dict[str, list[np.ndarray]] | None = None,
) -> IndexArray:
    """Return the sorted, unique particle indices the selectors name.

    On a grid, ``left``/``right`` are i = 0 / nx-1 and ``bottom``/``top`` are j = 0 / ny-1.
    ``i:A-B`` and ``j:A-B`` select inclusive column or row ranges (``i:A`` one column).
    ``within:R`` selects every particle within R [m] of the cloth's rest centroid (the clamp of a
    drape tester), on any cloth. ``outline:PANEL:K`` selects the vertices on edge K of a garment panel's outline.

    Args:
        selectors: Pin selector strings, e.g. ``["edge:top", "index:5"]``.
        resolution: ``(nx, ny)`` of a grid, or None for a mesh (``index:K`` and ``within:R`` apply).
        count: Number of particles.
        x_rest: Rest positions [m], shape (count, 3); needed by ``within:R``.
        outline_edges: A garment's vertices on each panel's outline edges, by panel name
            (``clothsim.geometry.panels.Garment.outline_edges``); needed by ``outline:PANEL:K``.

    Raises:
        ValueError: A selector is malformed or out of range; the message names it.
    """
    chosen: list[np.ndarray] = []
    for selector in selectors:
        kind, _, value = selector.partition(":")
        if kind == "index":
            if not value.isdigit() or int(value) >= count:
                raise ValueError(f"pin selector {selector!r}: index must be an integer in 0..{count - 1}")
            chosen.append(np.array([int(value)]))
            continue
        if kind == "within" and x_rest is not None:
            try:
                radius = float(value)
            except ValueError:
                radius = -1.0
            if not radius > 0.0:
                raise ValueError(f"pin selector {selector!r}: within needs a radius > 0 [m]")
            distance = np.linalg.norm(x_rest - x_rest.mean(axis=0), axis=1)
            chosen.append(np.flatnonzero(distance <= radius * (1.0 + 1e-9)))  # a ring at exactly R is in
            continue
        if kind == "outline":
            chosen.append(_outline_edge(selector, value, outline_edges))
            continue
        if kind not in ("edge", "corner", "i", "j"):
            raise ValueError(f"pin selector {selector!r}: expected {SELECTOR_HELP}")
        if resolution is None:
            raise ValueError(f"pin selector {selector!r} needs a grid cloth; use index:K on a mesh")
        nx, ny = resolution
        i, j = np.meshgrid(np.arange(nx), np.arange(ny), indexing="xy")
        i, j = i.ravel(), j.ravel()
        side = {"left": i == 0, "right": i == nx - 1, "bottom": j == 0, "top": j == ny - 1}
        if kind == "edge":
            if value not in _EDGES:
                raise ValueError(f"pin selector {selector!r}: edge must be one of left, right, bottom, top")
            mask = side[value]
        elif kind == "corner":
            parts = set(value.split("-"))
            horizontal, vertical = parts & {"left", "right"}, parts & {"bottom", "top"}
            if len(parts) != 2 or len(horizontal) != 1 or len(vertical) != 1:
                raise ValueError(
                    f"pin selector {selector!r}: corner must be left-bottom, right-bottom, left-top or right-top"
                )
            mask = side[horizontal.pop()] & side[vertical.pop()]
        else:
            limit = nx if kind == "i" else ny
            match = _RANGE.match(value)
            first = int(match.group(1)) if match else -1
            last = int(match.group(2) or first) if match else -1
            if not match or not 0 <= first <= last < limit:
                raise ValueError(f"pin selector {selector!r}: expected {kind}:A-B with 0 <= A <= B <= {limit - 1}")
            coordinate = i if kind == "i" else j
            mask = (coordinate >= first) & (coordinate <= last)
        chosen.append(np.flatnonzero(mask))
    if not chosen:
        return np.zeros(0, dtype=np.int32)
    return np.unique(np.concatenate(chosen)).astype(np.int32)


def _outline_edge(selector: str, value: str, outline_edges: dict[str, list[np.ndarray]] | None) -> np.ndarray:
    if outline_edges is None:
        raise ValueError(f"pin selector {selector!r} needs a garment cloth (cloth.shape = \"panels\")")
    name, _, edge = value.rpartition(":")
    if name not in outline_edges:
        raise ValueError(f"pin selector {selector!r}: no panel named {name!r} (panels: {', '.join(outline_edges)})")
    edges = outline_edges[name]
    if not edge.isdigit() or int(edge) >= len(edges):
        raise ValueError(f"pin selector {selector!r}: {name} has outline edges 0..{len(edges) - 1}")
    return np.asarray(edges[int(edge)])
