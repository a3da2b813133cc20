"""Continuum cloth: steps/s of the physical solvers, and how XPBD's statics converge with its sweeps.

Prints (1) steps/s of xpbd and implicit_euler on the default scene as a continuum cotton cloth at
N x N, against symplectic_euler's spring step in the same run (the baseline), and (2) the bending length
the ``cantilever`` scene reads with xpbd at 1, 16 and 40 sweeps per step, over the material's own.
Run: ``.venv/bin/python benchmarks/continuum.py``.
"""

import time

from clothsim.io.scene import load_scene
from clothsim.run import build_simulation
from clothsim.sim.simulate import simulate
from clothsim.sim.textile import measure_cantilever


def steps_per_second(overrides: list[str], steps: int, dt: float) -> float:
    sim = build_simulation(load_scene("sphere", ["cloth.self_collision=false", *overrides]))  # the solvers alone
    state, out = sim.state, sim.state.copy()
    sim.solver.step(sim.model, state, out, dt)  # compile or load the kernels
    start = time.perf_counter()
    for _ in range(steps):
        sim.solver.step(sim.model, state, out, dt)
        state, out = out, state
    return steps / (time.perf_counter() - start)


def main() -> None:
    print("N   symplectic_euler (springs)   xpbd (continuum)   implicit_euler (continuum, dt = 1/60 s)  [steps/s]")
    for n in (32, 64):
        size = [f"cloth.resolution=[{n}, {n}]"]
        baseline = steps_per_second(size, 400, 1 / 2400)
        xpbd = steps_per_second([*size, 'solver.name="xpbd"'], 400, 1 / 2400)
        implicit = steps_per_second([*size, 'solver.name="implicit_euler"'], 5, 1 / 60)
        print(f"{n:<4d}{baseline:>12,.0f}{xpbd:>22,.0f} ({xpbd / baseline:.2f}x){implicit:>18,.1f}")
    print("\ncantilever (denim), xpbd at 20 substeps: sweeps  bending length / material's")
    for sweeps in (1, 16, 40):
        sim = build_simulation(load_scene("cantilever", ['solver.name="xpbd"', "solver.substeps=20",
                                                         f"solver.iterations={sweeps}"]))  # fmt: skip
        for state in simulate(sim.model, sim.state, sim.solver, frame_dt=sim.frame_dt, substeps=sim.substeps,
                              frame_count=sim.frame_count):  # fmt: skip
            pass
        m = sim.model
        reading = measure_cantilever(state.x, m.x_rest, m.pinned, m.grid_resolution, m.gravity)
        print(f"{sweeps:>6d}  {reading.bending_length / m.material.bending_length('warp'):.4f}")


if __name__ == "__main__":
    main()
