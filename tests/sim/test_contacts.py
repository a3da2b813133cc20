"""Contacts: no tunnelling through thin or fast colliders, moving surfaces push and drag the cloth."""

import numpy as np
import pytest
from builders import grid_model

from clothsim.geometry.colliders import ColliderBox, ColliderSphere, Motion
from clothsim.sim.simulate import simulate
from clothsim.sim.state import initial_state
from clothsim.solvers import make_solver


def run(model, frames, *, substeps=10, v=None, fps=60):
    return list(simulate(model, initial_state(model, v=v), make_solver("symplectic_euler"),
                         frame_dt=1 / fps, substeps=substeps, frame_count=frames))  # fmt: skip


def test_fast_particles_do_not_tunnel_through_a_thin_plate():
    plate = ColliderBox(center=(0.0, 0.0, 0.5), size=(2.0, 2.0, 0.004), thickness=0.001)
    model = grid_model((5, 5), stiffness=(0.0, 0.0, 0.0), center=(0.0, 0.0, 1.0), colliders=(plate,))
    # 40 m/s down: 6.7 cm per step, fifteen times the plate's thickness
    frames = run(model, 3, substeps=10, v=np.tile((0.0, 0.0, -40.0), (25, 1)))
    assert np.all(frames[-1].x[:, 2] > 0.5)
    phi, _ = plate.signed_distance(frames[-1].x)
    np.testing.assert_allclose(phi, plate.thickness, atol=1e-9)


def test_a_fast_thin_plate_sweeps_up_what_it_passes():
    """Resting particles, a 4 mm plate rising at 40 m/s (6.7 cm per step): the plate would pass them within a
    step, so what counts is the step relative to the plate, not the particles' own (zero) step."""
    plate = ColliderBox(center=(0.0, 0.0, -0.05), size=(2.0, 2.0, 0.004), thickness=0.001,
                        motion=Motion(velocity=(0.0, 0.0, 40.0)))  # fmt: skip
    model = grid_model((5, 5), stiffness=(0.0, 0.0, 0.0), center=(0.0, 0.0, 0.0), gravity=(0.0, 0.0, 0.0),
                       colliders=(plate,))  # fmt: skip
    frames = run(model, 1, substeps=10)
    plate_z = -0.05 + 40.0 * frames[-1].t
    assert np.all(frames[-1].x[:, 2] > plate_z)  # carried on top of the plate, not left below it
    np.testing.assert_allclose(frames[-1].v[:, 2], 40.0, rtol=1e-3)


def test_a_fast_sphere_carries_what_it_hits_head_on():
    ball = ColliderSphere(center=(0.0, 0.0, -0.3), radius=0.05, motion=Motion(velocity=(0.0, 0.0, 30.0)))
    # a 2 mm patch of free particles on the sphere's path, which meets them head on
    model = grid_model((3, 3), size=(0.002, 0.002), stiffness=(0.0, 0.0, 0.0), center=(0.0, 0.0, 0.0),
                       gravity=(0.0, 0.0, 0.0), colliders=(ball,))  # fmt: skip
    # 30 m/s at 600 steps/s: 5 cm per step, the sphere's radius
    frames = run(model, 2, substeps=10)
    ball_z = -0.3 + 30.0 * frames[-1].t
    assert np.all(frames[-1].x[:, 2] > ball_z + ball.radius)  # in front of the sphere, not behind it
    np.testing.assert_allclose(frames[-1].v[:, 2], 30.0, rtol=1e-3)
    phi, _ = ball.signed_distance(frames[-1].x, t=frames[-1].t)
    assert phi.min() >= ball.thickness - 1e-9


def test_a_moving_sphere_pushes_the_cloth_along():
    ball = ColliderSphere(center=(0.0, -0.4, 0.0), radius=0.15, friction=0.3, motion=Motion(velocity=(0.0, 1.5, 0.0)))
    model = grid_model((12, 12), size=(0.6, 0.6), center=(0.0, 0.0, 0.0), gravity=(0.0, 0.0, 0.0), colliders=(ball,))
    upright = model.x_rest[:, [0, 2, 1]]  # the cloth in the xz plane, the sphere coming along +y
    frames = list(simulate(model, initial_state(model, x=upright), make_solver("symplectic_euler"),
                           frame_dt=1 / 60, substeps=40, frame_count=30))  # fmt: skip
    momentum = (model.mass[:, None] * frames[-1].v).sum(axis=0)
    assert momentum[1] > 0.0 and abs(momentum[1]) > 10 * max(abs(momentum[0]), abs(momentum[2]))
    assert frames[-1].x[:, 1].mean() > 0.05


def test_friction_drags_cloth_on_a_moving_belt():
    belt = ColliderBox(center=(0.0, 0.0, -0.05), size=(4.0, 4.0, 0.1), friction=0.8,
                       motion=Motion(velocity=(0.5, 0.0, 0.0)))  # fmt: skip
    model = grid_model((6, 6), size=(0.2, 0.2), center=(0.0, 0.0, belt.thickness), colliders=(belt,))
    frames = run(model, 60, substeps=40)
    # static friction: the cloth rides the belt at its speed
    np.testing.assert_allclose(frames[-1].v[:, 0], 0.5, atol=1e-6)
    assert frames[-1].x[:, 0].mean() == pytest.approx(0.5 * frames[-1].t, abs=0.02)
