"""Every writer round-trips: read back with an independent reader and compared with trajectory.npz."""

import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from clothsim.io.animation import AXES_Y_UP
from clothsim.io.pointcache import read_mdd, read_pc2
from clothsim.io.scene import load_scene
from clothsim.io.writers import WRITERS
from clothsim.run import load_animation, run_scene
from tests.builders import growing_ball_scene

VALIDATOR = Path(__file__).parents[1] / "js" / "validate_gltf.js"


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    """The curtain with its sphere moving from frame 12 on: a static floor and an animated collider."""
    out = tmp_path_factory.mktemp("curtain")
    run_scene(load_scene("curtain", ["output.frames=30", "cloth.resolution=[6, 8]"]), out)
    return out, load_animation(out)


def test_usd_points_normals_uvs_time_and_colliders(run):
    from pxr import Usd, UsdGeom

    out, animation = run
    (path,) = WRITERS["usd"](out, animation)
    stage = Usd.Stage.Open(str(path))
    assert UsdGeom.GetStageUpAxis(stage) == "Z" and UsdGeom.GetStageMetersPerUnit(stage) == 1.0
    assert stage.GetTimeCodesPerSecond() == 60.0 and stage.GetFramesPerSecond() == 60.0
    assert stage.GetEndTimeCode() == 30
    cloth = UsdGeom.Mesh(stage.GetPrimAtPath("/World/Cloth"))
    trajectory = animation.trajectory
    for frame in (0, 7, 30):
        np.testing.assert_array_equal(np.array(cloth.GetPointsAttr().Get(frame)), trajectory.x[frame])
        assert len(cloth.GetNormalsAttr().Get(frame)) == len(trajectory.x_rest)
    st = UsdGeom.PrimvarsAPI(cloth).GetPrimvar("st").Get()
    np.testing.assert_allclose(np.array(st), trajectory.uv, atol=1e-7)
    assert list(cloth.GetFaceVertexIndicesAttr().Get()) == trajectory.triangles.ravel().tolist()
    sphere = UsdGeom.Xformable(stage.GetPrimAtPath("/World/Colliders/sphere_0"))
    for frame in (0, 20, 30):
        matrix = np.array(sphere.ComputeLocalToWorldTransform(frame))
        np.testing.assert_allclose(matrix[3, :3], trajectory.colliders_x[frame, 0], atol=1e-9)
    assert stage.GetPrimAtPath("/World/Colliders/plane_1").IsValid()
    for name in ("usda", "usdz"):
        (other,) = WRITERS[name](out, animation)
        reopened_stage = Usd.Stage.Open(str(other))  # keep the stage alive while reading its prims
        reopened = UsdGeom.Mesh(reopened_stage.GetPrimAtPath("/World/Cloth"))
        np.testing.assert_array_equal(np.array(reopened.GetPointsAttr().Get(12)), trajectory.x[12])


def test_glb_morph_targets_weights_y_up_and_colliders(run):
    import pygltflib

    out, animation = run
    (path,) = WRITERS["glb"](out, animation)
    gltf = pygltflib.GLTF2().load(str(path))
    blob = gltf.binary_blob()

    def read(index):
        accessor = gltf.accessors[index]
        view = gltf.bufferViews[accessor.bufferView]
        width = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}[accessor.type]
        dtype = np.float32 if accessor.componentType == 5126 else np.uint32
        data = np.frombuffer(blob, dtype, accessor.count * width, view.byteOffset + (accessor.byteOffset or 0))
        return data.reshape(accessor.count, width) if width > 1 else data

    trajectory = animation.trajectory
    primitive = gltf.meshes[0].primitives[0]
    base = read(primitive.attributes.POSITION)
    y_up = trajectory.x.astype(np.float64) @ AXES_Y_UP.T
    np.testing.assert_allclose(base, y_up[0], atol=1e-6)
    for frame in (1, 15, 30):
        moved = base + read(primitive.targets[frame - 1]["POSITION"])
        np.testing.assert_allclose(moved, y_up[frame], atol=1e-5)
    sampler = gltf.animations[0].samplers[0]
    times, weights = read(sampler.input), read(sampler.output).reshape(31, 30)
    np.testing.assert_allclose(times, trajectory.t, atol=1e-6)
    assert np.array_equal(weights[0], np.zeros(30)) and weights[15, 14] == 1.0 and weights[15].sum() == 1.0
    assert gltf.accessors[primitive.attributes.POSITION].min is not None
    # the moving sphere: a translation channel, Y up
    sphere_node = next(k for k, node in enumerate(gltf.nodes) if node.name == "sphere_0")
    channel = next(
        c for c in gltf.animations[0].channels if c.target.node == sphere_node and c.target.path == "translation"
    )
    translation = read(gltf.animations[0].samplers[channel.sampler].output)
    np.testing.assert_allclose(translation, trajectory.colliders_x[:, 0] @ AXES_Y_UP.T, atol=1e-6)
    assert np.array_equal(read(primitive.indices), trajectory.triangles.ravel())


