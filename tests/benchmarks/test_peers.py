"""The peers benchmark compares like with like: its NumPy scene is clothsim's default scene, and its reference
step is clothsim's symplectic Euler up to the contact rule."""

import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "benchmarks" / "peers"))
sys.path.insert(0, str(ROOT / "benchmarks"))

from compare import MATCH_FRAME, MATCH_TOLERANCE, compare  # noqa: E402
from engines import clothsim_symplectic  # noqa: E402
from scene import FRAME_DT, build_scene, explicit_substeps, reference_step  # noqa: E402
from step import sphere_scene  # noqa: E402


@pytest.mark.parametrize("n", [5, 16])
def test_the_peers_scene_is_clothsims_default_scene(n):
    scene, model = build_scene(n), sphere_scene(n)
    np.testing.assert_allclose(scene.x, model.x_rest, atol=1e-15)
    np.testing.assert_array_equal(scene.springs, model.springs)
    np.testing.assert_allclose(scene.rest, model.rest_length, rtol=1e-14)
    np.testing.assert_allclose(scene.stiffness, model.stiffness)
    np.testing.assert_allclose(scene.mass, model.mass, rtol=1e-12)


def test_clothsim_and_the_reference_step_move_alike_through_the_first_contact():
    """At the benchmark's check size: frame 20 is 8 frames into contact with the sphere, the gap must stay below
    the comparison's tolerance."""
    scene = build_scene(32)
    substeps = explicit_substeps(32)
    dt = FRAME_DT / substeps
    sim = clothsim_symplectic.make(scene, dt)
    x, v = scene.x.copy(), np.zeros_like(scene.x)
    ours, theirs = [x.copy()], [x.copy()]
    for frame in range(1, MATCH_FRAME + 1):
        for _ in range(substeps):
            sim.step()
            x, v = reference_step(scene, x, v, dt)
        if frame % 10 == 0:
            ours.append(sim.positions().copy())
            theirs.append(x.copy())
    assert theirs[-1][:, 2].max() < 0.71  # the cloth has come down onto the sphere
    result = compare(np.stack(ours), np.stack(theirs), 10, same_math=True)
    assert result["matches"], result["match_gap"]
    assert result["largest_gap"][1] < 1e-9  # before contact the two are the same arithmetic


def test_the_comparison_catches_a_cloth_that_moves_differently():
    scene = build_scene(8)
    snapshots = np.stack([scene.x, scene.x - (0.0, 0.0, 0.1), scene.x - (0.0, 0.0, 0.2)])
    wrong = snapshots.copy()
    wrong[2, 0, 2] += 10 * MATCH_TOLERANCE
    assert compare(snapshots, snapshots, 10, same_math=True)["matches"]
    assert not compare(wrong, snapshots, 10, same_math=True)["matches"]
    fallen = snapshots.copy()
    fallen[2, :, 2] -= 0.05
    assert not compare(fallen, snapshots, 10, same_math=False)["drape_agrees"]
