"""Preview pictures of a run as RGB arrays, from OpenGL or, where that is missing, matplotlib."""

import warnings
from collections.abc import Iterator

import numpy as np

from clothsim.sim.recording import Animation


def _renderer(animation: Animation, size: tuple[int, int], azimuth: float, elevation: float):
    """The OpenGL renderer, or the matplotlib one (with a warning) where EGL/moderngl is missing."""
    try:
        from clothsim.render.gl import Renderer

        return Renderer(animation, size, azimuth=azimuth, elevation=elevation)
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
