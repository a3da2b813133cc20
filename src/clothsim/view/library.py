"""The runs a viewer may show: run folders and sweep folders, read once (``run.load_animation``), served as JSON and
float32 arrays. Nothing here writes a file."""

import csv
import json
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from clothsim.core.errors import SceneError
from clothsim.run import load_animation
from clothsim.sim.recording import Animation

SAFE_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]*")
"""A run id or a file name the page may ask for: no separators, no leading dot."""


@dataclass
class Run:
    """One run folder, read: its animation, its run.json (None when it has none) and its id in the page."""

    id: str
    folder: Path
    animation: Animation
    report: dict | None
    _x: np.ndarray | None = field(default=None, repr=False)

    def positions(self) -> memoryview:
        """The cloth's positions at every state [m], float32 little-endian, (frames + 1, N, 3) row-major."""
        if self._x is None:
            self._x = np.ascontiguousarray(self.animation.trajectory.x, dtype="<f4")
        return memoryview(self._x).cast("B")

    def array(self, name: str) -> memoryview | None:
        """``positions``, ``rest`` (x_rest, float32), ``triangles`` (uint32) or ``shape<K>`` (deforming collider K's
        vertices in its frame at every state, float32, (frames + 1, V, 3)) as bytes; None for another name."""
        trajectory = self.animation.trajectory
        if name == "positions":
            return self.positions()
        shapes = self.animation.colliders
        if name.startswith("shape") and name[5:].isdigit() and int(name[5:]) < len(shapes):
            frames = shapes[int(name[5:])].frames
            return None if frames is None else memoryview(np.ascontiguousarray(frames, dtype="<f4")).cast("B")
        if name == "rest":
            return memoryview(np.ascontiguousarray(trajectory.x_rest, dtype="<f4")).cast("B")
        if name == "triangles":
            return memoryview(np.ascontiguousarray(trajectory.triangles, dtype="<u4")).cast("B")
        return None

    def meta(self) -> dict:
        """What the page needs besides the arrays: counts, times, the shapes and their poses, run.json's numbers."""
        animation, trajectory = self.animation, self.animation.trajectory
        shapes = []
        for shape, static in zip(animation.colliders, animation.is_static):
            x, q = animation.shape_x(shape), animation.shape_q(shape)
            shapes.append({
                "name": shape.name, "body": shape.body, "static": static, "deforming": animation.is_deforming(shape),
                "vertices": np.round(shape.vertices, 6).ravel().tolist(), "triangles": shape.triangles.ravel().tolist(),
                "x": (x[:1] if static else x).tolist(), "q": (q[:1] if static else q).tolist(),
            })  # fmt: skip
        report = self.report or {}
        return {
            "id": self.id,
            "name": animation.name,
            "folder": str(self.folder),
            "fps": animation.fps,
            "frameCount": int(trajectory.x.shape[0]),
            "vertexCount": int(trajectory.x.shape[1]),
            "triangleCount": int(trajectory.triangles.shape[0]),
            "t": trajectory.t.tolist(),
            "shapes": shapes,
            "perFrame": report.get("per_frame"),
            "summary": {key: report.get(key) for key in ("status", "solver", "steps_per_second", "collision_share",
                                                         "simulated_seconds_per_wall_second", "error")},
            "files": sorted(p.name for p in self.folder.iterdir() if p.is_file() and SAFE_NAME.fullmatch(p.name)),
        }  # fmt: skip

    def file(self, name: str) -> Path | None:
        """The run folder's file ``name``, or None when that names nothing inside the folder."""
        return inside(self.folder, name)


def inside(folder: Path, name: str) -> Path | None:
    """``folder / name`` when it is a plain file whose real path lies in ``folder``; None otherwise
    (separators, ``..``, absolute names and symbolic links out of the folder)."""
    if not SAFE_NAME.fullmatch(name):
        return None
    path = (folder / name).resolve()
    return path if path.parent == folder.resolve() and path.is_file() else None


