"""Random scenes: valid ones run to finite results; invalid ones are refused in one line with exit code 2."""

import contextlib
import io
import math

import numpy as np
import tomli_w
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from clothsim.cli.main import main
from clothsim.core.errors import SimulationError
from clothsim.io.scene import validate_scene
from clothsim.io.trajectory import read_trajectory
from clothsim.run import build_simulation, run_scene

FPS = 60.0
coordinate = st.floats(-0.6, 0.6)
vec3 = st.tuples(coordinate, coordinate, coordinate)
positive = st.floats(0.05, 0.5)
axis = st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.floats(0.2, 1))

colliders = st.one_of(
    st.fixed_dictionaries({"type": st.just("plane"), "point": st.tuples(coordinate, coordinate, st.floats(-1, 0)),
                           "normal": axis}),
    st.fixed_dictionaries({"type": st.just("sphere"), "center": vec3, "radius": positive,
                           "velocity": vec3}),
    st.fixed_dictionaries({"type": st.just("box"), "center": vec3, "size": st.tuples(positive, positive, positive),
                           "rotation": st.tuples(st.floats(-90, 90), st.floats(-90, 90), st.floats(-90, 90))}),
    st.fixed_dictionaries({"type": st.just("cylinder"), "center": vec3, "radius": positive, "height": positive,
                           "axis": axis}),
    st.fixed_dictionaries({"type": st.just("capsule"), "p0": vec3, "p1": vec3, "radius": positive}),
    st.fixed_dictionaries({"type": st.just("torus"), "center": vec3, "major_radius": positive,
                           "minor_radius": st.floats(0.02, 0.1), "angular_velocity": vec3}),
)  # fmt: skip
forces = st.one_of(
    st.fixed_dictionaries({"type": st.just("wind"), "velocity": st.tuples(*[st.floats(-8, 8)] * 3),
                           "model": st.sampled_from(["aerodynamic", "normal"]), "strength": st.floats(0, 0.2),
                           "gust": st.fixed_dictionaries({"amplitude": st.floats(0, 3)})}),
    st.fixed_dictionaries({"type": st.just("drag"), "coefficient": st.floats(0, 0.002)}),
)  # fmt: skip
scenes = st.fixed_dictionaries(
    {
        "seed": st.integers(0, 1000),
        "cloth": st.fixed_dictionaries({
            "resolution": st.tuples(st.integers(2, 9), st.integers(2, 9)),
            "size": st.tuples(st.floats(0.2, 1.5), st.floats(0.2, 1.5)),
            "center": st.tuples(coordinate, coordinate, st.floats(0.0, 1.0)),
            "rotation": st.tuples(st.floats(-180, 180), st.floats(-180, 180), st.floats(-180, 180)),
            "neighbourhood": st.sampled_from([4, 8, 24]),
            "pin": st.lists(st.sampled_from(["edge:left", "corner:right-top", "index:0", "j:0-1"]), max_size=2),
        }),
        "material": st.fixed_dictionaries({
            "density": st.floats(0.05, 0.5), "damping": st.floats(0, 2),
            "springs": st.fixed_dictionaries({"structural": st.floats(0, 500), "shear": st.floats(0, 100),
                                              "bend": st.floats(0, 50)}),
        }),
        "solver": st.fixed_dictionaries({"name": st.sampled_from(["symplectic_euler", "relaxation"])}),
        "colliders": st.lists(colliders, max_size=3),
        "forces": st.lists(forces, max_size=2),
        "output": st.just({"fps": FPS, "frames": 4}),
    }
)  # fmt: skip


def stable_substeps(data: dict) -> dict:
    """Give a random scene the substeps its solver needs (the estimate under test)."""
    sim = build_simulation(validate_scene(data))
    substeps = 4
    if sim.solver.dynamic:
        limit = sim.solver.stable_time_step(sim.model)
        substeps = max(4, math.ceil(1.0 / FPS / (0.9 * limit))) if np.isfinite(limit) else 4
    return data | {"solver": data["solver"] | {"substeps": substeps}}


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=scenes)
def test_valid_scenes_run_to_finite_frames(tmp_path, data):
    """Each run completes, or (a cloth started deep inside a collider can be thrown out violently, beyond
    what the rest-state stability estimate covers) stops with a diagnosis; either way no NaN is written."""
    scene = validate_scene(stable_substeps(data))
    try:
        assert run_scene(scene, tmp_path).frames == 4
    except SimulationError as error:
        assert "diverged at frame" in str(error) and "particle" in str(error)
    trajectory = read_trajectory(tmp_path / "trajectory.npz")
    assert np.isfinite(trajectory.x).all() and np.isfinite(trajectory.t).all()


BAD_VALUES = [-1, 0, -0.5, "text", [1, 2], float("nan"), float("inf"), True, {"a": 1}]
TARGETS = [
    ("cloth", "resolution"), ("cloth", "size"), ("cloth", "neighbourhood"), ("cloth", "center"), ("cloth", "pin"),
    ("material", "density"), ("material", "damping"), ("solver", "substeps"), ("solver", "name"),
    ("output", "fps"), ("output", "frames"), ("output", "formats"), ("gravity",), ("colliders",), ("forces",),
]  # fmt: skip


def is_valid(value, target) -> bool:
    """The few random values that happen to be valid for a key."""
    valid = {(("material", "damping"), "0"), (("cloth", "size"), "[1, 2]")}
    return not isinstance(value, bool) and (target, repr(value)) in valid


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=scenes, target=st.sampled_from(TARGETS), value=st.sampled_from(BAD_VALUES), misspell=st.booleans())
def test_invalid_scenes_exit_2_with_one_line(tmp_path, data, target, value, misspell):
    if is_valid(value, target):
        return
    broken = {key: (dict(item) if isinstance(item, dict) else item) for key, item in data.items()}
    node = broken
    for key in target[:-1]:
        node = node[key]
    if misspell:
        node[target[-1] + "x"] = node.pop(target[-1], 1)
    else:
        node[target[-1]] = value
    path = tmp_path / "broken.toml"
    path.write_text(tomli_w.dumps(broken))
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        code = main(["check", str(path)])
    assert code == 2, (target, value, misspell)
    assert err.getvalue().count("\n") == 1 and "Traceback" not in err.getvalue()
    assert f": {target[0]}" in err.getvalue()  # the message starts with the key path
