"""Running a built-in scene in full and checking every frame: finite, nothing in a collider, no collider edge
crossing the cloth (a rigid one's sharp edges, and every edge of a deforming mesh as it is at the frame)."""

import numpy as np

from clothsim.geometry.colliders import ColliderDeformingMesh
from clothsim.geometry.proximity import count_segment_crossings
from clothsim.geometry.topology import mesh_edges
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
        for c, collider in enumerate(sim.model.colliders):
            if isinstance(collider, ColliderDeformingMesh):
                crossings += deforming_mesh_crossings(collider, frame.collider_pose[c], frame.x, sim.model.triangles,
                                                      frame.t)  # fmt: skip
        assert crossings == 0, f"{scene_name}: {crossings} collider edges cross the cloth at t = {frame.t}"
    return sim, frames


def deforming_mesh_crossings(collider, pose, x, triangles, t):
    """Number of (mesh edge, cloth triangle) pairs that meet, the mesh as it is at time ``t`` [s] and ``pose``
    (a ``State.collider_pose`` row), the cloth at ``x`` [m]."""
    local = collider.vertices_at(np.array([t]))[0]
    vertices = local @ pose[3:12].reshape(3, 3).T + pose[0:3]
    edges = mesh_edges(collider.triangles)
    return count_segment_crossings(x, triangles, vertices[edges[:, 0]], vertices[edges[:, 1]])
