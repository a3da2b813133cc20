"""The handle scenes at their default solver, on coarser cloth: ``pickup``'s corner follows its keyframes exactly
and the handkerchief lands on the table; ``tablecloth`` leaves its box when whipped away and drags it off when
pulled slowly with more friction. At every frame no particle is deeper in a collider's offset than the cloth's
thickness (as in tests/validation/test_contact_scenes.py: the self-collision push may press a lower layer of a heap
into it) and no collider edge crosses the cloth."""

import numpy as np

from clothsim.io.scene import load_scene
from tests.scenes.frames import run_checked


def run(name, overrides):
    scene = load_scene(name, overrides)
    sim, frames = run_checked(name, overrides, depth=scene.cloth.thickness)
    return scene, sim.model, frames


def test_pickup_corner_follows_its_keyframes_and_the_handkerchief_lands_on_the_table():
    scene, model, frames = run("pickup", ["cloth.resolution=[11, 11]"])
    handle = scene.cloth.handles[0]
    corner = model.grid_resolution[0] * model.grid_resolution[1] - 1  # right-top
    times = [0.0] + [key.t for key in handle.keyframes]
    offsets = np.array([(0.0, 0.0, 0.0)] + [key.offset for key in handle.keyframes])
    for frame in frames:
        if frame.t < handle.release:
            expected = model.x_rest[corner] + [np.interp(frame.t, times, offsets[:, a]) for a in range(3)]
            assert np.abs(frame.x[corner] - expected).max() < 1e-9, f"corner off its keyframes at t = {frame.t}"
    assert frames[int(1.4 * 60)].x[:, 2].min() > 0.76  # lifted clear of the table
    last = frames[-1].x
    assert np.abs(last[:, 0]).max() < 0.5 and np.abs(last[:, 1]).max() < 0.4  # dropped on the table top
    assert model.inv_mass[corner] == 0.0  # held in the scene's model; released in the run's (a copy)
    assert last[:, 2].max() < 0.85  # let go, it fell: a heap on the table, not hanging from the corner


def box_travel(frames):
    box = np.array([frame.bodies_x[0] for frame in frames])
    return box, np.linalg.norm(box[-1, :2] - box[0, :2])


def test_tablecloth_whipped_away_leaves_the_box_on_the_table():
    _, _, frames = run("tablecloth", ["cloth.resolution=[17, 11]", "output.frames=45"])
    box, travel = box_travel(frames)
    assert frames[-1].x[:, 0].min() > 0.5  # the cloth is off the table
    assert travel < 0.05
    assert abs(box[-1, 2] - (0.75 + 0.05 + 0.002)) < 0.002  # on the table top, at its offset


def test_tablecloth_pulled_slowly_with_more_friction_drags_the_box_off():
    _, _, frames = run("tablecloth", ["cloth.resolution=[17, 11]", "bodies[0].friction=0.8",
                                      "cloth.handles[0].keyframes[1].t=1.2", "output.frames=75"])  # fmt: skip
    box, travel = box_travel(frames)
    assert travel > 0.45 and (box[-1, 0] > 0.5 or box[-1, 2] < 0.75)  # carried to the edge and over it
