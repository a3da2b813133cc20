"""Vertex Block Descent (VBD): Gauss-Seidel over vertices, one 3 x 3 Newton step each, on the incremental potential."""

import math
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np
from numba import njit, prange, uintp

from clothsim.sim.bending import bend_vector
from clothsim.sim.collision import CollisionPass
from clothsim.sim.contacts import finish_step
from clothsim.sim.elastic import corner_row
from clothsim.sim.forces import inertial_prediction
from clothsim.sim.hessian import tensile_part
from clothsim.sim.membrane import deformation_gradient, green_strain, membrane_stress, strain_gradient_row
from clothsim.sim.model import Model
from clothsim.sim.residual import (
    DEFAULT_MAX_ITERATIONS,
    DEFAULT_TOLERANCE,
    ConvergenceTally,
    check_convergence_settings,
    potential_residual,
    weight_norm,
)
from clothsim.sim.state import State, update_collider_poses

# Below this many particles the sweeps run in one thread: a parallel region per colour costs more than its work.
# Measured on 2 cores, 7 colours, min of 5 (a quiet machine): 100 particles 40 us a sweep serial, 49 parallel;
# 1024: 494 and 611, or 680 and 447; 4096: 3160 and 1350. A parallel region stalls for milliseconds when another
# process holds a core: the default scene (1024 particles, 30 frames) ran at 7.7 steps/s serial, 0.6 parallel.
SERIAL_BELOW = 2048


