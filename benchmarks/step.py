"""Time one solver step on N x N cloths with the 24-neighbour stencil.

Prints steps/s and ns per spring for each solver, and the ratio to a plain NumPy implementation of
the same symplectic Euler step measured in the same run (the baseline). Run: ``make bench``.
"""

import argparse
import os
import platform
import time

import numba
import numpy as np

from clothsim.geometry.colliders import ColliderPlane, ColliderSphere
from clothsim.geometry.grid import build_grid
from clothsim.geometry.mesh import lumped_vertex_area
from clothsim.geometry.stencil import grid_springs
from clothsim.sim.model import Model, build_model
from clothsim.sim.state import initial_state
from clothsim.solvers import SOLVERS, make_solver


def sphere_scene(n: int, *, self_collision: bool = False) -> Model:
    """The default scene at resolution n x n: a 1 m cloth over a sphere on a floor."""
    mesh = build_grid((n, n), (1.0, 1.0), center=(0.0, 0.0, 0.9))
    springs = grid_springs((n, n), mesh.x, 24)
    return build_model(
        mesh,
        springs,
        stiffness=np.array([200.0, 50.0, 20.0])[springs.spring_class],
        mass=0.2 * lumped_vertex_area(mesh.x, mesh.triangles),
        damping=0.5,
        colliders=(ColliderSphere(center=(0.0, 0.0, 0.35), radius=0.35), ColliderPlane()),
        self_collision=self_collision,
    )


def numpy_step(model: Model, x, v, x_out, v_out, dt) -> None:
    """The symplectic Euler spring step in vectorised NumPy, without contact: the baseline."""
    p, q = model.springs[:, 0], model.springs[:, 1]
    d = x[q] - x[p]
    length = np.sqrt(np.einsum("ij,ij->i", d, d))
    f_spring = (model.stiffness * (length - model.rest_length) / length)[:, None] * d
    f = np.zeros_like(x)
    np.add.at(f, p, f_spring)
    np.subtract.at(f, q, f_spring)
    v_out[:] = (v + dt * (f * model.inv_mass[:, None] + model.gravity)) / (1.0 + model.damping * dt)
    x_out[:] = x + dt * v_out


def best_of(task, repeats: int = 5) -> float:
    """Return the shortest wall time [s] of ``repeats`` calls of ``task()`` after a warm-up call."""
    task()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        task()
        times.append(time.perf_counter() - start)
    return min(times)


def time_steps(step, budget: float) -> float:
    """Return steps per second of ``step()`` measured over about ``budget`` seconds."""
    step()  # compile or warm caches
    count, start = 0, time.perf_counter()
    while (elapsed := time.perf_counter() - start) < budget or count < 3:
        step()
        count += 1
    return count / elapsed


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[32, 64, 128, 256])
    parser.add_argument("--seconds", type=float, default=1.0, help="time budget per measurement [s]")
    args = parser.parse_args()
    print(
        f"# {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
        f"numba threads {numba.get_num_threads()}"
    )
    print(f"{'N':>5} {'springs':>8} {'solver':>17} {'steps/s':>10} {'ns/spring':>10} {'vs numpy':>9}")
    for n in args.sizes:
        model = sphere_scene(n)
        dt = 1.0 / 60.0 / 40.0
        a, b = initial_state(model), initial_state(model)
        baseline = time_steps(lambda: numpy_step(model, a.x, a.v, b.x, b.v, dt), args.seconds)
        rows = [("numpy baseline", baseline)]
        for name in sorted(SOLVERS):
            solver = make_solver(name)
            a, b = initial_state(model), initial_state(model)
            rows.append((name, time_steps(lambda: solver.step(model, a, b, dt), args.seconds)))
        for name, rate in rows:
            ns = 1e9 / (rate * model.spring_count)
            print(f"{n:>5} {model.spring_count:>8} {name:>17} {rate:>10,.0f} {ns:>10.2f} {rate / baseline:>8.1f}x")


if __name__ == "__main__":
    main()
