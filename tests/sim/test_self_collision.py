"""Self-collision: no tunnelling at any speed, layers kept a thickness apart, momentum and friction.

The references: the step bound's guarantee (no two triangles that share no vertex ever intersect, checked
along the whole linear path of a step), linear momentum (the repulsion's weights sum to zero), and a
rest state (a sheet lying on another sits ``thickness`` above it).
"""

import dataclasses
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from clothsim.geometry.grid import build_grid
from clothsim.geometry.mesh import TriangleMesh, lumped_vertex_area
from clothsim.geometry.proximity import count_self_intersections
from clothsim.geometry.stencil import NO_SPRINGS
from clothsim.io.fabrics import preset
from clothsim.sim.model import build_model
from clothsim.sim.self_collision import SelfCollisionWorkspace, _pair_vertices, _slab_pairs, resolve_self_collisions
from clothsim.sim.simulate import simulate
from clothsim.sim.state import initial_state
from clothsim.solvers import make_solver

THICKNESS = 0.004  # m
COTTON = preset("cotton")


def two_sheets(gap: float, *, n: int = 10, size: float = 0.4, shift=(0.013, 0.007)):
    """Two square sheets, the upper ``gap`` [m] above the lower and shifted so that no vertices line up."""
    lower = build_grid((n, n), (size, size), center=(0.0, 0.0, 0.5))
    upper = build_grid((n, n), (size, size), center=(shift[0], shift[1], 0.5 + gap))
    x = np.concatenate([lower.x, upper.x])
    triangles = np.concatenate([lower.triangles, upper.triangles + n * n])
    return TriangleMesh(x=x, triangles=triangles, uv=np.concatenate([lower.uv, upper.uv]))


def sheet_model(mesh, *, self_collision=True, friction=0.3, gravity=(0.0, 0.0, 0.0), thickness=THICKNESS, **args):
    mass = COTTON.density * lumped_vertex_area(mesh.x, mesh.triangles)
    return build_model(mesh, NO_SPRINGS, stiffness=0.0, mass=mass, gravity=gravity, material=COTTON, continuum=True,
                       self_collision=self_collision, thickness=thickness, self_friction=friction, **args)  # fmt: skip


def path_intersections(x0, x1, triangles, samples=16):
    """Intersections at ``samples`` points of the linear path from x0 to x1 (ends included)."""
    return sum(count_self_intersections(x0 + s * (x1 - x0), triangles) for s in np.linspace(0.0, 1.0, samples))


DYNAMIC = ["symplectic_euler", "xpbd", "implicit_euler"]


@pytest.mark.parametrize("name", DYNAMIC)
def test_a_sheet_thrown_at_another_never_passes_through(name):
    """The upper sheet flies down at 30 m/s, 12 mm per step, three times the thickness: it must stop on the lower."""
    mesh = two_sheets(0.05)
    n2 = 100
    for enabled in (True, False):
        model = sheet_model(mesh, self_collision=enabled)
        v = np.zeros((2 * n2, 3))
        v[n2:, 2] = -30.0
        state = initial_state(model, v=v)
        solver = make_solver(name, iterations=4)
        substeps = 10
        if name == "symplectic_euler":
            substeps = int(np.ceil(0.004 / (0.9 * solver.stable_time_step(model))))
        frames = list(simulate(model, state, solver, frame_dt=0.004, substeps=substeps, frame_count=6))
        upper_below = [s.x[n2:, 2].mean() < s.x[:n2, 2].mean() for s in frames]
        if enabled:
            previous = state.x
            for s in frames:
                assert path_intersections(previous, s.x, model.triangles, samples=4) == 0
                previous = s.x
            assert not any(upper_below)
        else:
            assert upper_below[-1]  # without self-collision the sheets pass through each other


@pytest.mark.parametrize("common", [(0.0, 0.0, 0.0), (0.05, -0.03, -0.08)])
def test_the_step_bound_forbids_intersections_along_the_whole_step(common):
    """Random large moves of two close sheets, also on top of a common move of 10 cm: after the pass, no
    point of the linear step intersects."""
    rng = np.random.default_rng(5)
    mesh = two_sheets(0.006)
    model = sheet_model(mesh)
    work = SelfCollisionWorkspace(model.particle_count, model.triangle_count)
    raw_crossings = 0
    for _ in range(20):
        x_in = np.array(mesh.x) + rng.normal(scale=0.0005, size=mesh.x.shape)
        assert count_self_intersections(x_in, model.triangles) == 0
        x_out = x_in + rng.normal(scale=0.01, size=x_in.shape) + common
        raw_crossings += path_intersections(x_in, x_out, model.triangles, samples=8) > 0
        v = np.zeros_like(x_in)
        resolve_self_collisions(model, x_in, x_out, v, 1e-3, work, dynamic=True)
        assert path_intersections(x_in, x_out, model.triangles, samples=32) == 0
    assert raw_crossings >= 15  # the moves alone would have crossed


