"""``clothsim``: parse arguments, call one library function, print. Exit 0 done, 2 bad input, 3 failed."""

import argparse
import sys
from pathlib import Path

from clothsim import __version__
from clothsim.core.errors import SceneError, SimulationError

EXIT_OK, EXIT_BAD_INPUT, EXIT_FAILED, EXIT_INTERRUPTED = 0, 2, 3, 130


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

    check = commands.add_parser("check", help="validate a scene without running it")
    check.add_argument("scene", nargs="?", default=None, help="a scene file or built-in name")
    check.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE")

    commands.add_parser("scenes", help="list the built-in scenes")
    return parser


def main(argv: list[str] | None = None) -> int:
    try:
        args = _parser().parse_args(argv)
    except SystemExit as done:  # --help, --version and argument errors
        return int(done.code or 0)
    try:
        if args.command == "scenes":
            return _scenes()
        if args.command == "check":
            return _check(args)
        return _run(args)
    except SceneError as error:
        print(f"clothsim: error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except SimulationError as error:
        print(f"clothsim: failed: {error}", file=sys.stderr)
        return EXIT_FAILED
    except KeyboardInterrupt:
        print("clothsim: interrupted; the frames completed so far are written", file=sys.stderr)
        return EXIT_INTERRUPTED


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
    from clothsim.run import build_simulation

    scene = load_scene(args.scene, args.overrides)
    sim = build_simulation(scene)
    model = sim.model
    print(f"{scene.name}: ok ({model.particle_count} particles, {model.spring_count} springs, "
          f"{len(model.colliders)} colliders, solver {sim.solver.name})")  # fmt: skip
    for warning in sim.solver.run_warnings(model, sim.frame_dt, sim.substeps):
        print(f"warning: {warning}", file=sys.stderr)
    return EXIT_OK


def _run(args: argparse.Namespace) -> int:
    from clothsim.io.scene import load_scene
    from clothsim.run import run_scene

    scene = load_scene(args.scene, args.overrides)
    out = args.out if args.out is not None else Path("out") / scene.name
    result = run_scene(scene, out, progress=not args.quiet, log=lambda line: print(line, file=sys.stderr))
    print(f"{scene.name}: {result.frames} frames, {result.steps} steps in {result.wall_seconds:.2f} s "
          f"({result.steps_per_second:,.0f} steps/s) -> {result.out_dir}")  # fmt: skip
    return EXIT_OK
