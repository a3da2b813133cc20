import json
import tomllib

import numpy as np
import pytest

from clothsim.core.errors import SceneError, SimulationError
from clothsim.io.scene import load_scene, validate_scene
from clothsim.io.trajectory import read_trajectory
from clothsim.run import build_simulation, run_scene


def test_outputs_of_a_short_run(tmp_path):
    scene = load_scene("sphere", ["output.frames=6", "output.formats=['obj']", "cloth.resolution=[10, 12]"])
    result = run_scene(scene, tmp_path)
    trajectory = read_trajectory(tmp_path / "trajectory.npz")
    assert trajectory.x.shape == (7, 120, 3) and trajectory.x.dtype == np.float32
    np.testing.assert_allclose(trajectory.t, np.arange(7) / 60.0, atol=1e-12)
    assert np.array_equal(trajectory.x[0], trajectory.x_rest.astype(np.float32))
    assert trajectory.triangles.shape == (2 * 9 * 11, 3)
    assert validate_scene(tomllib.loads(trajectory.scene)) == scene  # the resolved scene reproduces the run
    report = json.loads((tmp_path / "run.json").read_text())
    assert report["status"] == "completed" and report["solver"] == "symplectic_euler"
    substeps = report["per_frame"]["substeps"]
    assert report["particle_count"] == 120 and report["frames"] == 6 and len(substeps) == 6
    assert report["substeps"] == "auto" and report["steps"] == result.steps == sum(substeps)
    assert report["substeps_range"] == [min(substeps), max(substeps)] and report["dt"] == 1 / 60 / max(substeps)
    assert report["spring_count"] == build_simulation(scene).model.spring_count
    assert report["steps_per_second"] > 0
    assert len(list((tmp_path / "obj").glob("frame_*.obj"))) == 7


def test_moving_collider_poses_are_recorded(tmp_path):
    scene = load_scene("curtain", ["output.frames=80", "cloth.resolution=[6, 6]"])
    run_scene(scene, tmp_path)
    trajectory = read_trajectory(tmp_path / "trajectory.npz")
    assert trajectory.colliders_x.shape == (81, 2, 3) and trajectory.colliders_q.shape == (81, 2, 4)
    np.testing.assert_allclose(trajectory.colliders_x[0, 0], (0.1, -0.5, 0.5))
    np.testing.assert_allclose(trajectory.colliders_x[72, 0], (0.1, 0.45, 0.5), atol=1e-9)  # keyframe at t = 1.2 s
    np.testing.assert_allclose(trajectory.colliders_q[:, 1], np.tile((1.0, 0.0, 0.0, 0.0), (81, 1)), atol=1e-12)


def test_divergence_stops_with_a_diagnosis_and_keeps_earlier_frames(tmp_path):
    scene = load_scene("sphere", ["solver.substeps=2", "output.frames=60", "cloth.resolution=[8, 8]"])
    with pytest.raises(SimulationError) as caught:
        run_scene(scene, tmp_path)
    message = str(caught.value)
    assert "diverged at frame" in message and "particle" in message and "substeps >=" in message
    report = json.loads((tmp_path / "run.json").read_text())
    assert report["status"] == "diverged" and report["error"] == message
    trajectory = read_trajectory(tmp_path / "trajectory.npz")
    assert trajectory.frame_count == report["frames"] < 60
    assert np.isfinite(trajectory.x).all()


def test_inconsistent_scene_is_a_scene_error():
    with pytest.raises(SceneError, match="cloth.pin: pin selector 'i:40'"):
        build_simulation(load_scene("sphere", ["cloth.pin=['i:40']"]))


def test_a_cloth_that_is_no_grid_is_continuum_by_default_under_every_dynamic_solver():
    for solver in ("symplectic_euler", "implicit_euler"):
        sim = build_simulation(load_scene("sphere", ['cloth.shape="disc"', f'solver.name="{solver}"']))
        assert sim.model.spring_count == 0 and sim.model.continuum
    assert build_simulation(load_scene("sphere")).model.spring_count == 11346  # a grid keeps the solver's springs
    with pytest.raises(SceneError, match="springs model needs a grid"):
        build_simulation(load_scene("sphere", ['cloth.shape="disc"', 'cloth.model="springs"']))


def test_a_run_whose_steps_hit_the_iteration_cap_warns_once_naming_the_worst_frame(tmp_path):
    # a denim strip held level: one XPBD sweep a step cannot balance its weight
    overrides = ["solver.name=xpbd", "solver.max_iterations=1", "output.frames=4", "output.formats=['npz']"]
    result = run_scene(load_scene("cantilever", overrides), tmp_path)
    report = json.loads((tmp_path / "run.json").read_text())
    capped = [warning for warning in report["warnings"] if "iteration cap" in warning]
    assert len(capped) == 1 and "worst frame" in capped[0] and capped[0] in result.warnings
    assert sum(report["per_frame"]["capped"]) == report["steps"] and report["per_frame"]["sweeps"] == [1.0] * 4
