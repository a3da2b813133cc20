"""clothsim's XPBD: the springs as compliant constraints, one Gauss-Seidel sweep per substep (small steps)."""

from engines.clothsim_common import THREADS, Simulation, versions  # noqa: F401
from scene import Scene

METHOD = "XPBD (springs as compliant constraints, colour-parallel Gauss-Seidel, 1 sweep), numba"
SAME_MATH = False


def substeps(n: int) -> int:
    """pypbd's rule for the same method (one XPBD sweep a substep): 10 per frame per 32 particles along a side.

    Fewer is stable but soft: Gauss-Seidel carries a correction one spring per sweep, so at fixed substeps the
    cloth stretches more the finer it is (``benchmarks/realtime.py``: 27 % at N = 128 with 10).
    """
    return 10 * max(1, round(n / 32))


def make(scene: Scene, dt: float) -> Simulation:
    return Simulation(scene, dt, "xpbd", iterations=1)
