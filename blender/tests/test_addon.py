"""Bake in Blender, as a user would: the result lies on the collider, matches the command line, plays frame k at
frame k, and a bad setting is one report line."""

import subprocess
import sys
import tomllib
from types import SimpleNamespace

import bpy
import numpy as np
import pytest
from conftest import PYTHON

RADIUS, TOP = 0.3, 0.6  # the sphere under the cloth [m]


def _select(*objects, active):
    for obj in bpy.context.scene.objects:
        obj.select_set(obj in objects)
    bpy.context.view_layer.objects.active = active


def _plane(cuts: int, z: float):
    bpy.ops.mesh.primitive_plane_add(size=1.0, location=(0.0, 0.0, z))
    cloth = bpy.context.active_object
    bpy.ops.object.mode_set(mode="EDIT")
    bpy.ops.mesh.subdivide(number_cuts=cuts)
    bpy.ops.object.mode_set(mode="OBJECT")
    return cloth


def _world(obj, frame: int) -> np.ndarray:
    """The object's evaluated vertices in the world at ``frame``."""
    bpy.context.scene.frame_set(frame)
    mesh = obj.evaluated_get(bpy.context.evaluated_depsgraph_get()).data
    co = np.empty(len(mesh.vertices) * 3, dtype=np.float32)
    mesh.vertices.foreach_get("co", co)
    matrix = np.array(obj.matrix_world)
    return co.reshape(-1, 3) @ matrix[:3, :3].T + matrix[:3, 3]


def _folder(scene, cloth):
    return bpy.path.abspath(scene.clothsim.directory) + "/" + cloth.name


def test_a_cloth_baked_over_a_sphere_lies_on_it_and_matches_the_command_line(scene, tmp_path):
    bpy.ops.mesh.primitive_uv_sphere_add(radius=RADIUS, location=(0.0, 0.0, RADIUS))
    sphere = bpy.context.active_object
    cloth = _plane(30, TOP + 0.08)
    cloth.location.x = 0.02  # off-centre, and the cache must undo the object's transform
    cloth.rotation_euler.z = 0.3
    assert len(cloth.data.vertices) == 32 * 32
    start = _world(cloth, 1)
    _select(sphere, cloth, active=cloth)
    assert bpy.ops.clothsim.bake() == {"FINISHED"}

    modifier = cloth.modifiers[0]
    assert modifier.type == "MESH_CACHE" and modifier.cache_format == "PC2"
    thickness = cloth.clothsim.thickness
    last = _world(cloth, scene.frame_end)
    distance = np.linalg.norm(last - (0.0, 0.0, RADIUS), axis=1) - RADIUS
    assert distance.min() > -thickness and distance.min() < 3 * thickness  # on the sphere, not in it
    assert (last[:, 2] < start[:, 2].min() - 0.01).all()  # nothing left where it started

    folder = _folder(scene, cloth)
    written = tomllib.loads(open(f"{folder}/scene.toml").read())
    assert written["colliders"][0]["type"] == "sphere"  # a UV sphere collides as the exact sphere
    plain = tmp_path / "plain"
    subprocess.run([PYTHON, "-m", "clothsim", "run", f"{folder}/scene.toml", "--out", str(plain), "--quiet"],
                   check=True, capture_output=True)  # fmt: skip
    x = np.load(plain / "trajectory.npz")["x"]
    assert x.shape == (61, 32 * 32, 3)
    assert np.abs(last - x[-1]).max() < 1e-5
    assert np.abs(_world(cloth, 21) - x[20]).max() < 1e-5  # frame start + k shows clothsim's frame k
    assert np.abs(_world(cloth, 1) - start).max() < 1e-5


