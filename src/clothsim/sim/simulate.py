"""The frame loop every consumer (writers, previews, metrics) iterates."""

from collections.abc import Callable, Iterator
from typing import Protocol

from clothsim.sim.handle_driver import HandleDriver
from clothsim.sim.model import Model
from clothsim.sim.state import State


class Stepper(Protocol):
    """What the frame loop needs of a solver (``clothsim.solvers.base.Solver`` adds the rest)."""

    def step(self, model: Model, state_in: State, state_out: State, dt: float) -> None:
        """Advance ``state_in`` by ``dt`` [s] into ``state_out``."""
        ...


def simulate(
    model: Model,
    state: State,
    solver: Stepper,
    *,
    frame_dt: float,
    substeps: int | Callable[[State], int],
    frame_count: int,
    first_frame: int = 0,
) -> Iterator[State]:
    """Yield the State after each of ``frame_count`` frames of ``substeps`` steps of ``frame_dt / substeps`` [s].

    ``substeps`` is a count, or a function of the state at a frame's start that returns that frame's count
    (``clothsim.sim.steps.StepPlan``). A function with a ``retake()`` method may have a frame taken again:
    when a particle outran the self-collision step bound (the solver's ``collisions.capped``), the frame
    restarts from its first state with the count ``retake()`` returns, until it returns None.

    Before each step a model with handles moves their particles (``clothsim.sim.handle_driver``); a handle's
    release swaps in a new model for the rest of the run, which a retaken frame undoes.

    Two buffers are swapped after every step, as in the original algorithm; ``state`` is not modified.
    Each yielded State is a snapshot the caller may keep. ``state`` is the state after
    ``first_frame`` frames: frame k ends at exactly ``t0 + k frame_dt`` with the same ``t0``, so a
    run resumed from a saved frame repeats the uninterrupted one bit for bit.
    """
    fixed = not callable(substeps)
    if (fixed and substeps < 1) or frame_count < 0 or first_frame < 0 or not frame_dt > 0.0:
        raise ValueError("simulate needs substeps >= 1, frame_count >= 0, first_frame >= 0 and frame_dt > 0 [s]")
    origin = state.t - first_frame * frame_dt
    current, spare, start = state.copy(), state.copy(), state.copy()
    begin_frame = getattr(solver, "begin_frame", None)
    retake = getattr(substeps, "retake", None)
    collisions = getattr(solver, "collisions", None)
    driver = HandleDriver(model) if model.handles else None
    for frame in range(first_frame + 1, first_frame + frame_count + 1):
        if begin_frame is not None:
            begin_frame()
        steps = substeps if fixed else substeps(current)
        start.assign(current)
        frame_model = model
        while True:
            dt = frame_dt / steps
            for _ in range(steps):
                if driver is not None:
                    model = driver.prepare(model, current, dt)
                solver.step(model, current, spare, dt)
                current, spare = spare, current
            if retake is None or collisions is None or not collisions.capped:
                break
            more = retake()
            if more is None:
                break  # left for the caller to diagnose
            collisions.capped = 0
            current.assign(start)
            model = frame_model
            steps = more
        current.t = origin + frame * frame_dt  # no drift from summing dt
        yield current.copy()
