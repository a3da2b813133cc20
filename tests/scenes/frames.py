"""Running a built-in scene in full and checking every frame: finite, nothing in a collider, no collider edge
crossing the cloth."""

import numpy as np

from clothsim.io.scene import load_scene
from clothsim.run import build_simulation
from clothsim.sim.feature_contact import count_feature_crossings
from clothsim.sim.simulate import simulate


def run_checked(scene_name, overrides, *, depth=1e-6):
    """Return the scene's Simulation and its frames, each checked: no particle deeper than ``depth`` [m] inside a
    collider's offset surface, and no collider edge crossing the cloth."""
    sim = build_simulation(load_scene(scene_name, overrides))
    frames = list(simulate(sim.model, sim.state, sim.solver, frame_dt=sim.frame_dt, substeps=sim.substeps,
                           frame_count=sim.frame_count))  # fmt: skip
    for frame in frames:
        assert np.isfinite(frame.x).all()
        for collider in sim.model.colliders:
            phi, _ = collider.signed_distance(frame.x, t=frame.t)
            inside = collider.thickness - phi.min()
            assert inside <= depth, f"{scene_name}: {inside} m inside a collider at t = {frame.t}"
        crossings = count_feature_crossings(sim.model, frame.x, frame.collider_pose)
        assert crossings == 0, f"{scene_name}: {crossings} collider edges cross the cloth at t = {frame.t}"
    return sim, frames
