"""The composition root: scene -> model and solver -> frames -> files."""

import json
import os
import platform
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numba
import numpy as np
import scipy

from clothsim import __version__
from clothsim.core.errors import SceneError, SimulationError
from clothsim.core.linalg import quaternion_from_matrix
from clothsim.geometry.grid import build_grid
from clothsim.geometry.mesh import lumped_vertex_area
from clothsim.geometry.pins import select_pinned
from clothsim.geometry.stencil import SpringClass, grid_springs
from clothsim.io.atomic import atomic_write
from clothsim.io.scene import scene_to_toml
from clothsim.io.scene_objects import colliders_from_scene, forces_from_scene
from clothsim.io.schema import Scene
from clothsim.io.trajectory import Trajectory, write_trajectory
from clothsim.io.writers import WRITERS
from clothsim.sim.model import Model, build_model
from clothsim.sim.simulate import simulate
from clothsim.sim.state import State, initial_state
from clothsim.solvers import Solver, make_solver

RUNAWAY_SPEED = 1000.0
"""A particle faster than this [m/s] means the run has diverged: no cloth moves that fast."""


@dataclass(frozen=True)
class Simulation:
    """What a scene resolves to before anything runs."""

    model: Model
    state: State
    solver: Solver
    frame_dt: float
    substeps: int
    frame_count: int


@dataclass(frozen=True)
class RunResult:
    """What a finished run wrote and measured."""

    out_dir: Path
    frames: int
    steps: int
    wall_seconds: float
    steps_per_second: float
    warnings: list[str] = field(default_factory=list)


def build_simulation(scene: Scene) -> Simulation:
    """Resolve a validated scene into a Model, its initial State and a Solver.

    Raises:
        SceneError: The scene is valid key by key but inconsistent (e.g. a pin selector out of range).
    """
    cloth, material = scene.cloth, scene.material
    mesh = build_grid(cloth.resolution, cloth.size, center=cloth.center, rotation=cloth.rotation)
    springs = grid_springs(cloth.resolution, mesh.x, cloth.neighbourhood)
    by_class = np.zeros(len(SpringClass))
    by_class[SpringClass.STRUCTURAL] = material.springs.structural
    by_class[SpringClass.SHEAR] = material.springs.shear
    by_class[SpringClass.BEND] = material.springs.bend
    try:
        pinned = select_pinned(cloth.pin, mesh.grid_resolution, mesh.vertex_count)
    except ValueError as error:
        raise SceneError(f"cloth.pin: {error}") from None
    colliders = colliders_from_scene(scene)
    try:
        model = build_model(
            mesh,
            springs,
            stiffness=by_class[springs.spring_class],
            mass=material.density * lumped_vertex_area(mesh.x, mesh.triangles),
            pinned=pinned,
            gravity=scene.gravity,
            damping=material.damping,
            colliders=colliders,
            forces=forces_from_scene(scene),
        )
    except ValueError as error:
        raise SceneError(f"{scene.name}: {error}") from None
    solver = make_solver(scene.solver.name, **scene.solver.model_dump(exclude={"name", "substeps"}))
    return Simulation(
        model=model,
        state=initial_state(model),
        solver=solver,
        frame_dt=1.0 / scene.output.fps,
        substeps=scene.solver.substeps,
        frame_count=scene.output.frames,
    )


