"""Stitches (``clothsim.sim.stitches``): the pull keeps momentum; a strip's edges close on schedule and stay
closed under every dynamic solver, with self-collision taking the stitched particles for one vertex."""


import numpy as np
import pytest

from clothsim.sim.stitches import pull_stitches
from clothsim.solvers import SOLVERS
from tests.builders import grid_model, stable_frames

DYNAMIC = sorted(name for name, solver in SOLVERS.items() if solver.dynamic)
FRAME_DT = 1.0 / 60.0
SEWING = 0.5  # s
NX, NY = 16, 5


def strip(**args):
    """A 0.6 m x 0.15 m strip in zero gravity, its left edge stitched to its right (j by j)."""
    left = np.arange(NY) * NX
    return grid_model((NX, NY), size=(0.6, 0.15), gravity=(0.0, 0.0, 0.0), stiffness=(2000.0, 500.0, 200.0),
                      stitches=np.stack([left, left + NX - 1], 1),
                      sewing_time=SEWING, **args)  # fmt: skip


def frames(model, name, count):
    return stable_frames(model, name, count, FRAME_DT)


def test_stitched_particles_are_one_vertex_to_self_collision():
    model = strip()
    assert np.array_equal(model.vertex_class[NX - 1 :: NX], np.arange(NY) * NX)
    assert np.array_equal(model.vertex_class[1 : NX - 1], np.arange(1, NX - 1))
    assert np.allclose(model.stitch_gap, 0.6)


def test_the_pull_keeps_momentum_and_leaves_each_pair_at_its_allowed_gap():
    rng = np.random.default_rng(3)
    x, v = rng.normal(size=(40, 3)), rng.normal(size=(40, 3))
    inv_mass = rng.uniform(0.5, 2.0, 40)
    inv_mass[7] = 0.0  # pinned: stays, its partner goes all the way
    pairs = np.array([[2 * k, 2 * k + 1] for k in range(20)], dtype=np.int32)
    gap = np.linalg.norm(x[pairs[:, 1]] - x[pairs[:, 0]], axis=1)
    sewing = np.full(20, 2.0)
    x0, v0, dt, t = x.copy(), v.copy(), 0.01, 1.5
    none = strip()  # no colliders
    colliders = (none.collider_kind, none.collider_params, none.collider_data, none.collider_rest_pose,
                 none.collider_thickness)  # fmt: skip
    assert pull_stitches(x, v, inv_mass, pairs, gap, sewing, t, dt, True, *colliders) == 20
    assert np.allclose(np.linalg.norm(x[pairs[:, 1]] - x[pairs[:, 0]], axis=1), gap * (1.0 - t / 2.0))
    mass = 1.0 / np.maximum(inv_mass, 1e-300)
    mass[[6, 7]] = 0.0  # the pinned pair pushes on its pin: momentum is kept by the others
    assert np.abs(mass @ (x - x0)).max() < 1e-12 and np.abs(mass @ (v - v0)).max() < 1e-10
    assert np.array_equal(x[7], x0[7]) and np.allclose(v - v0, (x - x0) / dt)
    pull_stitches(x, v, inv_mass, pairs, gap, sewing, 3.0, dt, True, *colliders)  # after the sewing time: closed
    assert np.abs(x[pairs[:, 1]] - x[pairs[:, 0]]).max() < 1e-12


@pytest.mark.parametrize("solver", DYNAMIC)
def test_a_strip_sewn_into_a_tube_closes_on_schedule(solver):
    model = strip()
    for state in frames(model, solver, 36):
        gap = np.linalg.norm(state.x[model.stitches[:, 1]] - state.x[model.stitches[:, 0]], axis=1)
        assert gap.max() <= 0.6 * max(0.0, 1.0 - state.t / SEWING) + 1e-9, f"open at t = {state.t}"
    assert gap.max() < 1e-9  # closed after the sewing time


@pytest.mark.parametrize("solver", DYNAMIC)
def test_self_collision_lets_a_stitch_close_and_stay_closed(solver):
    """Self-collision keeps layers 3 mm apart; a closed stitch is one vertex to it, so it stays closed."""
    model = strip(self_collision=True, thickness=0.003)
    for state in frames(model, solver, 45)[31:]:  # from 0.02 s after the sewing time
        gap = np.linalg.norm(state.x[model.stitches[:, 1]] - state.x[model.stitches[:, 0]], axis=1)
        assert gap.max() < 1e-3, f"open at t = {state.t}"


