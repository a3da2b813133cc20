"""Cantilever (heavy elastica) and Cusick drape measurements against closed forms and synthetic meshes."""

import math

import numpy as np
import pytest

from clothsim.sim.textile import (
    bending_length_from_tip,
    cantilever_tip,
    chord_angle,
    drape_coefficient,
    elastica,
    fold_count,
    gamma_from_tip,
    measure_drape,
    shadow_area,
)

R_SPECIMEN = 0.15  # Cusick: 30 cm specimen on an 18 cm support [m]
R_SUPPORT = 0.09


def polar_disc(radius: float, rings: int = 20, sectors: int = 256) -> tuple[np.ndarray, np.ndarray]:
    """Return ``(x (N, 3), triangles (T, 3))`` of a flat disc: a centre fan and ``rings - 1`` quad rings."""
    r = np.repeat(np.arange(1, rings + 1) * radius / rings, sectors)
    phi = np.tile(np.arange(sectors) * 2 * np.pi / sectors, rings)
    x = np.vstack([np.zeros(3), np.column_stack([r * np.cos(phi), r * np.sin(phi), np.zeros_like(r)])])
    k = np.arange(sectors)
    triangles = [np.column_stack([np.zeros(sectors, int), 1 + k, 1 + (k + 1) % sectors])]
    for ring in range(rings - 1):
        a, b = 1 + ring * sectors + k, 1 + ring * sectors + (k + 1) % sectors
        triangles += [np.column_stack([a, a + sectors, b]), np.column_stack([b, a + sectors, b + sectors])]
    return x, np.vstack(triangles).astype(np.int32)


# heavy elastica


def test_chord_angle_is_peirce_41_5_degrees_at_gamma_8():
    # exact: 41.487 deg (Peirce's c = L / 2 reading at 41.5 deg is Gamma = 8.004)
    assert chord_angle(8.0) == pytest.approx(41.5, abs=0.3)
    assert chord_angle(8.0) == pytest.approx(41.4873, abs=1e-3)


def test_small_gamma_is_the_linear_cantilever():
    # w L^4 / (8 B) = Gamma L / 8 for a uniformly loaded beam
    x_tip, drop = cantilever_tip(0.01)
    assert drop == pytest.approx(0.01 / 8, rel=1e-3)
    assert x_tip == pytest.approx(1.0, abs=1e-5)


@pytest.mark.parametrize("gamma", [0.5, 8.0, 200.0])
def test_boundary_conditions_and_moment_balance(gamma):
    shape = elastica(gamma)
    assert shape.theta[0] == pytest.approx(0.0, abs=1e-9)  # clamped horizontally
    assert shape.curvature[-1] == pytest.approx(0.0, abs=1e-7)  # no moment at the free end
    assert abs(shape.x[0]) < 1e-12 and abs(shape.z[0]) < 1e-12
    # the clamp carries the moment of the whole weight: theta'(0) = Gamma * integral of x ds
    moment = gamma * np.sum(0.5 * (shape.x[1:] + shape.x[:-1]) * np.diff(shape.s))
    assert shape.curvature[0] == pytest.approx(moment, rel=1e-5)
    assert np.all(np.diff(shape.theta) >= 0.0)  # bends down, never back up


@pytest.mark.parametrize("gamma", [8.0, 30.0])
def test_strip_is_inextensible(gamma):
    shape = elastica(gamma)
    arc_length = np.sum(np.hypot(np.diff(shape.x), np.diff(shape.z)))
    assert arc_length == pytest.approx(1.0, abs=1e-6)
    slope = np.arctan2(-np.diff(shape.z), np.diff(shape.x))  # the curve follows theta
    np.testing.assert_allclose(slope, 0.5 * (shape.theta[1:] + shape.theta[:-1]), atol=1e-5)


@pytest.mark.parametrize("gamma", [2.0, 8.0, 30.0, 200.0])
def test_tip_inverts_to_gamma(gamma):
    assert gamma_from_tip(*cantilever_tip(gamma)) == pytest.approx(gamma, rel=1e-6)
    length = 0.2
    x_tip, drop = cantilever_tip(gamma)
    assert bending_length_from_tip(length, length * x_tip, length * drop) == pytest.approx(
        length / gamma ** (1 / 3), rel=1e-6
    )


