"""Symplectic (semi-implicit) Euler: explicit spring dynamics in SI units."""

from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np
from numba import njit, prange

from clothsim.sim.collision import CollisionPass
from clothsim.sim.contacts import resolve_contact
from clothsim.sim.elastic import continuum_force
from clothsim.sim.forces import external_force
from clothsim.sim.model import Model
from clothsim.sim.springs import spring_force
from clothsim.sim.stability import largest_eigenvalue
from clothsim.sim.state import State, update_collider_poses


@dataclass(frozen=True)
class SolverSymplecticEuler:
    """Symplectic Euler on every elastic term, external forces, gravity and mass-proportional air damping.

    Per step, for every free particle::

        v_new = (v + dt * ((f_elastic + f_external) / m + g)) / (1 + c dt)
        x_new = x + dt * v_new

    then contact, collider by collider: the step is swept in the collider's frame (no tunnelling
    through thin or fast colliders), the particle is put on the surface plus thickness, and the
    velocity into the surface is removed and Coulomb friction applied, relative to the moving surface
    (``clothsim.sim.contacts.resolve_contact``). With ``c = 0`` free
    fall is exact at the discrete level, ``x_n = x0 + v0 n dt + g dt^2 n (n + 1) / 2``, and linear
    and angular momentum of the elastic forces are conserved to round-off. The damping ``-c m v`` is taken
    implicitly, so it never destabilises. Stable while ``dt < 2 / omega_max``, ``omega_max`` the
    highest eigenfrequency of the linearised mesh (``run_warnings`` computes it); on a
    harmonic mode of frequency omega the scheme oscillates at ``(2/dt) asin(omega dt / 2)`` with no
    amplitude loss.
    """

    name: ClassVar[str] = "symplectic_euler"
    dynamic: ClassVar[bool] = True
    default_model: ClassVar[str] = "springs"
    min_substeps: ClassVar[int] = 1  # the least steps a frame with solver.substeps = "auto" (sim/steps.py)

    collisions: CollisionPass = field(default_factory=CollisionPass, init=False, repr=False, compare=False)

    def step(self, model: Model, state_in: State, state_out: State, dt: float) -> None:
        state_out.t = state_in.t + dt
        update_collider_poses(model, state_out)
        symplectic_euler_kernel(
            state_in.x, state_in.v, state_out.x, state_out.v, model.inv_mass, model.gravity,
            model.neighbour_offset, model.neighbour, model.neighbour_rest_length, model.neighbour_stiffness,
            model.triangles, model.vertex_triangle_offset, model.vertex_triangle,
            model.membrane_dm_inv, model.membrane_area, model.membrane_matrix,
            model.bend_element, model.bend_weight, model.bend_stiffness, model.vertex_bend_offset, model.vertex_bend,
            model.force_kind, model.force_params, model.force_gusts,
            model.collider_kind, model.collider_params, model.collider_data,
            state_in.collider_pose, state_out.collider_pose, model.collider_thickness, model.collider_friction,
            model.damping, state_in.t, dt,
        )  # fmt: skip
        self.collisions.apply(model, state_in, state_out, dt)

    def stable_time_step(self, model: Model) -> float:
        """Return ``2 / omega_max`` [s] of the rest-state elastic terms (inf without any)."""
        omega_squared = largest_eigenvalue(model, model.stiffness, model.inv_mass, continuum=True)
        return 2.0 / np.sqrt(omega_squared) if omega_squared > 0.0 else np.inf

    def run_warnings(self, model: Model, frame_dt: float, substeps: int) -> list[str]:
        """Warn when ``dt = frame_dt / substeps`` exceeds 90 % of ``2 / omega_max``.

        The margin covers what the rest-state estimate leaves out: tension adds geometric stiffness.
        """
        limit = self.stable_time_step(model)
        safe = 0.9 * limit
        if frame_dt / substeps < safe:
            return []
        return [
            f"symplectic_euler needs dt < {safe * 1e3:.3g} ms at this stiffness and mass (stable limit "
            f"{limit * 1e3:.3g} ms at rest, dt = {frame_dt / substeps * 1e3:.3g} ms): "
            f"use solver.substeps >= {int(np.ceil(frame_dt / safe))}"
        ]


@njit(cache=True, parallel=True)
def symplectic_euler_kernel(
    x_in, v_in, x_out, v_out, inv_mass, gravity,
    neighbour_offset, neighbour, neighbour_rest_length, neighbour_stiffness,
    triangles, vertex_triangle_offset, vertex_triangle, membrane_dm_inv, membrane_area, membrane_matrix,
    bend_element, bend_weight, bend_stiffness, vertex_bend_offset, vertex_bend, force_kind, force_params, force_gusts,
    collider_kind, collider_params, collider_data, pose_in, pose_out, collider_thickness, collider_friction,
    damping, t, dt,
):  # fmt: skip
    """Advance every particle one symplectic Euler step (see SolverSymplecticEuler), in parallel."""
    damp = 1.0 / (1.0 + damping * dt)
    for p in prange(x_in.shape[0]):
        w = inv_mass[p]
        if w == 0.0:  # kinematic: a pin (v = 0) or a handle
            for k in range(3):
                x_out[p, k] = x_in[p, k] + dt * v_in[p, k]
                v_out[p, k] = v_in[p, k]
            continue
        # elastic and external forces
        fx, fy, fz = spring_force(p, x_in, neighbour_offset, neighbour, neighbour_rest_length, neighbour_stiffness)
        gx, gy, gz = continuum_force(
            p, x_in, triangles, vertex_triangle_offset, vertex_triangle, membrane_dm_inv, membrane_area,
            membrane_matrix, bend_element, bend_weight, bend_stiffness, vertex_bend_offset, vertex_bend,
        )  # fmt: skip
        fx += gx
        fy += gy
        fz += gz
        if force_kind.shape[0]:
            ex, ey, ez = external_force(
                p,
                x_in,
                v_in,
                t,
                triangles,
                vertex_triangle_offset,
                vertex_triangle,
                force_kind,
                force_params,
                force_gusts,
            )
            fx += ex
            fy += ey
            fz += ez
        # velocity, then position
        vx = (v_in[p, 0] + dt * (fx * w + gravity[0])) * damp
        vy = (v_in[p, 1] + dt * (fy * w + gravity[1])) * damp
        vz = (v_in[p, 2] + dt * (fz * w + gravity[2])) * damp
        # contact
        px, py, pz, vx, vy, vz = resolve_contact(
            x_in[p, 0], x_in[p, 1], x_in[p, 2],
            x_in[p, 0] + dt * vx, x_in[p, 1] + dt * vy, x_in[p, 2] + dt * vz, vx, vy, vz, dt,
            collider_kind, collider_params, collider_data, pose_in, pose_out, collider_thickness, collider_friction,
        )  # fmt: skip
        x_out[p, 0], x_out[p, 1], x_out[p, 2] = px, py, pz
        v_out[p, 0], v_out[p, 1], v_out[p, 2] = vx, vy, vz
