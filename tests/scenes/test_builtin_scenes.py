"""Every built-in scene, run in full with every dynamic solver: nothing enters a collider at any frame, no
collider edge crosses the cloth, nothing diverges, and each scene does what it is for (measured on the last
frame unless stated)."""

import numpy as np
import pytest

from clothsim.io.scene import builtin_scenes
from clothsim.sim.textile import measure_drape
from clothsim.solvers import SOLVERS
from tests.scenes.frames import run_checked

DYNAMIC = sorted(name for name, solver in SOLVERS.items() if solver.dynamic)
THICKNESS = 0.002  # m, the scenes' contact offset
SETTLED = 0.05  # J: kinetic energy below which a drape has come to rest


# the classic scenes are tuned spring networks: the explicit and XPBD solvers run them all as such, XPBD at
# the small steps they were tuned at (its defaults sweep 8x as much: too slow for the whole set); backward
# Euler, at its defaults, the default scene and the moving-collider one (a Newton solve per step makes the
# whole set too slow for the suite). vbd runs the scenes at its defaults in test_default_steps.py.
OVERRIDES = {"xpbd": ["solver.substeps=40", "solver.iterations=1"]}
IMPLICIT_SCENES = {"sphere", "curtain"}
SPRING_SCENES = {"sphere", "table", "round_table", "torus", "cylinder_torus", "flag", "curtain", "mesh", "hanging"}
# the textile-lab scenes measure a real fabric's continuum: the physical solvers, each converged
TEXTILE_SOLVERS = {
    "cantilever": {"implicit_euler": [], "xpbd": ["solver.substeps=20", "solver.iterations=40"]},
}


def run(scene_name, solver):
    if scene_name in TEXTILE_SOLVERS:
        overrides = [f"solver.name={solver}", *TEXTILE_SOLVERS[scene_name][solver]]
    else:
        overrides = [f"solver.name={solver}", *OVERRIDES.get(solver, [])]
    if scene_name in SPRING_SCENES:
        overrides.append('cloth.model="springs"')
    sim, frames = run_checked(scene_name, overrides)
    return sim.model, frames


