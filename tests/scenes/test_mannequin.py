"""The mannequin the garment scenes dress (scripts/make_mannequin.py): a closed body whose three point caches and
Alembic walk list its vertices in the rest mesh's order, and whose animations move the parts they name."""

from pathlib import Path

import numpy as np
import pytest
import trimesh

from clothsim.io.animated_mesh import read_animated_mesh
from clothsim.io.collider_animation import read_collider_animation
from clothsim.io.mesh import read_mesh_in_file_order

MESHES = Path(__file__).parents[2] / "src" / "clothsim" / "scenes" / "meshes"
FPS, DURATION = 30.0, 3.0


@pytest.fixture(scope="module")
def rest():
    return read_mesh_in_file_order(str(MESHES / "mannequin.obj"))


def clip(name, rest):
    return read_collider_animation(str(MESHES / f"mannequin_{name}.pc2"), FPS, len(rest[0]), DURATION,
                                   where="colliders[0]")  # fmt: skip


def test_the_body_is_closed_and_human_sized(rest):
    vertices, triangles = rest
    body = trimesh.Trimesh(vertices, triangles, process=False)
    assert body.is_watertight and body.is_winding_consistent
    assert 0.05 < body.volume < 0.08  # m^3: a 60-80 kg body; positive: the faces point out
    assert body.bounds[0, 2] == pytest.approx(0.0, abs=0.005) and body.bounds[1, 2] == pytest.approx(1.78, abs=0.02)


@pytest.mark.parametrize("name", ["idle", "walk", "raise_arms"])
def test_each_cache_starts_at_the_rest_pose_and_lasts_three_seconds(rest, name):
    times, positions = clip(name, rest)
    assert len(times) == 91 and times[-1] == pytest.approx(DURATION)
    np.testing.assert_allclose(positions[0], rest[0], atol=1e-5)


def test_the_walk_swings_the_legs_and_the_raised_arms_end_above_the_head(rest):
    vertices = rest[0]
    _, walk = clip("walk", rest)
    feet = vertices[:, 2] < 0.1
    reach = np.abs(walk[:, feet, 1] - vertices[feet, 1]).max(axis=1)
    assert reach[: int(0.5 * FPS)].max() < 1e-3  # standing still for half a second
    assert reach.max() > 0.2  # then a foot swings 20 cm or more forward or back
    _, arms = clip("raise_arms", rest)
    assert arms[-1, :, 2].max() > vertices[:, 2].max() + 0.15  # the hands above the head
    head = vertices[:, 2] > 1.55
    np.testing.assert_allclose(arms[-1, head], vertices[head], atol=1e-3)  # the head stays where it was


def test_the_alembic_walk_is_the_point_cache_walk(rest):
    triangles, times, positions = read_animated_mesh(str(MESHES / "mannequin_walk.abc"), "/body", where="colliders[0]")
    _, walk = clip("walk", rest)
    np.testing.assert_array_equal(triangles, rest[1])
    assert times == pytest.approx(np.arange(91) / FPS, abs=1e-9)
    np.testing.assert_allclose(positions, walk, atol=1e-6)
