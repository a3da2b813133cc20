"""Every registered solver must pass these (STYLE.md convention 12)."""

import numpy as np
import pytest
from builders import grid_model

from clothsim.core.linalg import rotation_matrix_xyz
from clothsim.geometry.colliders import (
    ColliderBox,
    ColliderCapsule,
    ColliderCylinder,
    ColliderMesh,
    ColliderPlane,
    ColliderSphere,
    ColliderTorus,
    Motion,
)
from clothsim.sim.simulate import simulate
from clothsim.sim.state import initial_state
from clothsim.solvers import SOLVERS, make_solver

ALL = sorted(SOLVERS)
DYNAMIC = sorted(name for name, solver in SOLVERS.items() if solver.dynamic)
GRAVITY = np.array([0.3, -0.2, -9.81])


def free_fall_dynamic(x0, v0, gravity, dt, steps):
    """Symplectic Euler's discrete free fall: x_n = x0 + v0 n dt + g dt^2 n (n + 1) / 2."""
    return x0 + v0 * steps * dt + gravity * dt**2 * steps * (steps + 1) / 2


def free_fall_relaxation(x0, v0, gravity, dt, steps):
    """The original rule: gravity_step [m] along unit(gravity) per step, no velocity."""
    return x0 + steps * make_solver("relaxation").gravity_step * gravity / np.linalg.norm(gravity)


# xpbd predicts and differences positions exactly as symplectic Euler steps; backward Euler with no
# elastic force takes the same step (v' = v + dt g, x' = x + dt v')
FREE_FALL = {
    "symplectic_euler": free_fall_dynamic,
    "xpbd": free_fall_dynamic,
    "implicit_euler": free_fall_dynamic,
    "vbd": free_fall_dynamic,
    "relaxation": free_fall_relaxation,
}
# xpbd and backward Euler take velocities from position differences, (x' - x) / dt, whose round-off
# (eps |x| / dt per step) adds up to a few 1e-12 m over these 250 steps
FREE_FALL_TOLERANCE = {"xpbd": 1e-10, "implicit_euler": 1e-10, "vbd": 1e-10}


def run_steps(model, solver, state, dt, steps):
    frames = simulate(model, state, solver, frame_dt=dt * steps, substeps=steps, frame_count=1)
    return next(frames)


@pytest.mark.parametrize("name", ALL)
def test_free_fall(name):
    assert name in FREE_FALL, f"add the free-fall reference of solver {name!r} to FREE_FALL"
    model = grid_model((5, 5), stiffness=(0.0, 0.0, 0.0), gravity=GRAVITY)
    v0 = np.tile((1.0, 0.5, 2.0), (model.particle_count, 1))
    state = initial_state(model, v=v0)
    dt, steps = 1e-3, 250
    end = run_steps(model, make_solver(name), state, dt, steps)
    expected = FREE_FALL[name](model.x_rest, v0, GRAVITY, dt, steps)
    np.testing.assert_allclose(end.x, expected, rtol=0, atol=FREE_FALL_TOLERANCE.get(name, 1e-12))


@pytest.mark.parametrize("name", ALL)
def test_pinned_particles_never_move(name):
    model = grid_model((6, 6), pinned=[30, 35], gravity=GRAVITY)
    end = run_steps(model, make_solver(name), initial_state(model), 1e-4, 400)
    assert np.array_equal(end.x[[30, 35]], model.x_rest[[30, 35]])
    assert not np.allclose(end.x[0], model.x_rest[0])


def collider_sets():
    import trimesh

    from clothsim.geometry.distance_field import build_distance_field

    rock = trimesh.creation.icosphere(subdivisions=2, radius=0.3)
    field = build_distance_field(rock.vertices, rock.faces, resolution=32, band=0.01)
    return {
        "sphere and floor": (
            ColliderSphere(center=(0.0, 0.0, 0.55), radius=0.4, thickness=0.01),
            ColliderPlane(point=(0.0, 0.0, 0.0), normal=(0.0, 0.0, 1.0), thickness=0.005),
        ),
        "box, cylinder, capsule, torus": (
            ColliderBox(center=(0.25, 0.25, 0.5), size=(0.3, 0.3, 0.3), rotation=(0.0, 0.0, 30.0)),
            ColliderCylinder(center=(-0.25, 0.25, 0.5), radius=0.15, height=0.3),
            ColliderCapsule(p0=(0.1, -0.3, 0.6), p1=(0.4, -0.2, 0.5), radius=0.08),
            ColliderTorus(center=(-0.25, -0.25, 0.55), major_radius=0.15, minor_radius=0.05),
        ),
        "moving sphere": (ColliderSphere(center=(0.0, 0.0, 0.3), radius=0.3, motion=Motion(velocity=(0.0, 0.0, 0.6))),),
        "mesh": (ColliderMesh(field=field, translate=(0.0, 0.0, 0.5), thickness=0.01),),
    }


