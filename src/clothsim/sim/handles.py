"""Handles: particles the scene moves instead of the forces (a hand, a hook, a moving object).

A handle holds its particles rigidly in a moving frame: keyframed offsets and rotations about their rest
centroid (linear and slerp, as a collider's keyframes: ``clothsim.geometry.motion``), or the pose of a collider
or rigid body they are attached to, from their offsets to it at t = 0. Held particles are kinematic (inverse
mass 0) and move by ``dt v`` in every solver; ``clothsim.sim.handle_driver`` sets that velocity before each step
and lets go at ``release``.
"""

from dataclasses import dataclass

import numpy as np

from clothsim.core.linalg import quaternion_from_matrix, rotation_matrix_xyz
from clothsim.core.types import FloatArray, IndexArray, frozen
from clothsim.geometry.motion import KEYFRAME_WIDTH, MOTION_WIDTH, POSE_WIDTH, collider_pose

TARGET_KEYFRAMES = 0
TARGET_COLLIDER = 1
TARGET_BODY = 2

Vec3 = tuple[float, float, float]


@dataclass(frozen=True)
class Handle:
    """Particles held in a moving frame.

    Attributes:
        particles: The held particles, shape (n,), int32.
        local: Their positions in the handle's frame [m], shape (n, 3).
        target: What moves the frame: ``TARGET_KEYFRAMES``, ``TARGET_COLLIDER`` or ``TARGET_BODY``.
        index: The collider or body followed; -1 for keyframes.
        rest_pose: The keyframed frame at rest: the particles' rest centroid [m] and the identity, shape (12,).
        motion: Its motion row (``clothsim.geometry.motion``), shape (MOTION_WIDTH,).
        keyframes: Its keyframes, shape (K, KEYFRAME_WIDTH).
        release: When the particles are let go [s]; inf: never.
    """

    particles: IndexArray
    local: FloatArray
    target: int
    index: int
    rest_pose: FloatArray
    motion: FloatArray
    keyframes: FloatArray
    release: float

    def pose(self, t: float) -> np.ndarray:
        """Return the keyframed frame's pose row (POSE_WIDTH) at ``t`` [s]."""
        out = np.empty(POSE_WIDTH)
        collider_pose(t, self.rest_pose, self.motion, self.keyframes, out)
        return out

    def place(self, x: np.ndarray, t: float) -> None:
        """Put a keyframed handle's particles in ``x`` [m] where its pose at ``t`` [s] holds them."""
        if self.target == TARGET_KEYFRAMES:
            pose = self.pose(t)
            x[self.particles] = self.local @ pose[3:12].reshape(3, 3).T + pose[0:3]

    def peak_speed(self, t0: float, t1: float) -> float:
        """Return a bound on the keyframed particles' speed [m/s] between ``t0`` and ``t1`` [s] while held."""
        if self.target != TARGET_KEYFRAMES or t0 >= self.release:
            return 0.0
        radius = float(np.sqrt(np.max(np.einsum("ij,ij->i", self.local, self.local), initial=0.0)))
        speed = 0.0
        for a, b in zip(self.keyframes[:-1], self.keyframes[1:]):
            if b[0] <= t0 or a[0] >= t1:
                continue
            span = b[0] - a[0]
            turn = 2.0 * np.arccos(min(1.0, abs(float(np.dot(a[4:8], b[4:8])))))
            speed = max(speed, (np.linalg.norm(b[1:4] - a[1:4]) + turn * radius) / span)
        return speed


def keyframed_handle(
    particles: IndexArray, x_rest: np.ndarray, keys: list[tuple[float, Vec3, Vec3]], release: float = np.inf
) -> Handle:
    """Return a handle moved by keyframes ``(t [s], offset [m], rotation [deg] about x, then y, then z)``.

    The offset moves the particles' rest centroid, the rotation turns them about it. Before the first keyframe
    and after the last the handle holds that pose; a first keyframe after t = 0 is reached from rest.
    """
    centroid = x_rest[particles].mean(axis=0)
    rows = [] if keys and keys[0][0] == 0.0 else [[0.0, *centroid, 1.0, 0.0, 0.0, 0.0]]
    for t, offset, rotation in keys:
        rows.append([t, *(centroid + np.asarray(offset)), *quaternion_from_matrix(rotation_matrix_xyz(rotation))])
    motion = np.zeros(MOTION_WIDTH)
    motion[7] = len(rows)
    rest_pose = np.concatenate([centroid, np.eye(3).ravel()])
    keyframes = np.reshape(rows, (-1, KEYFRAME_WIDTH))
    return Handle(particles=frozen(particles, np.int32), local=frozen(x_rest[particles] - centroid, np.float64),
                  target=TARGET_KEYFRAMES, index=-1, rest_pose=frozen(rest_pose, np.float64),
                  motion=frozen(motion, np.float64), keyframes=frozen(keyframes, np.float64),
                  release=float(release))  # fmt: skip


def attached_handle(
    particles: IndexArray, x_rest: np.ndarray, target: int, index: int, pose: np.ndarray, release: float = np.inf
) -> Handle:
    """Return a handle whose particles follow a collider or body (``target``, ``index``) from its ``pose`` at t = 0."""
    rotation = pose[3:12].reshape(3, 3)
    local = (x_rest[particles] - pose[0:3]) @ rotation  # R^T (x - c), row by row
    return Handle(particles=frozen(particles, np.int32), local=frozen(local, np.float64), target=target, index=index,
                  rest_pose=frozen(np.zeros(12), np.float64), motion=frozen(np.zeros(MOTION_WIDTH), np.float64),
                  keyframes=frozen(np.zeros((0, KEYFRAME_WIDTH)), np.float64), release=float(release))  # fmt: skip
