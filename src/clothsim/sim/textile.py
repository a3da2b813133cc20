"""Textile-lab measurements on cloth: the Peirce cantilever (bending length) and the Cusick drape tester.

The cantilever test (Peirce 1930, ASTM D1388) clamps a strip of length L horizontally and lets it hang
under its own weight; the strip follows the heavy elastica, whose only parameter is
``Gamma = w L^3 / B`` (weight per unit area w = rho_A g [N/m^2], bending rigidity per unit width B [N*m]).
The lab reads the tip position, turns it into Gamma and reports the bending length
``c = (B / w)^(1/3) = L / Gamma^(1/3)`` [m]. ``elastica`` solves the exact large-deflection problem, so
the inversion needs no small-angle formula.

The drape tester (Cusick 1968, BS 5058, ISO 9073-9) lays a specimen disc of radius R on a support disc
of radius r and measures the shadow it casts from above: ``DC = (A_shadow - pi r^2) / (pi R^2 - pi r^2)``,
1 for a sheet that stays flat, 0 for one that hangs straight down; the number of folds is read from the
outline of the shadow. The functions here take a cloth as plain ``(x, triangles)`` arrays.
"""

import functools
import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_bvp
from scipy.ndimage import gaussian_filter1d
from scipy.optimize import brentq
from scipy.signal import find_peaks

from clothsim.core.types import FloatArray, IndexArray, Vec3Array, frozen

ELASTICA_TOLERANCE = 1e-8
"""Relative collocation residual that ``solve_bvp`` must reach [-]."""

ELASTICA_SAMPLES = 2001
"""Points along the strip, evenly spaced in arc length, at which ``elastica`` reports the solution."""

CONTINUATION_START = 1.0
"""Largest Gamma [-] solved directly from the small-deflection solution; above it Gamma doubles per step."""

GAMMA_RANGE = (1e-3, 1e4)
"""Gamma [-] over which ``gamma_from_tip`` inverts the chord angle (about 0.007 to 89.2 degrees)."""

DEFAULT_CELLS_PER_RADIUS = 200
"""Shadow pixels per specimen radius when no pixel size is given."""

FOLD_SMOOTHING = 2.0
"""Standard deviation [deg] of the circular Gaussian that smooths the shadow outline before counting folds."""

FOLD_RELATIVE_PROMINENCE = 0.1
"""A fold's peak must stand out of the outline by this fraction of (max rho - min rho)."""

FOLD_ABSOLUTE_PROMINENCE = 0.02
"""...and by this fraction of the mean outline radius, so that a round (unfolded) outline has no folds."""


# heavy elastica


@dataclass(frozen=True)
class Elastica:
    """The shape of a clamped strip of unit length under its own weight, with read-only arrays.

    Lengths are in units of the strip length L: multiply by L [m] for a real strip.

    Attributes:
        gamma: Gamma = w L^3 / B [-].
        s: Arc length from the clamp, evenly spaced on [0, 1], shape (n,).
        theta: Downward angle of the strip from the horizontal [rad], shape (n,).
        curvature: d theta / ds, in units of 1 / L, shape (n,).
        x: Horizontal distance from the clamp, shape (n,).
        z: Height relative to the clamp, negative downwards, shape (n,).
    """

    gamma: float
    s: FloatArray
    theta: FloatArray
    curvature: FloatArray
    x: FloatArray
    z: FloatArray

    @property
    def tip(self) -> tuple[float, float]:
        """Return the free end ``(x, z)`` in units of L (z < 0 below the clamp)."""
        return float(self.x[-1]), float(self.z[-1])


def _elastica_rhs(s: np.ndarray, y: np.ndarray, gamma: float) -> np.ndarray:
    """y = (theta, theta', x, z): theta'' = -Gamma (1 - s) cos theta, x' = cos theta, z' = -sin theta."""
    theta = y[0]
    return np.vstack([y[1], -gamma * (1.0 - s) * np.cos(theta), np.cos(theta), -np.sin(theta)])


