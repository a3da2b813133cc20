"""Garments as shipped: how fast ``skirt`` and ``dress`` run, and the issue's checks on every frame of ``dress``.

Each scene runs in full (``run_scene``, the default solver, automatic steps); run.json gives steps/s, simulated
seconds per wall second and the collision share. For ``dress`` every frame is then checked as the issue asks: the
time from which every seam pair stays within 1 mm, the deepest particle inside the walking body's offset
(the exact distance to its triangles at the frame's time), the most of the body's edges crossing a cloth triangle
at once, self-intersections of the welded skirt, and the waist's lowest height against the hips' widest (0.92 m).
Run: ``.venv/bin/python benchmarks/garments.py [--frames N] [--edge-length M]``.
"""

import argparse
import json
import tempfile
from pathlib import Path

import numpy as np

from clothsim.geometry.proximity import count_segment_crossings, count_self_intersections
from clothsim.geometry.topology import mesh_edges
from clothsim.geometry.weld import weld
from clothsim.io.scene import load_scene
from clothsim.run import build_simulation, load_animation, run_scene

HIPS_WIDEST = 0.92  # m: the mannequin's hips are widest (0.93 m round) at this height


def run(name: str, overrides: list[str], folder: Path) -> dict:
    out = folder / name
    run_scene(load_scene(name, overrides), out)
    report = json.loads((out / "run.json").read_text())
    return {key: report[key] for key in ("particle_count", "frames", "steps", "wall_seconds", "steps_per_second",
                                         "simulated_seconds_per_wall_second", "collision_share")}  # fmt: skip


def check_dress(overrides: list[str], folder: Path) -> dict:
    sim = build_simulation(load_scene("dress", overrides))
    model, trajectory = sim.model, load_animation(folder / "dress").trajectory
    welded = weld(model.triangles, model.vertex_class)
    waist = model.x_rest[:, 2] > model.x_rest[:, 2].max() - 0.005
    body = model.colliders[0]  # at the origin, unturned: its own frame is the world
    edges = mesh_edges(body.triangles)
    sewn, closed, deepest, crossings, cuts = model.stitch_sewing.max(), None, 0.0, 0, 0
    for t, x, vertices in zip(trajectory.t, trajectory.x.astype(np.float64), body.vertices_at(trajectory.t)):
        widest = float(np.linalg.norm(x[model.stitches[:, 0]] - x[model.stitches[:, 1]], axis=1).max())
        closed = None if widest >= 1e-3 else (t if closed is None else closed)
        phi, _ = body.signed_distance(x, t=float(t))
        deepest = max(deepest, body.thickness - float(phi.min()))
        crossings = max(crossings, count_self_intersections(welded.points(x), welded.faces))
        cuts = max(cuts, count_segment_crossings(x, model.triangles, vertices[edges[:, 0]], vertices[edges[:, 1]]))
    return {"sewing time [s]": float(sewn), "every seam pair within 1 mm from [s]": closed,
            "deepest in offset [mm]": 1e3 * deepest, "body edges through the cloth": cuts,
            "self-intersections": crossings,
            "waist lowest [m]": float(trajectory.x[:, waist, 2].min(axis=1).min()),
            "waist at the end [m]": float(trajectory.x[-1, waist, 2].mean())}  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=None, help="frames of each scene (default: as shipped)")
    parser.add_argument("--edge-length", type=float, default=None, help="cloth.edge_length [m] (default: shipped)")
    args = parser.parse_args()
    overrides = [
        *([f"output.frames={args.frames}"] if args.frames else []),
        *([f"cloth.edge_length={args.edge_length}"] if args.edge_length else []),
        "output.formats=['npz']",
    ]
    with tempfile.TemporaryDirectory() as folder:
        for name in ("skirt", "dress"):
            r = run(name, overrides, Path(folder))
            print(f"{name}: {r['particle_count']} particles, {r['frames']} frames, {r['steps']} steps in "
                  f"{r['wall_seconds']:.1f} s: {r['steps_per_second']:.1f} steps/s, "
                  f"{r['simulated_seconds_per_wall_second']:.4f} simulated s per wall s "
                  f"({1 / r['simulated_seconds_per_wall_second']:.0f} s of wall per simulated s), "
                  f"collision {r['collision_share']:.1%}", flush=True)  # fmt: skip
        checks = check_dress(overrides, Path(folder))
        print("dress, every frame:", ", ".join(f"{key} {value:.3f}" if isinstance(value, float) else
                                              f"{key} {value}" for key, value in checks.items()))  # fmt: skip
        print(f"(the hips are widest at {HIPS_WIDEST} m)")


if __name__ == "__main__":
    main()
