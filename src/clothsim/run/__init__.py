"""The composition root: scene -> Simulation -> frames -> files. ``run_scene`` is the one entry point.

    simulation.py   scene -> Simulation (the Model, its initial State, the Solver and the step plan)
    recording.py    the frames so far; trajectory.npz and checkpoint.npz; resume
    metrics.py      what each frame ends with, and the textile-lab readings
    outputs.py      export formats and previews; a finished run read back
    guards.py       the memory check, and signals turned into a stop after the frame
    report.py       run.json
"""

import signal
import time
from collections.abc import Callable
from pathlib import Path

from clothsim.core.errors import Interrupted, SimulationError
from clothsim.io.atomic import write_json
from clothsim.io.schema import Scene
from clothsim.io.writers import WRITERS
from clothsim.run.guards import check_memory, stop_signals
from clothsim.run.metrics import FrameMetrics, measurements
from clothsim.run.outputs import PREVIEW_FORMATS, load_animation, writable_formats, write_pathtraced, write_previews
from clothsim.run.recording import CHECKPOINT, Recording
from clothsim.run.report import RunResult, run_report
from clothsim.run.simulation import Simulation, build_simulation, self_collision_warnings
from clothsim.sim.diagnostics import diagnose
from clothsim.sim.recording import Animation, shapes_of
from clothsim.sim.simulate import simulate

__all__ = [
    "CHECKPOINT", "PREVIEW_FORMATS", "RunResult", "Simulation", "build_simulation", "check_memory", "load_animation",
    "run_scene", "write_pathtraced", "write_previews",
]  # fmt: skip


def run_scene(
    scene: Scene,
    out_dir: str | Path,
    *,
    progress: bool = False,
    on_frame: Callable[[int, int], None] | None = None,
    log: Callable[[str], None] = lambda message: None,
    checkpoint_every: int = 0,
    resume: bool = False,
    force: bool = False,
) -> RunResult:
    """Simulate ``scene`` and write trajectory.npz, run.json and ``output.formats`` into ``out_dir``.

    Every frame is checked for divergence. If the run diverges or a signal (SIGINT, SIGTERM) stops it,
    every frame completed so far is written before the error propagates. checkpoint.npz, written with
    every trajectory.npz, holds the state after its last frame.

    Args:
        scene: The validated scene.
        out_dir: Output folder.
        progress: Show a progress bar on stderr.
        on_frame: Called with (frames done, frames in all) after every frame.
        log: Receives warnings, one line each.
        checkpoint_every: Also write trajectory.npz and checkpoint.npz every this many frames (0: never).
        resume: Continue from ``out_dir/checkpoint.npz``; the result is bit-identical to an
            uninterrupted run. ``output.frames`` may be raised to extend a finished part.
        force: Run even if the estimated memory exceeds what is available.

    Raises:
        SceneError: The scene cannot be built, does not fit in memory, or does not match the checkpoint.
        SimulationError: The run diverged; the message names the frame, the particle and a remedy.
        Interrupted: A signal stopped the run.
    """
    out = Path(out_dir)
    formats, skipped = writable_formats(scene.output.formats)
    check_memory(scene, force=force)
    sim = build_simulation(scene)
    model, solver = sim.model, sim.solver
    warnings = solver.run_warnings(model, sim.frame_dt, sim.substeps.last) + self_collision_warnings(model) + skipped
    for warning in warnings:
        log(f"warning: {warning}")
    recording = Recording(sim, scene)
    metrics = FrameMetrics(model, solver, sim.substeps)
    if resume:
        recording.resume(out)
    compile_seconds = _warm_up(sim)
    metrics.start()

    status, failure = "completed", None
    bar = _progress_bar(sim, recording.frame, enabled=progress)
    start = time.perf_counter()
    first = recording.frame
    frames = simulate(model, recording.state, solver, frame_dt=sim.frame_dt, substeps=sim.substeps,
                      frame_count=sim.frame_count - first, first_frame=first)  # fmt: skip
    with stop_signals() as stop:
        try:
            for state in frames:
                frame = recording.frame + 1
                problem = diagnose(model, state) or solver.collisions.runaway()
                if problem:
                    remedy = warnings[0] if warnings else "increase solver.substeps or soften the springs"
                    message = f"simulation diverged at frame {frame} (t = {state.t:.4g} s): {problem}; {remedy}"
                    status, failure = "diverged", SimulationError(message)
                    break
                recording.add(state)
                metrics.add(state)
                if bar is not None:
                    rate = metrics.steps() / (time.perf_counter() - start)
                    bar.set_postfix_str(f"{rate:,.0f} steps/s", refresh=False)
                    bar.update(1)
                if on_frame is not None:
                    on_frame(frame, sim.frame_count)
                if checkpoint_every and frame % checkpoint_every == 0 and frame < sim.frame_count:
                    recording.save(out)
                if stop.signal_number is not None:
                    message = f"interrupted after frame {frame}; continue with --resume"
                    status, failure = "interrupted", Interrupted(message, stop.signal_number)
                    break
        except KeyboardInterrupt:  # a second Ctrl-C, or no handler outside the main thread
            message = f"interrupted after frame {recording.frame}; continue with --resume"
            status, failure = "interrupted", Interrupted(message, signal.SIGINT)
        finally:
            if bar is not None:
                bar.close()
    wall = time.perf_counter() - start
    capped = metrics.capped_warning(first, scene.solver.tolerance)
    if capped is not None:
        warnings.append(capped)
        log(f"warning: {capped}")

    trajectory = recording.save(out)
    if status == "completed":
        shapes = shapes_of(model.colliders, [c.type for c in scene.colliders], model.bodies,
                           [b.type for b in scene.bodies], times=trajectory.t)  # fmt: skip
        animation = Animation(name=scene.name, trajectory=trajectory, fps=scene.output.fps, colliders=shapes)
        for name in formats:
            if name in WRITERS:
                WRITERS[name](out, animation)
        write_previews(out, animation, formats, size=scene.output.resolution)
    steps = metrics.steps()
    result = RunResult(
        out_dir=out, frames=recording.frame, steps=steps, wall_seconds=wall,
        steps_per_second=steps / wall if wall > 0 else 0.0, warnings=warnings, resumed_from=first,
    )  # fmt: skip
    report = run_report(scene, sim, result, status, compile_seconds, failure)
    report["per_frame"] = metrics.report(first)
    report["collision_share"] = metrics.collision_share()
    report.update(metrics.step_sizes(sim.frame_dt))
    report["measurements"] = measurements(scene, model, recording.state.x) if status == "completed" else []
    write_json(out / "run.json", report)
    if failure is not None:
        raise failure
    return result


def _warm_up(sim: Simulation) -> float:
    """Run one step on scratch buffers so that compiling (or loading) the kernels is timed apart."""
    start = time.perf_counter()
    scratch = sim.state.copy()
    sim.solver.step(sim.model, sim.state, scratch, sim.frame_dt / sim.substeps.last)
    return time.perf_counter() - start


def _progress_bar(sim: Simulation, done: int, *, enabled: bool):
    if not enabled:
        return None
    from tqdm import tqdm

    return tqdm(total=sim.frame_count, initial=done, unit="frame", desc="simulating", dynamic_ncols=True)
