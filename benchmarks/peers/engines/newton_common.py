"""What Newton's two cloth engines share: Warp's CPU device, air drag as an external force, and a substep of
``CollisionPipeline.collide`` then the solver's step, replayed from CPU graphs."""

import numpy as np
import warp as wp

wp.config.log_level = wp.LOG_WARNING  # no start-up banner or module-load lines on stdout
import newton  # noqa: E402

from scene import DAMPING  # noqa: E402

THREADS = "1"  # Warp's CPU device runs each launch as a serial loop on the calling thread
DEVICE = "cpu"


@wp.kernel
def _air_drag(v: wp.array(dtype=wp.vec3), mass: wp.array(dtype=float), c: float, f: wp.array(dtype=wp.vec3)):
    i = wp.tid()
    f[i] = -c * mass[i] * v[i]  # overwrites the whole force buffer, so no clear_forces() is needed


class Simulation:
    """A Newton model stepped by ``solver``, two states swapped; the first step runs eagerly, then records both
    halves of the swap as CPU graphs, as Newton's examples do (2.7x faster at n = 32 than launching from Python)."""

    def __init__(self, model: newton.Model, solver, dt: float) -> None:
        self.model, self.solver, self.dt = model, solver, dt
        self.pipeline = newton.CollisionPipeline(model)
        self.contacts = self.pipeline.contacts()
        self.state, self.next = model.state(), model.state()
        self.control = model.control()
        self.graphs = None

    def _substep(self, state: newton.State, next_state: newton.State) -> None:
        wp.launch(
            _air_drag,
            self.model.particle_count,
            [state.particle_qd, self.model.particle_mass, DAMPING, state.particle_f],
            device=DEVICE,
        )
        self.pipeline.collide(state, self.contacts)
        self.solver.step(state, next_state, self.control, self.contacts, self.dt)

    def step(self) -> None:
        if self.graphs is None:  # first step: run eagerly, then record (state -> next) and (next -> state)
            self._substep(self.state, self.next)
            self.state, self.next = self.next, self.state
            self.graphs = []
            for state, next_state in ((self.state, self.next), (self.next, self.state)):
                with wp.ScopedCapture(DEVICE) as capture:  # on the CPU, capture records without running
                    self._substep(state, next_state)
                self.graphs.append(capture.graph)
            return
        wp.capture_launch(self.graphs[0])
        self.graphs.reverse()
        self.state, self.next = self.next, self.state

    def positions(self) -> np.ndarray:
        wp.synchronize_device(DEVICE)
        return self.state.particle_q.numpy().astype(np.float64)


def versions() -> dict:
    return {"newton": newton.__version__, "warp-lang": wp.__version__, "numpy": np.__version__}
