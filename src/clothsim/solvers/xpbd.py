"""Extended position-based dynamics (XPBD) with small steps: springs, membrane and bending as compliant constraints."""

import math
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np
from numba import njit, prange, uintp

from clothsim.sim.bending import bend_vector
from clothsim.sim.collision import CollisionPass
from clothsim.sim.contacts import resolve_contact
from clothsim.sim.elastic import corner_row
from clothsim.sim.forces import external_force
from clothsim.sim.membrane import deformation_gradient, green_strain, strain_gradient_row
from clothsim.sim.model import Model
from clothsim.sim.residual import (
    DEFAULT_TOLERANCE,
    ConvergenceTally,
    check_convergence_settings,
    potential_residual,
    weight_norm,
)
from clothsim.sim.state import State, update_collider_poses


@dataclass(frozen=True)
class SolverXPBD:
    """XPBD: each elastic energy ``U = C^T K C / 2`` is a constraint C with compliance ``K^-1``.

    Per step of size dt: predict ``x* = x + dt v + dt^2 (g + f_ext / m)`` (gravity and external
    forces explicit), then ``iterations`` Gauss-Seidel sweeps over the constraints, colour group by
    colour group (the elements of a colour share no particle and are solved in parallel), each solving
    ``(K J W J^T + I) dlambda = -(K C + lambda)`` (the XPBD update, Macklin, Mueller, Chentanez 2016,
    "XPBD: position-based simulation of compliant constrained dynamics", written with the stiffness
    ``K = dt^2 k`` so that a zero stiffness is allowed) and moving ``dx = W J^T dlambda``. Then
    ``v = (x - x_old) / dt`` damped by ``1 / (1 + c dt)``, and contact as in symplectic Euler (swept,
    Coulomb friction relative to the collider surface).

    Constraints: springs ``C = |x_q - x_p| - L0``; membrane triangles ``C = (G11, G22, 2 G12)`` with
    ``K = dt^2 A C_membrane`` (a 3 x 3 solve per triangle); bending elements ``C = sum_i K_i x_i``, whose
    Jacobian is ``K_i I`` so that the 3 x 3 system is diagonal. The multipliers start from zero every
    step (small steps: many substeps, few iterations; Macklin et al. 2019, "Small steps in physics
    simulation"). A step converges to backward Euler's as the sweeps converge, and so do statics; a stiff
    membrane next to soft bending needs many: the denim ``cantilever`` at 20 substeps per 1/60 s reads
    0.54, 0.96 and 0.9985 of its bending length at 1, 16 and 40 sweeps (``benchmarks/continuum.py``);
    one sweep lets the strip stretch a few % where the material allows 1e-4.

    Convergence on the measure every iterative solver shares (``clothsim.sim.residual``, the gradient of
    the incremental potential over the weight): XPBD drops the primal term of its Newton step (Macklin et
    al. 2016, eq. 11), so it sweeps towards its own fixed point, and that measure falls slowly: the denim
    cantilever at 20 substeps stays at 9-14 x its weight after 64 sweeps. Carrying the multipliers over
    from the last step (starting at ``x* + W J^T lambda_prev``) brought that to 0.1-0.3 at 32-64 sweeps
    but diverged to NaN at 16 sweeps or fewer, and at 4 substeps with any count (measured, not kept).
    With ``iterations`` auto the sweeps stop at ``tolerance`` or at ``max_iterations`` (capped: the run
    warns); a stall test (stop once a check gains less than 10 %) stopped the denim cantilever after 2
    sweeps at 0.27 of its bending length, so there is none. For converged answers use implicit_euler.

    Stability: unconditionally stable for the elastic terms (a constraint cannot overshoot); stiff
    materials need enough sweeps to converge, not to stay bounded. Free fall is exact:
    ``x_n = x0 + v0 n dt + g dt^2 n (n + 1) / 2`` as in symplectic Euler. Momentum: each constraint
    moves its particles with zero net mass-weighted displacement, so linear momentum is conserved.

    Attributes:
        iterations: Gauss-Seidel sweeps per step, or None (auto).
        tolerance: Auto sweeps stop below this residual [-].
        max_iterations: Most sweeps per step in auto mode: XPBD seldom reaches the tolerance (above), and
            20 steps a frame of 8 sweeps cost what the classic scenes were tuned at.
    """

    name: ClassVar[str] = "xpbd"
    dynamic: ClassVar[bool] = True
    default_model: ClassVar[str] = "continuum"
    min_substeps: ClassVar[int] = 20  # the least steps a frame with solver.substeps = "auto" (sim/steps.py)

    iterations: int | None = None
    tolerance: float = DEFAULT_TOLERANCE
    max_iterations: int = 8
    tally: ConvergenceTally = field(default_factory=ConvergenceTally, init=False, repr=False, compare=False)
    _workspace: dict = field(default_factory=dict, init=False, repr=False, compare=False)
    collisions: CollisionPass = field(default_factory=CollisionPass, init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        check_convergence_settings(self.name, self.iterations, self.tolerance, self.max_iterations)

    def step(self, model: Model, state_in: State, state_out: State, dt: float) -> None:
        work = self._workspace_for(model)
        state_out.t = state_in.t + dt
        update_collider_poses(model, state_out)
        x, x_hat = state_out.x, work["x_hat"]
        _predict(state_in.x, state_in.v, x, x_hat, model.inv_mass, model.gravity, model.triangles,
                 model.vertex_triangle_offset, model.vertex_triangle, model.force_kind, model.force_params,
                 model.force_gusts, state_in.t, dt)  # fmt: skip
        if work["dt"] != dt:
            np.multiply(model.mass, 1.0 / (dt * dt), out=work["inertia"])
            work["dt"] = dt
        # multipliers start from zero every step (small steps)
        for name in ("spring_lambda", "triangle_lambda", "bend_lambda"):
            work[name][:] = 0.0
        constraints = self._constraints(model, work, x, dt)
        sweeps, batch, residual = 0, self.iterations or 1, None
        while True:
            _sweep(*constraints, batch)
            sweeps += batch
            if self.iterations and not self.tally.first:
                break  # a fixed count measures its residual once a frame (ConvergenceTally)
            residual = potential_residual(model, x, x_hat, work["inertia"], work["force"], work["weight"])
            if self.iterations or residual < self.tolerance or sweeps >= self.max_iterations:
                break
            # check at 1, 2, 3, 4, 6, 9, 13, ... sweeps: the checks cost a third of the sweeps at most
            batch = min(max(1, sweeps // 2), self.max_iterations - sweeps)
        if residual is not None:
            work["last_residual"] = residual
        self.tally.add(residual, sweeps, capped=self.iterations is None and residual >= self.tolerance)
        _finish(state_in.x, x, state_out.v, model.inv_mass, model.damping, dt, model.collider_kind,
                model.collider_params, model.collider_data, state_in.collider_pose, state_out.collider_pose,
                model.collider_thickness, model.collider_friction)  # fmt: skip
        self.collisions.apply(model, state_in, state_out, dt)

    def residual(self, model: Model) -> float:
        """Return the last step's residual of the incremental potential (``clothsim.sim.residual``) [-]."""
        return self._workspace_for(model)["last_residual"]

    def convergence(self, model: Model) -> dict:
        """Return the worst residual, mean sweeps and steps at the cap since the last call."""
        return self.tally.take()

    def stable_time_step(self, model: Model) -> float:
        """XPBD is unconditionally stable: no limit [s]."""
        return math.inf

    def run_warnings(self, model: Model, frame_dt: float, substeps: int) -> list[str]:
        """XPBD has no stability limit on dt; it warns about nothing."""
        return []

    @staticmethod
    def _constraints(model: Model, work: dict, x: np.ndarray, dt: float) -> tuple:
        """Return the arguments of the constraint kernels (_sweep) for this step."""
        return (
            x, model.inv_mass, model.triangles, work["springs"], work["rest_length"], work["stiffness"],
            model.spring_colours[1], model.membrane_dm_inv, model.membrane_area, model.membrane_matrix,
            model.triangle_colours[0], model.triangle_colours[1], model.bend_element, model.bend_weight,
            model.bend_stiffness, model.bend_colours[0], model.bend_colours[1],
            work["spring_lambda"], work["triangle_lambda"], work["bend_lambda"], dt * dt,
        )  # fmt: skip

    def _workspace_for(self, model: Model) -> dict:
        """Return the Lagrange multipliers and scratch arrays of ``model``, allocated on its first step."""
        work = self._workspace
        if work.get("model") is not model:
            work.clear()
            order = model.spring_colours[0]
            work.update(
                model=model,
                # the springs in colour order, so that each colour's sweep streams through memory
                springs=np.ascontiguousarray(model.springs[order]),
                rest_length=np.ascontiguousarray(model.rest_length[order]),
                stiffness=np.ascontiguousarray(model.stiffness[order]),
                spring_lambda=np.zeros(model.spring_count),
                triangle_lambda=np.zeros((len(model.membrane_area), 3)),
                bend_lambda=np.zeros((model.bend_count, 3)),
                x_hat=np.zeros((model.particle_count, 3)),
                force=np.zeros((model.particle_count, 3)),
                inertia=np.zeros(model.particle_count),
                weight=weight_norm(model),
                dt=0.0,
                last_residual=0.0,
            )
        return work


@njit(cache=True, parallel=True)
def _predict(x_in, v_in, x, x_hat, inv_mass, gravity, triangles, vertex_triangle_offset, vertex_triangle,
             force_kind, force_params, force_gusts, t, dt):  # fmt: skip
    """x = x_hat = x_in + dt v + dt^2 (g + f_ext / m), gravity and external forces explicit; kinematic particles
    (pins, handles) move by dt v."""
    for p in prange(x_in.shape[0]):
        w = inv_mass[p]
        if w == 0.0:
            for k in range(3):
                x[p, k] = x_hat[p, k] = x_in[p, k] + dt * v_in[p, k]
            continue
        fx, fy, fz = 0.0, 0.0, 0.0
        if force_kind.shape[0]:
            fx, fy, fz = external_force(
                p, x_in, v_in, t, triangles, vertex_triangle_offset, vertex_triangle, force_kind, force_params,
                force_gusts,
            )  # fmt: skip
        x[p, 0] = x_hat[p, 0] = x_in[p, 0] + dt * (v_in[p, 0] + dt * (gravity[0] + w * fx))
        x[p, 1] = x_hat[p, 1] = x_in[p, 1] + dt * (v_in[p, 1] + dt * (gravity[1] + w * fy))
        x[p, 2] = x_hat[p, 2] = x_in[p, 2] + dt * (v_in[p, 2] + dt * (gravity[2] + w * fz))


@njit(cache=True, parallel=True)
def _sweep(
    x, inv_mass, triangles, springs, rest_length, stiffness, spring_offsets, membrane_dm_inv, membrane_area,
    membrane_matrix, triangle_order, triangle_offsets, bend_element, bend_weight, bend_stiffness, bend_order,
    bend_offsets, spring_lambda, triangle_lambda, bend_lambda, dt2, count,
):  # fmt: skip
    """Run ``count`` Gauss-Seidel sweeps over every constraint, colour by colour (springs in colour order)."""
    for _ in range(count):
        for colour in range(spring_offsets.shape[0] - 1):
            for s in prange(spring_offsets[colour], spring_offsets[colour + 1]):
                # unsigned indices: numba then skips the negative-index wraparound on every access
                _project_spring(x, inv_mass, uintp(springs[s, 0]), uintp(springs[s, 1]), rest_length[s],
                                dt2 * stiffness[s], spring_lambda, s)  # fmt: skip
        for colour in range(triangle_offsets.shape[0] - 1):
            for entry in prange(triangle_offsets[colour], triangle_offsets[colour + 1]):
                tri = triangle_order[entry]
                _project_triangle(x, inv_mass, triangles, tri, membrane_dm_inv[tri], membrane_area[tri],
                                  membrane_matrix, dt2, triangle_lambda)  # fmt: skip
        for colour in range(bend_offsets.shape[0] - 1):
            for entry in prange(bend_offsets[colour], bend_offsets[colour + 1]):
                h = bend_order[entry]
                _project_bend(x, inv_mass, bend_element[h], bend_weight[h], dt2 * bend_stiffness[h], bend_lambda, h)


@njit(cache=True, parallel=True)
def _finish(x_in, x, v_out, inv_mass, damping, dt, collider_kind, collider_params, collider_data, pose_in, pose_out,
            collider_thickness, collider_friction):  # fmt: skip
    """v = (x - x_in) / dt damped by 1 / (1 + c dt), then contact along the step."""
    damp = 1.0 / (1.0 + damping * dt)
    for p in prange(x_in.shape[0]):
        if inv_mass[p] == 0.0:  # kinematic: undamped, no contact
            for k in range(3):
                v_out[p, k] = (x[p, k] - x_in[p, k]) / dt
            continue
        vx = (x[p, 0] - x_in[p, 0]) / dt * damp
        vy = (x[p, 1] - x_in[p, 1]) / dt * damp
        vz = (x[p, 2] - x_in[p, 2]) / dt * damp
        px, py, pz, vx, vy, vz = resolve_contact(
            x_in[p, 0], x_in[p, 1], x_in[p, 2], x_in[p, 0] + dt * vx, x_in[p, 1] + dt * vy, x_in[p, 2] + dt * vz,
            vx, vy, vz, dt, collider_kind, collider_params, collider_data, pose_in, pose_out, collider_thickness,
            collider_friction,
        )  # fmt: skip
        x[p, 0], x[p, 1], x[p, 2] = px, py, pz
        v_out[p, 0], v_out[p, 1], v_out[p, 2] = vx, vy, vz


@njit(cache=True, inline="always")
def _project_spring(x, inv_mass, p, q, rest, stiffness_dt2, spring_lambda, s):
    """C = |x_q - x_p| - L0 [m]."""
    wp, wq = inv_mass[p], inv_mass[q]
    if stiffness_dt2 == 0.0 or wp + wq == 0.0:
        return
    dx, dy, dz = x[q, 0] - x[p, 0], x[q, 1] - x[p, 1], x[q, 2] - x[p, 2]
    length = np.sqrt(dx * dx + dy * dy + dz * dz)
    if length == 0.0:
        return
    c = length - rest
    dlambda = -(stiffness_dt2 * c + spring_lambda[s]) / (stiffness_dt2 * (wp + wq) + 1.0)
    spring_lambda[s] += dlambda
    nx, ny, nz = dx / length, dy / length, dz / length
    x[p, 0] -= wp * nx * dlambda
    x[p, 1] -= wp * ny * dlambda
    x[p, 2] -= wp * nz * dlambda
    x[q, 0] += wq * nx * dlambda
    x[q, 1] += wq * ny * dlambda
    x[q, 2] += wq * nz * dlambda


@njit(cache=True, inline="always")
def _project_triangle(x, inv_mass, triangles, tri, dm_inv, area, membrane_matrix, dt2, triangle_lambda):
    """C = (G11, G22, 2 G12); solve the 3 x 3 XPBD system."""
    a, b, c = triangles[tri, 0], triangles[tri, 1], triangles[tri, 2]
    wa, wb, wc = inv_mass[a], inv_mass[b], inv_mass[c]
    if wa + wb + wc == 0.0:
        return
    f0x, f0y, f0z, f1x, f1y, f1z = deformation_gradient(x, a, b, c, dm_inv)
    e0, e1, e2 = green_strain(f0x, f0y, f0z, f1x, f1y, f1z)
    # J W J^T, corner by corner
    m00 = m01 = m02 = m11 = m12 = m22 = 0.0
    for corner in range(3):
        w = wa if corner == 0 else (wb if corner == 1 else wc)
        d0, d1 = corner_row(dm_inv, corner)
        g0x, g0y, g0z, g1x, g1y, g1z, g2x, g2y, g2z = strain_gradient_row(f0x, f0y, f0z, f1x, f1y, f1z, d0, d1)
        m00 += w * (g0x * g0x + g0y * g0y + g0z * g0z)
        m01 += w * (g0x * g1x + g0y * g1y + g0z * g1z)
        m02 += w * (g0x * g2x + g0y * g2y + g0z * g2z)
        m11 += w * (g1x * g1x + g1y * g1y + g1z * g1z)
        m12 += w * (g1x * g2x + g1y * g2y + g1z * g2z)
        m22 += w * (g2x * g2x + g2y * g2y + g2z * g2z)
    # A = K J W J^T + I and rhs = -(K e + lambda), K = dt^2 area C
    k = membrane_matrix
    scale = dt2 * area
    lam0, lam1, lam2 = triangle_lambda[tri, 0], triangle_lambda[tri, 1], triangle_lambda[tri, 2]
    r0 = scale * (k[0, 0] * e0 + k[0, 1] * e1 + k[0, 2] * e2) + lam0
    r1 = scale * (k[1, 0] * e0 + k[1, 1] * e1 + k[1, 2] * e2) + lam1
    r2 = scale * (k[2, 0] * e0 + k[2, 1] * e1 + k[2, 2] * e2) + lam2
    a00 = scale * (k[0, 0] * m00 + k[0, 1] * m01 + k[0, 2] * m02) + 1.0
    a01 = scale * (k[0, 0] * m01 + k[0, 1] * m11 + k[0, 2] * m12)
    a02 = scale * (k[0, 0] * m02 + k[0, 1] * m12 + k[0, 2] * m22)
    a10 = scale * (k[1, 0] * m00 + k[1, 1] * m01 + k[1, 2] * m02)
    a11 = scale * (k[1, 0] * m01 + k[1, 1] * m11 + k[1, 2] * m12) + 1.0
    a12 = scale * (k[1, 0] * m02 + k[1, 1] * m12 + k[1, 2] * m22)
    a20 = scale * (k[2, 0] * m00 + k[2, 1] * m01 + k[2, 2] * m02)
    a21 = scale * (k[2, 0] * m01 + k[2, 1] * m11 + k[2, 2] * m12)
    a22 = scale * (k[2, 0] * m02 + k[2, 1] * m12 + k[2, 2] * m22) + 1.0
    dl0, dl1, dl2 = _solve3(a00, a01, a02, a10, a11, a12, a20, a21, a22, -r0, -r1, -r2)
    triangle_lambda[tri, 0] = lam0 + dl0
    triangle_lambda[tri, 1] = lam1 + dl1
    triangle_lambda[tri, 2] = lam2 + dl2
    # dx_corner = w J_corner^T dlambda
    for corner in range(3):
        p = a if corner == 0 else (b if corner == 1 else c)
        w = inv_mass[p]
        if w == 0.0:
            continue
        d0, d1 = corner_row(dm_inv, corner)
        g0x, g0y, g0z, g1x, g1y, g1z, g2x, g2y, g2z = strain_gradient_row(f0x, f0y, f0z, f1x, f1y, f1z, d0, d1)
        x[p, 0] += w * (g0x * dl0 + g1x * dl1 + g2x * dl2)
        x[p, 1] += w * (g0y * dl0 + g1y * dl1 + g2y * dl2)
        x[p, 2] += w * (g0z * dl0 + g1z * dl1 + g2z * dl2)


@njit(cache=True, inline="always")
def _project_bend(x, inv_mass, quad, weight, stiffness_dt2, bend_lambda, h):
    """C = sum_i K_i x_i [m]; J W J^T = sum_i w_i K_i^2, a scalar times the identity."""
    if stiffness_dt2 == 0.0:
        return
    denominator = 0.0
    for corner in range(4):
        denominator += inv_mass[quad[corner]] * weight[corner] * weight[corner]
    if denominator == 0.0:
        return
    cx, cy, cz = bend_vector(x, quad, weight)
    denominator = stiffness_dt2 * denominator + 1.0
    dlx = -(stiffness_dt2 * cx + bend_lambda[h, 0]) / denominator
    dly = -(stiffness_dt2 * cy + bend_lambda[h, 1]) / denominator
    dlz = -(stiffness_dt2 * cz + bend_lambda[h, 2]) / denominator
    bend_lambda[h, 0] += dlx
    bend_lambda[h, 1] += dly
    bend_lambda[h, 2] += dlz
    for corner in range(4):
        p = quad[corner]
        scale = inv_mass[p] * weight[corner]
        x[p, 0] += scale * dlx
        x[p, 1] += scale * dly
        x[p, 2] += scale * dlz


@njit(cache=True, inline="always")
def _solve3(a00, a01, a02, a10, a11, a12, a20, a21, a22, b0, b1, b2):
    """Solve a 3 x 3 linear system by Cramer's rule (the matrix is I + a positive semi-definite product)."""
    c00 = a11 * a22 - a12 * a21
    c01 = a12 * a20 - a10 * a22
    c02 = a10 * a21 - a11 * a20
    det = a00 * c00 + a01 * c01 + a02 * c02
    inv = 1.0 / det
    x0 = (b0 * c00 + b1 * (a02 * a21 - a01 * a22) + b2 * (a01 * a12 - a02 * a11)) * inv
    x1 = (b0 * c01 + b1 * (a00 * a22 - a02 * a20) + b2 * (a02 * a10 - a00 * a12)) * inv
    x2 = (b0 * c02 + b1 * (a01 * a20 - a00 * a21) + b2 * (a00 * a11 - a01 * a10)) * inv
    return x0, x1, x2
