"""Handles (``clothsim.sim.handles``, ``clothsim.sim.handle_driver``): held particles follow keyframes, colliders and
bodies exactly, a body feels the cloth it holds, and a released handle lets go, under every dynamic solver."""


import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

from clothsim.geometry.colliders import ColliderSphere, Motion
from clothsim.sim.bodies import BodySphere
from clothsim.sim.handle_driver import held
from clothsim.sim.handles import TARGET_BODY, TARGET_COLLIDER, attached_handle, keyframed_handle
from clothsim.sim.state import initial_state
from clothsim.solvers import SOLVERS
from tests.builders import grid_model, stable_frames

DYNAMIC = sorted(name for name, solver in SOLVERS.items() if solver.dynamic)
FRAME_DT = 1.0 / 60.0
KEYS = [(0.05, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)), (0.2, (0.1, -0.05, 0.3), (0.0, 0.0, 90.0)),
        (0.3, (0.2, 0.0, 0.3), (30.0, 0.0, 90.0))]  # fmt: skip


def frames(model, name, count, substeps=8):
    return stable_frames(model, name, count, FRAME_DT, substeps)


def expected_keyframed(x0, t):
    """The held particles at t [s]: the centroid's offset linear in time, the rotation slerped (scipy's)."""
    times = [0.0] + [key[0] for key in KEYS]
    offsets = np.array([(0.0, 0.0, 0.0)] + [key[1] for key in KEYS])
    rotations = Rotation.from_euler("xyz", [(0.0, 0.0, 0.0)] + [key[2] for key in KEYS], degrees=True)
    u = min(max(t, 0.0), times[-1])
    offset = np.array([np.interp(u, times, offsets[:, a]) for a in range(3)])
    centroid = x0.mean(axis=0)
    return (x0 - centroid) @ Slerp(times, rotations)([u])[0].as_matrix().T + centroid + offset


@pytest.mark.parametrize("solver", DYNAMIC)
def test_keyframed_particles_follow_their_keyframes_exactly(solver):
    model = grid_model((6, 6), size=(0.5, 0.5), gravity=(0.0, 0.0, -9.81))
    top = np.flatnonzero(np.isclose(model.x_rest[:, 1], model.x_rest[:, 1].max()))
    model = held(model, (keyframed_handle(top, model.x_rest, KEYS),))
    assert (model.inv_mass[top] == 0.0).all() and (model.inv_mass[:30] > 0.0).all()
    states = frames(model, solver, 24)
    for state in states:
        assert np.abs(state.x[top] - expected_keyframed(model.x_rest[top], state.t)).max() < 1e-9
    assert np.isfinite(states[-1].x).all()
    # the rest of the cloth was carried along: it hangs below the lifted edge (falling freely it would be 0.8 m lower)
    assert states[-1].x[:30, 2].mean() > model.x_rest[:30, 2].mean() - 0.1


@pytest.mark.parametrize("solver", DYNAMIC)
def test_a_released_handle_lets_go_and_the_cloth_falls_freely(solver):
    model = grid_model((5, 5), size=(0.4, 0.4), gravity=(0.0, 0.0, -9.81))
    top = np.flatnonzero(np.isclose(model.x_rest[:, 1], model.x_rest[:, 1].max()))
    release = 5 * FRAME_DT
    model = held(model, (keyframed_handle(top, model.x_rest, [(0.0, (0.0, 0.0, 0.2), (0.0, 0.0, 0.0))], release),))
    states = frames(model, solver, 12)
    lifted = model.x_rest[top] + (0.0, 0.0, 0.2)
    assert np.abs(states[4].x[top] - lifted).max() < 1e-12  # held at t = release - dt
    # after the release the whole cloth falls freely: its momentum grows by M g per second (the elastic forces are
    # internal); held, the handle carried its weight
    total = model.mass.sum()
    velocity = [model.mass @ s.v / total for s in states]
    assert abs((velocity[11][2] - velocity[6][2]) / (5 * FRAME_DT) + 9.81) < 0.02 * 9.81
    assert abs((velocity[4][2] - velocity[1][2]) / (3 * FRAME_DT) + 9.81) > 0.2 * 9.81
    assert np.linalg.norm(states[-1].x[top] - lifted, axis=1).min() > 0.01  # the stretched cloth snaps back


@pytest.mark.parametrize("solver", DYNAMIC)
def test_particles_attached_to_a_moving_collider_move_with_it(solver):
    sphere = ColliderSphere(center=(0.0, 0.6, 1.0), radius=0.05, motion=Motion(velocity=(0.5, 0.0, 1.0),
                                                                                angular_velocity=(0.0, 0.0, 3.0)))
    model = grid_model((5, 5), size=(0.4, 0.4), colliders=(sphere,), gravity=(0.0, 0.0, -9.81))
    corner = np.array([24])
    start = initial_state(model)
    model = held(model, (attached_handle(corner, model.x_rest, TARGET_COLLIDER, 0, start.collider_pose[0]),))
    for state in frames(model, solver, 10):
        angle = 3.0 * state.t
        turn = Rotation.from_rotvec((0.0, 0.0, angle)).as_matrix()
        centre = np.array((0.0, 0.6, 1.0)) + state.t * np.array((0.5, 0.0, 1.0))
        expected = (model.x_rest[corner] - (0.0, 0.6, 1.0)) @ turn.T + centre
        assert np.abs(state.x[corner] - expected).max() < 1e-9


@pytest.mark.parametrize("solver", DYNAMIC)
def test_a_body_feels_the_cloth_it_drags(solver):
    """No gravity: a 0.05 kg sphere at 1 m/s drags a resting cloth by one edge. The cloth's pull slows the body;
    the momentum the cloth gains is what the body loses (the held particles' own inertia is left out, 1/9 of the
    cloth's mass here)."""
    body = BodySphere(center=(-0.3, 0.0, 1.0), radius=0.05, mass=0.05, velocity=(1.0, 0.0, 0.0))
    model = grid_model((3, 3), size=(0.4, 0.4), bodies=(body,), gravity=(0.0, 0.0, 0.0))
    edge = np.flatnonzero(np.isclose(model.x_rest[:, 0], model.x_rest[:, 0].min()))[:1]
    start = initial_state(model)
    model = held(model, (attached_handle(edge, model.x_rest, TARGET_BODY, 0, start.body_pose[0]),))
    states = frames(model, solver, 30, substeps=16)
    last = states[-1]
    momentum = 0.05 * last.bodies_v[0] + model.mass @ last.v
    assert last.bodies_v[0, 0] < 0.9  # the body slowed: it pulls the cloth's weight along
    assert abs(momentum[0] - 0.05) < 0.12 * 0.05
    assert np.abs(last.bodies_w[0]).max() > 0.1  # pulled off its centre, it turns
    rotation = last.body_pose[0, 3:12].reshape(3, 3)
    offset = (last.x[edge] - last.bodies_x[0]) @ rotation  # in the body's frame
    assert np.abs(offset - (model.x_rest[edge] - (-0.3, 0.0, 1.0))).max() < 1e-9  # held where it was
