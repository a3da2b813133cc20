"""Scaling: the cost of one step per particle from N = 32 to 1024, plotted to benchmarks/scaling.png.

The default scene (``step.sphere_scene``: a 1 m cloth over a sphere on a floor, 24-neighbour springs) at
N x N, for the explicit and the XPBD step without self-collision, and XPBD with self-collision on a cloth
that has fallen for 0.2 s, as it lands on the sphere (the pair list and the step bound on a cloth of which
one part stops and the rest falls on). A flat line is a
cost per particle that does not grow with the cloth. Run: ``.venv/bin/python benchmarks/scaling.py``.
"""

import argparse
import os
import platform
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numba  # noqa: E402

sys.path.insert(0, str(Path(__file__).parent))
from clothsim.sim.model import Model  # noqa: E402
from clothsim.sim.state import initial_state  # noqa: E402
from clothsim.solvers import make_solver  # noqa: E402

from step import sphere_scene, time_steps  # noqa: E402

OUT = Path(__file__).parent / "scaling.png"
XPBD_SUBSTEPS = 10


def rate(model: Model, solver_name: str, substeps: int, budget: float, settle: float = 0.0) -> float:
    """Steps per second of ``solver_name`` on ``model`` at ``substeps`` per 1/60 s, after ``settle`` s of motion."""
    solver = make_solver(solver_name)
    dt = 1.0 / 60.0 / substeps
    states = [initial_state(model), initial_state(model)]

    def step() -> None:
        solver.step(model, states[0], states[1], dt)
        states.reverse()

    for _ in range(max(1, round(settle / dt))):
        step()
    return time_steps(step, budget)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[32, 64, 128, 256, 512, 1024])
    parser.add_argument("--self-sizes", type=int, nargs="+", default=[32, 64, 128, 256])
    parser.add_argument("--seconds", type=float, default=1.5, help="time budget per measurement [s]")
    args = parser.parse_args()
    machine = f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores, {numba.get_num_threads()} threads"
    print(f"# {machine}")
    print(f"{'N':>5} {'particles':>10} {'case':>28} {'steps/s':>10} {'ns/particle':>12}")
    curves = {"symplectic Euler (40 N/32 substeps)": [], f"XPBD ({XPBD_SUBSTEPS} substeps)": [],
              f"XPBD + self-collision (landing, {XPBD_SUBSTEPS} substeps)": []}  # fmt: skip
    explicit, xpbd, with_self = curves
    for n in sorted(set(args.sizes) | set(args.self_sizes)):
        cases = []
        if n in args.sizes:
            model = sphere_scene(n)
            cases += [(explicit, model, "symplectic_euler", 40 * n // 32, 0.0),
                      (xpbd, model, "xpbd", XPBD_SUBSTEPS, 0.0)]  # fmt: skip
        if n in args.self_sizes:
            cases.append((with_self, sphere_scene(n, self_collision=True), "xpbd", XPBD_SUBSTEPS, 0.2))
        for curve, model, name, substeps, settle in cases:
            steps = rate(model, name, substeps, args.seconds, settle)
            ns = 1e9 / (steps * model.particle_count)
            curves[curve].append((n * n, ns))
            print(f"{n:>5} {n * n:>10,} {curve:>28.28} {steps:>10,.1f} {ns:>12.1f}", flush=True)
    figure, axes = plt.subplots(figsize=(7, 4.2), dpi=120)
    for label, points in curves.items():
        if points:
            axes.plot(*zip(*points, strict=True), marker="o", label=label)
    axes.set_xscale("log")
    axes.set_yscale("log")
    axes.set_xlabel("particles (N x N)")
    axes.set_ylabel("wall time per step per particle [ns]")
    axes.set_title(f"clothsim, default scene: cost per particle\n{machine}", fontsize=9)
    axes.grid(True, which="both", alpha=0.3)
    axes.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(OUT)
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
