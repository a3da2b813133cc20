"""A deforming collider's animation read from PC2, MDD, OBJ sequences, Alembic and USD alike; a missing, short or
mismatched one is one line naming the file and the counts."""

import numpy as np
import pytest

from clothsim.cli.main import main
from clothsim.core.errors import SceneError
from clothsim.io.alembic import write_alembic
from clothsim.io.animated_mesh import read_animated_mesh
from clothsim.io.collider_animation import read_collider_animation
from clothsim.io.pointcache import write_mdd, write_pc2
from clothsim.io.usd import write_usd
from clothsim.sim.recording import Animation, Trajectory

TETRAHEDRON = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
FACES = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])


def _samples(count=5):
    return np.stack([TETRAHEDRON * (1 + 0.1 * k) + (0.0, 0.0, 0.05 * k) for k in range(count)]).astype(np.float32)


def _write_obj(path, vertices):
    faces = "".join(f"f {a} {b} {c}\n" for a, b, c in FACES + 1)
    path.write_text("".join(f"v {a} {b} {c}\n" for a, b, c in vertices) + faces)


def _caches(folder, x, fps=30.0):
    """The same samples as PC2, MDD and an OBJ sequence numbered from 1, and as Alembic and USD (body.abc, body.usda,
    the animated mesh being the exports' cloth)."""
    none = np.zeros((len(x), 0, 3))
    trajectory = Trajectory(x=x, t=np.arange(len(x)) / fps, triangles=FACES.astype(np.int32), x_rest=x[0],
                            uv=np.zeros((len(x[0]), 2)), scene="", colliders_x=none, colliders_q=none[..., :0],
                            bodies_x=none, bodies_q=none[..., :0])  # fmt: skip
    animation = Animation(name="body", trajectory=trajectory, fps=fps, colliders=())
    write_pc2(folder, animation)
    write_mdd(folder, animation)
    for k, sample in enumerate(x):
        _write_obj(folder / f"body_{k + 1:03d}.obj", sample)
    write_alembic(folder, animation)
    write_usd(folder, animation, suffix=".usda")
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


@pytest.mark.parametrize("suffix, header", [("pc2", 32), ("mdd", 8)])
def test_a_cache_cut_short_says_how_many_bytes_it_has_and_needs(tmp_path, suffix, header):
    """A file shorter than its header announces (a copy stopped part way) is one line with both sizes."""
    _caches(tmp_path, _samples())
    whole = (tmp_path / f"body.{suffix}").read_bytes()
    cut = tmp_path / f"cut.{suffix}"
    cut.write_bytes(whole[:-12])  # the last point of the last sample missing
    with pytest.raises(SceneError, match=rf"cut.{suffix}: cannot read point cache: cut short: the file has "
                                         rf"{len(whole) - 12} bytes, its 5 (samples|frames) of 4 points need "
                                         rf"{len(whole)}"):  # fmt: skip
        read_collider_animation(str(cut), 30.0, 4, 0.1, where="colliders[0]")
    cut.write_bytes(whole[: header - 2])  # a PC2's first 12 bytes say what it is
    with pytest.raises(SceneError, match=rf"cut short: the file has {header - 2} bytes, its header needs {header}$"):
        read_collider_animation(str(cut), 30.0, 4, 0.1, where="colliders[0]")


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


def test_alembic_and_usd_give_the_animation_the_point_caches_give(tmp_path):
    x = _samples()
    _caches(tmp_path, x)
    for path, name in ((tmp_path / "body.abc", "/cloth"), (tmp_path / "body.usda", "/World/Cloth")):
        triangles, times, positions = read_animated_mesh(str(path), None, where="colliders[0]")
        assert times == pytest.approx(np.arange(5) / 30.0, abs=1e-9), path
        np.testing.assert_allclose(positions, x, atol=1e-6, err_msg=str(path))
        np.testing.assert_array_equal(triangles, FACES)  # counter-clockwise again
        assert read_animated_mesh(str(path), name, where="colliders[0]")[2].shape == (5, 4, 3)


