"""Sweeps: the throughput of 32 short runs on a LocalCluster of 2 workers against the same runs one after another
in this process, and the overhead a sweep adds per run (scheduling, a worker's start, writing the folder).

The runs: the default scene at 16 x 16 for 60 frames, its structural stiffness swept over 32 values. Serial: each
run through ``run_one`` here, one after another (numba at its default threads), after one run to compile the
kernels. Sweep: ``run_sweep`` from nothing (the cluster's start included) into a new folder. Overhead per run:
(the sweep's wall time x workers - the runs' own simulation seconds) / runs. Run: ``.venv/bin/python
benchmarks/sweep.py``.
"""

import json
import tempfile
import time
from pathlib import Path

from clothsim.sweep.plan import plan_from_dict
from clothsim.sweep.runner import run_sweep
from clothsim.sweep.worker import run_one

RUNS, WORKERS = 32, 2


def main() -> None:
    values = [100.0 + 5.0 * k for k in range(RUNS)]
    fixed = {"cloth.resolution": [16, 16], "output.frames": 60, "output.formats": ["npz"]}
    plan = plan_from_dict({"scene": "sphere", "set": fixed, "axes": [
        {"key": "material.springs.structural", "values": values}]})  # fmt: skip
    with tempfile.TemporaryDirectory() as root:
        root = Path(root)
        run_one(plan.scene, plan.overrides(plan.runs[0]), str(root / "warm"), "warm", {})
        start = time.perf_counter()
        for run in plan.runs:
            run_one(plan.scene, plan.overrides(run), str(root / "serial"), run.id, {})
        serial = time.perf_counter() - start
        start = time.perf_counter()
        run_sweep(plan, root / "sweep", workers=WORKERS)
        swept = time.perf_counter() - start
        simulated = sum(json.loads((root / "sweep" / "runs" / run.id / "run.json").read_text())["wall_seconds"]
                        for run in plan.runs)  # fmt: skip
    overhead = (swept * WORKERS - simulated) / RUNS
    print(f"{RUNS} runs: one after another {serial:.1f} s, on {WORKERS} workers {swept:.1f} s "
          f"(throughput {serial / swept:.2f}x, target >= 1.8x)")  # fmt: skip
    print(f"overhead per run on the cluster: {overhead:.2f} s (target < 0.5 s); the runs' own simulation "
          f"{simulated / RUNS:.2f} s each")  # fmt: skip


if __name__ == "__main__":
    main()