def test_a_sheet_cannot_fold_through_its_own_neighbours():
    """One sheet at the thickness limit, 0.45 of an edge (pairs joined by an edge are of one layer, never
    repelled), random moves of half an edge: after the pass no two of its triangles cross along the step."""
    rng = np.random.default_rng(11)
    mesh = build_grid((12, 12), (0.04, 0.04), center=(0.0, 0.0, 0.5))
    edge = 0.04 / 11
    model = sheet_model(mesh, thickness=0.45 * edge)
    work = SelfCollisionWorkspace(model.particle_count, model.triangle_count)
    raw_crossings = 0
    for _ in range(20):
        x_in = np.array(mesh.x) + rng.normal(scale=0.05 * edge, size=mesh.x.shape)
        assert count_self_intersections(x_in, model.triangles) == 0
        x_out = x_in + rng.normal(scale=0.5 * edge, size=x_in.shape)
        raw_crossings += path_intersections(x_in, x_out, model.triangles, samples=8) > 0
        resolve_self_collisions(model, x_in, x_out, np.zeros_like(x_in), 1e-3, work, dynamic=True)
        assert path_intersections(x_in, x_out, model.triangles, samples=32) == 0
    assert raw_crossings >= 15  # the moves alone would have crossed


def test_two_layers_moving_together_are_not_held_back():
    """Two sheets 1.5 thicknesses apart fly at 30 m/s (12 mm a step, 2 pair distances) with small relative
    moves: pair distances do not see the common motion, so the pass changes nothing and lists only near pairs."""
    rng = np.random.default_rng(8)
    mesh = two_sheets(1.5 * THICKNESS)
    model = sheet_model(mesh)
    work = SelfCollisionWorkspace(model.particle_count, model.triangle_count)
    x_in = np.array(mesh.x)
    for _ in range(5):
        x_out = x_in + (0.0, 0.0, -0.012) + rng.normal(scale=0.00005, size=x_in.shape)
        expected = x_out.copy()
        v = np.zeros_like(x_in)
        resolve_self_collisions(model, x_in, x_out, v, 4e-4, work, dynamic=True)
        np.testing.assert_array_equal(x_out, expected)
        assert not v.any()
        x_in = x_out
    # every pair within 2 mm of the margin: vertices of one sheet against the other's nearby triangles
    assert work.pairs_found < 40 * model.particle_count


@pytest.mark.parametrize("gap", [0.0038, 0.001])
def test_repulsion_separates_to_the_thickness_keeping_momentum_unless_bounded(gap):
    """Two sheets closer than the 4 mm thickness, at rest: the pass pushes them apart to it.

    From 3.8 mm the push (0.1 mm each) stays within the step bound; from 1 mm the bound (0.4 mm a step) shortens
    the push, which then takes several steps. An overlap the step began with is undone as a move: the sheets do
    not fly apart (only friction between the pushes, about 1 mm/s, becomes velocity). Where the step itself
    brought them closer (0.5 mm), undoing that approach is velocity, and linear momentum is kept to round-off.
    """
    mesh = two_sheets(gap)
    model = sheet_model(mesh, friction=0.5)
    work = SelfCollisionWorkspace(model.particle_count, model.triangle_count)
    x = np.array(mesh.x)
    v = np.zeros_like(x)
    resolve_self_collisions(model, np.array(mesh.x), x, v, 1e-3, work, dynamic=True)
    assert work.contacts > 50
    if gap > 0.9 * THICKNESS:
        assert np.abs(v[:, 2]).max() < 3e-5  # m/s, against the push's 0.1 m/s over the step
        closed, v_closed = np.array(mesh.x), np.zeros_like(x)  # the step came 0.5 mm closer
        fresh = SelfCollisionWorkspace(model.particle_count, model.triangle_count)
        resolve_self_collisions(model, two_sheets(gap + 0.0005).x, closed, v_closed, 1e-3, fresh, dynamic=True)
        momenta = model.mass[:, None] * v_closed
        assert np.abs(momenta).sum() > 1e-6
        assert np.abs(momenta.sum(axis=0)).max() < 1e-12 * np.abs(momenta).sum()
    for _ in range(20):
        resolve_self_collisions(model, x.copy(), x, v, 1e-3, work, dynamic=True)
    n2 = 100
    # pairs pushed one after another overshoot a little (measured +7 % from 1 mm)
    assert x[n2:, 2].mean() - x[:n2, 2].mean() == pytest.approx(THICKNESS, rel=0.1)


