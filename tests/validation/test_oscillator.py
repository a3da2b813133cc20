"""One mass on a spring: period 2 pi sqrt(m/k); symplectic Euler shows (2/dt) asin(omega dt / 2) exactly."""

import numpy as np
import pytest
from builders import chain_model

from clothsim.sim.state import initial_state
from clothsim.solvers.symplectic_euler import SolverSymplecticEuler

K, M, L0 = 50.0, 0.2, 0.1
OMEGA = np.sqrt(K / M)


def displacement_history(dt, steps, amplitude=0.01):
    """Axial displacement of the mass from its rest position at every step, starting at rest."""
    model = chain_model(1, stiffness=K, mass=M, spacing=L0, direction=(1.0, 0.0, 0.0))
    x0 = model.x_rest.copy()
    x0[1, 0] += amplitude
    a, b = initial_state(model, x=x0), initial_state(model)
    history = np.empty(steps + 1)
    history[0] = amplitude
    solver = SolverSymplecticEuler()
    for n in range(1, steps + 1):
        solver.step(model, a, b, dt)
        a, b = b, a
        history[n] = a.x[1, 0] - L0
    assert np.allclose(a.x[1, 1:], 0.0)  # motion stays on the spring axis
    return history


def test_discrete_solution_exactly():
    """x_n = A cos(n theta) + B sin(n theta) with cos(theta) = 1 - (omega dt)^2 / 2: constant amplitude."""
    dt = 0.5 / OMEGA
    history = displacement_history(dt, 4000)
    theta = 2.0 * np.arcsin(OMEGA * dt / 2.0)
    n = np.arange(len(history))
    # x_1 = x_0 (1 - (omega dt)^2) from a start at rest fixes B
    b = (history[1] - history[0] * np.cos(theta)) / np.sin(theta)
    predicted = history[0] * np.cos(n * theta) + b * np.sin(n * theta)
    np.testing.assert_allclose(history, predicted, rtol=0, atol=1e-12)
    assert theta / dt == pytest.approx((2 / dt) * np.arcsin(OMEGA * dt / 2), rel=1e-15)
    assert theta / dt > OMEGA * 1.01  # the discrete frequency really differs from omega at this dt


def test_period_converges_to_two_pi_sqrt_m_over_k():
    dt = 1e-4
    period = 2 * np.pi * np.sqrt(M / K)
    history = displacement_history(dt, int(10 * period / dt))
    # upward zero crossings, linearly interpolated
    up = np.flatnonzero((history[:-1] < 0) & (history[1:] >= 0))
    crossings = up + history[up] / (history[up] - history[up + 1])
    measured = np.mean(np.diff(crossings)) * dt
    assert measured == pytest.approx(period, rel=1e-5)
