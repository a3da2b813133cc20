"""Deforming mesh colliders: a pulsing sphere driven through a hanging sheet never has a cloth vertex inside it,
and a coarse one never an edge through a cloth triangle, checked after every step; a triangle swept through a
particle in one step leaves it on its side."""

import numpy as np
import pytest
import trimesh

from clothsim.geometry.proximity import count_segment_crossings
from clothsim.geometry.swept_hash import hash_triangles
from clothsim.geometry.topology import mesh_edges
from clothsim.io.pointcache import PC2_MAGIC
from clothsim.io.scene import load_scene
from clothsim.run import build_simulation
from clothsim.sim.moving_mesh_contact import push_particles

FPS = 60
RADIUS = 0.12  # m, at rest; it pulses by 30 % at 3 Hz
SPEED = 2.0  # m/s, through the sheet


def _sphere_scene(folder, *, frames=30, contact=True, subdivisions=3):
    sphere = trimesh.creation.icosphere(subdivisions=subdivisions, radius=1.0)
    v, f = np.asarray(sphere.vertices), np.asarray(sphere.faces)
    (folder / "ball.obj").write_text("".join(f"v {a} {b} {c}\n" for a, b, c in v * RADIUS)
                                     + "".join(f"f {a} {b} {c}\n" for a, b, c in f + 1))  # fmt: skip
    t = np.arange(frames + 1) / FPS
    radius = RADIUS * (1 + 0.3 * np.sin(2 * np.pi * 3 * t))
    centre = np.stack([np.zeros_like(t), -0.3 + SPEED * t, np.full_like(t, 0.5)], 1)
    x = (v[None] * radius[:, None, None] + centre[:, None]).astype("<f4")
    header = PC2_MAGIC + np.array([1, len(v)], "<i4").tobytes() + np.array([0, 1], "<f4").tobytes()
    (folder / "ball.pc2").write_bytes(header + np.array([len(t)], "<i4").tobytes() + x.tobytes())
    animation = 'animation = "ball.pc2"\n' if contact else ""
    (folder / "scene.toml").write_text(f"""
[cloth]
resolution = [16, 16]
size = [0.6, 0.6]
center = [0.0, 0.0, 0.5]
rotation = [90.0, 0.0, 0.0]
pin = ["edge:top"]
[[colliders]]
type = "mesh"
path = "ball.obj"
{animation}thickness = 0.004
[solver]
substeps = 4
[output]
fps = {FPS}
frames = {frames}
""")
    # the analytic sphere at any time, less the icosphere's chord (its faces lie within 0.4 % of it)
    return lambda time: (np.interp(time, t, centre[:, 1]), np.interp(time, t, radius) * 0.996)


def _deepest(folder, sphere, frames, overrides=()):
    """Step the scene, each frame in the steps the solver chooses, and return the deepest any vertex gets inside
    the sphere after any step, and the farthest the sheet is pushed."""
    sim = build_simulation(load_scene(str(folder / "scene.toml"), list(overrides)))
    state, spare = sim.state.copy(), sim.state.copy()
    deepest, pushed = -np.inf, 0.0
    for _ in range(frames):
        steps = sim.substeps(state)
        for _ in range(steps):
            sim.solver.step(sim.model, state, spare, sim.frame_dt / steps)
            state, spare = spare, state
            y, radius = sphere(state.t)
            depth = radius - np.linalg.norm(state.x - (0.0, y, 0.5), axis=1)
            deepest = max(deepest, float(depth.max()))
        pushed = max(pushed, float((state.x[:, 1] - sim.state.x[:, 1]).max()))
    return deepest, pushed


def test_a_pulsing_sphere_moving_at_2_m_s_through_a_hanging_sheet_never_has_a_vertex_inside(tmp_path):
    sphere = _sphere_scene(tmp_path)
    deepest, pushed = _deepest(tmp_path, sphere, 30)
    assert deepest < 1e-4  # no vertex inside at any step (the contact keeps them 4 mm off the mesh)
    assert pushed > 0.2  # the ball carried the sheet along


@pytest.mark.parametrize("solver", ["symplectic_euler", "xpbd", "vbd"])
def test_every_dynamic_solver_keeps_the_sheet_out_of_the_ball(tmp_path, solver):
    sphere = _sphere_scene(tmp_path)
    deepest, pushed = _deepest(tmp_path, sphere, 20, [f'solver.name="{solver}"', 'solver.substeps="auto"'])
    assert deepest < 1e-4 and pushed > 0.1


def test_without_its_animation_the_same_mesh_stays_put_and_the_ball_would_pass_through(tmp_path):
    sphere = _sphere_scene(tmp_path, contact=False)
    deepest, _ = _deepest(tmp_path, sphere, 30)
    assert deepest > 0.05  # the check above can fail: a static mesh leaves the moving ball's volume full of cloth


