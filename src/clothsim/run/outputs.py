"""A run's files besides its frames: the export formats and previews it asks for, and reading a finished run back
(its frames, and its colliders and bodies rebuilt from the scene recorded with them) to export or draw it later."""

import tomllib
import zipfile
from pathlib import Path

from clothsim.core.errors import SceneError
from clothsim.io.images import write_gif, write_mp4, write_png
from clothsim.io.trajectory import read_trajectory
from clothsim.io.writers import missing_library
from clothsim.render.preview import missing_for_previews, render_frames
from clothsim.run.simulation import bodies_from_scene, colliders_from_scene
from clothsim.sim.recording import Animation, shapes_of

PREVIEW_FORMATS = ("png", "mp4", "gif")


def load_animation(run_dir: str | Path) -> Animation:
    """Read ``run_dir/trajectory.npz`` and rebuild the colliders and bodies from the scene recorded in it.

    Raises:
        SceneError: The folder holds no readable trajectory, or its scene no longer builds (e.g. a
            mesh file has moved).
    """
    from clothsim.io.scene import validate_scene

    path = Path(run_dir) / "trajectory.npz"
    try:
        trajectory = read_trajectory(path)
    except FileNotFoundError:
        raise SceneError(f"{path}: no such file: give the folder of a finished run") from None
    except (OSError, KeyError, ValueError, EOFError, zipfile.BadZipFile) as error:
        raise SceneError(f"{path}: not a clothsim trajectory: {error}") from None
    scene = validate_scene(tomllib.loads(trajectory.scene), label=f"{path} (its scene)")
    shapes = shapes_of(colliders_from_scene(scene), [c.type for c in scene.colliders], bodies_from_scene(scene),
                       [b.type for b in scene.bodies], times=trajectory.t)  # fmt: skip
    return Animation(name=scene.name, trajectory=trajectory, fps=scene.output.fps, colliders=shapes)


def writable_formats(formats: list[str]) -> tuple[list[str], list[str]]:
    """The formats to write, and a warning for previews that cannot be drawn here (they are skipped).

    Raises:
        SceneError: An export format's library is missing; raised before anything is simulated.
    """
    for name in formats:
        problem = missing_library(name)
        if problem is not None:
            raise SceneError(f"output.formats: {name!r} cannot be written: {problem} (or leave {name!r} out)")
    previews = [name for name in formats if name in PREVIEW_FORMATS]
    problem = missing_for_previews(previews) if previews else None
    if problem is None:
        return list(formats), []
    kept = [name for name in formats if name not in previews]
    return kept, [f"no preview ({', '.join(previews)}): {problem}"]


PREVIEW_FORMATS = ("png", "mp4", "gif")


def write_previews(
    out_dir: str | Path,
    animation: Animation,
    formats: list[str],
    *,
    size: tuple[int, int] = (960, 540),
    frames: list[int] | None = None,
    azimuth: float = -55.0,
    elevation: float = 22.0,
) -> list[Path]:
    """Write ``preview.png`` (the last frame, or ``preview_KKKK.png`` for each of ``frames``),
    ``preview.mp4`` and ``preview.gif`` (every frame), as ``formats`` asks."""
    out = Path(out_dir)
    wanted = [name for name in PREVIEW_FORMATS if name in formats]
    if not wanted:
        return []
    count = animation.trajectory.frame_count
    video = "mp4" in wanted or "gif" in wanted
    stills = frames if frames is not None else [count]
    drawn = list(range(count + 1)) if video else stills
    images = dict(zip(drawn, render_frames(animation, drawn, size=size, azimuth=azimuth, elevation=elevation)))
    written = []
    if "png" in wanted:
        for frame in stills:
            name = "preview.png" if frames is None else f"preview_{frame:04d}.png"
            written.append(write_png(out / name, images[frame]))
    sequence = [images[frame] for frame in range(count + 1)] if video else []
    if "mp4" in wanted:
        written.append(write_mp4(out / "preview.mp4", sequence, animation.fps))
    if "gif" in wanted:
        written.append(write_gif(out / "preview.gif", sequence, animation.fps))
    return written


def write_pathtraced(
    out_dir: str | Path,
    animation: Animation,
    frames: list[int] | None,
    *,
    size: tuple[int, int] = (960, 540),
    azimuth: float = -55.0,
    elevation: float = 22.0,
    samples: int = 128,
) -> list[Path]:
    """Write path-traced ``preview_high.png`` (the last frame) or ``preview_high_KKKK.png`` per frame."""
    from clothsim.render.pathtrace import render_pathtraced

    written = []
    for frame in frames if frames is not None else [animation.trajectory.frame_count]:
        image = render_pathtraced(animation, frame, size=size, azimuth=azimuth, elevation=elevation, samples=samples)
        name = "preview_high.png" if frames is None else f"preview_high_{frame:04d}.png"
        written.append(write_png(Path(out_dir) / name, image))
    return written