def _elastica_jacobian(s: np.ndarray, y: np.ndarray, gamma: float) -> np.ndarray:
    """Return d rhs / d y, shape (4, 4, m)."""
    theta = y[0]
    jacobian = np.zeros((4, 4, s.size))
    jacobian[0, 1] = 1.0
    jacobian[1, 0] = gamma * (1.0 - s) * np.sin(theta)
    jacobian[2, 0] = -np.sin(theta)
    jacobian[3, 0] = -np.cos(theta)
    return jacobian


def _elastica_boundary(y_clamp: np.ndarray, y_tip: np.ndarray) -> np.ndarray:
    """Clamped and horizontal at s = 0 (theta = x = z = 0), moment-free at the tip (theta' = 0)."""
    return np.array([y_clamp[0], y_tip[1], y_clamp[2], y_clamp[3]])


_BOUNDARY_JACOBIAN = (np.diag([1.0, 0.0, 1.0, 1.0]), np.diag([0.0, 1.0, 0.0, 0.0]))


def _solve_elastica(gamma: float, s: np.ndarray, y: np.ndarray):
    solution = solve_bvp(
        lambda s, y: _elastica_rhs(s, y, gamma),
        _elastica_boundary,
        s,
        y,
        fun_jac=lambda s, y: _elastica_jacobian(s, y, gamma),
        bc_jac=lambda y_clamp, y_tip: _BOUNDARY_JACOBIAN,
        tol=ELASTICA_TOLERANCE,
        bc_tol=ELASTICA_TOLERANCE,
        max_nodes=200_000,
    )
    if solution.status != 0:
        raise RuntimeError(f"heavy elastica at Gamma = {gamma:g} did not converge: {solution.message}")
    return solution


def _small_deflection(gamma: float) -> tuple[np.ndarray, np.ndarray]:
    """Return ``(s, y)`` of the linear cantilever under uniform load, theta'' = -Gamma (1 - s), drop Gamma / 8."""
    s = np.linspace(0.0, 1.0, 51)
    theta = gamma * (1.0 - (1.0 - s) ** 3) / 6.0
    z = -gamma * (s - (1.0 - (1.0 - s) ** 4) / 4.0) / 6.0
    return s, np.vstack([theta, gamma * (1.0 - s) ** 2 / 2.0, s, z])


@functools.lru_cache(maxsize=64)
def _continuation_rung(k: int):
    """Return the ``solve_bvp`` solution at Gamma = CONTINUATION_START 2^k, each rung started from the one below."""
    gamma = CONTINUATION_START * 2.0**k
    if k == 0:
        return _solve_elastica(gamma, *_small_deflection(gamma))
    below = _continuation_rung(k - 1)
    return _solve_elastica(gamma, below.x, below.y)


@functools.lru_cache(maxsize=256)
def elastica(gamma: float) -> Elastica:
    """Solve the heavy elastica ``B theta''(s) + w (L - s) cos theta = 0`` of a strip clamped at s = 0.

    In units of L: ``theta'' = -Gamma (1 - s) cos theta``, ``theta(0) = 0``, ``theta'(1) = 0``, with
    ``x' = cos theta``, ``z' = -sin theta`` from the clamp. Gamma up to CONTINUATION_START is solved from
    the small-deflection solution; larger Gamma by continuation, doubling Gamma from CONTINUATION_START
    with each solution the initial guess of the next, then one step to ``gamma``. Results are cached.

    Args:
        gamma: Gamma = w L^3 / B [-], > 0.

    Returns:
        The strip shape sampled at ELASTICA_SAMPLES points.

    Raises:
        ValueError: If gamma is not positive and finite.
    """
    gamma = float(gamma)
    if not (gamma > 0.0 and math.isfinite(gamma)):
        raise ValueError(f"Gamma = w L^3 / B must be positive and finite, got {gamma!r}")
    if gamma <= CONTINUATION_START:
        solution = _solve_elastica(gamma, *_small_deflection(gamma))
    else:
        start = _continuation_rung(int(math.floor(math.log2(gamma / CONTINUATION_START))))
        solution = _solve_elastica(gamma, start.x, start.y)
    s = np.linspace(0.0, 1.0, ELASTICA_SAMPLES)
    theta, curvature, x, z = solution.sol(s)
    return Elastica(
        gamma=gamma,
        s=frozen(s, np.float64),
        theta=frozen(theta, np.float64),
        curvature=frozen(curvature, np.float64),
        x=frozen(x, np.float64),
        z=frozen(z, np.float64),
    )


