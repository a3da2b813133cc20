"""clothsim's XPBD: the springs as compliant constraints, one Gauss-Seidel sweep per substep (small steps)."""

from engines.clothsim_common import THREADS, Simulation, versions  # noqa: F401
from scene import Scene

METHOD = "XPBD (springs as compliant constraints, colour-parallel Gauss-Seidel, 1 sweep), numba"
SAME_MATH = False
SUBSTEPS = 10


def substeps(n: int) -> int:
    return SUBSTEPS


def make(scene: Scene, dt: float) -> Simulation:
    return Simulation(scene, dt, "xpbd")
