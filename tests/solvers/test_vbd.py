"""Vertex Block Descent: the minimiser of backward Euler's potential, the residual it stops on, its colouring."""

import numpy as np
import pytest
from builders import grid_model

from clothsim.sim.elastic import elastic_energy, elastic_forces
from clothsim.sim.hessian import assemble, block_pattern
from clothsim.sim.material import Material
from clothsim.sim.residual import potential_residual, weight_norm
from clothsim.sim.state import initial_state
from clothsim.solvers.implicit_euler import SolverImplicitEuler
from clothsim.solvers.vbd import SolverVBD, vertex_colours, vertex_systems

MATERIAL = Material(density=0.2, stretch=(300.0, 500.0), shear=40.0, poisson=0.2, bend=(1e-4, 2e-4))
DT = 1 / 60


def continuum_grid():
    """An 8 x 7 grid of membrane triangles and fibre/twist bending elements, damped, two corners pinned."""
    return grid_model((8, 7), neighbourhood=4, stiffness=(0.0, 0.0, 0.0), material=MATERIAL, continuum=True,
                      pinned=[0, 7], damping=2.0)  # fmt: skip


def springs_grid():
    """An 8 x 7 grid of 24-neighbour springs, two corners pinned."""
    return grid_model((8, 7), pinned=[0, 7])


MODELS = {"continuum": continuum_grid, "springs": springs_grid}


def deformed_state(model, seed=3):
    """The rest grid shaken by 1 cm, moving at 0.1 m/s; the pins stay."""
    rng = np.random.default_rng(seed)
    x = model.x_rest + rng.normal(scale=0.01, size=model.x_rest.shape)
    v = rng.normal(scale=0.1, size=x.shape)
    x[model.pinned], v[model.pinned] = model.x_rest[model.pinned], 0.0
    return initial_state(model, x=x, v=v)


def one_step(model, solver, state):
    out = state.copy()
    solver.step(model, state, out, DT)
    return out


def prediction(model, state, dt=DT):
    """x_hat and M' / dt^2 of backward Euler's potential, written out here (no external forces)."""
    damp = 1.0 + model.damping * dt
    free = (model.inv_mass > 0.0)[:, None]
    x_hat = state.x + free * (dt * state.v + dt * dt * model.gravity) / damp
    return x_hat, model.mass * damp / dt**2


def potential(model, x, x_hat, inertia):
    return 0.5 * float(np.sum(inertia[:, None] * (x - x_hat) ** 2)) + elastic_energy(model, x)


@pytest.mark.parametrize("kind", sorted(MODELS))
def test_each_vertex_system_is_the_gradient_and_diagonal_block_of_the_potential(kind):
    model = MODELS[kind]()
    state = deformed_state(model, seed=7)
    x = state.x + np.random.default_rng(8).normal(scale=0.02, size=state.x.shape)  # stretch some, compress others
    x_hat, inertia = prediction(model, state)
    force, hessian = vertex_systems(model, x, x_hat, inertia)
    np.testing.assert_allclose(force, -inertia[:, None] * (x - x_hat) + elastic_forces(model, x), rtol=1e-12,
                               atol=1e-12 * np.abs(force).max())  # fmt: skip
    pattern = block_pattern(model)
    values = np.zeros((pattern.block_count, 3, 3))
    assemble(model, pattern, x, values)
    expected = values[pattern.diagonal] + inertia[:, None, None] * np.eye(3)
    np.testing.assert_allclose(hessian, expected, rtol=1e-12, atol=1e-12 * np.abs(expected).max())
    assert np.linalg.eigvalsh(hessian).min() >= 0.999 * inertia.min()  # SPD: every vertex step descends


# sweeps measured to 1e-8: 474 (continuum), 308 (springs); a wrong Hessian block converges slower or not at all
SWEEPS_AT_1E8 = {"continuum": 474, "springs": 308}