def test_heavy_strip_hangs_nearly_vertically():
    assert chord_angle(1000.0) > 80.0
    assert chord_angle(2.0) < chord_angle(8.0) < chord_angle(30.0) < chord_angle(1000.0)


def test_inversion_refuses_an_impossible_tip():
    with pytest.raises(ValueError, match="chord angle"):
        gamma_from_tip(0.0, 1.0)  # straight down: Gamma = infinity
    with pytest.raises(ValueError, match="positive"):
        elastica(-1.0)


# Cusick drape


def test_flat_specimen_has_drape_coefficient_one():
    x, triangles = polar_disc(R_SPECIMEN)
    dc = drape_coefficient(x, triangles, support_radius=R_SUPPORT, specimen_radius=R_SPECIMEN)
    assert dc == pytest.approx(1.0, abs=0.01)
    assert fold_count(x, triangles) == 0


def test_specimen_hanging_straight_down_has_drape_coefficient_zero():
    x, triangles = polar_disc(R_SPECIMEN)
    r = np.hypot(x[:, 0], x[:, 1])
    hanging = r > R_SUPPORT
    # onto the cylinder of the support's radius, lowered by the length beyond the edge
    x[hanging, :2] *= (R_SUPPORT / r[hanging])[:, None]
    x[hanging, 2] = -(r[hanging] - R_SUPPORT)
    dc = drape_coefficient(x, triangles, support_radius=R_SUPPORT, specimen_radius=R_SPECIMEN)
    assert dc == pytest.approx(0.0, abs=0.02)


@pytest.mark.parametrize("n", [5, 6, 8, 9])
def test_folded_outline_has_n_folds_and_its_area(n):
    x, triangles = polar_disc(R_SPECIMEN)
    phi = np.arctan2(x[:, 1], x[:, 0]) + 0.3  # folds away from the seam at -pi for some n, on it for others
    x[:, :2] *= (1 + 0.15 * np.cos(n * phi))[:, None]
    drape = measure_drape(x, triangles, support_radius=R_SUPPORT, specimen_radius=R_SPECIMEN)
    assert drape.fold_count == n
    assert drape.shadow_area == pytest.approx(np.pi * R_SPECIMEN**2 * (1 + 0.15**2 / 2), rel=0.01)
    assert fold_count(x, triangles, bins=180) == n


def test_overlapping_layers_count_once():
    x, triangles = polar_disc(R_SPECIMEN)
    cell = R_SPECIMEN / 200
    flat = shadow_area(x, triangles, cell=cell)
    assert shadow_area(x, np.vstack([triangles, triangles[::-1]]), cell=cell) == flat
    # fold the half x > a over onto the rest, 1 mm above: the union is the disc less the folded cap
    a = 0.05
    folded = x.copy()
    over = folded[:, 0] > a
    folded[over, 0] = 2 * a - folded[over, 0]
    folded[over, 2] = 1e-3
    cap = R_SPECIMEN**2 * math.acos(a / R_SPECIMEN) - a * math.sqrt(R_SPECIMEN**2 - a**2)
    assert shadow_area(folded, triangles, cell=cell) == pytest.approx(np.pi * R_SPECIMEN**2 - cap, rel=0.01)


def test_shadow_area_of_one_triangle_and_of_nothing():
    x = np.array([[0.0, 0.0, 0.0], [0.3, 0.0, 1.0], [0.0, 0.2, -1.0]])  # area 0.03 m^2 in projection
    assert shadow_area(x, np.array([[0, 1, 2]]), cell=1e-3) == pytest.approx(0.03, rel=0.01)
    assert shadow_area(x, np.array([[0, 2, 1]]), cell=1e-3) == pytest.approx(0.03, rel=0.01)  # either winding
    edge_on = np.array([[0.0, 0.0, 0.0], [0.3, 0.0, 0.0], [0.3, 0.0, 1.0]])
    assert shadow_area(edge_on, np.array([[0, 1, 2]]), cell=1e-3) == 0.0
    assert shadow_area(x, np.zeros((0, 3), np.int32), cell=1e-3) == 0.0
