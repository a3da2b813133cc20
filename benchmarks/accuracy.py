"""Right by default: every solver at its default settings against exact solutions and converged references.

Writes benchmarks/ACCURACY.md. Every figure is measured in this run, with no solver key set but the name:
- the denim ``cantilever`` scene's bending length over the fabric's own, and every measured fabric's;
- a strip clamped level at Gamma = w L^3 / B = 2, 8, 30: chord angle against the heavy elastica;
- a strip hanging from one edge: elongation against Hooke's ``rho_A g L^2 / (2 E h)``;
- the drape: an N x N, 1 m cotton cloth dropped from 0.9 m over a 0.35 m sphere on a floor, 60 fps, 2 s,
  self-collision off: largest edge strain, final positions against a converged reference (implicit_euler at
  tolerance 1e-6 and 4x the steps), simulated seconds per wall second (kernels compiled before the clock);
- one sweep of each iterative solver against one explicit step, in ns per vertex, at N x N.
Run: ``.venv/bin/python benchmarks/accuracy.py [--n 32 64 128] [--solvers vbd xpbd] [--out FILE]``.
"""

import argparse
import time
from pathlib import Path

import numpy as np

from clothsim.geometry.topology import mesh_edges
from clothsim.io.fabrics import measured_fabrics
from clothsim.io.scene import load_scene, validate_scene
from clothsim.run import build_simulation
from clothsim.sim.material import STANDARD_GRAVITY
from clothsim.sim.simulate import simulate
from clothsim.sim.textile import chord_angle, measure_cantilever
from clothsim.solvers import DEFAULT_SOLVER

OUT = Path(__file__).with_name("ACCURACY.md")
SOFT_STRIP = {"density": 0.2, "stretch": 2000.0, "shear": 100.0, "poisson": 0.0, "bend": 1e-4}


def run_to_end(scene: dict | str, overrides: list[str] | None = None):
    """Run a scene to its last frame; return (simulation, final state, wall seconds after the first frame,
    the most steps a frame took)."""
    sim = build_simulation(validate_scene(scene) if isinstance(scene, dict) else load_scene(scene, overrides or []))
    frames = simulate(sim.model, sim.state, sim.solver, frame_dt=sim.frame_dt, substeps=sim.substeps,
                      frame_count=sim.frame_count)  # fmt: skip
    state = next(frames)  # compiles or loads the kernels
    most = sim.substeps.last
    start = time.perf_counter()
    for state in frames:
        most = max(most, sim.substeps.last)
    return sim, state, time.perf_counter() - start, most


def cantilever(solver: str, material: dict, length: float, cells: int = 16):
    """The clamped strip of tests/validation/test_cantilever.py at ``solver``'s defaults; its reading."""
    h = length / (cells + 0.5)
    sim, state, _, _ = run_to_end({
        "cloth": {"resolution": [cells + 2, 3], "size": [(cells + 1) * h, 2 * h], "center": [0, 0, 1],
                  "pin": ["i:0-1"], "self_collision": False},
        "material": {"damping": 20.0, **material},
        "solver": {"name": solver},
        "output": {"frames": 90},
    })  # fmt: skip
    m = sim.model
    return measure_cantilever(state.x, m.x_rest, m.pinned, m.grid_resolution, m.gravity)


def hooke(solver: str) -> float:
    """Elongation of a 1 m strip hanging from its top edge over Hooke's [-]."""
    length, density, stretch = 1.0, 0.2, 200.0
    sim, state, _, _ = run_to_end({
        "cloth": {"resolution": [3, 21], "size": [0.1, length], "center": [0, 0, 1.0], "rotation": [90, 0, 0],
                  "pin": ["edge:top"], "self_collision": False},
        "material": {"density": density, "stretch": stretch, "shear": 50.0, "poisson": 0.0, "bend": 1e-7,
                     "damping": 8.0},
        "solver": {"name": solver},
        "output": {"frames": 150},
    })  # fmt: skip
    nx, ny = sim.model.grid_resolution
    elongation = state.x[nx * (ny - 1) :, 2].mean() - state.x[:nx, 2].mean() - length
    return elongation / (density * STANDARD_GRAVITY * length**2 / (2.0 * stretch))


def drape_scene(n: int, solver: dict) -> dict:
    return {
        "cloth": {"resolution": [n, n], "size": [1.0, 1.0], "center": [0.0, 0.0, 0.9], "self_collision": False},
        "material": {"preset": "cotton"},
        "solver": solver,
        "colliders": [{"type": "sphere", "center": [0.0, 0.0, 0.35], "radius": 0.35, "friction": 0.4},
                      {"type": "plane", "point": [0.0, 0.0, 0.0], "normal": [0.0, 0.0, 1.0]}],
        "output": {"fps": 60, "frames": 120},
    }  # fmt: skip