def test_a_keyframed_collider_moves_in_the_scene_and_a_rigid_body_comes_back_as_keyframes(scene):
    scene.frame_end = 16
    bpy.ops.mesh.primitive_cube_add(size=0.2, location=(0.0, 0.0, 0.2))
    box = bpy.context.active_object
    box.keyframe_insert("location", frame=1)
    box.keyframe_insert("rotation_euler", frame=1)
    box.location.x = 0.3
    box.rotation_euler.z = 0.5
    box.keyframe_insert("location", frame=16)
    box.keyframe_insert("rotation_euler", frame=16)
    bpy.ops.mesh.primitive_uv_sphere_add(radius=0.05, location=(0.0, 0.0, 0.6))
    ball = bpy.context.active_object
    ball.clothsim.role, ball.clothsim.mass = "BODY", 0.2
    cloth = _plane(6, 0.5)
    _select(box, cloth, active=cloth)
    assert bpy.ops.clothsim.bake() == {"FINISHED"}

    written = tomllib.loads(open(f"{_folder(scene, cloth)}/scene.toml").read())
    keys = written["colliders"][0]["keyframes"]
    assert written["colliders"][0]["type"] == "box" and len(keys) == 16
    for frame in (1, 8, 16):
        scene.frame_set(frame)
        key = keys[frame - 1]
        assert key["t"] == pytest.approx((frame - 1) / 60)
        assert np.allclose(key["center"], box.matrix_world.translation, atol=1e-6)
        assert key["rotation"][2] == pytest.approx(np.degrees(box.rotation_euler.z), abs=1e-4)
    body = written["bodies"][0]
    assert body["type"] == "sphere" and body["mass"] == pytest.approx(0.2) and body["radius"] == pytest.approx(0.05)

    trajectory = np.load(f"{_folder(scene, cloth)}/run/trajectory.npz")
    for frame in (1, 10, 16):
        scene.frame_set(frame)
        assert np.allclose(ball.matrix_world.translation, trajectory["bodies_x"][frame - 1, 0], atol=1e-5)
    assert trajectory["bodies_x"][-1, 0, 2] < 0.6 - 0.01  # it fell

    scene.clothsim.tolerance = 1e-4
    assert bpy.ops.clothsim.bake() == {"FINISHED"}  # again: from the same start, over the last bake's keyframes
    written = tomllib.loads(open(f"{_folder(scene, cloth)}/scene.toml").read())
    assert written["bodies"][0]["center"] == pytest.approx([0.0, 0.0, 0.6], abs=1e-6) and len(cloth.modifiers) == 1
    assert written["solver"]["tolerance"] == pytest.approx(1e-4)
    scene.frame_set(1)
    assert np.allclose(ball.matrix_world.translation, (0.0, 0.0, 0.6), atol=1e-6)

    assert bpy.ops.clothsim.clear() == {"FINISHED"}
    assert not cloth.modifiers and ball.animation_data.action is None
    assert np.allclose(ball.matrix_world.translation, (0.0, 0.0, 0.6))


def test_pins_from_a_vertex_group_hold_their_vertices(scene):
    scene.frame_end = 11
    cloth = _plane(4, 1.0)
    group = cloth.vertex_groups.new(name="top")
    held = [v.index for v in cloth.data.vertices if v.co.y > 0.49]
    group.add(held, 1.0, "REPLACE")
    cloth.clothsim.pin_group = "top"
    _select(cloth, active=cloth)
    start = _world(cloth, 1)
    assert bpy.ops.clothsim.bake() == {"FINISHED"}
    last = _world(cloth, scene.frame_end)
    free = np.setdiff1d(np.arange(len(start)), held)
    assert np.abs(last[held] - start[held]).max() < 1e-6 and (last[free, 2] < start[free, 2] - 1e-3).all()


def _report(error: RuntimeError) -> str:
    text = str(error).strip()
    assert "\n" not in text and "Traceback" not in text
    return text


def test_a_cloth_without_faces_is_one_report_line(scene):
    mesh = bpy.data.meshes.new("edges")
    mesh.from_pydata([(0, 0, 0), (1, 0, 0)], [(0, 1)], [])
    obj = bpy.data.objects.new("Edges", mesh)
    scene.collection.objects.link(obj)
    _select(obj, active=obj)
    with pytest.raises(RuntimeError) as raised:
        bpy.ops.clothsim.bake()
    assert "the cloth 'Edges' has no faces" in _report(raised.value)


def test_an_active_collider_is_not_baked_as_cloth(scene):
    cloth = _plane(2, 1.0)
    cloth.clothsim.role = "COLLIDER"
    _select(cloth, active=cloth)
    with pytest.raises(RuntimeError) as raised:
        bpy.ops.clothsim.bake()
    assert "is marked as a collider: make the cloth the active object" in _report(raised.value)


def test_clothsim_s_own_error_is_one_report_line(scene):
    cloth = _plane(2, 1.0)
    _select(cloth, active=cloth)
    scene.clothsim.overrides = "cloth.stiffnes=3"
    with pytest.raises(RuntimeError) as raised:
        bpy.ops.clothsim.bake()
    text = _report(raised.value)
    assert "clothsim: error:" in text and "stiffnes" in text and not cloth.modifiers


