"""Discrete bending: fibres on grids, hinges on other meshes, against the orthotropic plate energy
``E = 1/2 int B_warp k11^2 + B_weft k22^2 + 4 B_twist k12^2 dA`` with ``B_twist = B_diag - (B_warp + B_weft) / 4``."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from clothsim.geometry.disc import build_disc
from clothsim.geometry.grid import build_grid
from clothsim.geometry.mesh import TriangleMesh
from clothsim.geometry.stencil import NO_SPRINGS
from clothsim.sim.elastic import elastic_energy, elastic_forces
from clothsim.sim.material import Material
from clothsim.sim.model import Model, build_model

BEND = (4e-4, 3e-4, 1e-4)  # warp, diagonal, weft [N*m]
TWIST = BEND[1] - (BEND[0] + BEND[2]) / 4.0  # 1.75e-4 N*m
# bending only (no membrane), so that the elastic energy is the bending energy
FIBRES = Material(density=0.2, stretch=0.0, shear=0.0, poisson=0.0, bend=BEND, damping=0.0)
ISOTROPIC = Material(density=0.2, stretch=0.0, shear=0.0, poisson=0.0, bend=2e-4, damping=0.0)
KAPPA = 4.0  # cylinder curvature [1/m]
SIDE = 0.5  # square grid side [m]


def bending_model(mesh: TriangleMesh, material: Material = FIBRES) -> Model:
    return build_model(
        mesh, NO_SPRINGS, stiffness=0.0, mass=0.01, material=material, continuum=True, gravity=(0.0, 0.0, 0.0)
    )


def cylinder(x: np.ndarray, kappa: float, angle: float) -> np.ndarray:
    """Roll the flat sheet ``x`` isometrically onto a cylinder of curvature kappa along direction ``angle``."""
    direction = np.array([np.cos(angle), np.sin(angle), 0.0])
    s = x @ direction
    rolled = x - np.outer(s, direction) + np.outer(np.sin(kappa * s) / kappa, direction)
    rolled[:, 2] = (1.0 - np.cos(kappa * s)) / kappa
    return rolled


def equilateral_lattice(rows: int, spacing: float) -> TriangleMesh:
    """A flat rows x rows lattice of equilateral triangles (alternate rows shifted by half a spacing)."""
    j, i = np.divmod(np.arange(rows * rows), rows)
    x = np.zeros((rows * rows, 3))
    x[:, 0] = (i + 0.5 * (j % 2) - 0.5 * (rows - 1)) * spacing
    x[:, 1] = (j - 0.5 * (rows - 1)) * spacing * np.sqrt(3.0) / 2.0
    triangles = []
    for row in range(rows - 1):
        for col in range(rows - 1):
            a, b, c, d = col + rows * row, col + 1 + rows * row, col + rows * (row + 1), col + 1 + rows * (row + 1)
            triangles += [(a, b, c), (b, d, c)] if row % 2 == 0 else [(a, b, d), (a, d, c)]
    return TriangleMesh(x=x, triangles=np.array(triangles), uv=x[:, :2] + 0.5)


MESHES = {
    "fibres": lambda: bending_model(build_grid((7, 5), (0.4, 0.3))),
    "hinges": lambda: bending_model(build_disc(0.2, 3)),
}


# fibres on a grid


def fibre_cylinder_energy(n: int, axis: int) -> float:
    """Energy per area [J/m^2] of an n x n grid rolled to curvature KAPPA along grid axis ``axis``."""
    model = bending_model(build_grid((n, n), (SIDE, SIDE)))
    return elastic_energy(model, cylinder(model.x_rest, KAPPA, 0.5 * np.pi * axis)) / SIDE**2


@pytest.mark.parametrize("axis, rigidity", [(0, BEND[0]), (1, BEND[2])], ids=["warp", "weft"])
def test_fibre_cylinder_is_the_discrete_beam_and_converges_to_b_kappa_squared_over_2(axis, rigidity):
    """A cylinder bent along x stores B_warp kappa^2 / 2 per area, along y B_weft kappa^2 / 2.

    Discrete value, exactly: each fibre element's second difference on the circle is
    ``2 (1 - cos kappa h) / kappa``, and the two end columns (area h L / 2 each) have no element, so
    ``E / A = B kappa^2 / 2 (1 - h / L) (2 (1 - cos kappa h) / (kappa h)^2)^2``: first order in h.
    Measured relative error against B kappa^2 / 2 (kappa = 4 / m, L = 0.5 m), same along both axes:

        n        5       9       17      33      65
        error  -28.1%  -13.4%  -6.49%  -3.19%  -1.58%
    """
    continuum = 0.5 * rigidity * KAPPA**2
    errors = []
    for n in (5, 9, 17, 33, 65):
        h = SIDE / (n - 1)
        discrete = continuum * (1.0 - h / SIDE) * (2.0 * (1.0 - np.cos(KAPPA * h)) / (KAPPA * h) ** 2) ** 2
        energy = fibre_cylinder_energy(n, axis)
        assert energy == pytest.approx(discrete, rel=1e-10)
        errors.append(energy / continuum - 1.0)
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert np.all((ratios > 1.9) & (ratios < 2.2)), errors  # first order: the error halves with h
    assert abs(errors[-1]) < 0.02


def test_twist_stores_2_b_twist_t_squared_per_area():
    """z = t x y has k11 = k22 = 0, k12 = t: the plate stores ``1/2 4 B_twist t^2 = 2 B_twist t^2`` per area.

    Each cell's twist element sees ``x_ij - x_i+1,j - x_i,j+1 + x_i+1,j+1 = t hx hy`` and stores
    ``4 B_twist / (hx hy) (t hx hy)^2 / 2 = 2 B_twist t^2 hx hy``; the fibres stay straight. Exact on any grid.
    """
    size, t = (0.5, 0.3), 3.0  # [m], [1/m]
    model = bending_model(build_grid((7, 4), size))
    x = model.x_rest.copy()
    x[:, 2] = t * x[:, 0] * x[:, 1]
    assert elastic_energy(model, x) == pytest.approx(2.0 * TWIST * t**2 * size[0] * size[1], rel=1e-12)


def test_diagonal_bend_converges_to_b_diagonal():
    """z = kappa (x + y)^2 / 4 bends along 45 deg: k11 = k22 = k12 = kappa / 2, so the plate stores
    ``kappa^2 / 8 (B_warp + B_weft + 4 B_twist) = B_diag kappa^2 / 2`` per area.

    Discrete, exactly (second differences of a quadratic are exact; end columns and rows carry no fibre):
    ``kappa^2 / 8 ((B_warp + B_weft)(1 - h / L) + 4 B_twist)``. Measured error against B_diag kappa^2 / 2:

        n        5       9       17      33
        error  -10.4%  -5.21%  -2.60%  -1.30%
    """
    continuum = 0.5 * BEND[1] * KAPPA**2
    errors = []
    for n in (5, 9, 17, 33):
        model = bending_model(build_grid((n, n), (SIDE, SIDE)))
        x = model.x_rest.copy()
        x[:, 2] = 0.25 * KAPPA * (x[:, 0] + x[:, 1]) ** 2
        energy = elastic_energy(model, x) / SIDE**2
        h = SIDE / (n - 1)
        discrete = KAPPA**2 / 8.0 * ((BEND[0] + BEND[2]) * (1.0 - h / SIDE) + 4.0 * TWIST)
        assert energy == pytest.approx(discrete, rel=1e-10)
        errors.append(energy / continuum - 1.0)
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert np.all((ratios > 1.9) & (ratios < 2.1)), errors
    assert abs(errors[-1]) < 0.015


# hinges on other meshes


def hinge_cylinder_error(mesh: TriangleMesh, material: Material, angle: float) -> float:
    """Relative error of the rolled mesh's energy per rest area against ``B kappa^2 / 2`` (isotropic B)."""
    model = bending_model(mesh, material)
    energy = elastic_energy(model, cylinder(model.x_rest, KAPPA, angle)) / model.membrane_area.sum()
    return energy / (0.5 * material.bend[0] * KAPPA**2) - 1.0


