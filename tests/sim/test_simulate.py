import numpy as np
import pytest
from builders import grid_model

from clothsim.sim.simulate import simulate
from clothsim.sim.state import initial_state
from clothsim.solvers import make_solver


def test_frames_and_times():
    model = grid_model((4, 4))
    state = initial_state(model)
    frames = list(simulate(model, state, make_solver("symplectic_euler"), frame_dt=0.1, substeps=7, frame_count=5))
    assert len(frames) == 5
    np.testing.assert_allclose([f.t for f in frames], [0.1, 0.2, 0.3, 0.4, 0.5], rtol=0, atol=1e-15)
    assert frames[0].x is not frames[1].x  # snapshots, not the live buffer
    assert np.array_equal(state.x, model.x_rest)  # the initial state is not touched


def test_bad_loop_arguments():
    model = grid_model((3, 3))
    with pytest.raises(ValueError, match="substeps"):
        next(simulate(model, initial_state(model), make_solver("relaxation"), frame_dt=0.1, substeps=0, frame_count=1))


def test_frame_times_count_from_the_first_frame_given():
    model = grid_model((3, 3))
    start = initial_state(model)
    start.t = 5.0  # a state after 10 frames of 0.5 s
    frames = simulate(model, start, make_solver("relaxation"), frame_dt=0.5, substeps=2, frame_count=2, first_frame=10)
    assert [frame.t for frame in frames] == [5.5, 6.0]
    frames = simulate(model, start, make_solver("relaxation"), frame_dt=0.5, substeps=2, frame_count=1)
    assert [frame.t for frame in frames] == [5.5]
