import numpy as np
import pytest
from builders import grid_model

from clothsim.geometry.colliders import ColliderPlane
from clothsim.sim.state import initial_state
from clothsim.solvers.relaxation import SolverRelaxation


def one_step(model, x0, solver):
    state_in = initial_state(model, x=x0)
    state_out = initial_state(model)
    solver.step(model, state_in, state_out, 0.01)
    return state_out


def stretched_square():
    """A 1 m 2 x 2 net (4-stencil, L0 = 1) whose particle 3 is pulled 0.5 m along +x."""
    x0 = np.array([[-0.5, -0.5, 0.0], [0.5, -0.5, 0.0], [-0.5, 0.5, 0.0], [1.0, 0.5, 0.0]])
    return x0


def test_one_step_by_hand():
    model = grid_model((2, 2), neighbourhood=4)
    solver = SolverRelaxation(gravity_step=0.1, small_amount=0.2)
    out = one_step(model, stretched_square(), solver)
    # spring 2-3: d = (1.5, 0, 0), strain 0.5 -> pull 0.5 * 0.2 = 0.1 m along x
    # spring 1-3: d = (0.5, 1, 0), L = sqrt(1.25): move (d / L) (L - 1) / 1 * 0.2 = pull * d
    pull = 0.2 * (np.sqrt(1.25) - 1.0) / np.sqrt(1.25)
    expected = np.array(
        [
            [-0.5, -0.5, -0.1],  # both springs at rest: gravity only
            [0.5 + 0.5 * pull, -0.5 + 1.0 * pull, -0.1],
            [-0.5 + 0.1, 0.5, -0.1],
            [1.0 - 0.1 - 0.5 * pull, 0.5 - 1.0 * pull, -0.1],
        ]
    )
    np.testing.assert_allclose(out.x, expected, rtol=0, atol=1e-15)
    assert np.array_equal(out.v, np.zeros((4, 3)))


def test_projection_onto_surface_plus_thickness():
    floor = ColliderPlane(point=(0.0, 0.0, -0.05), thickness=0.01)
    model = grid_model((2, 2), neighbourhood=4, colliders=(floor,))
    out = one_step(model, stretched_square(), SolverRelaxation(gravity_step=0.1, small_amount=0.2))
    np.testing.assert_allclose(out.x[:, 2], -0.04, rtol=0, atol=1e-15)


def test_gravity_direction_is_normalised_and_zero_gravity_means_none():
    model = grid_model((2, 2), neighbourhood=4, gravity=(3.0, 0.0, -4.0))
    out = one_step(model, model.x_rest, SolverRelaxation(gravity_step=0.5, small_amount=0.2))
    np.testing.assert_allclose(out.x - model.x_rest, np.tile((0.3, 0.0, -0.4), (4, 1)), atol=1e-15)
    still = grid_model((2, 2), neighbourhood=4, gravity=(0.0, 0.0, 0.0))
    assert np.array_equal(one_step(still, still.x_rest, SolverRelaxation()).x, still.x_rest)


def test_warns_when_small_amount_is_unstable():
    model = grid_model((32, 32), neighbourhood=24)
    assert SolverRelaxation(small_amount=0.004).run_warnings(model, 1 / 60, 40) == []
    (message,) = SolverRelaxation(small_amount=0.008).run_warnings(model, 1 / 60, 40)
    assert "small_amount < 0.006" in message


@pytest.mark.parametrize("factor, grows", [(0.95, False), (1.05, True)])
def test_stability_bound_is_sharp(factor, grows):
    """Below 2 / lambda_max a perturbation of the rest state decays; above it, it grows."""
    from clothsim.sim.stability import largest_eigenvalue

    model = grid_model((8, 8), neighbourhood=8, gravity=(0.0, 0.0, 0.0))
    bound = 2.0 / largest_eigenvalue(model, 1.0 / model.rest_length, np.ones(64))
    solver = SolverRelaxation(small_amount=factor * bound)
    x = model.x_rest + 1e-7 * np.random.default_rng(3).normal(size=(64, 3))
    a, b = initial_state(model, x=x), initial_state(model)
    for _ in range(600):
        solver.step(model, a, b, 1.0)
        a, b = b, a
    drift = np.abs(a.x - a.x.mean(axis=0) - (model.x_rest - model.x_rest.mean(axis=0))).max()
    assert (drift > 1e-4) == grows
