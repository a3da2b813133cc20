"""The composition root: scene -> model and solver -> frames -> files."""

import contextlib
import dataclasses
import math
import os
import platform
import signal
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numba
import numpy as np
import scipy

from clothsim import __version__
from clothsim.core.errors import Interrupted, SceneError, SimulationError
from clothsim.core.linalg import quaternion_from_matrix
from clothsim.geometry.mesh import TriangleMesh, lumped_vertex_area
from clothsim.geometry.pins import select_pinned
from clothsim.geometry.stencil import NO_SPRINGS, SpringClass, Springs, grid_springs
from clothsim.geometry.topology import mesh_edges
from clothsim.io.atomic import write_json
from clothsim.io.checkpoint import read_checkpoint, scene_digest, write_checkpoint
from clothsim.io.images import write_gif, write_mp4, write_png
from clothsim.io.scene import scene_to_toml
from clothsim.io.scene_objects import (
    bodies_from_scene,
    cloth_from_scene,
    colliders_from_scene,
    forces_from_scene,
    material_from_scene,
)
from clothsim.io.schema import Scene
from clothsim.io.trajectory import read_trajectory, write_trajectory
from clothsim.io.writers import WRITERS, missing_library
from clothsim.render.preview import missing_for_previews, render_frames
from clothsim.sim.contacts import count_touching
from clothsim.sim.diagnostics import diagnose, largest_edge_strain
from clothsim.sim.material import Material, spring_stiffness
from clothsim.sim.model import Model, build_model
from clothsim.sim.recording import Animation, Trajectory, shapes_of
from clothsim.sim.simulate import simulate
from clothsim.sim.state import State, initial_state
from clothsim.sim.steps import StepPlan
from clothsim.sim.textile import measure_cantilever, measure_drape
from clothsim.solvers import Solver, make_solver


@dataclass(frozen=True)
class Simulation:
    """What a scene resolves to before anything runs."""

    model: Model
    state: State
    solver: Solver
    frame_dt: float
    substeps: StepPlan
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
    resumed_from: int = 0


def build_simulation(scene: Scene) -> Simulation:
    """Resolve a validated scene into a Model, its initial State and a Solver.

    Raises:
        SceneError: The scene is valid key by key but inconsistent (e.g. a pin selector out of range).
    """
    mesh, corner_uv = cloth_from_scene(scene)
    material = material_from_scene(scene)
    solver = make_solver(scene.solver.name, **_solver_parameters(scene))
    continuum = (scene.cloth.model or solver.default_model) == "continuum"
    if not continuum and mesh.grid_resolution is None:
        raise SceneError('cloth.model: the springs model needs a grid cloth; use cloth.model = "continuum"')
    if continuum and solver.name == "relaxation":
        raise SceneError('cloth.model: the relaxation solver moves springs only; use cloth.model = "springs"')
    if scene.bodies and not solver.dynamic:
        raise SceneError(f"bodies: the {solver.name} solver has no dynamics to move rigid bodies; use another solver")
    springs, stiffness = _spring_network(scene, mesh, material) if not continuum else (NO_SPRINGS, 0.0)
    try:
        pinned = select_pinned(scene.cloth.pin, mesh.grid_resolution, mesh.vertex_count, x_rest=mesh.x)
    except ValueError as error:
        raise SceneError(f"cloth.pin: {error}") from None
    colliders = colliders_from_scene(scene)
    try:
        model = build_model(
            mesh,
            springs,
            stiffness=stiffness,
            mass=material.density * lumped_vertex_area(mesh.x, mesh.triangles),
            pinned=pinned,
            gravity=scene.gravity,
            damping=material.damping,
            colliders=colliders,
            forces=forces_from_scene(scene),
            material=material,
            continuum=continuum,
            corner_uv=corner_uv,
            self_collision=scene.cloth.self_collision,
            thickness=scene.cloth.thickness,
            self_friction=scene.cloth.self_friction,
            bodies=bodies_from_scene(scene),
        )
    except ValueError as error:
        raise SceneError(f"{scene.name}: {error}") from None
    frame_dt = 1.0 / scene.output.fps
    substeps = None if scene.solver.substeps == "auto" else scene.solver.substeps
    stable = solver.stable_time_step(model) if substeps is None and solver.dynamic else math.inf
    return Simulation(
        model=model,
        state=initial_state(model),
        solver=solver,
        frame_dt=frame_dt,
        substeps=StepPlan(model, frame_dt, substeps, stable_time_step=stable,
                          min_substeps=solver.min_substeps, dynamic=solver.dynamic),  # fmt: skip
        frame_count=scene.output.frames,
    )