def grid_points(model, x):
    """Centre, corners and edge midpoints of the grid cloth."""
    nx, ny = model.grid_resolution
    corners = x[[0, nx - 1, nx * (ny - 1), nx * ny - 1]]
    mids = x[[nx // 2, nx * (ny // 2), nx * (ny // 2) + nx - 1, nx * (ny - 1) + nx // 2]]
    return x[nx // 2 + nx * (ny // 2)], corners, mids


def kinetic_energy(model, frame):
    return 0.5 * float(np.sum(model.mass[:, None] * frame.v**2))


def check_sphere(model, frames):
    x = frames[-1].x
    _, corners, _ = grid_points(model, x)
    assert x[:, 2].max() == pytest.approx(0.7 + THICKNESS, abs=0.005)  # resting on the top of the sphere
    assert np.all(corners[:, 2] < 0.35)  # draped past the equator
    assert kinetic_energy(model, frames[-1]) < SETTLED


def check_table(model, frames):
    x = frames[-1].x
    center, corners, mids = grid_points(model, x)
    top = model.colliders[0]
    assert center[2] == pytest.approx(0.75 + top.thickness, abs=0.005)  # flat on the top
    assert x[:, 2].min() < 0.5  # hanging over the edges
    # the corners fall lower, in folds: 2.5 cm below the mid-edges with symplectic Euler at the 2 mm offset, the
    # box edges kept off the triangles (6.6 cm at 6 mm with the edges cutting them; the folds vary with both)
    assert corners[:, 2].mean() < mids[:, 2].mean() - 0.015
    on_top = (np.abs(x[:, 0]) < 0.45) & (np.abs(x[:, 1]) < 0.45)
    assert np.all(x[on_top, 2] > 0.75)
    assert kinetic_energy(model, frames[-1]) < SETTLED


def check_round_table(model, frames):
    x = frames[-1].x
    center, corners, _ = grid_points(model, x)
    assert center[2] == pytest.approx(0.75 + THICKNESS, abs=0.005)
    assert np.all(corners[:, 2] < 0.4)
    assert kinetic_energy(model, frames[-1]) < SETTLED


def check_torus(model, frames):
    x = frames[-1].x
    center, _, _ = grid_points(model, x)
    top = 0.2  # centre height + minor radius [m]
    assert x[:, 2].max() == pytest.approx(top + THICKNESS, abs=0.005)  # lying on the ring
    assert center[2] < top - 0.02  # sagging into the hole
    assert kinetic_energy(model, frames[-1]) < SETTLED


def check_cylinder_torus(model, frames):
    x = frames[-1].x
    _, corners, _ = grid_points(model, x)
    assert x[:, 2].max() == pytest.approx(0.65 + THICKNESS, abs=0.005)  # carried by the torus rim
    assert np.all(corners[:, 2] < 0.4)
    # over the rim the cloth follows the torus: rounded, no particle at the sharp cylinder corner
    radius = np.hypot(x[:, 0], x[:, 1])
    rim = (radius > 0.2) & (radius < 0.28)
    assert x[rim, 2].min() > 0.45
    assert kinetic_energy(model, frames[-1]) < SETTLED


def check_flag(model, frames):
    nx, _ = model.grid_resolution
    free_edge = frames[-1].x[nx - 1 :: nx]
    assert free_edge[:, 0].mean() > 0.8  # blown downwind of the pole at x = 0
    flap = max(np.abs(frame.x[:, 1]).max() for frame in frames)
    assert flap > 0.1  # the gusts make it flap out of its plane [m]


def check_curtain(model, frames):
    pushed = frames[int(1.2 * 60) - 1].x  # the sphere at its far point, y = 0.45 m
    assert pushed[:, 1].max() > 0.5
    assert np.all(frames[-1].x[model.pinned, 2] == model.x_rest[model.pinned, 2])


def check_mesh(model, frames):
    x = frames[-1].x
    rock = model.colliders[0]
    center, corners, _ = grid_points(model, x)
    phi, _ = rock.signed_distance(center[None])
    assert phi[0] == pytest.approx(rock.thickness, abs=0.003)  # the middle of the cloth lies on the rock
    np.testing.assert_allclose(corners[:, 2], THICKNESS, atol=0.003)  # the corners on the floor
    assert kinetic_energy(model, frames[-1]) < SETTLED


def check_cantilever(model, frames):
    from clothsim.sim.textile import measure_cantilever

    reading = measure_cantilever(frames[-1].x, model.x_rest, model.pinned, model.grid_resolution, model.gravity)
    assert reading.bending_length == pytest.approx(model.material.bending_length("warp"), rel=0.03)
    assert kinetic_energy(model, frames[-1]) < 1e-8  # J: at rest, read like the lab


def check_cusick(model, frames):
    x = frames[-1].x
    support = model.colliders[0]
    rim = np.hypot(*(model.x_rest[:, :2] - model.x_rest[:, :2].mean(axis=0)).T).max()  # specimen radius [m]
    drape = measure_drape(x, model.triangles, support_radius=support.radius, specimen_radius=rim)
    on_support = np.hypot(*model.x_rest[:, :2].T) <= support.radius + 1e-9
    assert np.isin(np.flatnonzero(on_support), model.pinned).all()  # the clamp holds the whole support disc
    assert 0.0 < drape.drape_coefficient < 1.0  # measured 0.798 (symplectic and implicit Euler), 0.796 (xpbd)
    assert 4 <= drape.fold_count <= 12  # measured 6 with every solver
    assert np.all(x[model.pinned] == model.x_rest[model.pinned])  # clamped between the support discs
    assert kinetic_energy(model, frames[-1]) < 1e-8  # J: at rest, read like the lab (measured 4e-10..1.2e-9)


CHECKS = {name: globals()[f"check_{name}"] for name in builtin_scenes() if f"check_{name}" in globals()}


CONTACT_SCENES = {"torus_drop", "crumple", "napkin_ball"}  # measured frame by frame in tests/validation
HANDLE_SCENES = {"pickup", "tablecloth"}  # tests/scenes/test_handle_scenes.py
GARMENT_SCENES = {"skirt", "dress"}  # tests/scenes/test_garment.py


def test_every_builtin_scene_has_checks():
    elsewhere = CONTACT_SCENES | HANDLE_SCENES | GARMENT_SCENES
    missing = set(builtin_scenes()) - set(CHECKS) - {"hanging", "original"} - elsewhere
    assert not missing, f"add check_<name> for {sorted(missing)}"


CASES = [
    (name, solver)
    for name in sorted(CHECKS)
    for solver in TEXTILE_SOLVERS.get(name, DYNAMIC)
    if solver != "vbd" and (solver != "implicit_euler" or name in IMPLICIT_SCENES or name in TEXTILE_SOLVERS)
]


@pytest.mark.parametrize(("scene_name", "solver"), CASES)
def test_scene(scene_name, solver):
    model, frames = run(scene_name, solver)
    CHECKS[scene_name](model, frames)


def test_hanging_swings_down_from_its_pins():
    model, frames = run("hanging", "symplectic_euler")
    assert frames[-1].x[:, 2].min() < 1.5 - 0.8  # the free edge fell below the pinned one
    assert np.array_equal(frames[-1].x[model.pinned], model.x_rest[model.pinned])


def test_original_relaxation_drapes_over_the_sphere():
    model, frames = run("original", "relaxation")
    x = frames[-1].x
    assert x[:, 2].max() == pytest.approx(0.9 + THICKNESS, abs=0.005)  # on the sphere's top
    assert x[:, 2].min() < 0.6
