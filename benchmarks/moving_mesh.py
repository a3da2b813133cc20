"""Deforming mesh colliders: what contact with moving triangles costs per step.

An icosphere (642 or 2,562 vertices) pulsing by 30 % and crossing a hanging N x N sheet at 2 m/s, 4 steps a
frame, self-collision off so that only this contact differs. In one run, per N: steps/s of the sheet alone (the
baseline), with the ball, their ratio, the moving-mesh passes' time per step and their share of the step with
the ball, and the particles pushed. (The ratio is the default solver's: pushed cloth is stretched cloth, and
Newton takes longer on it; the passes themselves are the share.)
Run: ``.venv/bin/python benchmarks/moving_mesh.py``.
"""

import tempfile
import time
from pathlib import Path

import numpy as np
import trimesh

from clothsim.io.pointcache import PC2_MAGIC
from clothsim.io.scene import load_scene
from clothsim.run import build_simulation
from clothsim.sim.moving_mesh_contact import place_moving_meshes, resolve_moving_mesh_contacts

FPS, FRAMES, SUBSTEPS = 60, 30, 4


def write_scene(folder: Path, n: int, subdivisions: int, ball: bool) -> Path:
    sphere = trimesh.creation.icosphere(subdivisions=subdivisions, radius=1.0)
    v, f = np.asarray(sphere.vertices), np.asarray(sphere.faces)
    (folder / "ball.obj").write_text("".join(f"v {a} {b} {c}\n" for a, b, c in v * 0.12)
                                     + "".join(f"f {a} {b} {c}\n" for a, b, c in f + 1))  # fmt: skip
    t = np.arange(FRAMES + 1) / FPS
    radius = 0.12 * (1 + 0.3 * np.sin(2 * np.pi * 3 * t))
    centre = np.stack([np.zeros_like(t), -0.3 + 2.0 * t, np.full_like(t, 0.5)], 1)
    x = (v[None] * radius[:, None, None] + centre[:, None]).astype("<f4")
    header = PC2_MAGIC + np.array([1, len(v)], "<i4").tobytes() + np.array([0, 1], "<f4").tobytes()
    (folder / "ball.pc2").write_bytes(header + np.array([len(t)], "<i4").tobytes() + x.tobytes())
    collider = '[[colliders]]\ntype = "mesh"\npath = "ball.obj"\nanimation = "ball.pc2"\nthickness = 0.004\n'
    scene = folder / "scene.toml"
    scene.write_text(f'[cloth]\nresolution = [{n}, {n}]\nsize = [0.6, 0.6]\ncenter = [0.0, 0.0, 0.5]\n'
                     f'rotation = [90.0, 0.0, 0.0]\npin = ["edge:top"]\nself_collision = false\n'
                     f'{collider if ball else ""}[solver]\nsubsteps = {SUBSTEPS}\n'
                     f'[output]\nfps = {FPS}\nframes = {FRAMES}\n')  # fmt: skip
    return scene


def measure(scene: Path) -> tuple[float, float, float]:
    """Return (steps/s, seconds per step in the moving-mesh passes, particles pushed per step)."""
    sim = build_simulation(load_scene(str(scene)))
    state, spare = sim.state.copy(), sim.state.copy()
    dt = sim.frame_dt / SUBSTEPS
    sim.solver.step(sim.model, state, spare, dt)  # compile or load the kernels
    state, spare = sim.state.copy(), sim.state.copy()
    steps, pushed, start = FRAMES * SUBSTEPS, 0, time.perf_counter()
    for _ in range(steps):
        sim.solver.step(sim.model, state, spare, dt)
        state, spare = spare, state
        pushed += sim.solver.collisions.moving_contacts
    wall = time.perf_counter() - start
    work = sim.solver.collisions._moving_work
    if not work:
        return steps / wall, 0.0, 0.0
    # the passes alone, replayed on the last step's states
    start = time.perf_counter()
    for _ in range(50):
        place_moving_meshes(sim.model, spare.t, state.t, spare.collider_pose, state.collider_pose, work)
        resolve_moving_mesh_contacts(sim.model, spare.x, state.x.copy(), state.v.copy(), dt, work)
    return steps / wall, (time.perf_counter() - start) / 50, pushed / steps


def main() -> None:
    print(f"{'N':>4} {'ball vertices':>13} {'alone [steps/s]':>16} {'with ball':>10} {'ratio':>6} "
          f"{'pass [ms/step]':>15} {'share':>6} {'pushed/step':>12}")  # fmt: skip
    for n, subdivisions in ((32, 3), (64, 3), (64, 4)):
        with tempfile.TemporaryDirectory() as folder:
            alone = measure(write_scene(Path(folder), n, subdivisions, ball=False))[0]
            rate, seconds, pushed = measure(write_scene(Path(folder), n, subdivisions, ball=True))
        vertices = 10 * 4**subdivisions + 2
        print(f"{n:>4} {vertices:>13} {alone:>16.1f} {rate:>10.1f} {rate / alone:>6.3f} {1e3 * seconds:>15.3f} "
              f"{seconds * rate:>6.1%} {pushed:>12.1f}")  # fmt: skip


if __name__ == "__main__":
    main()
