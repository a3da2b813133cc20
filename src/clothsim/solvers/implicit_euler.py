"""Backward (implicit) Euler: Newton on the incremental potential, conjugate gradients on the block sparse Hessian."""

import math
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np
from numba import njit
from scipy.sparse.linalg import splu

from clothsim.sim.collision import CollisionPass
from clothsim.sim.contacts import finish_step
from clothsim.sim.elastic import elastic_energy, elastic_forces
from clothsim.sim.forces import inertial_prediction
from clothsim.sim.hessian import assemble, block_multiply, block_pattern, to_scipy
from clothsim.sim.model import Model
from clothsim.sim.residual import DEFAULT_TOLERANCE, ConvergenceTally, check_convergence_settings, weight_norm
from clothsim.sim.state import State, update_collider_poses
from clothsim.sim.stitches import add_stitch_forces, add_stitch_hessian, stitch_energy

# CG on the factors of an earlier Newton matrix (the same frame): at most REUSE_ITERATIONS (about a third of a
# factorisation's cost at 32 x 32) to REUSE_TOLERANCE, which leaves the Newton iterations of the cotton drape
# as they were with exact solves (NOTES.md section 10)
REUSE_ITERATIONS = 10
REUSE_TOLERANCE = 1e-2


@dataclass(frozen=True)
class SolverImplicitEuler:
    """Backward Euler on every elastic term, with gravity and external forces taken at the step's start.

    Per step: ``(1 + c dt) M (x' - x) / dt^2 - M v / dt = f_elastic(x') + f_ext + M g``, i.e. x' minimises
    the incremental potential ``Phi(y) = |y - x_hat|^2_M' / (2 dt^2) + E(y)`` with ``M' = (1 + c dt) M``
    and ``x_hat = x + (dt v + dt^2 (g + f_ext / m)) / (1 + c dt)``, E the elastic energy and the stitches' springs
    (``clothsim.sim.stitches``) at the step's end (Martin et al. 2011, "Example-based
    elastic materials"; Gast et al. 2015, "Optimization integrator for large time steps"). Newton
    iterations solve ``(M' / dt^2 + H) dx = -grad Phi`` by block-Jacobi preconditioned conjugate
    gradients over the 3 x 3 block sparse Hessian H (``clothsim.sim.hessian``: every term projected to
    be positive semi-definite, so each direction descends), with a backtracking line search on Phi.
    Where CG does not reach its tolerance within ``cg_iterations`` (stiff membranes next to soft
    bending make the system ill-conditioned: a denim cantilever needs thousands of iterations), that
    and every later Newton system of the run is solved by sparse LU instead (SuperLU through SciPy):
    a system is factored once, and its factors precondition CG on the frame's next systems until CG takes
    more than ``REUSE_ITERATIONS`` (then the system at hand is factored); the factors are dropped at each
    frame's start (``begin_frame``), so a resumed run repeats the unbroken one bit for bit.
    Pinned particles are fixed degrees of freedom (their rows are dropped). Then ``v' = (x' - x) / dt``
    and contact as in the explicit solvers: the step is swept against each collider, projected out of
    it, and Coulomb friction applied relative to the collider surface (contacts are resolved after the
    elastic solve rather than inside it).

    Convergence: Newton stops when ``|grad Phi| / |M g|`` (``clothsim.sim.residual``, the measure every
    iterative solver shares) falls below ``tolerance``, or after ``iterations`` (auto: at most
    ``max_iterations``). The membrane Hessian is Gauss-Newton plus the tensile part of the geometric term,
    so Newton converges linearly where the cloth is in compression; stiff, light fabrics need the most
    iterations. ``residual`` reports how far each step got.

    Stability: unconditionally stable (Phi has a minimiser for every dt); backward Euler damps the
    highest modes numerically, more the larger dt. dt = 1/60 s is fine for the stiffest measured fabric.

    Attributes:
        iterations: Newton iterations per step, or None (auto): until ``tolerance``, at most ``max_iterations``.
        tolerance: Newton stops when ``|grad Phi|`` falls below this fraction of ``|M g|`` [-].
        max_iterations: Most Newton iterations per step in auto mode.
        cg_iterations: Most conjugate-gradient iterations per Newton iteration.
        cg_tolerance: CG stops at this relative residual [-].
    """

    name: ClassVar[str] = "implicit_euler"
    dynamic: ClassVar[bool] = True
    default_model: ClassVar[str] = "continuum"
    min_substeps: ClassVar[int] = 4  # the least steps a frame with solver.substeps = "auto" (sim/steps.py)

    iterations: int | None = None
    tolerance: float = DEFAULT_TOLERANCE
    max_iterations: int = 30
    cg_iterations: int = 100
    cg_tolerance: float = 1e-4
    tally: ConvergenceTally = field(default_factory=ConvergenceTally, init=False, repr=False, compare=False)
    _workspace: dict = field(default_factory=dict, init=False, repr=False, compare=False)
    collisions: CollisionPass = field(default_factory=CollisionPass, init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        check_convergence_settings(self.name, self.iterations, self.tolerance, self.max_iterations)

    def step(self, model: Model, state_in: State, state_out: State, dt: float) -> None:
        work = self._workspace_for(model)
        state_out.t = state_in.t + dt
        update_collider_poses(model, state_out)
        x_hat, x, gradient, direction = work["x_hat"], state_out.x, work["gradient"], work["direction"]
        inertia, free = work["inertia"], work["free"]
        np.multiply(model.mass, (1.0 + model.damping * dt) / (dt * dt), out=inertia)
        inertial_prediction(state_in.x, state_in.v, x_hat, x, model.inv_mass, model.gravity, model.triangles,
                            model.vertex_triangle_offset, model.vertex_triangle, model.force_kind, model.force_params,
                            model.force_gusts, model.damping, state_in.t, dt)  # fmt: skip
        scale, t = work["weight"], state_out.t
        potential = self._potential(model, x, x_hat, inertia, t)
        cap = self.iterations or self.max_iterations
        for newton in range(cap + 1):
            elastic_forces(model, x, work["force"])
            add_stitch_forces(x, model.stitches, model.stitch_gap, model.stitch_sewing, t, model.stitch_stiffness,
                              work["force"])  # fmt: skip
            _gradient(x, x_hat, inertia, work["force"], model.inv_mass, gradient)
            residual = np.linalg.norm(gradient) / scale  # = clothsim.sim.residual.potential_residual
            if newton == cap or (self.iterations is None and residual < self.tolerance):
                break
            pattern = work["pattern"]
            assemble(model, pattern, x, work["values"])
            add_stitch_hessian(x, model.stitches, model.stitch_gap, model.stitch_sewing, t, model.stitch_stiffness,
                               pattern.stitch_slot, work["values"])  # fmt: skip
            _add_inertia(work["values"], pattern.diagonal, inertia)
            achieved = np.inf
            if work["factors"] is not None:
                achieved = self._factor_preconditioned_cg(work, gradient, direction)
            elif not work["direct"]:
                achieved = _conjugate_gradient(
                    pattern.row_offset, pattern.column, work["values"], pattern.diagonal, model.inv_mass, gradient,
                    direction, work["r"], work["z"], work["p"], work["q"], work["block_inverse"],
                    self.cg_iterations, self.cg_tolerance,
                )  # fmt: skip
            if achieved == np.inf or (work["factors"] is None and achieved > self.cg_tolerance):
                work["direct"] = True  # this model's systems are too ill-conditioned for CG: stay direct
                work["factors"] = _factor(pattern, work["values"], free)
                direction[free] = work["factors"].solve(-gradient[free].ravel()).reshape(-1, 3)
            # backtracking line search on the incremental potential
            trial, step_length = work["trial"], 1.0
            slope = float(np.vdot(gradient, direction))
            while True:
                np.multiply(direction, step_length, out=trial)
                trial += x
                candidate = self._potential(model, trial, x_hat, inertia, t)
                if candidate <= potential + 1e-4 * step_length * slope or step_length < 1e-4:
                    break
                step_length *= 0.5
            x[:] = trial
            potential = candidate
        work["last_residual"] = float(residual)
        self.tally.add(float(residual), newton, capped=self.iterations is None and residual >= self.tolerance)
        finish_step(state_in.x, x, state_out.v, model.inv_mass, dt, model.collider_kind, model.collider_params,
                model.collider_data, state_in.collider_pose, state_out.collider_pose, model.collider_thickness,
                model.collider_friction)  # fmt: skip
        self.collisions.apply(model, state_in, state_out, dt)

    def begin_frame(self) -> None:
        """Forget the factors kept between steps, so that a run resumed at a frame repeats the unbroken one."""
        self._workspace["factors"] = None

    def _factor_preconditioned_cg(self, work: dict, gradient: np.ndarray, direction: np.ndarray) -> float:
        """Solve ``A direction = -gradient`` by CG preconditioned with the factors of an earlier Newton matrix.

        Within a frame the matrix changes little between Newton iterations and steps, so a few iterations
        replace a factorisation. Returns the relative residual reached, inf where it took more than
        ``REUSE_ITERATIONS`` to reach ``REUSE_TOLERANCE``.
        """
        pattern, values, free, factors = work["pattern"], work["values"], work["free"], work["factors"]
        r, z, p, q = work["r"], work["z"], work["p"], work["q"]
        direction[:] = 0.0
        np.negative(gradient, out=r)
        norm0 = np.linalg.norm(r)
        if norm0 == 0.0:
            return 0.0
        z[free] = factors.solve(r[free].ravel()).reshape(-1, 3)
        p[:] = z
        rz = np.vdot(r, z)
        for _ in range(REUSE_ITERATIONS):
            block_multiply(pattern.row_offset, pattern.column, values, p, q)
            q[work["pinned"]] = 0.0
            alpha = rz / np.vdot(p, q)
            _add_scaled(direction, alpha, p)
            _add_scaled(r, -alpha, q)
            achieved = np.linalg.norm(r) / norm0
            if achieved < REUSE_TOLERANCE:
                return achieved
            z[free] = factors.solve(r[free].ravel()).reshape(-1, 3)
            rz, rz_old = np.vdot(r, z), rz
            p *= rz / rz_old
            p += z
        return np.inf

    def residual(self, model: Model) -> float:
        """Return the last step's relative Newton residual ``|grad Phi| / |M g|`` [-] before contact."""
        return self._workspace_for(model)["last_residual"]

    def convergence(self, model: Model) -> dict:
        """Return the worst residual, mean Newton iterations and steps at the cap since the last call."""
        return self.tally.take()

    def stable_time_step(self, model: Model) -> float:
        """Backward Euler is unconditionally stable: no limit [s]."""
        return math.inf

    def run_warnings(self, model: Model, frame_dt: float, substeps: int) -> list[str]:
        """Backward Euler has no stability limit on dt; it warns about nothing."""
        return []

    @staticmethod
    def _potential(model: Model, y: np.ndarray, x_hat: np.ndarray, inertia: np.ndarray, t: float) -> float:
        """Phi(y) at the step's end time t [s], the stitches' springs included."""
        stitches = stitch_energy(y, model.stitches, model.stitch_gap, model.stitch_sewing, t, model.stitch_stiffness)
        return _inertial_energy(y, x_hat, inertia) + elastic_energy(model, y) + stitches

    def _workspace_for(self, model: Model) -> dict:
        """Return the solver's arrays for ``model``, allocated on its first step."""
        work = self._workspace
        if work.get("model") is not model:
            work.clear()
            pattern = block_pattern(model)
            shape = (model.particle_count, 3)
            work.update(model=model, pattern=pattern, values=np.zeros((pattern.block_count, 3, 3)),
                        block_inverse=np.zeros((model.particle_count, 3, 3)), free=model.inv_mass > 0.0,
                        pinned=model.inv_mass == 0.0, last_residual=0.0, direct=False, factors=None,
                        inertia=np.zeros(model.particle_count),
                        weight=weight_norm(model), **{name: np.zeros(shape) for name in
                        ("x_hat", "gradient", "direction", "force", "trial", "r", "z", "p", "q")})  # fmt: skip
        return work


@njit(cache=True)
def _inertial_energy(y, x_hat, inertia):
    """|y - x_hat|^2_M' / (2 dt^2) [J], with ``inertia = M' / dt^2``."""
    total = 0.0
    for p in range(y.shape[0]):
        for k in range(3):
            total += inertia[p] * (y[p, k] - x_hat[p, k]) ** 2
    return 0.5 * total


@njit(cache=True)
def _gradient(x, x_hat, inertia, force, inv_mass, gradient):
    """grad Phi = M' (x - x_hat) / dt^2 - f_elastic, zero on pinned particles."""
    for p in range(x.shape[0]):
        for k in range(3):
            gradient[p, k] = 0.0 if inv_mass[p] == 0.0 else inertia[p] * (x[p, k] - x_hat[p, k]) - force[p, k]


@njit(cache=True)
def _add_inertia(values, diagonal, inertia):
    for p in range(diagonal.shape[0]):
        for k in range(3):
            values[diagonal[p], k, k] += inertia[p]


@njit(cache=True)
def _conjugate_gradient(row_offset, column, values, diagonal, inv_mass, gradient, direction, r, z, p, q,
                        block_inverse, iterations, tolerance):  # fmt: skip
    """Solve ``A direction = -gradient`` on the free particles by block-Jacobi preconditioned CG.

    Returns the relative residual reached, ``|r| / |r0|``.
    """
    count = gradient.shape[0]
    for i in range(count):
        _invert3(values[diagonal[i]], block_inverse[i])
        for k in range(3):
            direction[i, k] = 0.0
            r[i, k] = 0.0 if inv_mass[i] == 0.0 else -gradient[i, k]
    rz = _precondition(block_inverse, inv_mass, r, z)
    norm0 = np.sqrt(_dot(r, r))
    if norm0 == 0.0:
        return 0.0
    for i in range(count):
        for k in range(3):
            p[i, k] = z[i, k]
    for _ in range(iterations):
        block_multiply(row_offset, column, values, p, q)
        for i in range(count):
            if inv_mass[i] == 0.0:
                q[i, 0] = q[i, 1] = q[i, 2] = 0.0
        pq = _dot(p, q)
        if pq <= 0.0:
            return np.inf
        alpha = rz / pq
        for i in range(count):
            for k in range(3):
                direction[i, k] += alpha * p[i, k]
                r[i, k] -= alpha * q[i, k]
        if np.sqrt(_dot(r, r)) < tolerance * norm0:
            return np.sqrt(_dot(r, r)) / norm0
        rz_new = _precondition(block_inverse, inv_mass, r, z)
        beta = rz_new / rz
        for i in range(count):
            for k in range(3):
                p[i, k] = z[i, k] + beta * p[i, k]
        rz = rz_new
    return np.sqrt(_dot(r, r)) / norm0


def _factor(pattern, values, free):
    """Return the sparse LU factors of the Newton matrix A on the free particles' degrees of freedom.

    A is symmetric positive definite: SuperLU in its symmetric mode (minimum degree on A^T + A, pivots
    on the diagonal) factors the 32 x 32 cotton drape's systems in 24 ms where its general defaults took 66.
    """
    dofs = np.repeat(free, 3)
    matrix = to_scipy(pattern, values).tocsc()[dofs][:, dofs]
    return splu(matrix, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0, options={"SymmetricMode": True})


@njit(cache=True)
def _add_scaled(out, scale, vector):
    """out += scale * vector, in place."""
    for i in range(out.shape[0]):
        for k in range(3):
            out[i, k] += scale * vector[i, k]


@njit(cache=True, inline="always")
def _dot(a, b):
    total = 0.0
    for i in range(a.shape[0]):
        total += a[i, 0] * b[i, 0] + a[i, 1] * b[i, 1] + a[i, 2] * b[i, 2]
    return total


@njit(cache=True, inline="always")
def _precondition(block_inverse, inv_mass, r, z):
    """z = P r with the inverted diagonal blocks; return r . z."""
    rz = 0.0
    for i in range(r.shape[0]):
        for a in range(3):
            z[i, a] = 0.0 if inv_mass[i] == 0.0 else (
                block_inverse[i, a, 0] * r[i, 0] + block_inverse[i, a, 1] * r[i, 1] + block_inverse[i, a, 2] * r[i, 2]
            )  # fmt: skip
            rz += r[i, a] * z[i, a]
    return rz


@njit(cache=True, inline="always")
def _invert3(m, out):
    """Write the inverse of the 3 x 3 matrix m into out (cofactors over the determinant)."""
    c00 = m[1, 1] * m[2, 2] - m[1, 2] * m[2, 1]
    c01 = m[1, 2] * m[2, 0] - m[1, 0] * m[2, 2]
    c02 = m[1, 0] * m[2, 1] - m[1, 1] * m[2, 0]
    inv = 1.0 / (m[0, 0] * c00 + m[0, 1] * c01 + m[0, 2] * c02)
    out[0, 0] = c00 * inv
    out[1, 0] = c01 * inv
    out[2, 0] = c02 * inv
    out[0, 1] = (m[0, 2] * m[2, 1] - m[0, 1] * m[2, 2]) * inv
    out[1, 1] = (m[0, 0] * m[2, 2] - m[0, 2] * m[2, 0]) * inv
    out[2, 1] = (m[0, 1] * m[2, 0] - m[0, 0] * m[2, 1]) * inv
    out[0, 2] = (m[0, 1] * m[1, 2] - m[0, 2] * m[1, 1]) * inv
    out[1, 2] = (m[0, 2] * m[1, 0] - m[0, 0] * m[1, 2]) * inv
    out[2, 2] = (m[0, 0] * m[1, 1] - m[0, 1] * m[1, 0]) * inv
