"""External forces: wind on triangles (the original normal rule, or aerodynamic drag and lift) and
linear air drag on particles.

Forces are frozen dataclasses packed into flat arrays (``pack_forces``); ``external_force`` gathers
the force on one particle from its incident triangles inside the solver kernels, so there are no
atomics and no scratch buffers.
"""

from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numba import njit, prange

FORCE_PARAM_WIDTH = 12
KIND_WIND_NORMAL = 0
KIND_WIND_AERODYNAMIC = 1
KIND_DRAG = 2
GUST_MODES = 8
GUST_WIDTH = 5  # direction (3), frequency factor, phase


@dataclass(frozen=True)
class Gust:
    """Seeded random turbulence added to the wind.

    The gust velocity is ``amplitude * sum_k a_k d_k sin(2 pi f_k (t - x . w_hat / |w|) / period + phi_k)``
    over GUST_MODES modes with random unit directions d_k, frequency factors f_k in [0.5, 1.5] and
    phases phi_k, ``a_k = sqrt(2 / GUST_MODES)`` so that its RMS magnitude is ``amplitude``; gusts
    travel downwind at the mean wind speed.

    Attributes:
        amplitude: RMS gust speed [m/s].
        period: Typical time between gusts [s].
        seed: Seed of the random modes.
    """

    amplitude: float
    period: float = 1.0
    seed: int = 0

    def modes(self) -> np.ndarray:
        """Return the (GUST_MODES, GUST_WIDTH) mode table drawn from ``seed``."""
        rng = np.random.default_rng(self.seed)
        directions = rng.normal(size=(GUST_MODES, 3))
        directions /= np.linalg.norm(directions, axis=1, keepdims=True)
        return np.column_stack([directions, rng.uniform(0.5, 1.5, GUST_MODES), rng.uniform(0.0, 2 * np.pi, GUST_MODES)])


@dataclass(frozen=True)
class ForceWind:
    """Wind, per triangle, from its normal.

    ``model = "normal"`` is the original rule: each triangle with ``n = (b - a) x (c - a)`` adds
    ``strength * unit(n) * dot(n, wind)`` [N] to each of its three points (strength in [N s/m^3]).

    ``model = "aerodynamic"`` is a flat-plate model on the air velocity relative to the triangle,
    ``u = wind - mean(v_a, v_b, v_c)``, with unit normal n, area A and ``c = u . n / |u|``:
    drag ``1/2 rho C_d A |u . n| u`` along the flow (projected area) and lift
    ``1/2 rho C_l A |u|^2 c (n - c u / |u|)`` across it, a third on each corner. A sheet falling face
    down reaches ``v_t = sqrt(2 rho_A g / (rho C_d))``.

    Attributes:
        velocity: Mean wind velocity [m/s].
        model: "aerodynamic" or "normal".
        strength: Factor of the normal model [N s/m^3].
        air_density: rho [kg/m^3].
        drag_coefficient: C_d [-].
        lift_coefficient: C_l [-].
        gust: Optional turbulence.
    """

    velocity: tuple[float, float, float] = (0.0, 0.0, 0.0)
    model: str = "aerodynamic"
    strength: float = 1.0
    air_density: float = 1.2
    drag_coefficient: float = 1.2
    lift_coefficient: float = 0.5
    gust: Gust | None = None
    kind_of: ClassVar[dict[str, int]] = {"normal": KIND_WIND_NORMAL, "aerodynamic": KIND_WIND_AERODYNAMIC}

    def __post_init__(self) -> None:
        if self.model not in self.kind_of:
            raise ValueError(f"wind model must be one of {', '.join(self.kind_of)}, got {self.model!r}")

    @property
    def kind(self) -> int:
        return self.kind_of[self.model]


@dataclass(frozen=True)
class ForceDrag:
    """Linear air drag on every particle, ``f = -coefficient v``.

    Attributes:
        coefficient: Drag per particle [N s/m].
    """

    coefficient: float
    kind: ClassVar[int] = KIND_DRAG


Force = ForceWind | ForceDrag


