"""Files written whole or not at all, and the PC2 point cache (Blender's Mesh Cache reads it; so does clothsim)."""

import os
import tempfile
from pathlib import Path

import numpy as np


def atomic_write(path: Path, data: bytes) -> None:
    """Write a file whole or not at all: a temporary name in the same folder, then a rename."""
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.")
    try:
        with os.fdopen(handle, "wb") as stream:
            stream.write(data)
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def write_pc2(path: Path, x: np.ndarray) -> None:
    """Samples x (F, V, 3) as PC2: "POINTCACHE2\\0", version 1, V points, start frame 0, one frame per sample, F
    samples, then float32 x, y, z per point per sample, little-endian."""
    header = b"POINTCACHE2\0" + np.array([1, x.shape[1]], "<i4").tobytes() + np.array([0.0, 1.0], "<f4").tobytes()
    atomic_write(path, header + np.array([x.shape[0]], "<i4").tobytes() + np.ascontiguousarray(x, "<f4").tobytes())
