"""Backward Euler's Newton systems: factored once, the factors reused within a frame and dropped between frames."""

import numpy as np
import pytest

from clothsim.io.scene import load_scene
from clothsim.run import build_simulation
from clothsim.sim.simulate import simulate
from clothsim.solvers import implicit_euler

FRAMES = 6


def denim_strip(frames, first_frame=0, state=None):
    """The ``cantilever`` scene (denim: CG fails on its systems, so they are factored); its frames and solver."""
    sim = build_simulation(load_scene("cantilever", [f"output.frames={FRAMES}"]))
    states = list(simulate(sim.model, sim.state if state is None else state, sim.solver, frame_dt=sim.frame_dt,
                           substeps=sim.substeps, frame_count=frames, first_frame=first_frame))  # fmt: skip
    return states, sim.solver


def test_a_run_resumed_at_a_frame_repeats_the_unbroken_one_bit_for_bit():
    whole, solver = denim_strip(FRAMES)
    assert solver._workspace["direct"]  # the factored path is the one under test
    half, _ = denim_strip(FRAMES // 2)
    rest, _ = denim_strip(FRAMES - FRAMES // 2, first_frame=FRAMES // 2, state=half[-1])
    assert np.array_equal(rest[-1].x, whole[-1].x) and np.array_equal(rest[-1].v, whole[-1].v)


@pytest.fixture
def factorisations(monkeypatch):
    """Count the sparse factorisations a run makes."""
    calls = []
    factor = implicit_euler._factor

    def counted(*args):
        calls.append(1)
        return factor(*args)

    monkeypatch.setattr(implicit_euler, "_factor", counted)
    return calls


def test_kept_factors_replace_most_factorisations_and_land_where_fresh_ones_do(factorisations, monkeypatch):
    kept, solver = denim_strip(FRAMES)
    systems = solver.convergence(solver._workspace["model"])["sweeps"]  # mean Newton systems a step
    reused = len(factorisations)
    monkeypatch.setattr(implicit_euler, "REUSE_ITERATIONS", 0)  # every Newton system factored afresh
    fresh, _ = denim_strip(FRAMES)
    assert len(factorisations) - reused > 2 * reused and systems > 1
    # both stop at the same Newton residual (1e-3 of the strip's weight); the strip's tip moves ~5 cm
    assert np.abs(kept[-1].x - fresh[-1].x).max() < 1e-4
