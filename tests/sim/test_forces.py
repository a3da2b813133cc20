"""Wind and drag against hand-computed values on one triangle."""

import numpy as np
import pytest
from builders import grid_model

from clothsim.geometry.mesh import TriangleMesh
from clothsim.geometry.stencil import NO_SPRINGS
from clothsim.sim.forces import ForceDrag, ForceWind, Gust, external_force, pack_forces, wind_at
from clothsim.sim.model import build_model

# a right triangle of area 0.5 m^2 in the xy plane, normal +z
X = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])


def triangle_forces(force, x=X, v=None, t=0.0):
    mesh = TriangleMesh(x=x, triangles=[[0, 1, 2]], uv=np.zeros((3, 2)))
    model = build_model(mesh, NO_SPRINGS, stiffness=0.0, mass=1.0, forces=(force,))
    v = np.zeros((3, 3)) if v is None else v
    return np.array([
        external_force(p, x, v, t, model.triangles, model.vertex_triangle_offset, model.vertex_triangle,
                       model.force_kind, model.force_params, model.force_gusts) for p in range(3)
    ])  # fmt: skip


def test_normal_model_is_the_original_rule():
    # n = (b - a) x (c - a) = (0, 0, 1); force = strength unit(n) dot(n, wind), on each corner
    f = triangle_forces(ForceWind(velocity=(3.0, 0.0, 2.0), model="normal", strength=0.7))
    np.testing.assert_allclose(f, np.tile((0.0, 0.0, 0.7 * 2.0), (3, 1)))


def test_aerodynamic_drag_and_lift_by_hand():
    rho, cd, cl = 1.2, 1.1, 0.6
    wind = np.array([3.0, 0.0, 4.0])  # |u| = 5, u . n = 4, c = 0.8
    v = np.tile((0.0, 0.0, 0.0), (3, 1))
    f = triangle_forces(ForceWind(velocity=tuple(wind), air_density=rho, drag_coefficient=cd, lift_coefficient=cl), v=v)
    area, n, speed, un = 0.5, np.array([0.0, 0.0, 1.0]), 5.0, 4.0
    drag = 0.5 * rho * cd * area * abs(un) * wind
    lift = 0.5 * rho * cl * area * speed**2 * (un / speed) * (n - (un / speed) * wind / speed)
    np.testing.assert_allclose(f, np.tile((drag + lift) / 3.0, (3, 1)), rtol=1e-12)
    assert np.dot(lift, wind) == pytest.approx(0.0, abs=1e-12)  # lift is across the flow


def test_aerodynamic_force_uses_the_relative_air_velocity():
    moving_with_air = np.tile((3.0, 0.0, 4.0), (3, 1))
    f = triangle_forces(ForceWind(velocity=(3.0, 0.0, 4.0)), v=moving_with_air)
    assert np.array_equal(f, np.zeros((3, 3)))


def test_no_nan_from_degenerate_triangles_or_still_air():
    flat = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]])  # zero area
    for model in ("normal", "aerodynamic"):
        assert np.array_equal(
            triangle_forces(ForceWind(velocity=(1.0, 2.0, 3.0), model=model), x=flat), np.zeros((3, 3))
        )
        assert np.array_equal(triangle_forces(ForceWind(velocity=(0.0, 0.0, 0.0), model=model)), np.zeros((3, 3)))


def test_linear_drag():
    v = np.array([[1.0, 0.0, 0.0], [0.0, -2.0, 0.0], [0.0, 0.0, 3.0]])
    np.testing.assert_allclose(triangle_forces(ForceDrag(coefficient=0.25), v=v), -0.25 * v)


def test_gusts_are_seeded_with_the_stated_rms():
    gust = Gust(amplitude=2.0, period=1.0, seed=3)
    _, params, modes = pack_forces((ForceWind(velocity=(5.0, 0.0, 0.0), gust=gust),))
    samples = np.array([wind_at(params[0], modes, 0.0, 0.0, 0.0, t) for t in np.linspace(0.0, 400.0, 40001)])
    np.testing.assert_allclose(samples.mean(axis=0), (5.0, 0.0, 0.0), atol=0.1)
    rms = np.sqrt(np.mean(np.sum((samples - (5.0, 0.0, 0.0)) ** 2, axis=1)))
    assert rms == pytest.approx(2.0, rel=0.05)
    again = pack_forces((ForceWind(velocity=(5.0, 0.0, 0.0), gust=gust),))[2]
    other = pack_forces((ForceWind(velocity=(5.0, 0.0, 0.0), gust=Gust(amplitude=2.0, seed=4)),))[2]
    assert np.array_equal(modes, again) and not np.array_equal(modes, other)


def test_pinned_flag_ends_downwind_of_its_pole():
    from clothsim.sim.simulate import simulate
    from clothsim.sim.state import initial_state
    from clothsim.solvers import make_solver

    model = grid_model((12, 8), size=(0.6, 0.4), center=(0.0, 0.0, 1.0), pinned=np.arange(0, 96, 12),
                       forces=(ForceWind(velocity=(8.0, 0.0, 0.0)),))  # fmt: skip
    # the cloth starts flat, pinned along its left edge (i = 0); gravity pulls it down, wind out
    frames = list(simulate(model, initial_state(model), make_solver("symplectic_euler"),
                           frame_dt=1 / 60, substeps=40, frame_count=90))  # fmt: skip
    free_edge = frames[-1].x[11::12]
    pole_x = model.x_rest[0, 0]
    assert np.all(free_edge[:, 0] > pole_x + 0.3)  # blown out downwind, not hanging down