def run_scene(
    scene: Scene,
    out_dir: str | Path,
    *,
    progress: bool = False,
    log: Callable[[str], None] = lambda message: None,
) -> RunResult:
    """Simulate ``scene`` and write trajectory.npz, run.json and ``output.formats`` into ``out_dir``.

    If the run diverges or is interrupted, every frame completed so far is written before the error
    propagates.

    Raises:
        SceneError: The scene cannot be built.
        SimulationError: The run diverged; the message names the frame, the particle and a remedy.
    """
    out = Path(out_dir)
    sim = build_simulation(scene)
    model, solver = sim.model, sim.solver
    warnings = solver.run_warnings(model, sim.frame_dt, sim.substeps)
    for warning in warnings:
        log(f"warning: {warning}")

    compile_seconds = _warm_up(sim)
    x = np.empty((sim.frame_count + 1, model.particle_count, 3), dtype=np.float32)
    t = np.zeros(sim.frame_count + 1)
    poses = np.empty((sim.frame_count + 1, *sim.state.collider_pose.shape))
    x[0], poses[0] = sim.state.x, sim.state.collider_pose
    done = 0
    status = "completed"
    failure: BaseException | None = None
    bar = _progress_bar(sim, enabled=progress)
    start = time.perf_counter()
    try:
        for frame, state in enumerate(simulate(model, sim.state, solver, frame_dt=sim.frame_dt,
                                               substeps=sim.substeps, frame_count=sim.frame_count), 1):  # fmt: skip
            problem = _divergence(state, frame, warnings)
            if problem:
                status, failure = "diverged", SimulationError(problem)
                break
            x[frame], t[frame], poses[frame], done = state.x, state.t, state.collider_pose, frame
            if bar is not None:
                elapsed = time.perf_counter() - start
                bar.set_postfix_str(f"{frame * sim.substeps / elapsed:,.0f} steps/s", refresh=False)
                bar.update(1)
    except KeyboardInterrupt as interrupt:
        status, failure = "interrupted", interrupt
    finally:
        if bar is not None:
            bar.close()
    wall = time.perf_counter() - start

    centers, quaternions = _collider_motion(poses[: done + 1])
    trajectory = Trajectory(
        x=x[: done + 1], t=t[: done + 1], triangles=model.triangles, x_rest=model.x_rest,
        uv=model.uv, scene=scene_to_toml(scene), colliders_x=centers, colliders_q=quaternions,
    )  # fmt: skip
    write_trajectory(out / "trajectory.npz", trajectory)
    for name in scene.output.formats:
        if name in WRITERS:
            WRITERS[name](out, trajectory)
    steps = done * sim.substeps
    result = RunResult(
        out_dir=out, frames=done, steps=steps, wall_seconds=wall,
        steps_per_second=steps / wall if wall > 0 else 0.0, warnings=warnings,
    )  # fmt: skip
    _write_report(out / "run.json", scene, sim, result, status, compile_seconds, failure)
    if failure is not None:
        raise failure
    return result


def _collider_motion(poses: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Split pose rows (frames, C, POSE_WIDTH) into centres (frames, C, 3) and quaternions (frames, C, 4)."""
    frames, count = poses.shape[:2]
    quaternions = np.array(
        [quaternion_from_matrix(row[3:12].reshape(3, 3)) for row in poses.reshape(-1, poses.shape[2])]
    )
    return poses[:, :, :3].copy(), quaternions.reshape(frames, count, 4)


def _warm_up(sim: Simulation) -> float:
    """Run one step on scratch buffers so that compiling (or loading) the kernels is timed apart."""
    start = time.perf_counter()
    scratch = sim.state.copy()
    sim.solver.step(sim.model, sim.state, scratch, sim.frame_dt / sim.substeps)
    return time.perf_counter() - start


def _divergence(state: State, frame: int, warnings: list[str]) -> str | None:
    """Return a diagnosis if the state is not finite or runs away, else None."""
    speed = np.sqrt(np.einsum("ij,ij->i", state.v, state.v))
    finite = np.isfinite(state.x).all(axis=1) & np.isfinite(speed)
    if finite.all() and speed.max(initial=0.0) <= RUNAWAY_SPEED:
        return None
    if not finite.all():
        worst = int(np.flatnonzero(~finite)[0])
        what = "a non-finite position or velocity"
    else:
        worst = int(np.argmax(speed))
        what = f"speed {speed[worst]:.3g} m/s (> {RUNAWAY_SPEED:g} m/s)"
    remedy = warnings[0] if warnings else "increase solver.substeps or soften the springs"
    return f"simulation diverged at frame {frame} (t = {state.t:.4g} s): particle {worst} has {what}; {remedy}"


def _progress_bar(sim: Simulation, *, enabled: bool):
    if not enabled:
        return None
    from tqdm import tqdm

    return tqdm(total=sim.frame_count, unit="frame", desc="simulating", dynamic_ncols=True, leave=True)


def _write_report(
    path: Path,
    scene: Scene,
    sim: Simulation,
    result: RunResult,
    status: str,
    compile_seconds: float,
    failure: BaseException | None,
) -> None:
    model = sim.model
    report = {
        "version": __version__,
        "scene": scene.name,
        "status": status,
        "error": str(failure) if isinstance(failure, SimulationError) else None,
        "solver": sim.solver.name,
        "particle_count": model.particle_count,
        "spring_count": model.spring_count,
        "triangle_count": model.triangle_count,
        "collider_count": len(model.colliders),
        "frames": result.frames,
        "frames_requested": sim.frame_count,
        "substeps": sim.substeps,
        "steps": result.steps,
        "dt": sim.frame_dt / sim.substeps,
        "wall_seconds": result.wall_seconds,
        "compile_seconds": compile_seconds,
        "steps_per_second": result.steps_per_second,
        "simulated_seconds_per_wall_second": result.frames * sim.frame_dt / result.wall_seconds
        if result.wall_seconds > 0
        else 0.0,
        "warnings": result.warnings,
        "formats": ["npz", *[name for name in scene.output.formats if name in WRITERS]],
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
    with atomic_write(path) as stream:
        json.dump(report, stream, indent=2)
        stream.write("\n")
