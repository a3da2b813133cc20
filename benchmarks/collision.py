"""Collision: what self-collision and rigid bodies cost per step, and how that scales with the cloth.

Prints, in one run: (1) steps/s of the default scene (xpbd, continuum) at N x N with self-collision off
(the baseline) and on, the ratio, and the share of the step spent in collision; (2) the same for the
default scene as shipped (sphere) and the contact scenes (crumple: a heap, every layer in contact;
torus_drop: a body and a heap), measured over their whole runs. Run: ``.venv/bin/python benchmarks/collision.py``.
"""

import time

from clothsim.io.scene import load_scene
from clothsim.run import build_simulation
from clothsim.sim.simulate import simulate


def measure(scene: str, overrides: list[str], frames: int) -> tuple[float, float]:
    """Return (steps/s, share of the step spent in collision) over ``frames`` frames after the first."""
    sim = build_simulation(load_scene(scene, [*overrides, f"output.frames={frames + 1}"]))
    run = simulate(sim.model, sim.state, sim.solver, frame_dt=sim.frame_dt, substeps=sim.substeps,
                   frame_count=frames + 1)  # fmt: skip
    next(run)  # compile or load the kernels
    sim.solver.collisions.take_seconds()
    start = time.perf_counter()
    for _ in run:
        pass
    wall = time.perf_counter() - start
    seconds, steps = sim.solver.collisions.take_seconds()
    return steps / wall, seconds / wall


def main() -> None:
    print("default scene, xpbd continuum: N   off [steps/s]   on [steps/s]   on/off   collision share")
    for n in (32, 64, 128):
        size = [f"cloth.resolution=[{n}, {n}]", 'solver.name="xpbd"', 'cloth.model="continuum"']
        off, _ = measure("sphere", [*size, "cloth.self_collision=false"], 20)
        on, share = measure("sphere", size, 20)
        print(f"{n:>33d}{off:>16,.0f}{on:>15,.0f}{on / off:>9.2f}{share:>18.0%}")
    print("\nscene        steps/s   collision share   (whole run)")
    for scene in ("sphere", "crumple", "torus_drop", "napkin_ball"):
        frames = load_scene(scene).output.frames - 1
        rate, share = measure(scene, [], frames)
        print(f"{scene:<12s}{rate:>8,.0f}{share:>18.0%}")


if __name__ == "__main__":
    main()
