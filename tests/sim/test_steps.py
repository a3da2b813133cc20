"""Automatic steps: stable for the explicit solver, small enough moves for every solver, fixed when asked."""

import math
from types import SimpleNamespace

import numpy as np
import pytest
from builders import grid_model

from clothsim.sim.simulate import simulate
from clothsim.sim.state import initial_state
from clothsim.sim.steps import MOVE_FRACTION, RETAKES, STABILITY_MARGIN, StepPlan
from clothsim.solvers.symplectic_euler import SolverSymplecticEuler

LEAST = 4

FRAME_DT = 1 / 60


def test_a_fixed_count_is_kept_whatever_the_state():
    model = grid_model((6, 6))
    plan = StepPlan(model, FRAME_DT, 7, stable_time_step=1e-6)
    fast = initial_state(model, v=np.full((model.particle_count, 3), 100.0))
    assert plan(fast) == 7 and plan.last == 7


def test_the_explicit_limit_is_kept_with_its_margin():
    model = grid_model((6, 6))
    plan = StepPlan(model, FRAME_DT, None, stable_time_step=1e-4)
    steps = plan(initial_state(model))
    assert FRAME_DT / steps <= STABILITY_MARGIN * 1e-4 < FRAME_DT / (steps - 1)


@pytest.mark.parametrize("speed", [0.0, 3.0, 30.0])
def test_no_particle_moves_more_than_a_fraction_of_an_edge(speed):
    model = grid_model((6, 6), gravity=(0.0, 0.0, -9.81))
    v = np.zeros((model.particle_count, 3))
    v[5] = (speed, 0.0, 0.0)  # one fast particle decides
    plan = StepPlan(model, FRAME_DT, None, stable_time_step=math.inf, min_substeps=LEAST)
    steps = plan(initial_state(model, v=v))
    reach = (speed + 9.81 * FRAME_DT) * FRAME_DT
    assert reach / steps <= MOVE_FRACTION * model.mean_edge_length and steps >= LEAST
    assert steps == LEAST or reach / (steps - 1) > MOVE_FRACTION * model.mean_edge_length


def test_a_pin_starts_still_a_moving_handle_counts_and_relaxation_keeps_its_steps():
    model = grid_model((6, 6), pinned=[0])
    v = np.zeros((model.particle_count, 3))
    v[0] = (1e3, 0.0, 0.0)
    still = initial_state(model, v=v)
    assert not still.v[0].any()
    plan = StepPlan(model, FRAME_DT, None, stable_time_step=math.inf, min_substeps=LEAST)
    assert plan(still) == LEAST
    held = initial_state(model)
    held.v[0] = v[0]  # a handle's particle, which every solver moves by dt v
    assert plan(held) > 30 * LEAST
    relaxation = StepPlan(model, FRAME_DT, None, stable_time_step=math.inf, min_substeps=40, dynamic=False)
    assert relaxation(held) == 40



class _Outrunning:
    """A real solver whose self-collision reports a particle outrunning its step bound in chosen frames:
    once per frame (the retaken frame is clean), or at every step."""

    def __init__(self, frames: set[int], *, always: bool = False):
        self.solver = SolverSymplecticEuler()
        self.collisions = SimpleNamespace(capped=0)
        self.frames, self.always, self.frame, self.reported = frames, always, 0, False

    def begin_frame(self):
        self.frame, self.reported = self.frame + 1, False

    def step(self, model, state_in, state_out, dt):
        self.solver.step(model, state_in, state_out, dt)
        if self.frame in self.frames and (self.always or not self.reported):
            self.collisions.capped, self.reported = 1, True


def _run(model, solver, substeps, count=3):
    frames = simulate(model, initial_state(model), solver, frame_dt=FRAME_DT, substeps=substeps, frame_count=count)
    return [state.x.copy() for state in frames]


def _plan(model):
    return StepPlan(model, FRAME_DT, None, stable_time_step=1e-3, min_substeps=LEAST)


def test_a_frame_that_outran_the_self_collision_bound_is_taken_again_with_twice_the_steps():
    model = grid_model((6, 6), gravity=(0.0, 0.0, -9.81))
    plan, solver = _plan(model), _Outrunning({2})
    taken = []
    retaken = _run(model, solver, plan)
    assert solver.collisions.capped == 0

    reference, frame = _plan(model), iter(range(1, 4))

    def doubled_in_frame_2(state):
        steps = reference(state)
        taken.append(steps)
        return 2 * steps if next(frame) == 2 else steps

    expected = _run(model, SolverSymplecticEuler(), doubled_in_frame_2)
    assert all(np.array_equal(a, b) for a, b in zip(retaken, expected))  # restarted from the frame's first state
    assert not np.array_equal(_run(model, SolverSymplecticEuler(), _plan(model))[1], retaken[1])
    assert plan.last == taken[-1]


def test_retakes_stop_at_eight_times_the_steps_and_a_fixed_count_is_never_retaken():
    model = grid_model((6, 6), gravity=(0.0, 0.0, -9.81))
    plan, solver = _plan(model), _Outrunning({1}, always=True)
    _run(model, solver, plan, count=1)
    assert plan.last == plan.chosen * 2**RETAKES and solver.collisions.capped == 1  # left for the run to diagnose
    fixed = _Outrunning({1})
    assert all(np.array_equal(a, b) for a, b in zip(_run(model, fixed, 5), _run(model, SolverSymplecticEuler(), 5)))
    assert fixed.collisions.capped == 1
