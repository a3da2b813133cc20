"""Rigid bodies (``clothsim.sim.bodies``): free flight, impacts on the floor and on each other, Coulomb
sliding, momentum exchanged with the cloth, and riding a deforming mesh, each against an exact or textbook
answer."""

import functools

import numba
import numpy as np
import pytest
import trimesh

from clothsim.geometry.colliders import ColliderDeformingMesh, ColliderPlane
from clothsim.geometry.grid import build_grid
from clothsim.geometry.mesh import lumped_vertex_area
from clothsim.geometry.stencil import NO_SPRINGS
from clothsim.io.fabrics import preset
from clothsim.sim.bodies import BodyBox, BodySphere
from clothsim.sim.model import build_model
from clothsim.sim.simulate import simulate
from clothsim.sim.state import initial_state
from clothsim.solvers import SOLVERS, make_solver

G = 9.81
GRAVITY = np.array([0.3, -0.2, -G])
ZERO_GRAVITY = (0.0, 0.0, 0.0)
DT = 1e-3  # [s], one step per yielded state


@pytest.fixture(autouse=True, scope="module")
def one_numba_thread():
    """Run the kernels on one thread: these models have 9 to 144 particles, and a parallel region's
    start-up (which under a loaded 2-core machine costs milliseconds) would dominate every step.
    The kernels' results do not depend on the thread count."""
    previous = numba.get_num_threads()
    numba.set_num_threads(1)
    yield
    numba.set_num_threads(previous)


def world(bodies, colliders=(), gravity=GRAVITY):
    """The bodies in a model whose cloth, a pinned 3 x 3 patch 100 m away, takes no part."""
    mesh = build_grid((3, 3), (0.1, 0.1), center=(100.0, 100.0, 100.0))
    return build_model(mesh, NO_SPRINGS, stiffness=0.0, mass=0.01, pinned=range(9), gravity=gravity,
                       colliders=tuple(colliders), bodies=tuple(bodies))  # fmt: skip


def steps(model, count, *, solver="xpbd", dt=DT):
    """The states after each of ``count`` steps of dt [s]."""
    frames = simulate(model, initial_state(model), make_solver(solver), frame_dt=dt, substeps=1, frame_count=count)
    return list(frames)


def rotation(q):
    """The rotation matrix of the unit quaternion q = (w, x, y, z), body to world (written here, not imported)."""
    w, x, y, z = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])  # fmt: skip


def tilt_degrees(q):
    """Angle between the body's z axis and world z [deg]."""
    return np.degrees(np.arccos(np.clip(rotation(q)[2, 2], -1.0, 1.0)))


# --- 1. free flight -------------------------------------------------------------------------------


@pytest.mark.parametrize("solver", sorted(SOLVERS))
def test_sphere_in_free_flight_follows_discrete_symplectic_euler(solver):
    # every solver hands the bodies to the same CollisionPass: v += dt g, x += dt v
    x0, v0 = np.array([0.2, -0.1, 1.0]), np.array([1.0, 0.5, 2.0])
    model = world([BodySphere(center=tuple(x0), velocity=tuple(v0))])
    count = 400
    x = np.array([state.bodies_x[0] for state in steps(model, count, solver=solver)])
    n = np.arange(1, count + 1)[:, None]
    expected = x0 + v0 * n * DT + GRAVITY * DT**2 * n * (n + 1) / 2
    assert np.abs(x - expected).max() <= 1e-12 * np.abs(expected).max()


def test_spinning_sphere_keeps_its_angular_velocity_and_turns_at_it():
    w0 = np.array([1.0, -2.0, 3.0])
    model = world([BodySphere(center=(0.0, 0.0, 1.0), rotation=(10.0, 20.0, 30.0), angular_velocity=tuple(w0))])
    q_start = initial_state(model).bodies_q[0]
    count = 500
    states = steps(model, count)
    w = np.array([state.bodies_w[0] for state in states])
    # I = (2/5) m r^2 on every axis: L = I w fixes w exactly
    assert np.abs(w - w0).max() <= 1e-12 * np.linalg.norm(w0)
    # and the body turns about w by |w| t: R_end R_start^T is the rotation of angle |w| t about w
    turn = rotation(states[-1].bodies_q[0]) @ rotation(q_start).T
    angle = np.linalg.norm(w0) * count * DT  # 1.87 rad
    axis = w0 / np.linalg.norm(w0)
    cross = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    exact = np.eye(3) + np.sin(angle) * cross + (1.0 - np.cos(angle)) * cross @ cross  # Rodrigues
    np.testing.assert_allclose(turn, exact, rtol=0, atol=1e-9)


