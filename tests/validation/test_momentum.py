"""Internal forces sum to zero: linear and angular momentum of a free cloth are conserved."""

import numpy as np
from builders import grid_model

from clothsim.sim.state import initial_state
from clothsim.solvers.symplectic_euler import SolverSymplecticEuler


def test_linear_and_angular_momentum_of_a_free_tumbling_cloth():
    model = grid_model((10, 10), neighbourhood=24, gravity=(0.0, 0.0, 0.0))
    rng = np.random.default_rng(7)
    x0 = model.x_rest + 0.01 * rng.normal(size=model.x_rest.shape)
    v0 = rng.normal(size=x0.shape) + np.cross((0.0, 0.0, 3.0), x0)  # random motion plus a spin
    a, b = initial_state(model, x=x0, v=v0), initial_state(model)
    m = model.mass[:, None]

    def momenta(state):
        return (m * state.v).sum(axis=0), np.cross(state.x, m * state.v).sum(axis=0)

    linear0, angular0 = momenta(a)
    solver = SolverSymplecticEuler()
    for _ in range(2000):
        solver.step(model, a, b, 2e-4)
        a, b = b, a
    linear, angular = momenta(a)
    assert np.abs(a.x - x0).max() > 0.05  # it really moved and deformed
    np.testing.assert_allclose(linear, linear0, rtol=0, atol=1e-12 * np.abs(m * v0).sum())
    np.testing.assert_allclose(angular, angular0, rtol=0, atol=1e-11 * np.abs(np.cross(x0, m * v0)).sum())