def cantilever_tip(gamma: float) -> tuple[float, float]:
    """Return the tip of the hanging strip as ``(x_tip / L, drop / L)`` [-], drop > 0 below the clamp."""
    x_tip, z_tip = elastica(gamma).tip
    return x_tip, -z_tip


def chord_angle(gamma: float) -> float:
    """Return the angle [deg] below the horizontal of the chord from the clamp to the tip, atan(drop / x_tip)."""
    x_tip, drop = cantilever_tip(gamma)
    return math.degrees(math.atan2(drop, x_tip))


def gamma_from_tip(x_tip_over_L: float, drop_over_L: float) -> float:
    """Return the Gamma [-] whose elastica has the chord angle of the measured tip.

    The chord angle rises monotonically with Gamma, so it alone fixes Gamma (the lab's reading, which does
    not need the strip to be inextensible); Brent's method finds it on log Gamma within GAMMA_RANGE.

    Args:
        x_tip_over_L: Horizontal distance of the tip from the clamp over the strip length [-].
        drop_over_L: Drop of the tip below the clamp over the strip length [-].

    Raises:
        ValueError: If the chord angle lies outside what Gamma in GAMMA_RANGE gives.
    """
    angle = math.degrees(math.atan2(drop_over_L, x_tip_over_L))
    low, high = (math.log(g) for g in GAMMA_RANGE)
    angle_low, angle_high = chord_angle(GAMMA_RANGE[0]), chord_angle(GAMMA_RANGE[1])
    if not angle_low <= angle <= angle_high:
        raise ValueError(
            f"chord angle {angle:.4g} deg is outside {angle_low:.3g}..{angle_high:.3g} deg "
            f"(Gamma {GAMMA_RANGE[0]:g}..{GAMMA_RANGE[1]:g})"
        )
    log_gamma = brentq(lambda g: chord_angle(math.exp(g)) - angle, low, high, xtol=1e-10, rtol=1e-12)
    return math.exp(log_gamma)


def bending_length_from_tip(length: float, x_tip: float, drop: float) -> float:
    """Return the bending length ``c = (B / w)^(1/3) = L / Gamma^(1/3)`` [m] of a cantilever reading.

    Args:
        length: Overhanging strip length L [m].
        x_tip: Horizontal distance of the tip from the clamp [m].
        drop: Drop of the tip below the clamp [m], > 0.
    """
    return length / gamma_from_tip(x_tip / length, drop / length) ** (1.0 / 3.0)


@dataclass(frozen=True)
class CantileverMeasurement:
    """What the cantilever test reads off a clamped strip.

    Attributes:
        free_length: Overhang L from the clamp line to the tip line, at rest [m].
        x_tip: Horizontal distance of the tip line's centre from the clamp line's [m].
        drop: Drop of the tip below the clamp [m].
        chord_angle: atan(drop / x_tip) [deg].
        gamma: The elastica parameter ``w L^3 / B`` of that chord angle [-].
        bending_length: ``c = L / Gamma^(1/3)`` [m].
    """

    free_length: float
    x_tip: float
    drop: float
    chord_angle: float
    gamma: float
    bending_length: float


