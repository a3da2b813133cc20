"""The Solver protocol every solver implements.

Rules for writing a new solver:

1. A solver is a frozen dataclass of its parameters, each with a unit in its docstring, a
   ``name`` class attribute under which it is registered in ``clothsim.solvers.SOLVERS``, and a
   ``dynamic`` class attribute: True when it integrates velocities (mass, forces, friction), and a
   ``default_model`` class attribute: the elastic model a scene gets when it names none ("springs"
   or "continuum"). Every solver moves every elastic term the Model holds.
2. ``step(model, state_in, state_out, dt)`` reads ``state_in`` and writes every field of
   ``state_out`` (``x``, ``v``, ``t = state_in.t + dt``). It never mutates ``model`` or ``state_in``
   and allocates nothing: the work happens in compiled kernels over the Model's flat arrays.
3. Kinematic particles (``inv_mass == 0``) move by ``dt v``: a pin (``v = 0``) keeps its position exactly, and a
   handle (``clothsim.sim.handles``) reaches the place its velocity was set to bring it to.
4. After a step no particle lies deeper than a collider's thickness inside it.
5. ``run_warnings(model, frame_dt, substeps)`` states, before a run, why the run may go wrong (a time
   step above the stability limit, ignored inputs); its docstring states the solver's stability limit.
6. The solver passes ``tests/solvers/test_conformance.py``, which runs on every registered solver.
7. A ``collisions`` attribute holds a ``clothsim.sim.collision.CollisionPass``, applied at the end of
   every step: it moves the rigid bodies and resolves them, the cloth against them, and the cloth
   against itself, the same way for every solver.
8. ``min_substeps`` (class attribute): the least steps a frame ``solver.substeps = "auto"`` takes
   (``clothsim.sim.steps``); every dynamic solver also has ``stable_time_step(model) -> float`` [s]
   (inf where it has no limit), which the automatic steps respect.
9. An iterative solver (a step that sweeps or iterates to a tolerance) has ``iterations`` (None: auto),
   ``tolerance`` and ``max_iterations``, stops on ``clothsim.sim.residual.potential_residual`` (one
   definition for all), and reports through ``convergence(model)`` (a ``ConvergenceTally``'s ``take``).
10. A solver that keeps work between steps (implicit_euler's factors) drops it in ``begin_frame()``, which
    ``simulate`` calls at each frame's start: a run resumed at a frame then repeats the unbroken one bit for bit.
"""

from typing import ClassVar, Protocol

from clothsim.sim.model import Model
from clothsim.sim.simulate import Stepper


class Solver(Stepper, Protocol):
    name: ClassVar[str]
    dynamic: ClassVar[bool]
    default_model: ClassVar[str]
    min_substeps: ClassVar[int]

    def run_warnings(self, model: Model, frame_dt: float, substeps: int) -> list[str]:
        """Return one message per reason a run of ``substeps`` steps per ``frame_dt`` [s] may be unstable."""
        ...
