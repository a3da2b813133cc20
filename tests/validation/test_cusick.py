"""Cusick drape test (VALIDATION.md, Drape): the built-in ``cusick`` scene, a 30 cm disc on an 18 cm support.

No trustworthy measured drape coefficients exist, so the checks are self-consistency: DC rises with the
bending length, and changes by less than 0.02 under mesh refinement and under dt / 2. Every run is
symplectic Euler with the scene's strong air damping (20 1/s): at rest its state is exactly the elastic
equilibrium whatever dt, and it costs about 1 s of CPU where implicit Euler at dt = 1/60 s (30 Newton
iterations, converged) costs 10 s for the same DC and XPBD (20 substeps x 40 iterations) 5 s.
Measured values are in the comments. The runs use one thread: on a 721-particle cloth a parallel region
per step costs more than it saves, and on a busy 2-core machine two threads ran 15 to 70 times slower.
"""

import functools
from dataclasses import dataclass

import numba
import numpy as np
import pytest

from clothsim.io.fabrics import preset
from clothsim.io.scene import load_scene
from clothsim.run import build_simulation
from clothsim.sim.simulate import simulate
from clothsim.sim.textile import measure_drape

SUPPORT_RADIUS, SPECIMEN_RADIUS = 0.09, 0.15  # m
SUPPORT_TOP = 0.3  # m
SETTLED = 1e-8  # J: kinetic energy at rest, rms speed 1.2 mm/s over the 15 g overhang (measured 1e-11..1e-9)
STRETCH_ALLOWANCE = 1e-3  # m: how far the membrane may stretch the 6 cm overhang under its own weight
DENIM_BEND = (6.4196457e-05, 9.6951576e-05)  # N*m: the measured denim's (warp, weft) bending rigidity


@dataclass(frozen=True)
class Drape:
    drape_coefficient: float
    fold_count: int
    kinetic_energy: float  # J
    lowest: float  # z of the lowest particle [m]
    clamp_height: float  # z of the pinned particles [m]


@functools.cache
def drape(*overrides: str) -> Drape:
    """Run the cusick scene with ``overrides`` and measure its last frame."""
    sim = build_simulation(load_scene("cusick", list(overrides)))
    model = sim.model
    threads = numba.get_num_threads()
    numba.set_num_threads(1)  # the kernels write per particle: the result does not depend on the thread count
    try:
        *_, last = simulate(model, sim.state, sim.solver, frame_dt=sim.frame_dt, substeps=sim.substeps,
                            frame_count=sim.frame_count)  # fmt: skip
    finally:
        numba.set_num_threads(threads)
    measured = measure_drape(last.x, model.triangles, support_radius=SUPPORT_RADIUS, specimen_radius=SPECIMEN_RADIUS)
    return Drape(
        drape_coefficient=measured.drape_coefficient,
        fold_count=measured.fold_count,
        kinetic_energy=0.5 * float(np.sum(model.mass[:, None] * last.v**2)),
        lowest=float(last.x[:, 2].min()),
        clamp_height=float(last.x[model.pinned, 2].mean()),
    )


def assert_at_rest(result: Drape) -> None:
    assert result.kinetic_energy < SETTLED
    # the overhang is R - r = 6 cm of nearly inextensible cloth: nothing hangs lower than that below the clamp
    assert result.lowest > result.clamp_height - (SPECIMEN_RADIUS - SUPPORT_RADIUS) - STRETCH_ALLOWANCE
    assert result.lowest < SUPPORT_TOP  # it does drape


def bending_length(fabric: str) -> float:
    """Return sqrt(c_warp c_weft) [m], the lab's mean of the warp and weft bending lengths."""
    material = preset(fabric)
    return float(np.sqrt(material.bending_length("warp") * material.bending_length("weft")))


# the scene's overrides per fabric (denim is the scene's own); cotton's 4000 N/m membrane needs more substeps
FABRICS = {
    "silk-like": ["material.preset=silk-like"],
    "denim": [],
    "blanket": ["material.preset=blanket"],
    "cotton": ["material.preset=cotton", "solver.substeps=300"],
}


def test_drape_coefficient_rises_with_the_bending_length_of_measured_fabrics():
    by_length = sorted(FABRICS, key=bending_length)  # 2.49, 2.92, 3.34, 3.87 cm
    assert by_length == ["silk-like", "denim", "blanket", "cotton"]
    # measured at 15 rings: DC 0.708, 0.798, 0.861 (6 folds each), 0.933 (8 folds)
    results = [drape(*FABRICS[fabric]) for fabric in by_length]
    for result in results:
        assert_at_rest(result)
        assert 4 <= result.fold_count <= 12  # real fabrics drape in 4 to 12 folds
    coefficients = [result.drape_coefficient for result in results]
    assert np.all(np.diff(coefficients) > 0.03), coefficients  # steps of 0.06..0.09 measured
    assert 0.0 < coefficients[0] and coefficients[-1] < 1.0


@pytest.mark.parametrize("scale", [1 / 8, 8])
def test_drape_coefficient_rises_when_the_bending_length_doubles(scale):
    """Bending rigidity x 8 doubles the bending length c = (B / (rho g))^(1/3), / 8 halves it."""
    bend = [scale * b for b in DENIM_BEND]
    scaled = drape(f"material.bend=[{bend[0]!r}, {bend[1]!r}]")
    reference = drape(f"material.bend=[{DENIM_BEND[0]!r}, {DENIM_BEND[1]!r}]")  # DC 0.808, 6 folds
    assert_at_rest(scaled)
    assert_at_rest(reference)
    # measured: c / 2 (1.46 cm) DC 0.437 with 10 folds; 2 c (5.8 cm) DC 0.982, a flat rim with no folds
    if scale > 1:
        assert scaled.drape_coefficient > reference.drape_coefficient + 0.1
        assert scaled.drape_coefficient < 1.0
    else:
        assert scaled.drape_coefficient < reference.drape_coefficient - 0.2
        assert scaled.drape_coefficient > 0.0


def test_drape_coefficient_converges_under_mesh_refinement():
    coarse = drape()  # 15 rings, 10 mm: DC 0.7980, 6 folds
    # 20 rings, 7.5 mm: DC 0.8041, 6 folds; the substeps keep dt at 81 % of the finer mesh's stable limit.
    # (30 rings: 0.8119; 10 rings, 15 mm, settles in another equilibrium, 8 folds and DC 0.834)
    fine = drape("cloth.resolution=20", "solver.substeps=270")
    assert_at_rest(coarse)
    assert_at_rest(fine)
    assert fine.fold_count == coarse.fold_count
    assert abs(fine.drape_coefficient - coarse.drape_coefficient) < 0.02


def test_drape_coefficient_converges_when_dt_halves():
    full = drape()  # dt = 1/12000 s: DC 0.7980
    half = drape("solver.substeps=400")  # dt / 2: DC 0.7980, equal to 1e-12 (the rest state does not depend on dt)
    assert_at_rest(half)
    assert half.fold_count == full.fold_count
    assert abs(half.drape_coefficient - full.drape_coefficient) < 0.02
