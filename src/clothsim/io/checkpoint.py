"""checkpoint.npz: the complete state after a frame, from which ``clothsim run --resume`` continues."""

import hashlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from clothsim import __version__
from clothsim.core.errors import SceneError
from clothsim.io.trajectory import write_npz
from clothsim.sim.state import State


@dataclass(frozen=True)
class Checkpoint:
    """A saved run.

    Attributes:
        frame: Frames completed.
        state: The state after that frame, bit for bit.
        scene_digest: SHA-256 of the resolved scene text the run was started with.
    """

    frame: int
    state: State
    scene_digest: str


def scene_digest(scene_text: str) -> str:
    """Return the SHA-256 hex digest of a resolved scene's TOML text."""
    return hashlib.sha256(scene_text.encode()).hexdigest()


BODY_FIELDS = ("bodies_x", "bodies_q", "bodies_v", "bodies_w", "body_pose")


def write_checkpoint(path: str | Path, frame: int, state: State, scene_text: str) -> None:
    """Write the state after ``frame`` frames atomically."""
    write_npz(
        path,
        frame=np.array(frame),
        x=state.x,
        v=state.v,
        t=np.array(state.t),
        collider_pose=state.collider_pose,
        **{name: getattr(state, name) for name in BODY_FIELDS},
        scene_digest=np.array(scene_digest(scene_text)),
        version=np.array(__version__),
    )


def read_checkpoint(path: str | Path) -> Checkpoint:
    """Read a checkpoint.

    Raises:
        SceneError: The file is missing or not a clothsim checkpoint.
    """
    try:
        with np.load(path, allow_pickle=False) as data:
            pose = data["collider_pose"].copy()
            bodies = {name: data[name].copy() for name in BODY_FIELDS if name in data}  # none before rigid bodies
            state = State(x=data["x"].copy(), v=data["v"].copy(), t=float(data["t"]), collider_pose=pose, **bodies)
            return Checkpoint(frame=int(data["frame"]), state=state, scene_digest=str(data["scene_digest"]))
    except FileNotFoundError:
        raise SceneError(f"{path}: no checkpoint to resume from (run without --resume to start over)") from None
    except (OSError, KeyError, ValueError) as error:
        raise SceneError(f"{path}: not a clothsim checkpoint: {error}") from None
