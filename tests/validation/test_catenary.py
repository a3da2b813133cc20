"""A stiff chain pinned at both ends at span 2a hangs as the catenary h = c (cosh(a/c) - 1), 2 c sinh(a/c) = L."""

import numpy as np
import pytest
from scipy.optimize import brentq

from clothsim.geometry.mesh import TriangleMesh
from clothsim.geometry.stencil import SpringClass, Springs
from clothsim.sim.model import build_model
from clothsim.sim.state import initial_state
from clothsim.solvers.symplectic_euler import SolverSymplecticEuler

LINKS, LENGTH, SPAN, MASS = 40, 1.0, 0.8, 0.2  # links, chain length [m], span 2a [m], total mass [kg]


def catenary_sag(length: float, span: float) -> float:
    a = span / 2
    c = brentq(lambda c: 2 * c * np.sinh(a / c) - length, 1e-3, 1e3)
    return c * (np.cosh(a / c) - 1)


def test_hanging_chain_is_a_catenary():
    count = LINKS + 1
    x = np.zeros((count, 3))
    x[:, 0] = np.linspace(-SPAN / 2, SPAN / 2, count)  # straight, compressed: gravity lets it fall into shape
    pairs = np.stack([np.arange(LINKS), np.arange(1, count)], axis=1).astype(np.int32)
    springs = Springs(pairs=pairs, rest_length=np.full(LINKS, LENGTH / LINKS),
                      spring_class=np.full(LINKS, SpringClass.STRUCTURAL, dtype=np.int8))  # fmt: skip
    mesh = TriangleMesh(x=x, triangles=np.zeros((0, 3)), uv=np.zeros((count, 2)))
    # EA = k l = 5000 N against a tension of about 1 N: stretch below 1e-3 of the length
    model = build_model(mesh, springs, stiffness=2e5, mass=MASS / count, pinned=[0, LINKS], damping=8.0)
    solver = SolverSymplecticEuler()
    dt = 0.5 * solver.stable_time_step(model)
    state = initial_state(model, x=x + np.array([0.0, 0.0, -1e-3]) * np.sin(np.linspace(0, np.pi, count))[:, None])
    spare = initial_state(model)
    for _ in range(int(4.0 / dt)):
        solver.step(model, state, spare, dt)
        state, spare = spare, state
    assert np.abs(state.v).max() < 1e-4  # settled
    sag = -state.x[LINKS // 2, 2]
    # the discrete chain and the small stretch shift the sag by well under 0.5 %
    assert sag == pytest.approx(catenary_sag(LENGTH, SPAN), rel=5e-3)
    assert np.all(state.x[:, 2] <= 1e-12) and np.allclose(state.x[:, 1], 0.0)
