"""Symplectic Euler blows up within 5 % of dt = 2 / omega_max, and the estimate finds omega_max."""

import numpy as np
import pytest
from builders import grid_model

from clothsim.sim.state import initial_state
from clothsim.solvers.symplectic_euler import SolverSymplecticEuler


@pytest.mark.parametrize("neighbourhood", [8, 24])
@pytest.mark.parametrize("factor, explodes", [(0.95, False), (1.05, True)])
def test_limit_is_sharp(neighbourhood, factor, explodes):
    model = grid_model((8, 8), neighbourhood=neighbourhood, gravity=(0.0, 0.0, 0.0), pinned=[0])
    solver = SolverSymplecticEuler()
    dt = factor * solver.stable_time_step(model)
    x0 = model.x_rest + 1e-8 * np.random.default_rng(5).normal(size=model.x_rest.shape)
    a, b = initial_state(model, x=x0), initial_state(model)
    for _ in range(2000):
        solver.step(model, a, b, dt)
        a, b = b, a
    grown = np.abs(a.x - model.x_rest).max()
    assert (not np.isfinite(grown) or grown > 1e-3) == explodes