def measure_cantilever(
    x: Vec3Array, x_rest: Vec3Array, pinned: IndexArray, grid_resolution: tuple[int, int], gravity: FloatArray
) -> CantileverMeasurement:
    """Read a cantilever test off a grid strip clamped by its first columns (i <= k) and overhanging along i.

    Two pinned columns hold the slope at zero at their midline, which is therefore the clamp of the
    discrete strip (the slope there is a centred difference: second-order accurate, where taking the
    last pinned column would make L half a cell short); with one pinned column the clamp is that
    column. The tip line is the column i = nx - 1; positions are averaged across the strip (over j).

    Raises:
        ValueError: If the pins are not whole leading columns, or the chord angle cannot be inverted.
    """
    nx, ny = grid_resolution
    columns = np.unique(np.asarray(pinned) % nx)
    if len(columns) == 0 or not np.array_equal(columns, np.arange(len(columns))) or len(pinned) != len(columns) * ny:
        raise ValueError("a cantilever is clamped by whole leading columns: pin i:0-K")
    rows = np.arange(ny) * nx
    clamp_columns = rows[:, None] + columns[-2:]
    tip_column = rows + nx - 1
    clamp, tip = x[clamp_columns].mean(axis=(0, 1)), x[tip_column].mean(axis=0)
    length = float(np.linalg.norm(x_rest[tip_column].mean(axis=0) - x_rest[clamp_columns].mean(axis=(0, 1))))
    down = np.asarray(gravity, dtype=np.float64) / np.linalg.norm(gravity)
    offset = tip - clamp
    drop = float(offset @ down)
    x_tip = float(np.linalg.norm(offset - drop * down))
    gamma = gamma_from_tip(x_tip / length, drop / length)
    return CantileverMeasurement(
        free_length=length, x_tip=x_tip, drop=drop, chord_angle=math.degrees(math.atan2(drop, x_tip)),
        gamma=gamma, bending_length=length / gamma ** (1.0 / 3.0),
    )  # fmt: skip


# drape shadow


