"""State: the part of a simulation that changes from step to step."""

from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from clothsim.core.types import Vec3Array
from clothsim.geometry.motion import POSE_WIDTH, collider_poses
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
    """

    x: Vec3Array
    v: Vec3Array
    t: float = 0.0
    collider_pose: np.ndarray = field(default_factory=lambda: np.zeros((0, POSE_WIDTH)))

    def copy(self) -> "State":
        return State(x=self.x.copy(), v=self.v.copy(), t=self.t, collider_pose=self.collider_pose.copy())


def initial_state(model: Model, *, x: npt.ArrayLike | None = None, v: npt.ArrayLike | None = None) -> State:
    """Return a State at t = 0: the rest positions (or ``x`` [m]) and zero velocity (or ``v`` [m/s])."""
    shape = (model.particle_count, 3)
    x0 = np.array(model.x_rest if x is None else x, dtype=np.float64, order="C").reshape(shape)
    v0 = np.zeros(shape) if v is None else np.array(v, dtype=np.float64, order="C").reshape(shape)
    state = State(x=x0, v=v0, t=0.0, collider_pose=np.empty((len(model.colliders), POSE_WIDTH)))
    update_collider_poses(model, state)
    return state


def update_collider_poses(model: Model, state: State) -> None:
    """Write every collider's pose at ``state.t`` into ``state.collider_pose``."""
    collider_poses(
        state.t, model.collider_rest_pose, model.collider_motion, model.collider_keyframes, state.collider_pose
    )
