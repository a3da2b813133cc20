"""No collider edge cuts the cloth: the table's box edges against its triangles at every frame, counted by an
exact segment-triangle test (``count_segment_crossings``), at the scene's own resolution and finer.

Before the feature contact (``clothsim.sim.feature_contact``), ``table`` at 64 x 64 with the tabletop's offset
at 2 mm had box edges crossing cloth triangles in 142 of 150 frames, up to 62 at once.
"""

import numpy as np
import pytest

from clothsim.io.scene import load_scene
from clothsim.run import build_simulation
from clothsim.sim.feature_contact import count_feature_crossings
from clothsim.sim.simulate import simulate


@pytest.mark.parametrize(("resolution", "frames"), [(64, 150), (128, 40)])
def test_table_edges_never_cross_the_cloth(resolution, frames):
    scene = load_scene("table", [f"cloth.resolution=[{resolution},{resolution}]", f"output.frames={frames}"])
    sim = build_simulation(scene)
    assert sim.model.collider_thickness[0] == 0.002  # the default offset: nothing hides the edges
    draped = 0
    for frame in simulate(sim.model, sim.state, sim.solver, frame_dt=sim.frame_dt, substeps=sim.substeps,
                          frame_count=sim.frame_count):  # fmt: skip
        crossings = count_feature_crossings(sim.model, frame.x, frame.collider_pose)
        assert crossings == 0, f"{crossings} box edges cross the cloth at t = {frame.t:.3f} s"
        draped += bool(np.any(frame.x[:, 2] < 0.7))
    assert draped > frames // 2  # most frames have the cloth over the edges