def test_a_pull_that_would_end_inside_a_collider_ends_on_its_side():
    """Two particles on a sphere's offset surface, 90 deg apart: their midpoint is inside; the pull leaves both on
    the offset surface instead, with the velocity change of that move."""
    from clothsim.geometry.colliders import ColliderSphere

    model = grid_model((2, 2), colliders=(ColliderSphere(center=(0.0, 0.0, 0.0), radius=0.5, thickness=0.01),))
    colliders = (model.collider_kind, model.collider_params, model.collider_data, model.collider_rest_pose,
                 model.collider_thickness)  # fmt: skip
    x = np.array([[0.51, 0.0, 0.0], [0.0, 0.51, 0.0]])
    v = np.zeros((2, 3))
    pull_stitches(x, v, np.ones(2), np.array([[0, 1]]), np.array([0.7]), np.array([0.0]), 1.0, 0.01, True,
                  *colliders)  # fmt: skip
    np.testing.assert_allclose(np.linalg.norm(x, axis=1), 0.51, atol=1e-12)
    np.testing.assert_allclose(x[0], x[1], atol=1e-12)
    np.testing.assert_allclose(v, (x - [[0.51, 0.0, 0.0], [0.0, 0.51, 0.0]]) / 0.01, atol=1e-9)


@pytest.mark.parametrize("t", [0.5, 1.5, 3.0])  # s: open, pulled in (slack or taut), closed
def test_the_stitch_springs_forces_and_hessian_are_derivatives_of_their_energy(t):
    """The implicit solvers' stitch term: force = -dE/dx and Hessian = -df/dx (central differences), with each
    pair's allowed gap shrinking to zero by the sewing time (2 s) and no force on a pair closer than allowed."""
    from clothsim.sim.stitches import add_stitch_forces, add_stitch_hessian, allowed_gap, stitch_energy

    rng = np.random.default_rng(5)
    x = rng.normal(size=(8, 3)) * 0.1
    pairs = np.array([[0, 1], [2, 3], [4, 5], [6, 7]], dtype=np.int32)
    gap = np.linalg.norm(x[pairs[:, 1]] - x[pairs[:, 0]], axis=1) * np.array([0.5, 1.2, 2.0, 1.0])
    sewing, k = np.full(4, 2.0), 3.0e4
    slot = np.arange(16).reshape(4, 4)  # blocks aa, ab, ba, bb of each stitch, in their own slots

    def forces(y):
        f = np.zeros_like(y)
        add_stitch_forces(y, pairs, gap, sewing, t, k, f)
        return f

    def dense_hessian(y):
        values = np.zeros((16, 3, 3))
        add_stitch_hessian(y, pairs, gap, sewing, t, k, slot, values)
        h = np.zeros((24, 24))
        for s, (a, b) in enumerate(pairs):
            for corner, (i, j) in enumerate(((a, a), (a, b), (b, a), (b, b))):
                h[3 * i : 3 * i + 3, 3 * j : 3 * j + 3] += values[slot[s, corner]]
        return h

    step = 1e-6
    force_fd, hessian_fd = np.zeros(24), np.zeros((24, 24))
    for column in range(24):
        plus, minus = x.copy().ravel(), x.copy().ravel()
        plus[column] += step
        minus[column] -= step
        plus, minus = plus.reshape(8, 3), minus.reshape(8, 3)
        force_fd[column] = -(stitch_energy(plus, pairs, gap, sewing, t, k) -
                             stitch_energy(minus, pairs, gap, sewing, t, k)) / (2 * step)  # fmt: skip
        hessian_fd[:, column] = -(forces(plus) - forces(minus)).ravel() / (2 * step)
    np.testing.assert_allclose(forces(x).ravel(), force_fd, atol=1e-6 * k * 0.1)
    np.testing.assert_allclose(dense_hessian(x), hessian_fd, atol=1e-5 * k)
    length = np.linalg.norm(x[pairs[:, 1]] - x[pairs[:, 0]], axis=1)
    slack = np.array([length[s] <= allowed_gap(gap[s], 2.0, t) for s in range(4)])
    assert np.all(forces(x)[pairs[slack]] == 0.0) and (t < 2.0 or not slack.any())
