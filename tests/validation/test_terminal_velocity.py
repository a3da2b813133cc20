"""A flat sheet falling face down under quadratic normal drag reaches v_t = sqrt(2 rho_A g / (rho C_d))."""

import numpy as np
import pytest
from builders import grid_model

from clothsim.sim.forces import ForceWind
from clothsim.sim.simulate import simulate
from clothsim.sim.state import initial_state
from clothsim.solvers import make_solver


@pytest.mark.parametrize("density, drag_coefficient", [(0.2, 1.2), (0.05, 2.0)])
def test_terminal_velocity(density, drag_coefficient):
    still_air = ForceWind(velocity=(0.0, 0.0, 0.0), air_density=1.2, drag_coefficient=drag_coefficient)
    model = grid_model((8, 8), density=density, forces=(still_air,))
    expected = np.sqrt(2 * density * 9.81 / (1.2 * drag_coefficient))
    frames = list(simulate(model, initial_state(model), make_solver("symplectic_euler"),
                           frame_dt=1 / 60, substeps=20, frame_count=240))  # fmt: skip
    speed = -frames[-1].v[:, 2]
    np.testing.assert_allclose(speed, expected, rtol=0.01)
    assert np.ptp(frames[-1].x[:, 2]) < 1e-6  # it stays flat: the drag is even over the sheet