@pytest.mark.parametrize("kind", sorted(MODELS))
def test_one_step_lands_where_implicit_euler_does(kind):
    model = MODELS[kind]()
    state = deformed_state(model)
    vbd = SolverVBD(tolerance=1e-8, max_iterations=100_000)
    ours = one_step(model, vbd, state)
    theirs = one_step(model, SolverImplicitEuler(tolerance=1e-10, max_iterations=100), state)
    report = vbd.convergence(model)
    assert report["residual"] < 1e-8 and report["capped"] == 0
    assert report["sweeps"] <= 1.2 * SWEEPS_AT_1E8[kind], report
    assert np.abs(ours.x - state.x).max() > 0.02  # the step really moved the cloth
    # both minimise the same Phi; measured 1.9e-11 m (continuum) and 3.5e-11 m (springs) apart
    np.testing.assert_allclose(ours.x, theirs.x, rtol=0, atol=1e-9)
    np.testing.assert_allclose(ours.v, theirs.v, rtol=0, atol=1e-9 / DT)
    assert np.array_equal(ours.x[model.pinned], state.x[model.pinned])


@pytest.mark.parametrize("kind", sorted(MODELS))
def test_every_sweep_descends_the_potential(kind):
    model = MODELS[kind]()
    state = deformed_state(model, seed=5)
    x_hat, inertia = prediction(model, state)
    values = [potential(model, one_step(model, SolverVBD(iterations=k), state).x, x_hat, inertia) for k in range(1, 9)]
    start = potential(model, state.x + state.v * DT / (1.0 + model.damping * DT), x_hat, inertia)
    assert start > values[0] and all(np.diff(values) < 0.0), (start, values)


def test_auto_mode_stops_below_the_tolerance_on_the_true_residual():
    model = continuum_grid()
    state = deformed_state(model)
    solver = SolverVBD(tolerance=1e-3, max_iterations=1000)
    force = np.zeros_like(state.x)
    for _ in range(4):
        out = one_step(model, solver, state)
        x_hat, inertia = prediction(model, state)
        # no collider: the step's end is the sweeps' end, and its residual is what the solver reports
        true = potential_residual(model, out.x, x_hat, inertia, force, weight_norm(model))
        assert true == pytest.approx(solver.residual(model), rel=1e-12) and true < 1e-3
        state = out
    report = solver.convergence(model)
    assert report["capped"] == 0 and report["residual"] < 1e-3 and report["sweeps"] > 2
    assert solver.convergence(model) == {"residual": 0.0, "sweeps": 0.0, "capped": 0}  # take() resets


def test_the_cap_and_a_fixed_count_are_reported():
    model = continuum_grid()
    state = deformed_state(model)
    capped = SolverVBD(max_iterations=1)
    fixed = SolverVBD(iterations=3)
    for _ in range(3):
        one_step(model, capped, state)
        one_step(model, fixed, state)
    report = capped.convergence(model)
    assert report["sweeps"] == 1.0 and report["capped"] == 3 and report["residual"] > 1e-3
    report = fixed.convergence(model)
    assert report["sweeps"] == 3.0 and report["capped"] == 0 and report["residual"] == fixed.residual(model) > 0.0


def test_one_sweep_is_exact_without_elastic_forces():
    model = grid_model((4, 4), stiffness=(0.0, 0.0, 0.0))
    solver = SolverVBD()
    one_step(model, solver, initial_state(model))
    assert solver.convergence(model)["sweeps"] == 1.0


@pytest.mark.parametrize("kind", sorted(MODELS))
def test_no_two_vertices_of_a_colour_share_an_element(kind):
    model = MODELS[kind]()
    order, offsets = vertex_colours(model)
    assert sorted(order) == sorted(np.flatnonzero(model.inv_mass > 0.0))  # every free particle once, no pin
    colour = np.full(model.particle_count, -1)
    for c in range(len(offsets) - 1):
        colour[order[offsets[c]:offsets[c + 1]]] = c
    elements = [model.springs, model.bend_element] + ([model.triangles] if model.continuum else [])
    for element in elements:
        for row in element:
            corners = [colour[p] for p in set(row.tolist()) if colour[p] >= 0]
            assert len(corners) == len(set(corners)), row
    assert len(offsets) - 1 <= 12  # greedy on a grid's 5 x 5 stencil


def test_settings_are_checked():
    for bad in ({"iterations": 0}, {"tolerance": 0.0}, {"max_iterations": 0}):
        with pytest.raises(ValueError):
            SolverVBD(**bad)
