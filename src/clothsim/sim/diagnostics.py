"""Divergence checks run after every frame: non-finite values, runaway kinetic energy and speed, runaway stretch."""

import numpy as np

from clothsim.sim.model import Model
from clothsim.sim.state import State

RUNAWAY_SPEED = 1000.0
"""Speed [m/s] beyond which a cloth particle can only be the product of an unstable step."""

RUNAWAY_KINETIC_ENERGY = 5000.0
"""Kinetic energy per kilogram of cloth [J/kg] (an RMS speed of 100 m/s) beyond which the whole cloth runs away."""

RUNAWAY_STRAIN = 10.0
"""Spring strain (L - L0) / L0 beyond which the network has blown apart."""


def diagnose(model: Model, state: State) -> str | None:
    """Return what went wrong with ``state`` (naming the worst particle), or None if it is sound."""
    finite = np.isfinite(state.x).all(axis=1) & np.isfinite(state.v).all(axis=1)
    if not finite.all():
        return f"particle {int(np.flatnonzero(~finite)[0])} has a non-finite position or velocity"
    speed_squared = np.einsum("ij,ij->i", state.v, state.v)
    if speed_squared.size and speed_squared.max() > RUNAWAY_SPEED**2:
        worst = int(np.argmax(speed_squared))
        return f"particle {worst} moves at {np.sqrt(speed_squared[worst]):.3g} m/s (> {RUNAWAY_SPEED:g} m/s)"
    free = model.inv_mass > 0.0
    if free.any():
        specific_energy = 0.5 * float(np.sum(model.mass[free] * speed_squared[free]) / np.sum(model.mass[free]))
        if specific_energy > RUNAWAY_KINETIC_ENERGY:
            return (
                f"the cloth's kinetic energy is {specific_energy:.3g} J/kg (> {RUNAWAY_KINETIC_ENERGY:g} J/kg); "
                f"particle {int(np.argmax(speed_squared))} is the fastest"
            )
    if model.spring_count:
        d = state.x[model.springs[:, 1]] - state.x[model.springs[:, 0]]
        strain = np.sqrt(np.einsum("ij,ij->i", d, d)) / model.rest_length - 1.0
        spring = int(np.argmax(strain))
        if strain[spring] > RUNAWAY_STRAIN:
            return (
                f"particle {int(model.springs[spring, 0])} is stretched {strain[spring]:.3g} times its rest "
                f"length from particle {int(model.springs[spring, 1])} (> {RUNAWAY_STRAIN:g})"
            )
    return None


def largest_edge_strain(x: np.ndarray, edges: np.ndarray, rest_length: np.ndarray) -> float:
    """Return the largest ``|L / L0 - 1|`` over the mesh edges (p, q) [-]: the strain gauge of every model."""
    if len(edges) == 0:
        return 0.0
    d = x[edges[:, 1]] - x[edges[:, 0]]
    return float(np.max(np.abs(np.sqrt(np.einsum("ij,ij->i", d, d)) / rest_length - 1.0)))