def test_box_tumbling_about_a_non_principal_axis_keeps_its_angular_momentum():
    box = BodyBox(size=(0.1, 0.2, 0.4), mass=2.0, rotation=(20.0, 30.0, 40.0), angular_velocity=(3.0, -2.0, 5.0))
    model = world([box], gravity=ZERO_GRAVITY)
    inertia = np.diag(box.inertia())
    start = initial_state(model)

    def momentum(state):
        r = rotation(state.bodies_q[0])
        return r @ inertia @ r.T @ state.bodies_w[0]

    l0 = momentum(start)
    states = steps(model, 2000)  # 2 s, about 2 turns
    momenta = np.array([momentum(state) for state in states])
    assert np.abs(momenta - l0).max() <= 1e-9 * np.linalg.norm(l0)
    norms = np.linalg.norm([state.bodies_q[0] for state in states], axis=1)
    assert np.abs(norms - 1.0).max() <= 1e-12
    # a real test: w itself precesses (it would stay put about a principal axis)
    assert np.linalg.norm(states[-1].bodies_w[0] - start.bodies_w[0]) > 0.1 * np.linalg.norm(start.bodies_w[0])
    # no force: the centre stays where it was
    np.testing.assert_array_equal(states[-1].bodies_x[0], start.bodies_x[0])


# --- 2. a sphere on the floor ---------------------------------------------------------------------

FLOOR_THICKNESS = 0.004  # [m]


def test_dropped_sphere_rebounds_with_its_restitution_and_comes_to_rest_on_the_floor():
    radius, e, z0 = 0.1, 0.5, 0.6
    floor = ColliderPlane(thickness=FLOOR_THICKNESS, friction=0.5)
    model = world([BodySphere(center=(0.0, 0.0, z0), radius=radius, restitution=e)], [floor], gravity=(0, 0, -G))
    states = steps(model, 1500)  # the bounces add up to t0 (1 + e) / (1 - e) = 0.95 s
    z = np.array([state.bodies_x[0, 2] for state in states])
    vz = np.array([state.bodies_v[0, 2] for state in states])
    rest = radius + FLOOR_THICKNESS
    # never below the contact offset at the end of a step
    assert z.min() >= rest - 1e-12
    # first rebound: textbook impact speed sqrt(2 g h) from the drop height h
    impact = np.sqrt(2.0 * G * (z0 - rest))  # 3.12 m/s
    first = int(np.argmax(vz > 0.0))
    assert abs(vz[first] / impact - e) <= 0.05 * e
    # and it climbs to (e v)^2 / (2 g) above the floor
    apex = z[first : first + 400].max() - rest
    assert apex == pytest.approx((e * impact) ** 2 / (2 * G), rel=0.05)
    # at rest on the floor, radius + thickness above it
    assert abs(z[-1] - rest) <= 1e-4
    assert np.abs(vz[-100:]).max() <= 1e-9


# --- 3. a box on the floor ------------------------------------------------------------------------

BOX_SIZE = (0.3, 0.2, 0.1)  # [m]


@functools.cache
def dropped_box():
    """A box dropped flat from 5 cm above the floor (impact at 1 m/s), no bounce: its states over 1.5 s."""
    floor = ColliderPlane(thickness=FLOOR_THICKNESS, friction=0.5)
    rest = 0.5 * BOX_SIZE[2] + FLOOR_THICKNESS
    box = BodyBox(center=(0.0, 0.0, rest + 0.05), size=BOX_SIZE, mass=1.5, friction=0.5, restitution=0.0)
    return rest, steps(world([box], [floor], gravity=(0, 0, -G)), 1500)


def test_box_dropped_flat_rests_at_half_height_plus_thickness():
    rest, states = dropped_box()
    assert abs(states[-1].bodies_x[0, 2] - rest) <= 1e-4
    assert tilt_degrees(states[-1].bodies_q[0]) <= 1.0


def test_box_dropped_flat_stays_level_and_does_not_drift():
    _, states = dropped_box()
    tilt = max(tilt_degrees(state.bodies_q[0]) for state in states)
    drift = max(np.hypot(*state.bodies_x[0, :2]) for state in states)
    assert tilt <= 1.0, f"tilted {tilt:.2f} deg"
    assert drift <= 1e-3, f"drifted {drift * 1e3:.1f} mm"


# --- 4. sphere against sphere ---------------------------------------------------------------------


