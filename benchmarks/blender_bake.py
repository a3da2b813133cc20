"""The Blender add-on's bake at clothsim's defaults: a 32 x 32 subdivided plane over a UV sphere (the test's
scene), at a scene rate and frame count of your choice. Prints the bake's wall time and the run's own figures.

Run with Blender's Python after ``make test-blender`` (it builds the zip and .venv-blender):
``.venv-blender/bin/python benchmarks/blender_bake.py --fps 24 --frames 60``.
"""

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
os.environ["BLENDER_USER_RESOURCES"] = tempfile.mkdtemp(prefix="clothsim-bench-")
import bpy  # noqa: E402  (after the user folders are moved out of the way)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--fps", type=int, default=60)
    parser.add_argument("--frames", type=int, default=60)
    args = parser.parse_args()
    bpy.ops.extensions.package_install_files(filepath=str(ROOT / "dist" / "clothsim_blender.zip"),
                                             repo="user_default", enable_on_install=True)  # fmt: skip
    preferences = bpy.context.preferences.addons["bl_ext.user_default.clothsim_blender"].preferences
    preferences.python = str(ROOT / ".venv" / "bin" / "python")
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    scene = bpy.context.scene
    scene.render.fps, scene.frame_start, scene.frame_end = args.fps, 1, 1 + args.frames
    bpy.ops.mesh.primitive_uv_sphere_add(radius=0.3, location=(0.0, 0.0, 0.3))
    sphere = bpy.context.active_object
    bpy.ops.mesh.primitive_plane_add(size=1.0, location=(0.02, 0.0, 0.68))
    cloth = bpy.context.active_object
    bpy.ops.object.mode_set(mode="EDIT")
    bpy.ops.mesh.subdivide(number_cuts=30)
    bpy.ops.object.mode_set(mode="OBJECT")
    sphere.select_set(True)
    scene.clothsim.directory = tempfile.mkdtemp(prefix="clothsim-bake-")
    start = time.perf_counter()
    bpy.ops.clothsim.bake()
    bake = time.perf_counter() - start
    report = json.loads((Path(scene.clothsim.directory) / cloth.name / "run" / "run.json").read_text())
    print(f"{args.frames} frames at {args.fps} fps: bake {bake:.1f} s, clothsim {report['wall_seconds']:.1f} s, "
          f"{report['steps']} steps, {report['steps_per_second']:.1f} steps/s, "
          f"{report['simulated_seconds_per_wall_second']:.3f} simulated s per wall s, "
          f"collision share {report['collision_share']:.1%}")  # fmt: skip


if __name__ == "__main__":
    sys.exit(main())