def drape(n: int, solver: str) -> dict:
    """The drape at ``solver``'s defaults against implicit_euler converged at 4x the steps it took."""
    sim, state, wall, most = run_to_end(drape_scene(n, {"name": solver}))
    edges = mesh_edges(sim.model.triangles)
    rest = np.linalg.norm(sim.model.x_rest[edges[:, 1]] - sim.model.x_rest[edges[:, 0]], axis=1)
    strain = float((np.linalg.norm(state.x[edges[:, 1]] - state.x[edges[:, 0]], axis=1) / rest - 1.0).max())
    reference_substeps = 4 * most
    _, reference, _, _ = run_to_end(drape_scene(n, {"name": "implicit_euler", "tolerance": 1e-6,
                                                 "substeps": reference_substeps}))  # fmt: skip
    error = np.linalg.norm(state.x - reference.x, axis=1)
    return {"n": n, "strain": strain, "max_error": float(error.max()), "mean_error": float(error.mean()),
            "speed": 119 / 60 / wall, "substeps": most, "reference_substeps": reference_substeps}  # fmt: skip


def sweep_cost(n: int, solver: str) -> tuple[float, float]:
    """Return (ns per vertex of one sweep of ``solver``, of one explicit step) on the drape's cloth at rest."""
    costs = []
    for name, iterations in ((solver, 1), ("symplectic_euler", None)):
        keys = {"name": name, "substeps": 40} | ({"iterations": iterations} if iterations else {})
        scene = drape_scene(n, keys)
        scene["cloth"]["model"] = "continuum"
        sim = build_simulation(validate_scene(scene))
        state, out = sim.state, sim.state.copy()
        sim.solver.step(sim.model, state, out, 1 / 2400)
        count = max(20, 400_000 // (n * n))
        start = time.perf_counter()
        for _ in range(count):
            sim.solver.step(sim.model, state, out, 1 / 2400)
        costs.append((time.perf_counter() - start) / count / (n * n) * 1e9)
    return costs[0], costs[1]


class Report(list):
    """The lines of ACCURACY.md, each printed as it is measured."""

    def append(self, line: str) -> None:
        print(line, flush=True)
        super().append(line)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, nargs="+", default=[32, 64, 128])
    parser.add_argument("--solvers", nargs="+", default=[DEFAULT_SOLVER])
    parser.add_argument("--out", type=Path, default=OUT, help="where the report goes (default: ACCURACY.md)")
    args = parser.parse_args()
    lines = Report()
    lines += ["# Accuracy at default settings", "", f"`benchmarks/accuracy.py`; default solver `{DEFAULT_SOLVER}`. "
             "Each solver runs with no solver key but its name.", ""]  # fmt: skip
    for solver in args.solvers:
        lines += [f"## {solver}", ""]
        sim, state, _, _ = run_to_end("cantilever", [f"solver.name={solver}"])
        m = sim.model
        reading = measure_cantilever(state.x, m.x_rest, m.pinned, m.grid_resolution, m.gravity)
        lines.append(f"- denim `cantilever` scene: bending length {reading.bending_length * 1e3:.2f} mm over "
                     f"{m.material.bending_length('warp') * 1e3:.2f} mm = "
                     f"{reading.bending_length / m.material.bending_length('warp'):.4f} (target within 1 %)")
        for gamma in (2.0, 8.0, 30.0):
            length = (gamma * SOFT_STRIP["bend"] / (SOFT_STRIP["density"] * STANDARD_GRAVITY)) ** (1 / 3)
            r = cantilever(solver, SOFT_STRIP, length)
            expected = chord_angle(SOFT_STRIP["density"] * STANDARD_GRAVITY * r.free_length**3 / SOFT_STRIP["bend"])
            lines.append(f"- clamped strip, Gamma = {gamma:g}: chord {r.chord_angle:.2f} deg, heavy elastica "
                         f"{expected:.2f} deg, error {r.chord_angle - expected:+.2f} deg (target within 1 deg)")
        lines.append(f"- strip hanging from one edge: elongation / Hooke's = {hooke(solver):.4f} (target within 10 %)")
        ratios = []
        for name, fabric in sorted(measured_fabrics().items()):
            expected = fabric.bending_length("warp")
            ratios.append((name, cantilever(solver, {"preset": name}, 2.0 * expected).bending_length / expected))
        worst = max(ratios, key=lambda item: abs(item[1] - 1.0))
        lines.append(f"- the ten measured fabrics: bending length / measured, worst {worst[1]:.4f} ({worst[0]}); "
                     + ", ".join(f"{ratio:.4f}" for _, ratio in ratios) + " (target within 3 %)")
        lines += ["", "| N | most substeps a frame | largest strain | max / mean error vs reference [mm] | "
                  "simulated s per wall s | one sweep [ns/vertex] | one explicit step [ns/vertex] |",
                  "|---|---|---|---|---|---|---|"]  # fmt: skip
        for n in args.n:
            result = drape(n, solver)
            sweep, explicit = sweep_cost(n, solver)
            lines.append(f"| {n} | {result['substeps']} | {result['strain'] * 100:.2f} % | "
                         f"{result['max_error'] * 1e3:.2f} / {result['mean_error'] * 1e3:.2f} | "
                         f"{result['speed']:.3g} | {sweep:.0f} | {explicit:.0f} |")
        lines.append("")
    args.out.write_text("\n".join(lines) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