def test_a_coarse_ball_moving_through_the_sheet_never_has_an_edge_through_a_cloth_triangle(tmp_path):
    """An icosahedron (12.6 cm edges, the sheet's are 4 cm) pulsing and driven at 2 m/s through the hanging sheet:
    its corners and edges would pass between the particles, which keep only off its faces. After every step no edge
    of it meets a cloth triangle (an exact segment-triangle test); before the cloth's triangles were kept off its
    convex edges, 8-20 did at once."""
    _sphere_scene(tmp_path, subdivisions=0)
    sim = build_simulation(load_scene(str(tmp_path / "scene.toml")))
    (ball,) = sim.model.colliders
    edges = mesh_edges(ball.triangles)
    state, spare = sim.state.copy(), sim.state.copy()
    crossings = []
    for _ in range(24):
        steps = sim.substeps(state)
        for _ in range(steps):
            sim.solver.step(sim.model, state, spare, sim.frame_dt / steps)
            state, spare = spare, state
            vertices = ball.vertices_at(np.array([state.t]))[0]
            crossings.append(count_segment_crossings(state.x, sim.model.triangles, vertices[edges[:, 0]],
                                                     vertices[edges[:, 1]]))  # fmt: skip
    assert max(crossings) == 0, f"{sum(c > 0 for c in crossings)} of {len(crossings)} steps"
    assert (state.x[:, 1] - sim.state.x[:, 1]).max() > 0.2  # the ball reached the sheet and carried it


def _one_triangle(z0, z1):
    """A large triangle in the plane z = z0 at the step's start and z1 at its end."""
    corners = np.array([[-1.0, -1.0, 0.0], [2.0, -1.0, 0.0], [-1.0, 2.0, 0.0]])
    start, end = corners + (0, 0, z0), corners + (0, 0, z1)
    triangles = np.array([[0, 1, 2]])
    bucket_start, entries = np.zeros(65, dtype=np.int64), np.zeros(4096, dtype=np.int64)
    hash_triangles(start, end, triangles, 0.01, 0.5, bucket_start, entries)
    return start, end, triangles, bucket_start, entries


@pytest.mark.parametrize("closed", [True, False])
def test_a_triangle_swept_through_a_resting_particle_in_one_step_carries_it(closed):
    start, end, triangles, bucket_start, entries = _one_triangle(-0.5, 0.5)  # 1 m up in one step
    x_in = np.array([[0.1, 0.1, 0.0]])
    x_out, v_out = x_in.copy(), np.zeros((1, 3))
    pushed = np.zeros(1, dtype=np.bool_)
    count = push_particles(x_in, x_out, v_out, np.ones(1), start, end, triangles, 0.01, 0.0, closed, 0.5,
                           bucket_start, entries, 0.01, pushed)  # fmt: skip
    assert count == 1 and x_out[0] == pytest.approx([0.1, 0.1, 0.51])  # on top, thickness above
    assert v_out[0] == pytest.approx([0.0, 0.0, 100.0])  # the surface's velocity: 1 m in 0.01 s


def test_a_particle_beside_the_swept_triangle_or_behind_an_open_one_is_left_alone():
    start, end, triangles, bucket_start, entries = _one_triangle(-0.5, 0.5)
    x_in = np.array([[3.0, 3.0, 0.0], [0.1, 0.1, 0.6]])  # beside it; above it all step long
    x_out, v_out, pushed = x_in.copy(), np.zeros((2, 3)), np.zeros(2, dtype=np.bool_)
    assert push_particles(x_in, x_out, v_out, np.ones(2), start, end, triangles, 0.01, 0.0, False, 0.5,
                          bucket_start, entries, 0.01, pushed) == 0  # fmt: skip
    assert np.array_equal(x_out, x_in)


def test_the_collider_gives_its_exact_distance_at_any_time(tmp_path):
    """``signed_distance`` of the pulsing, moving icosphere at three times against the sphere it samples: within
    0.6 % of its radius (its flat faces sag up to 0.44 % inside the sphere), negative inside, the normal radial."""
    sphere = _sphere_scene(tmp_path)
    (ball,) = build_simulation(load_scene(str(tmp_path / "scene.toml"))).model.colliders
    rng = np.random.default_rng(7)
    for time in (0.0, 0.137, 0.4):
        y, radius = sphere(time)
        radius /= 0.996
        direction = rng.normal(size=(200, 3))
        direction /= np.linalg.norm(direction, axis=1, keepdims=True)
        distance = rng.uniform(0.3, 2.0, 200) * radius
        points = (0.0, y, 0.5) + direction * distance[:, None]
        phi, normal = ball.signed_distance(points, t=time)
        np.testing.assert_allclose(phi, distance - radius, atol=0.006 * radius, err_msg=f"t = {time}")
        clear = np.abs(distance - radius) > 0.01 * radius  # off the surface by more than the faces' sag
        assert np.array_equal((phi < 0)[clear], (distance < radius)[clear])
        assert np.all(np.sum(normal * direction, axis=1) > 0.95)