def pack_forces(forces: tuple[Force, ...]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Return ``(kind (F,) int32, params (F, FORCE_PARAM_WIDTH), gust modes (G, GUST_WIDTH))``.

    Wind params: velocity (3), strength, air density, C_d, C_l, gust amplitude, gust period, first
    gust row (-1 for none). Drag params: coefficient.
    """
    kinds = np.array([force.kind for force in forces], dtype=np.int32)
    params = np.zeros((len(forces), FORCE_PARAM_WIDTH))
    gusts = []
    for f, force in enumerate(forces):
        if isinstance(force, ForceDrag):
            params[f, 0] = force.coefficient
            continue
        params[f, :3] = force.velocity
        params[f, 3:7] = force.strength, force.air_density, force.drag_coefficient, force.lift_coefficient
        params[f, 9] = -1.0
        if force.gust is not None:
            params[f, 7:10] = force.gust.amplitude, force.gust.period, GUST_MODES * len(gusts)
            gusts.append(force.gust.modes())
    modes = np.concatenate(gusts) if gusts else np.zeros((0, GUST_WIDTH))
    return kinds, params, modes


@njit(cache=True, inline="always")
def wind_at(params, gusts, px, py, pz, t):
    """Return the wind velocity [m/s] at point p [m] and time t [s]."""
    wx, wy, wz = params[0], params[1], params[2]
    first = int(params[9])
    if first < 0:
        return wx, wy, wz
    speed = np.sqrt(wx * wx + wy * wy + wz * wz)
    delay = (px * wx + py * wy + pz * wz) / (speed * speed) if speed > 0.0 else 0.0
    scale = params[7] * np.sqrt(2.0 / GUST_MODES)
    for k in range(first, first + GUST_MODES):
        wave = scale * np.sin(2.0 * np.pi * gusts[k, 3] * (t - delay) / params[8] + gusts[k, 4])
        wx += wave * gusts[k, 0]
        wy += wave * gusts[k, 1]
        wz += wave * gusts[k, 2]
    return wx, wy, wz


@njit(cache=True)
def triangle_wind_force(kind, params, gusts, x, v, a, b, c, t):
    """Return the wind force [N] that triangle (a, b, c) puts on each of its corners."""
    ex, ey, ez = x[b, 0] - x[a, 0], x[b, 1] - x[a, 1], x[b, 2] - x[a, 2]
    fx, fy, fz = x[c, 0] - x[a, 0], x[c, 1] - x[a, 1], x[c, 2] - x[a, 2]
    nx, ny, nz = ey * fz - ez * fy, ez * fx - ex * fz, ex * fy - ey * fx  # twice the area
    double_area = np.sqrt(nx * nx + ny * ny + nz * nz)
    if double_area == 0.0:
        return 0.0, 0.0, 0.0
    ux, uy, uz = nx / double_area, ny / double_area, nz / double_area
    cx = (x[a, 0] + x[b, 0] + x[c, 0]) / 3.0
    cy = (x[a, 1] + x[b, 1] + x[c, 1]) / 3.0
    cz = (x[a, 2] + x[b, 2] + x[c, 2]) / 3.0
    wx, wy, wz = wind_at(params, gusts, cx, cy, cz, t)
    if kind == KIND_WIND_NORMAL:
        scale = params[3] * (nx * wx + ny * wy + nz * wz)
        return scale * ux, scale * uy, scale * uz
    # aerodynamic: relative air velocity
    rx = wx - (v[a, 0] + v[b, 0] + v[c, 0]) / 3.0
    ry = wy - (v[a, 1] + v[b, 1] + v[c, 1]) / 3.0
    rz = wz - (v[a, 2] + v[b, 2] + v[c, 2]) / 3.0
    speed = np.sqrt(rx * rx + ry * ry + rz * rz)
    if speed == 0.0:
        return 0.0, 0.0, 0.0
    half_rho_area = 0.25 * params[4] * double_area  # 1/2 rho A
    normal_speed = rx * ux + ry * uy + rz * uz
    drag = half_rho_area * params[5] * abs(normal_speed)
    lift = half_rho_area * params[6] * normal_speed
    cosine = normal_speed / speed
    # lift = lift * (|u| n - c u)
    return (
        (drag * rx + lift * (speed * ux - cosine * rx)) / 3.0,
        (drag * ry + lift * (speed * uy - cosine * ry)) / 3.0,
        (drag * rz + lift * (speed * uz - cosine * rz)) / 3.0,
    )


@njit(cache=True, inline="always")
def external_force(p, x, v, t, triangles, vertex_triangle_offset, vertex_triangle, force_kind, force_params, gusts):
    """Return the external force on particle p [N]: wind from its incident triangles, and drag."""
    fx = 0.0
    fy = 0.0
    fz = 0.0
    for f in range(force_kind.shape[0]):
        kind = force_kind[f]
        if kind == KIND_DRAG:
            fx -= force_params[f, 0] * v[p, 0]
            fy -= force_params[f, 0] * v[p, 1]
            fz -= force_params[f, 0] * v[p, 2]
            continue
        for entry in range(vertex_triangle_offset[p], vertex_triangle_offset[p + 1]):
            tri = vertex_triangle[entry]
            gx, gy, gz = triangle_wind_force(
                kind, force_params[f], gusts, x, v, triangles[tri, 0], triangles[tri, 1], triangles[tri, 2], t
            )
            fx += gx
            fy += gy
            fz += gz
    return fx, fy, fz


@njit(cache=True, parallel=True)
def inertial_prediction(x, v, x_hat, x_start, inv_mass, gravity, triangles, vertex_triangle_offset,
                        vertex_triangle, force_kind, force_params, force_gusts, damping, t, dt):  # fmt: skip
    """Backward Euler's inertial prediction ``x_hat = x + (dt v + dt^2 (g + f_ext / m)) / (1 + c dt)`` and its
    iterations' start ``x_start = x + dt v / (1 + c dt)`` [m], with the external forces at the step's start.

    Kinematic particles (pins, handles) move by dt v in both, undamped. The start leaves gravity out: x_hat
    itself strains the cloth next to its pins by dt^2 g, which the iterations would first have to undo.
    """
    damp = 1.0 / (1.0 + damping * dt)
    for p in prange(x.shape[0]):
        w = inv_mass[p]
        if w == 0.0:
            for k in range(3):
                x_hat[p, k] = x_start[p, k] = x[p, k] + dt * v[p, k]
            continue
        fx, fy, fz = 0.0, 0.0, 0.0
        if force_kind.shape[0]:
            fx, fy, fz = external_force(p, x, v, t, triangles, vertex_triangle_offset, vertex_triangle,
                                        force_kind, force_params, force_gusts)  # fmt: skip
        x_hat[p, 0] = x[p, 0] + (dt * v[p, 0] + dt * dt * (gravity[0] + w * fx)) * damp
        x_hat[p, 1] = x[p, 1] + (dt * v[p, 1] + dt * dt * (gravity[1] + w * fy)) * damp
        x_hat[p, 2] = x[p, 2] + (dt * v[p, 2] + dt * dt * (gravity[2] + w * fz)) * damp
        for k in range(3):
            x_start[p, k] = x[p, k] + dt * v[p, k] * damp
