"""No built-in scene diverges because a default was too coarse: automatic steps at 1x, 2x and 4x the resolution.

The explicit solver is the one a too coarse step blows up (a fixed 40 steps a frame stopped the default scene
at 128 x 128 and ``table`` with exit 3): every scene runs with it at 1x, 2x and 4x its cloth resolution
through its first frames, where the finer cloth's stability limit binds from the first step. The scenes
that name another solver run with it, and the default scene with each iterative solver, at their defaults
at 1x and 2x (xpbd, vbd and implicit_euler are unconditionally stable; a Newton solve per step at 4x would
take minutes). Frames are few to keep the suite fast; the full runs are in test_builtin_scenes.py.
"""

import numpy as np
import pytest

from clothsim.io.scene import builtin_scenes, load_scene
from clothsim.run import build_simulation
from clothsim.sim.diagnostics import diagnose
from clothsim.sim.simulate import simulate

SCENES = sorted(set(builtin_scenes()) - {"original"})  # the relaxation rule has no time step to choose


def finer(name: str, factor: int) -> list[str]:
    scene = load_scene(name)
    if scene.cloth.shape == "panels":
        return [f"cloth.edge_length={scene.cloth.edge_length / factor}"]
    if scene.cloth.shape == "disc":
        return [f"cloth.resolution={scene.cloth.resolution[0] * factor}"]
    nx, ny = scene.cloth.resolution
    return [f"cloth.resolution=[{nx * factor}, {ny * factor}]"]


def run_frames(name: str, overrides: list[str], frames: int) -> None:
    sim = build_simulation(load_scene(name, [*overrides, f"output.frames={frames}"]))
    assert sim.solver.run_warnings(sim.model, sim.frame_dt, sim.substeps.last) == []
    for state in simulate(sim.model, sim.state, sim.solver, frame_dt=sim.frame_dt, substeps=sim.substeps,
                          frame_count=frames):  # fmt: skip
        assert diagnose(sim.model, state) is None, f"{name} {overrides}: {diagnose(sim.model, state)}"
        assert np.isfinite(state.x).all()


@pytest.mark.parametrize("factor", [1, 2, 4])
@pytest.mark.parametrize("name", SCENES)
def test_explicit_steps_follow_the_resolution(name, factor):
    run_frames(name, ["solver.name=symplectic_euler", "solver.substeps='auto'", *finer(name, factor)], frames=3)


@pytest.mark.parametrize("factor", [1, 2])
@pytest.mark.parametrize("name", [name for name in SCENES if load_scene(name).solver.name != "symplectic_euler"])
def test_each_scene_runs_with_its_own_solver(name, factor):
    run_frames(name, finer(name, factor), frames=2)


@pytest.mark.parametrize("factor", [1, 2])
@pytest.mark.parametrize("solver", ["implicit_euler", "vbd", "xpbd"])
def test_the_default_scene_runs_with_each_iterative_solver_at_its_defaults(solver, factor):
    run_frames("sphere", [f"solver.name={solver}", *finer("sphere", factor)], frames=2)
