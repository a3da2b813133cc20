"""Moving the handles' particles step by step (``clothsim.sim.handles``), called by the frame loop.

Before each step ``HandleDriver.prepare`` gives every held particle the velocity that brings it, from where it
is, to its place at the step's end; the solvers move kinematic particles by ``dt v``. A particle the
self-collision bound held back so catches up at the next step instead of jumping.

A body feels what it holds: before each step it takes the impulse ``dt (f_elastic + m g)`` of each held particle
at that particle's place: the cloth's pull on it and its weight, what a hand holding it would feel (explicit; the
particles' own inertia is left out, a share m / M of the body's). The body's pose at the step's end is its free
flight over the step (``advance_bodies``), exact while it touches nothing.

At ``release`` [s] a handle's particles get their own inverse mass back: ``prepare`` then returns a new Model,
and the solvers rebuild what they keep of the old one.
"""

import dataclasses

import numpy as np
from numba import njit

from clothsim.core.types import frozen
from clothsim.geometry.motion import POSE_WIDTH, collider_pose, to_world
from clothsim.sim.bodies import advance_bodies, apply_impulse, world_inverse_inertia
from clothsim.sim.elastic import continuum_force
from clothsim.sim.handles import TARGET_BODY, TARGET_COLLIDER, Handle
from clothsim.sim.model import Model
from clothsim.sim.springs import spring_force
from clothsim.sim.state import State


class HandleDriver:
    """The scratch arrays the handles reuse from step to step (allocated once)."""

    def __init__(self, model: Model) -> None:
        count = model.body_count
        self.pose = np.empty(POSE_WIDTH)
        self.inverse = np.empty((3, 3))
        self.flight = [np.empty((count, width)) for width in (3, 4, 3, 3, POSE_WIDTH)]  # x, q, v, w, pose

    def prepare(self, model: Model, state: State, dt: float) -> Model:
        """Let go of the handles due at ``state.t``, then set the held particles' velocities for a step of ``dt``
        [s] and push the bodies that hold particles; return the model to step (a new one after a release)."""
        if any(handle.release <= state.t for handle in model.handles):
            model = released(model, state.t)
        flown = False
        for handle in model.handles:
            if handle.target == TARGET_BODY:
                b = handle.index
                world_inverse_inertia(state.body_pose[b], model.body_inertia[b], self.inverse)
                _pull_body(b, handle.particles, state.x, state.bodies_x, state.bodies_v, state.bodies_w, self.inverse,
                           model.body_mass[b], model.mass, model.gravity, dt, model.neighbour_offset,
                           model.neighbour, model.neighbour_rest_length, model.neighbour_stiffness, model.triangles,
                           model.vertex_triangle_offset, model.vertex_triangle, model.membrane_dm_inv,
                           model.membrane_area, model.membrane_matrix, model.bend_element, model.bend_weight,
                           model.bend_stiffness, model.vertex_bend_offset, model.vertex_bend)  # fmt: skip
        for handle in model.handles:
            if handle.target == TARGET_BODY:
                if not flown:  # every body's free flight over the step, once its pulls are in
                    advance_bodies(state.bodies_x, state.bodies_q, state.bodies_v, state.bodies_w, *self.flight[:4],
                                   model.body_inertia, model.gravity, dt, self.flight[4])  # fmt: skip
                    flown = True
                pose = self.flight[4][handle.index]
            elif handle.target == TARGET_COLLIDER:
                c = handle.index
                collider_pose(state.t + dt, model.collider_rest_pose[c], model.collider_motion[c],
                              model.collider_keyframes, self.pose)  # fmt: skip
                pose = self.pose
            else:
                collider_pose(state.t + dt, handle.rest_pose, handle.motion, handle.keyframes, self.pose)
                pose = self.pose
            _follow(pose, handle.particles, handle.local, state.x, state.v, dt)
        return model


def held(model: Model, handles: tuple[Handle, ...]) -> Model:
    """Return ``model`` with ``handles`` added, their particles pinned while held."""
    inv_mass = np.array(model.inv_mass)
    for handle in handles:
        inv_mass[handle.particles] = 0.0
    return dataclasses.replace(model, inv_mass=frozen(inv_mass, np.float64), handles=model.handles + tuple(handles))


def released(model: Model, t: float) -> Model:
    """Return ``model`` without the handles due at ``t`` [s], their particles free again."""
    inv_mass = np.array(model.inv_mass)
    kept = []
    for handle in model.handles:
        if handle.release <= t:
            inv_mass[handle.particles] = 1.0 / model.mass[handle.particles]
        else:
            kept.append(handle)
    return dataclasses.replace(model, inv_mass=frozen(inv_mass, np.float64), handles=tuple(kept))


@njit(cache=True)
def _follow(pose, particles, local, x, v, dt):
    """v = (target - x) / dt for each held particle: it reaches its place in the frame ``pose`` after dt [s]."""
    for k in range(particles.shape[0]):
        p = particles[k]
        tx, ty, tz = to_world(pose, local[k, 0], local[k, 1], local[k, 2])
        v[p, 0] = (tx - x[p, 0]) / dt
        v[p, 1] = (ty - x[p, 1]) / dt
        v[p, 2] = (tz - x[p, 2]) / dt


@njit(cache=True)
def _pull_body(b, particles, x, body_x, body_v, body_w, inverse, body_mass, mass, gravity, dt,
               neighbour_offset, neighbour, neighbour_rest_length, neighbour_stiffness, triangles,
               vertex_triangle_offset, vertex_triangle, membrane_dm_inv, membrane_area, membrane_matrix,
               bend_element, bend_weight, bend_stiffness, vertex_bend_offset, vertex_bend):  # fmt: skip
    """Give body b the impulse dt (f_elastic + m g) [N s] of each particle it holds, at that particle."""
    for k in range(particles.shape[0]):
        p = particles[k]
        fx, fy, fz = spring_force(p, x, neighbour_offset, neighbour, neighbour_rest_length, neighbour_stiffness)
        gx, gy, gz = continuum_force(p, x, triangles, vertex_triangle_offset, vertex_triangle, membrane_dm_inv,
                                     membrane_area, membrane_matrix, bend_element, bend_weight, bend_stiffness,
                                     vertex_bend_offset, vertex_bend)  # fmt: skip
        jx = dt * (fx + gx + mass[p] * gravity[0])
        jy = dt * (fy + gy + mass[p] * gravity[1])
        jz = dt * (fz + gz + mass[p] * gravity[2])
        rx, ry, rz = x[p, 0] - body_x[b, 0], x[p, 1] - body_x[b, 1], x[p, 2] - body_x[b, 2]
        apply_impulse(b, body_v, body_w, inverse, 1.0 / body_mass, rx, ry, rz, jx, jy, jz)
