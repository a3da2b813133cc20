"""The Peirce cantilever (ASTM D1388) against the heavy elastica, and every measured fabric's bending length.

A strip clamped by two pinned columns (the clamp is their midline) hangs under its own weight; its
tip gives the chord angle, which the exact heavy elastica (``clothsim.sim.textile``, solve_bvp) turns
into Gamma = w L^3 / B and the bending length c = L / Gamma^(1/3). Tolerances: 1 degree of chord angle
(VALIDATION.md) and 3 % of bending length per measured fabric; measured errors are far smaller
(implicit_euler: 0.02 degrees, 0.01 %).
"""

import math

import pytest

from clothsim.io.fabrics import measured_fabrics
from clothsim.io.scene import validate_scene
from clothsim.run import build_simulation
from clothsim.sim.material import STANDARD_GRAVITY
from clothsim.sim.simulate import simulate
from clothsim.sim.textile import chord_angle, measure_cantilever
from clothsim.solvers import DEFAULT_SOLVER

# the converging solvers at their defaults; xpbd is not converged at its defaults (benchmarks/ACCURACY.md), so
# it is checked at the sweeps its statics need (~2 per cell): a test of those keys
SOLVERS = {
    "implicit_euler": {"name": "implicit_euler"},
    "vbd": {"name": "vbd"},
    "xpbd": {"name": "xpbd", "substeps": 20, "iterations": 40},
}


def hang(material: dict, *, gamma: float | None = None, length: float | None = None, cells: int = 16,
         solver: str = DEFAULT_SOLVER, seconds: float = 1.5):  # fmt: skip
    """Return the cantilever reading of a strip of ``cells`` cells of overhang, settled under damping.

    The overhang is ``length`` [m], or the one of elastica parameter ``gamma`` for ``material``'s density and bend.
    """
    if length is None:
        length = (gamma * material["bend"] / (material["density"] * STANDARD_GRAVITY)) ** (1.0 / 3.0)
    h = length / (cells + 0.5)  # the clamp line sits half a cell inside the pinned pair
    scene = validate_scene({
        "cloth": {"resolution": [cells + 2, 3], "size": [(cells + 1) * h, 2 * h], "center": [0, 0, 1],
                  "pin": ["i:0-1"], "self_collision": False},
        "material": {"damping": 20.0, **material},
        "solver": SOLVERS[solver],
        "output": {"frames": int(seconds * 60)},
    })  # fmt: skip
    sim = build_simulation(scene)
    state = sim.state
    for state in simulate(sim.model, sim.state, sim.solver, frame_dt=sim.frame_dt, substeps=sim.substeps,
                          frame_count=sim.frame_count):  # fmt: skip
        pass
    model = sim.model
    return measure_cantilever(state.x, model.x_rest, model.pinned, model.grid_resolution, model.gravity)


SOFT_STRIP = {"density": 0.2, "stretch": 2000.0, "shear": 100.0, "poisson": 0.0, "bend": 1e-4}


@pytest.mark.parametrize("solver", sorted(SOLVERS))
@pytest.mark.parametrize("gamma", [2.0, 8.0, 30.0])
def test_cantilever_follows_the_heavy_elastica(solver, gamma):
    reading = hang(SOFT_STRIP, gamma=gamma, solver=solver)
    # the elastica of the simulated strip's own overhang and weight
    expected = chord_angle(SOFT_STRIP["density"] * STANDARD_GRAVITY * reading.free_length**3 / SOFT_STRIP["bend"])
    assert abs(reading.chord_angle - expected) < 1.0, (reading.chord_angle, expected)


def test_cantilever_converges_under_refinement():
    errors = []
    for cells in (8, 16, 32):
        reading = hang(SOFT_STRIP, gamma=30.0, cells=cells)
        w_over_b = SOFT_STRIP["density"] * STANDARD_GRAVITY / SOFT_STRIP["bend"]
        errors.append(abs(reading.chord_angle - chord_angle(w_over_b * reading.free_length**3)))
    # measured 0.208, 0.071, 0.031 degrees (4 cells happen to land at -0.107, before the asymptotic range)
    assert errors[2] < errors[1] < errors[0] and errors[2] < 0.5 * errors[0], errors


@pytest.mark.parametrize("name", sorted(measured_fabrics()))
def test_every_measured_fabric_reproduces_its_bending_length(name):
    fabric = measured_fabrics()[name]
    expected = fabric.bending_length("warp")  # (B_warp / (rho_A g))^(1/3) of the CSV row
    reading = hang({"preset": name}, length=2.0 * expected)  # the ASTM overhang: chord angle near 41.5 degrees
    assert math.isclose(reading.bending_length, expected, rel_tol=0.03), (reading.bending_length, expected)
