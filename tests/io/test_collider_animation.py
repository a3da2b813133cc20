"""A deforming collider's animation read from PC2, MDD and OBJ sequences alike; a missing, short or mismatched
one is one line naming the file and the counts."""

import numpy as np
import pytest

from clothsim.cli.main import main
from clothsim.core.errors import SceneError
from clothsim.io.collider_animation import read_collider_animation
from clothsim.io.pointcache import write_mdd, write_pc2
from clothsim.sim.recording import Animation, Trajectory

TETRAHEDRON = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
FACES = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])


def _samples(count=5):
    return np.stack([TETRAHEDRON * (1 + 0.1 * k) + (0.0, 0.0, 0.05 * k) for k in range(count)]).astype(np.float32)


def _write_obj(path, vertices):
    faces = "".join(f"f {a} {b} {c}\n" for a, b, c in FACES + 1)
    path.write_text("".join(f"v {a} {b} {c}\n" for a, b, c in vertices) + faces)


def _caches(folder, x, fps=30.0):
    """The same samples as PC2, MDD and an OBJ sequence numbered from 1."""
    none = np.zeros((len(x), 0, 3))
    trajectory = Trajectory(x=x, t=np.arange(len(x)) / fps, triangles=FACES.astype(np.int32), x_rest=x[0],
                            uv=np.zeros((len(x[0]), 2)), scene="", colliders_x=none, colliders_q=none[..., :0],
                            bodies_x=none, bodies_q=none[..., :0])  # fmt: skip
    animation = Animation(name="body", trajectory=trajectory, fps=fps, colliders=())
    write_pc2(folder, animation)
    write_mdd(folder, animation)
    for k, sample in enumerate(x):
        _write_obj(folder / f"body_{k + 1:03d}.obj", sample)
    return [str(folder / "body.pc2"), str(folder / "body.mdd"), str(folder / "body_{:03d}.obj")]


def test_pc2_mdd_and_an_obj_sequence_give_the_same_animation(tmp_path):
    x = _samples()
    for path in _caches(tmp_path, x):
        times, positions = read_collider_animation(path, 30.0, 4, 0.1, where="colliders[0]")
        assert times == pytest.approx(np.arange(5) / 30.0, abs=1e-6), path
        assert np.allclose(positions, x, atol=1e-6), path


def test_a_cache_of_another_mesh_or_too_short_for_the_run_is_one_line(tmp_path):
    pc2, _, sequence = _caches(tmp_path, _samples())
    with pytest.raises(SceneError, match=r"colliders\[0\].animation: .*body.pc2 holds 4 vertices per sample but the "
                                         r"rest mesh has 5"):  # fmt: skip
        read_collider_animation(pc2, 30.0, 5, 0.1, where="colliders[0]")
    with pytest.raises(SceneError, match=r"body_001.obj has 4 vertices but the rest mesh has 6"):
        read_collider_animation(sequence, 30.0, 6, 0.1, where="colliders[0]")
    with pytest.raises(SceneError, match=r"ends at t = 0.1333 s but the run lasts 2 s \(5 samples at 30 per second"):
        read_collider_animation(pc2, 30.0, 4, 2.0, where="colliders[0]")


def test_the_command_line_says_what_is_wrong_with_an_animation(tmp_path, capsys):
    _caches(tmp_path, _samples(), fps=60.0)
    _write_obj(tmp_path / "rest.obj", TETRAHEDRON)
    scene = tmp_path / "scene.toml"

    def run(animation):
        scene.write_text(f'[cloth]\nresolution = [4, 4]\n[[colliders]]\ntype = "mesh"\npath = "rest.obj"\n'
                         f'animation = "{animation}"\n[output]\nframes = 2\n')  # fmt: skip
        code = main(["run", str(scene), "--out", str(tmp_path / "out"), "--quiet"])
        return code, capsys.readouterr().err.strip()

    assert run("body.pc2") == (0, "")  # 5 samples at 60 per second cover 2 frames
    code, error = run("missing.pc2")
    assert code == 2 and error.count("\n") == 0 and "colliders[0].animation" in error and "no such point cache" in error
    code, error = run("walk_{:04d}.obj")
    assert code == 2 and "no file" in error and "walk_0000.obj" in error
    code, error = run("body.abc")
    assert code == 2 and "expected a .pc2 or .mdd point cache" in error
