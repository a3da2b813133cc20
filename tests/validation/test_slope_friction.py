"""A cloth on a 20 degree slope: static friction holds it, kinetic friction lets it slide as
``s = g (sin a - mu cos a) t^2 / 2``."""

import numpy as np
import pytest
from builders import grid_model

from clothsim.core.linalg import rotation_matrix_xyz
from clothsim.geometry.colliders import ColliderPlane
from clothsim.sim.simulate import simulate
from clothsim.sim.state import initial_state
from clothsim.solvers import make_solver

ANGLE = 20.0  # deg
DURATION = 1.5  # s


def slide(friction, thickness=0.005):
    rotation = rotation_matrix_xyz((0.0, -ANGLE, 0.0))  # the slope falls towards +x
    normal = rotation @ (0.0, 0.0, 1.0)
    slope = ColliderPlane(normal=tuple(normal), thickness=thickness, friction=friction)
    model = grid_model((10, 10), size=(0.4, 0.4), center=(0.0, 0.0, 0.0), colliders=(slope,))
    x0 = model.x_rest @ rotation.T + thickness * normal  # lying on the slope at its contact offset
    frames = list(simulate(model, initial_state(model, x=x0), make_solver("symplectic_euler"),
                           frame_dt=1 / 60, substeps=40, frame_count=int(DURATION * 60)))  # fmt: skip
    return np.linalg.norm(frames[-1].x.mean(axis=0) - x0.mean(axis=0))


def test_static_friction_holds_the_cloth():
    assert slide(friction=0.6) < 0.01  # m, tan(20 deg) = 0.364 < 0.6


def test_kinetic_friction_lets_it_slide_as_predicted():
    a = np.radians(ANGLE)
    expected = 9.81 * (np.sin(a) - 0.1 * np.cos(a)) * DURATION**2 / 2
    assert slide(friction=0.1) == pytest.approx(expected, rel=0.10)
