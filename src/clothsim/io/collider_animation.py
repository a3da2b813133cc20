"""The animation of a deforming mesh collider: a PC2 or MDD point cache, or an OBJ sequence.

Every sample lists the rest mesh's vertices in the order its file lists them. Sample k of a PC2 cache or an
OBJ sequence is at t = k / fps [s]; an MDD cache carries its own times (shifted so that its first is t = 0).
"""

from pathlib import Path

import numpy as np

from clothsim.core.errors import SceneError
from clothsim.io.mesh import read_mesh_in_file_order
from clothsim.io.pointcache import read_mdd, read_pc2


def read_collider_animation(
    animation: str, fps: float, vertex_count: int, duration: float, *, where: str
) -> tuple[np.ndarray, np.ndarray]:
    """Return ``(times (F,) [s], positions (F, vertex_count, 3) [file units])``.

    Raises:
        SceneError: a file is missing or unreadable, its vertex count is not the rest mesh's, or the animation
            ends before ``duration`` [s]; the message names the file and the counts.
    """
    if "{" in animation:
        times, positions = _obj_sequence(animation, fps, vertex_count, where)
    else:
        try:
            if Path(animation).suffix.lower() == ".mdd":
                times, positions = read_mdd(animation)
                times = np.asarray(times, dtype=np.float64) - float(times[0]) if len(times) else times
            else:
                positions = read_pc2(animation)
                times = np.arange(len(positions)) / fps
        except (OSError, ValueError) as error:
            raise SceneError(f"{where}.animation: {animation}: cannot read point cache: {error}") from None
        if positions.shape[1] != vertex_count:
            raise SceneError(f"{where}.animation: {animation} holds {positions.shape[1]} vertices per sample but the "
                             f"rest mesh has {vertex_count}")  # fmt: skip
    check_animation(times, positions, animation, duration, where=f"{where}.animation")
    return np.asarray(times, dtype=np.float64), np.asarray(positions, dtype=np.float64)


def check_animation(times: np.ndarray, positions: np.ndarray, source: str, duration: float, *, where: str) -> None:
    """Raise SceneError, naming ``where`` and ``source``, unless the samples are at least two, at increasing times,
    finite, and last the run's ``duration`` [s]."""
    if len(times) < 2 or np.any(np.diff(times) <= 0.0):
        raise SceneError(f"{where}: {source} needs at least 2 samples at increasing times")
    if times[-1] < duration * (1.0 - 1e-9):
        rate = (len(times) - 1) / times[-1]
        raise SceneError(f"{where}: {source} ends at t = {times[-1]:.4g} s but the run lasts {duration:.4g} s "
                         f"({len(times)} samples at {rate:.4g} per second)")  # fmt: skip
    if not np.isfinite(positions).all():
        raise SceneError(f"{where}: {source} holds a position that is not finite")


def _obj_sequence(pattern: str, fps: float, vertex_count: int, where: str) -> tuple[np.ndarray, np.ndarray]:
    first = 0 if Path(pattern.format(0)).is_file() else 1
    if not Path(pattern.format(first)).is_file():
        raise SceneError(f"{where}.animation: no file {pattern.format(0)} or {pattern.format(1)} starts the sequence")
    samples = []
    k = first
    while Path(pattern.format(k)).is_file():
        vertices, _ = read_mesh_in_file_order(pattern.format(k))
        if len(vertices) != vertex_count:
            raise SceneError(f"{where}.animation: {pattern.format(k)} has {len(vertices)} vertices but the rest "
                             f"mesh has {vertex_count}")  # fmt: skip
        samples.append(vertices)
        k += 1
    return np.arange(len(samples)) / fps, np.stack(samples)