def test_glb_passes_the_khronos_validator(run):
    node = shutil.which("node")
    if node is None or not (VALIDATOR.parent / "node_modules" / "gltf-validator").exists():
        pytest.skip("needs node and `npm ci --prefix tests/js` (make test does both)")
    out, animation = run
    (path,) = WRITERS["glb"](out, animation)
    report = json.loads(
        subprocess.run([node, str(VALIDATOR), str(path)], capture_output=True, text=True, check=True).stdout
    )
    assert report["errors"] == 0 and report["warnings"] == 0, report["messages"][:5]


def test_alembic_positions_y_up_and_clockwise(run):
    from alembic3d import Abc, AbcGeom

    out, animation = run
    (path,) = WRITERS["abc"](out, animation)
    top = Abc.IArchive(str(path)).getTop()
    names = [top.getChild(k).getName() for k in range(top.getNumChildren())]
    assert names == ["cloth", "sphere_0", "plane_1"]
    schema = AbcGeom.IPolyMesh(top, "cloth").getSchema()
    trajectory = animation.trajectory
    assert schema.getNumSamples() == 31
    for frame in (0, 30):
        sample = schema.getValue(Abc.ISampleSelector(frame))
        positions = np.array([tuple(p) for p in sample.getPositions()])
        np.testing.assert_allclose(positions, trajectory.x[frame].astype(np.float64) @ AXES_Y_UP.T, atol=1e-6)
    faces = np.array(list(schema.getValue(Abc.ISampleSelector(0)).getFaceIndices())).reshape(-1, 3)
    assert np.array_equal(faces, trajectory.triangles[:, [0, 2, 1]])
    assert AbcGeom.IPolyMesh(top, "sphere_0").getSchema().getNumSamples() == 31
    assert AbcGeom.IPolyMesh(top, "plane_1").getSchema().getNumSamples() == 1


def test_point_caches_round_trip(run):
    out, animation = run
    trajectory = animation.trajectory
    pc2, rest = WRITERS["pc2"](out, animation)
    np.testing.assert_array_equal(read_pc2(pc2), trajectory.x)
    mdd, _ = WRITERS["mdd"](out, animation)
    times, positions = read_mdd(mdd)
    np.testing.assert_array_equal(positions, trajectory.x)
    np.testing.assert_allclose(times, trajectory.t, atol=1e-6)
    assert mdd.read_bytes()[:4] == np.array([31], ">i4").tobytes()  # big-endian frame count
    vertices = [line.split()[1:] for line in rest.read_text().splitlines() if line.startswith("v ")]
    np.testing.assert_allclose(np.array(vertices, dtype=float), trajectory.x[0], atol=1e-6)


def test_export_command(run, tmp_path, capsys):
    from clothsim.cli.main import main

    out, _ = run
    assert main(["export", str(out), "--format", "glb", "--format", "pc2", "--out", str(tmp_path)]) == 0
    assert (tmp_path / "curtain.glb").is_file() and (tmp_path / "curtain.pc2").is_file()
    capsys.readouterr()
    assert main(["export", str(out), "--format", "fbx"]) == 2
    assert "--format fbx: unknown format" in capsys.readouterr().err
    assert main(["export", str(tmp_path / "nothing"), "--format", "glb"]) == 2
    assert "no such file: give the folder of a finished run" in capsys.readouterr().err


@pytest.fixture(scope="module")
def body_run(tmp_path_factory):
    """torus_drop, short and coarse: a falling rigid sphere besides the static colliders."""
    out = tmp_path_factory.mktemp("torus_drop")
    run_scene(load_scene("torus_drop", ["output.frames=20", "cloth.resolution=[8, 8]", "solver.substeps=10"]), out)
    return out, load_animation(out)


