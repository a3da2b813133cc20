"""What one backward-Euler Newton system costs on the drape's cotton cloth, against a frame's time budget.

Per N: the Hessian's assembly, SuperLU's factorisation as implicit_euler calls it, and one solve with the
factors (each the best of three), next to the wall time a 60 fps frame may take for 1 (N = 128) or 10 (N = 32)
simulated seconds per wall second. Run: ``.venv/bin/python benchmarks/linear_solve.py [--n 32 64 128]``.
"""

import argparse
import time

import numpy as np
from accuracy import drape_scene

from clothsim.io.scene import validate_scene
from clothsim.run import build_simulation
from clothsim.sim.hessian import assemble, block_pattern
from clothsim.solvers.implicit_euler import _factor


def best_of_three(work) -> tuple[float, object]:
    times, result = [], None
    for _ in range(3):
        start = time.perf_counter()
        result = work()
        times.append(time.perf_counter() - start)
    return min(times), result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, nargs="+", default=[32, 64, 128])
    args = parser.parse_args()
    print("| N | unknowns | assembly [ms] | factorisation [ms] | one solve [ms] | frame budget [ms] |")
    print("|---|---:|---:|---:|---:|---:|")
    for n in args.n:
        model = build_simulation(validate_scene(drape_scene(n, {"name": "implicit_euler"}))).model
        pattern = block_pattern(model)
        values = np.zeros((pattern.block_count, 3, 3))
        x = model.x_rest + np.random.default_rng(0).normal(scale=1e-3, size=model.x_rest.shape)
        assembly, _ = best_of_three(lambda: assemble(model, pattern, x, values))
        values[pattern.diagonal] += np.eye(3) * (model.mass / (1 / 600) ** 2)[:, None, None]  # M / dt^2, 10 steps
        free = model.inv_mass > 0.0
        factoring, factors = best_of_three(lambda: _factor(pattern, values, free))
        rhs = np.ones(3 * int(free.sum()))
        solving, _ = best_of_three(lambda: factors.solve(rhs))
        budget = 1000 / 60 / (10.0 if n <= 32 else 1.0)
        print(f"| {n} | {rhs.size:,} | {assembly * 1e3:.1f} | {factoring * 1e3:.0f} | {solving * 1e3:.2f} | "
              f"{budget:.2f} |")


if __name__ == "__main__":
    main()
