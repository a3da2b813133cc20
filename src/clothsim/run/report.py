"""run.json: what ran, how long it took, and on what."""

import os
import platform
from dataclasses import dataclass, field
from pathlib import Path

import numba
import numpy as np
import scipy

from clothsim import __version__
from clothsim.io.schema import Scene
from clothsim.run.simulation import Simulation


@dataclass(frozen=True)
class RunResult:
    """What a finished run wrote and measured."""

    out_dir: Path
    frames: int
    steps: int
    wall_seconds: float
    steps_per_second: float
    warnings: list[str] = field(default_factory=list)
    resumed_from: int = 0




def run_report(
    scene: Scene,
    sim: Simulation,
    result: RunResult,
    status: str,
    compile_seconds: float,
    failure: BaseException | None,
) -> dict:
    """Return run.json's content."""
    model = sim.model
    return {
        "version": __version__,
        "scene": scene.name,
        "status": status,
        "error": str(failure) if failure is not None else None,
        "solver": sim.solver.name,
        "particle_count": model.particle_count,
        "spring_count": model.spring_count,
        "triangle_count": model.triangle_count,
        "collider_count": len(model.colliders),
        "body_count": model.body_count,
        "self_collision": model.self_collision,
        "frames": result.frames,
        "frames_requested": sim.frame_count,
        "resumed_from_frame": result.resumed_from,
        "substeps": scene.solver.substeps,
        "steps": result.steps,
        "wall_seconds": result.wall_seconds,
        "compile_seconds": compile_seconds,
        "steps_per_second": result.steps_per_second,
        "simulated_seconds_per_wall_second": (
            (result.frames - result.resumed_from) * sim.frame_dt / result.wall_seconds
            if result.wall_seconds > 0
            else 0.0
        ),
        "warnings": result.warnings,
        "formats": ["npz", *[name for name in scene.output.formats if name != "npz"]],
        "environment": {
            "python": platform.python_version(),
            "numpy": np.__version__,
            "scipy": scipy.__version__,
            "numba": numba.__version__,
            "threads": numba.get_num_threads(),
            "cpu_count": os.cpu_count(),
            "machine": platform.machine(),
        },
    }
