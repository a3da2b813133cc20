"""dataset.zarr: the frames of a sweep's completed runs in one Zarr v3 array, readable without clothsim.

    x          (runs, frames + 1, N, 3) float32 positions [m], one chunk per run
    t          (frames + 1,) float64 times [s]
    triangles  (T, 3) int32
    run        (runs,) int64: the run ids (runs/<id>/), in the order of x
    <key>      (runs,) float64 for every numeric axis, named by its key (e.g. "material.bend")
Dimensions are named (run, state, vertex, xyz, triangle, corner), so ``xarray.open_zarr`` reads it too.
Attributes: ``axes`` (the keys), ``scene``, ``manifest`` (runs.csv's rows of these runs) and ``skipped`` (runs
left out: not completed, or another topology or frame count than the first completed run).
"""

import shutil
from pathlib import Path

import numpy as np

from clothsim.core.optional import require
from clothsim.io.trajectory import read_trajectory


def write_dataset(path: Path, runs_dir: Path, rows: list[dict], keys: list[str], scene: str) -> int:
    """Write ``path`` (a Zarr v3 group) from the completed runs among ``rows``; return how many it holds.

    It is written beside ``path`` and renamed into place, so a reader never sees half of it.
    """
    zarr = require("zarr", "sweep")
    kept, skipped, first = [], [], None
    for row in rows:
        if row["status"] != "completed":
            skipped.append(row["run"])
            continue
        trajectory = read_trajectory(runs_dir / row["run"] / "trajectory.npz")
        if first is None:
            first = trajectory
        if trajectory.x.shape != first.x.shape or not np.array_equal(trajectory.triangles, first.triangles):
            skipped.append(row["run"])
            continue
        kept.append((row, trajectory))
    if first is None:
        return 0
    partial = path.with_name(f".{path.name}.partial")
    shutil.rmtree(partial, ignore_errors=True)
    group = zarr.open_group(str(partial), mode="w", zarr_format=3)
    frames, count = first.x.shape[:2]
    x = group.create_array("x", shape=(len(kept), frames, count, 3), chunks=(1, frames, count, 3), dtype="float32",
                           dimension_names=("run", "state", "vertex", "xyz"))  # fmt: skip
    for k, (_, trajectory) in enumerate(kept):
        x[k] = trajectory.x
    group.create_array("t", data=first.t.astype(np.float64), dimension_names=("state",))
    group.create_array("triangles", data=first.triangles.astype(np.int32), dimension_names=("triangle", "corner"))
    runs = np.array([int(row["run"]) for row, _ in kept], dtype=np.int64)
    group.create_array("run", data=runs, dimension_names=("run",))
    for key in keys:
        values = [row[key] for row, _ in kept]
        if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
            group.create_array(key, data=np.array(values, dtype=np.float64), dimension_names=("run",))
    group.attrs.update({"axes": keys, "scene": scene, "manifest": [row for row, _ in kept], "skipped": skipped})
    shutil.rmtree(path, ignore_errors=True)
    partial.rename(path)
    return len(kept)
