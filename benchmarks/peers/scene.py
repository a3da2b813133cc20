"""The peers' common scene, in NumPy only (the peers' environment need not import clothsim).

An N x N cloth, 1 m square, level at z = 0.9 m, dropped over a sphere (centre (0, 0, 0.35) m, radius
0.35 m) on the floor z = 0. Particle ``i + N j`` at ``((i/(N-1) - 0.5), (j/(N-1) - 0.5), 0.9)``; the
24-neighbour springs join every pair within a 5 x 5 window of the grid: structural (axis neighbours,
200 N/m), shear (diagonal neighbours, 50 N/m) and bend (two cells apart, 20 N/m); mass 0.2 kg/m^2 lumped
to the vertices (a third of each triangle's area, two triangles per cell); gravity 9.81 m/s^2;
mass-proportional air damping 0.5 1/s. Frames of 1/60 s.

The reference step (``reference_step``) is symplectic Euler with frictionless contact::

    v' = (v + dt (f / m + g)) / (1 + c dt),   x' = x + dt v'
    for the sphere, then the floor: if phi(x') < h: x' += (h - phi) n, and v' -= min(v'.n, 0) n

with ``h = CONTACT_OFFSET``. Engines that run this math must agree with it; engines with another
method (XPBD, VBD, PBD) are compared on the drape instead (see ``compare.py``).
"""

from dataclasses import dataclass

import numpy as np

SIZE = 1.0  # m
HEIGHT = 0.9  # m
DENSITY = 0.2  # kg/m^2
STIFFNESS = {"structural": 200.0, "shear": 50.0, "bend": 20.0}  # N/m
DAMPING = 0.5  # 1/s
GRAVITY = np.array([0.0, 0.0, -9.81])  # m/s^2
SPHERE_CENTER = np.array([0.0, 0.0, 0.35])  # m
SPHERE_RADIUS = 0.35  # m
CONTACT_OFFSET = 0.002  # m, kept from both surfaces
FRAME_DT = 1.0 / 60.0  # s


def explicit_substeps(n: int) -> int:
    """Substeps per frame an explicit spring step needs on an n x n cloth: 40 at n = 32, scaled by n.

    The stiffest mode's frequency grows as n (mass per particle falls as 1/n^2 at fixed spring
    constants), so the stable dt falls as 1/n; 40 per frame at n = 32 is 0.7 of the limit 2 / omega_max
    (clothsim's eigenvalue estimate: 0.59, 0.29, 0.145, 0.072 ms at n = 32, 64, 128, 256).
    """
    return 40 * max(1, round(n / 32))


@dataclass(frozen=True)
class Scene:
    """The arrays of the n x n scene: positions x (P, 3) [m], springs (S, 2) int32, rest (S,) [m],
    stiffness (S,) [N/m], spring_class (S,) (0 structural, 1 shear, 2 bend), mass (P,) [kg], triangles (T, 3)."""

    n: int
    x: np.ndarray
    springs: np.ndarray
    rest: np.ndarray
    stiffness: np.ndarray
    spring_class: np.ndarray
    mass: np.ndarray
    triangles: np.ndarray


def build_scene(n: int) -> Scene:
    """Return the n x n scene (particle ``i + n j``)."""
    u = np.linspace(-0.5 * SIZE, 0.5 * SIZE, n)
    xx, yy = np.meshgrid(u, u, indexing="xy")
    x = np.stack([xx.ravel(), yy.ravel(), np.full(n * n, HEIGHT)], axis=1)
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="xy")
    i, j = i.ravel(), j.ravel()
    pairs, classes = [], []
    for dj in range(3):
        for di in range(-2, 3):
            if dj == 0 and di <= 0:
                continue
            inside = (i + di >= 0) & (i + di < n) & (j + dj < n)
            p = i[inside] + n * j[inside]
            q = p + di + n * dj
            pairs.append(np.stack([np.minimum(p, q), np.maximum(p, q)], axis=1))
            kind = 0 if abs(di) + abs(dj) == 1 else 1 if abs(di) == 1 and abs(dj) == 1 else 2
            classes.append(np.full(len(p), kind, dtype=np.int8))
    springs = np.concatenate(pairs).astype(np.int32)
    spring_class = np.concatenate(classes)
    order = np.lexsort((springs[:, 1], springs[:, 0]))
    springs, spring_class = springs[order], spring_class[order]
    rest = np.linalg.norm(x[springs[:, 1]] - x[springs[:, 0]], axis=1)
    stiffness = np.array([STIFFNESS["structural"], STIFFNESS["shear"], STIFFNESS["bend"]])[spring_class]
    a = (i[(i < n - 1) & (j < n - 1)] + n * j[(i < n - 1) & (j < n - 1)]).ravel()
    triangles = np.stack([np.stack([a, a + 1, a + 1 + n], 1), np.stack([a, a + 1 + n, a + n], 1)], 1).reshape(-1, 3)
    mass = np.zeros(n * n)
    cell = (SIZE / (n - 1)) ** 2
    for corner in range(3):
        np.add.at(mass, triangles[:, corner], DENSITY * cell / 2.0 / 3.0)
    return Scene(n, x, springs, rest, stiffness, spring_class, mass, triangles.astype(np.int32))


def reference_step(scene: Scene, x: np.ndarray, v: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """One step of the reference math (module docstring) in vectorised NumPy; returns new (x, v)."""
    p, q = scene.springs[:, 0], scene.springs[:, 1]
    d = x[q] - x[p]
    length = np.sqrt(np.einsum("ij,ij->i", d, d))
    f_spring = (scene.stiffness * (length - scene.rest) / length)[:, None] * d
    f = np.zeros_like(x)
    np.add.at(f, p, f_spring)
    np.subtract.at(f, q, f_spring)
    v = (v + dt * (f / scene.mass[:, None] + GRAVITY)) / (1.0 + DAMPING * dt)
    x = x + dt * v
    return project_contacts(x, v)


def project_contacts(x: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Frictionless contact, the sphere then the floor (module docstring), in place; returns (x, v)."""
    r = x - SPHERE_CENTER
    distance = np.linalg.norm(r, axis=1)
    inside = distance < SPHERE_RADIUS + CONTACT_OFFSET
    normal = r[inside] / distance[inside, None]
    x[inside] = SPHERE_CENTER + (SPHERE_RADIUS + CONTACT_OFFSET) * normal
    v[inside] -= np.minimum(np.einsum("ij,ij->i", v[inside], normal), 0.0)[:, None] * normal
    below = x[:, 2] < CONTACT_OFFSET
    x[below, 2] = CONTACT_OFFSET
    v[below, 2] = np.maximum(v[below, 2], 0.0)
    return x, v
