"""Welding stitched particles into one vertex for exports: a sewn garment is one closed mesh there.

The simulation keeps a seam's two sides as separate particles held together by stitches (``clothsim.sim.stitches``);
an exported mesh merges each set of stitched particles into one point, at their mean, so the garment is closed and
smooth across its seams. Texture coordinates stay with the particles: a point on a seam has one uv on each side.
"""

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Weld:
    """Particles merged into points.

    Attributes:
        point_of: The point each particle is merged into, shape (N,), points numbered by their least particle.
        faces: The triangles over the points, shape (T, 3).
        count: Number of points P.
    """

    point_of: np.ndarray
    faces: np.ndarray
    count: int

    @property
    def trivial(self) -> bool:
        """Whether every particle is its own point (nothing is stitched)."""
        return self.count == len(self.point_of)

    def points(self, x: np.ndarray) -> np.ndarray:
        """The points' positions: the mean of their particles' ``x`` [m], shape (P, 3), float64."""
        x = np.asarray(x, dtype=np.float64)
        if self.trivial:
            return x
        sums = np.zeros((self.count, 3))
        np.add.at(sums, self.point_of, x)
        return sums / np.bincount(self.point_of, minlength=self.count)[:, None]


def weld(triangles: np.ndarray, vertex_class: np.ndarray) -> Weld:
    """Merge the particles of each stitched set; ``vertex_class`` gives each particle's least stitched particle,
    itself included (``Model.vertex_class``), shape (N,)."""
    representatives, point_of = np.unique(np.asarray(vertex_class), return_inverse=True)
    return Weld(point_of=point_of.astype(np.int64), faces=point_of[np.asarray(triangles)], count=len(representatives))
