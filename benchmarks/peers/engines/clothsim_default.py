"""clothsim's default solver at its defaults: backward Euler, Newton to the shared tolerance, automatic steps."""

import math

from engines.clothsim_common import THREADS, Simulation, versions  # noqa: F401
from scene import FRAME_DT, GRAVITY, HEIGHT, SIZE, Scene

from clothsim.sim.steps import MOVE_FRACTION
from clothsim.solvers import DEFAULT_SOLVER, SOLVERS

METHOD = (f"{DEFAULT_SOLVER} at its defaults: Newton on the incremental potential until |grad| < 1e-3 |M g| "
          "(block-Jacobi CG, or sparse LU whose factors precondition CG), numba + SciPy")  # fmt: skip
SAME_MATH = False


def substeps(n: int) -> int:
    """The most steps a frame ``solver.substeps = "auto"`` takes here: when the cloth's edge reaches the floor.

    The automatic rule (``clothsim.sim.steps``) keeps the fastest particle, plus what gravity adds in a frame, to
    ``MOVE_FRACTION`` of the mean edge per step; the fastest particle has fallen ``HEIGHT``. A real run starts
    with fewer; the timing keeps the most throughout.
    """
    g = float(abs(GRAVITY[2]))
    reach = (math.sqrt(2.0 * g * HEIGHT) + g * FRAME_DT) * FRAME_DT
    return max(SOLVERS[DEFAULT_SOLVER].min_substeps, math.ceil(reach / (MOVE_FRACTION * SIZE / (n - 1))))


def make(scene: Scene, dt: float) -> Simulation:
    return Simulation(scene, dt, DEFAULT_SOLVER)