@pytest.mark.parametrize("name", ["xpbd", "symplectic_euler"])
def test_a_sheet_resting_on_another_sits_one_thickness_above_it(name):
    """Under gravity, on the floor: the lower sheet lies at the floor's offset, the upper one thickness above."""
    from clothsim.geometry.colliders import ColliderPlane

    mesh = two_sheets(0.02)
    floor = ColliderPlane(point=(0.0, 0.0, 0.49), thickness=0.002)
    model = sheet_model(mesh, gravity=(0.0, 0.0, -9.81), colliders=(floor,))
    solver = make_solver(name, iterations=4)
    substeps = 40 if name == "xpbd" else 200
    *_, last = simulate(model, initial_state(model), solver, frame_dt=1 / 60, substeps=substeps, frame_count=60)
    n2 = 100
    assert last.x[:n2, 2].mean() == pytest.approx(0.492, abs=5e-4)
    assert last.x[n2:, 2].mean() - last.x[:n2, 2].mean() == pytest.approx(THICKNESS, rel=0.15)
    assert count_self_intersections(last.x, model.triangles) == 0


def test_friction_between_layers_stops_a_sliding_sheet():
    """A sheet sliding at 0.5 m/s over a pinned one under gravity: friction 0.8 stops it, friction 0 does not."""
    mesh = two_sheets(THICKNESS)
    n2 = 100
    travelled = {}
    for friction in (0.0, 0.8):
        model = sheet_model(mesh, friction=friction, gravity=(0.0, 0.0, -9.81), pinned=np.arange(n2))
        v = np.zeros((2 * n2, 3))
        v[n2:, 0] = 0.5
        frames = list(simulate(model, initial_state(model, v=v), make_solver("xpbd", iterations=4),
                               frame_dt=1 / 60, substeps=20, frame_count=15))  # fmt: skip
        travelled[friction] = frames[-1].x[n2:, 0].mean() - mesh.x[n2:, 0].mean()
    # Coulomb: the sheet stops after v^2 / (2 mu g) = 1.6 cm; without friction it glides 12.5 cm in 0.25 s
    assert travelled[0.0] > 0.1
    assert travelled[0.8] < 0.04


def folded_strip(n: int = 24, length: float = 0.12, gap: float = 0.004):
    """A strip ``length`` [m] long folded at rest into a U: two straight legs ``gap`` apart, joined by a half circle."""
    flat = build_grid((n, 3), (length, 0.01), center=(0.0, 0.0, 0.0))
    s = flat.x[:, 0] + length / 2  # arc length along the strip
    leg = (length - np.pi * gap / 2) / 2
    angle = np.clip((s - leg) / (gap / 2), 0.0, np.pi)
    along = np.where(s < leg, s, np.where(s > leg + np.pi * gap / 2, 2 * leg + np.pi * gap / 2 - s, leg))
    x = np.stack([along + (gap / 2) * np.sin(angle), flat.x[:, 1], (gap / 2) * (1.0 - np.cos(angle))], axis=1)
    return TriangleMesh(x=x, triangles=flat.triangles, uv=flat.uv)


