"""Linear stability of the spring network: its stiffest mode, from a sparse eigenvalue solve."""

import numpy as np
import numpy.typing as npt
import scipy.sparse as sp
from scipy.sparse.linalg import ArpackError, ArpackNoConvergence, eigsh

from clothsim.sim.hessian import assemble, block_pattern, to_scipy
from clothsim.sim.model import Model


def stiffness_matrix(model: Model, spring_stiffness: npt.ArrayLike) -> sp.csr_matrix:
    """Return the rest-state stiffness matrix K [N/m], shape (3N, 3N).

    Each spring with constant k and rest direction n contributes ``k n n^T`` to its two diagonal
    blocks and ``-k n n^T`` to its off-diagonal blocks; at rest the springs carry no tension, so the
    geometric stiffness term vanishes.
    """
    p, q = model.springs[:, 0].astype(np.int64), model.springs[:, 1].astype(np.int64)
    d = model.x_rest[q] - model.x_rest[p]
    n = d / np.linalg.norm(d, axis=1)[:, None]
    block = np.asarray(spring_stiffness, dtype=np.float64)[:, None, None] * n[:, :, None] * n[:, None, :]
    a, b = np.meshgrid(np.arange(3), np.arange(3), indexing="ij")
    rows, cols, values = [], [], []
    for first, second, sign in ((p, p, 1.0), (q, q, 1.0), (p, q, -1.0), (q, p, -1.0)):
        rows.append((3 * first[:, None, None] + a).ravel())
        cols.append((3 * second[:, None, None] + b).ravel())
        values.append((sign * block).ravel())
    size = 3 * model.particle_count
    return sp.csr_matrix((np.concatenate(values), (np.concatenate(rows), np.concatenate(cols))), shape=(size, size))


def elastic_stiffness_matrix(model: Model) -> sp.csr_matrix:
    """Return the rest-state Hessian of every elastic term [N/m], shape (3N, 3N): springs, membrane, bending."""
    pattern = block_pattern(model)
    values = np.zeros((pattern.block_count, 3, 3))
    assemble(model, pattern, np.ascontiguousarray(model.x_rest), values)
    return to_scipy(pattern, values).tocsr()


def largest_eigenvalue(
    model: Model, spring_stiffness: npt.ArrayLike, weight: npt.ArrayLike, *, continuum: bool = False
) -> float:
    """Return the largest eigenvalue of ``W^(1/2) K W^(1/2)`` with ``W = diag(weight)`` per particle.

    K is the springs' stiffness matrix with constants ``spring_stiffness``, or with ``continuum`` the
    full elastic Hessian at rest (``elastic_stiffness_matrix``). With ``weight = inv_mass`` this is
    ``omega_max^2`` [1/s^2] of the free, pinned-aware mesh. Uses
    Lanczos (ARPACK); if it does not converge, falls back to the Gershgorin bound, which is an upper
    bound and therefore still safe for a stability limit.
    """
    continuum = continuum and model.continuum
    if model.spring_count == 0 and not continuum:
        return 0.0
    root = np.sqrt(np.repeat(np.asarray(weight, dtype=np.float64), 3))
    scale = sp.diags(root)
    stiffness = elastic_stiffness_matrix(model) if continuum else stiffness_matrix(model, spring_stiffness)
    matrix = (scale @ stiffness @ scale).tocsr()
    try:
        value = eigsh(matrix, k=1, which="LA", tol=1e-4, maxiter=2000, return_eigenvectors=False)[0]
        return float(max(value, 0.0))
    except (ArpackNoConvergence, ArpackError):
        return float(np.max(np.abs(matrix).sum(axis=1)))
