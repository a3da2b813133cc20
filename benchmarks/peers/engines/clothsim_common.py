"""clothsim on the peers' scene: the same particles, springs, masses, damping and (frictionless) colliders."""

import numpy as np

import clothsim
from clothsim.geometry.colliders import ColliderPlane, ColliderSphere
from clothsim.geometry.mesh import TriangleMesh
from clothsim.geometry.stencil import Springs
from clothsim.sim.model import Model, build_model
from clothsim.sim.state import initial_state
from clothsim.solvers import make_solver

from scene import CONTACT_OFFSET, DAMPING, SPHERE_CENTER, SPHERE_RADIUS, Scene

THREADS = "2 (numba)"


def build(scene: Scene) -> Model:
    """The scene as a clothsim Model; self-collision off (no peer has it)."""
    u = (scene.x[:, :2] - scene.x[:, :2].min(axis=0)) / np.ptp(scene.x[:, :2], axis=0)
    mesh = TriangleMesh(x=scene.x, triangles=scene.triangles, uv=u, grid_resolution=(scene.n, scene.n))
    springs = Springs(pairs=scene.springs, rest_length=scene.rest, spring_class=scene.spring_class)
    colliders = (
        ColliderSphere(center=tuple(SPHERE_CENTER), radius=SPHERE_RADIUS, thickness=CONTACT_OFFSET, friction=0.0),
        ColliderPlane(thickness=CONTACT_OFFSET, friction=0.0),
    )
    return build_model(mesh, springs, stiffness=scene.stiffness, mass=scene.mass, damping=DAMPING, colliders=colliders)


class Simulation:
    """One clothsim solver stepping the scene, double-buffered as clothsim's own run loop does."""

    def __init__(self, scene: Scene, dt: float, solver: str, **options) -> None:
        self.model = build(scene)
        self.solver = make_solver(solver, **options)
        self.state, self.next_state = initial_state(self.model), initial_state(self.model)
        self.dt = dt

    def step(self) -> None:
        self.solver.step(self.model, self.state, self.next_state, self.dt)
        self.state, self.next_state = self.next_state, self.state

    def positions(self) -> np.ndarray:
        return self.state.x


def versions() -> dict:
    import numba

    return {"clothsim": clothsim.__version__, "numba": numba.__version__, "numpy": np.__version__}