def test_hinge_cylinder_on_an_equilateral_lattice_converges():
    """On equilateral triangles the hinge energy converges to B kappa^2 / 2, first order (boundary hinges).

    Measured relative error (kappa = 4 / m, a 0.5 m wide lattice):

        rows            17      33      65
        along x       -3.62%  -1.77%  -0.88%
        along y       -6.43%  -3.17%  -1.57%
    """
    lattices = [equilateral_lattice(rows, SIDE / (rows - 1)) for rows in (17, 33, 65)]
    for angle in (0.0, 0.5 * np.pi):
        errors = np.array([hinge_cylinder_error(mesh, ISOTROPIC, angle) for mesh in lattices])
        ratios = errors[:-1] / errors[1:]
        assert np.all((ratios > 1.9) & (ratios < 2.2)), errors
        assert abs(errors[-1]) < 0.02


def test_hinge_cylinder_on_a_disc_is_isotropic():
    """An isotropic B bends the same along every direction of the disc's mesh (to 0.2 %, measured 0.03 %)."""
    mesh = build_disc(0.25, 16)
    errors = [hinge_cylinder_error(mesh, ISOTROPIC, angle) for angle in (0.0, np.pi / 3, 0.5 * np.pi, 2.0)]
    assert np.ptp(errors) < 0.002
    assert abs(errors[0]) < 0.2  # order of magnitude; the convergence test below is the precise one


