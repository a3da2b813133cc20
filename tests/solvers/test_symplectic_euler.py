import numpy as np
from builders import chain_model, grid_model

from clothsim.geometry.colliders import ColliderPlane
from clothsim.sim.state import initial_state
from clothsim.solvers.symplectic_euler import SolverSymplecticEuler


def test_stable_time_step_of_one_spring():
    # one free mass on a spring to a pin: omega = sqrt(k/m), limit 2/omega
    model = chain_model(1, stiffness=400.0, mass=0.25)
    assert np.isclose(SolverSymplecticEuler().stable_time_step(model), 2.0 / np.sqrt(400.0 / 0.25), rtol=1e-6)


def test_stability_warning_names_the_substeps_needed():
    model = grid_model((32, 32))
    solver = SolverSymplecticEuler()
    safe = 0.9 * solver.stable_time_step(model)
    needed = int(np.ceil((1 / 60) / safe))
    assert solver.run_warnings(model, 1 / 60, needed) == []
    (message,) = solver.run_warnings(model, 1 / 60, needed - 1)
    assert f"substeps >= {needed}" in message


def test_damping_slows_as_exp_minus_c_t():
    model = grid_model((3, 3), stiffness=(0.0, 0.0, 0.0), gravity=(0.0, 0.0, 0.0), damping=2.0)
    a = initial_state(model, v=np.tile((1.0, 0.0, 0.0), (9, 1)))
    b = initial_state(model)
    dt = 1e-4
    for _ in range(5000):
        SolverSymplecticEuler().step(model, a, b, dt)
        a, b = b, a
    np.testing.assert_allclose(a.v[:, 0], (1 + 2.0 * dt) ** -5000, rtol=1e-12)
    np.testing.assert_allclose(a.v[:, 0], np.exp(-2.0 * 0.5), rtol=1e-3)


def slide_on_slope(friction, *, kinetic=None, degrees=20.0, steps=1000, dt=1e-3, speed=0.0):
    """Free particles on a slope, at rest or sliding down it at ``speed`` [m/s]; return (start, end)."""
    angle = np.radians(degrees)
    slope = ColliderPlane(normal=(np.sin(angle), 0.0, np.cos(angle)), thickness=0.0, friction=friction,
                          kinetic_friction=kinetic)  # fmt: skip
    model = grid_model((3, 3), size=(0.1, 0.1), stiffness=(0.0, 0.0, 0.0), center=(0.0, 0.0, 0.0), colliders=(slope,))
    phi0, _ = slope.signed_distance(model.x_rest)
    downhill = np.array([np.cos(angle), 0.0, -np.sin(angle)])
    x0 = model.x_rest - phi0[:, None] * np.array(slope.normal)
    a, b = initial_state(model, x=x0, v=np.tile(speed * downhill, (9, 1))), initial_state(model)
    start = a.copy()
    for _ in range(steps):
        SolverSymplecticEuler().step(model, a, b, dt)
        a, b = b, a
    return start, a


def test_static_friction_holds_inside_the_cone():
    # friction 0.5 > tan(20 deg) = 0.364: no creep at all
    start, end = slide_on_slope(0.5, steps=2000)
    np.testing.assert_allclose(end.x, start.x, rtol=0, atol=1e-12)


def test_kinetic_friction_decelerates_by_mu_g_cos():
    # friction 0.2 < tan(20 deg): slides with a = g (sin 20 - 0.2 cos 20) = 1.512 m/s^2 down the slope
    angle = np.radians(20.0)
    _, end = slide_on_slope(0.2, steps=1000)
    expected = 9.81 * (np.sin(angle) - 0.2 * np.cos(angle)) * 1.0
    speed = np.linalg.norm(end.v, axis=1)
    np.testing.assert_allclose(speed, expected, rtol=2e-3)


def test_sliding_uses_the_kinetic_coefficient_and_rest_the_static_one():
    angle = np.radians(20.0)
    start, end = slide_on_slope(0.5, kinetic=0.1, steps=1000)
    np.testing.assert_allclose(end.x, start.x, rtol=0, atol=1e-12)  # at rest: 0.5 > tan(20 deg) holds it
    _, sliding = slide_on_slope(0.5, kinetic=0.1, steps=1000, speed=1.0)
    expected = 1.0 + 9.81 * (np.sin(angle) - 0.1 * np.cos(angle)) * 1.0  # once moving, only 0.1 resists
    np.testing.assert_allclose(np.linalg.norm(sliding.v, axis=1), expected, rtol=2e-3)
