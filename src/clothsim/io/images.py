"""Image and video files: PNG stills, MP4 (H.264 through imageio-ffmpeg) and GIF animations."""

from pathlib import Path

import numpy as np

from clothsim.core.optional import require
from clothsim.io.atomic import atomic_write


def write_png(path: str | Path, image: np.ndarray) -> Path:
    """Write an RGB image (height, width, 3) uint8 as PNG, atomically."""
    iio = require("imageio.v3", "render")
    with atomic_write(path, "wb") as stream:
        stream.write(iio.imwrite("<bytes>", image, extension=".png"))
    return Path(path)


def write_mp4(path: str | Path, images: list[np.ndarray], fps: float) -> Path:
    """Write frames as an H.264 MP4 (yuv420p, which every player reads), atomically."""
    iio = require("imageio.v3", "render")
    target = Path(path)
    temporary = target.with_name(f".{target.stem}.part.mp4")
    try:
        iio.imwrite(temporary, np.stack(images), fps=fps, codec="libx264", macro_block_size=1,
                    pixelformat="yuv420p", ffmpeg_params=["-crf", "20"], plugin="FFMPEG")  # fmt: skip
        temporary.replace(target)
    finally:
        temporary.unlink(missing_ok=True)
    return target


def write_gif(path: str | Path, images: list[np.ndarray], fps: float) -> Path:
    """Write frames as a looping GIF at about 20 frames per second and half size, atomically."""
    iio = require("imageio.v3", "render")
    step = max(1, round(fps / 20))  # about 20 frames per second is smooth enough for a GIF
    small = [image[::2, ::2] for image in images[::step]]
    with atomic_write(path, "wb") as stream:
        stream.write(iio.imwrite("<bytes>", np.stack(small), extension=".gif", duration=1000 * step / fps, loop=0))
    return Path(path)
