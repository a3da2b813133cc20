"""A sweep on Dask's distributed scheduler: a LocalCluster of processes by default, or a scheduler by address.

The only module that imports dask. The folder is the sweep's state: ``runs/<id>/`` appears (by a rename) only
when run ``id`` is finished, so running the same command again skips what finished, a worker that dies has its
runs retried elsewhere by the scheduler, and no run is written twice. ``runs.csv`` is rewritten after every run.
"""

import contextlib
import json
import logging
import os
import shutil
import signal
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numba
import numpy as np

from clothsim.core.errors import Interrupted, SceneError
from clothsim.core.optional import require
from clothsim.io.atomic import write_json
from clothsim.io.trajectory import read_trajectory
from clothsim.render.preview import missing_for_previews
from clothsim.run import build_simulation
from clothsim.sweep.dataset import write_dataset
from clothsim.sweep.fit import FitPlan, run_fit, write_fit_figure
from clothsim.sweep.manifest import manifest_rows, write_manifest
from clothsim.sweep.plan import SweepPlan
from clothsim.sweep.worker import RECORD, read_record, run_one

ALLOWED_FAILURES = 3
"""How many workers may die while running one run before the scheduler gives up on it."""
QUIET_WORKERS = {"distributed.scheduler.allowed-failures": ALLOWED_FAILURES,
                 "distributed.worker.profile.enabled": False}
"""Dask settings for the cluster a sweep starts. The statistical profiler, which samples the task thread's Python
stack every 10 ms, made the frame loop of each run 1.5 times slower (benchmarks/NOTES.md, section 15)."""


@dataclass(frozen=True)
class SweepResult:
    """What a sweep command did: runs in the plan, run now, found finished, and the status counts."""

    planned: int
    ran: int
    skipped: int
    statuses: dict[str, int]
    dataset_runs: int


def run_sweep(plan: SweepPlan, out: str | Path, *, scheduler: str | None = None, workers: int | None = None,
              progress: bool = False, log: Callable[[str], None] = lambda line: None) -> SweepResult:  # fmt: skip
    """Run every run of ``plan`` not yet finished in ``out``, then write runs.csv and dataset.zarr.

    Raises:
        SceneError: ``out`` holds another sweep, or the scheduler cannot be reached.
    """
    out = Path(out)
    runs_dir = out / "runs"
    runs_dir.mkdir(parents=True, exist_ok=True)
    _claim(out, plan)
    _remove_partials(runs_dir)  # left by a worker killed mid-run in an earlier sweep
    keys = [axis.key for axis in plan.axes]
    records = {run.id: read_record(runs_dir / run.id) for run in plan.runs if (runs_dir / run.id / RECORD).is_file()}
    todo = [run for run in plan.runs if run.id not in records]
    skipped = len(records)
    if skipped:
        log(f"{skipped} of {len(plan.runs)} runs already finished in {runs_dir}: skipped")
    if todo:
        _run_all(plan, todo, runs_dir, records, keys, out, scheduler=scheduler, workers=workers, progress=progress)
        _remove_partials(runs_dir)  # and in this one: its run went to another worker and is finished
    write_manifest(out / "runs.csv", list(records.values()), keys)
    _, rows = manifest_rows(list(records.values()), keys)
    held = write_dataset(out / "dataset.zarr", runs_dir, rows, keys, plan.scene)
    statuses: dict[str, int] = {}
    for record in records.values():
        statuses[record["status"]] = statuses.get(record["status"], 0) + 1
    return SweepResult(planned=len(plan.runs), ran=len(todo), skipped=skipped, statuses=statuses, dataset_runs=held)


def _remove_partials(runs_dir: Path) -> None:
    for stale in runs_dir.glob(".partial-*"):
        shutil.rmtree(stale, ignore_errors=True)


def _run_all(plan, todo, runs_dir, records, keys, out, *, scheduler, workers, progress) -> None:
    from distributed import as_completed

    with _client(scheduler, workers) as client:
        bar = _progress_bar(len(plan.runs), len(records), progress)
        futures = []
        try:
            futures = [_submit(client, plan.scene, plan.overrides(run), runs_dir, run.id, dict(zip(keys, run.values)))
                       for run in todo]  # fmt: skip
            for future in as_completed(futures):
                record = future.result()
                records[record["run"]] = record
                write_manifest(out / "runs.csv", list(records.values()), keys)
                if bar is not None:
                    bar.update(1)
        except KeyboardInterrupt:
            client.cancel(futures)
            done = len(records)
            raise Interrupted(f"interrupted with {done} of {len(plan.runs)} runs finished (runs.csv lists them); "
                              "the same command again runs the rest", signal.SIGINT) from None  # fmt: skip
        finally:
            if bar is not None:
                bar.close()


def _submit(client, scene: str, overrides: list[str], runs_dir: Path, run_id: str, values: dict):
    """Run ``run_one`` on a worker with one numba thread per worker thread (see ``run_one``)."""
    return client.submit(run_one, scene, overrides, str(runs_dir), run_id, values, threads=1, pure=False,
                         key=f"clothsim-run-{run_id}-{time.time_ns()}")  # fmt: skip


