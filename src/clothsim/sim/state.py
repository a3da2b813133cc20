"""State: the part of a simulation that changes from step to step."""

from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from clothsim.core.types import Vec3Array
from clothsim.geometry.motion import POSE_WIDTH, collider_poses
from clothsim.sim.bodies import body_poses
from clothsim.sim.model import Model


@dataclass
class State:
    """Particle positions and velocities at one instant.

    Attributes:
        x: Positions [m], shape (particle_count, 3), float64.
        v: Velocities [m/s], shape (particle_count, 3), float64.
        t: Time [s].
        collider_pose: Each collider's pose at ``t``: centre [m], rotation, velocity [m/s] and
            angular velocity [rad/s], shape (collider_count, POSE_WIDTH) (``clothsim.geometry.motion``).
        bodies_x: Rigid bodies' centres of mass [m], shape (body_count, 3).
        bodies_q: Their orientations, unit quaternions (w, x, y, z) from body to world, shape (body_count, 4).
        bodies_v: Their velocities [m/s], shape (body_count, 3).
        bodies_w: Their angular velocities [rad/s], world axes, shape (body_count, 3).
        body_pose: The same as pose rows (POSE_WIDTH) for the contact kernels, shape (body_count, POSE_WIDTH).
    """

    x: Vec3Array
    v: Vec3Array
    t: float = 0.0
    collider_pose: np.ndarray = field(default_factory=lambda: np.zeros((0, POSE_WIDTH)))
    bodies_x: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    bodies_q: np.ndarray = field(default_factory=lambda: np.zeros((0, 4)))
    bodies_v: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    bodies_w: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    body_pose: np.ndarray = field(default_factory=lambda: np.zeros((0, POSE_WIDTH)))

    def copy(self) -> "State":
        return State(x=self.x.copy(), v=self.v.copy(), t=self.t, collider_pose=self.collider_pose.copy(),
                     bodies_x=self.bodies_x.copy(), bodies_q=self.bodies_q.copy(), bodies_v=self.bodies_v.copy(),
                     bodies_w=self.bodies_w.copy(), body_pose=self.body_pose.copy())  # fmt: skip

    def assign(self, other: "State") -> None:
        """Copy ``other`` (of the same model) into this state's own arrays."""
        for name in ("x", "v", "collider_pose", "bodies_x", "bodies_q", "bodies_v", "bodies_w", "body_pose"):
            getattr(self, name)[...] = getattr(other, name)
        self.t = other.t


def initial_state(model: Model, *, x: npt.ArrayLike | None = None, v: npt.ArrayLike | None = None) -> State:
    """Return a State at t = 0: the rest positions (or ``x`` [m]) and zero velocity (or ``v`` [m/s], zero on pinned
    particles); keyframed handles' particles where their first pose holds them."""
    shape = (model.particle_count, 3)
    x0 = np.array(model.x_rest if x is None else x, dtype=np.float64, order="C").reshape(shape)
    v0 = np.zeros(shape) if v is None else np.array(v, dtype=np.float64, order="C").reshape(shape)
    v0[model.inv_mass == 0.0] = 0.0  # a kinematic particle moves by its velocity: a pin, or a handle, starts still
    initial = model.body_initial
    state = State(x=x0, v=v0, t=0.0, collider_pose=np.empty((len(model.colliders), POSE_WIDTH)),
                  bodies_x=initial[:, 0:3].copy(), bodies_q=initial[:, 3:7].copy(), bodies_v=initial[:, 7:10].copy(),
                  bodies_w=initial[:, 10:13].copy(), body_pose=np.empty((model.body_count, POSE_WIDTH)))  # fmt: skip
    for handle in model.handles:
        handle.place(state.x, 0.0)
    update_collider_poses(model, state)
    body_poses(state.bodies_x, state.bodies_q, state.bodies_v, state.bodies_w, state.body_pose)
    return state


def update_collider_poses(model: Model, state: State) -> None:
    """Write every collider's pose at ``state.t`` into ``state.collider_pose``."""
    collider_poses(
        state.t, model.collider_rest_pose, model.collider_motion, model.collider_keyframes, state.collider_pose
    )
