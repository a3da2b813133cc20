"""``clothsim``: parse arguments, call one library function, print. Exit 0 done, 2 bad input, 3 failed."""

import argparse
import os
import signal
import sys
import warnings
from pathlib import Path

from clothsim import __version__
from clothsim.core.errors import Interrupted, SceneError, SimulationError

EXIT_OK, EXIT_BAD_INPUT, EXIT_FAILED = 0, 2, 3  # interrupted: 128 + the signal number


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line and exit code 2."""

    def error(self, message: str) -> None:
        self.exit(EXIT_BAD_INPUT, f"clothsim: error: {message} (see {self.prog} --help)\n")


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="clothsim", description="Particle-and-spring cloth simulation.")
    parser.add_argument("--version", action="version", version=f"clothsim {__version__}")
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    run = commands.add_parser("run", help="simulate a scene and write its outputs")
    run.add_argument("scene", nargs="?", default=None, help="a scene file or built-in name (default: sphere)")
    run.add_argument("--out", type=Path, default=None, help="output folder (default: out/<scene name>/)")
    run.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                     help="override a scene key, e.g. --set solver.substeps=20 (repeatable)")  # fmt: skip
    run.add_argument("--quiet", action="store_true", help="no progress bar")
    run.add_argument("--progress", choices=("bar", "lines"), default="bar",
                     help="bar: on stderr; lines: 'frame K/N' on stdout after every frame, for programs "
                     "that run clothsim (the Blender add-on)")  # fmt: skip
    run.add_argument("--checkpoint-every", type=int, default=0, metavar="N",
                     help="write trajectory.npz and checkpoint.npz every N frames")  # fmt: skip
    run.add_argument("--resume", action="store_true", help="continue the interrupted run in --out")
    run.add_argument("--force", action="store_true", help="run even if the memory estimate exceeds what is free")

    check = commands.add_parser("check", help="validate a scene without running it")
    check.add_argument("scene", nargs="?", default=None, help="a scene file or built-in name")
    check.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE")

    export = commands.add_parser("export", help="write a finished run in other formats")
    export.add_argument("run_dir", type=Path, help="the folder of a finished run (holding trajectory.npz)")
    export.add_argument("--format", dest="formats", action="append", required=True, metavar="FORMAT",
                        help="usd, usda, usdz, glb, abc, obj, pc2 or mdd (repeatable)")  # fmt: skip
    export.add_argument("--out", type=Path, default=None, help="output folder (default: the run's folder)")

    render = commands.add_parser("render", help="draw preview images or videos of a finished run")
    render.add_argument("run_dir", type=Path, help="the folder of a finished run (holding trajectory.npz)")
    render.add_argument("--frames", default=None, help="frames to draw, e.g. 0,30,60 or 0-120:10 (default: the last)")
    render.add_argument("--camera", default="-55,22", metavar="AZIMUTH,ELEVATION", help="view direction [deg]")
    render.add_argument("--format", dest="formats", action="append", default=None, metavar="FORMAT",
                        help="png, mp4 or gif (repeatable; default png)")  # fmt: skip
    render.add_argument("--size", default="960x540", metavar="WIDTHxHEIGHT", help="image size [px]")
    render.add_argument("--quality", choices=("preview", "high"), default="preview",
                        help="high: path-traced PNG stills with Mitsuba 3 (extra 'pathtrace')")  # fmt: skip
    render.add_argument("--samples", type=int, default=128, help="samples per pixel of --quality high")

    sweep = commands.add_parser("sweep", help="run a scene over a grid or sample of parameters, on Dask")
    sweep.add_argument("plan", type=Path, metavar="SWEEP.toml", help="the sweep: scene, [set], [[axes]], mode")
    sweep.add_argument("--out", type=Path, required=True, help="the sweep's folder (runs/, runs.csv, dataset.zarr)")
    sweep.add_argument("--scheduler", default=None, metavar="ADDRESS",
                       help="a Dask scheduler, e.g. tcp://10.0.0.5:8786 (default: a local cluster)")  # fmt: skip
    sweep.add_argument("--workers", type=int, default=None, help="local worker processes (default: one per core)")
    sweep.add_argument("--dry-run", action="store_true", help="print the run count and the cost; run nothing")
    sweep.add_argument("--quiet", action="store_true", help="no progress bar")

    fit = commands.add_parser("fit", help="estimate scene parameters so that a run matches a target, on Dask")
    fit.add_argument("plan", type=Path, metavar="FIT.toml", help="the fit: scene, [[parameters]], [target]")
    fit.add_argument("--out", type=Path, required=True, help="the fit's folder (fit.json, fit.png, evaluations/)")
    fit.add_argument("--scheduler", default=None, metavar="ADDRESS", help="a Dask scheduler (default: a local cluster)")
    fit.add_argument("--workers", type=int, default=None, help="local worker processes (default: one per core)")

    view = commands.add_parser("view", help="play runs in the browser, with their per-frame numbers plotted")
    view.add_argument("run_dirs", nargs="+", type=Path, metavar="RUN_DIR", help="run folders, or sweep folders")
    view.add_argument("--port", type=int, default=0, help="port to listen on (default: a free one)")
    view.add_argument("--host", default="127.0.0.1", help="address to listen on (default: 127.0.0.1, this machine)")
    view.add_argument("--no-browser", action="store_true", help="print the address without opening a browser")

    commands.add_parser("scenes", help="list the built-in scenes")
    schema = commands.add_parser("schema", help="print the JSON schema of scene files")
    schema.add_argument("--markdown", action="store_true", help="print the key reference (docs/scenes.md) instead")
    return parser


def _warning_line(message, category, filename, lineno, file=None, line=None) -> None:
    """Warnings as the run's own: one line, without the source line Python would add."""
    print(f"warning: {message}", file=sys.stderr)


