"""Spring stencils on a grid: the 4-, 8- and 24-neighbour networks of the classic cloth."""

from dataclasses import dataclass
from enum import IntEnum

import numpy as np

from clothsim.core.types import FloatArray, IndexArray, Vec3Array


class SpringClass(IntEnum):
    """What a spring resists; each class has its own stiffness.

    STRUCTURAL joins axis neighbours (offset (1, 0) or (0, 1)), SHEAR joins diagonal neighbours
    ((1, 1)), BEND joins every pair two cells apart in i or j (``max(|di|, |dj|) = 2``).
    """

    STRUCTURAL = 0
    SHEAR = 1
    BEND = 2


NEIGHBOURHOODS = (4, 8, 24)


def stencil_offsets(neighbourhood: int) -> list[tuple[int, int]]:
    """Return one offset (di, dj) per unordered neighbour pair of the stencil.

    Of each pair of opposite offsets only the one with dj > 0, or dj = 0 and di > 0, is kept, so
    every spring is listed once.
    """
    if neighbourhood not in NEIGHBOURHOODS:
        raise ValueError(f"neighbourhood must be one of {NEIGHBOURHOODS}, got {neighbourhood}")
    reach = 2 if neighbourhood == 24 else 1
    offsets = []
    for dj in range(0, reach + 1):
        for di in range(-reach, reach + 1):
            if dj == 0 and di <= 0:
                continue
            if neighbourhood == 4 and abs(di) + abs(dj) != 1:
                continue
            offsets.append((di, dj))
    return offsets


def spring_class(di: int, dj: int) -> SpringClass:
    """Return the class of the spring with grid offset (di, dj)."""
    if abs(di) + abs(dj) == 1:
        return SpringClass.STRUCTURAL
    if abs(di) == 1 and abs(dj) == 1:
        return SpringClass.SHEAR
    return SpringClass.BEND


@dataclass(frozen=True)
class Springs:
    """A spring network.

    Attributes:
        pairs: Particle indices (p, q) with p < q, each unordered pair once, shape (S, 2), int32.
        rest_length: Distance between p and q in the rest grid [m], shape (S,).
        spring_class: ``SpringClass`` of each spring, shape (S,), int8.
    """

    pairs: IndexArray
    rest_length: FloatArray
    spring_class: np.ndarray

    @property
    def spring_count(self) -> int:
        return len(self.pairs)


NO_SPRINGS = Springs(pairs=np.zeros((0, 2), np.int32), rest_length=np.zeros(0), spring_class=np.zeros(0, np.int8))
"""The empty network of a continuum cloth."""


def grid_springs(resolution: tuple[int, int], x_rest: Vec3Array, neighbourhood: int) -> Springs:
    """Join every grid particle to its neighbours within the stencil.

    Args:
        resolution: ``(nx, ny)``; particle ``i + nx*j``.
        x_rest: Rest positions [m], shape (nx*ny, 3); rest lengths are measured on them.
        neighbourhood: 4, 8 or 24.
    """
    nx, ny = resolution
    i, j = np.meshgrid(np.arange(nx), np.arange(ny), indexing="xy")
    i, j = i.ravel(), j.ravel()
    pairs, classes = [], []
    for di, dj in stencil_offsets(neighbourhood):
        inside = (i + di >= 0) & (i + di < nx) & (j + dj < ny)
        p = i[inside] + nx * j[inside]
        q = p + di + nx * dj
        pairs.append(np.stack([np.minimum(p, q), np.maximum(p, q)], axis=1))
        classes.append(np.full(len(p), spring_class(di, dj), dtype=np.int8))
    pairs_all = np.concatenate(pairs).astype(np.int32)
    classes_all = np.concatenate(classes)
    order = np.lexsort((pairs_all[:, 1], pairs_all[:, 0]))  # by p, then q: memory-friendly order
    pairs_all, classes_all = pairs_all[order], classes_all[order]
    rest_length = np.linalg.norm(x_rest[pairs_all[:, 1]] - x_rest[pairs_all[:, 0]], axis=1)
    return Springs(pairs=pairs_all, rest_length=rest_length, spring_class=classes_all)
