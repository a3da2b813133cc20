"""Run one engine on the n x n scene in this process and write what it measured as JSON.

Usage: ``python worker.py ENGINE N OUT.json [--frames F | --budget SECONDS]``. With ``--frames`` the
engine runs F whole frames and its positions every ``CHECK_EVERY`` frames go to ``OUT.npz`` (the motion
check); with ``--budget`` it steps until that much wall time has passed (the timing).
"""

import argparse
import importlib
import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from scene import FRAME_DT, build_scene  # noqa: E402

CHECK_EVERY = 10  # frames
MIN_TIMED_STEPS = 3


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("engine")
    parser.add_argument("n", type=int)
    parser.add_argument("out", type=Path)
    mode = parser.add_mutually_exclusive_group(required=True)
    mode.add_argument("--frames", type=int)
    mode.add_argument("--budget", type=float)
    args = parser.parse_args()

    engine = importlib.import_module(f"engines.{args.engine}")
    scene = build_scene(args.n)
    substeps = engine.substeps(args.n)
    dt = FRAME_DT / substeps
    start = time.perf_counter()
    simulation = engine.make(scene, dt)
    build_seconds = time.perf_counter() - start
    start = time.perf_counter()
    simulation.step()  # compiles or loads kernels
    np.asarray(simulation.positions())  # and waits for them
    first_step_seconds = time.perf_counter() - start

    snapshots, steps = [np.array(scene.x, dtype=np.float64)], 1
    start = time.perf_counter()
    if args.frames is not None:
        for step in range(1, args.frames * substeps):
            simulation.step()
            steps += 1
            if (step + 1) % (CHECK_EVERY * substeps) == 0:
                snapshots.append(np.array(simulation.positions(), dtype=np.float64))
    else:
        while time.perf_counter() - start < args.budget or steps - 1 < MIN_TIMED_STEPS:
            simulation.step()
            steps += 1
    final = np.array(simulation.positions(), dtype=np.float64)  # also waits for queued work
    seconds = time.perf_counter() - start
    timed = steps - 1
    if args.frames is not None:
        np.savez(args.out.with_suffix(".npz"), positions=np.stack(snapshots), every=CHECK_EVERY)
    result = {
        "engine": args.engine,
        "method": engine.METHOD,
        "same_math": engine.SAME_MATH,
        "threads": engine.THREADS,
        "versions": engine.versions(),
        "n": args.n,
        "particles": args.n * args.n,
        "springs": len(scene.springs),
        "substeps": substeps,
        "dt": dt,
        "build_seconds": build_seconds,
        "first_step_seconds": first_step_seconds,
        "timed_steps": timed,
        "timed_seconds": seconds,
        "steps_per_second": timed / seconds,
        "sim_seconds_per_second": timed * dt / seconds,
        "finite": bool(np.isfinite(final).all()),
    }
    args.out.write_text(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
