"""pyPBD (Jan Bender's PositionBasedDynamics, C++ with OpenMP): the scene as a triangle model with XPBD cloth.

The cloth is a ``TriangleModel`` built from the scene's particles and triangles, with the scene's lumped masses.
Its constraints are the library's XPBD distance constraints (``DistanceConstraint_XPBD``, which its cloth method 4
puts on triangle edges) on the scene's 24-neighbour spring pairs, each at the spring's stiffness in N/m (XPBD's
compliance is 1 / k, so a converged solve is an implicit spring): structural pairs resist stretch, diagonal pairs
shear and the pairs two cells apart bending. That is the nearest equivalent of the springs: the library's own
``addClothConstraints`` joins only triangle edges, and its bending constraints take no N/m stiffness. The library
has no air damping.

Time integration is the library's ``TimeStepController``: per step, semi-implicit Euler prediction, one XPBD
iteration over the constraint groups (graph colours, each group parallel with OpenMP), velocity from the position
change, then its collision detection and velocity-level contact solve. ``NUM_SUB_STEPS`` is 1, so one library step
is one worker substep of dt. The sphere and the floor are static rigid bodies (mass 0) with the library's analytic
distance-field collision objects (``DistanceFieldCollisionSphere``, ``DistanceFieldCollisionBox``), contact
tolerance ``CONTACT_OFFSET``, friction 0 and restitution 0.

The library is y-up with gravity (0, -9.81, 0) fixed (the bindings cannot set the gravity vector), so the scene is
mapped by the rotation (x, y, z) -> (x, z, -y) and back in ``positions()``.
"""

import os

import numpy as np
import pypbd as pbd

from scene import CONTACT_OFFSET, SPHERE_CENTER, SPHERE_RADIUS, Scene

METHOD = (
    "XPBD (PositionBasedDynamics TimeStepController, 1 iteration per step): distance constraints on the 24-neighbour "
    "spring pairs at their N/m stiffness, library distance-field sphere and floor contact, no air damping"
)
SAME_MATH = False
# libgomp (bundled with the wheel) uses every core unless OMP_NUM_THREADS says otherwise
THREADS = f"{os.environ.get('OMP_NUM_THREADS', os.cpu_count())} (OpenMP)"

_TO_LIBRARY = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])  # z-up scene -> y-up library
_CUBE = np.array([[i, j, k] for i in (-1, 1) for j in (-1, 1) for k in (-1, 1)], dtype=float)
_CUBE_FACES = [
    (0, 1, 3),
    (0, 3, 2),
    (4, 6, 7),
    (4, 7, 5),
    (0, 4, 5),
    (0, 5, 1),
    (2, 3, 7),
    (2, 7, 6),
    (0, 2, 6),
    (0, 6, 4),
    (1, 5, 7),
    (1, 7, 3),
]  # outward winding


def substeps(n: int) -> int:
    """The fewest substeps per frame at which, over 60 frames, the cloth stays finite, ends resting on the sphere, no
    particle sinks 1 cm into the sphere and no structural pair stretches 10 % (the reference: 5 %): 10 at n = 32 (9
    sinks 1.1 cm), 20 at n = 64 (15 stretches 10.6 %); one XPBD iteration per step converges more slowly on finer
    cloth, hence the scaling with n (10 at n = 128 stretches a pair 91 %)."""
    return 10 * max(1, round(n / 32))


def _static_box(model, half_extent: np.ndarray, centre: np.ndarray):
    """A static rigid body whose mesh is a box (its vertices bound the collision object it is given)."""
    vertices, mesh = pbd.VertexData(), pbd.IndexedFaceMesh()
    for corner in _CUBE * half_extent:
        vertices.addVertex(corner)
    mesh.initMesh(len(_CUBE), 18, len(_CUBE_FACES))
    for face in _CUBE_FACES:
        mesh.addFace(list(face))
    mesh.buildNeighbors()
    body = model.addRigidBody(1.0, vertices, mesh, translation=centre, rotation=np.eye(3), scale=np.ones(3))
    body.setMass(0.0)
    body.setFrictionCoeff(0.0)
    body.setRestitutionCoeff(0.0)
    return len(model.getRigidBodies()) - 1, body


class Simulation:
    def __init__(self, scene: Scene, dt: float) -> None:
        simulation = pbd.Simulation.getCurrent()
        simulation.initDefault()
        model, time_step = simulation.getModel(), simulation.getTimeStep()
        collision = time_step.getCollisionDetection()  # the library's default, a CubicSDFCollisionDetection
        pbd.TimeManager.getCurrent().setTimeStepSize(dt)
        time_step.setValueUInt(pbd.TimeStepController.NUM_SUB_STEPS, 1)  # the worker's substep is the library's step
        time_step.setValueUInt(pbd.TimeStepController.MAX_ITERATIONS, 1)  # its default; velocity iterations stay 5
        collision.setTolerance(CONTACT_OFFSET)

        # cloth; testMesh=True registers its vertices with the collision detection
        cloth = model.addTriangleModel(list(scene.x @ _TO_LIBRARY.T), scene.triangles.ravel().tolist(), testMesh=True)
        cloth.setFrictionCoeff(0.0)
        cloth.setRestitutionCoeff(0.0)
        particles = model.getParticles()
        for i, mass in enumerate(scene.mass):
            particles.setMass(i, float(mass))
        for (p, q), stiffness in zip(scene.springs.tolist(), scene.stiffness.tolist()):
            model.addDistanceConstraint_XPBD(p, q, stiffness)

        # obstacles: an analytic sphere and the top face of a thick box at y = 0
        rigid = pbd.CollisionObject.RigidBodyCollisionObjectType
        index, body = _static_box(model, np.full(3, SPHERE_RADIUS), _TO_LIBRARY @ SPHERE_CENTER)
        local = body.getGeometry().getVertexDataLocal()
        collision.addCollisionSphere(index, rigid, local, 0, local.size(), SPHERE_RADIUS, False, False)
        floor = np.array([4.0, 1.0, 4.0])
        index, body = _static_box(model, floor / 2, np.array([0.0, -floor[1] / 2, 0.0]))
        local = body.getGeometry().getVertexDataLocal()
        collision.addCollisionBox(index, rigid, local, 0, local.size(), floor, False, False)

        self.model, self.time_step, self.particles = model, time_step, particles
        self.n = len(scene.x)

    def step(self) -> None:
        self.time_step.step(self.model)

    def positions(self) -> np.ndarray:
        library = np.asarray(self.particles.getVertices())[: self.n]  # a read-only view of the library's positions
        return library @ _TO_LIBRARY  # row-vector form of the inverse rotation (its transpose)


_made = False


def make(scene: Scene, dt: float) -> Simulation:
    global _made
    if _made:  # the library's simulation is a process-wide singleton: a second one crashes when stepped
        raise RuntimeError("pypbd: one simulation per process")
    _made = True
    return Simulation(scene, dt)


def versions() -> dict:
    from importlib.metadata import version

    return {"pyPBD": version("pyPBD"), "numpy": np.__version__}
