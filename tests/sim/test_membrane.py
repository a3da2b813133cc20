"""Anisotropic StVK membrane: forces are the energy's gradient, rigid motions are free, and a homogeneous
strain stores exactly ``A e^T C e / 2`` with the warp along the cloth's own first axis."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from clothsim.core.linalg import rotation_matrix_xyz
from clothsim.geometry.disc import build_disc
from clothsim.geometry.grid import build_grid
from clothsim.geometry.mesh import TriangleMesh, lumped_vertex_area
from clothsim.geometry.stencil import NO_SPRINGS
from clothsim.sim.elastic import elastic_energy, elastic_forces
from clothsim.sim.material import Material
from clothsim.sim.model import Model, build_model

# membrane only (no bending), strongly orthotropic: C11 = 501.6, C22 = 1128.5, C12 = 338.6, C33 = 60 [N/m]
MEMBRANE = Material(density=0.2, stretch=(400.0, 900.0), shear=60.0, poisson=0.3, bend=0.0, damping=0.0)
GRID_SIZE = (0.4, 0.3)  # [m]


def continuum_model(mesh: TriangleMesh, material: Material = MEMBRANE) -> Model:
    """A free continuum cloth with masses lumped from the material's areal density."""
    mass = material.density * lumped_vertex_area(mesh.x, mesh.triangles)
    return build_model(
        mesh, NO_SPRINGS, stiffness=0.0, mass=mass, material=material, continuum=True, gravity=(0.0, 0.0, 0.0)
    )


MESHES = {
    "grid": lambda: build_grid((6, 5), GRID_SIZE),
    "disc": lambda: build_disc(0.2, 3),
}


def force_scale(model: Model) -> float:
    """A force [N] that the membrane reaches at unit strain on one cell: C_max * cell size."""
    return float(np.abs(model.membrane_matrix).max() * np.sqrt(model.membrane_area.max()))


def finite_difference_gradient(model: Model, x: np.ndarray, step: float) -> np.ndarray:
    """Return dE/dx by central differences [N], shape (N, 3)."""
    gradient = np.zeros_like(x)
    for p in range(len(x)):
        for k in range(3):
            plus, minus = x.copy(), x.copy()
            plus[p, k] += step
            minus[p, k] -= step
            gradient[p, k] = (elastic_energy(model, plus) - elastic_energy(model, minus)) / (2.0 * step)
    return gradient


@pytest.mark.parametrize("mesh", MESHES)
def test_forces_are_minus_the_energy_gradient(mesh):
    model = continuum_model(MESHES[mesh]())
    rng = np.random.default_rng(11)
    x = model.x_rest + 0.02 * rng.normal(size=model.x_rest.shape)  # strains of tens of percent, some compressed
    f = elastic_forces(model, x)
    # central differences with step 1e-6 m: truncation ~1e-12, round-off ~1e-16 J / 1e-6 m; measured 1e-10
    gradient = finite_difference_gradient(model, x, 1e-6)
    np.testing.assert_allclose(f, -gradient, rtol=0, atol=1e-8 * np.abs(f).max())
    assert np.abs(f).max() > 1.0  # a real deformation, not a vacuous comparison


@pytest.mark.parametrize("mesh", MESHES)
def test_rest_and_rigid_motions_store_nothing(mesh):
    model = continuum_model(MESHES[mesh]())
    rng = np.random.default_rng(3)
    rotation = Rotation.random(random_state=rng).as_matrix()
    moved = model.x_rest @ rotation.T + rng.normal(size=3)
    # strain round-off ~1e-15: energy ~ C e^2 A ~ 1e-29 J, forces ~ C e h ~ 1e-13 N
    for x in (model.x_rest, moved):
        assert elastic_energy(model, x) < 1e-20
        np.testing.assert_allclose(elastic_forces(model, x), 0.0, rtol=0, atol=1e-12 * force_scale(model))


@pytest.mark.parametrize("mesh", MESHES)
def test_forces_have_zero_net_force_and_torque(mesh):
    model = continuum_model(MESHES[mesh]())
    rng = np.random.default_rng(5)
    x = model.x_rest + 0.03 * rng.normal(size=model.x_rest.shape) + (0.3, -0.2, 1.0)  # off the origin
    f = elastic_forces(model, x)
    scale = np.abs(f).sum()
    np.testing.assert_allclose(f.sum(axis=0), 0.0, rtol=0, atol=1e-13 * scale)
    np.testing.assert_allclose(np.cross(x, f).sum(axis=0), 0.0, rtol=0, atol=1e-13 * scale * np.abs(x).max())


