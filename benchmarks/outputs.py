"""Time what surrounds the step: a mesh collider's distance field, an OpenGL preview frame, a path-traced still.

Run: ``.venv/bin/python benchmarks/outputs.py``. Each is timed after one warm-up (compile, context).
"""

import tempfile
from importlib import resources

from clothsim.geometry.distance_field import build_distance_field
from clothsim.io.mesh import read_mesh
from clothsim.io.scene import load_scene
from clothsim.render.gl import Renderer
from clothsim.render.pathtrace import render_pathtraced
from clothsim.run import load_animation, run_scene

from step import best_of


def main() -> None:
    rock = resources.files("clothsim") / "scenes" / "meshes" / "boulder.obj"
    vertices, triangles = read_mesh(str(rock))
    seconds = best_of(lambda: build_distance_field(vertices, triangles, resolution=64, band=0.002), 3)
    print(f"distance field, boulder ({len(triangles)} triangles, 64 nodes): {seconds * 1e3:.0f} ms")
    with tempfile.TemporaryDirectory() as out:
        run_scene(load_scene("sphere", ["output.formats=[]"]), out)
        animation = load_animation(out)
        renderer = Renderer(animation, (960, 540))
        print(f"OpenGL preview frame, 960 x 540: {best_of(lambda: renderer.render(120), 10) * 1e3:.0f} ms")
        renderer.release()
        still = best_of(lambda: render_pathtraced(animation, 120, size=(640, 360), samples=64), 1)
        print(f"path-traced still, 640 x 360, 64 samples per pixel: {still:.1f} s")


if __name__ == "__main__":
    main()