@pytest.mark.xfail(
    strict=True,
    reason="hinge bending on build_disc converges to ~1.15 B kappa^2 / 2, not B kappa^2 / 2: the edge hinge "
    "energy depends on triangle shape and is calibrated for equilateral triangles only",
)
def test_hinge_cylinder_on_a_disc_converges_to_b_kappa_squared_over_2():
    """Measured relative error of a disc (radius 0.25 m) rolled to kappa = 4 / m, isotropic B:

        rings       4       8       16      32      64
        error     -1.1%   +7.2%   +11.3%  +13.3%  +14.3%

    (direction-independent; a lattice jittered by 0.2 spacings behaves alike, +7 % at 65 rows).
    """
    errors = np.abs([hinge_cylinder_error(build_disc(0.25, rings), ISOTROPIC, 0.0) for rings in (8, 16, 32)])
    assert np.all(np.diff(errors) < 0.0), errors
    assert errors[-1] < 0.03


# invariants of every bending element


@pytest.mark.parametrize("kind", MESHES)
def test_flat_states_and_rigid_motions_store_nothing(kind):
    """The weights annihilate every affine image of the flat rest sheet: rest, rigid motions and any affine map."""
    model = MESHES[kind]()
    rng = np.random.default_rng(2)
    rotation = Rotation.random(random_state=rng).as_matrix()
    affine = np.eye(3) + 0.3 * rng.normal(size=(3, 3))
    scale = float(model.bend_stiffness.max() * np.abs(model.bend_weight).max() * 1e-3)  # force of a 1 mm fold
    for x in (model.x_rest, model.x_rest @ rotation.T + rng.normal(size=3), model.x_rest @ affine.T + 1.0):
        assert elastic_energy(model, x) < 1e-24
        np.testing.assert_allclose(elastic_forces(model, x), 0.0, rtol=0, atol=1e-10 * scale)


@pytest.mark.parametrize("kind", MESHES)
def test_forces_are_minus_the_energy_gradient_with_zero_net_force_and_torque(kind):
    model = MESHES[kind]()
    rng = np.random.default_rng(9)
    x = model.x_rest + 0.02 * rng.normal(size=model.x_rest.shape) + (0.5, 0.2, -0.3)
    f = elastic_forces(model, x)
    # the energy is quadratic: central differences are exact up to round-off (~1e-16 J / 1e-6 m)
    step, gradient = 1e-6, np.zeros_like(x)
    for p in range(len(x)):
        for k in range(3):
            plus, minus = x.copy(), x.copy()
            plus[p, k] += step
            minus[p, k] -= step
            gradient[p, k] = (elastic_energy(model, plus) - elastic_energy(model, minus)) / (2.0 * step)
    np.testing.assert_allclose(f, -gradient, rtol=0, atol=1e-7 * np.abs(f).max())
    scale = np.abs(f).sum()
    np.testing.assert_allclose(f.sum(axis=0), 0.0, rtol=0, atol=1e-13 * scale)
    np.testing.assert_allclose(np.cross(x, f).sum(axis=0), 0.0, rtol=0, atol=1e-13 * scale * np.abs(x).max())
