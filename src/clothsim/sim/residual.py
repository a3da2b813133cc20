"""The convergence measure every iterative solver shares: the relative residual of the incremental potential.

A backward-Euler-type step of size dt minimises ``Phi(y) = |y - x_hat|^2_M' / (2 dt^2) + E(y)`` over the
free particles (``x_hat`` the inertial prediction, ``M'`` the mass matrix, possibly scaled for damping).
Its gradient ``g = M' (y - x_hat) / dt^2 - f_elastic(y)`` is a force imbalance [N]; the residual is
``|g| / |M g_grav|`` over the free particles, the imbalance as a fraction of the cloth's weight (1 N
without gravity). xpbd, vbd and implicit_euler all stop on this number (``solver.tolerance``) and report it
per frame, so a tolerance means the same thing whichever of them runs.
"""

import numpy as np
from numba import njit, prange

from clothsim.sim.elastic import elastic_forces
from clothsim.sim.model import Model

DEFAULT_TOLERANCE = 1e-3
DEFAULT_MAX_ITERATIONS = 50


def check_convergence_settings(solver: str, iterations: int | None, tolerance: float, max_iterations: int) -> None:
    """Raise ValueError unless ``iterations`` is None (auto) or >= 1, ``tolerance`` > 0 and ``max_iterations`` >= 1."""
    if iterations is not None and iterations < 1:
        raise ValueError(f"{solver} iterations must be >= 1 or auto, got {iterations}")
    if not tolerance > 0.0:
        raise ValueError(f"{solver} tolerance must be > 0, got {tolerance}")
    if max_iterations < 1:
        raise ValueError(f"{solver} max_iterations must be >= 1, got {max_iterations}")


def weight_norm(model: Model) -> float:
    """Return ``|M g|`` over the free particles [N], the residual's scale (1 N without gravity)."""
    free = model.inv_mass > 0.0
    return float(np.linalg.norm(model.mass[free]) * np.linalg.norm(model.gravity)) or 1.0


def potential_residual(
    model: Model, x: np.ndarray, x_hat: np.ndarray, inertia: np.ndarray, force: np.ndarray, weight: float
) -> float:
    """Return ``|M' (x - x_hat) / dt^2 - f_elastic(x)| / weight`` over the free particles [-].

    Args:
        model: The cloth.
        x: Positions [m], shape (N, 3).
        x_hat: The step's inertial prediction [m], shape (N, 3).
        inertia: ``M' / dt^2`` per particle [kg/s^2], shape (N,).
        force: Scratch for the elastic forces [N], shape (N, 3); overwritten.
        weight: ``weight_norm(model)`` [N].
    """
    elastic_forces(model, x, force)
    return float(np.sqrt(_imbalance_squared(x, x_hat, inertia, force, model.inv_mass))) / weight


@njit(cache=True, parallel=True)
def _imbalance_squared(x, x_hat, inertia, force, inv_mass):
    total = 0.0
    for p in prange(x.shape[0]):
        if inv_mass[p] == 0.0:
            continue
        for k in range(3):
            g = inertia[p] * (x[p, k] - x_hat[p, k]) - force[p, k]
            total += g * g
    return total


class ConvergenceTally:
    """What an iterative solver's steps did since the last ``take()``: worst residual, sweeps, steps at the cap.

    A solver with a fixed sweep count measures the residual (one elastic force evaluation, as much as a
    sweep) only on the first step after each ``take()``, i.e. once a frame (``first``), and adds None for
    the others.
    """

    def __init__(self) -> None:
        self.residual, self.sweeps, self.steps, self.capped = 0.0, 0, 0, 0

    @property
    def first(self) -> bool:
        """True before the first step since the last ``take()``."""
        return self.steps == 0

    def add(self, residual: float | None, sweeps: int, capped: bool) -> None:
        """Record one step that ended at ``residual`` [-] (None: not measured) after ``sweeps`` sweeps,
        ``capped`` if it hit the cap."""
        if residual is not None:
            self.residual = max(self.residual, residual)
        self.sweeps += sweeps
        self.steps += 1
        self.capped += int(capped)

    def take(self) -> dict:
        """Return ``residual``, ``sweeps`` (mean per step) and ``capped`` (steps) since the last call, and reset."""
        report = {"residual": self.residual, "sweeps": self.sweeps / max(self.steps, 1), "capped": self.capped}
        self.__init__()
        return report
