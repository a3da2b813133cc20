"""Hooke: a narrow strip hanging under its own weight stretches by ``rho_A g L^2 / (2 E h)``.

The strip (1 m, E h = 200 N/m, no Poisson coupling, next to no bending) stretches 4.9 mm, a strain of
at most 1 %, where the Saint Venant-Kirchhoff membrane's tension ``E (lambda^2 - 1) / 2 * lambda``
differs from Hooke's by about 1.5 times the strain. Tolerance: 2 % of the elongation.
"""

import pytest

from clothsim.io.scene import validate_scene
from clothsim.run import build_simulation
from clothsim.sim.simulate import simulate

LENGTH, DENSITY, STRETCH, G = 1.0, 0.2, 200.0, 9.81


@pytest.mark.parametrize(
    "solver",
    # the converging solvers at their defaults; xpbd at the sweeps it needs (a test of those keys)
    [{"name": "implicit_euler"}, {"name": "vbd"}, {"name": "xpbd", "substeps": 20, "iterations": 40}],
    ids=["implicit_euler", "vbd", "xpbd"],
)
def test_hanging_strip_stretches_as_hooke_says(solver):
    scene = validate_scene({
        "cloth": {"resolution": [3, 21], "size": [0.1, LENGTH], "center": [0, 0, 1.0], "rotation": [90, 0, 0],
                  "pin": ["edge:top"], "self_collision": False},
        "material": {"density": DENSITY, "stretch": STRETCH, "shear": 50.0, "poisson": 0.0, "bend": 1e-7,
                     "damping": 8.0},
        "solver": solver,
        "output": {"frames": 150},
    })  # fmt: skip
    sim = build_simulation(scene)
    for state in simulate(sim.model, sim.state, sim.solver, frame_dt=sim.frame_dt, substeps=sim.substeps,
                          frame_count=sim.frame_count):  # fmt: skip
        pass
    nx, ny = sim.model.grid_resolution
    top, bottom = state.x[nx * (ny - 1) :, 2].mean(), state.x[:nx, 2].mean()
    elongation = (top - bottom) - LENGTH
    expected = DENSITY * G * LENGTH**2 / (2.0 * STRETCH)
    assert elongation == pytest.approx(expected, rel=0.02), (elongation, expected)