@pytest.mark.parametrize(
    ("add", "shape"),
    [(bpy.ops.mesh.primitive_plane_add, "PLANE"), (bpy.ops.mesh.primitive_uv_sphere_add, "SPHERE"),
     (bpy.ops.mesh.primitive_cube_add, "BOX"), (bpy.ops.mesh.primitive_cylinder_add, "CYLINDER"),
     (bpy.ops.mesh.primitive_monkey_add, "MESH"), (bpy.ops.mesh.primitive_ico_sphere_add, "SPHERE")],
)  # fmt: skip
def test_blender_s_primitives_are_recognised_as_clothsim_s_shapes(addon, scene, add, shape):
    from bl_ext.user_default.clothsim_blender.shapes import recognise

    add()
    obj = bpy.context.active_object
    co = np.array([v.co[:] for v in obj.data.vertices])
    assert recognise(co) == shape
    if shape == "SPHERE":
        assert recognise(co * (1.0, 1.0, 2.0)) == "MESH"  # an ellipsoid is no sphere
    if shape == "BOX":
        bpy.ops.object.mode_set(mode="EDIT")
        bpy.ops.mesh.subdivide(number_cuts=3)
        bpy.ops.object.mode_set(mode="OBJECT")
        assert recognise(np.array([v.co[:] for v in obj.data.vertices]) * (2.0, 1.0, 0.5)) == "BOX"


def test_a_deforming_collider_goes_to_clothsim_as_a_point_cache_and_the_cloth_lands_on_its_last_shape(scene):
    scene.frame_end = 31
    bpy.ops.mesh.primitive_uv_sphere_add(radius=0.1, location=(0.0, 0.0, 0.2))
    ball = bpy.context.active_object
    ball.shape_key_add(name="Basis")
    grown = ball.shape_key_add(name="grown")
    for point in grown.data:
        point.co *= 2.0  # a radius of 0.2 m
    grown.value = 0.0
    grown.keyframe_insert("value", frame=1)
    grown.value = 1.0
    grown.keyframe_insert("value", frame=11)
    cloth = _plane(12, 0.35)
    _select(ball, cloth, active=cloth)
    assert bpy.ops.clothsim.bake() == {"FINISHED"}

    folder = _folder(scene, cloth)
    collider = tomllib.loads(open(f"{folder}/scene.toml").read())["colliders"][0]
    assert collider["type"] == "mesh" and collider["animation"] == "colliders/Sphere.pc2"
    cache = np.fromfile(f"{folder}/colliders/Sphere.pc2", dtype="<f4", offset=32).reshape(31, -1, 3)
    assert np.linalg.norm(cache[0], axis=1).max() == pytest.approx(0.1, abs=1e-4)
    assert np.linalg.norm(cache[-1], axis=1).max() == pytest.approx(0.2, abs=1e-4)
    last = _world(cloth, scene.frame_end)
    distance = np.linalg.norm(last - (0.0, 0.0, 0.2), axis=1)
    assert distance.min() > 0.2 - 0.01 and distance.min() < 0.2 + 0.02  # outside the grown ball, on it
    written = tomllib.loads(open(f"{folder}/scene.toml").read())
    assert written["gravity"] == [0.0, 0.0, -9.81] and written["cloth"]["thickness"] == 0.003  # float32 tidied


class _Layout:
    """Stands in for Blender's UILayout, which only a window has: checks every property the panel draws exists."""

    use_property_split = False
    scale_y = 1.0

    def __init__(self):
        self.drawn = []

    def prop(self, data, name, **_):
        assert name in data.bl_rna.properties, name
        self.drawn.append(name)

    def prop_search(self, data, name, search_data, search_name, **_):
        assert name in data.bl_rna.properties and search_name in search_data.bl_rna.properties
        self.drawn.append(name)

    def operator(self, idname, **_):
        assert getattr(bpy.ops.clothsim, idname.split(".")[1]).idname()

    def label(self, **_):
        pass

    def box(self):
        return self

    def row(self):
        return self


@pytest.mark.parametrize("role", ["AUTO", "CLOTH", "COLLIDER", "BODY", "IGNORE"])
def test_the_panel_draws_every_role_s_settings(addon, scene, role):
    cloth = _plane(1, 0.5)
    cloth.clothsim.role, cloth.clothsim.preset = role, "CUSTOM"
    panel = sys.modules[f"{addon.__name__}.panel"].CLOTHSIM_PT_physics
    layout = _Layout()
    panel.draw(SimpleNamespace(layout=layout), bpy.context)
    assert "solver" in layout.drawn and ("bend" in layout.drawn) == (role == "CLOTH")
    assert ("mass" in layout.drawn) == (role == "BODY")
    assert ("shape" in layout.drawn) == (role in ("AUTO", "COLLIDER", "BODY"))
