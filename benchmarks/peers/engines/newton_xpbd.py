"""Newton's SolverXPBD on Warp's CPU device, on the scene's own springs, with Newton's collision pipeline.

The model: the scene's particles (order, masses) and springs (rest lengths, ``ke`` = the scene's stiffness, no
spring damping), which XPBD projects as compliant distance constraints (compliance 1 / ke); a static sphere and
the ground plane, frictionless, touching at the particle radius 0.002 m (shape margin 0), as the scene's offset.
Newton's particle integrator has no air damping, so the scene's mass-proportional damping enters as the external
force ``f = -c m v`` written into ``state.particle_f`` before each substep (explicit in c, where the reference is
implicit; c dt < 3e-4). Particle self-contact is off, as in the scene (at n = 256 the particles are closer than
two radii, so XPBD's particle-particle contact would push neighbours apart).

Substeps: XPBD sums its spring corrections per particle (Jacobi, not averaged), so with 24 springs per particle it
is stable only at an explicit-like step, falling as 1/n: at n = 32 the drape exploded at 25 substeps per frame
(with 1 iteration; with 2 it ended puffed up, 0.18 m RMS off) and was right from 30; at n = 64 it exploded at 50
and was right from 60. More iterations or spring damping (kd up to 0.01 ke) did not raise the limit. Hence 32 per
32 particles along an edge, with Newton's default 2 iterations. The price: XPBD recovers velocity as
(x_new - x_old) / dt in float32, whose round-off grows as dt shrinks; in free fall the cloth is 0.7 mm too low
after 10 frames at n = 64, 1.4 cm at n = 128 and 6 cm at n = 256 (a float32 model of the update gives the same).

A substep is what a user runs: ``CollisionPipeline.collide`` then ``SolverXPBD.step``, swapping two states. The
first step runs it eagerly (compiling or loading kernels), then records both halves of the swap as CPU graphs,
as Newton's examples do; replaying them gives the same result 2.7x faster at n = 32 than launching from Python.
"""

# newton_common quiets Warp before Newton is imported
from engines.newton_common import DEVICE, THREADS, Simulation, newton, versions, wp  # noqa: F401
from scene import CONTACT_OFFSET, GRAVITY, SPHERE_CENTER, SPHERE_RADIUS, Scene

METHOD = (
    "XPBD (Newton SolverXPBD, 2 iterations): the scene's springs as compliant distance constraints, "
    "air damping as external force -c m v, frictionless sphere/ground contact at 0.002 m, float32"
)
SAME_MATH = False
ITERATIONS = 2


def substeps(n: int) -> int:
    return 32 * max(1, round(n / 32))


def _model(scene: Scene) -> newton.Model:
    builder = newton.ModelBuilder(up_axis=newton.Axis.Z, gravity=tuple(GRAVITY))
    builder.default_shape_cfg.mu = 0.0  # frictionless
    builder.default_shape_cfg.margin = 0.0  # contact at shape surface + particle radius
    count = len(scene.x)
    builder.add_particles(
        pos=scene.x.tolist(), vel=[(0.0, 0.0, 0.0)] * count, mass=scene.mass.tolist(), radius=[CONTACT_OFFSET] * count
    )
    # appended in bulk: add_spring is one Python call per spring and recomputes the rest length in float32
    builder.spring_indices.extend(scene.springs.ravel().tolist())
    builder.spring_rest_length.extend(scene.rest.tolist())
    builder.spring_stiffness.extend(scene.stiffness.tolist())
    builder.spring_damping.extend([0.0] * len(scene.rest))
    builder.spring_control.extend([0.0] * len(scene.rest))
    builder.add_shape_sphere(-1, xform=wp.transform(wp.vec3(*SPHERE_CENTER), wp.quat_identity()), radius=SPHERE_RADIUS)
    builder.add_ground_plane()
    model = builder.finalize(device=DEVICE)
    model.soft_contact_mu = 0.0  # XPBD averages this with the shape's mu
    model.particle_max_radius = 0.0  # no particle-particle contact (XPBD skips it at radius 0) ...
    model.particle_grid = None  # ... and no hash grid to rebuild every substep
    return model


def make(scene: Scene, dt: float) -> Simulation:
    model = _model(scene)
    return Simulation(model, newton.solvers.SolverXPBD(model, iterations=ITERATIONS), dt)
