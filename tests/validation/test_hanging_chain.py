"""A chain hanging from a pin: spring s stretches by g (mass below it) / k."""

import numpy as np
from builders import chain_model

from clothsim.sim.state import initial_state
from clothsim.solvers.relaxation import SolverRelaxation
from clothsim.solvers.symplectic_euler import SolverSymplecticEuler

N, K, M, L0, G = 8, 40.0, 0.03, 0.05, 9.81


def equilibrium():
    """Heights of the pin and the N masses at static equilibrium."""
    mass_below = M * np.arange(N, 0, -1)  # spring s carries masses s..N
    stretch = G * mass_below / K
    return -np.concatenate([[0.0], np.cumsum(L0 + stretch)])


def step_many(model, solver, x0, dt, steps):
    a, b = initial_state(model, x=x0), initial_state(model)
    for _ in range(steps):
        solver.step(model, a, b, dt)
        a, b = b, a
    return a


def test_analytic_equilibrium_stays_put():
    model = chain_model(N, stiffness=K, mass=M, spacing=L0, gravity=(0.0, 0.0, -G))
    x0 = np.zeros((N + 1, 3))
    x0[:, 2] = equilibrium()
    end = step_many(model, SolverSymplecticEuler(), x0, 1e-3, 2000)
    np.testing.assert_allclose(end.x, x0, rtol=0, atol=1e-12)


def test_damped_chain_settles_to_equilibrium():
    model = chain_model(N, stiffness=K, mass=M, spacing=L0, gravity=(0.0, 0.0, -G), damping=5.0)
    end = step_many(model, SolverSymplecticEuler(), model.x_rest, 1e-3, 20000)
    np.testing.assert_allclose(end.x[:, 2], equilibrium(), rtol=0, atol=1e-9)


def test_relaxation_settles_where_strains_balance_gravity_step():
    # per particle: small_amount (strain above - strain below) = gravity_step, so spring s has strain
    # (N - s + 1) gravity_step / small_amount
    model = chain_model(N, stiffness=K, mass=M, spacing=L0, gravity=(0.0, 0.0, -G))
    solver = SolverRelaxation(gravity_step=1e-4, small_amount=0.02)
    end = step_many(model, solver, model.x_rest, 1.0, 20000)
    strain = -np.diff(end.x[:, 2]) / L0 - 1.0
    np.testing.assert_allclose(strain, np.arange(N, 0, -1) * 1e-4 / 0.02, rtol=1e-9)
