"""Automatic steps: stable for the explicit solver, small enough moves for every solver, fixed when asked."""

import math

import numpy as np
import pytest
from builders import grid_model

from clothsim.sim.state import initial_state
from clothsim.sim.steps import MOVE_FRACTION, STABILITY_MARGIN, StepPlan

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


def test_pinned_particles_do_not_count_and_relaxation_keeps_its_steps():
    model = grid_model((6, 6), pinned=[0])
    v = np.zeros((model.particle_count, 3))
    v[0] = (1e3, 0.0, 0.0)
    plan = StepPlan(model, FRAME_DT, None, stable_time_step=math.inf, min_substeps=LEAST)
    assert plan(initial_state(model, v=v)) == LEAST
    relaxation = StepPlan(model, FRAME_DT, None, stable_time_step=math.inf, min_substeps=40, dynamic=False)
    assert relaxation(initial_state(model, v=v)) == 40