# (masses [kg], initial velocities [m/s]): equal masses, one at rest (exchange, or half speed each at e = 0),
# and unequal masses both moving
HEAD_ON = {"equal": ((2.0, 2.0), (1.5, 0.0)), "unequal": ((1.0, 3.0), (1.5, -0.25))}


@pytest.mark.parametrize("e", [1.0, 0.5, 0.0])
@pytest.mark.parametrize("case", sorted(HEAD_ON))
def test_head_on_sphere_collision_gives_the_textbook_velocities_and_conserves_momentum(case, e):
    (m1, m2), (u1, u2) = HEAD_ON[case]
    a = BodySphere(center=(-0.3, 0.0, 0.0), radius=0.1, mass=m1, velocity=(u1, 0.0, 0.0), restitution=e)
    b = BodySphere(center=(0.2, 0.0, 0.0), radius=0.15, mass=m2, velocity=(u2, 0.0, 0.0), restitution=e)
    model = world([a, b], gravity=ZERO_GRAVITY)
    states = steps(model, 600)  # they meet after 0.25 m / (u1 - u2), at most 0.17 s
    p0 = m1 * u1 + m2 * u2
    momenta = np.array([model.body_mass @ state.bodies_v for state in states])
    assert np.abs(momenta - (p0, 0.0, 0.0)).max() <= 1e-12 * abs(p0)
    # one-dimensional impact with restitution e (Newton's rule and momentum)
    v1 = (p0 + m2 * e * (u2 - u1)) / (m1 + m2)
    v2 = (p0 + m1 * e * (u1 - u2)) / (m1 + m2)
    v = states[-1].bodies_v
    scale = abs(u1 - u2)
    assert abs(v[0, 0] - v1) <= 0.02 * scale and abs(v[1, 0] - v2) <= 0.02 * scale
    np.testing.assert_array_equal(v[:, 1:], 0.0)
    np.testing.assert_array_equal(states[-1].bodies_w, 0.0)  # head on: no spin
    # they touch and do not overlap
    gap = np.linalg.norm(states[-1].bodies_x[1] - states[-1].bodies_x[0]) - 0.25
    assert gap >= -1e-12


# --- 5. Coulomb sliding ---------------------------------------------------------------------------


def test_box_sliding_on_the_floor_stops_after_v0_squared_over_2_mu_g():
    mu_body, mu_floor, v0 = 0.2, 0.8, 1.0
    mu = np.sqrt(mu_body * mu_floor)  # 0.4: the geometric mean (BodyBase.friction); the mean 0.5 is 20 % off
    floor = ColliderPlane(thickness=FLOOR_THICKNESS, friction=mu_floor)
    rest = 0.5 * BOX_SIZE[2] + FLOOR_THICKNESS
    box = BodyBox(center=(0.0, 0.0, rest), size=BOX_SIZE, mass=1.5, friction=mu_body, restitution=0.0,
                  velocity=(v0, 0.0, 0.0))  # fmt: skip
    stop_time = v0 / (mu * G)  # 0.255 s
    count = int(1.5 * stop_time / DT)
    states = steps(world([box], [floor], gravity=(0, 0, -G)), count)
    # constant deceleration mu g: half the speed at half the stopping time
    half = states[int(0.5 * stop_time / DT)].bodies_v[0, 0]
    assert half == pytest.approx(0.5 * v0, rel=0.05)
    distance = states[-1].bodies_x[0, 0]
    assert distance == pytest.approx(v0**2 / (2 * mu * G), rel=0.05)
    assert np.abs(states[-1].bodies_v[0, :2]).max() <= 0.02 * v0


# --- 6. momentum exchanged with the cloth ---------------------------------------------------------


@pytest.mark.parametrize("solver", ["xpbd", "symplectic_euler"])
def test_sphere_pushing_a_free_cloth_conserves_total_momentum(solver):
    material = preset("cotton")
    mesh = build_grid((12, 12), (0.5, 0.5))
    mass = material.density * lumped_vertex_area(mesh.x, mesh.triangles)  # 55 g in all
    v0 = 2.0
    sphere = BodySphere(center=(0.01, 0.02, 0.15), radius=0.08, mass=0.1, velocity=(0.0, 0.0, -v0), friction=0.3)
    model = build_model(mesh, NO_SPRINGS, stiffness=0.0, mass=mass, material=material, continuum=True,
                        gravity=ZERO_GRAVITY, bodies=(sphere,))  # fmt: skip
    stepper = make_solver(solver)
    frame_dt = 1.0 / 60.0
    substeps = 20
    if solver == "symplectic_euler":
        substeps = max(substeps, int(np.ceil(frame_dt / (0.5 * stepper.stable_time_step(model)))))
    frames = list(simulate(model, initial_state(model), stepper, frame_dt=frame_dt, substeps=substeps, frame_count=18))
    p0 = sphere.mass * np.array([0.0, 0.0, -v0])
    momenta = np.array([model.mass @ f.v + model.body_mass @ f.bodies_v for f in frames])
    assert np.abs(momenta - p0).max() <= 0.01 * np.linalg.norm(p0)
    # the sphere went through the cloth's plane and carried the cloth along, losing speed to it
    end = frames[-1]
    assert end.bodies_x[0, 2] < -0.2
    assert -end.bodies_v[0, 2] < 0.95 * v0
    assert -(model.mass @ end.v)[2] > 0.05 * sphere.mass * v0


