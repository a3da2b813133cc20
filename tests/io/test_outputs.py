import numpy as np
import pytest

from clothsim.geometry.grid import build_grid
from clothsim.geometry.mesh import vertex_normals
from clothsim.io.atomic import atomic_write
from clothsim.io.obj import write_obj_sequence
from clothsim.io.trajectory import read_trajectory, write_trajectory
from clothsim.sim.recording import Animation, Trajectory


def small_trajectory():
    mesh = build_grid((3, 4), (1.0, 2.0), rotation=(20.0, 0.0, 0.0))
    x = np.stack([mesh.x, mesh.x + (0.0, 0.0, -0.5)]).astype(np.float32)
    return Trajectory(
        x=x, t=np.array([0.0, 0.1]), triangles=mesh.triangles, x_rest=mesh.x, uv=mesh.uv, scene="a = 1\n",
        colliders_x=np.zeros((2, 1, 3)), colliders_q=np.tile((1.0, 0.0, 0.0, 0.0), (2, 1, 1)),
        bodies_x=np.zeros((2, 0, 3)), bodies_q=np.zeros((2, 0, 4)),
    )  # fmt: skip


def test_atomic_write_keeps_the_old_file_when_writing_fails(tmp_path):
    target = tmp_path / "out.txt"
    target.write_text("old")
    with pytest.raises(RuntimeError):
        with atomic_write(target) as stream:
            stream.write("half")
            raise RuntimeError("interrupted")
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["out.txt"]


def test_trajectory_round_trip(tmp_path):
    original = small_trajectory()
    back = read_trajectory(write_trajectory(tmp_path / "trajectory.npz", original))
    assert back.x.dtype == np.float32 and back.triangles.dtype == np.int32
    assert np.array_equal(back.x, original.x) and back.scene == "a = 1\n" and back.frame_count == 1


def read_obj(path):
    v, vt, vn, faces = [], [], [], []
    for line in path.read_text().splitlines():
        head, *rest = line.split()
        if head == "v":
            v.append([float(c) for c in rest])
        elif head == "vt":
            vt.append([float(c) for c in rest])
        elif head == "vn":
            vn.append([float(c) for c in rest])
        elif head == "f":
            faces.append([[int(i) - 1 for i in corner.split("/")] for corner in rest])
    return np.array(v), np.array(vt), np.array(vn), np.array(faces)


def test_obj_sequence_positions_uvs_normals_and_faces(tmp_path):
    trajectory = small_trajectory()
    paths = write_obj_sequence(tmp_path, Animation(name="small", trajectory=trajectory, fps=10.0, colliders=()))
    assert [p.name for p in paths] == ["frame_0000.obj", "frame_0001.obj"]
    v, vt, vn, faces = read_obj(paths[1])
    np.testing.assert_allclose(v, trajectory.x[1], atol=1e-6)
    np.testing.assert_allclose(vt, trajectory.uv, atol=1e-6)
    np.testing.assert_allclose(vn, vertex_normals(trajectory.x[1].astype(float), trajectory.triangles), atol=1e-6)
    assert np.array_equal(faces[:, :, 0], trajectory.triangles) and np.all(faces[:, :, 0] == faces[:, :, 2])


def test_npz_members_carry_a_fixed_date_so_files_repeat_byte_for_byte(tmp_path):
    import zipfile

    path = write_trajectory(tmp_path / "trajectory.npz", small_trajectory())
    with zipfile.ZipFile(path) as archive:
        assert {member.date_time for member in archive.infolist()} == {(1980, 1, 1, 0, 0, 0)}
        assert all(member.compress_type == zipfile.ZIP_DEFLATED for member in archive.infolist())
