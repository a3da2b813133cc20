import numpy as np
import pytest

from clothsim.geometry.grid import build_grid
from clothsim.geometry.stencil import SpringClass, grid_springs
from clothsim.sim.material import Material, spring_stiffness

CLOTH = dict(density=0.2, stretch=(400.0, 900.0), shear=30.0, poisson=0.3, bend=(6e-5, 7e-5, 9e-5))
SPACING = (0.01, 0.015)  # hx != hy so that a swapped axis shows


def lattice(resolution, spacing, neighbourhood):
    """Return (x_rest, springs, offsets (S, 2)) of a grid with the given spacing [m]."""
    nx, ny = resolution
    mesh = build_grid(resolution, (spacing[0] * (nx - 1), spacing[1] * (ny - 1)))
    springs = grid_springs(resolution, mesh.x, neighbourhood)
    p, q = springs.pairs[:, 0], springs.pairs[:, 1]
    offsets = np.stack([q % nx - p % nx, q // nx - p // nx], axis=1)
    return mesh.x, springs, offsets


def lattice_tensor(offsets, stiffness, spacing):
    """Voigt C of the network from C_abcd = sum k l^2 n_a n_b n_c n_d / A_cell, one spring per offset per cell."""
    unique, first = np.unique(offsets, axis=0, return_index=True)
    hx, hy = spacing
    c = np.zeros((3, 3))
    for (di, dj), k in zip(unique, stiffness[first]):
        d = np.array([di * hx, dj * hy])
        length_squared = d @ d
        n = d / np.sqrt(length_squared)
        voigt = np.array([n[0] ** 2, n[1] ** 2, n[0] * n[1]])  # n_a n_b for (11, 22, 12)
        c += k * length_squared * np.outer(voigt, voigt) / (hx * hy)
    return c


# validation


@pytest.mark.parametrize(
    "change, field",
    [
        (dict(density=0.0), "density"),
        (dict(density=np.nan), "density"),
        (dict(stretch=(-1.0, 2.0)), "stretch"),
        (dict(stretch=(1.0, 2.0, 3.0)), "stretch"),
        (dict(shear=-1.0), "shear"),
        (dict(bend=(1e-5, -1e-6, 1e-5)), "bend"),
        (dict(bend=(1e-5, 1e-6, 1e-6)), "bend"),  # B(phi) < 0 near 60 degrees
        (dict(shear=np.inf), "shear"),
        (dict(damping=-0.1), "damping"),
        (dict(poisson=0.7), "poisson"),  # 1 - 0.49 * 900 / 400 < 0
        (dict(stretch=(0.0, 900.0)), "poisson"),
    ],
)
def test_invalid_fields_are_named_with_units(change, field):
    with pytest.raises(ValueError, match=rf"^{field}.*\[") as error:
        Material(**{**CLOTH, **change})
    assert "[" in str(error.value)


def test_shorthands_expand():
    material = Material(density=0.2, stretch=500.0, shear=20.0, poisson=0.0, bend=(2e-5, 4e-5))
    assert material.stretch == (500.0, 500.0)
    assert material.bend == pytest.approx((2e-5, 3e-5, 4e-5), rel=1e-15)
    assert Material(**{**CLOTH, "bend": 5e-5}).bend == (5e-5, 5e-5, 5e-5)


def test_poisson_limit_is_accepted_just_inside():
    Material(**{**CLOTH, "poisson": 0.66})  # 1 - 0.4356 * 2.25 = 0.0199 > 0


# membrane


def test_uniaxial_stress_gives_stretch_and_poisson():
    material = Material(**CLOTH)
    compliance = np.linalg.inv(material.membrane_matrix())
    strain_warp = compliance @ [1.0, 0.0, 0.0]
    assert 1.0 / strain_warp[0] == pytest.approx(400.0, rel=1e-12)
    assert -strain_warp[1] / strain_warp[0] == pytest.approx(0.3, rel=1e-12)
    assert strain_warp[2] == 0.0
    strain_weft = compliance @ [0.0, 1.0, 0.0]
    assert 1.0 / strain_weft[1] == pytest.approx(900.0, rel=1e-12)
    assert -strain_weft[0] / strain_weft[1] == pytest.approx(0.3 * 900.0 / 400.0, rel=1e-12)  # nu_21
    strain_shear = compliance @ [0.0, 0.0, 1.0]
    assert 1.0 / strain_shear[2] == pytest.approx(30.0, rel=1e-12)


def test_measured_coefficients_round_trip():
    c11, c22, c12, c33 = 205.352005, 1013.88629, 10.234077, 53.387184
    material = Material.from_measured(0.324, c11, c22, c12, c33, 6.4e-5, 7.3e-5, 9.7e-5)
    expected = np.array([[2 * c11, 2 * c12, 0.0], [2 * c12, 2 * c22, 0.0], [0.0, 0.0, c33 / 2]])
    np.testing.assert_allclose(material.membrane_matrix(), expected, rtol=1e-12, atol=1e-12)
    # the source's stress law s11 = 2 c11 G11 + 2 c12 G22, s12 = c33 G12 on e = (G11, G22, 2 G12)
    g11, g22, g12 = 1e-3, -2e-3, 5e-4
    stress = material.membrane_matrix() @ [g11, g22, 2 * g12]
    np.testing.assert_allclose(stress, [2 * c11 * g11 + 2 * c12 * g22, 2 * c12 * g11 + 2 * c22 * g22, c33 * g12])


def test_measured_coefficients_must_be_positive_definite():
    with pytest.raises(ValueError, match="c12"):
        Material.from_measured(0.2, 12.0, 3.0, -20.0, 17.0, 1e-5, 1e-5, 1e-5)


# bending


def test_bending_rigidity_through_the_three_measurements():
    material = Material(**CLOTH)
    b = material.bending_rigidity(np.radians([0.0, 45.0, 90.0]))
    np.testing.assert_allclose(b, [6e-5, 7e-5, 9e-5], rtol=1e-12)
    phi = np.linspace(0.0, np.pi, 37)
    np.testing.assert_allclose(material.bending_rigidity(-phi), material.bending_rigidity(phi))
    np.testing.assert_allclose(material.bending_rigidity(np.pi - phi), material.bending_rigidity(phi))
    assert material.bending_rigidity(np.radians(30.0)) != pytest.approx(material.bending_rigidity(np.radians(60.0)))


def test_bending_length():
    material = Material(**CLOTH)
    assert material.bending_length() == pytest.approx((6e-5 / (0.2 * 9.81)) ** (1 / 3), rel=1e-12)
    assert material.bending_length("weft") == pytest.approx((9e-5 / (0.2 * 9.81)) ** (1 / 3), rel=1e-12)
    assert material.bending_length("diagonal") == pytest.approx((7e-5 / (0.2 * 9.81)) ** (1 / 3), rel=1e-12)
    with pytest.raises(ValueError, match="direction"):
        material.bending_length("bias")


# spring mapping


@pytest.mark.parametrize("neighbourhood", [4, 8])
def test_lattice_tensor_matches_the_targets(neighbourhood):
    material = Material(**CLOTH)
    _, springs, offsets = lattice((5, 5), SPACING, neighbourhood)
    k = spring_stiffness(material, offsets, springs.spring_class, SPACING)
    c = lattice_tensor(offsets, k, SPACING)
    assert c[0, 0] == pytest.approx(400.0, rel=1e-12)
    assert c[1, 1] == pytest.approx(900.0, rel=1e-12)
    assert c[2, 2] == pytest.approx(30.0 if neighbourhood == 8 else 0.0, abs=1e-9)
    assert c[0, 1] == pytest.approx(c[2, 2], abs=1e-9)  # Cauchy relation of central springs


def test_shear_spring_formula():
    hx, hy = SPACING
    offsets = [(1, 0), (-1, 1), (0, 1), (1, 1)]
    classes = [SpringClass.STRUCTURAL, SpringClass.SHEAR, SpringClass.STRUCTURAL, SpringClass.SHEAR]
    k = spring_stiffness(Material(**CLOTH), offsets, classes, SPACING)
    assert k[1] == k[3] == pytest.approx(30.0 * (hx**2 + hy**2) / (2 * hx * hy), rel=1e-12)
    assert k[0] == pytest.approx((400.0 - 30.0 * hx**2 / hy**2) * hy / hx, rel=1e-12)


def test_structural_springs_clamp_at_zero():
    soft = Material(density=0.2, stretch=(5.0, 1.0), shear=9.0, poisson=0.0, bend=1e-5)
    offsets = [(1, 0), (-1, 1), (0, 1), (1, 1)]
    classes = [SpringClass.STRUCTURAL, SpringClass.SHEAR, SpringClass.STRUCTURAL, SpringClass.SHEAR]
    k = spring_stiffness(soft, offsets, classes, (0.01, 0.01))
    assert k[0] == 0.0 and k[2] == 0.0 and k[1] == pytest.approx(9.0)


def test_offsets_must_match_classes():
    with pytest.raises(ValueError, match="class"):
        spring_stiffness(Material(**CLOTH), [(1, 1)], [SpringClass.STRUCTURAL], SPACING)


def strained_energy_density(neighbourhood, strain):
    """Spring energy per rest area [J/m^2] of interior particles of a grid under Green strain (G11, G22, 2 G12)."""
    nx, ny = 14, 12
    x_rest, springs, offsets = lattice((nx, ny), SPACING, neighbourhood)
    k = spring_stiffness(Material(**CLOTH), offsets, springs.spring_class, SPACING)
    green = np.array([[strain[0], strain[2] / 2], [strain[2] / 2, strain[1]]])
    values, vectors = np.linalg.eigh(np.eye(2) + 2 * green)
    stretch = vectors @ np.diag(np.sqrt(values)) @ vectors.T  # F^T F = I + 2 G exactly
    x = x_rest.copy()
    x[:, :2] = x_rest[:, :2] @ stretch.T
    p, q = springs.pairs[:, 0], springs.pairs[:, 1]
    energy = 0.5 * k * (np.linalg.norm(x[q] - x[p], axis=1) - springs.rest_length) ** 2
    # each particle owns half of each spring it ends: one whole spring per offset for an interior particle
    per_particle = np.zeros(nx * ny)
    np.add.at(per_particle, p, 0.5 * energy)
    np.add.at(per_particle, q, 0.5 * energy)
    i, j = np.arange(nx * ny) % nx, np.arange(nx * ny) // nx
    interior = (i >= 2) & (i < nx - 2) & (j >= 2) & (j < ny - 2)
    return per_particle[interior].sum() / (interior.sum() * SPACING[0] * SPACING[1]), lattice_tensor(
        offsets, k, SPACING
    )


@pytest.mark.parametrize("neighbourhood", [4, 8])
@pytest.mark.parametrize("strain", [(1e-4, 0.0, 0.0), (0.0, 1e-4, 0.0), (0.0, 0.0, 1e-4), (1e-4, -0.5e-4, 0.7e-4)])
def test_strained_grid_energy(neighbourhood, strain):
    # tolerance 1e-3: the springs are nonlinear in x at relative order strain = 1e-4
    density, c_lattice = strained_energy_density(neighbourhood, strain)
    e = np.asarray(strain)
    assert density == pytest.approx(0.5 * e @ c_lattice @ e, rel=1e-3)
    if np.count_nonzero(e) == 1 and (neighbourhood == 8 or e[2] == 0.0):
        # a single strain component sees the material's own stiffness: stretch or shear
        target = np.diag([400.0, 900.0, 30.0])
        assert density == pytest.approx(0.5 * e @ target @ e, rel=1e-3)


@pytest.mark.parametrize("offset", [(2, 0), (0, 2), (2, 1), (-1, 2), (2, 2)])
def test_bend_spring_stores_the_continuum_energy_at_the_reference_curvature(offset):
    material = Material(**CLOTH)
    hx, hy = SPACING
    k = spring_stiffness(material, [offset], [SpringClass.BEND], SPACING)[0]
    d = np.array([offset[0] * hx, offset[1] * hy])
    length = np.linalg.norm(d)
    phi = np.arctan2(d[1], d[0])
    kappa_ref = 0.1 / min(hx, hy)

    def energy(kappa):
        # the spring's endpoints on an arc of curvature kappa along it: chord 2 sin(kappa l / 2) / kappa
        chord = 2.0 * np.sin(kappa * length / 2.0) / kappa
        return 0.5 * k * (length - chord) ** 2

    continuum = 0.5 * material.bending_rigidity(phi) * kappa_ref**2 * hx * hy
    # tolerance 1 %: the chord formula kappa^2 l^3 / 24 drops terms of relative order (kappa l)^2 / 80 <= 1e-3
    assert energy(kappa_ref) == pytest.approx(continuum, rel=1e-2)
    assert energy(2 * kappa_ref) / energy(kappa_ref) == pytest.approx(16.0, rel=2e-2)  # kappa^4, not kappa^2