def _rising_slab(times, rise_speed, slide_speed, *, rise_until, slide_from):
    """A closed 0.6 x 0.6 x 0.05 m slab mesh, its top at 0.3 m, rising at ``rise_speed`` until ``rise_until`` [s],
    then still, then sliding along x at ``slide_speed`` [m/s] from ``slide_from``; return the collider and its top's
    height and x shift at t."""
    slab = trimesh.creation.box(extents=(0.6, 0.6, 0.05))
    rest = np.asarray(slab.vertices) + (0.0, 0.0, 0.275)
    rise = rise_speed * np.minimum(times, rise_until)
    slide = slide_speed * np.maximum(times - slide_from, 0.0)
    samples = rest[None] + np.stack([slide, np.zeros_like(times), rise], 1)[:, None]
    collider = ColliderDeformingMesh(triangles=np.asarray(slab.faces), times=times, samples=samples, friction=0.8,
                                     thickness=0.002)  # fmt: skip
    return collider, lambda t: 0.3 + rise_speed * min(t, rise_until), lambda t: slide_speed * max(t - slide_from, 0.0)


@pytest.mark.parametrize("body", [BodySphere(center=(0.0, 0.0, 0.4), radius=0.05, mass=0.3, friction=0.8),
                                  BodyBox(center=(0.0, 0.0, 0.4), size=(0.1, 0.1, 0.1), mass=0.3, friction=0.8)],
                         ids=["sphere", "box"])  # fmt: skip
def test_a_body_lands_on_a_rising_deforming_mesh_rides_up_with_it_and_is_carried_along_by_friction(body):
    """A body dropped on a slab that rises at 0.4 m/s, stops (the body flies on for 8 mm and lands), then slides
    along x at 0.3 m/s: it stops on the moving triangles (never deeper than a millimetre into the 2 mm offset) and
    rises with them. When the slab starts to slide, friction 0.8 (the square root of the body's and the mesh's)
    makes the bottom of the body move with it: the box at the slab's speed, the solid sphere rolling at 2/7 of it
    (its angular momentum about the contact point, zero before, is kept by the impulse there: ``m v r - I w = 0``
    with ``v - w r = V``)."""
    times = np.linspace(0.0, 1.2, 121)
    slab, top, shift = _rising_slab(times, 0.4, 0.3, rise_until=0.5, slide_from=0.7)
    states = steps(world([body], [slab, ColliderPlane()], gravity=(0.0, 0.0, -G)), 1200, solver="symplectic_euler")
    half = body.radius if isinstance(body, BodySphere) else 0.5 * body.size[2]
    gaps = np.array([s.bodies_x[0, 2] - half - top(s.t) for s in states])
    assert gaps.min() > 0.002 - 1e-3  # no deeper than 1 mm into the offset at any step
    landed = [s for s in states if 0.35 < s.t < 0.5]
    assert landed and all(abs(s.bodies_x[0, 2] - half - top(s.t) - 0.002) < 1e-3 for s in landed)
    assert all(abs(s.bodies_v[0, 2] - 0.4) < 0.05 for s in landed)  # rising with the slab
    end = states[-1]
    assert abs(end.bodies_v[0, 0] - end.bodies_w[0, 1] * half - 0.3) < 0.005  # its bottom moves with the slab
    assert end.bodies_v[0, 0] == pytest.approx(0.3 * (2 / 7 if isinstance(body, BodySphere) else 1.0), abs=0.005)
    if isinstance(body, BodyBox):
        # it slid until it caught up: 0.3 m/s at mu g, 5.7 mm
        assert end.bodies_x[0, 0] - shift(end.t) == pytest.approx(-(0.3**2) / (2 * 0.8 * G), abs=1e-3)
