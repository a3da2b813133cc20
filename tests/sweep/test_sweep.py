"""Sweeps on real Dask clusters: a LocalCluster of processes, and a `dask scheduler` with two `dask worker`
processes on 127.0.0.1, one of them killed mid-sweep. Every run must complete exactly once, a restarted sweep
must recompute nothing that finished, and dataset.zarr must hold each run's trajectory.npz."""

import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import xarray

from clothsim.core.errors import SceneError
from clothsim.sweep.plan import plan_from_dict, read_plan
from clothsim.sweep.runner import run_sweep
from clothsim.sweep.worker import read_record, run_one
from clothsim.view.library import Library

SMALL = {"cloth.resolution": [8, 8], "output.frames": 4, "output.formats": ["npz"]}
DASK = Path(sys.executable).parent / "dask"


def manifest(out: Path) -> list[dict]:
    with (out / "runs.csv").open(newline="") as stream:
        return list(csv.DictReader(stream))


def trajectory(folder: Path) -> np.ndarray:
    with np.load(folder / "trajectory.npz") as data:
        return data["x"]


def test_a_local_sweep_records_every_run_and_its_status(tmp_path):
    import zarr

    plan = plan_from_dict({"scene": "sphere", "set": SMALL, "axes": [
        {"key": "material.springs.structural", "values": [100.0, 200.0]},
        {"key": "cloth.pin", "values": [[], ["i:9999"]]},  # the second: a pin the built cloth does not have
    ]})  # fmt: skip
    result = run_sweep(plan, tmp_path, workers=2)
    assert (result.planned, result.ran, result.skipped) == (4, 4, 0)
    assert result.statuses == {"completed": 2, "failed": 2}
    rows = manifest(tmp_path)
    assert list(rows[0])[:6] == ["run", "material.springs.structural", "cloth.pin", "status", "exit", "wall_seconds"]
    assert [(row["run"], row["status"], row["exit"]) for row in rows] == [
        ("0000", "completed", "0"), ("0001", "failed", "2"), ("0002", "completed", "0"), ("0003", "failed", "2")]
    assert "i:9999" in read_record(tmp_path / "runs" / "0001")["error"]
    dataset = zarr.open_group(str(tmp_path / "dataset.zarr"), mode="r")
    assert list(dataset["run"][:]) == [0, 2]
    assert list(dataset["material.springs.structural"][:]) == [100.0, 200.0]
    for k, run in enumerate(("0000", "0002")):
        assert np.array_equal(dataset["x"][k], trajectory(tmp_path / "runs" / run))
    assert dataset["x"].chunks == (1, 5, 64, 3)
    assert dataset.attrs["skipped"] == ["0001", "0003"]
    opened = xarray.open_zarr(tmp_path / "dataset.zarr", consolidated=False)  # without clothsim, by its names
    assert opened["x"].dims == ("run", "state", "vertex", "xyz")
    assert np.array_equal(opened["x"].sel(run=2).values, trajectory(tmp_path / "runs" / "0002"))
    viewed = Library([tmp_path])  # the viewer opens the sweep as a table, and its runs from it
    assert [row["run"] for row in viewed.index()["sweeps"][0]["rows"]] == ["0000", "0001", "0002", "0003"]
    assert viewed.run("0:0002").meta()["frameCount"] == 5
    # the same command again computes nothing
    stamps = {p.name: p.stat().st_mtime_ns for p in (tmp_path / "runs").iterdir()}
    again = run_sweep(plan, tmp_path, workers=2)
    assert (again.ran, again.skipped) == (0, 4)
    assert {p.name: p.stat().st_mtime_ns for p in (tmp_path / "runs").iterdir()} == stamps


def test_a_diverged_run_is_recorded_and_measurements_are_flattened(tmp_path):
    diverging = ["cloth.resolution=[8, 8]", "output.frames=3", 'output.formats=["npz"]', 'solver.name="relaxation"',
                 "solver.small_amount=0.5", "cloth.self_collision=false"]  # fmt: skip
    record = run_one("sphere", diverging, str(tmp_path), "0000", {"solver.small_amount": 0.5})
    assert (record["status"], record["exit"]) == ("diverged", 3) and "diverged" in record["error"]
    assert json.loads((tmp_path / "0000" / "run.json").read_text())["status"] == "diverged"
    strip = ['cloth.resolution=[12, 3]', "output.frames=2", 'output.formats=["npz"]']
    record = run_one("cantilever", strip, str(tmp_path), "0001", {})
    assert record["status"] == "completed"
    assert record["measurements"]["cantilever.bending_length"] > 0


def test_another_sweep_in_the_folder_is_refused(tmp_path):
    axis = {"key": "material.springs.structural", "values": [100.0]}
    run_sweep(plan_from_dict({"scene": "sphere", "set": SMALL, "axes": [axis]}), tmp_path, workers=1)
    other = plan_from_dict({"scene": "sphere", "set": SMALL, "axes": [{**axis, "values": [300.0]}]})
    with pytest.raises(SceneError, match="holds another sweep"):
        run_sweep(other, tmp_path, workers=1)


