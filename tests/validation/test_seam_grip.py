"""A tube sewn from one flat panel around a cylinder it is too narrow for grips it by friction, like the same tube
made as one mesh.

The panel is 0.6095 m wide (a 97 mm radius) and 0.1 m tall, of cotton (about 2,000 N/m in warp and weft); it is
wrapped around a vertical cylinder of 100 mm radius with a 2 mm contact offset, and its side seam is pulled closed
in 0.2 s. Sewn, its hoop strain is 5 %: a tension T of about 100 N/m presses it on the cylinder with T / R = 1 kPa,
64 N over its 0.064 m^2. With friction 0.3 that holds 19 N, and the tube weighs 0.13 N, so Coulomb's law says it
does not move once sewn. Before the implicit solvers saw the stitches as springs, backward Euler let the tube slide
down at about 1 m/s: the seam was open while the solve ran, so the band relaxed instead of pressing on the cylinder.
"""

import tomllib

import pytest

from clothsim.io.scene import validate_scene
from clothsim.run.simulation import build_simulation
from clothsim.sim.simulate import simulate

SEWING = 0.2  # s
TUBE = f"""
name = "tube"
[cloth]
shape = "panels"
edge_length = 0.02
self_collision = false
[[cloth.panels]]
name = "tube"
outline = [[0.0, 0.0], [0.6095, 0.0], [0.6095, 0.1], [0.0, 0.1]]
center = [0.0, -0.104, 0.8]
rotation = [90, 0, 0]
wrap = {{ radius = 0.104 }}
[[cloth.seams]]
a = "tube:1"
b = "tube:3"
reverse = true
sewing_time = {SEWING}
[material]
preset = "cotton"
[[colliders]]
type = "cylinder"
center = [0.0, 0.0, 0.5]
radius = 0.1
height = 1.0
friction = 0.3
[output]
fps = 30
frames = 30
"""


@pytest.mark.parametrize("solver", ["implicit_euler", "vbd", "xpbd"])
def test_a_sewn_tube_grips_the_cylinder_it_squeezes(solver):
    scene = tomllib.loads(TUBE)
    scene["solver"] = {"name": solver}
    sim = build_simulation(validate_scene(scene))
    heights = {round(state.t * 30): state.x[:, 2].mean() for state in simulate(
        sim.model, sim.state, sim.solver, frame_dt=sim.frame_dt, substeps=sim.substeps, frame_count=30)}  # fmt: skip
    slid = heights[9] - heights[30]  # from 0.1 s after the seam closed to 1 s
    assert slid < 0.003, f"the tube slid {slid * 1000:.1f} mm down the cylinder in 0.7 s"
