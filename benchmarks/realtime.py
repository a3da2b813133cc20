"""Real time: one simulated second of the default scene at N = 128, in wall seconds, solver by solver.

The default scene (``clothsim run``: a 1 m cloth over a sphere on a floor, 24-neighbour springs, kept as
springs for every solver) at 128 x 128, 60 frames of 1/60 s, each dynamic solver at a few substep counts,
with self-collision off and on. A run counts as right when its cloth ends where the symplectic Euler
reference at 160 substeps (0.7 of its stability limit) ends: mean height within 2 cm, top within 1 cm,
largest spring strain within 0.05. The kernels are compiled (a first frame) before the clock starts; no
files are written. Run: ``.venv/bin/python benchmarks/realtime.py``.
"""

import argparse
import time

import numpy as np

from clothsim.io.scene import load_scene
from clothsim.run import build_simulation
from clothsim.sim.simulate import simulate

MEAN_TOLERANCE, TOP_TOLERANCE, STRAIN_TOLERANCE = 0.02, 0.01, 0.05
# implicit_euler is left out: at N = 128 its conjugate gradients miss their tolerance and it falls back to
# sparse LU, minutes per simulated second
CASES = [("symplectic_euler", 160), ("xpbd", 5), ("xpbd", 10), ("xpbd", 20), ("xpbd", 40)]
SELF_COLLISION_CASES = [("xpbd", 10)]


def strain(model, x) -> float:
    p, q = model.springs[:, 0], model.springs[:, 1]
    return float((np.linalg.norm(x[q] - x[p], axis=1) / model.rest_length - 1.0).max())


def one_second(n: int, solver: str, substeps: int, self_collision: bool) -> tuple[float, np.ndarray, object]:
    """Return (wall seconds for frames 2..61, final positions, model)."""
    overrides = [f"cloth.resolution=[{n}, {n}]", 'cloth.model="springs"', f'solver.name="{solver}"',
                 f"solver.substeps={substeps}", f"cloth.self_collision={str(self_collision).lower()}",
                 "output.frames=62"]  # fmt: skip
    sim = build_simulation(load_scene("sphere", overrides))
    run = simulate(sim.model, sim.state, sim.solver, frame_dt=sim.frame_dt, substeps=sim.substeps, frame_count=62)
    next(run)
    next(run)  # the first step compiles or loads the kernels
    start = time.perf_counter()
    for state in run:
        pass
    return time.perf_counter() - start, state.x.copy(), sim.model


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=128)
    args = parser.parse_args()
    print(f"default scene {args.n} x {args.n}, one simulated second (60 frames)")
    print(f"{'solver':>17} {'substeps':>8} {'self-coll.':>10} {'wall [s]':>9} {'steps/s':>9} {'mean z':>7} "
          f"{'top z':>6} {'strain':>7}  right?")  # fmt: skip
    reference = None
    for self_collision, cases in ((False, CASES), (True, SELF_COLLISION_CASES)):
        for solver, substeps in cases:
            wall, x, model = one_second(args.n, solver, substeps, self_collision)
            measures = (x[:, 2].mean(), x[:, 2].max(), strain(model, x))
            if reference is None:
                reference = measures
            right = (abs(measures[0] - reference[0]) < MEAN_TOLERANCE
                     and abs(measures[1] - reference[1]) < TOP_TOLERANCE
                     and abs(measures[2] - reference[2]) < STRAIN_TOLERANCE)  # fmt: skip
            print(f"{solver:>17} {substeps:>8} {'on' if self_collision else 'off':>10} {wall:>9.2f} "
                  f"{60 * substeps / wall:>9,.0f} {measures[0]:>7.3f} {measures[1]:>6.3f} {measures[2]:>7.3f}  "
                  f"{'yes' if right else 'no'}", flush=True)  # fmt: skip


if __name__ == "__main__":
    main()