def voigt_green_strain(deformation: np.ndarray) -> np.ndarray:
    """Return ``e = (G11, G22, 2 G12)`` of a 3 x 2 deformation gradient F, ``G = (F^T F - I) / 2``."""
    green = 0.5 * (deformation.T @ deformation - np.eye(2))
    return np.array([green[0, 0], green[1, 1], 2.0 * green[0, 1]])


def stored_energy(e: np.ndarray, area: float) -> float:
    """``A e^T C e / 2`` [J] with C of ``MEMBRANE``."""
    return 0.5 * area * float(e @ MEMBRANE.membrane_matrix() @ e)


@pytest.mark.parametrize(
    "deformation",
    [
        np.array([[1.2, 0.0], [0.0, 1.0], [0.0, 0.0]]),  # uniaxial strain along the warp (grid x)
        np.array([[1.0, 0.0], [0.0, 0.9], [0.0, 0.0]]),  # uniaxial compression along the weft (grid y)
        np.array([[1.1, 0.15], [-0.05, 0.95], [0.2, 0.1]]),  # general: tests C12 and C33 too
    ],
    ids=["warp", "weft", "general"],
)
def test_homogeneous_strain_stores_a_e_c_e_over_2(deformation):
    model = continuum_model(build_grid((5, 4), GRID_SIZE))
    x = model.x_rest[:, :2] @ deformation.T  # the flat rest grid mapped by F
    area = GRID_SIZE[0] * GRID_SIZE[1]
    expected = stored_energy(voigt_green_strain(deformation), area)
    assert elastic_energy(model, x) == pytest.approx(expected, rel=1e-10)
    # a homogeneous strain of the whole sheet loads only its boundary
    f = elastic_forces(model, x)
    interior = [i + 5 * j for i in range(1, 4) for j in range(1, 3)]
    np.testing.assert_allclose(f[interior], 0.0, rtol=0, atol=1e-10 * np.abs(f).max())


def uniaxial_stress_energy(rotation_deg: tuple[float, float, float], axis: int, green: float) -> float:
    """Energy [J] of the grid stretched along its own axis ``axis`` to Green strain ``green``, free laterally.

    The lateral Green strain that a free edge takes is ``-nu green``: ``nu = poisson`` (nu_12) for a warp load,
    ``nu_21 = poisson * stretch[1] / stretch[0]`` for a weft load; the plane is then under uniaxial stress.
    """
    model = continuum_model(build_grid((5, 4), GRID_SIZE, rotation=rotation_deg))
    nu = MEMBRANE.poisson if axis == 0 else MEMBRANE.poisson * MEMBRANE.stretch[1] / MEMBRANE.stretch[0]
    stretch = np.ones(3)
    stretch[axis] = np.sqrt(1.0 + 2.0 * green)
    stretch[1 - axis] = np.sqrt(1.0 - 2.0 * nu * green)
    rotation = rotation_matrix_xyz(rotation_deg)
    # stretch in the cloth's frame: x_rest = R p (centre at the origin), x = R diag(stretch) p
    x = model.x_rest @ rotation @ np.diag(stretch) @ rotation.T
    return elastic_energy(model, x)


@pytest.mark.parametrize("rotation_deg", [(0.0, 0.0, 0.0), (25.0, -40.0, 60.0)], ids=["flat", "rotated"])
def test_warp_and_weft_carry_their_own_tensile_stiffness(rotation_deg):
    """Uniaxial stress along the warp stores ``A E1 e^2 / 2`` and along the weft ``A E2 e^2 / 2``.

    The grid's first axis is the warp wherever the grid is turned: the warp follows the cloth, not the world.
    """
    green, area = 0.05, GRID_SIZE[0] * GRID_SIZE[1]
    warp = uniaxial_stress_energy(rotation_deg, 0, green)
    weft = uniaxial_stress_energy(rotation_deg, 1, green)
    assert warp == pytest.approx(0.5 * area * MEMBRANE.stretch[0] * green**2, rel=1e-10)
    assert weft == pytest.approx(0.5 * area * MEMBRANE.stretch[1] * green**2, rel=1e-10)
    assert warp / weft == pytest.approx(400.0 / 900.0, rel=1e-10)
