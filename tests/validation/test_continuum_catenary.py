"""Catenary: a strip with negligible bending, pinned at both ends at span 2a, sags h = c (cosh(a/c) - 1)
with 2 c sinh(a/c) = L.

A 1 m strip (E h = 2000 N/m, B = 1e-8 N*m) is laid with its ends pinned 0.8 m apart and settles under
damping. Its extension under its own weight (strain ~1e-3) lengthens it slightly; tolerance 1 % of the sag.
"""

import numpy as np
import pytest
from scipy.optimize import brentq

from clothsim.io.scene import validate_scene
from clothsim.run import build_simulation
from clothsim.sim.simulate import simulate
from clothsim.sim.state import initial_state

LENGTH, SPAN = 1.0, 0.8


def catenary_sag(length: float, span: float) -> float:
    a = span / 2.0
    c = brentq(lambda c: 2.0 * c * np.sinh(a / c) - length, 1e-3, 1e3)
    return c * (np.cosh(a / c) - 1.0)


@pytest.mark.parametrize(
    "solver",
    # the converging solvers at their defaults; xpbd at the sweeps it needs (a test of those keys)
    [{"name": "implicit_euler"}, {"name": "vbd"}, {"name": "xpbd", "substeps": 20, "iterations": 40}],
    ids=["implicit_euler", "vbd", "xpbd"],
)
def test_pinned_strip_hangs_as_a_catenary(solver):
    scene = validate_scene({
        "cloth": {"self_collision": False, "resolution": [41, 2], "size": [LENGTH, 0.025], "center": [0, 0, 1.0],
                  "pin": ["edge:left", "edge:right"]},
        "material": {"density": 0.2, "stretch": 2000.0, "shear": 100.0, "poisson": 0.0, "bend": 1e-8,
                     "damping": 6.0},
        "solver": solver,
        "output": {"frames": 180},
    })  # fmt: skip
    sim = build_simulation(scene)
    model = sim.model
    start = model.x_rest.copy()
    start[:, 0] *= SPAN / LENGTH  # ends pinned at span 2a, the strip slack between them
    state = initial_state(model, x=start)
    for state in simulate(model, state, sim.solver, frame_dt=sim.frame_dt, substeps=sim.substeps,
                          frame_count=sim.frame_count):  # fmt: skip
        pass
    nx, _ = model.grid_resolution
    sag = 1.0 - state.x[nx // 2 :: nx, 2].mean()
    assert sag == pytest.approx(catenary_sag(LENGTH, SPAN), rel=0.01), (sag, catenary_sag(LENGTH, SPAN))
