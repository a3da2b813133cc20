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
    assert scene.cloth.resolution == (4, 5) and scene.solver.name == "symplectic_euler"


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
        (["material.density=-0.2"], "material.density: -0.2 input should be greater than 0 [kg/m^2]"),
        (["cloth.resolutoin=[3, 3]"], "cloth.resolutoin: unknown key; did you mean 'resolution'?"),
        (["colliders[0].radius=-1"], "colliders[0].radius: -1 input should be greater than 0 [m]"),
        (["colliders[1].nromal=[0, 0, 1]"], "colliders[1].nromal: unknown key; did you mean 'normal'?"),
        (["solver.name=rk4"], "solver.name: 'rk4' must be one of relaxation, symplectic_euler"),
        (["cloth.neighbourhood=12"], "cloth.neighbourhood: 12 input should be 4, 8 or 24"),
        (["gravity=[0, 0, nan]"], "gravity[2]: nan input should be a finite number"),
        (["colliders[5].radius=1"], "colliders[5] does not exist (colliders has 2 entries)"),
        (["solver.substeps"], "expected key=value"),
        (["colliders[1].normal=[0, 0, 0]"], "colliders[1].normal: [0, 0, 0] must be nonzero"),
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
