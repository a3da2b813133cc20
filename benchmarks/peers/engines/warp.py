"""NVIDIA Warp on its CPU device: hand-written float64 kernels running exactly ``scene.reference_step``'s math.

One substep is a memset and three kernel launches, replayed from a CPU graph captured on the first step (Warp
replays a CPU graph's launches in C++: ~35 % more steps/s at n = 32 than launching them from Python):

1. over springs: the spring force, stored per spring and atomically added to its first particle ``p``;
2. over springs: the stored force atomically subtracted from its second particle ``q``;
3. over particles: the damped symplectic Euler update and the contact projection, in place.

Warp runs a CPU launch as a serial loop over thread ids, so the atomics are plain adds in spring order and the
two passes sum each particle's forces in the order of NumPy's ``np.add.at(f, p, ...)`` then
``np.subtract.at(f, q, ...)``; the dot products are summed as NumPy's ``einsum`` sums a row of 3, ``(x + z) + y``.
Both matter: once the cloth touches the sphere the motion is chaotic (a round-off difference grows to 5e-4 m in
the 45 frames after contact), so with Warp's own orders the positions after 60 frames at n = 32 differ from the
reference by 5e-4 m; with NumPy's they agree bit for bit. On the CPU this scatter beat a per-particle gather over a
CSR neighbour list (each spring computed twice, one launch) by 18-25 % at n = 32..128, and a spring pass plus a
per-particle gather of the stored forces by 9-19 %.
"""

import numpy as np
import warp as wp

from scene import CONTACT_OFFSET, DAMPING, GRAVITY, SPHERE_CENTER, SPHERE_RADIUS, Scene, explicit_substeps

METHOD = "symplectic Euler, hand-written Warp float64 kernels on the CPU (atomic scatter of spring forces)"
SAME_MATH = True
THREADS = "1"  # Warp's CPU device runs each launch as a serial loop on the calling thread

DEVICE = "cpu"
wp.config.log_level = wp.LOG_WARNING  # no start-up banner or module-load lines on stdout
wp.init()

_CENTER = wp.constant(wp.vec3d(*SPHERE_CENTER))
_RADIUS = wp.constant(wp.float64(SPHERE_RADIUS + CONTACT_OFFSET))  # the offset surface, as in project_contacts
_OFFSET = wp.constant(wp.float64(CONTACT_OFFSET))
_GRAVITY = wp.constant(wp.vec3d(*GRAVITY))
_DAMPING = wp.constant(wp.float64(DAMPING))


@wp.func
def _dot(a: wp.vec3d, b: wp.vec3d):
    """a . b summed in NumPy einsum's order for a row of 3 (see the module docstring)."""
    return (a[0] * b[0] + a[2] * b[2]) + a[1] * b[1]


@wp.kernel
def _spring_p(
    x: wp.array(dtype=wp.vec3d),
    springs: wp.array(dtype=wp.vec2i),
    rest: wp.array(dtype=wp.float64),
    stiffness: wp.array(dtype=wp.float64),
    f_spring: wp.array(dtype=wp.vec3d),
    f: wp.array(dtype=wp.vec3d),
):
    s = wp.tid()
    p = springs[s][0]
    d = x[springs[s][1]] - x[p]
    length = wp.sqrt(_dot(d, d))
    g = (stiffness[s] * (length - rest[s]) / length) * d
    f_spring[s] = g
    wp.atomic_add(f, p, g)


@wp.kernel
def _spring_q(springs: wp.array(dtype=wp.vec2i), f_spring: wp.array(dtype=wp.vec3d), f: wp.array(dtype=wp.vec3d)):
    s = wp.tid()
    wp.atomic_sub(f, springs[s][1], f_spring[s])


@wp.kernel
def _integrate(
    x: wp.array(dtype=wp.vec3d),
    v: wp.array(dtype=wp.vec3d),
    f: wp.array(dtype=wp.vec3d),
    mass: wp.array(dtype=wp.float64),
    dt: wp.float64,
):
    i = wp.tid()
    vi = (v[i] + dt * (f[i] / mass[i] + _GRAVITY)) / (wp.float64(1.0) + _DAMPING * dt)
    xi = x[i] + dt * vi
    # frictionless contact, the sphere then the floor (scene.project_contacts)
    r = xi - _CENTER
    distance = wp.length(r)
    if distance < _RADIUS:
        normal = r / distance
        xi = _CENTER + _RADIUS * normal
        vi = vi - wp.min(_dot(vi, normal), wp.float64(0.0)) * normal
    if xi[2] < _OFFSET:
        xi[2] = _OFFSET
        vi[2] = wp.max(vi[2], wp.float64(0.0))
    x[i] = xi
    v[i] = vi


def substeps(n: int) -> int:
    return explicit_substeps(n)


class Simulation:
    def __init__(self, scene: Scene, dt: float) -> None:
        # everything preallocated: a substep allocates nothing, and updates x and v in place (each particle's
        # update reads only its own entries once the forces are summed, so no second buffer is needed)
        self.x = wp.array(scene.x, dtype=wp.vec3d, device=DEVICE)
        self.v = wp.zeros_like(self.x)
        self.f = wp.zeros_like(self.x)
        self.mass = wp.array(scene.mass, dtype=wp.float64, device=DEVICE)
        self.springs = wp.array(scene.springs, dtype=wp.vec2i, device=DEVICE)
        self.rest = wp.array(scene.rest, dtype=wp.float64, device=DEVICE)
        self.stiffness = wp.array(scene.stiffness, dtype=wp.float64, device=DEVICE)
        self.f_spring = wp.zeros(len(scene.springs), dtype=wp.vec3d, device=DEVICE)
        self.dt = wp.float64(dt)
        self.graph = None

    def _launch(self) -> None:
        n_springs, n_particles = self.springs.shape[0], self.x.shape[0]
        self.f.zero_()
        wp.launch(
            _spring_p,
            n_springs,
            [self.x, self.springs, self.rest, self.stiffness, self.f_spring, self.f],
            device=DEVICE,
        )
        wp.launch(_spring_q, n_springs, [self.springs, self.f_spring, self.f], device=DEVICE)
        wp.launch(_integrate, n_particles, [self.x, self.v, self.f, self.mass, self.dt], device=DEVICE)

    def step(self) -> None:
        if self.graph is None:  # the first step compiles (or loads from the kernel cache) and records the graph
            with wp.ScopedCapture(DEVICE) as capture:  # on the CPU, capture records without running
                self._launch()
            self.graph = capture.graph
        wp.capture_launch(self.graph)

    def positions(self) -> np.ndarray:
        wp.synchronize_device(DEVICE)
        return self.x.numpy().copy()  # (P, 3) float64; a copy, since x is updated in place


def make(scene: Scene, dt: float) -> Simulation:
    return Simulation(scene, dt)


def versions() -> dict:
    return {"warp-lang": wp.__version__, "numpy": np.__version__}
