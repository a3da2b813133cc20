"""One run of a sweep, as a worker runs it: into a private folder, renamed into place when done.

The rename is what makes a run count once. A run whose folder exists is finished: a second attempt (a task
retried after its worker died, while the first still wrote) finds the folder taken and throws its copy away.
"""

import json
import os
import shutil
import time
import uuid
from pathlib import Path

import numba

from clothsim.core.errors import SceneError, SimulationError
from clothsim.io.atomic import write_json
from clothsim.io.scene import load_scene
from clothsim.run import run_scene

RECORD = "sweep.json"
"""In each run's folder: the run's id and axis values, its status and exit code, and its wall time."""


def run_one(scene: str, overrides: list[str], runs_dir: str, run_id: str, values: dict, *,
            threads: int | None = None) -> dict:  # fmt: skip
    """Run ``scene`` with ``overrides`` into ``runs_dir/run_id`` unless it is there; return its record.

    A run that diverges (exit 3) or fails (exit 2: a value the scene refuses only once built; 1: anything
    else) is recorded as such, with its error, and its folder keeps whatever it wrote. ``threads`` caps the
    numba threads of this run: a worker process per core must run one each, or their threads fight over
    the cores (two workers with two threads each on two cores ran 30 times slower here).
    """
    if threads is not None:
        numba.set_num_threads(min(threads, numba.config.NUMBA_NUM_THREADS))
    final = Path(runs_dir) / run_id
    if (final / RECORD).is_file():
        return read_record(final)
    partial = Path(runs_dir) / f".partial-{run_id}-{uuid.uuid4().hex[:8]}"
    start = time.perf_counter()
    status, code, error = "completed", 0, None
    try:
        run_scene(load_scene(scene, overrides), partial)
    except SimulationError as problem:
        status, code, error = "diverged", 3, str(problem)
    except SceneError as problem:
        status, code, error = "failed", 2, str(problem)
    except Exception as problem:  # noqa: BLE001 - a crash of one run is recorded; the sweep goes on
        status, code, error = "failed", 1, f"{type(problem).__name__}: {problem}"
    partial.mkdir(parents=True, exist_ok=True)
    record = {"run": run_id, "values": values, "status": status, "exit": code, "error": error,
              "wall_seconds": time.perf_counter() - start}  # fmt: skip
    write_json(partial / RECORD, record)
    try:
        os.rename(partial, final)
    except OSError:  # finished by another attempt first: that one counts
        shutil.rmtree(partial, ignore_errors=True)
    return read_record(final)


def read_record(folder: Path) -> dict:
    """A finished run's record, with run.json's measurements flattened as ``<type>.<field>``."""
    record = json.loads((folder / RECORD).read_text())
    report = folder / "run.json"
    readings = json.loads(report.read_text()).get("measurements", []) if report.is_file() else []
    record["measurements"] = {
        f"{reading['type']}.{name}": value
        for reading in readings
        for name, value in reading.items()
        if name != "type" and isinstance(value, (int, float, str, bool))
    }
    return record