COLLIDER_SETS = collider_sets()


@pytest.mark.parametrize("name", ALL)
@pytest.mark.parametrize("setup", sorted(COLLIDER_SETS))
def test_nothing_ends_inside_a_collider(name, setup):
    colliders = COLLIDER_SETS[setup]
    model = grid_model((12, 12), center=(0.0, 0.0, 1.0), colliders=colliders)
    touched = np.zeros(model.particle_count, dtype=bool)
    tolerance = 1e-6 if setup == "mesh" else 1e-9  # m: a sampled field's normal bends between nodes
    for frame in simulate(model, initial_state(model), make_solver(name), frame_dt=1 / 60, substeps=40, frame_count=60):
        for collider in colliders:
            phi, _ = collider.signed_distance(frame.x, t=frame.t)
            assert phi.min() >= collider.thickness - tolerance, setup
            touched |= phi < collider.thickness + 1e-6
    assert touched.sum() > 10  # the cloth really met the colliders


@pytest.mark.parametrize("name", ALL)
def test_inputs_unchanged_and_output_fully_written(name):
    model = grid_model((5, 5), colliders=(ColliderPlane(point=(0.0, 0.0, 0.999)),))
    state_in = initial_state(model, v=np.random.default_rng(1).normal(size=(25, 3)))
    before = state_in.copy()
    state_out = initial_state(model, x=np.full((25, 3), np.nan), v=np.full((25, 3), np.nan))
    make_solver(name).step(model, state_in, state_out, 1e-3)
    assert np.array_equal(state_in.x, before.x) and np.array_equal(state_in.v, before.v)
    assert state_in.t == 0.0 and state_out.t == pytest.approx(1e-3)
    assert np.isfinite(state_out.x).all() and np.isfinite(state_out.v).all()


@pytest.mark.parametrize("name", ALL)
def test_deterministic(name):
    model = grid_model((10, 10), colliders=(ColliderSphere(center=(0.0, 0.0, 0.5), radius=0.3),), gravity=GRAVITY)
    runs = [run_steps(model, make_solver(name), initial_state(model), 5e-4, 300).x for _ in range(2)]
    assert np.array_equal(runs[0], runs[1])


@pytest.mark.parametrize("name", ALL)
def test_rest_state_and_its_rigid_motions_feel_no_elastic_force(name):
    model = grid_model((6, 5), neighbourhood=24, gravity=(0.0, 0.0, 0.0))
    rotated = model.x_rest @ rotation_matrix_xyz((30.0, -50.0, 110.0)).T + (0.4, -2.0, 7.0)
    for x0 in (model.x_rest, rotated):
        end = run_steps(model, make_solver(name), initial_state(model, x=x0), 1e-3, 200)
        np.testing.assert_allclose(end.x, x0, rtol=0, atol=1e-12)


def continuum_disc(**model_args):
    """A 30 cm disc of continuum cloth (membrane and hinges) above a sphere."""
    from clothsim.geometry.disc import build_disc
    from clothsim.geometry.mesh import lumped_vertex_area
    from clothsim.geometry.stencil import NO_SPRINGS
    from clothsim.sim.material import Material
    from clothsim.sim.model import build_model

    mesh = build_disc(0.3, 6, center=(0.05, 0.0, 0.62))
    material = Material(density=0.2, stretch=(300.0, 500.0), shear=40.0, poisson=0.2, bend=(1e-4, 2e-4))
    return build_model(mesh, NO_SPRINGS, stiffness=0.0, mass=0.2 * lumped_vertex_area(mesh.x, mesh.triangles),
                       gravity=GRAVITY, material=material, continuum=True, **model_args)  # fmt: skip


@pytest.mark.parametrize("name", DYNAMIC)
def test_continuum_cloth_keeps_its_pins_stays_out_and_repeats(name):
    sphere = ColliderSphere(center=(0.0, 0.0, 0.3), radius=0.3, thickness=0.002, friction=0.4)
    model = continuum_disc(colliders=(sphere,), pinned=[1])
    dt, steps = 2e-4, 500  # below symplectic Euler's limit for this mesh and material
    first = run_steps(model, make_solver(name), initial_state(model), dt, steps)
    again = run_steps(model, make_solver(name), initial_state(model), dt, steps)
    assert np.array_equal(first.x, again.x)
    assert np.array_equal(first.x[1], model.x_rest[1])
    phi, _ = sphere.signed_distance(first.x, t=first.t)
    assert phi.min() >= sphere.thickness - 1e-9
    assert first.x[:, 2].min() < 0.58  # it fell onto the sphere and bends over it