def test_layer_neighbours_are_the_vertices_within_reach_along_the_cloth():
    """Against SciPy's Dijkstra on the rest edges, on a strip folded so that its legs are close in space only."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import dijkstra

    from clothsim.sim.self_collision import layer_neighbours

    model = sheet_model(folded_strip())
    edges, x = model.edges, model.x_rest
    lengths = np.linalg.norm(x[edges[:, 1]] - x[edges[:, 0]], axis=1)
    graph = coo_matrix((lengths, (edges[:, 0], edges[:, 1])), shape=(model.particle_count,) * 2)
    separation = 0.006
    paths = dijkstra(graph, directed=False)
    offset, vertices = layer_neighbours(model, separation)
    for p in range(model.particle_count):
        expected = np.flatnonzero(paths[p] <= separation + lengths.max() + 1e-12)
        assert np.array_equal(vertices[offset[p] : offset[p + 1]], expected)
    close_in_space = np.linalg.norm(x[:, None] - x[None], axis=2) < separation
    assert (close_in_space & (paths > separation + lengths.max())).any()  # the legs: near, yet other layers


def test_a_cloth_finer_than_its_thickness_runs_and_its_legs_still_collide():
    """A 55 mm strip of 1.1 mm edges under the default 3 mm thickness once diverged at its first frame, its own
    neighbours repelling each other; now it swings exactly as without self-collision, while two layers of it
    still keep apart."""
    from clothsim.io.scene import validate_scene
    from clothsim.run import build_simulation

    ends = []
    for enabled in (True, False):
        sim = build_simulation(validate_scene({
            "cloth": {"resolution": [51, 5], "size": [0.055, 0.0044], "center": [0, 0, 0.3], "pin": ["i:0-1"],
                      "self_collision": enabled},
            "material": {"preset": "cotton"}, "output": {"frames": 12},
        }))  # fmt: skip
        assert sim.model.mean_edge_length < 0.5 * sim.model.thickness
        *_, last = simulate(sim.model, sim.state, sim.solver, frame_dt=sim.frame_dt, substeps=sim.substeps,
                            frame_count=sim.frame_count)  # fmt: skip
        ends.append(last.x)
    assert ends[0][:, 2].min() < 0.3 - 0.003  # it swings down
    np.testing.assert_allclose(ends[0], ends[1], rtol=0, atol=1e-9)  # and never meets itself
    # the folded strip's legs, 2 mm apart at rest (less than the thickness), are pushed to the thickness
    model = sheet_model(folded_strip(gap=0.002), thickness=0.003)
    x_out = model.x_rest.copy()
    v_out = np.zeros_like(x_out)
    resolve_self_collisions(model, model.x_rest, x_out, v_out, 1e-3, SelfCollisionWorkspace(model.particle_count,
                            model.triangle_count), dynamic=True)  # fmt: skip
    legs = np.abs(model.x_rest[:, 2] - 0.001) > 0.0009  # the two flat legs, not the bend
    assert np.abs(x_out[legs] - model.x_rest[legs]).max() > 1e-4


@pytest.mark.parametrize("grid", [False, True])
def test_a_sheet_moving_as_one_is_not_held_back_by_its_own_pairs(grid):
    """A sheet pinned at one corner swings 0.06 rad about it in one step (its far edge moves 6.6 mm, 0.66 edge,
    past its own pairs' reach): no pair closes, so the bound must shorten no step (the reaches alone held them).
    As a grid its tiles stay flat, and it lists none of its own pairs at all."""
    mesh = build_grid((12, 12), (0.11, 0.11), center=(0.0, 0.0, 0.5))
    if not grid:
        mesh = dataclasses.replace(mesh, grid_resolution=None)
    model = sheet_model(mesh, pinned=[0])
    angle, pin = 0.06, model.x_rest[0]
    rotation = np.array([[1.0, 0.0, 0.0], [0.0, np.cos(angle), -np.sin(angle)], [0.0, np.sin(angle), np.cos(angle)]])
    x_out = pin + (model.x_rest - pin) @ rotation.T
    moved = x_out.copy()
    work = SelfCollisionWorkspace(model.particle_count, model.triangle_count)
    resolve_self_collisions(model, model.x_rest, x_out, np.zeros_like(x_out), 1e-3, work, dynamic=True)
    assert (work.pairs_found == 0) if grid else (work.pairs_found > 0)
    assert np.linalg.norm(moved - model.x_rest, axis=1).max() > 0.006
    assert work.held == 0
    np.testing.assert_array_equal(x_out, moved)


def test_the_repulsion_slabs_two_apart_share_no_particle():
    """The repulsion sweeps slabs of one parity side by side: every repelled pair is in one slab, in list order, and
    pairs of slabs two or more apart share no particle, here for a crumpled pair of sheets' listed pairs."""
    rng = np.random.default_rng(3)
    mesh = two_sheets(0.002, n=16)
    model = sheet_model(mesh)
    work = SelfCollisionWorkspace(model.particle_count, model.triangle_count)
    x = mesh.x + rng.normal(scale=0.004, size=mesh.x.shape)
    resolve_self_collisions(model, x, x.copy(), np.zeros_like(x), 1e-3, work, dynamic=True)
    pairs = work.pairs[: work.pairs_found]
    near = np.arange(len(pairs))
    flag = rng.choice(np.array([0, 1, 3], dtype=np.uint8), size=len(pairs))
    count, contacts, slabs = _slab_pairs(pairs, near, model.triangles, model.edges, x, flag, work.active,
                                         work.slab_of, work.slab_offset, work.slab_pair)  # fmt: skip
    assert count == np.count_nonzero(flag) > 500 and contacts == np.count_nonzero(flag == 3) and slabs > 4
    members = [work.slab_pair[work.slab_offset[s] : work.slab_offset[s + 1]] for s in range(slabs)]
    np.testing.assert_array_equal(np.sort(np.concatenate(members)), np.flatnonzero(flag))
    particles = [set(np.concatenate([_pair_vertices(pairs[k], model.triangles, model.edges) for k in slab]))
                 if len(slab) else set() for slab in members]  # fmt: skip
    for s, slab in enumerate(members):
        assert np.all(np.diff(slab) > 0)
        for t in range(s + 2, slabs):
            assert not particles[s] & particles[t]


def test_the_repulsion_gives_the_same_bytes_whatever_the_thread_count(tmp_path):
    """Thousands of contacts repelled, slabs swept side by side: one thread and two give the same positions."""
    script = (
        "import sys, numpy as np; sys.path.insert(0, sys.argv[2]); from test_self_collision import *\n"
        "mesh = two_sheets(0.001, n=20); model = sheet_model(mesh)\n"
        "work = SelfCollisionWorkspace(model.particle_count, model.triangle_count)\n"
        "x = mesh.x + np.random.default_rng(5).normal(scale=0.0005, size=mesh.x.shape)\n"
        "for _ in range(3): resolve_self_collisions(model, x.copy(), x, np.zeros_like(x), 1e-3, work, dynamic=True)\n"
        "assert work.contacts > 500, work.contacts\n"
        "np.save(sys.argv[1], x)\n"
    )
    outputs = []
    for threads in ("1", "2"):
        out = tmp_path / f"{threads}.npy"
        command = [sys.executable, "-c", script, str(out), str(Path(__file__).parent)]
        done = subprocess.run(command, env=os.environ | {"NUMBA_NUM_THREADS": threads}, capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        outputs.append(out.read_bytes())
    assert outputs[0] == outputs[1]


def test_a_fine_sheet_lists_none_of_its_own_pairs_until_it_folds_and_never_folds_through_itself():
    """A 48 x 48 sheet of 4.3 mm edges under a 3 mm thickness: as a grid its flat tiles hold all of its own
    pairs (none listed; without tiles every particle has dozens). Folded through itself in one step (one half,
    tilted 5 degrees down, laid over the other 3 mm above it, passing through it on the way, inside tiles flat at
    the step's start), the tiles there give way to the list and the step bound: nothing crosses along the step."""
    mesh = build_grid((48, 48), (0.2, 0.2), center=(0.0, 0.0, 0.5))
    counts = []
    for tiled in (True, False):
        model = sheet_model(mesh if tiled else dataclasses.replace(mesh, grid_resolution=None), thickness=0.003)
        work = SelfCollisionWorkspace(model.particle_count, model.triangle_count)
        x_out = model.x_rest + (0.0, 0.0, -0.001)
        resolve_self_collisions(model, model.x_rest, x_out, np.zeros_like(x_out), 1e-3, work, dynamic=True)
        counts.append(work.pairs_found / model.particle_count)
    assert counts[0] == 0 and counts[1] > 20
    model = sheet_model(mesh, thickness=0.003)
    work = SelfCollisionWorkspace(model.particle_count, model.triangle_count)
    x_in, x_out = model.x_rest.copy(), model.x_rest.copy()
    fold = x_in[:, 0] > 0.002
    out = x_in[fold, 0] - 0.002
    x_in[fold, 0], x_in[fold, 2] = 0.002 + out * np.cos(np.radians(5)), 0.5 - out * np.sin(np.radians(5))
    x_out[fold, 0], x_out[fold, 2] = 0.002 - out, 0.503
    assert count_self_intersections(x_in, model.triangles) == 0
    assert path_intersections(x_in, x_out, model.triangles, samples=8) > 0  # the move alone crosses
    resolve_self_collisions(model, x_in, x_out, np.zeros_like(x_out), 1e-3, work, dynamic=True)
    assert path_intersections(x_in, x_out, model.triangles, samples=32) == 0
