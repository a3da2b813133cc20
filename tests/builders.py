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