def _solver_parameters(scene: Scene) -> dict:
    """Return the solver keys as the solver classes take them: ``auto`` iterations as None, unset caps left out."""
    parameters = scene.solver.model_dump(exclude={"name", "substeps"})
    if parameters["iterations"] == "auto":
        parameters["iterations"] = None
    if parameters["max_iterations"] is None:
        del parameters["max_iterations"]
    return parameters


def _self_collision_warnings(model: Model) -> list[str]:
    """Warn when the cloth is fine for its thickness: self-collision then lists many of its own neighbours."""
    if not model.self_collision or model.mean_edge_length >= 2.0 * model.thickness:
        return []
    return [
        f"cloth.thickness = {model.thickness * 1e3:.3g} mm is more than half the mean edge length "
        f"({model.mean_edge_length * 1e3:.3g} mm): self-collision will be slow and may hold fast motion back; "
        "lower cloth.thickness or set cloth.self_collision = false for a cloth that never meets itself"
    ]


def _spring_network(scene: Scene, mesh: TriangleMesh, material: Material) -> tuple[Springs, np.ndarray]:
    """Return the grid's springs and their constants [N/m]: ``[material.springs]``, or derived from the SI material."""
    nx, ny = mesh.grid_resolution
    springs = grid_springs((nx, ny), mesh.x, scene.cloth.neighbourhood)
    constants = scene.material.springs
    if constants is not None:
        by_class = np.zeros(len(SpringClass))
        by_class[SpringClass.STRUCTURAL] = constants.structural
        by_class[SpringClass.SHEAR] = constants.shear
        by_class[SpringClass.BEND] = constants.bend
        return springs, by_class[springs.spring_class]
    p, q = springs.pairs[:, 0], springs.pairs[:, 1]
    offsets = np.stack([q % nx - p % nx, q // nx - p // nx], axis=1)
    spacing = (scene.cloth.size[0] / (nx - 1), scene.cloth.size[1] / (ny - 1))
    return springs, spring_stiffness(material, offsets, springs.spring_class, spacing)


def run_scene(
    scene: Scene,
    out_dir: str | Path,
    *,
    progress: bool = False,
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
    formats, skipped = _writable_formats(scene.output.formats)
    check_memory(scene, force=force)
    sim = build_simulation(scene)
    model, solver = sim.model, sim.solver
    warnings = solver.run_warnings(model, sim.frame_dt, sim.substeps.last) + _self_collision_warnings(model) + skipped
    for warning in warnings:
        log(f"warning: {warning}")
    recording = _Recording(sim, scene)
    metrics = _FrameMetrics(model, solver, sim.substeps)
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
    with _stop_signals() as stop:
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
                           [b.type for b in scene.bodies])  # fmt: skip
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
    report = _report(scene, sim, result, status, compile_seconds, failure)
    report["per_frame"] = metrics.report(first)
    report["collision_share"] = metrics.collision_share()
    report.update(metrics.step_sizes(sim.frame_dt))
    report["measurements"] = _measurements(scene, model, recording.state.x) if status == "completed" else []
    write_json(out / "run.json", report)
    if failure is not None:
        raise failure
    return result


def _writable_formats(formats: list[str]) -> tuple[list[str], list[str]]:
    """The formats to write, and a warning for previews that cannot be drawn here (they are skipped).

    Raises:
        SceneError: An export format's library is missing; raised before anything is simulated.
    """
    for name in formats:
        problem = missing_library(name)
        if problem is not None:
            raise SceneError(f"output.formats: {name!r} cannot be written: {problem} (or leave {name!r} out)")
    previews = [name for name in formats if name in PREVIEW_FORMATS]
    problem = missing_for_previews(previews) if previews else None
    if problem is None:
        return list(formats), []
    kept = [name for name in formats if name not in previews]
    return kept, [f"no preview ({', '.join(previews)}): {problem}"]


CHECKPOINT = "checkpoint.npz"
PREVIEW_FORMATS = ("png", "mp4", "gif")


def write_previews(
    out_dir: str | Path,
    animation: Animation,
    formats: list[str],
    *,
    size: tuple[int, int] = (960, 540),
    frames: list[int] | None = None,
    azimuth: float = -55.0,
    elevation: float = 22.0,
) -> list[Path]:
    """Write ``preview.png`` (the last frame, or ``preview_KKKK.png`` for each of ``frames``),
    ``preview.mp4`` and ``preview.gif`` (every frame), as ``formats`` asks."""
    out = Path(out_dir)
    wanted = [name for name in PREVIEW_FORMATS if name in formats]
    if not wanted:
        return []
    count = animation.trajectory.frame_count
    video = "mp4" in wanted or "gif" in wanted
    stills = frames if frames is not None else [count]
    drawn = list(range(count + 1)) if video else stills
    images = dict(zip(drawn, render_frames(animation, drawn, size=size, azimuth=azimuth, elevation=elevation)))
    written = []
    if "png" in wanted:
        for frame in stills:
            name = "preview.png" if frames is None else f"preview_{frame:04d}.png"
            written.append(write_png(out / name, images[frame]))
    sequence = [images[frame] for frame in range(count + 1)] if video else []
    if "mp4" in wanted:
        written.append(write_mp4(out / "preview.mp4", sequence, animation.fps))
    if "gif" in wanted:
        written.append(write_gif(out / "preview.gif", sequence, animation.fps))
    return written


def write_pathtraced(
    out_dir: str | Path,
    animation: Animation,
    frames: list[int] | None,
    *,
    size: tuple[int, int] = (960, 540),
    azimuth: float = -55.0,
    elevation: float = 22.0,
    samples: int = 128,
) -> list[Path]:
    """Write path-traced ``preview_high.png`` (the last frame) or ``preview_high_KKKK.png`` per frame."""
    from clothsim.render.pathtrace import render_pathtraced

    written = []
    for frame in frames if frames is not None else [animation.trajectory.frame_count]:
        image = render_pathtraced(animation, frame, size=size, azimuth=azimuth, elevation=elevation, samples=samples)
        name = "preview_high.png" if frames is None else f"preview_high_{frame:04d}.png"
        written.append(write_png(Path(out_dir) / name, image))
    return written


class _FrameMetrics:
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


def _measurements(scene: Scene, model: Model, x: np.ndarray) -> list[dict]:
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


class _Recording:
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


SPRINGS_PER_PARTICLE = {4: 2, 8: 4, 24: 12}


def check_memory(scene: Scene, *, force: bool = False) -> None:
    """Refuse, before anything is allocated, a run that would not fit in the free memory (unless forced).

    The estimate counts the recorded frames (float32 positions, and their copy while writing), the
    model (particle and spring arrays, both CSR directions) and the solver's two state buffers.
    """
    cloth = scene.cloth
    if cloth.mesh is not None:
        return  # a mesh file's cloth is as large as the file, which has been read by then anyway
    if cloth.shape == "disc":
        particles = 1 + 3 * cloth.disc_rings * (cloth.disc_rings + 1)
    else:
        particles = cloth.grid_resolution[0] * cloth.grid_resolution[1]
    frames = scene.output.frames + 1
    springs = particles * SPRINGS_PER_PARTICLE[cloth.neighbourhood]  # or, for a continuum, its elements
    needed = (
        frames * particles * 3 * 4 * 2
        + frames * len(scene.colliders) * 7 * 8
        + particles * (3 * 8 * 10 + 2 * 8 + 2 * 4 * 3)
        + springs * (8 * 3 + 4 * 2 + 4 * 4)
    )
    available = _available_memory()
    if available is not None and needed > available and not force:
        raise SceneError(
            f"this run needs about {_size(needed)} of memory ({particles} particles x {frames} frames) "
            f"but {_size(available)} are available: lower output.frames or cloth.resolution, or pass --force"
        )


def _size(count: int) -> str:
    """Return a byte count for people: '25.5 MB', '3.2 GB'."""
    return f"{count / 1e9:.3g} GB" if count >= 1e9 else f"{count / 1e6:.3g} MB"


def _available_memory() -> int | None:
    """Return the memory available to a new allocation [bytes], or None where unknown."""
    try:
        with open("/proc/meminfo") as info:
            for line in info:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return None


class _StopRequest:
    signal_number: int | None = None


@contextlib.contextmanager
def _stop_signals():
    """While running, turn the first SIGINT or SIGTERM into a request to stop after the current frame.

    A second signal acts as usual (KeyboardInterrupt, or termination).
    """
    request = _StopRequest()
    if threading.current_thread() is not threading.main_thread():
        yield request
        return
    previous = {number: signal.getsignal(number) for number in (signal.SIGINT, signal.SIGTERM)}

    def handle(number, _frame):
        request.signal_number = number
        signal.signal(number, previous[number])

    for number in previous:
        signal.signal(number, handle)
    try:
        yield request
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)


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


def _report(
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
