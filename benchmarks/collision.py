"""Collision: what self-collision and rigid bodies cost per step, and how that scales with the cloth.

Prints, in one run: (1) steps/s of the default scene with the default solver (implicit_euler, continuum) at
N x N with self-collision off (the baseline) and on, the ratio, and the share of the step spent in collision,
then the same with xpbd; (2) the same for the
default scene as shipped (sphere) and the contact scenes (crumple: a heap, every layer in contact;
torus_drop: a body and a heap), measured over their whole runs, with how often the pair list was made, and
how many times longer a step takes with self-collision than without (off/on);
(3) a strip finer than its thickness (1.1 mm edges, 3 mm) that never meets itself, off against on, and the
largest distance between the two runs' final positions (zero: self-collision left it alone); (4) the table
at 64 x 64 and 128 x 128 (box edges against the cloth's triangles): steps/s, collision share, triangles pushed
off an edge at a frame's last step (mean), and the most box edges crossing the cloth in any frame (exact test; zero);
(5) the default scene with the default solver and model once the cloth has landed (frames 21-50), self-collision
off and on, with Newton's iterations per step; (6) the drape of ``accuracy.py`` (1 m cotton over a sphere) at
128 x 128 with the default solver as it falls onto the sphere (frames 2-12), off and on; (7) the repulsion alone on
crumple's heap at 32 x 32 and 64 x 64: the same steps' pairs swept in one thread and in all (same result, by the
slabs' construction), best of five.
Run: ``.venv/bin/python benchmarks/collision.py``.
"""

import time

import numba
import numpy as np
from accuracy import drape_scene

import clothsim.sim.self_collision as self_collision_pass
from clothsim.io.scene import load_scene, validate_scene
from clothsim.run import build_simulation
from clothsim.sim.feature_contact import count_feature_crossings
from clothsim.sim.simulate import simulate


def fine_strip(self_collision: bool, frames: int) -> dict:
    """A 55 mm cotton strip of 1.1 mm edges clamped at one end, the default 3 mm thick."""
    return {
        "cloth": {"resolution": [51, 5], "size": [0.055, 0.0044], "center": [0, 0, 0.3], "pin": ["i:0-1"],
                  "self_collision": self_collision},
        "material": {"preset": "cotton"},
        "output": {"frames": frames + 1},
    }  # fmt: skip


def measure(scene: str | dict, overrides: list[str], frames: int) -> tuple[float, float]:
    """Return (steps/s, share of the step spent in collision) over ``frames`` frames after the first."""
    rate, share, _, _ = measure_run(scene, overrides, frames)
    return rate, share


def measure_run(scene: str | dict, overrides: list[str], frames: int):
    """Return (steps/s, collision share, pair lists made per 100 steps, final state) over ``frames`` frames
    after the first; ``scene`` a name (with ``overrides``) or a whole scene of ``frames + 1`` frames."""
    if isinstance(scene, dict):
        sim = build_simulation(validate_scene(scene))
    else:
        sim = build_simulation(load_scene(scene, [*overrides, f"output.frames={frames + 1}"]))
    run = simulate(sim.model, sim.state, sim.solver, frame_dt=sim.frame_dt, substeps=sim.substeps,
                   frame_count=frames + 1)  # fmt: skip
    state = next(run)  # compile or load the kernels
    sim.solver.collisions.take_seconds()
    sim.solver.collisions.take_self_counts()
    lists = 0
    start = time.perf_counter()
    for state in run:
        lists += sim.solver.collisions.take_self_counts()["self_rebuilds"]
    wall = time.perf_counter() - start
    seconds, steps = sim.solver.collisions.take_seconds()
    return steps / wall, seconds / wall, 100 * lists / max(steps, 1), state


def main() -> None:
    print("default scene, continuum: solver           N   off [steps/s]   on [steps/s]   on/off   collision share")
    for solver, n, frames in (("implicit_euler", 32, 10), ("implicit_euler", 64, 4), ("xpbd", 32, 20),
                              ("xpbd", 64, 20), ("xpbd", 128, 20)):  # fmt: skip
        size = [f"cloth.resolution=[{n}, {n}]", f'solver.name="{solver}"', 'cloth.model="continuum"']
        off, _ = measure("sphere", [*size, "cloth.self_collision=false"], frames)
        on, share = measure("sphere", size, frames)
        print(f"{solver:>40s}{n:>5d}{off:>16,.1f}{on:>15,.1f}{on / off:>9.2f}{share:>18.0%}")
    print("\nscene        steps/s   collision share   lists per 100 steps   off [steps/s]   off/on   (whole run)")
    for scene in ("sphere", "crumple", "torus_drop", "napkin_ball"):
        frames = load_scene(scene).output.frames - 1
        rate, share, lists, _ = measure_run(scene, [], frames)
        off, _ = measure(scene, ["cloth.self_collision=false"], frames)
        print(f"{scene:<12s}{rate:>8,.0f}{share:>18.0%}{lists:>22.1f}{off:>16,.0f}{off / rate:>9.2f}")
    off, _, _, alone = measure_run(fine_strip(False, 29), [], 29)
    on, share, lists, state = measure_run(fine_strip(True, 29), [], 29)
    gap = float(np.abs(state.x - alone.x).max())
    print(f"\nfine strip (1.1 mm edges, 3 mm thick): off {off:,.0f} steps/s, on {on:,.0f} ({on / off:.2f}x), "
          f"collision share {share:.0%}, {lists:.1f} lists per 100 steps, final positions {gap:.1e} m apart")
    print("\ntable (box edges)   steps/s   collision share   edge contacts at a frame   most edges crossing")
    for n, frames in ((64, 149), (128, 60)):
        print(f"{n:>3d} x {n:<14d}" + table_edges(n, frames))
    print("\nlanded drape, implicit_euler, frames 21-50   off [steps/s]   on [steps/s]   on/off   Newton iterations")
    (off, off_sweeps), (on, on_sweeps) = landed_drape(False), landed_drape(True)
    print(f"{'':>42s}{off:>16.2f}{on:>15.2f}{on / off:>9.2f}{off_sweeps:>11.2f} / {on_sweeps:.2f}")
    print("\ncotton drape 128 x 128, default solver, frames 2-12   off [steps/s]   on [steps/s]   on/off")
    off, _ = measure(cotton_drape(128, False, 11), [], 11)
    on, _ = measure(cotton_drape(128, True, 11), [], 11)
    print(f"{'':>50s}{off:>16.2f}{on:>15.2f}{on / off:>9.2f}")
    print("\ncrumple's repulsion, last 60 steps of 45 frames   contacts   one thread [us]   all threads   speed-up")
    for n in (32, 64):
        contacts, one, every = repulsion_threads(n)
        print(f"{n:>3d} x {n:<42d}{contacts:>11,d}{one:>18,.0f}{every:>14,.0f}{one / every:>11.2f}")


