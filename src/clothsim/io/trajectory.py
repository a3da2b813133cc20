"""trajectory.npz: the positions of every frame, the format tests, metrics and other tools read."""

import zipfile
from pathlib import Path

import numpy as np

from clothsim.io.atomic import atomic_write
from clothsim.sim.recording import Trajectory


def write_trajectory(path: str | Path, trajectory: Trajectory) -> Path:
    """Write ``trajectory`` to ``path`` (npz) atomically and return the path."""
    stitched = {} if trajectory.vertex_class is None else {"vertex_class": trajectory.vertex_class.astype(np.int32)}
    write_npz(
        path,
        x=trajectory.x.astype(np.float32),
        t=trajectory.t.astype(np.float64),
        triangles=trajectory.triangles.astype(np.int32),
        x_rest=trajectory.x_rest,
        uv=trajectory.uv,
        scene=np.array(trajectory.scene),
        colliders_x=trajectory.colliders_x.astype(np.float64),
        colliders_q=trajectory.colliders_q.astype(np.float64),
        bodies_x=trajectory.bodies_x.astype(np.float64),
        bodies_q=trajectory.bodies_q.astype(np.float64),
        **stitched,
    )
    return Path(path)


def write_npz(path: str | Path, **arrays: np.ndarray) -> None:
    """Write a compressed ``.npz`` that ``np.load`` reads, atomically and byte for byte reproducibly.

    ``np.savez_compressed`` stamps each member with the current time; here every member gets the same
    fixed date, so the same arrays always give the same file.
    """
    with atomic_write(path, "wb") as stream, zipfile.ZipFile(stream, "w", zipfile.ZIP_DEFLATED) as archive:
        for name, array in arrays.items():
            member = zipfile.ZipInfo(f"{name}.npy", date_time=(1980, 1, 1, 0, 0, 0))
            member.compress_type = zipfile.ZIP_DEFLATED
            with archive.open(member, "w", force_zip64=True) as entry:
                np.lib.format.write_array(entry, np.asanyarray(array), allow_pickle=False)


def read_trajectory(path: str | Path) -> Trajectory:
    """Read a trajectory.npz written by ``write_trajectory``."""
    with np.load(path, allow_pickle=False) as data:
        frames = len(data["t"])
        # files from before rigid bodies have none
        bodies_x = data["bodies_x"] if "bodies_x" in data else np.zeros((frames, 0, 3))
        bodies_q = data["bodies_q"] if "bodies_q" in data else np.zeros((frames, 0, 4))
        return Trajectory(
            x=data["x"], t=data["t"], triangles=data["triangles"], x_rest=data["x_rest"],
            uv=data["uv"], scene=str(data["scene"]), colliders_x=data["colliders_x"], colliders_q=data["colliders_q"],
            bodies_x=bodies_x, bodies_q=bodies_q, vertex_class=data["vertex_class"] if "vertex_class" in data else None,
        )  # fmt: skip
