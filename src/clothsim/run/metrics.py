"""What each frame ends with (run.json's ``per_frame``), and the textile-lab readings of the last one."""

import dataclasses
import time

import numpy as np

from clothsim.geometry.topology import mesh_edges
from clothsim.io.schema import Scene
from clothsim.sim.contacts import count_touching
from clothsim.sim.diagnostics import largest_edge_strain
from clothsim.sim.model import Model
from clothsim.sim.state import State
from clothsim.sim.steps import StepPlan
from clothsim.sim.textile import measure_cantilever, measure_drape
from clothsim.solvers import Solver


class FrameMetrics:
    """What each frame of this run ends with: the solver's residual, the cloth's largest strain, its contacts,
    and the wall time per step, of which collision (bodies and self-collision) took ``collision_seconds``."""

    TOUCH_TOLERANCE = 1e-4  # [m]: a particle this close to its contact offset counts as touching

    def __init__(self, model: Model, solver: Solver, plan: StepPlan) -> None:
        self.model, self.solver, self.plan = model, solver, plan
        self.edges = mesh_edges(model.triangles)
        self.rest_length = np.linalg.norm(model.x_rest[self.edges[:, 1]] - model.x_rest[self.edges[:, 0]], axis=1)
        names = ("substeps", "largest_strain", "contacts", "body_contacts", "self_contacts", "self_pairs",
                 "self_rebuilds", "self_held", "step_seconds", "collision_seconds")  # fmt: skip
        self.series: dict[str, list] = {name: [] for name in names}
        if hasattr(solver, "convergence"):
            self.series.update(residual=[], sweeps=[], capped=[])
        self.last = time.perf_counter()

    def start(self) -> None:
        """Start timing the first frame, and drop the warm-up step's collision time."""
        self.solver.collisions.take_seconds()
        self.solver.collisions.take_self_counts()
        if "residual" in self.series:
            self.solver.convergence(self.model)
        self.last = time.perf_counter()

    def add(self, state: State) -> None:
        now = time.perf_counter()
        model, collisions = self.model, self.solver.collisions
        collision_seconds, steps = collisions.take_seconds()
        values = {
            "substeps": self.plan.last,
            "largest_strain": largest_edge_strain(state.x, self.edges, self.rest_length),
            "contacts": count_touching(state.x, model.collider_kind, model.collider_params, model.collider_data,
                                       state.collider_pose, model.collider_thickness, self.TOUCH_TOLERANCE),
            "body_contacts": collisions.cloth_body_contacts,
            "self_contacts": collisions.self_contacts,
            **collisions.take_self_counts(),
            "step_seconds": (now - self.last) / self.plan.last,
            "collision_seconds": collision_seconds / max(steps, 1),
        }  # fmt: skip
        if "residual" in self.series:
            values.update(self.solver.convergence(self.model))
        for name, value in values.items():
            self.series[name].append(value)
        self.last = now

    def report(self, first_frame: int) -> dict:
        """Return the series for run.json, from frame ``first_frame + 1`` on."""
        return {"first_frame": first_frame + 1, **self.series}

    def steps(self) -> int:
        """Return the steps taken so far."""
        return sum(self.series["substeps"])

    def step_sizes(self, frame_dt: float) -> dict:
        """Return run.json's summary of the steps: the least and most per frame, and the smallest dt [s]."""
        counts = self.series["substeps"] or [self.plan.last]
        return {"substeps_range": [min(counts), max(counts)], "dt": frame_dt / max(counts)}

    def capped_warning(self, first_frame: int, tolerance: float) -> str | None:
        """Return one line naming the worst frame whose steps stopped at the iteration cap, or None."""
        capped = self.series.get("capped", [])
        if not any(capped):
            return None
        residual = self.series["residual"]
        worst = max(range(len(capped)), key=lambda k: residual[k] if capped[k] else -1.0)
        frames = sum(1 for count in capped if count)
        return (
            f"{sum(capped)} steps in {frames} frames stopped at the iteration cap before reaching solver.tolerance = "
            f"{tolerance:g}; worst frame {first_frame + 1 + worst} (residual {residual[worst]:.3g}): raise "
            "solver.max_iterations or use more solver.substeps"
        )

    def collision_share(self) -> float:
        """Return the share of the step time spent in collision over the run [-]."""
        total = sum(self.series["step_seconds"])
        return sum(self.series["collision_seconds"]) / total if total > 0 else 0.0


def measurements(scene: Scene, model: Model, x: np.ndarray) -> list[dict]:
    """Return the textile-lab readings the scene asks for, of positions ``x`` [m]."""
    readings = []
    for section in scene.measurements:
        try:
            if section.type == "cantilever":
                if model.grid_resolution is None:
                    raise ValueError("the cantilever reading needs a grid strip")
                reading = measure_cantilever(x, model.x_rest, model.pinned, model.grid_resolution, model.gravity)
                values = dataclasses.asdict(reading)
                if model.material is not None:
                    values["material_bending_length"] = model.material.bending_length("warp")
            else:
                radius = scene.cloth.radius if scene.cloth.shape == "disc" else None
                if radius is None:
                    raise ValueError("the drape reading needs a disc cloth")
                center = model.x_rest.mean(axis=0)[:2]
                drape = measure_drape(x, model.triangles, support_radius=section.support_radius,
                                      specimen_radius=radius, center_xy=tuple(center))  # fmt: skip
                values = dataclasses.asdict(drape)
            readings.append({"type": section.type, **values})
        except ValueError as error:
            readings.append({"type": section.type, "error": str(error)})
    return readings
