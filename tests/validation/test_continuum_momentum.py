"""A free continuum cloth (membrane + bending, no gravity, contact, air or damping) conserves momentum, and each
solver treats its energy as its scheme says: symplectic Euler keeps it bounded, backward Euler dissipates it."""

import numpy as np
import pytest

from clothsim.geometry.disc import build_disc
from clothsim.geometry.grid import build_grid
from clothsim.geometry.mesh import TriangleMesh, lumped_vertex_area
from clothsim.geometry.stencil import NO_SPRINGS
from clothsim.sim.elastic import elastic_energy
from clothsim.sim.material import Material
from clothsim.sim.model import Model, build_model
from clothsim.sim.simulate import simulate
from clothsim.sim.state import initial_state
from clothsim.solvers import make_solver

MATERIAL = Material(density=0.2, stretch=(400.0, 900.0), shear=60.0, poisson=0.3, bend=(4e-4, 3e-4, 1e-4), damping=0.0)
STEPS = 50
MESHES = {
    "grid": lambda: build_grid((8, 8), (0.3, 0.3)),
    "disc": lambda: build_disc(0.15, 4),
}


def free_cloth(mesh: TriangleMesh) -> Model:
    mass = MATERIAL.density * lumped_vertex_area(mesh.x, mesh.triangles)
    return build_model(
        mesh, NO_SPRINGS, stiffness=0.0, mass=mass, material=MATERIAL, continuum=True, gravity=(0.0, 0.0, 0.0)
    )


def run(model: Model, solver_name: str, dt: float, **params) -> dict[str, np.ndarray]:
    """Flat at rest with random velocities (0.5 m/s) and a spin (2 rad/s); linear and angular momentum and
    total energy (kinetic + elastic) at the start and after each of STEPS steps of dt [s]."""
    rng = np.random.default_rng(5)
    v0 = 0.5 * rng.normal(size=model.x_rest.shape) + np.cross((0.0, 0.0, 2.0), model.x_rest)
    state = initial_state(model, v=v0)
    solver = make_solver(solver_name, **params)
    states = [state, *simulate(model, state, solver, frame_dt=dt, substeps=1, frame_count=STEPS)]
    m = model.mass[:, None]
    return {
        "linear": np.array([(m * s.v).sum(axis=0) for s in states]),
        "angular": np.array([np.cross(s.x, m * s.v).sum(axis=0) for s in states]),
        "energy": np.array([0.5 * (m * s.v**2).sum() + elastic_energy(model, s.x) for s in states]),
        "linear_scale": np.abs(m * v0).sum(),
        "angular_scale": np.abs(np.cross(model.x_rest, m * v0)).sum(),
        "displacement": np.abs(states[-1].x - model.x_rest).max(),
    }


def test_symplectic_euler_conserves_momenta_and_bounds_the_energy():
    """Below the stability limit (dt = limit / 10) linear and angular momentum hold to round-off (measured
    1e-16 relative); the energy oscillates, measured -0.9 % .. +2.6 % over 50 steps."""
    model = free_cloth(MESHES["grid"]())
    dt = 0.1 * make_solver("symplectic_euler").stable_time_step(model)
    history = run(model, "symplectic_euler", dt)
    np.testing.assert_allclose(
        history["linear"] - history["linear"][0], 0.0, rtol=0, atol=1e-12 * history["linear_scale"]
    )
    np.testing.assert_allclose(
        history["angular"] - history["angular"][0], 0.0, rtol=0, atol=1e-12 * history["angular_scale"]
    )
    assert np.abs(history["energy"] / history["energy"][0] - 1.0).max() < 0.05


@pytest.mark.parametrize("mesh", MESHES)
def test_xpbd_conserves_linear_momentum_and_does_not_gain_energy(mesh):
    """Every constraint moves its particles with zero mass-weighted net displacement: linear momentum holds
    to the round-off of v = (x' - x) / dt, ~eps |x| / dt = 3e-14 m/s against |v| ~ 0.5 m/s (measured 2e-14
    relative). Energy: measured never above its start, a drop of 70-77 % over 50 steps (one Gauss-Seidel
    sweep behaves like backward Euler: dt omega_max = 4); it is not monotone: single steps gain up to 0.2 %
    of it (1.2 % with warp and weft swapped), so only the bound on the start is asserted."""
    model = free_cloth(MESHES[mesh]())
    history = run(model, "xpbd", 1e-3)
    assert history["displacement"] > 0.01  # it really moved and deformed
    np.testing.assert_allclose(
        history["linear"] - history["linear"][0], 0.0, rtol=0, atol=1e-12 * history["linear_scale"]
    )
    assert history["energy"].max() < 1.01 * history["energy"][0]


def test_implicit_euler_conserves_linear_momentum_to_its_newton_tolerance_and_dissipates():
    """Backward Euler: ``M (v' - v) = dt f(x') + dt r`` with the Newton residual r, and ``sum f = 0``, so each
    step changes the momentum by ``dt sum r``, at most ``dt sqrt(N) |r|`` with ``|r| < tolerance * 1 N`` (the
    solver's scale without gravity); measured 3e-10 relative over 50 steps. The energy never increases (the
    scheme dissipates; measured at least 0.1 % of it per step at dt = 1e-3 s); allowed: 1e-9 of it per step
    for the inexact Newton solve."""
    model = free_cloth(MESHES["grid"]())
    dt, tolerance = 1e-3, 1e-6
    history = run(model, "implicit_euler", dt, tolerance=tolerance)
    assert history["displacement"] > 0.01
    drift = np.linalg.norm(history["linear"] - history["linear"][0], axis=1)
    allowed = np.arange(STEPS + 1) * dt * np.sqrt(model.particle_count) * tolerance * 1.0
    assert np.all(drift <= allowed + 1e-14 * history["linear_scale"])
    assert np.diff(history["energy"]).max() <= 1e-9 * history["energy"][0]
    assert history["energy"][-1] < 0.5 * history["energy"][0]
