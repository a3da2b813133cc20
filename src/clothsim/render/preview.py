"""Preview pictures of a run as RGB arrays, from OpenGL or, where that is missing, matplotlib."""

import importlib.util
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


def missing_for_previews(formats: list[str]) -> str | None:
    """Why previews in ``formats`` (png, mp4, gif) cannot be drawn and written here, or None when they can."""
    needed = ["imageio", "imageio_ffmpeg"] if "mp4" in formats else ["imageio"]
    missing = [module for module in needed if not _installed(module)]
    if not _installed("moderngl") and not _installed("matplotlib"):
        missing.append("moderngl or matplotlib")
    if not missing:
        return None
    return f"{', '.join(missing)} {'is' if len(missing) == 1 else 'are'} not installed: pip install 'clothsim[render]'"


def _installed(module: str) -> bool:
    try:
        return importlib.util.find_spec(module) is not None
    except (ImportError, ValueError):  # ValueError: blocked by a None in sys.modules
        return False
