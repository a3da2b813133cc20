import itertools

import numpy as np
import pytest

from clothsim.geometry.grid import build_grid
from clothsim.geometry.stencil import SpringClass, grid_springs


def brute_force_pairs(nx: int, ny: int, neighbourhood: int) -> set[tuple[int, int]]:
    """Every unordered pair of grid points within the stencil, by exhaustive search."""
    pairs = set()
    for p, q in itertools.combinations(range(nx * ny), 2):
        di, dj = abs(q % nx - p % nx), abs(q // nx - p // nx)
        if neighbourhood == 4 and di + dj == 1:
            pairs.add((p, q))
        elif neighbourhood == 8 and max(di, dj) == 1:
            pairs.add((p, q))
        elif neighbourhood == 24 and 1 <= max(di, dj) <= 2:
            pairs.add((p, q))
    return pairs


@pytest.mark.parametrize("neighbourhood, count", [(4, 1984), (8, 3906), (24, 11346)])
def test_spring_counts_on_the_classic_grid(neighbourhood, count):
    mesh = build_grid((32, 32), (1.0, 1.0))
    assert grid_springs((32, 32), mesh.x, neighbourhood).spring_count == count


@pytest.mark.parametrize("resolution", [(2, 2), (3, 5), (6, 4), (7, 7)])
@pytest.mark.parametrize("neighbourhood", [4, 8, 24])
def test_each_stencil_pair_exactly_once(resolution, neighbourhood):
    mesh = build_grid(resolution, (1.3, 0.7))
    springs = grid_springs(resolution, mesh.x, neighbourhood)
    listed = [tuple(pair) for pair in springs.pairs.tolist()]
    assert len(listed) == len(set(listed))
    assert set(listed) == brute_force_pairs(*resolution, neighbourhood)
    assert np.all(springs.pairs[:, 0] < springs.pairs[:, 1])


def test_rest_lengths_and_classes():
    nx, ny = 5, 4
    mesh = build_grid((nx, ny), (2.0, 3.0))
    springs = grid_springs((nx, ny), mesh.x, 24)
    hx, hy = 2.0 / (nx - 1), 3.0 / (ny - 1)
    for (p, q), rest, kind in zip(springs.pairs, springs.rest_length, springs.spring_class):
        di, dj = abs(q % nx - p % nx), abs(q // nx - p // nx)
        assert rest == pytest.approx(np.hypot(di * hx, dj * hy), rel=1e-14)
        if di + dj == 1:
            assert kind == SpringClass.STRUCTURAL
        elif di == dj == 1:
            assert kind == SpringClass.SHEAR
        else:
            assert kind == SpringClass.BEND and max(di, dj) == 2


def test_unknown_neighbourhood_is_refused():
    mesh = build_grid((3, 3), (1.0, 1.0))
    with pytest.raises(ValueError, match="4, 8, 24"):
        grid_springs((3, 3), mesh.x, 12)
