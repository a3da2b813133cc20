"""Taichi on its CPU backend: the hand-written spring kernel a Taichi user would write, in float64.

One substep is one kernel launch with two top-level loops, which Taichi runs in parallel over its CPU threads
(a barrier between them): a per-particle gather of spring forces over a CSR neighbour list (no atomics; each
spring is evaluated from both ends), then symplectic Euler and the frictionless contact of
``scene.project_contacts``. The scatter alternative (atomic adds over the spring list, then the same integration
loop) ran 3-4x slower here (float64 atomics are compare-and-swap loops on the CPU), so it is not kept.

The drape is chaotic (a 1-ulp difference grows about 100x every 10 frames), so matching ``reference_step`` after
60 frames needs the same floating-point operations in the same order: the CSR entries of particle i are its
springs where it is the first end, then those where it is the second, each in spring order (the order in which
``np.add.at`` / ``np.subtract.at`` sum them); dot products are summed as NumPy's einsum sums them; and
``fast_math=False`` stops LLVM from reassociating or fusing (with Taichi's default fast math the motion differs by
~1e-3 m after 60 frames at n = 32, with it off the positions are bit-identical).
"""

import os

import numpy as np
import taichi as ti

from scene import CONTACT_OFFSET, DAMPING, GRAVITY, SPHERE_CENTER, SPHERE_RADIUS, Scene, explicit_substeps

METHOD = "symplectic Euler, hand-written Taichi kernel (CSR per-particle gather, float64, CPU backend)"
SAME_MATH = True
# Taichi's default thread count is the machine's core count; TI_CPU_MAX_NUM_THREADS overrides it
THREADS = f"{os.environ.get('TI_CPU_MAX_NUM_THREADS', os.cpu_count())} (taichi CPU threads)"

_GRAVITY = ti.Vector(list(GRAVITY))  # compile-time constants of the kernel
_CENTER = ti.Vector(list(SPHERE_CENTER))
_REACH = SPHERE_RADIUS + CONTACT_OFFSET


def substeps(n: int) -> int:
    return explicit_substeps(n)


def _csr(scene: Scene) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Per-particle neighbour lists (offsets, other end, rest length, stiffness) in the reference's sum order."""
    p, q = scene.springs[:, 0], scene.springs[:, 1]
    owner, other = np.concatenate([p, q]), np.concatenate([q, p])
    spring = np.concatenate([np.arange(len(p)), np.arange(len(p))])
    order = np.argsort(owner, kind="stable")  # stable: "as first end" before "as second end", each in spring order
    offsets = np.zeros(len(scene.x) + 1, dtype=np.int32)
    np.cumsum(np.bincount(owner, minlength=len(scene.x)), out=offsets[1:])
    return offsets, other[order].astype(np.int32), scene.rest[spring[order]], scene.stiffness[spring[order]]


def _field(value: np.ndarray, dtype) -> ti.Field:
    value = np.ascontiguousarray(value)
    field = ti.Vector.field(3, dtype, len(value)) if value.ndim == 2 else ti.field(dtype, len(value))
    field.from_numpy(value)
    return field


@ti.func
def _einsum_dot(a, b):
    """a . b summed as NumPy's ``einsum("ij,ij->i")`` sums it (x + z, then + y)."""
    return (a[0] * b[0] + a[2] * b[2]) + a[1] * b[1]


@ti.data_oriented
class Simulation:
    def __init__(self, scene: Scene, dt: float) -> None:
        offsets, other, rest, stiffness = _csr(scene)
        self.dt, self.damping = dt, 1.0 + DAMPING * dt  # the reference's divisor, computed the same way
        zeros = np.zeros_like(scene.x)
        self.x, self.v, self.f = _field(scene.x, ti.f64), _field(zeros, ti.f64), _field(zeros, ti.f64)
        self.mass, self.offsets, self.other = _field(scene.mass, ti.f64), _field(offsets, ti.i32), _field(other, ti.i32)
        self.rest, self.stiffness = _field(rest, ti.f64), _field(stiffness, ti.f64)

    @ti.kernel
    def _step(self, dt: ti.f64, damping: ti.f64):
        for i in self.x:  # spring forces, gathered per particle
            force = ti.Vector([0.0, 0.0, 0.0])
            for e in range(self.offsets[i], self.offsets[i + 1]):
                d = self.x[self.other[e]] - self.x[i]
                length = ti.sqrt(_einsum_dot(d, d))
                force += (self.stiffness[e] * (length - self.rest[e]) / length) * d
            self.f[i] = force
        for i in self.x:  # symplectic Euler with air damping, then the sphere, then the floor
            v = (self.v[i] + dt * (self.f[i] / self.mass[i] + _GRAVITY)) / damping
            x = self.x[i] + dt * v
            r = x - _CENTER
            distance = ti.sqrt(r.dot(r))  # as np.linalg.norm sums it (x + y + z)
            if distance < _REACH:
                normal = r / distance
                x = _CENTER + _REACH * normal
                v -= ti.min(_einsum_dot(v, normal), 0.0) * normal
            if x[2] < CONTACT_OFFSET:
                x[2] = CONTACT_OFFSET
                v[2] = ti.max(v[2], 0.0)
            self.x[i], self.v[i] = x, v

    def step(self) -> None:
        self._step(self.dt, self.damping)

    def positions(self) -> np.ndarray:
        ti.sync()
        return self.x.to_numpy()


def make(scene: Scene, dt: float) -> Simulation:
    if ti.lang.impl.get_runtime().prog is None:  # ti.init once per process (a second call would drop every field)
        ti.init(arch=ti.cpu, default_fp=ti.f64, fast_math=False)
    return Simulation(scene, dt)


def versions() -> dict:
    return {"taichi": ".".join(map(str, ti.__version__)), "numpy": np.__version__}
