"""Newton's SolverVBD on Warp's CPU device, on the scene's triangle mesh, with Newton's collision pipeline.

VBD (vertex block descent) takes implicit Euler steps by Gauss-Seidel over a particle colouring, one 3x3 Newton
solve per particle. It is built as a user builds VBD cloth: ``add_cloth_mesh`` on the scene's vertices (same order)
and triangles, density 0.2 kg/m^2 (lumped a third per triangle corner, so the masses are the scene's), then
``color(include_bending=True)``. The material stands in for the spring lattice:

- membrane: Newton's stable Neo-Hookean triangles with the lattice's linearised in-plane stiffness. The scene's
  springs (k = 200, 50, 20 N/m, resolution-independent) give C_xxxx = sum k L^2 n_x^4 / h^2 = 546 N/m and
  C_xxyy = 194 N/m; for a Lame membrane C_xxxx = lambda + 2 mu and C_xxyy = lambda, so mu = 176, lambda = 194 N/m.
- bending: the lattice has none to linear order (its bend springs resist folds only at finite amplitude), so
  Newton's dihedral bending is a fitted stand-in: edge_ke = 0.1 matched numpy_reference's drape best, 0.03 m RMS
  after 60 frames at n = 32 (0.08 with 0 or 0.001, 0.055-0.07 with 0.01-0.03, 0.035 with 0.3, 0.07 with 1) and
  0.02 m at n = 64 (0.05 with 0.2).
- contact: static sphere and ground, penalty ke = 1e3 N/m, kd = 10 (shape and model values, which VBD averages),
  frictionless, at the particle radius 0.002 m (shape margin 0); particle self-contact off, as in the scene.
- air damping: VBD has none, so ``f = -c m v`` goes into ``state.particle_f`` before each substep (explicit).

Substeps: VBD stayed stable at every count tried (5-40); 10 substeps x 10 iterations (Newton's cloth examples)
drapes right at n = 32 and 64, and stays right at n = 128 to frame 30. At n = 32, 5 x 10 left the corners 6 cm
low (RMS 0.05 m) and 10 x 5 hung 10 cm low (0.09 m); 20 x 5 costs the same as 10 x 10 and matched a little better.

SolverVBD also takes particle springs (``color()`` ignores them; a 9-colour (i % 3, j % 3) colouring separates the
5 x 5 window). On the scene's own springs it drapes as well at n = 32 (20 x 5) and runs 1.8x faster, but at
n = 64 its Gauss-Seidel under-converges at 10 x 10 and 20 x 5: the corners sag to the floor. The triangles don't.

A substep is ``CollisionPipeline.collide`` then ``SolverVBD.step``, swapping two states; the first step runs it
eagerly (compiling kernels, sizing the contact state), then records both halves of the swap as CPU graphs.
"""

# newton_common quiets Warp before Newton is imported
from engines.newton_common import DEVICE, THREADS, Simulation, newton, versions, wp  # noqa: F401
from scene import CONTACT_OFFSET, DENSITY, GRAVITY, SPHERE_CENTER, SPHERE_RADIUS, Scene

METHOD = (
    "VBD (Newton SolverVBD, 10 iterations): implicit Euler on the triangle mesh, Neo-Hookean membrane mu 176, "
    "lambda 194 N/m, dihedral bending 0.1, penalty contact 1e3 N/m at 0.002 m, frictionless, drag -c m v, float32"
)
SAME_MATH = False
ITERATIONS = 10
MEMBRANE_MU, MEMBRANE_LAMBDA, BENDING = 176.0, 194.0, 0.1
CONTACT_KE, CONTACT_KD = 1.0e3, 10.0


def substeps(n: int) -> int:
    return 10


def _model(scene: Scene) -> newton.Model:
    builder = newton.ModelBuilder(up_axis=newton.Axis.Z, gravity=tuple(GRAVITY))
    builder.default_shape_cfg.mu = 0.0  # frictionless
    builder.default_shape_cfg.margin = 0.0  # contact at shape surface + particle radius
    builder.default_shape_cfg.ke, builder.default_shape_cfg.kd = CONTACT_KE, CONTACT_KD
    builder.add_cloth_mesh(
        pos=wp.vec3(0.0, 0.0, 0.0),
        rot=wp.quat_identity(),
        scale=1.0,
        vel=wp.vec3(0.0, 0.0, 0.0),
        vertices=scene.x.tolist(),
        indices=scene.triangles.ravel().tolist(),
        density=DENSITY,
        tri_ke=MEMBRANE_MU,
        tri_ka=MEMBRANE_LAMBDA,
        tri_kd=0.0,
        edge_ke=BENDING,
        edge_kd=0.0,
        particle_radius=CONTACT_OFFSET,
    )
    builder.add_shape_sphere(-1, xform=wp.transform(wp.vec3(*SPHERE_CENTER), wp.quat_identity()), radius=SPHERE_RADIUS)
    builder.add_ground_plane()
    builder.color(include_bending=True)  # VBD's Gauss-Seidel colouring, bending neighbours included
    model = builder.finalize(device=DEVICE)
    model.soft_contact_ke, model.soft_contact_kd, model.soft_contact_mu = CONTACT_KE, CONTACT_KD, 0.0
    return model


def make(scene: Scene, dt: float) -> Simulation:
    model = _model(scene)
    return Simulation(model, newton.solvers.SolverVBD(model, iterations=ITERATIONS), dt)
