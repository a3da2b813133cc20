"""Per-frame bookkeeping against the steps of a frame: what `clothsim run` adds to each frame of a run.

At N x N (default 128) the default scene, self-collision off, automatic steps: one explicit step timed over
200 repeats, then each per-frame task of run.py's loop (divergence check, metrics, recording, the step plan,
the frame's state copy) over 9 repeats, as a share of the frame's steps. Uses run.py's own per-frame
classes. Run: ``.venv/bin/python benchmarks/bookkeeping.py [--n 128]``.
"""

import argparse
import time
from collections.abc import Callable

from clothsim.io.scene import load_scene
from clothsim.run import build_simulation
from clothsim.run.metrics import FrameMetrics
from clothsim.run.recording import Recording
from clothsim.sim.diagnostics import diagnose


def seconds(task: Callable[[], object], repeats: int) -> float:
    task()  # compile or load
    start = time.perf_counter()
    for _ in range(repeats):
        task()
    return (time.perf_counter() - start) / repeats


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=128)
    n = parser.parse_args().n
    scene = load_scene("sphere", [f"cloth.resolution=[{n}, {n}]", "cloth.self_collision=false"])
    sim = build_simulation(scene)
    model, state, out = sim.model, sim.state, sim.state.copy()
    step = seconds(lambda: sim.solver.step(model, state, out, sim.frame_dt / sim.substeps.last), 200)
    frame = step * sim.substeps(out)
    metrics, recording = FrameMetrics(model, sim.solver, sim.substeps), Recording(sim, scene)

    def record() -> None:
        recording.frame = 0
        recording.add(out)

    tasks = {
        "divergence check": lambda: diagnose(model, out) or sim.solver.collisions.runaway(),
        "metrics": lambda: metrics.add(out),
        "recording": record,
        "step plan": lambda: sim.substeps(out),
        "state copy": out.copy,
    }
    costs = {name: seconds(task, 9) for name, task in tasks.items()}
    print(f"{n} x {n}: one step {step * 1e3:.2f} ms, {sim.substeps.last} steps a frame: {frame * 1e3:.1f} ms")
    for name, cost in costs.items():
        print(f"  {name:<17} {cost * 1e3:6.2f} ms")
    total = sum(costs.values())
    print(f"  bookkeeping       {total * 1e3:6.2f} ms a frame, {total / frame:.1%} of its steps")


if __name__ == "__main__":
    main()
