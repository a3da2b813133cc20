"""Handles: what moving held particles costs, and how fast the handle scenes run at their defaults.

For ``pickup`` and ``tablecloth`` as shipped (the default solver, automatic steps): steps/s, simulated seconds
per wall second, and the handle driver's share of the step (``HandleDriver.prepare``: the release check, the
keyframe or object pose, the held particles' velocities, a body's pull), measured in the same run as the step.
Run: ``.venv/bin/python benchmarks/handles.py [--frames N]``.
"""

import argparse
import time

from clothsim.io.scene import load_scene
from clothsim.run import build_simulation
from clothsim.sim import handle_driver
from clothsim.sim.simulate import simulate


def measure(name: str, frames: int) -> dict:
    sim = build_simulation(load_scene(name, [f"output.frames={frames}"]))
    spent = [0.0, 0]
    prepare = handle_driver.HandleDriver.prepare

    def timed(self, model, state, dt):
        start = time.perf_counter()
        try:
            return prepare(self, model, state, dt)
        finally:
            spent[0] += time.perf_counter() - start
            spent[1] += 1

    handle_driver.HandleDriver.prepare = timed
    try:
        list(simulate(sim.model, sim.state, sim.solver, frame_dt=sim.frame_dt, substeps=sim.substeps,
                      frame_count=2))  # fmt: skip  (compile)
        spent[:] = [0.0, 0]
        start = time.perf_counter()
        list(simulate(sim.model, sim.state, sim.solver, frame_dt=sim.frame_dt, substeps=sim.substeps,
                      frame_count=frames))  # fmt: skip
        wall = time.perf_counter() - start
    finally:
        handle_driver.HandleDriver.prepare = prepare
    steps = spent[1]
    return {"particles": sim.model.particle_count, "steps": steps, "steps/s": steps / wall,
            "sim s / wall s": frames * sim.frame_dt / wall, "handle share": spent[0] / wall,
            "handle us/step": 1e6 * spent[0] / steps}  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=40, help="frames of each scene (default 40)")
    frames = parser.parse_args().frames
    print(f"{'scene':<12}{'particles':>10}{'steps':>8}{'steps/s':>10}{'sim s/wall s':>14}{'handles':>10}{'us/step':>9}")
    for name in ("pickup", "tablecloth"):
        r = measure(name, frames)
        print(f"{name:<12}{r['particles']:>10}{r['steps']:>8}{r['steps/s']:>10.1f}{r['sim s / wall s']:>14.4f}"
              f"{r['handle share']:>9.2%}{r['handle us/step']:>9.1f}")  # fmt: skip


if __name__ == "__main__":
    main()