@dataclass(frozen=True)
class SolverVBD:
    """VBD: x' minimises backward Euler's incremental potential, one vertex at a time.

    Per step of size dt, as ``implicit_euler``: x' minimises ``Phi(y) = |y - x_hat|^2_M' / (2 dt^2) + E(y)``
    with ``M' = (1 + c dt) M``, ``x_hat = x + (dt v + dt^2 (g + f_ext / m)) / (1 + c dt)`` and E the
    springs, membrane and bending energy. Vertex Block Descent (Chen, Macklin, Kavan, Yuksel 2024,
    "Vertex Block Descent", ACM TOG 43(4)) minimises Phi by Gauss-Seidel over the particles: each free
    particle i takes one Newton step on Phi restricted to x_i,
    ``x_i += H_i^-1 f_i``, ``f_i = -M'_i (x_i - x_hat_i) / dt^2 + f_elastic,i``,
    ``H_i = M'_i I / dt^2 + sum of i's diagonal element blocks`` [N/m], every block positive semi-definite
    as in ``clothsim.sim.hessian`` (springs ``k (n n^T + max(0, 1 - L0/L)(I - n n^T))``, membrane
    Gauss-Newton ``A J^T C J`` plus the tensile geometric term, bending ``k K_i^2 I``). The particles are
    coloured so that no two of one colour share a spring, triangle or bending element (``vertex_colours``,
    7 colours on a grid); a sweep updates the colours in turn, the particles of one colour in parallel
    (in one thread below ``SERIAL_BELOW`` particles). Pinned particles never move. Then
    ``v' = (x' - x) / dt`` and contact exactly as implicit_euler (swept against each collider, projected
    out, Coulomb friction), then the ``collisions`` pass.

    Initial guess: ``x + dt v / (1 + c dt)``, implicit_euler's. On the denim ``cantilever`` (8 frames,
    4-7 steps a frame, sweeping to 1e-3) it needed 5,970 sweeps a step on average, x_hat 11,870 (it
    strains the cloth next to its pins by dt^2 g, which the sweeps must first undo) and the paper's
    adaptive ``x + dt v + dt^2 a~`` (gravity's component along the last step's acceleration, clamped
    to [0, |g|]) 6,970.

    Convergence: auto mode (``iterations = None``) sweeps until ``potential_residual`` (``|grad Phi| /
    |M g|``, the measure xpbd and implicit_euler share) is below ``tolerance``, at most ``max_iterations``
    sweeps; a residual costs about one sweep, so it is evaluated after 1 and 2 sweeps and then where the
    rate between the last two evaluations predicts the tolerance (``_next_check``). A fixed
    ``iterations`` sweeps that many and evaluates the residual once a frame, to report it. Each step is
    recorded in a ``ConvergenceTally`` (``convergence``). One step at tolerance 1e-8 lands within 2e-11 m (continuum
    grid) and 4e-11 m (springs grid) of implicit_euler's at 1e-10 (tests/solvers/test_vbd.py), after
    474 and 308 sweeps on those 8 x 7 grids at dt = 1/60 s. Vertex Gauss-Seidel converges slowly where
    a stiff membrane carries soft bending: the low, bending modes couple across the whole strip while
    each sweep moves information one stencil further. The denim cantilever needs about 5,000 sweeps a
    step to reach 1e-3, so at the defaults (50) every step is capped, its residual stays near 1 (the
    imbalance as large as the cloth's weight) and the strip settles over the frames rather than within
    a step: its bending length reads 1.06 of the material's (equilibrium is a fixed point of every
    sweep, so the static reading converges as the strip settles).

    Stability: unconditionally stable: ``H_i`` is symmetric positive definite (the inertia term plus PSD
    blocks), so every vertex step points downhill on Phi restricted to x_i whatever dt; as in the paper
    it is taken in full, without a line search, which could overshoot only where the restricted energy
    curves more than ``H_i`` says (the compressive terms the projection drops); each sweep lowered Phi
    on every tested model (tests/solvers/test_vbd.py). Backward Euler's numerical damping of the highest
    modes applies, and an unconverged step damps more.

    Attributes:
        iterations: Sweeps per step, or None for "auto": sweep until the residual is below ``tolerance``.
        tolerance: Auto mode stops at ``|grad Phi| / |M g|`` below this [-] (``clothsim.sim.residual``).
        max_iterations: Most sweeps per step in auto mode.
    """

    name: ClassVar[str] = "vbd"
    dynamic: ClassVar[bool] = True
    default_model: ClassVar[str] = "continuum"
    min_substeps: ClassVar[int] = 4  # the least steps a frame with solver.substeps = "auto" (sim/steps.py)

    iterations: int | None = None
    tolerance: float = DEFAULT_TOLERANCE
    max_iterations: int = DEFAULT_MAX_ITERATIONS
    _workspace: dict = field(default_factory=dict, init=False, repr=False, compare=False)
    collisions: CollisionPass = field(default_factory=CollisionPass, init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        check_convergence_settings(self.name, self.iterations, self.tolerance, self.max_iterations)

    def step(self, model: Model, state_in: State, state_out: State, dt: float) -> None:
        work = self._workspace_for(model)
        state_out.t = state_in.t + dt
        update_collider_poses(model, state_out)
        x, x_hat, inertia, force = state_out.x, work["x_hat"], work["inertia"], work["force"]
        np.multiply(model.mass, (1.0 + model.damping * dt) / (dt * dt), out=inertia)
        inertial_prediction(state_in.x, state_in.v, x_hat, x, model.inv_mass, model.gravity, model.triangles,
                            model.vertex_triangle_offset, model.vertex_triangle, model.force_kind, model.force_params,
                            model.force_gusts, model.damping, state_in.t, dt)  # fmt: skip
        sweep = _sweeps_serial if model.particle_count < SERIAL_BELOW else _sweeps_parallel
        arguments = (
            x, x_hat, inertia, work["order"], work["offsets"],
            model.neighbour_offset, model.neighbour, model.neighbour_rest_length, model.neighbour_stiffness,
            model.triangles, model.vertex_triangle_offset, model.vertex_triangle,
            model.membrane_dm_inv, model.membrane_area, model.membrane_matrix,
            model.bend_element, model.bend_weight, model.bend_stiffness, model.vertex_bend_offset, model.vertex_bend,
        )  # fmt: skip
        weight = work["weight"]
        if self.iterations is not None:
            sweep(*arguments, self.iterations)
            sweeps = self.iterations
            # a fixed count measures its residual once a frame (ConvergenceTally)
            residual = potential_residual(model, x, x_hat, inertia, force, weight) if work["tally"].first else None
            capped = False
        else:
            sweeps, cap, residual, earlier, earlier_residual = 0, self.max_iterations, math.inf, 0, math.inf
            while True:
                target = _next_check(sweeps, earlier, residual, earlier_residual, self.tolerance, cap)
                earlier, earlier_residual = sweeps, residual
                sweep(*arguments, target - sweeps)
                sweeps = target
                residual = potential_residual(model, x, x_hat, inertia, force, weight)
                if residual < self.tolerance or sweeps >= cap:
                    break
            capped = residual >= self.tolerance
        if residual is not None:
            work["last_residual"] = residual
        work["tally"].add(residual, sweeps, capped)
        finish_step(state_in.x, x, state_out.v, model.inv_mass, dt, model.collider_kind, model.collider_params,
                model.collider_data, state_in.collider_pose, state_out.collider_pose, model.collider_thickness,
                model.collider_friction)  # fmt: skip
        self.collisions.apply(model, state_in, state_out, dt)

    def residual(self, model: Model) -> float:
        """Return the last step's relative residual ``|grad Phi| / |M g|`` [-] before contact."""
        return self._workspace_for(model)["last_residual"]

    def convergence(self, model: Model) -> dict:
        """Return the worst residual, mean sweeps per step and capped steps since the last call, and reset."""
        return self._workspace_for(model)["tally"].take()

    def stable_time_step(self, model: Model) -> float:
        """VBD is unconditionally stable: no limit [s]."""
        return math.inf

    def run_warnings(self, model: Model, frame_dt: float, substeps: int) -> list[str]:
        """VBD has no stability limit on dt (every vertex step descends Phi); it warns about nothing."""
        return []

    def _workspace_for(self, model: Model) -> dict:
        """Return the solver's arrays for ``model``, allocated on its first step."""
        work = self._workspace
        if work.get("model") is not model:
            work.clear()
            order, offsets = vertex_colours(model)
            shape = (model.particle_count, 3)
            work.update(model=model, order=order, offsets=offsets, weight=weight_norm(model),
                        inertia=np.zeros(model.particle_count), x_hat=np.zeros(shape), force=np.zeros(shape),
                        last_residual=0.0,
                        tally=ConvergenceTally())  # fmt: skip
        return work


def _next_check(sweeps: int, earlier: int, residual: float, earlier_residual: float, tolerance: float,
                cap: int) -> int:  # fmt: skip
    """Return after how many sweeps the residual is next evaluated (each evaluation costs about one sweep).

    First after 1 sweep and 2 sweeps; then the residuals at the last two checks give the rate per sweep, and
    the next check is where that rate reaches ``tolerance``, at least one sweep on and at most doubling the
    sweeps so far, or the cap when even that rate misses the tolerance by the cap (Gauss-Seidel's rate is
    fastest in the first sweeps, so the estimate errs towards too few sweeps).
    """
    if sweeps < 2:
        return min(sweeps + 1, cap)
    if 0.0 < residual < earlier_residual:
        rate = math.log(residual / earlier_residual) / (sweeps - earlier)
        needed = sweeps + math.ceil(math.log(tolerance / residual) / rate)
        if needed > cap:
            return cap
        return min(max(needed, sweeps + 1), 2 * sweeps, cap)
    return min(2 * sweeps, cap)


def vertex_colours(model: Model) -> tuple[np.ndarray, np.ndarray]:
    """Colour the free particles greedily so that no two of one colour share a spring, triangle or bending element.

    Returns:
        ``(order, offsets)``, int32: the free particles of colour c are ``order[offsets[c]:offsets[c + 1]]``,
        ascending; pinned particles are left out.
    """
    count = model.particle_count
    element_sets = [model.springs.reshape(-1, 2), model.bend_element.reshape(-1, 4)]
    if model.continuum:
        element_sets.append(model.triangles)
    keys = [np.zeros(0, dtype=np.int64)]
    for elements in element_sets:
        e = elements.astype(np.int64)
        pairs = (e[:, :, None] * count + e[:, None, :]).ravel()
        keys.append(pairs)
    unique = np.unique(np.concatenate(keys))
    rows, columns = np.divmod(unique, count)
    keep = rows != columns
    rows, columns = rows[keep], columns[keep]
    offset = np.zeros(count + 1, dtype=np.int64)
    np.cumsum(np.bincount(rows, minlength=count), out=offset[1:])
    colour = _greedy_vertex_colours(offset, columns.astype(np.int64), count)
    free = np.flatnonzero(model.inv_mass > 0.0)
    colour_free = colour[free]
    order = free[np.argsort(colour_free, kind="stable")].astype(np.int32)
    counts = np.bincount(colour_free, minlength=int(colour.max()) + 1 if count else 0)
    counts = counts[counts > 0]
    offsets = np.concatenate([[0], np.cumsum(counts)]).astype(np.int32)
    return order, offsets


@njit(cache=True)
def _greedy_vertex_colours(offset, neighbour, count):
    """Return the lowest colour of each vertex in turn that none of its already coloured neighbours has."""
    colour = np.full(count, -1, dtype=np.int64)
    most = 1
    for p in range(count):
        most = max(most, offset[p + 1] - offset[p] + 1)
    taken = np.full(most, -1, dtype=np.int64)
    for p in range(count):
        for entry in range(offset[p], offset[p + 1]):
            c = colour[neighbour[entry]]
            if c >= 0:
                taken[c] = p
        chosen = 0
        while taken[chosen] == p:
            chosen += 1
        colour[p] = chosen
    return colour


@njit(cache=True, inline="always")
def _vertex_system(
    p, x, x_hat, inertia, neighbour_offset, neighbour, neighbour_rest_length, neighbour_stiffness,
    triangles, vertex_triangle_offset, vertex_triangle, membrane_dm_inv, membrane_area, membrane_matrix,
    bend_element, bend_weight, bend_stiffness, vertex_bend_offset, vertex_bend,
):  # fmt: skip
    """Return particle p's Newton system on Phi restricted to x_p: ``f_p`` [N] and the upper half of ``H_p`` [N/m].

    ``f_p = -inertia_p (x_p - x_hat_p) + f_elastic,p = -dPhi/dx_p`` and ``H_p = inertia_p I + the sum of
    p's diagonal element blocks``, each positive semi-definite as in ``clothsim.sim.hessian``, both at the
    current positions; returned as ``(fx, fy, fz, h00, h11, h22, h01, h02, h12)``.
    """
    m = inertia[p]
    px, py, pz = x[p, 0], x[p, 1], x[p, 2]
    fx = -m * (px - x_hat[p, 0])
    fy = -m * (py - x_hat[p, 1])
    fz = -m * (pz - x_hat[p, 2])
    h00 = h11 = h22 = m
    h01 = h02 = h12 = 0.0
    # springs: f = k (L - L0) d / L, H = k (n n^T + max(0, 1 - L0 / L) (I - n n^T))
    for entry in range(uintp(neighbour_offset[p]), uintp(neighbour_offset[p + 1])):
        q = uintp(neighbour[entry])
        dx, dy, dz = x[q, 0] - px, x[q, 1] - py, x[q, 2] - pz
        length = np.sqrt(dx * dx + dy * dy + dz * dz)
        if length > 0.0:
            k = neighbour_stiffness[entry]
            ratio = neighbour_rest_length[entry] / length
            scale = k * (1.0 - ratio)
            fx += scale * dx
            fy += scale * dy
            fz += scale * dz
            transverse = k * max(0.0, 1.0 - ratio)
            along = (k - transverse) / (length * length)
            h00 += along * dx * dx + transverse
            h11 += along * dy * dy + transverse
            h22 += along * dz * dz + transverse
            h01 += along * dx * dy
            h02 += along * dx * dz
            h12 += along * dy * dz
    # membrane: f = -A P (d0, d1); H = A J^T C J + A (d^T S+ d) I, J = d e / d x_p
    if membrane_area.shape[0]:
        c = membrane_matrix
        for entry in range(vertex_triangle_offset[p], vertex_triangle_offset[p + 1]):
            t = vertex_triangle[entry]
            a, b, cc = triangles[t, 0], triangles[t, 1], triangles[t, 2]
            corner = 0 if p == a else (1 if p == b else 2)
            f0x, f0y, f0z, f1x, f1y, f1z = deformation_gradient(x, a, b, cc, membrane_dm_inv[t])
            e0, e1, e2 = green_strain(f0x, f0y, f0z, f1x, f1y, f1z)
            s11, s22, s12 = membrane_stress(e0, e1, e2, c)
            d0, d1 = corner_row(membrane_dm_inv[t], corner)
            area = membrane_area[t]
            g0 = s11 * d0 + s12 * d1
            g1 = s12 * d0 + s22 * d1
            fx -= area * (f0x * g0 + f1x * g1)
            fy -= area * (f0y * g0 + f1y * g1)
            fz -= area * (f0z * g0 + f1z * g1)
            g0x, g0y, g0z, g1x, g1y, g1z, g2x, g2y, g2z = strain_gradient_row(f0x, f0y, f0z, f1x, f1y, f1z, d0, d1)
            # u_k = sum_n C[k, n] g_n, then J^T C J = sum_k g_k u_k^T
            u0x = c[0, 0] * g0x + c[0, 1] * g1x + c[0, 2] * g2x
            u0y = c[0, 0] * g0y + c[0, 1] * g1y + c[0, 2] * g2y
            u0z = c[0, 0] * g0z + c[0, 1] * g1z + c[0, 2] * g2z
            u1x = c[1, 0] * g0x + c[1, 1] * g1x + c[1, 2] * g2x
            u1y = c[1, 0] * g0y + c[1, 1] * g1y + c[1, 2] * g2y
            u1z = c[1, 0] * g0z + c[1, 1] * g1z + c[1, 2] * g2z
            u2x = c[2, 0] * g0x + c[2, 1] * g1x + c[2, 2] * g2x
            u2y = c[2, 0] * g0y + c[2, 1] * g1y + c[2, 2] * g2y
            u2z = c[2, 0] * g0z + c[2, 1] * g1z + c[2, 2] * g2z
            p11, p22, p12 = tensile_part(s11, s22, s12)
            geometric = p11 * d0 * d0 + p22 * d1 * d1 + 2.0 * p12 * d0 * d1
            h00 += area * (g0x * u0x + g1x * u1x + g2x * u2x + geometric)
            h11 += area * (g0y * u0y + g1y * u1y + g2y * u2y + geometric)
            h22 += area * (g0z * u0z + g1z * u1z + g2z * u2z + geometric)
            h01 += area * (g0x * u0y + g1x * u1y + g2x * u2y)
            h02 += area * (g0x * u0z + g1x * u1z + g2x * u2z)
            h12 += area * (g0y * u0z + g1y * u1z + g2y * u2z)
    # bending: f = -k K_p sum_i K_i x_i, H = k K_p^2 I (K_p summed over the corners that are p)
    for entry in range(vertex_bend_offset[p], vertex_bend_offset[p + 1]):
        h = vertex_bend[entry]
        cx, cy, cz = bend_vector(x, bend_element[h], bend_weight[h])
        kp = 0.0
        for corner in range(4):
            if bend_element[h, corner] == p:
                kp += bend_weight[h, corner]
        scale = bend_stiffness[h] * kp
        fx -= scale * cx
        fy -= scale * cy
        fz -= scale * cz
        diagonal = scale * kp
        h00 += diagonal
        h11 += diagonal
        h22 += diagonal
    return fx, fy, fz, h00, h11, h22, h01, h02, h12


@njit(cache=True, inline="always")
def _vertex_step(
    p, x, x_hat, inertia, neighbour_offset, neighbour, neighbour_rest_length, neighbour_stiffness,
    triangles, vertex_triangle_offset, vertex_triangle, membrane_dm_inv, membrane_area, membrane_matrix,
    bend_element, bend_weight, bend_stiffness, vertex_bend_offset, vertex_bend,
):  # fmt: skip
    """Move particle p by ``H_p^-1 f_p`` (``_vertex_system``): one Newton step on Phi restricted to x_p [m]."""
    fx, fy, fz, h00, h11, h22, h01, h02, h12 = _vertex_system(
        p, x, x_hat, inertia, neighbour_offset, neighbour, neighbour_rest_length, neighbour_stiffness,
        triangles, vertex_triangle_offset, vertex_triangle, membrane_dm_inv, membrane_area, membrane_matrix,
        bend_element, bend_weight, bend_stiffness, vertex_bend_offset, vertex_bend,
    )  # fmt: skip
    # x_p += H^-1 f, H symmetric positive definite (cofactors over the determinant)
    c00 = h11 * h22 - h12 * h12
    c01 = h02 * h12 - h01 * h22
    c02 = h01 * h12 - h02 * h11
    inv = 1.0 / (h00 * c00 + h01 * c01 + h02 * c02)
    c11 = h00 * h22 - h02 * h02
    c12 = h01 * h02 - h00 * h12
    c22 = h00 * h11 - h01 * h01
    x[p, 0] += (c00 * fx + c01 * fy + c02 * fz) * inv
    x[p, 1] += (c01 * fx + c11 * fy + c12 * fz) * inv
    x[p, 2] += (c02 * fx + c12 * fy + c22 * fz) * inv


def vertex_systems(model: Model, x: np.ndarray, x_hat: np.ndarray, inertia: np.ndarray) -> tuple:
    """Return every particle's ``(f (N, 3) [N], H (N, 3, 3) [N/m])`` as a sweep sees them (for tests; allocates)."""
    force, hessian = np.zeros((model.particle_count, 3)), np.zeros((model.particle_count, 3, 3))
    _vertex_systems_kernel(
        x, x_hat, inertia, model.neighbour_offset, model.neighbour, model.neighbour_rest_length,
        model.neighbour_stiffness, model.triangles, model.vertex_triangle_offset, model.vertex_triangle,
        model.membrane_dm_inv, model.membrane_area, model.membrane_matrix, model.bend_element, model.bend_weight,
        model.bend_stiffness, model.vertex_bend_offset, model.vertex_bend, force, hessian,
    )  # fmt: skip
    return force, hessian


@njit(cache=True)
def _vertex_systems_kernel(
    x, x_hat, inertia, neighbour_offset, neighbour, neighbour_rest_length, neighbour_stiffness,
    triangles, vertex_triangle_offset, vertex_triangle, membrane_dm_inv, membrane_area, membrane_matrix,
    bend_element, bend_weight, bend_stiffness, vertex_bend_offset, vertex_bend, force, hessian,
):  # fmt: skip
    for p in range(x.shape[0]):
        fx, fy, fz, h00, h11, h22, h01, h02, h12 = _vertex_system(
            p, x, x_hat, inertia, neighbour_offset, neighbour, neighbour_rest_length, neighbour_stiffness,
            triangles, vertex_triangle_offset, vertex_triangle, membrane_dm_inv, membrane_area, membrane_matrix,
            bend_element, bend_weight, bend_stiffness, vertex_bend_offset, vertex_bend,
        )  # fmt: skip
        force[p, 0], force[p, 1], force[p, 2] = fx, fy, fz
        hessian[p, 0, 0], hessian[p, 1, 1], hessian[p, 2, 2] = h00, h11, h22
        hessian[p, 0, 1] = hessian[p, 1, 0] = h01
        hessian[p, 0, 2] = hessian[p, 2, 0] = h02
        hessian[p, 1, 2] = hessian[p, 2, 1] = h12


@njit(cache=True, parallel=True)
def _sweeps_parallel(
    x, x_hat, inertia, order, offsets, neighbour_offset, neighbour, neighbour_rest_length, neighbour_stiffness,
    triangles, vertex_triangle_offset, vertex_triangle, membrane_dm_inv, membrane_area, membrane_matrix,
    bend_element, bend_weight, bend_stiffness, vertex_bend_offset, vertex_bend, sweeps,
):  # fmt: skip
    """``sweeps`` Gauss-Seidel sweeps over the free particles, colour by colour, each colour in parallel."""
    for _ in range(sweeps):
        for colour in range(offsets.shape[0] - 1):
            for entry in prange(offsets[colour], offsets[colour + 1]):
                _vertex_step(
                    order[entry], x, x_hat, inertia, neighbour_offset, neighbour, neighbour_rest_length,
                    neighbour_stiffness, triangles, vertex_triangle_offset, vertex_triangle, membrane_dm_inv,
                    membrane_area, membrane_matrix, bend_element, bend_weight, bend_stiffness, vertex_bend_offset,
                    vertex_bend,
                )  # fmt: skip


@njit(cache=True)
def _sweeps_serial(
    x, x_hat, inertia, order, offsets, neighbour_offset, neighbour, neighbour_rest_length, neighbour_stiffness,
    triangles, vertex_triangle_offset, vertex_triangle, membrane_dm_inv, membrane_area, membrane_matrix,
    bend_element, bend_weight, bend_stiffness, vertex_bend_offset, vertex_bend, sweeps,
):  # fmt: skip
    """The same sweeps as ``_sweeps_parallel`` in one thread (the same order, so the same result)."""
    for _ in range(sweeps):
        for entry in range(order.shape[0]):
            _vertex_step(
                order[entry], x, x_hat, inertia, neighbour_offset, neighbour, neighbour_rest_length,
                neighbour_stiffness, triangles, vertex_triangle_offset, vertex_triangle, membrane_dm_inv,
                membrane_area, membrane_matrix, bend_element, bend_weight, bend_stiffness, vertex_bend_offset,
                vertex_bend,
            )  # fmt: skip
