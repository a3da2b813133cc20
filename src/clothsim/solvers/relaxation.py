"""The original cloth algorithm: position relaxation towards the draped rest state."""

from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np
from numba import njit, prange

from clothsim.sim.collision import CollisionPass
from clothsim.sim.contacts import project_out
from clothsim.sim.model import Model
from clothsim.sim.springs import spring_force
from clothsim.sim.stability import largest_eigenvalue
from clothsim.sim.state import State, update_collider_poses


@dataclass(frozen=True)
class SolverRelaxation:
    """The classic particle-and-spring relaxation, to the letter.

    Per step, for every particle p, reading buffer A and writing buffer B::

        move = gravity_step * unit(gravity)
        for every neighbour q:  d = x_q - x_p;  L = |d|
            move += (d / L) * ((L - L0) / L0) * small_amount
        x_new[p] = x[p] + move, projected out of every collider (scene order) onto its surface + thickness

    It has no velocity: it ignores mass, the time step, damping, spring stiffness, friction and
    external forces (wind, drag), and writes ``v = 0``. Colliders are projected at their pose at the
    end of the step, without continuous detection. Its units are per step, not SI. Linearised about
    the rest state it is a Jacobi iteration ``x += small_amount * A x`` with ``A`` the stiffness
    matrix of springs ``1/L0``; it is stable while ``small_amount < 2 / lambda_max(A)``
    (``run_warnings`` computes the bound).

    Attributes:
        gravity_step: Distance every free particle moves along gravity per step [m/step].
        small_amount: Displacement per unit spring strain per step [m/step].
    """

    gravity_step: float = 0.001
    small_amount: float = 0.004
    name: ClassVar[str] = "relaxation"
    dynamic: ClassVar[bool] = False
    min_substeps: ClassVar[int] = 40  # steps a frame with solver.substeps = "auto": the original's
    default_model: ClassVar[str] = "springs"
    collisions: CollisionPass = field(default_factory=CollisionPass, init=False, repr=False, compare=False)
    _workspace: dict = field(default_factory=dict, init=False, repr=False, compare=False)

    def step(self, model: Model, state_in: State, state_out: State, dt: float) -> None:
        state_out.t = state_in.t + dt
        update_collider_poses(model, state_out)
        relaxation_kernel(
            state_in.x, state_out.x, state_out.v, model.inv_mass, model.gravity,
            model.neighbour_offset, model.neighbour, model.neighbour_rest_length, self._weight_for(model),
            model.collider_kind, model.collider_params, model.collider_data, state_out.collider_pose,
            model.collider_thickness, self.gravity_step,
        )  # fmt: skip
        self.collisions.apply(model, state_in, state_out, dt, dynamic=False)

    def _weight_for(self, model: Model) -> np.ndarray:
        """``small_amount / L0`` per neighbour entry [1/step], made on the model's first step: the move is then
        the spring gather ``sum_q w (L - L0) d / L`` (``clothsim.sim.springs.spring_force``)."""
        work = self._workspace
        if work.get("model") is not model:
            work.update(model=model, weight=self.small_amount / model.neighbour_rest_length)
        return work["weight"]

    def run_warnings(self, model: Model, frame_dt: float, substeps: int) -> list[str]:
        """Warn when ``small_amount`` exceeds the Jacobi limit ``2 / lambda_max``, and about ignored forces."""
        warnings = []
        unit_weight = (model.inv_mass > 0.0).astype(np.float64)
        lam = largest_eigenvalue(model, 1.0 / model.rest_length, unit_weight)
        if lam > 0.0 and self.small_amount >= 2.0 / lam:
            warnings.append(
                f"relaxation is unstable at small_amount = {self.small_amount:g} m on this grid: "
                f"use solver.small_amount < {2.0 / lam:.3g}"
            )
        if model.forces:
            warnings.append("relaxation ignores forces (wind, drag): use a dynamic solver such as symplectic_euler")
        return warnings


@njit(cache=True, parallel=True)
def relaxation_kernel(
    x_in, x_out, v_out, inv_mass, gravity,
    neighbour_offset, neighbour, neighbour_rest_length, weight,
    collider_kind, collider_params, collider_data, collider_pose, collider_thickness, gravity_step,
):  # fmt: skip
    """Write ``x_out = x_in + move`` (see SolverRelaxation) for every particle, in parallel."""
    g_norm = np.sqrt(gravity[0] ** 2 + gravity[1] ** 2 + gravity[2] ** 2)
    g_scale = gravity_step / g_norm if g_norm > 0.0 else 0.0
    for p in prange(x_in.shape[0]):
        v_out[p, 0] = 0.0
        v_out[p, 1] = 0.0
        v_out[p, 2] = 0.0
        if inv_mass[p] == 0.0:
            x_out[p, 0], x_out[p, 1], x_out[p, 2] = x_in[p, 0], x_in[p, 1], x_in[p, 2]
            continue
        # gravity
        mx = g_scale * gravity[0]
        my = g_scale * gravity[1]
        mz = g_scale * gravity[2]
        # spring relaxation: the spring gather with weights small_amount / L0
        sx, sy, sz = spring_force(p, x_in, neighbour_offset, neighbour, neighbour_rest_length, weight)
        mx += sx
        my += sy
        mz += sz
        # collider projection
        x_out[p, 0], x_out[p, 1], x_out[p, 2] = project_out(
            x_in[p, 0] + mx, x_in[p, 1] + my, x_in[p, 2] + mz,
            collider_kind, collider_params, collider_data, collider_pose, collider_thickness,
        )  # fmt: skip
