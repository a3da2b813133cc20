"""Run every built-in scene (or those named on the command line) and render its last frame into
docs/images/<scene>.png for the README."""

import sys
import tempfile
from pathlib import Path

import imageio.v3 as iio

from clothsim.io.scene import builtin_scenes, load_scene
from clothsim.render.preview import render_frames
from clothsim.run import load_animation, run_scene

IMAGES = Path(__file__).resolve().parent.parent / "docs" / "images"
VIEWS = {"flag": (-100.0, 12.0), "curtain": (-120.0, 12.0), "hanging": (-100.0, 15.0)}


def main() -> None:
    IMAGES.mkdir(parents=True, exist_ok=True)
    for name in sys.argv[1:] or builtin_scenes():
        with tempfile.TemporaryDirectory() as out:
            scene = load_scene(name, ["output.formats=[]"])
            run_scene(scene, out)
            animation = load_animation(out)
            frame = animation.trajectory.frame_count
            if name == "curtain":
                frame = 72  # the sphere at its deepest into the curtain
            azimuth, elevation = VIEWS.get(name, (-55.0, 22.0))
            (image,) = render_frames(animation, [frame], size=(640, 360), azimuth=azimuth, elevation=elevation)
            iio.imwrite(IMAGES / f"{name}.png", image)
            print(f"{IMAGES / f'{name}.png'}")


if __name__ == "__main__":
    main()
