"""The assembled elastic Hessian: exact where no projection acts, symmetric positive semi-definite everywhere."""

import numpy as np
import pytest

from clothsim.geometry.grid import build_grid
from clothsim.geometry.mesh import lumped_vertex_area
from clothsim.geometry.stencil import grid_springs
from clothsim.sim.elastic import elastic_forces
from clothsim.sim.hessian import assemble, block_pattern, to_scipy
from clothsim.sim.material import Material
from clothsim.sim.model import Model, build_model

MATERIAL = Material(density=0.2, stretch=(400.0, 900.0), shear=60.0, poisson=0.3, bend=(4e-4, 3e-4, 1e-4))
RESOLUTION = (6, 5)


@pytest.fixture(scope="module")
def model() -> Model:
    """Springs (all 24 neighbours, 50 N/m), membrane and fibre bending on one tilted grid."""
    mesh = build_grid(RESOLUTION, (0.5, 0.4), rotation=(20.0, 10.0, 30.0))
    springs = grid_springs(RESOLUTION, mesh.x, 24)
    return build_model(
        mesh, springs, stiffness=50.0, mass=0.2 * lumped_vertex_area(mesh.x, mesh.triangles),
        material=MATERIAL, continuum=True, gravity=(0.0, 0.0, 0.0),
    )  # fmt: skip


def hessian(model: Model, x: np.ndarray) -> np.ndarray:
    """The assembled Hessian at x [N/m], dense, shape (3N, 3N)."""
    pattern = block_pattern(model)
    values = np.zeros((pattern.block_count, 3, 3))
    assemble(model, pattern, x, values)
    return to_scipy(pattern, values).toarray()


def force_jacobian(model: Model, x: np.ndarray, step: float = 1e-6) -> np.ndarray:
    """``-d f / d x`` by central differences [N/m], shape (3N, 3N)."""
    flat = x.ravel()
    jacobian = np.zeros((flat.size, flat.size))
    for column in range(flat.size):
        plus, minus = flat.copy(), flat.copy()
        plus[column] += step
        minus[column] -= step
        f_plus, f_minus = (elastic_forces(model, y.reshape(x.shape)).ravel() for y in (plus, minus))
        jacobian[:, column] = -(f_plus - f_minus) / (2.0 * step)
    return jacobian


def rigid_modes(x: np.ndarray) -> list[np.ndarray]:
    """The three translations and the three infinitesimal rotations about the centroid of x, flattened."""
    centred = x - x.mean(axis=0)
    modes = []
    for axis in np.eye(3):
        modes.append(np.broadcast_to(axis, x.shape).ravel())
        modes.append(np.cross(axis, centred).ravel())
    return modes


def test_rest_hessian_is_the_force_jacobian(model):
    """At rest no projection acts (no stress, springs at rest length): assembled = exact Hessian.

    Central differences with step 1e-6 m: measured 1e-10 relative to the largest entry.
    """
    x = np.array(model.x_rest)
    assembled = hessian(model, x)
    np.testing.assert_allclose(assembled, force_jacobian(model, x), rtol=0, atol=1e-8 * np.abs(assembled).max())
    for mode in rigid_modes(x):  # all six rigid modes cost nothing at rest
        np.testing.assert_allclose(assembled @ mode, 0.0, rtol=0, atol=1e-12 * np.abs(assembled).max())


def test_hessian_is_exact_in_uniform_tension(model):
    """Stretched by 10 % every way, every stress and spring tension is positive: nothing is projected,
    so the Gauss-Newton plus geometric membrane term and the spring blocks are the exact Hessian."""
    rng = np.random.default_rng(4)
    centre = model.x_rest.mean(axis=0)
    x = centre + 1.1 * (model.x_rest - centre) + 1e-3 * rng.normal(size=model.x_rest.shape)
    assembled = hessian(model, x)
    np.testing.assert_allclose(assembled, force_jacobian(model, x), rtol=0, atol=1e-8 * np.abs(assembled).max())


def test_hessian_is_symmetric_psd_with_translations_in_its_null_space(model):
    rng = np.random.default_rng(3)
    x = model.x_rest + 0.03 * rng.normal(size=model.x_rest.shape)  # compressed and stretched elements
    assembled = hessian(model, x)
    largest = np.abs(assembled).max()
    np.testing.assert_allclose(assembled, assembled.T, rtol=0, atol=1e-14 * largest)
    eigenvalues = np.linalg.eigvalsh(assembled)
    assert eigenvalues[0] >= -1e-9 * eigenvalues[-1]
    # the exact Hessian here is indefinite, so the projection is what makes the assembled one PSD
    exact = force_jacobian(model, x)
    assert np.linalg.eigvalsh(0.5 * (exact + exact.T))[0] < -1e-3 * eigenvalues[-1]
    for translation in rigid_modes(x)[::2]:
        np.testing.assert_allclose(assembled @ translation, 0.0, rtol=0, atol=1e-13 * largest)
