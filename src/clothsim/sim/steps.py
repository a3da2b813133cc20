"""How many steps a frame takes: a fixed count, or chosen at each frame's start (``solver.substeps = "auto"``).

Automatic steps take the most of three counts:
- stability: ``frame_dt / (STABILITY_MARGIN * dt_stable)``, with the solver's rest-state limit (only the
  explicit solver has one); the margin covers the geometric stiffness that tension adds, which the
  rest-state estimate leaves out;
- accuracy: the fastest particle, rigid body or handle, moves at most ``MOVE_FRACTION`` of the cloth's mean edge
  per step, with the speed it can gain from gravity during the frame added; contact and self-collision
  then see each step's motion as a small fraction of a cell;
- the solver's ``min_substeps``: its convergence budget. A step of an iterative solver starts from the
  last one's solution; the further apart they are, the more sweeps it needs. Backward Euler and VBD take
  4; XPBD converges through its steps rather than its sweeps (Macklin et al. 2019) and takes 20.
The count depends only on the state at the frame's start, so a resumed run chooses what the unbroken one did.
A frame in which a particle still outran the self-collision step bound (its speed grew within the frame) is
taken again from its start with twice the steps, up to ``RETAKES`` times (``retake``): deterministic too.
"""

import math

import numpy as np

from clothsim.sim.model import Model
from clothsim.sim.state import State

STABILITY_MARGIN = 0.8
MOVE_FRACTION = 0.5
RETAKES = 3


class StepPlan:
    """Choose the steps of each frame, and remember the last choice (for timing per step and run.json).

    Args:
        model: The cloth.
        frame_dt: Frame duration [s].
        substeps: A fixed count, or None to choose per frame.
        stable_time_step: The solver's stability limit [s] (inf where it has none).
        min_substeps: The solver's least steps a frame.
        dynamic: False for the relaxation rule, whose steps have no duration: it takes ``min_substeps``.
    """

    def __init__(
        self,
        model: Model,
        frame_dt: float,
        substeps: int | None,
        *,
        stable_time_step: float,
        min_substeps: int = 1,
        dynamic: bool = True,
    ) -> None:
        self.frame_dt, self.fixed = frame_dt, substeps
        if substeps is None and not dynamic:
            self.fixed = min_substeps
        self.handles = model.handles
        self.gravity = float(np.linalg.norm(model.gravity))
        self.edge = model.mean_edge_length
        self.least = min_substeps
        if math.isfinite(stable_time_step):
            self.least = max(self.least, math.ceil(frame_dt / (STABILITY_MARGIN * stable_time_step)))
        self.last = self.chosen = self.fixed or self.least

    def __call__(self, state: State) -> int:
        """Return the steps of the frame that starts at ``state``."""
        if self.fixed is not None:
            self.last = self.fixed
            return self.last
        speed = float(np.sqrt(np.max(np.einsum("ij,ij->i", state.v, state.v), initial=0.0)))  # pins have v = 0
        t1 = state.t + self.frame_dt
        speed = max([speed, *(handle.peak_speed(state.t, t1) for handle in self.handles)])
        if state.bodies_v.size:
            speed = max(speed, float(np.linalg.norm(state.bodies_v, axis=1).max()))
        reach = (speed + self.gravity * self.frame_dt) * self.frame_dt
        self.last = self.chosen = max(self.least, math.ceil(reach / (MOVE_FRACTION * self.edge)))
        return self.last

    def retake(self) -> int | None:
        """Return twice the steps for the frame just taken, to take it again; None for a fixed count or at the cap."""
        if self.fixed is not None or self.last >= self.chosen * 2**RETAKES:
            return None
        self.last *= 2
        return self.last
