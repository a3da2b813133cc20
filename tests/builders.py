"""Small models the tests share: chains of masses and grids, built through the public builders."""

import math

import numpy as np

from clothsim.geometry.grid import build_grid
from clothsim.geometry.mesh import TriangleMesh, lumped_vertex_area
from clothsim.geometry.stencil import SpringClass, Springs, grid_springs
from clothsim.sim.model import Model, build_model
from clothsim.sim.simulate import simulate
from clothsim.sim.state import State, initial_state
from clothsim.sim.steps import STABILITY_MARGIN
from clothsim.solvers import make_solver


def chain_model(
    count: int,
    *,
    stiffness: float,
    mass: float,
    spacing: float = 0.1,
    direction: tuple[float, float, float] = (0.0, 0.0, -1.0),
    gravity: tuple[float, float, float] = (0.0, 0.0, 0.0),
    damping: float = 0.0,
) -> Model:
    """Particle 0 pinned at the origin, ``count`` masses below it along ``direction``, joined in a line."""
    unit = np.asarray(direction, dtype=np.float64) / np.linalg.norm(direction)
    x = np.arange(count + 1)[:, None] * spacing * unit
    pairs = np.stack([np.arange(count), np.arange(1, count + 1)], axis=1)
    springs = Springs(
        pairs=pairs.astype(np.int32),
        rest_length=np.full(count, spacing),
        spring_class=np.full(count, SpringClass.STRUCTURAL, dtype=np.int8),
    )
    mesh = TriangleMesh(x=x, triangles=np.zeros((0, 3)), uv=np.zeros((count + 1, 2)))
    return build_model(mesh, springs, stiffness=stiffness, mass=mass, pinned=[0], gravity=gravity, damping=damping)


def grid_model(
    resolution: tuple[int, int] = (8, 8),
    *,
    neighbourhood: int = 24,
    size: tuple[float, float] = (1.0, 1.0),
    center: tuple[float, float, float] = (0.0, 0.0, 1.0),
    stiffness: tuple[float, float, float] = (200.0, 50.0, 20.0),
    density: float = 0.2,
    **model_args,
) -> Model:
    """A grid cloth with per-class stiffness [N/m] and masses lumped from ``density`` [kg/m^2]."""
    mesh = build_grid(resolution, size, center=center)
    springs = grid_springs(resolution, mesh.x, neighbourhood)
    return build_model(
        mesh,
        springs,
        stiffness=np.asarray(stiffness)[springs.spring_class],
        mass=density * lumped_vertex_area(mesh.x, mesh.triangles),
        **model_args,
    )


def stable_frames(model: Model, solver_name: str, count: int, frame_dt: float, least: int = 8) -> list[State]:
    """``count`` frames from rest of at least ``least`` steps each, within the solver's stability limit."""
    solver = make_solver(solver_name)
    substeps = max(least, math.ceil(frame_dt / (STABILITY_MARGIN * solver.stable_time_step(model))))
    return list(simulate(model, initial_state(model), solver, frame_dt=frame_dt, substeps=substeps,
                         frame_count=count))  # fmt: skip


def growing_ball_scene(folder):
    """Write a scene in ``folder``: a small sheet falling past a ball that grows from 0.1 m to 0.2 m in radius and
    moves 0.1 m along x over 0.1 s (a PC2 cache of two samples, 10 per second), 6 frames at 60 per second. Return
    the scene's path and the ball's vertices at each frame [m], linear between the samples, shape (7, V, 3)."""
    import trimesh

    from clothsim.io.pointcache import PC2_MAGIC

    sphere = trimesh.creation.icosphere(subdivisions=2, radius=1.0)
    v, f = np.asarray(sphere.vertices), np.asarray(sphere.faces)
    (folder / "ball.obj").write_text("".join(f"v {a} {b} {c}\n" for a, b, c in v * 0.1)
                                     + "".join(f"f {a} {b} {c}\n" for a, b, c in f + 1))  # fmt: skip
    samples = np.stack([v * 0.1, v * 0.2 + (0.1, 0.0, 0.0)]).astype("<f4")
    header = PC2_MAGIC + np.array([1, len(v)], "<i4").tobytes() + np.array([0, 1], "<f4").tobytes()
    (folder / "ball.pc2").write_bytes(header + np.array([2], "<i4").tobytes() + samples.tobytes())
    (folder / "scene.toml").write_text("""
name = "ball"
[cloth]
resolution = [5, 5]
size = [0.2, 0.2]
center = [0.0, 0.5, 0.5]
[[colliders]]
type = "mesh"
path = "ball.obj"
animation = "ball.pc2"
animation_fps = 10
[output]
fps = 60
frames = 6
formats = ["npz"]
""")
    share = np.minimum(np.arange(7) / 6.0, 1.0)[:, None, None]  # t / 0.1 s
    return folder / "scene.toml", (1 - share) * samples[0].astype(np.float64) + share * samples[1].astype(np.float64)
