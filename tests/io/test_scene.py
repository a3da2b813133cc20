import tomllib

import pytest

from clothsim.core.errors import SceneError
from clothsim.io.scene import builtin_scenes, load_scene, scene_to_toml, validate_scene


def write(tmp_path, text, name="my_scene.toml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def error_of(source, overrides=()):
    with pytest.raises(SceneError) as caught:
        load_scene(source, list(overrides))
    message = str(caught.value)
    assert "\n" not in message
    return message


def test_default_scene_is_the_classic_sphere():
    scene = load_scene()
    assert scene.name == "sphere"
    assert scene.cloth.resolution == (32, 32) and scene.cloth.neighbourhood == 24
    assert [c.type for c in scene.colliders] == ["sphere", "plane"]


def test_every_builtin_scene_loads_and_has_a_description():
    scenes = builtin_scenes()
    assert {"sphere", "hanging", "original"} <= set(scenes)
    for name, description in scenes.items():
        assert load_scene(name).name == name and description


def test_defaults_fill_a_minimal_file_and_the_name_comes_from_the_file(tmp_path):
    scene = load_scene(write(tmp_path, "[cloth]\nresolution = [4, 5]\n"))
    assert scene.name == "my_scene"
    assert scene.gravity == (0.0, 0.0, -9.81)
    assert scene.cloth.resolution == (4, 5) and scene.solver.name == "implicit_euler"


def test_resolved_toml_round_trips():
    scene = load_scene("sphere", ["solver.substeps=7"])
    text = scene_to_toml(scene)
    assert tomllib.loads(text)["solver"]["substeps"] == 7
    assert validate_scene(tomllib.loads(text)) == scene


def test_overrides_parse_toml_values_and_index_lists():
    scene = load_scene(
        "sphere",
        ["solver.name=relaxation", "cloth.resolution=[8, 9]", "colliders[0].radius=0.25",
         "colliders.1.friction=0.7", "material.springs.bend=3", "cloth.pin=['edge:top']"],
    )  # fmt: skip
    assert scene.solver.name == "relaxation"
    assert scene.cloth.resolution == (8, 9)
    assert scene.colliders[0].radius == 0.25 and scene.colliders[1].friction == 0.7
    assert scene.material.springs.bend == 3.0 and scene.cloth.pin == ["edge:top"]


@pytest.mark.parametrize(
    "overrides, expected",
    [
        (["material.density=-0.2"], "material.density: -0.2 must be > 0 [kg/m^2]"),
        (["cloth.resolutoin=[3, 3]"], "cloth.resolutoin: unknown key; did you mean 'resolution'?"),
        (["colliders[0].radius=-1"], "colliders[0].radius: -1 must be > 0 [m]"),
        (["colliders[1].nromal=[0, 0, 1]"], "colliders[1].nromal: unknown key; did you mean 'normal'?"),
        (["solver.name=rk4"], "solver.name: 'rk4' must be one of implicit_euler, relaxation, symplectic_euler, vbd, xpbd"),
        (["cloth.neighbourhood=12"], "cloth.neighbourhood: 12 input should be 4, 8 or 24"),
        (["gravity=[0, 0, nan]"], "gravity[2]: nan must be a finite number"),
        (["colliders[5].radius=1"], "colliders[5] does not exist (colliders has 2 entries)"),
        (["solver.substeps"], "expected key=value"),
        (["colliders[1].normal=[0, 0, 0]"], "colliders[1].normal: [0, 0, 0] must be nonzero"),
        (["cloth.size=[1]"], "cloth.size: needs 2 values"),
        (["gravity=[1, 2, 3, 4]"], "gravity: [1, 2, 3, 4] must have 3 items [m/s^2]"),
    ],
)
def test_bad_values_name_the_key_the_value_and_the_unit(overrides, expected):
    assert expected in error_of("sphere", overrides)


def test_unknown_top_level_table_and_collider_type(tmp_path):
    assert "frobnicate: unknown key" in error_of(write(tmp_path, "[frobnicate]\na = 1\n"))
    message = error_of(write(tmp_path, '[[colliders]]\ntype = "teapot"\n'))
    assert "colliders[0]" in message and "'plane', 'sphere'" in message


def test_toml_syntax_error_names_file_line_and_column(tmp_path):
    path = write(tmp_path, "[cloth]\nsize = = 2\n")
    message = error_of(path)
    assert str(path) in message and "line 2" in message and "column" in message


def test_missing_scene_lists_the_builtins():
    message = error_of("no_such_scene.toml")
    assert "no_such_scene.toml: no such scene file or built-in scene" in message and "sphere" in message


def test_every_collider_and_force_type_validates(tmp_path):
    mesh = tmp_path / "tri.obj"
    mesh.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    text = """
[[colliders]]
type = "box"
size = [1, 2, 0.1]
velocity = [1, 0, 0]
[[colliders]]
type = "cylinder"
axis = [1, 0, 0]
[[colliders]]
type = "capsule"
[[colliders]]
type = "torus"
keyframes = [{ t = 0.0 }, { t = 1.0, center = [0, 0, 1], rotation = [0, 0, 90] }]
[[colliders]]
type = "mesh"
path = "tri.obj"
scale = [1, 1, 2]
[[forces]]
type = "wind"
velocity = [3, 0, 0]
gust = { amplitude = 1.0 }
[[forces]]
type = "drag"
coefficient = 0.01
"""
    scene = load_scene(write(tmp_path, text))
    assert [c.type for c in scene.colliders] == ["box", "cylinder", "capsule", "torus", "mesh"]
    assert scene.colliders[4].path == str(mesh.resolve())  # relative to the scene file
    assert [f.type for f in scene.forces] == ["wind", "drag"]
    assert "gust" in scene_to_toml(scene) and validate_scene(tomllib.loads(scene_to_toml(scene))) == scene


@pytest.mark.parametrize(
    "body, expected",
    [
        ('[[colliders]]\ntype = "mesh"\npath = "missing.obj"\n', "missing.obj' no such mesh file"),
        (
            '[[colliders]]\ntype = "box"\nsize = [1, 0, 1]\n',
            "colliders[0].size[1]: 0 must be > 0 [m]",
        ),
        ('[[colliders]]\ntype = "torus"\nkeyframes = [{ t = 1.0 }, { t = 0.5 }]\n', "times must increase"),
        (
            '[[colliders]]\ntype = "sphere"\nvelocity = [1, 0, 0]\nkeyframes = [{ t = 1.0 }]\n',
            "colliders[0]: give keyframes or velocity/angular_velocity, not both",  # the rule, not the whole table
        ),
        (
            '[[colliders]]\ntype = "mesh"\npath = "my_scene.toml"\nanimation = "walk.abc"\n',
            "walk.abc' expected a .pc2 or .mdd point cache, or an OBJ sequence pattern",
        ),
        ('[[forces]]\ntype = "wind"\nvelocity = [1, 0, 0]\nmodel = "magic"\n', "forces[0].model: 'magic'"),
        (
            '[[forces]]\ntype = "drag"\ncoefficient = -1\n',
            "forces[0].coefficient: -1 must be >= 0 [N s/m]",
        ),
        (
            '[[forces]]\ntype = "wind"\nvelocty = [1, 0, 0]\n',
            "forces[0].velocty: unknown key; did you mean 'velocity'?",
        ),
    ],
)
def test_bad_colliders_and_forces(tmp_path, body, expected):
    assert expected in error_of(write(tmp_path, body))


def test_unreadable_mesh_is_a_scene_error(tmp_path):
    from clothsim.run import build_simulation

    broken = tmp_path / "broken.stl"
    broken.write_bytes(b"solid nothing here\nendsolid\n")
    scene = load_scene(write(tmp_path, f'[[colliders]]\ntype = "mesh"\npath = "{broken.name}"\n'))
    with pytest.raises(SceneError, match="broken.stl"):
        build_simulation(scene)


@pytest.mark.parametrize(
    "obj, expected",
    [
        ("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 4\nf 1 2 3\n", "triangle 1 is degenerate"),
        ("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n", "shared by more than two"),
    ],
)
def test_defective_meshes_name_the_triangle(tmp_path, obj, expected):
    from clothsim.run import build_simulation

    (tmp_path / "bad.obj").write_text(obj)
    scene = load_scene(write(tmp_path, '[[colliders]]\ntype = "mesh"\npath = "bad.obj"\n'))
    with pytest.raises(SceneError, match=f"bad.obj: .*{expected}"):
        build_simulation(scene)


@pytest.mark.parametrize(
    "override, expected",
    [
        ("material.density=true", "material.density: True must be a number"),
        ("material.density='0.2'", "material.density: '0.2' must be a number"),
        ("solver.substeps=2.0", "solver.substeps: 2.0 must be \"auto\" or an integer >= 1"),
        ("solver.iterations='sometimes'", "solver.iterations: 'sometimes'"),
        ("solver.tolerance=0", "solver.tolerance: 0 must be > 0"),
        ("solver.substeps='often'", "solver.substeps: 'often'"),
        ("cloth.neighbourhood=8.0", "cloth.neighbourhood: 8.0 input should be 4, 8 or 24"),
        ("cloth.resolution=[4, 4.5]", "cloth.resolution[1]: 4.5 must be an integer"),
    ],
)
def test_nothing_is_coerced(override, expected):
    assert expected in error_of("sphere", [override])


@pytest.mark.parametrize("suffix", [".stl", ".ply", ".obj"])
def test_mesh_colliders_from_stl_ply_and_obj(tmp_path, suffix):
    import trimesh

    from clothsim.run import build_simulation

    trimesh.creation.box(extents=(0.4, 0.4, 0.2)).export(tmp_path / f"block{suffix}")
    scene = load_scene(
        write(tmp_path, f'[[colliders]]\ntype = "mesh"\npath = "block{suffix}"\ntranslate = [0, 0, 0.5]\n')
    )
    (block,) = build_simulation(scene).model.colliders
    phi, _ = block.signed_distance([[0.0, 0.0, 0.5], [0.0, 0.0, 0.61]])  # inside; 1 cm above the top
    assert phi[0] < 0.0 and phi[1] == pytest.approx(0.01, abs=0.5 * block.field.spacing)
