import numpy as np
import pytest
from builders import grid_model

from clothsim.geometry.grid import build_grid
from clothsim.geometry.stencil import grid_springs
from clothsim.sim.model import build_model


def test_pins_get_zero_inverse_mass_and_arrays_are_frozen():
    model = grid_model((4, 4), pinned=[0, 5])
    assert model.pinned.tolist() == [0, 5]
    np.testing.assert_allclose(model.inv_mass[[1, 2]], 1.0 / model.mass[[1, 2]])
    for name in ("x_rest", "mass", "inv_mass", "springs", "rest_length", "stiffness", "neighbour"):
        with pytest.raises(ValueError):
            getattr(model, name)[0] = 0


def test_lumped_mass_is_density_times_area():
    model = grid_model((7, 5), size=(2.0, 0.5), density=0.3)
    assert model.mass.sum() == pytest.approx(0.3 * 2.0 * 0.5, rel=1e-12)
    corner, edge, interior = model.mass[0], model.mass[1], model.mass[8]
    assert corner < edge < interior


def test_neighbour_rows_list_every_spring_from_both_ends():
    model = grid_model((5, 5), neighbourhood=24)
    for p in range(model.particle_count):
        entries = range(model.neighbour_offset[p], model.neighbour_offset[p + 1])
        for entry in entries:
            q, spring = model.neighbour[entry], model.neighbour_spring[entry]
            assert sorted((p, q)) == model.springs[spring].tolist()
    assert model.neighbour_offset[-1] == 2 * model.spring_count
    interior = 2 + 5 * 2  # i = 2, j = 2 has all 24 neighbours
    assert model.neighbour_offset[interior + 1] - model.neighbour_offset[interior] == 24


@pytest.mark.parametrize(
    "change, message",
    [
        ({"mass": -1.0}, "masses"),
        ({"mass": np.nan}, "masses"),
        ({"stiffness": -5.0}, "stiffness"),
        ({"gravity": (0.0, np.inf, 0.0)}, "gravity"),
        ({"damping": -0.1}, "damping"),
        ({"pinned": [99]}, "pinned"),
    ],
)
def test_bad_inputs_are_refused(change, message):
    mesh = build_grid((3, 3), (1.0, 1.0))
    springs = grid_springs((3, 3), mesh.x, 8)
    args = {"stiffness": 10.0, "mass": 0.1} | change
    with pytest.raises(ValueError, match=message):
        build_model(mesh, springs, **args)
