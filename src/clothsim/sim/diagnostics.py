"""Divergence checks run after every frame: non-finite values, runaway kinetic energy and speed, runaway stretch."""

import numpy as np
from numba import njit, prange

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
        strain, spring = _largest_strain(state.x, model.springs, model.rest_length)
        if strain > RUNAWAY_STRAIN:
            return (
                f"particle {int(model.springs[spring, 0])} is stretched {strain:.3g} times its rest "
                f"length from particle {int(model.springs[spring, 1])} (> {RUNAWAY_STRAIN:g})"
            )
    return None


def largest_edge_strain(x: np.ndarray, edges: np.ndarray, rest_length: np.ndarray) -> float:
    """Return the largest ``|L / L0 - 1|`` over the mesh edges (p, q) [-]: the strain gauge of every model."""
    return _largest_strain(x, edges, rest_length)[0] if len(edges) else 0.0


@njit(cache=True, parallel=True)
def _largest_strain(x, pairs, rest_length):
    """Return the largest ``|L / L0 - 1|`` over the pairs (p, q) and its pair; per frame, without allocating
    per pair (NumPy's gathers cost 14 ms a frame at 128 x 128)."""
    chunks = 64
    best = np.zeros(chunks)
    where = np.zeros(chunks, dtype=np.int64)
    size = (pairs.shape[0] + chunks - 1) // chunks
    for chunk in prange(chunks):
        for s in range(chunk * size, min((chunk + 1) * size, pairs.shape[0])):
            p, q = pairs[s, 0], pairs[s, 1]
            dx, dy, dz = x[q, 0] - x[p, 0], x[q, 1] - x[p, 1], x[q, 2] - x[p, 2]
            strain = abs(np.sqrt(dx * dx + dy * dy + dz * dz) / rest_length[s] - 1.0)
            if strain > best[chunk]:
                best[chunk], where[chunk] = strain, s
    k = np.argmax(best)
    return best[k], where[k]