def main(argv: list[str] | None = None) -> int:
    warnings.showwarning = _warning_line
    try:
        args = _parser().parse_args(argv)
    except SystemExit as done:  # --help, --version and argument errors
        return int(done.code or 0)
    try:
        if args.command == "scenes":
            return _scenes()
        if args.command == "check":
            return _check(args)
        if args.command == "schema":
            return _schema(args)
        if args.command == "export":
            return _export(args)
        if args.command == "render":
            return _render(args)
        if args.command == "view":
            return _view(args)
        if args.command == "sweep":
            return _sweep(args)
        if args.command == "fit":
            return _fit(args)
        return _run(args)
    except SceneError as error:
        print(f"clothsim: error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except SimulationError as error:
        print(f"clothsim: failed: {error}", file=sys.stderr)
        return EXIT_FAILED
    except Interrupted as error:
        print(f"clothsim: {error}", file=sys.stderr)
        return 128 + error.signal_number
    except BrokenPipeError:  # the reader went away, as `clothsim scenes | head` does: end quietly
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # so the exit flush cannot fail again
        return 128 + signal.SIGPIPE
    except OSError as error:  # an output folder that cannot be made or written
        print(f"clothsim: error: {error.filename or ''}: {error.strerror or error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:  # outside the frame loop, e.g. while writing previews: files are atomic
        print("clothsim: interrupted; every file written so far is complete", file=sys.stderr)
        return 130


def _scenes() -> int:
    from clothsim.io.scene import DEFAULT_SCENE, builtin_scenes

    scenes = builtin_scenes()
    width = max(map(len, scenes))
    for name, description in scenes.items():
        marker = " (default)" if name == DEFAULT_SCENE else ""
        print(f"{name:<{width}}  {description}{marker}")
    return EXIT_OK


def _check(args: argparse.Namespace) -> int:
    from clothsim.io.scene import load_scene
    from clothsim.run import build_simulation, check_memory

    scene = load_scene(args.scene, args.overrides)
    check_memory(scene)
    sim = build_simulation(scene)
    model = sim.model
    print(f"{scene.name}: ok ({model.particle_count} particles, {model.spring_count} springs, "
          f"{len(model.colliders)} colliders, solver {sim.solver.name})")  # fmt: skip
    for warning in sim.solver.run_warnings(model, sim.frame_dt, sim.substeps.last):
        print(f"warning: {warning}", file=sys.stderr)
    return EXIT_OK


def _export(args: argparse.Namespace) -> int:
    from clothsim.io.writers import WRITERS
    from clothsim.run import load_animation

    unknown = [name for name in args.formats if name not in WRITERS]
    if unknown:
        raise SceneError(f"--format {unknown[0]}: unknown format; choose from {', '.join(WRITERS)}")
    animation = load_animation(args.run_dir)
    for name in args.formats:
        for path in WRITERS[name](args.out or args.run_dir, animation):
            print(path)
    return EXIT_OK


def _render(args: argparse.Namespace) -> int:
    from clothsim.run import PREVIEW_FORMATS, load_animation, write_pathtraced, write_previews

    formats = args.formats or ["png"]
    unknown = [name for name in formats if name not in PREVIEW_FORMATS]
    if unknown:
        raise SceneError(f"--format {unknown[0]}: unknown format; choose from {', '.join(PREVIEW_FORMATS)}")
    size = _numbers(args.size, "x", "--size", int, 2)
    azimuth, elevation = _numbers(args.camera, ",", "--camera", float, 2)
    animation = load_animation(args.run_dir)
    frames = _frame_list(args.frames, animation.trajectory.frame_count) if args.frames else None
    if args.quality == "high":
        for path in write_pathtraced(args.run_dir, animation, frames, size=tuple(size), azimuth=azimuth,
                                     elevation=elevation, samples=args.samples):  # fmt: skip
            print(path)
        return EXIT_OK
    for path in write_previews(args.run_dir, animation, formats, size=tuple(size), frames=frames,
                               azimuth=azimuth, elevation=elevation):  # fmt: skip
        print(path)
    return EXIT_OK


def _sweep(args: argparse.Namespace) -> int:
    from clothsim.sweep.plan import read_plan
    from clothsim.sweep.runner import estimate, run_sweep

    if args.workers is not None and args.workers < 1:
        raise SceneError(f"--workers {args.workers}: expected at least 1")
    plan = read_plan(args.plan)
    workers = args.workers or os.cpu_count() or 1
    if args.dry_run:
        print(estimate(plan, workers=workers))
        return EXIT_OK
    result = run_sweep(plan, args.out, scheduler=args.scheduler, workers=args.workers, progress=not args.quiet,
                       log=lambda line: print(line, file=sys.stderr))  # fmt: skip
    counts = ", ".join(f"{count} {status}" for status, count in sorted(result.statuses.items()))
    print(f"{result.planned} runs ({result.ran} now, {result.skipped} before): {counts}; "
          f"dataset.zarr holds {result.dataset_runs} -> {args.out}")  # fmt: skip
    return EXIT_OK


def _fit(args: argparse.Namespace) -> int:
    from clothsim.sweep.fit import read_fit
    from clothsim.sweep.runner import fit_on_dask

    if args.workers is not None and args.workers < 1:
        raise SceneError(f"--workers {args.workers}: expected at least 1")
    report = fit_on_dask(read_fit(args.plan), args.out, scheduler=args.scheduler, workers=args.workers,
                         log=lambda line: print(line, file=sys.stderr))  # fmt: skip
    best = report["best"]
    values = ", ".join(f"{key} = {value:.6g}" for key, value in best["values"].items())
    print(f"best of {len(report['evaluations'])} evaluations: {values} (objective {best['objective']:.4g}) "
          f"-> {args.out / 'fit.json'}")  # fmt: skip
    return EXIT_OK


def _view(args: argparse.Namespace) -> int:
    from clothsim.view.server import serve

    if not 0 <= args.port <= 65535:
        raise SceneError(f"--port {args.port}: expected 0 (a free port) to 65535")
    serve(args.run_dirs, host=args.host, port=args.port, open_browser=not args.no_browser,
          log=lambda line: print(line, flush=True))  # fmt: skip
    return EXIT_OK


def _numbers(text: str, separator: str, flag: str, kind: type, count: int) -> list:
    try:
        values = [kind(part) for part in text.split(separator)]
    except ValueError:
        values = []
    if len(values) != count or (kind is int and min(values) < 16):
        raise SceneError(f"{flag} {text}: expected {count} numbers separated by {separator!r}")
    return values


def _frame_list(text: str, last: int) -> list[int]:
    """Parse '0,30,60' or '0-120:10' into frame numbers in 0..last."""
    frames = []
    for part in text.split(","):
        span, _, step = part.partition(":")
        first, _, end = span.partition("-")
        try:
            start, stop, stride = int(first), int(end or first), int(step or 1)
        except ValueError:
            raise SceneError(f"--frames {text}: expected numbers like 0,30,60 or 0-120:10") from None
        if not 0 <= start <= stop <= last or stride < 1:
            raise SceneError(f"--frames {text}: frames must lie in 0..{last}")
        frames.extend(range(start, stop + 1, stride))
    return frames


def _schema(args: argparse.Namespace) -> int:
    import json

    from clothsim.io.scene_reference import scene_reference
    from clothsim.io.schema import Scene

    print(scene_reference() if args.markdown else json.dumps(Scene.model_json_schema(), indent=2), end="")
    return EXIT_OK


def _run(args: argparse.Namespace) -> int:
    from clothsim.io.scene import load_scene
    from clothsim.run import run_scene

    scene = load_scene(args.scene, args.overrides)
    out = args.out if args.out is not None else Path("out") / scene.name
    if args.checkpoint_every < 0:
        raise SceneError(f"--checkpoint-every: {args.checkpoint_every} must be >= 0 frames")
    lines = args.progress == "lines" and not args.quiet
    result = run_scene(
        scene,
        out,
        progress=not args.quiet and not lines,
        on_frame=(lambda done, total: print(f"frame {done}/{total}", flush=True)) if lines else None,
        log=lambda line: print(line, file=sys.stderr),
        checkpoint_every=args.checkpoint_every,
        resume=args.resume,
        force=args.force,
    )
    resumed = f" (resumed after frame {result.resumed_from})" if result.resumed_from else ""
    print(f"{scene.name}: {result.frames} frames{resumed}, {result.steps} steps in {result.wall_seconds:.2f} s "
          f"({result.steps_per_second:,.0f} steps/s) -> {result.out_dir}")  # fmt: skip
    return EXIT_OK
