"""A run's frames so far, in preallocated arrays, written as trajectory.npz and checkpoint.npz, and resumed."""

from pathlib import Path

import numpy as np

from clothsim.core.errors import SceneError
from clothsim.core.linalg import quaternion_from_matrix
from clothsim.io.checkpoint import read_checkpoint, scene_digest, write_checkpoint
from clothsim.io.scene import scene_to_toml
from clothsim.io.schema import Scene
from clothsim.io.trajectory import read_trajectory, write_trajectory
from clothsim.run.simulation import Simulation
from clothsim.sim.recording import Trajectory
from clothsim.sim.state import State

CHECKPOINT = "checkpoint.npz"


class Recording:
    """The frames of a run so far, in preallocated arrays, and the state after the last one."""

    def __init__(self, sim: Simulation, scene: Scene) -> None:
        model, count = sim.model, sim.frame_count + 1
        self.scene_text = scene_to_toml(scene)
        # a checkpoint fits any scene that differs at most in the number of frames, so runs can be extended
        any_length = scene.model_copy(update={"output": scene.output.model_copy(update={"frames": 1})})
        self.resume_key = scene_to_toml(any_length)
        self.model, self.frame_dt = model, sim.frame_dt
        self.x = np.empty((count, model.particle_count, 3), dtype=np.float32)
        self.t = np.zeros(count)
        self.colliders_x = np.empty((count, len(model.colliders), 3))
        self.colliders_q = np.empty((count, len(model.colliders), 4))
        self.bodies_x = np.empty((count, model.body_count, 3))
        self.bodies_q = np.empty((count, model.body_count, 4))
        self.frame = -1
        self.add(sim.state)

    def add(self, state: State) -> None:
        """Record the state after the next frame."""
        self.frame += 1
        k = self.frame
        self.x[k], self.t[k], self.state = state.x, state.t, state
        self.colliders_x[k] = state.collider_pose[:, :3]
        for c, pose in enumerate(state.collider_pose):
            self.colliders_q[k, c] = quaternion_from_matrix(pose[3:12].reshape(3, 3))
        self.bodies_x[k], self.bodies_q[k] = state.bodies_x, state.bodies_q

    def trajectory(self) -> Trajectory:
        k = self.frame + 1
        return Trajectory(
            x=self.x[:k], t=self.t[:k], triangles=self.model.triangles, x_rest=self.model.x_rest, uv=self.model.uv,
            scene=self.scene_text, colliders_x=self.colliders_x[:k], colliders_q=self.colliders_q[:k],
            bodies_x=self.bodies_x[:k], bodies_q=self.bodies_q[:k],
            vertex_class=self.model.vertex_class if self.model.stitches.size else None,
        )  # fmt: skip

    def save(self, out: Path) -> Trajectory:
        """Write trajectory.npz, then the checkpoint that continues it."""
        trajectory = self.trajectory()
        write_trajectory(out / "trajectory.npz", trajectory)
        write_checkpoint(out / CHECKPOINT, self.frame, self.state, self.resume_key)
        return trajectory

    def resume(self, out: Path) -> None:
        """Continue from ``out/checkpoint.npz`` and the frames before it in ``out/trajectory.npz``."""
        saved = read_checkpoint(out / CHECKPOINT)
        if saved.scene_digest != scene_digest(self.resume_key):
            raise SceneError(f"{out / CHECKPOINT}: written for a different scene; only output.frames may change")
        if saved.frame >= len(self.t) - 1:
            raise SceneError(f"{out / CHECKPOINT}: already {saved.frame} frames; ask for more with output.frames")
        try:
            previous = read_trajectory(out / "trajectory.npz")
        except (OSError, KeyError, ValueError) as error:
            message = f"{out / 'trajectory.npz'}: cannot read the frames before the checkpoint: {error}"
            raise SceneError(message) from None
        if previous.frame_count < saved.frame or previous.x.shape[1:] != self.x.shape[1:]:
            raise SceneError(f"{out / 'trajectory.npz'}: does not hold the {saved.frame} frames of the checkpoint")
        k = saved.frame + 1
        self.x[:k], self.t[:k] = previous.x[:k], previous.t[:k]
        self.colliders_x[:k], self.colliders_q[:k] = previous.colliders_x[:k], previous.colliders_q[:k]
        self.bodies_x[:k], self.bodies_q[:k] = previous.bodies_x[:k], previous.bodies_q[:k]
        self.frame, self.state = saved.frame, saved.state
