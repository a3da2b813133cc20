"""Sweep plans: the runs SWEEP.toml names (grid, zip, Latin hypercube), and bad plans refused naming the axis."""

import numpy as np
import pytest

from clothsim.core.errors import SceneError
from clothsim.sweep.plan import plan_from_dict

BASE = {"scene": "sphere", "set": {"cloth.resolution": [8, 8], "output.frames": 2}}


def plan(*axes, **top):
    return plan_from_dict({**BASE, **top, "axes": list(axes)})


def test_a_grid_is_every_combination_in_order():
    swept = plan({"key": "material.density", "values": [0.1, 0.2]}, {"key": "colliders[0].radius", "start": 0.2,
                 "stop": 0.4, "num": 3})  # fmt: skip
    assert [run.values for run in swept.runs] == [(a, b) for a in (0.1, 0.2) for b in (0.2, 0.30000000000000004, 0.4)]
    assert [run.id for run in swept.runs] == ["0000", "0001", "0002", "0003", "0004", "0005"]
    assert swept.overrides(swept.runs[1])[-2:] == ["material.density=0.1", "colliders[0].radius=0.30000000000000004"]
    assert swept.scene_of(swept.runs[5]).colliders[0].radius == 0.4


def test_log_spacing_and_zip():
    swept = plan({"key": "material.density", "start": 0.01, "stop": 1.0, "num": 3, "log": True},
                 {"key": "material.damping", "values": [0.1, 0.2, 0.3]}, mode="zip")  # fmt: skip
    assert np.allclose([run.values[0] for run in swept.runs], [0.01, 0.1, 1.0])
    assert [run.values[1] for run in swept.runs] == [0.1, 0.2, 0.3]


def test_random_is_a_seeded_latin_hypercube():
    axes = ({"key": "material.density", "start": 0.1, "stop": 0.5},
            {"key": "material.damping", "start": 0.01, "stop": 1.0, "log": True})  # fmt: skip
    swept = plan(*axes, mode="random", samples=10, seed=3)
    density = np.array([run.values[0] for run in swept.runs])
    damping = np.log10([run.values[1] for run in swept.runs])
    for values, low, high in ((density, 0.1, 0.5), (damping, -2.0, 0.0)):
        slices = np.floor((values - low) / (high - low) * 10).astype(int)
        assert sorted(slices) == list(range(10))  # one sample in each tenth of every axis
    assert plan(*axes, mode="random", samples=10, seed=3) == swept
    assert plan(*axes, mode="random", samples=10, seed=4) != swept


@pytest.mark.parametrize("axes, top, fragment", [
    ([{"key": "material.densty", "values": [0.1]}], {}, "material.densty = 0.1"),
    ([{"key": "material.density", "values": [0.1, -1.0]}], {}, "run 0001 (material.density = -1.0)"),
    ([{"key": "material.density", "values": []}], {}, "axes[0] (material.density): values"),
    ([{"key": "material.density", "start": 1, "stop": 2}], {}, "axes[0] (material.density): num"),
    ([{"key": "material.density", "start": 0, "stop": 2, "num": 2, "log": True}], {}, "log = true needs"),
    ([{"key": "material.density", "values": [1], "step": 2}], {}, "axes[0]: unknown key 'step'"),
    ([{"key": "a.b", "values": [1, 2]}, {"key": "c.d", "values": [1]}], {"mode": "zip"}, "needs axes of one length"),
    ([{"key": "material.density", "values": [1]}], {"mode": "random", "samples": 2}, "samples between start and stop"),
    ([{"key": "output.frames", "values": [1]}], {}, "axes[0] (output.frames): the key is set twice"),
    ([], {}, "axes: give at least one"),
    ([{"key": "material.density", "values": [1]}], {"mode": "spiral"}, "mode: 'spiral'"),
    ([{"key": "material.density", "values": [1]}], {"sceen": "x"}, "unknown key 'sceen'"),
])  # fmt: skip
def test_a_bad_plan_names_what_is_wrong(axes, top, fragment):
    with pytest.raises(SceneError) as error:
        plan(*axes, **top)
    assert fragment in str(error.value)