@contextlib.contextmanager
def _client(scheduler: str | None, workers: int | None):
    """A Dask client: of a new LocalCluster (one process per worker), or of ``scheduler``."""
    require("distributed", "sweep")
    import dask
    from distributed import Client, LocalCluster

    with dask.config.set(QUIET_WORKERS):
        cluster = None
        if scheduler is None:
            with _ignoring_interrupts():  # Ctrl-C reaches the whole process group: only this process handles it
                cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                                       dashboard_address=None, silence_logs=logging.CRITICAL)  # fmt: skip
        try:
            client = Client(cluster if cluster is not None else scheduler, timeout="30s")
        except OSError as error:
            if cluster is not None:
                cluster.close()
            raise SceneError(f"--scheduler {scheduler}: cannot reach it: {error}") from None
        try:
            yield client
        finally:
            client.close()
            if cluster is not None:
                cluster.close()


@contextlib.contextmanager
def _ignoring_interrupts():
    """Ignore SIGINT while worker processes are started: they inherit it, and Python then never turns it into
    KeyboardInterrupt there. The sweep's own process stops them, after recording what finished."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


def fit_on_dask(plan: FitPlan, out: str | Path, *, scheduler: str | None = None, workers: int | None = None,
                log: Callable[[str], None] = lambda line: None) -> dict:  # fmt: skip
    """Run ``plan``'s fit, each batch of evaluations in parallel on Dask, into ``out/evaluations/<id>/``."""
    out = Path(out)
    runs_dir = out / "evaluations"
    runs_dir.mkdir(parents=True, exist_ok=True)
    with _client(scheduler, workers) as client:

        def evaluate(batch):
            futures = [_submit(client, plan.scene, overrides, runs_dir, run_id, {}) for run_id, overrides in batch]
            return [(record, *_last_frame(runs_dir / record["run"])) for record in client.gather(futures)]

        report = run_fit(plan, evaluate, out, log)
    best_x, _ = _last_frame(runs_dir / report["best"]["run"])
    if missing_for_previews(["png"]) is None:
        write_fit_figure(out / "fit.png", report, plan, best_x)
    else:
        log("warning: no fit.png: matplotlib is not installed: pip install 'clothsim[render]'")
    return report


def _last_frame(folder: Path):
    path = folder / "trajectory.npz"
    if not path.is_file():
        return None, None
    trajectory = read_trajectory(path)
    return trajectory.x[-1].astype(np.float64), trajectory.triangles


def _claim(out: Path, plan: SweepPlan) -> None:
    """Write ``out/sweep.json`` (the plan), or check that the one there is this plan: a folder holds one sweep."""
    described = {
        "scene": plan.scene,
        "set": list(plan.fixed),
        "axes": [axis.key for axis in plan.axes],
        "runs": {run.id: list(run.values) for run in plan.runs},
    }
    path = out / "sweep.json"
    if path.is_file():
        previous = json.loads(path.read_text())
        if previous != json.loads(json.dumps(described)):
            raise SceneError(f"{path}: {out} holds another sweep (scene, set, axes or values differ); use a new --out")
        return
    write_json(path, described)


def _progress_bar(total: int, done: int, enabled: bool):
    if not enabled:
        return None
    from tqdm import tqdm

    return tqdm(total=total, initial=done, unit="run", desc="sweep", dynamic_ncols=True)


def estimate(plan: SweepPlan, *, workers: int) -> str:
    """A line for ``--dry-run``: the run count, the particle-steps, and a time measured on the first run's
    own step here at one thread, as a worker runs it (its kernels compiled first, not counted)."""
    particle_steps = 0
    for run in plan.runs:
        sim = build_simulation(plan.scene_of(run))
        particle_steps += sim.model.particle_count * sim.substeps.last * sim.frame_count
    sim = build_simulation(plan.scene_of(plan.runs[0]))
    scratch, dt = sim.state.copy(), sim.frame_dt / sim.substeps.last
    sim.solver.step(sim.model, sim.state, scratch, dt)  # compile or load the kernels
    threads = numba.get_num_threads()
    numba.set_num_threads(1)  # as a worker runs it
    start, steps = time.perf_counter(), 0
    while time.perf_counter() - start < 0.5 or steps < 3:
        sim.solver.step(sim.model, sim.state, scratch, dt)
        steps += 1
    per_particle_step = (time.perf_counter() - start) / (steps * sim.model.particle_count)
    numba.set_num_threads(threads)
    seconds = particle_steps * per_particle_step
    return (f"{len(plan.runs)} runs, {particle_steps:.3g} particle-steps (at the first frames' steps per frame): "
            f"about {_duration(seconds)} of one core, {_duration(seconds / workers)} on {workers} workers "
            f"({per_particle_step * 1e9:.0f} ns per particle-step, measured on run {plan.runs[0].id}; "
            "each worker also starts in a few seconds)")  # fmt: skip


def _duration(seconds: float) -> str:
    if seconds < 120:
        return f"{seconds:.2g} s"
    return f"{seconds / 60:.3g} min" if seconds < 7200 else f"{seconds / 3600:.3g} h"
