"""A chain of N masses fixed at the top: omega_j = 2 sqrt(k/m) sin((2j - 1) pi / (2 (2N + 1)))."""

import numpy as np
import pytest
from builders import chain_model

from clothsim.sim.stability import stiffness_matrix
from clothsim.sim.state import initial_state
from clothsim.solvers.symplectic_euler import SolverSymplecticEuler

N, K, M = 6, 30.0, 0.05


def mode_frequency(j):
    return 2 * np.sqrt(K / M) * np.sin((2 * j - 1) * np.pi / (2 * (2 * N + 1)))


def mode_shape(j):
    n = np.arange(1, N + 1)
    return np.sin((2 * j - 1) * np.pi * n / (2 * N + 1))


def test_eigenfrequencies_of_the_assembled_stiffness():
    model = chain_model(N, stiffness=K, mass=M)
    axial = stiffness_matrix(model, model.stiffness).toarray()[2::3, 2::3][1:, 1:]  # z rows, free masses
    omegas = np.sqrt(np.linalg.eigvalsh(axial / M))
    np.testing.assert_allclose(omegas, [mode_frequency(j) for j in range(1, N + 1)], rtol=1e-12)


@pytest.mark.parametrize("j", [1, 3, N])
def test_a_mode_oscillates_alone_at_its_discrete_frequency(j):
    model = chain_model(N, stiffness=K, mass=M)
    dt = 0.3 / mode_frequency(N)
    shape = mode_shape(j)
    x0 = model.x_rest.copy()
    x0[1:, 2] += 1e-3 * shape
    a, b = initial_state(model, x=x0), initial_state(model)
    theta = 2 * np.arcsin(mode_frequency(j) * dt / 2)
    amplitude_1 = 1e-3 * (1 - 4 * np.sin(theta / 2) ** 2)  # x_1 = x_0 (1 - (omega dt)^2) from rest
    b_coefficient = (amplitude_1 - 1e-3 * np.cos(theta)) / np.sin(theta)
    solver = SolverSymplecticEuler()
    for n in range(1, 3001):
        solver.step(model, a, b, dt)
        a, b = b, a
        expected = 1e-3 * np.cos(n * theta) + b_coefficient * np.sin(n * theta)
        np.testing.assert_allclose(a.x[1:, 2] - model.x_rest[1:, 2], expected * shape, rtol=0, atol=1e-13)