def read_run(folder: Path, run_id: str) -> Run:
    """Read the run in ``folder``.

    Raises:
        SceneError: The folder is not a run, or its trajectory.npz or run.json is damaged.
    """
    animation = load_animation(folder)
    trajectory = animation.trajectory
    frames, count = trajectory.x.shape[0], trajectory.x.shape[1]
    if trajectory.x.ndim != 3 or trajectory.t.shape != (frames,) or trajectory.triangles.max(initial=0) >= count:
        raise SceneError(f"{folder / 'trajectory.npz'}: damaged: positions, times and triangles do not agree")
    report = None
    if (folder / "run.json").is_file():
        try:
            report = json.loads((folder / "run.json").read_text())
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
            raise SceneError(f"{folder / 'run.json'}: damaged: {error}") from None
    return Run(id=run_id, folder=folder.resolve(), animation=animation, report=report)


@dataclass
class Sweep:
    """A sweep folder: ``runs.csv`` (one row per run, its ``run`` column naming ``runs/<run>/``), read lazily."""

    id: str
    folder: Path
    columns: list[str]
    rows: list[dict]
    _runs: dict[str, Run] = field(default_factory=dict, repr=False)

    def run(self, name: str) -> Run | None:
        """The sweep's run ``name`` (read on first use); None when the manifest does not list it."""
        if name not in self._runs:
            path = self.folder / "runs" / name
            listed = any(row["run"] == name for row in self.rows)
            if not listed or not path.is_dir() or path.resolve().parent != (self.folder / "runs").resolve():
                return None
            self._runs[name] = read_run(path, f"{self.id}:{name}")
        return self._runs[name]

    def table(self) -> dict:
        return {"id": self.id, "folder": str(self.folder), "columns": self.columns, "rows": self.rows}


def read_sweep(folder: Path, sweep_id: str) -> Sweep:
    """Read ``folder/runs.csv``.

    Raises:
        SceneError: The manifest is unreadable, has no ``run`` column, or names a run unsafely.
    """
    path = folder / "runs.csv"
    try:
        with path.open(newline="") as stream:
            reader = csv.DictReader(stream)
            rows = list(reader)
            columns = list(reader.fieldnames or [])
    except (OSError, UnicodeDecodeError, csv.Error) as error:
        raise SceneError(f"{path}: cannot read the manifest: {error}") from None
    if "run" not in columns:
        raise SceneError(f"{path}: no 'run' column: not a clothsim sweep manifest")
    for line, row in enumerate(rows, start=2):
        if not SAFE_NAME.fullmatch(row["run"] or ""):
            raise SceneError(f"{path}:{line}: run {row['run']!r} is not a folder name")
    return Sweep(id=sweep_id, folder=folder.resolve(), columns=columns, rows=rows)


class Library:
    """The folders given to ``clothsim view``, each a run or a sweep, all read before the server starts.

    Raises:
        SceneError: A folder is missing, or is neither a run (trajectory.npz) nor a sweep (runs.csv and runs/).
    """

    def __init__(self, folders: list[Path]) -> None:
        self.runs: dict[str, Run] = {}
        self.sweeps: dict[str, Sweep] = {}
        for index, folder in enumerate(map(Path, folders)):
            if (folder / "trajectory.npz").is_file():
                self.runs[str(index)] = read_run(folder, str(index))
            elif (folder / "runs.csv").is_file() and (folder / "runs").is_dir():
                self.sweeps[str(index)] = read_sweep(folder, str(index))
            elif not folder.is_dir():
                raise SceneError(f"{folder}: no such folder")
            else:
                raise SceneError(f"{folder}: not a run (no trajectory.npz) nor a sweep (no runs.csv and runs/)")

    def run(self, run_id: str) -> Run | None:
        """The run ``run_id``: ``K`` for the K-th folder, ``K:NAME`` for run NAME of the sweep in the K-th."""
        sweep_id, colon, name = run_id.partition(":")
        if not colon:
            return self.runs.get(run_id)
        sweep = self.sweeps.get(sweep_id)
        return sweep.run(name) if sweep is not None else None

    def index(self) -> dict:
        return {
            "runs": [{"id": run.id, "name": run.animation.name, "folder": str(run.folder)}
                     for run in self.runs.values()],  # fmt: skip
            "sweeps": [sweep.table() for sweep in self.sweeps.values()],
        }