def test_usd_up_axis_units_and_a_moving_parent_are_applied(tmp_path):
    from pxr import Gf, Usd, UsdGeom, Vt

    stage = Usd.Stage.CreateNew(str(tmp_path / "y_up.usda"))
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.y)
    UsdGeom.SetStageMetersPerUnit(stage, 0.01)  # centimetres
    stage.SetTimeCodesPerSecond(24.0)
    parent = UsdGeom.Xform.Define(stage, "/Rig")
    move = parent.AddTranslateOp()
    move.Set(Gf.Vec3d(0.0, 0.0, 0.0), 0.0)
    move.Set(Gf.Vec3d(100.0, 50.0, 0.0), 24.0)  # 1 m along x and 0.5 m up (y) in one second
    mesh = UsdGeom.Mesh.Define(stage, "/Rig/Body")
    mesh.CreateFaceVertexCountsAttr(Vt.IntArray([4]))
    mesh.CreateFaceVertexIndicesAttr(Vt.IntArray([0, 1, 2, 3]))
    square = np.array([[0, 0, 0], [100, 0, 0], [100, 0, -100], [0, 0, -100]], dtype=np.float32)  # y up: a floor
    for code in (0.0, 24.0):
        mesh.CreatePointsAttr().Set(Vt.Vec3fArray.FromNumpy(square), code)
    stage.GetRootLayer().Save()
    triangles, times, positions = read_animated_mesh(str(tmp_path / "y_up.usda"), "/Rig/Body", where="colliders[0]")
    assert times.tolist() == [0.0, 1.0]
    z_up = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=np.float64)  # y up's -z is z up's +y
    np.testing.assert_allclose(positions[0], z_up, atol=1e-9)
    np.testing.assert_allclose(positions[1], z_up + (1.0, 0.0, 0.5), atol=1e-9)
    np.testing.assert_array_equal(triangles, [[0, 1, 2], [0, 2, 3]])
    normal = np.cross(*(positions[0][triangles[0, 1:]] - positions[0][triangles[0, 0]]))
    assert normal[2] > 0  # a floor's face faces up in both frames


def test_alembic_moving_parent_transform_is_applied(tmp_path):
    import importlib

    from alembic3d import Abc, AbcCoreAbstract, AbcGeom

    imath = next(importlib.import_module(name) for name in ("imath", "alembic3d.imath", "Imath")
                 if importlib.util.find_spec(name.split(".")[0]))  # fmt: skip
    archive = Abc.OArchive(str(tmp_path / "rig.abc"))
    sampling = archive.addTimeSampling(AbcCoreAbstract.TimeSampling(0.5, 0.0))
    rig = AbcGeom.OXform(archive.getTop(), "rig", sampling)
    body = AbcGeom.OPolyMesh(rig, "body", sampling)
    positions = imath.V3fArray(3)
    for k, (a, b, c) in enumerate([(0, 0, 0), (0, 0, -1), (1, 0, 0)]):  # clockwise from +y: up in Y up
        positions[k] = imath.V3f(a, b, c)
    indices, counts = imath.IntArray(3), imath.IntArray(1)
    for k, value in enumerate([0, 1, 2]):
        indices[k] = value
    counts[0] = 3
    for shift in (0.0, 2.0):
        sample = AbcGeom.XformSample()
        sample.setTranslation(imath.V3d(shift, shift, 0.0))
        rig.getSchema().set(sample)
        body.getSchema().set(AbcGeom.OPolyMeshSchemaSample(positions, indices, counts))
    del rig, body, archive
    triangles, times, x = read_animated_mesh(str(tmp_path / "rig.abc"), "/rig/body", where="colliders[0]")
    assert times.tolist() == [0.0, 0.5]
    np.testing.assert_allclose(x[0], [[0, 0, 0], [0, 1, 0], [1, 0, 0]], atol=1e-6)
    np.testing.assert_allclose(x[1], x[0] + (2.0, 0.0, 2.0), atol=1e-6)  # y up's y is z up's z
    assert np.cross(*(x[0][triangles[0, 1:]] - x[0][triangles[0, 0]]))[2] > 0  # its front, up in Y up, up in Z up


def test_an_alembic_or_usd_collider_that_names_no_mesh_is_one_line(tmp_path, capsys):
    _caches(tmp_path, _samples(), fps=60.0)
    scene = tmp_path / "scene.toml"

    def run(keys, frames=2):
        scene.write_text(f'[cloth]\nresolution = [4, 4]\n[[colliders]]\ntype = "mesh"\n{keys}\n[output]\n'
                         f'frames = {frames}\n')  # fmt: skip
        code = main(["run", str(scene), "--out", str(tmp_path / "out"), "--quiet"])
        return code, capsys.readouterr().err.strip()

    assert run('path = "body.abc"') == (0, "")
    assert run('path = "body.usda"\nobject = "/World/Cloth"') == (0, "")
    code, error = run('path = "body.abc"\nobject = "/body"')
    assert code == 2 and error.count("\n") == 0 and "colliders[0].object:" in error and "has no mesh '/body'" in error
    assert "(it has /cloth)" in error
    code, error = run('path = "body.abc"\nanimation = "body.pc2"')
    assert code == 2 and "carries its own animation; leave animation out" in error
    code, error = run('path = "body.usda"', frames=30)
    assert code == 2 and "ends at t = 0.06667 s but the run lasts" in error