def test_rigid_bodies_export_as_moving_meshes(body_run):
    import pygltflib
    from pxr import Usd, UsdGeom

    out, animation = body_run
    trajectory = animation.trajectory
    assert trajectory.bodies_x.shape == (21, 1, 3) and trajectory.bodies_q.shape == (21, 1, 4)
    assert trajectory.bodies_x[20, 0, 2] < trajectory.bodies_x[0, 0, 2] - 0.1  # it fell
    (path,) = WRITERS["usda"](out, animation)
    stage = Usd.Stage.Open(str(path))
    body = UsdGeom.Xformable(stage.GetPrimAtPath("/World/Colliders/body_sphere_0"))
    for frame in (0, 10, 20):
        matrix = np.array(body.ComputeLocalToWorldTransform(frame))
        np.testing.assert_allclose(matrix[3, :3], trajectory.bodies_x[frame, 0], atol=1e-9)
    (glb,) = WRITERS["glb"](out, animation)
    gltf = pygltflib.GLTF2().load(str(glb))
    assert any(node.name == "body_sphere_0" for node in gltf.nodes)
    node = shutil.which("node")
    if node is not None and (VALIDATOR.parent / "node_modules" / "gltf-validator").exists():
        done = subprocess.run([node, str(VALIDATOR), str(glb)], capture_output=True, text=True, check=True)
        report = json.loads(done.stdout)
        assert report["errors"] == 0 and report["warnings"] == 0, report["messages"][:5]


@pytest.fixture(scope="module")
def deforming_run(tmp_path_factory):
    """A ball growing past a small falling sheet (``tests.builders.growing_ball_scene``), and its expected vertices."""
    folder = tmp_path_factory.mktemp("deforming")
    scene, expected = growing_ball_scene(folder)
    run_scene(load_scene(str(scene)), folder / "run")
    return folder / "run", load_animation(folder / "run"), expected


def test_a_deforming_collider_exports_its_shape_at_every_frame(deforming_run):
    """USD time-samples its points, glTF morphs it (and passes the Khronos validator), Alembic writes a sample
    per frame: each read back equal to the cache at that frame's time."""
    import pygltflib
    from alembic3d import Abc, AbcGeom
    from pxr import Usd, UsdGeom

    out, animation, expected = deforming_run
    assert not animation.is_static[0]
    (path,) = WRITERS["usda"](out, animation)
    stage = Usd.Stage.Open(str(path))
    ball = UsdGeom.Mesh(stage.GetPrimAtPath("/World/Colliders/mesh_0"))
    for frame in (0, 3, 6):
        np.testing.assert_allclose(np.array(ball.GetPointsAttr().Get(frame)), expected[frame], atol=1e-6)
        np.testing.assert_allclose(np.array(ball.ComputeLocalToWorldTransform(frame)), np.eye(4), atol=1e-12)

    (glb,) = WRITERS["glb"](out, animation)
    gltf = pygltflib.GLTF2().load(str(glb))
    blob = gltf.binary_blob()

    def read(index):
        accessor = gltf.accessors[index]
        view = gltf.bufferViews[accessor.bufferView]
        width = {"SCALAR": 1, "VEC3": 3}[accessor.type]
        data = np.frombuffer(blob, np.float32, accessor.count * width, view.byteOffset + (accessor.byteOffset or 0))
        return data.reshape(accessor.count, width) if width > 1 else data

    node = next(k for k, n in enumerate(gltf.nodes) if n.name == "mesh_0")
    primitive = gltf.meshes[gltf.nodes[node].mesh].primitives[0]
    base = read(primitive.attributes.POSITION)
    y_up = expected @ AXES_Y_UP.T
    np.testing.assert_allclose(base, y_up[0], atol=1e-6)
    for frame in (3, 6):
        np.testing.assert_allclose(base + read(primitive.targets[frame - 1]["POSITION"]), y_up[frame], atol=1e-6)
    channel = next(c for c in gltf.animations[0].channels if c.target.node == node and c.target.path == "weights")
    weights = read(gltf.animations[0].samplers[channel.sampler].output).reshape(7, 6)
    np.testing.assert_array_equal(weights, np.eye(7)[:, 1:])  # frame k shows target k - 1 alone
    node_js = shutil.which("node")
    if node_js is not None and (VALIDATOR.parent / "node_modules" / "gltf-validator").exists():
        done = subprocess.run([node_js, str(VALIDATOR), str(glb)], capture_output=True, text=True, check=True)
        report = json.loads(done.stdout)
        assert report["errors"] == 0 and report["warnings"] == 0, report["messages"][:5]

    (abc,) = WRITERS["abc"](out, animation)
    schema = AbcGeom.IPolyMesh(Abc.IArchive(str(abc)).getTop(), "mesh_0").getSchema()
    assert schema.getNumSamples() == 7
    for frame in (0, 6):
        positions = np.array([tuple(p) for p in schema.getValue(Abc.ISampleSelector(frame)).getPositions()])
        np.testing.assert_allclose(positions, y_up[frame], atol=1e-6)
