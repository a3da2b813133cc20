"""Flat tiles: which parts of a grid cloth count as one layer over a step, and the guarantee that makes them so.

The reference is the module's own claim, checked directly: over a step on which a tile is flat, any two of its
vertices stay at least ``(1 - FLAT_LIMIT)`` times their rest distance apart at every point of the (linear) step,
so no two of its features can touch.
"""

import numpy as np

from clothsim.geometry.grid import build_grid
from clothsim.geometry.stencil import NO_SPRINGS
from clothsim.sim.flat_tiles import (
    FLAT_LIMIT,
    TILE_CELLS,
    TILE_STRIDE,
    flat_tile_around,
    grid_tiles,
    tile_frames,
    tiles_flat,
)
from clothsim.sim.model import build_model

N = 40


def grid_model(n=N, size=0.4):
    mesh = build_grid((n, n), (size, size), center=(0.0, 0.0, 0.5))
    return build_model(mesh, NO_SPRINGS, stiffness=0.0, mass=np.full(n * n, 1e-3))


def flat_over(model, tiles, x_in, x_out):
    """Which tiles are flat over the step x_in -> x_out, in x_in's frames."""
    every = np.ones(tiles.count, dtype=bool)
    frame, flat = np.zeros((tiles.count, 8)), every.copy()
    tile_frames(x_in, model.triangles, *tiles.members, tiles.rest_area, every, frame)
    tiles_flat(x_in, model.triangles, *tiles.members, every, frame, flat, FLAT_LIMIT)
    tiles_flat(x_out, model.triangles, *tiles.members, every, frame, flat, FLAT_LIMIT)
    return flat


def rotation(axis, angle):
    axis = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


def test_every_pair_spanning_few_cells_lies_in_one_tile():
    model = grid_model()
    tiles = grid_tiles(model)
    assert tiles.count == 36 and np.all(np.bincount(tiles.triangle, minlength=model.triangle_count) >= 1)
    flat, used = np.ones(tiles.count, dtype=bool), np.zeros(tiles.count, dtype=bool)
    span = TILE_CELLS - TILE_STRIDE
    for i in range(N - span):
        for j in range(N - span):
            assert flat_tile_around(tiles.grid, flat, used, i, i + span, j, j + span)
    assert not flat_tile_around(tiles.grid, flat, used, 5, 5 + TILE_CELLS + 1, 5, 6)  # wider than any tile
    flat[:] = False
    assert not flat_tile_around(tiles.grid, flat, used, 0, 1, 0, 1)


def test_a_moved_bent_or_squeezed_sheet_is_flat_and_a_folded_one_is_not():
    model = grid_model()
    tiles = grid_tiles(model)
    x = model.x_rest
    moved = (x - x.mean(axis=0)) @ rotation((1, 2, 3), 2.0).T + (0.3, -1.0, 2.0)
    assert flat_over(model, tiles, moved, moved).all()
    assert flat_over(model, tiles, x, x + 0.1 * (moved - x)).all()  # a tenth of that move in one step
    # a step turning every tile by 2 rad does not keep them flat: the straight path shrinks them to cos(1)
    assert not flat_over(model, tiles, x, moved).any()
    # wrapped around a cylinder of 0.2 m radius (a tile spans 0.12 m: 0.6 rad) and squeezed by 30 % along it
    theta = (x[:, 0] - x[:, 0].min()) / 0.2
    bent = np.stack([0.2 * np.sin(theta), 0.7 * x[:, 1], 0.2 * np.cos(theta)], axis=1)
    assert flat_over(model, tiles, bent, bent).all()
    # folded flat in half along i = 20: a tile holding the fold is not flat, the others are
    folded = x.copy()
    fold_x = x[20, 0]
    far = x[:, 0] > fold_x
    folded[far, 0] = 2 * fold_x - x[far, 0]
    folded[far, 2] += 0.002
    flat = flat_over(model, tiles, folded, folded)
    i_low = tiles.triangle_ij[tiles.triangle, 0]
    i_high = tiles.triangle_ij[tiles.triangle, 1]
    holds_fold = np.maximum.reduceat(i_high, tiles.triangle_offset[:-1]) > 20
    holds_fold &= np.minimum.reduceat(i_low, tiles.triangle_offset[:-1]) < 20
    assert not flat[holds_fold].any() and flat[~holds_fold].all()


def test_no_two_vertices_of_a_flat_tile_come_closer_than_its_bound_along_the_step():
    """Random smooth steps (bends, squeezes, turns and wrinkles) that keep tiles flat: at 33 points of each step
    the vertices of every flat tile keep at least (1 - FLAT_LIMIT) of their rest distances."""
    rng = np.random.default_rng(3)
    model = grid_model(n=24, size=0.24)
    tiles = grid_tiles(model)
    x = model.x_rest - model.x_rest.mean(axis=0)
    checked = 0
    for _ in range(12):
        ends, turn, place = [], rotation(rng.normal(size=3), rng.uniform(0, 3)), rng.normal(size=3)
        for _ in range(2):
            k = rng.uniform(-8.0, 8.0, size=2)  # curvatures [1/m]
            wave = rng.uniform(0.0, 0.006) * np.sin(rng.uniform(20, 60) * x[:, 0] + rng.uniform(0, 6))
            shape = np.stack([x[:, 0] * rng.uniform(0.15, 1.1), x[:, 1] * rng.uniform(0.15, 1.1),
                              0.5 * (k[0] * x[:, 0] ** 2 + k[1] * x[:, 1] ** 2) + wave], axis=1)  # fmt: skip
            ends.append(shape @ (turn @ rotation(rng.normal(size=3), rng.uniform(0, 0.3))).T + place)
        flat = flat_over(model, tiles, *ends)
        for tile in np.flatnonzero(flat):
            start, end = tiles.triangle_offset[tile], tiles.triangle_offset[tile + 1]
            members = np.unique(model.triangles[tiles.triangle[start:end]])
            rest = np.linalg.norm(x[members, None] - x[None, members], axis=2)
            apart = ~np.eye(len(members), dtype=bool)
            for s in np.linspace(0.0, 1.0, 33):
                y = (1 - s) * ends[0][members] + s * ends[1][members]
                distance = np.linalg.norm(y[:, None] - y[None, :], axis=2)
                assert (distance[apart] >= (1 - FLAT_LIMIT) * rest[apart] * (1 - 1e-9)).all()
            checked += 1
    assert checked >= 40  # enough flat tiles were tried


def test_a_cloth_curved_at_rest_or_coarse_next_to_its_thickness_has_no_tiles():
    assert grid_tiles(grid_model(n=N, size=0.4)).count > 0  # 10 mm edges, 3 mm thick
    assert grid_tiles(grid_model(n=N, size=0.5)).count == 0  # 12.8 mm edges: past FINE_EDGE thicknesses
    mesh = build_grid((10, 10), (0.1, 0.1), center=(0.0, 0.0, 0.5))
    x = mesh.x.copy()
    x[:, 2] += 0.1 * x[:, 0] ** 2
    model = build_model(type(mesh)(x=x, triangles=mesh.triangles, uv=mesh.uv, grid_resolution=(10, 10)), NO_SPRINGS,
                        stiffness=0.0, mass=np.full(100, 1e-3))  # fmt: skip
    assert grid_tiles(model).count == 0