def _edge_x(a: np.ndarray, b: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Return x [m] where the edge from a to b (a below b) crosses height y; a.x where the edge is flat."""
    height = b[:, 1] - a[:, 1]
    t = np.divide(y - a[:, 1], height, out=np.zeros_like(y), where=height > 0.0)
    return a[:, 0] + t * (b[:, 0] - a[:, 0])


def shadow_mask(x: Vec3Array, triangles: IndexArray, *, cell: float) -> tuple[np.ndarray, np.ndarray]:
    """Rasterise the triangles projected on the xy plane on a grid of square pixels.

    Pixel (i, j) has its centre at ``((j + 0.5) cell, (i + 0.5) cell)`` on a grid anchored at the origin,
    so the answer does not depend on the mesh's extent; it is in the shadow when its centre lies in (or on
    the edge of) any triangle. Each triangle is cut into pixel rows; each row covers a run of pixels,
    marked with +1 / -1 at its ends and summed along the row, so overlapping layers count once.

    Args:
        x: Particle positions [m], shape (N, 3).
        triangles: Vertex indices, shape (T, 3).
        cell: Pixel size [m].

    Returns:
        ``(mask, corner)``: mask of shape (rows, columns), bool, and the (row, column) index of its
        first pixel, shape (2,), int64.
    """
    if not cell > 0.0:
        raise ValueError(f"pixel size must be positive, got {cell!r}")
    corners = np.asarray(x, dtype=np.float64)[np.asarray(triangles, dtype=np.int64)][:, :, :2] / cell - 0.5
    if corners.shape[0] == 0:
        return np.zeros((0, 0), bool), np.zeros(2, np.int64)
    # corners in pixel units, sorted bottom to top
    corners = np.take_along_axis(corners, np.argsort(corners[:, :, 1], axis=1, kind="stable")[:, :, None], axis=1)
    bottom, middle, top = corners[:, 0], corners[:, 1], corners[:, 2]

    # one entry per (triangle, pixel row)
    row_first = np.ceil(bottom[:, 1]).astype(np.int64)
    row_count = np.maximum(np.floor(top[:, 1]).astype(np.int64) - row_first + 1, 0)
    row_count[top[:, 1] == bottom[:, 1]] = 0  # no area
    triangle = np.repeat(np.arange(len(corners)), row_count)
    row = row_first[triangle] + np.arange(triangle.size) - np.repeat(np.cumsum(row_count) - row_count, row_count)
    y = row.astype(np.float64)
    b, m, t = bottom[triangle], middle[triangle], top[triangle]
    x_long = _edge_x(b, t, y)
    x_short = np.where(y < m[:, 1], _edge_x(b, m, y), _edge_x(m, t, y))
    column_first = np.ceil(np.minimum(x_long, x_short)).astype(np.int64)
    column_last = np.floor(np.maximum(x_long, x_short)).astype(np.int64)
    run = column_last >= column_first
    row, column_first, column_last = row[run], column_first[run], column_last[run]
    if row.size == 0:
        return np.zeros((0, 0), bool), np.zeros(2, np.int64)

    # runs summed along rows
    corner = np.array([row.min(), column_first.min()])
    shape = (int(row.max() - corner[0] + 1), int(column_last.max() - corner[1] + 2))
    starts = (row - corner[0]) * shape[1] + (column_first - corner[1])
    ends = (row - corner[0]) * shape[1] + (column_last + 1 - corner[1])
    count = np.bincount(starts, minlength=shape[0] * shape[1]) - np.bincount(ends, minlength=shape[0] * shape[1])
    mask = np.cumsum(count.reshape(shape), axis=1) > 0
    return mask[:, :-1], corner


def shadow_area(x: Vec3Array, triangles: IndexArray, *, cell: float) -> float:
    """Return the area [m^2] of the union of the triangles projected along z (pixel size ``cell`` [m])."""
    mask, _ = shadow_mask(x, triangles, cell=cell)
    return float(np.count_nonzero(mask)) * cell * cell


def drape_coefficient(
    x: Vec3Array,
    triangles: IndexArray,
    *,
    support_radius: float,
    specimen_radius: float,
    cell: float | None = None,
) -> float:
    """Return the Cusick drape coefficient ``DC = (A_shadow - pi r^2) / (pi R^2 - pi r^2)`` [-].

    Args:
        x: Particle positions [m], shape (N, 3).
        triangles: Vertex indices, shape (T, 3).
        support_radius: Radius r of the support disc [m].
        specimen_radius: Radius R of the flat specimen [m], > r.
        cell: Pixel size [m]; R / DEFAULT_CELLS_PER_RADIUS when None.
    """
    cell = specimen_radius / DEFAULT_CELLS_PER_RADIUS if cell is None else cell
    return _drape_coefficient(shadow_area(x, triangles, cell=cell), support_radius, specimen_radius)


def _drape_coefficient(area: float, support_radius: float, specimen_radius: float) -> float:
    if not 0.0 <= support_radius < specimen_radius:
        raise ValueError(f"need 0 <= support radius < specimen radius, got {support_radius!r}, {specimen_radius!r}")
    support = math.pi * support_radius**2
    return (area - support) / (math.pi * specimen_radius**2 - support)


# fold count


def outline_radius(
    mask: np.ndarray, corner: np.ndarray, *, cell: float, center_xy: tuple[float, float] = (0.0, 0.0), bins: int = 360
) -> FloatArray:
    """Return rho [m], the largest distance from ``center_xy`` of a shadow pixel in each angular bin.

    Bin k spans the angles ``[-pi + 2 pi k / bins, -pi + 2 pi (k + 1) / bins)``; a bin with no pixel is
    filled in by circular linear interpolation from its neighbours.

    Args:
        mask: Shadow mask from ``shadow_mask``, shape (rows, columns), bool.
        corner: Its first pixel's (row, column), shape (2,).
        cell: Pixel size [m] the mask was made with.
        center_xy: Centre [m] of the outline (the support disc's axis).
        bins: Number of angular bins.

    Returns:
        rho, shape (bins,).
    """
    rows, columns = np.nonzero(mask)
    px = (columns + corner[1] + 0.5) * cell - center_xy[0]
    py = (rows + corner[0] + 0.5) * cell - center_xy[1]
    angle_bin = np.minimum(((np.arctan2(py, px) + np.pi) * (bins / (2 * np.pi))).astype(np.int64), bins - 1)
    rho = np.full(bins, -1.0)
    np.maximum.at(rho, angle_bin, np.hypot(px, py))
    filled = rho >= 0.0
    if not filled.any():
        return np.zeros(bins)
    if not filled.all():
        k = np.arange(bins)
        rho = np.interp(k, k[filled], rho[filled], period=bins)
    return rho


def count_folds(rho: FloatArray) -> int:
    """Return the number of folds in a closed outline rho(angle) [m] sampled over a full turn.

    rho is smoothed by a circular Gaussian of FOLD_SMOOTHING degrees; a fold is a local maximum whose
    prominence exceeds both FOLD_RELATIVE_PROMINENCE (max rho - min rho) and FOLD_ABSOLUTE_PROMINENCE
    times the mean radius. Peaks are found on three copies of the outline end to end, and those of the
    middle copy counted, so that folds across the seam of the angle and their prominences are correct.
    """
    bins = rho.size
    smooth = gaussian_filter1d(np.asarray(rho, dtype=np.float64), FOLD_SMOOTHING * bins / 360.0, mode="wrap")
    threshold = max(FOLD_RELATIVE_PROMINENCE * (smooth.max() - smooth.min()), FOLD_ABSOLUTE_PROMINENCE * smooth.mean())
    if threshold <= 0.0:
        return 0
    peaks, _ = find_peaks(np.tile(smooth, 3), prominence=threshold)
    return int(np.count_nonzero((peaks >= bins) & (peaks < 2 * bins)))


def _default_cell(x: Vec3Array, center_xy: tuple[float, float]) -> float:
    reach = float(np.max(np.hypot(x[:, 0] - center_xy[0], x[:, 1] - center_xy[1]), initial=0.0))
    if not reach > 0.0:
        raise ValueError("cannot choose a pixel size for a cloth of no extent; pass cell")
    return reach / DEFAULT_CELLS_PER_RADIUS


def fold_count(
    x: Vec3Array,
    triangles: IndexArray,
    *,
    center_xy: tuple[float, float] = (0.0, 0.0),
    cell: float | None = None,
    bins: int = 360,
) -> int:
    """Return the number of folds in the outline of the cloth's shadow (see ``count_folds``).

    Args:
        x: Particle positions [m], shape (N, 3).
        triangles: Vertex indices, shape (T, 3).
        center_xy: Axis of the support disc [m].
        cell: Pixel size [m]; the farthest particle's distance from the axis / DEFAULT_CELLS_PER_RADIUS
            when None.
        bins: Number of angular bins of the outline.
    """
    x = np.asarray(x, dtype=np.float64)
    cell = _default_cell(x, center_xy) if cell is None else cell
    mask, corner = shadow_mask(x, triangles, cell=cell)
    return count_folds(outline_radius(mask, corner, cell=cell, center_xy=center_xy, bins=bins))


# Cusick measurement


@dataclass(frozen=True)
class DrapeMeasurement:
    """What a Cusick drape tester reads off a draped specimen.

    Attributes:
        drape_coefficient: DC = (A_shadow - pi r^2) / (pi R^2 - pi r^2) [-].
        fold_count: Number of folds in the shadow's outline.
        shadow_area: Projected area A_shadow [m^2].
    """

    drape_coefficient: float
    fold_count: int
    shadow_area: float


def measure_drape(
    x: Vec3Array,
    triangles: IndexArray,
    *,
    support_radius: float,
    specimen_radius: float,
    center_xy: tuple[float, float] = (0.0, 0.0),
    cell: float | None = None,
) -> DrapeMeasurement:
    """Return the drape coefficient, fold count and shadow area of a specimen, from one rasterised shadow.

    Args:
        x: Particle positions [m], shape (N, 3).
        triangles: Vertex indices, shape (T, 3).
        support_radius: Radius r of the support disc [m].
        specimen_radius: Radius R of the flat specimen [m], > r.
        center_xy: Axis of the support disc [m].
        cell: Pixel size [m]; R / DEFAULT_CELLS_PER_RADIUS when None.
    """
    cell = specimen_radius / DEFAULT_CELLS_PER_RADIUS if cell is None else cell
    mask, corner = shadow_mask(x, triangles, cell=cell)
    area = float(np.count_nonzero(mask)) * cell * cell
    return DrapeMeasurement(
        drape_coefficient=_drape_coefficient(area, support_radius, specimen_radius),
        fold_count=count_folds(outline_radius(mask, corner, cell=cell, center_xy=center_xy)),
        shadow_area=area,
    )
