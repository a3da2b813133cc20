"""Plain NumPy, vectorised over springs: the floor every compiled engine should beat."""

import numpy as np

from scene import Scene, explicit_substeps, reference_step

METHOD = "symplectic Euler, vectorised NumPy (np.add.at scatter)"
SAME_MATH = True
THREADS = "1"


def substeps(n: int) -> int:
    return explicit_substeps(n)


class Simulation:
    def __init__(self, scene: Scene, dt: float) -> None:
        self.scene, self.dt = scene, dt
        self.x, self.v = scene.x.copy(), np.zeros_like(scene.x)

    def step(self) -> None:
        self.x, self.v = reference_step(self.scene, self.x, self.v, self.dt)

    def positions(self) -> np.ndarray:
        return self.x


def make(scene: Scene, dt: float) -> Simulation:
    return Simulation(scene, dt)


def versions() -> dict:
    return {"numpy": np.__version__}
