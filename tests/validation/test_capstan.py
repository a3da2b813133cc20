"""A cotton strip hanging over a horizontal bar, twice as long on one side: the capstan equation (Euler-Eytelwein)
says friction holds it when the hanging weights' ratio, 2, is at most e^(mu pi), that is mu >= ln 2 / pi = 0.221
for the half turn it wraps, and it slides off the bar otherwise (the wrapped part's own weight, a quarter of the
hanging weight, lowers that a little). The normal force comes from the strip's tension; the friction coefficients
below bracket the threshold from 0.2 to 0.25.

The strip starts hanging in its rest shape: 0.2 m and 0.4 m straight down either side of a half circle on the bar
(a capsule of radius 5 cm with the 2 mm contact offset), 5 cm wide, 1 cm edges, under the default solver.
"""

import numpy as np
import pytest

from clothsim.io.scene import load_scene
from clothsim.run import build_simulation
from clothsim.sim.simulate import simulate

RADIUS = 0.05 + 0.002 + 0.0005  # m: the bar, its contact offset, and half a millimetre of clearance
SHORT, LONG = 0.2, 0.4  # m hanging either side


def write_strip(folder):
    """The strip as an OBJ, its texture u the distance along it (the warp), lying over the bar's top at z = 1."""
    quarter = np.pi * RADIUS / 2
    along = np.linspace(-(quarter + SHORT), quarter + LONG, 78)
    across = np.linspace(-0.025, 0.025, 6)
    lines = []
    for s in along:
        if abs(s) <= quarter:
            x, z = RADIUS * np.sin(s / RADIUS), 1.0 + RADIUS * np.cos(s / RADIUS)
        else:
            x, z = np.sign(s) * RADIUS, 1.0 - (abs(s) - quarter)
        lines += [f"v {x:.6f} {y:.6f} {z:.6f}" for y in across]
    lines += [f"vt {s - along[0]:.6f} {y + 0.025:.6f}" for s in along for y in across]
    n = len(across)
    for i in range(len(along) - 1):
        for j in range(n - 1):
            a, b, c, d = i * n + j + 1, i * n + j + 2, (i + 1) * n + j + 1, (i + 1) * n + j + 2
            lines += [f"f {a}/{a} {c}/{c} {d}/{d}", f"f {a}/{a} {d}/{d} {b}/{b}"]
    (folder / "strip.obj").write_text("\n".join(lines) + "\n")
    (folder / "scene.toml").write_text("""
[cloth]
mesh = "strip.obj"
self_collision = false
[material]
preset = "cotton"
[[colliders]]
type = "capsule"
p0 = [0.0, -0.2, 1.0]
p1 = [0.0, 0.2, 1.0]
radius = 0.05
[output]
fps = 30
frames = 30
""")
    return folder / "scene.toml"


def long_end_drop(path, friction):
    """How far [m] the long side's end moves down between 0.3 s (settled) and 1 s."""
    sim = build_simulation(load_scene(str(path), [f"colliders[0].friction={friction}"]))
    end = sim.model.x_rest[:, 2] < sim.model.x_rest[:, 2].min() + 1e-6
    heights = {round(state.t * 30): state.x[end, 2].mean() for state in simulate(
        sim.model, sim.state, sim.solver, frame_dt=sim.frame_dt, substeps=sim.substeps, frame_count=30)}  # fmt: skip
    return heights[9] - heights[30]


@pytest.mark.parametrize("friction", [0.25, 0.5])  # e^(mu pi) = 2.19 and 4.8 > 2
def test_friction_holds_the_strip_when_the_capstan_equation_says_so(tmp_path, friction):
    assert long_end_drop(write_strip(tmp_path), friction) < 0.002  # m; measured 0.45 and 0.58 mm


@pytest.mark.parametrize("friction", [0.15, 0.2])  # e^(mu pi) = 1.6 and 1.87 < 2
def test_the_strip_slides_off_when_friction_is_too_low(tmp_path, friction):
    assert long_end_drop(write_strip(tmp_path), friction) > 0.1  # m; measured 1.33 and 0.49 m: it runs off the bar
