"""Point caches: PC2 (3ds Max, Blender's Mesh Cache) and MDD (big-endian), each with a rest-pose OBJ.

PC2 layout (little-endian): ``char[12] "POINTCACHE2\\0"``, int32 version (1), int32 point count,
float32 start frame, float32 sample rate (frames per sample), int32 sample count, then float32 x, y, z
per point per sample. MDD layout (big-endian): int32 frame count, int32 point count, float32 time
[s] per frame, then float32 x, y, z per point per frame. Positions are in metres, Z up, as simulated.
"""

from pathlib import Path

import numpy as np

from clothsim.io.atomic import atomic_write
from clothsim.io.obj import write_obj
from clothsim.sim.recording import Animation

PC2_MAGIC = b"POINTCACHE2\0"


def write_pc2(out_dir: str | Path, animation: Animation) -> list[Path]:
    """Write ``<name>.pc2`` and ``<name>_rest.obj``."""
    x = animation.trajectory.x.astype("<f4")
    path = Path(out_dir) / f"{animation.name}.pc2"
    with atomic_write(path, "wb") as stream:
        stream.write(PC2_MAGIC)
        stream.write(np.array([1, x.shape[1]], dtype="<i4").tobytes())
        stream.write(np.array([0.0, 1.0], dtype="<f4").tobytes())
        stream.write(np.array([x.shape[0]], dtype="<i4").tobytes())
        stream.write(x.tobytes())
    return [path, _rest_obj(out_dir, animation)]


def write_mdd(out_dir: str | Path, animation: Animation) -> list[Path]:
    """Write ``<name>.mdd`` and ``<name>_rest.obj``."""
    trajectory = animation.trajectory
    x = trajectory.x.astype(">f4")
    path = Path(out_dir) / f"{animation.name}.mdd"
    with atomic_write(path, "wb") as stream:
        stream.write(np.array(x.shape[:2], dtype=">i4").tobytes())
        stream.write(trajectory.t.astype(">f4").tobytes())
        stream.write(x.tobytes())
    return [path, _rest_obj(out_dir, animation)]


def read_pc2(path: str | Path) -> np.ndarray:
    """Read a PC2 file into positions, shape (samples, points, 3), float32."""
    data = Path(path).read_bytes()
    if data[:12] != PC2_MAGIC:
        raise ValueError("not a PC2 file")
    _check_size(data, 32, "its header needs")
    points, samples = int(np.frombuffer(data, "<i4", 1, 16)[0]), int(np.frombuffer(data, "<i4", 1, 28)[0])
    _check_size(data, 32 + 12 * samples * points, f"its {samples} samples of {points} points need")
    return np.frombuffer(data, "<f4", samples * points * 3, 32).reshape(samples, points, 3)


def _check_size(data: bytes, needed: int, what: str) -> None:
    """Raise ValueError unless ``data`` holds the ``needed`` bytes of ``what`` its header announces."""
    if len(data) < needed:
        raise ValueError(f"cut short: the file has {len(data)} bytes, {what} {needed}")


def read_mdd(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Read an MDD file into (times (frames,) [s], positions (frames, points, 3))."""
    data = Path(path).read_bytes()
    _check_size(data, 8, "its header needs")
    frames, points = (int(n) for n in np.frombuffer(data, ">i4", 2, 0))
    _check_size(data, 8 + 4 * frames + 12 * frames * points, f"its {frames} frames of {points} points need")
    times = np.frombuffer(data, ">f4", frames, 8)
    return times, np.frombuffer(data, ">f4", frames * points * 3, 8 + 4 * frames).reshape(frames, points, 3)


def _rest_obj(out_dir: str | Path, animation: Animation) -> Path:
    trajectory = animation.trajectory
    path = Path(out_dir) / f"{animation.name}_rest.obj"
    if not path.exists():
        write_obj(
            path, trajectory.x[0], trajectory.triangles, trajectory.uv, comment="clothsim rest pose for the point cache"
        )
    return path
