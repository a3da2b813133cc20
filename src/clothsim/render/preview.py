"""Preview files of a run: PNG stills, MP4 (H.264) and GIF animations."""

import warnings
from collections.abc import Iterator
from pathlib import Path

import numpy as np

from clothsim.io.animation import Animation
from clothsim.io.atomic import atomic_write
from clothsim.render.camera import frame_points

PREVIEW_FORMATS = ("png", "mp4", "gif")


def _renderer(animation: Animation, size: tuple[int, int], azimuth: float, elevation: float):
    """The OpenGL renderer, or the matplotlib one (with a warning) where EGL/moderngl is missing."""
    try:
        from clothsim.render.gl import Renderer, scene_points

        camera = frame_points(scene_points(animation), azimuth=azimuth, elevation=elevation, aspect=size[0] / size[1])
        return Renderer(animation, size, camera)
    except Exception as error:  # no moderngl, no EGL, no GL 3.3: fall back
        from clothsim.render.fallback import FallbackRenderer

        warnings.warn(f"OpenGL preview unavailable ({error}); drawing with matplotlib instead", stacklevel=2)
        return FallbackRenderer(animation, size, azimuth=azimuth, elevation=elevation)


def render_frames(animation: Animation, frames: list[int], *, size: tuple[int, int] = (960, 540),
                  azimuth: float = -55.0, elevation: float = 22.0) -> Iterator[np.ndarray]:  # fmt: skip
    """Yield RGB images (height, width, 3) uint8 of the given frames."""
    renderer = _renderer(animation, size, azimuth, elevation)
    try:
        for frame in frames:
            yield renderer.render(frame)
    finally:
        renderer.release()


def write_previews(out_dir: str | Path, animation: Animation, formats: list[str], *,
                   size: tuple[int, int] = (960, 540), frames: list[int] | None = None,
                   azimuth: float = -55.0, elevation: float = 22.0) -> list[Path]:  # fmt: skip
    """Write ``preview.png`` (the last frame, or ``preview_KKKK.png`` for each of ``frames``),
    ``preview.mp4`` and ``preview.gif`` (every frame) as ``formats`` asks."""
    import imageio.v3 as iio

    out = Path(out_dir)
    count = animation.trajectory.frame_count
    wanted = [name for name in PREVIEW_FORMATS if name in formats]
    if not wanted:
        return []
    video = any(name in wanted for name in ("mp4", "gif"))
    stills = frames if frames is not None else [count]
    drawn = list(range(count + 1)) if video else stills
    images = dict(zip(drawn, render_frames(animation, drawn, size=size, azimuth=azimuth, elevation=elevation)))
    written = []
    if "png" in wanted:
        for frame in stills:
            path = out / ("preview.png" if frames is None else f"preview_{frame:04d}.png")
            with atomic_write(path, "wb") as stream:
                stream.write(iio.imwrite("<bytes>", images[frame], extension=".png"))
            written.append(path)
    sequence = [images[frame] for frame in range(count + 1)] if video else []
    if "mp4" in wanted:
        path = out / "preview.mp4"
        temporary = path.with_name(".preview.part.mp4")
        iio.imwrite(temporary, np.stack(sequence), fps=animation.fps, codec="libx264", macro_block_size=1,
                    pixelformat="yuv420p", ffmpeg_params=["-crf", "20"], plugin="FFMPEG")  # fmt: skip
        temporary.replace(path)
        written.append(path)
    if "gif" in wanted:
        step = max(1, round(animation.fps / 20))  # about 20 frames per second is smooth enough for a GIF
        small = [image[::2, ::2] for image in sequence[::step]]
        path = out / "preview.gif"
        with atomic_write(path, "wb") as stream:
            stream.write(
                iio.imwrite("<bytes>", np.stack(small), extension=".gif", duration=1000 * step / animation.fps, loop=0)
            )
        written.append(path)
    return written


def write_pathtraced(out_dir: str | Path, animation: Animation, frames: list[int] | None, *,
                     size: tuple[int, int] = (960, 540), azimuth: float = -55.0, elevation: float = 22.0,
                     samples: int = 128) -> list[Path]:  # fmt: skip
    """Write path-traced ``preview_high.png`` (the last frame) or ``preview_high_KKKK.png`` per frame."""
    import imageio.v3 as iio

    from clothsim.render.pathtrace import render_pathtraced

    written = []
    for frame in frames if frames is not None else [animation.trajectory.frame_count]:
        image = render_pathtraced(animation, frame, size=size, azimuth=azimuth, elevation=elevation, samples=samples)
        path = Path(out_dir) / ("preview_high.png" if frames is None else f"preview_high_{frame:04d}.png")
        with atomic_write(path, "wb") as stream:
            stream.write(iio.imwrite("<bytes>", image, extension=".png"))
        written.append(path)
    return written
