"""Sweeps: the throughput of 32 short runs on a LocalCluster of 2 workers against the same runs one after another
in this process, and the overhead a sweep adds per run (scheduling, a worker's start, writing the folder).

The runs: the default scene at 24 x 24 for 90 frames, its structural stiffness swept over 32 values. Serial: each
run through ``run_one`` here, one after another, after one run to compile the kernels, once with numba's default
threads and once with one (as each worker runs). Sweep: a LocalCluster started (its start included) and
``run_sweep`` on it into a new folder. Overhead per run: (the sweep's wall time x workers - the runs' own
simulation seconds) / runs. Run: ``.venv/bin/python
benchmarks/sweep.py``.
"""

import json
import tempfile
import time
from pathlib import Path

import dask
import numba
from distributed import LocalCluster

from clothsim.sweep.plan import plan_from_dict
from clothsim.sweep.runner import QUIET_WORKERS, run_sweep
from clothsim.sweep.worker import run_one

RUNS, WORKERS = 32, 2


def main() -> None:
    values = [100.0 + 5.0 * k for k in range(RUNS)]
    fixed = {"cloth.resolution": [24, 24], "output.frames": 90, "output.formats": ["npz"]}
    plan = plan_from_dict({"scene": "sphere", "set": fixed, "axes": [
        {"key": "material.springs.structural", "values": values}]})  # fmt: skip
    with tempfile.TemporaryDirectory() as root:
        root = Path(root)
        run_one(plan.scene, plan.overrides(plan.runs[0]), str(root / "warm"), "warm", {})
        serial = {}
        for threads in (1, numba.config.NUMBA_NUM_THREADS):
            start = time.perf_counter()
            for run in plan.runs:
                run_one(plan.scene, plan.overrides(run), str(root / f"serial_{threads}"), run.id, {}, threads=threads)
            serial[threads] = time.perf_counter() - start
        start = time.perf_counter()
        with dask.config.set(QUIET_WORKERS), LocalCluster(n_workers=WORKERS, threads_per_worker=1,
                                                          dashboard_address=None) as cluster:  # fmt: skip
            started = time.perf_counter() - start
            run_sweep(plan, root / "sweep", scheduler=cluster.scheduler_address)
        swept = time.perf_counter() - start
        inside = [json.loads((root / "sweep" / "runs" / run.id / "sweep.json").read_text())["wall_seconds"]
                  for run in plan.runs]  # fmt: skip
        simulated = sum(json.loads((root / "sweep" / "runs" / run.id / "run.json").read_text())["wall_seconds"]
                        for run in plan.runs)  # fmt: skip
    overhead = (swept * WORKERS - simulated) / RUNS
    for threads, wall in serial.items():
        print(f"{RUNS} runs one after another, {threads} numba thread(s): {wall:.1f} s; on {WORKERS} workers of one "
              f"thread: {swept:.1f} s (throughput {wall / swept:.2f}x, target >= 1.8x)")  # fmt: skip
    print(f"overhead per run on the cluster: {overhead:.2f} s (target < 0.5 s); the runs' own simulation "
          f"{simulated / RUNS:.2f} s each, {sum(inside) / RUNS:.2f} s each in the worker with building and writing; "
          f"the cluster's start {started:.1f} s")  # fmt: skip


if __name__ == "__main__":
    main()
