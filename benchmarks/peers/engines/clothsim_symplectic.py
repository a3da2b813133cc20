"""clothsim's symplectic Euler: the reference math, compiled (numba, per-particle gather, fused contact)."""

from engines.clothsim_common import THREADS, Simulation, versions  # noqa: F401
from scene import Scene, explicit_substeps

METHOD = "symplectic Euler, numba kernel gathering each particle's springs (CSR), contact fused"
SAME_MATH = True


def substeps(n: int) -> int:
    return explicit_substeps(n)


def make(scene: Scene, dt: float) -> Simulation:
    return Simulation(scene, dt, "symplectic_euler")