def write_plan(folder: Path, count: int, frames: int) -> Path:
    values = ", ".join(f"{100.0 + 10 * k}" for k in range(count))
    path = folder / "sweep.toml"
    path.write_text(f'scene = "sphere"\n[set]\n"cloth.resolution" = [12, 12]\n"output.frames" = {frames}\n'
                    f'"output.formats" = ["npz"]\n[[axes]]\nkey = "material.springs.structural"\nvalues = [{values}]\n')
    return path


def wait_for(condition, timeout: float, what: str) -> None:
    end = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > end:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(0.1)


def finished(out: Path) -> list[str]:
    runs = out / "runs"
    return sorted(p.name for p in runs.iterdir() if (p / "sweep.json").is_file()) if runs.is_dir() else []


def test_an_interrupted_sweep_restarts_without_recomputing(tmp_path):
    plan = write_plan(tmp_path, 8, 30)
    out = tmp_path / "out"
    command = [sys.executable, "-m", "clothsim", "sweep", str(plan), "--out", str(out), "--workers", "1", "--quiet"]
    first = subprocess.Popen(command, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        wait_for(lambda: len(finished(out)) >= 2, 240, "two finished runs")
    finally:
        os.killpg(first.pid, signal.SIGKILL)  # the command, its cluster and its workers, at once
        first.wait()
    done = {name: (out / "runs" / name / "trajectory.npz").stat().st_mtime_ns for name in finished(out)}
    assert 2 <= len(done) < 8
    result = run_sweep(read_plan(plan), out, workers=1)
    assert (result.skipped, result.ran) == (len(done), 8 - len(done))
    assert {name: (out / "runs" / name / "trajectory.npz").stat().st_mtime_ns for name in done} == done
    assert [row["status"] for row in manifest(out)] == ["completed"] * 8
    assert not list((out / "runs").glob(".partial-*"))


def test_a_worker_killed_mid_sweep_loses_no_run_and_repeats_none(tmp_path):
    plan = write_plan(tmp_path, 8, 40)
    address_file = tmp_path / "scheduler.json"
    processes = [subprocess.Popen([str(DASK), "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                                   "--scheduler-file", str(address_file)], stderr=subprocess.DEVNULL)]  # fmt: skip
    try:
        wait_for(address_file.is_file, 60, "the scheduler")
        address = json.loads(address_file.read_text())["address"]
        env = {**os.environ, "NUMBA_NUM_THREADS": "1"}
        for _ in range(2):
            processes.append(subprocess.Popen([str(DASK), "worker", address, "--nthreads", "1", "--no-nanny",
                                               "--host", "127.0.0.1", "--no-dashboard"], env=env,
                                              stderr=subprocess.DEVNULL))  # fmt: skip
        out = tmp_path / "out"
        command = [sys.executable, "-m", "clothsim", "sweep", str(plan), "--out", str(out), "--scheduler", address,
                   "--quiet"]  # fmt: skip
        sweep = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        wait_for(lambda: len(finished(out)) >= 1 or sweep.poll() is not None, 240, "a finished run")
        processes[1].kill()  # a worker dies, most likely in the middle of its next run
        stdout, stderr = sweep.communicate(timeout=600)
        assert sweep.returncode == 0, stderr
        assert "8 runs (8 now, 0 before): 8 completed" in stdout
        rows = manifest(out)
        assert sorted(row["run"] for row in rows) == [f"{k:04d}" for k in range(8)]
        assert all(row["status"] == "completed" for row in rows)
        assert sorted(p.name for p in (out / "runs").iterdir()) == [f"{k:04d}" for k in range(8)]  # no partial left
        for k in range(8):  # each folder holds its own run, whole
            with np.load(out / "runs" / f"{k:04d}" / "trajectory.npz") as data:
                assert data["x"].shape == (41, 144, 3) and np.isfinite(data["x"]).all()
                assert f"structural = {100.0 + 10 * k}" in str(data["scene"])
    finally:
        for process in processes:
            process.kill()
            process.wait()


def test_ctrl_c_stops_the_sweep_with_one_line_and_loses_nothing(tmp_path):
    plan = write_plan(tmp_path, 8, 30)
    out = tmp_path / "out"
    command = [sys.executable, "-m", "clothsim", "sweep", str(plan), "--out", str(out), "--workers", "2", "--quiet"]
    sweep = subprocess.Popen(command, start_new_session=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wait_for(lambda: len(finished(out)) >= 1, 240, "a finished run")
    os.killpg(sweep.pid, signal.SIGINT)  # as Ctrl-C in a terminal: the command and its workers
    stdout, stderr = sweep.communicate(timeout=120)
    assert sweep.returncode == 130
    assert stderr.count("\n") == 1 and stderr.startswith("clothsim: interrupted with "), stderr
    kept = finished(out)
    listed = {row["run"] for row in manifest(out)} if (out / "runs.csv").is_file() else set()
    assert listed <= set(kept)  # the manifest lists finished runs only
    result = run_sweep(read_plan(plan), out, workers=1)
    assert result.skipped == len(kept) and result.ran == 8 - len(kept)