def repulsion_threads(n: int, frames: int = 45, calls: int = 60) -> tuple[int, float, float]:
    """Return (contacts at the last call, microseconds a call in one thread, in all threads) of ``_repel`` on the
    inputs of its last ``calls`` calls in crumple at n x n over ``frames`` frames, each timed from copies, best of 5."""
    repel, captured = self_collision_pass._repel, []

    def capture(*args):
        captured.append(copied(args))
        del captured[:-calls]
        return repel(*args)

    self_collision_pass._repel = capture
    try:
        sim = build_simulation(load_scene("crumple", [f"cloth.resolution=[{n}, {n}]", f"output.frames={frames}"]))
        for _ in simulate(sim.model, sim.state, sim.solver, frame_dt=sim.frame_dt, substeps=sim.substeps,
                          frame_count=frames):  # fmt: skip
            pass
    finally:
        self_collision_pass._repel = repel
    threads, best, contacts = numba.get_num_threads(), {}, 0
    for _ in range(5):
        for count in (1, threads):
            numba.set_num_threads(count)
            wall = 0.0
            for args in captured:
                copies = copied(args)
                start = time.perf_counter()
                contacts = repel(*copies)
                wall += time.perf_counter() - start
            best[count] = min(best.get(count, np.inf), wall / len(captured))
    numba.set_num_threads(threads)
    return contacts, 1e6 * best[1], 1e6 * best[threads]


def copied(args) -> list:
    """The arguments with each array copied, so that a kernel changing them in place can be run on them again."""
    return [np.array(a) if isinstance(a, np.ndarray) else a for a in args]


def cotton_drape(n: int, self_collision: bool, frames: int) -> dict:
    """``accuracy.py``'s drape at n x n with the solver's defaults, ``frames + 1`` frames."""
    scene = drape_scene(n, {})
    scene["cloth"]["self_collision"] = self_collision
    scene["output"]["frames"] = frames + 1
    return scene


def landed_drape(self_collision: bool, *, landed: int = 20, frames: int = 30) -> tuple[float, float]:
    """Return (steps/s, Newton iterations per step) of the default scene under the default solver and model over
    ``frames`` frames after the first ``landed`` (the cloth on the sphere)."""
    overrides = ['solver.name="implicit_euler"', 'cloth.model="continuum"', f"output.frames={landed + frames + 1}",
                 f"cloth.self_collision={str(self_collision).lower()}"]  # fmt: skip
    sim = build_simulation(load_scene("sphere", overrides))
    run = simulate(sim.model, sim.state, sim.solver, frame_dt=sim.frame_dt, substeps=sim.substeps,
                   frame_count=landed + frames + 1)  # fmt: skip
    for _ in range(landed + 1):
        next(run)
    sim.solver.collisions.take_seconds()
    sim.solver.convergence(sim.model)
    start = time.perf_counter()
    for _ in run:
        pass
    wall = time.perf_counter() - start
    _, steps = sim.solver.collisions.take_seconds()
    return steps / wall, sim.solver.convergence(sim.model)["sweeps"]


def table_edges(n: int, frames: int) -> str:
    """The table at n x n over ``frames`` frames after the first, counting box edges crossing the cloth."""
    sim = build_simulation(load_scene("table", [f"cloth.resolution=[{n}, {n}]", f"output.frames={frames + 1}"]))
    collisions = sim.solver.collisions
    run = simulate(sim.model, sim.state, sim.solver, frame_dt=sim.frame_dt, substeps=sim.substeps,
                   frame_count=frames + 1)  # fmt: skip
    next(run)  # compile or load the kernels
    collisions.take_seconds()
    wall = contacts = crossings = 0
    start = time.perf_counter()
    for state in run:
        wall += time.perf_counter() - start
        contacts += collisions.feature_contacts  # at the frame's last step
        crossings = max(crossings, count_feature_crossings(sim.model, state.x, state.collider_pose))
        start = time.perf_counter()
    seconds, steps = collisions.take_seconds()
    return f"{steps / wall:>8,.0f}{seconds / wall:>18.0%}{contacts / frames:>27.1f}{crossings:>22d}"


if __name__ == "__main__":
    main()
