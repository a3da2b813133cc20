"""A sweep's plan, pure: SWEEP.toml read and checked, and the runs it names, each a list of scene overrides.

SWEEP.toml::

    scene = "cantilever"                  # a built-in name, or a path relative to SWEEP.toml
    mode = "grid"                         # grid (every combination), zip (the k-th values together), random
    samples = 16                          # random only: a Latin hypercube of this many runs
    seed = 0                              # random only
    [set]                                 # fixed overrides for every run
    "output.frames" = 60
    [[axes]]
    key = "material.bend"                 # any --set key
    values = [1e-6, 2e-6]                 # or start, stop, num (grid, zip) and log = true
"""

import tomllib
from dataclasses import dataclass
from itertools import product
from pathlib import Path
from typing import Any

import numpy as np
import tomli_w

from clothsim.core.errors import SceneError
from clothsim.io.scene import load_scene
from clothsim.io.schema import Scene

MODES = ("grid", "zip", "random")
_TOP_KEYS = {"scene", "mode", "samples", "seed", "set", "axes"}
_AXIS_KEYS = {"key", "values", "start", "stop", "num", "log"}


@dataclass(frozen=True)
class Axis:
    """One swept key and the values it takes (for a random sweep, its bounds)."""

    key: str
    values: tuple[Any, ...]
    start: float | None = None
    stop: float | None = None
    log: bool = False


@dataclass(frozen=True)
class PlannedRun:
    """One run of a sweep: its id (its folder's name) and the values of the axes, in axis order."""

    id: str
    values: tuple[Any, ...]


@dataclass(frozen=True)
class SweepPlan:
    """What SWEEP.toml asks for: the scene, the fixed overrides, the axes and every run."""

    scene: str
    fixed: tuple[str, ...]
    axes: tuple[Axis, ...]
    runs: tuple[PlannedRun, ...]
    label: str

    def overrides(self, run: PlannedRun) -> list[str]:
        """The ``--set`` strings that make ``run``'s scene: the fixed ones, then its axis values."""
        return [*self.fixed, *(override(axis.key, value) for axis, value in zip(self.axes, run.values))]

    def scene_of(self, run: PlannedRun) -> Scene:
        """``run``'s validated scene.

        Raises:
            SceneError: A value does not fit its key; the message names the axis.
        """
        try:
            return load_scene(self.scene, self.overrides(run))
        except SceneError as error:
            values = ", ".join(f"{axis.key} = {_toml(value)}" for axis, value in zip(self.axes, run.values))
            raise SceneError(f"{self.label}: run {run.id} ({values}): {error}") from None


def override(key: str, value: Any) -> str:
    """``key=value`` with the value written as TOML, as ``--set`` reads it."""
    return f"{key}={_toml(value)}"


def _toml(value: Any) -> str:
    return tomli_w.dumps({"v": value}).removeprefix("v = ").strip()


def read_plan(path: str | Path) -> SweepPlan:
    """Read and check SWEEP.toml; every run's scene is validated before anything runs.

    Raises:
        SceneError: The file, a key or a value is wrong; the message names the axis.
    """
    path = Path(path)
    return plan_from_dict(read_toml(path, "sweep"), label=str(path), folder=path.resolve().parent)


def read_toml(path: Path, what: str) -> dict:
    """A sweep's or a fit's TOML file, parsed; a missing or malformed one is a one-line SceneError."""
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise SceneError(f"{path}: no such {what} file") from None
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as error:
        raise SceneError(f"{path}: cannot read the {what}: {error}") from None


def scene_source(data: dict, label: str, folder: Path) -> str:
    """The ``scene`` key: a built-in name, or a scene file made absolute from ``folder``."""
    scene = data.get("scene")
    if not isinstance(scene, str):
        raise SceneError(f"{label}: scene: give a built-in scene name or a scene file")
    return str((folder / scene).resolve()) if (folder / scene).is_file() else scene


def plan_from_dict(data: dict, *, label: str = "sweep", folder: Path = Path(".")) -> SweepPlan:
    """The plan of a parsed SWEEP.toml (``folder``: where a relative scene path starts)."""
    unknown = sorted(set(data) - _TOP_KEYS)
    if unknown:
        raise SceneError(f"{label}: unknown key {unknown[0]!r}; a sweep has {', '.join(sorted(_TOP_KEYS))}")
    scene = scene_source(data, label, folder)
    mode = data.get("mode", "grid")
    if mode not in MODES:
        raise SceneError(f"{label}: mode: {mode!r} must be one of {', '.join(MODES)}")
    fixed = data.get("set", {})
    if not isinstance(fixed, dict):
        raise SceneError(f"{label}: set: expected a table of key = value")
    sections = data.get("axes", [])
    if not isinstance(sections, list) or not sections or not all(isinstance(a, dict) for a in sections):
        raise SceneError(f"{label}: axes: give at least one [[axes]] table with key and values")
    axes = tuple(_axis(section, f"{label}: axes[{k}]", mode) for k, section in enumerate(sections))
    keys = [axis.key for axis in axes]
    for k, key in enumerate(keys):
        if key in keys[:k] or key in fixed:
            raise SceneError(f"{label}: axes[{k}] ({key}): the key is set twice")
    plan = SweepPlan(scene=scene, fixed=tuple(override(key, value) for key, value in fixed.items()), axes=axes,
                     runs=_runs(axes, mode, data, label), label=label)  # fmt: skip
    for run in plan.runs:
        plan.scene_of(run)
    return plan


def _axis(section: dict, where: str, mode: str) -> Axis:
    unknown = sorted(set(section) - _AXIS_KEYS)
    if unknown:
        raise SceneError(f"{where}: unknown key {unknown[0]!r}; an axis has {', '.join(sorted(_AXIS_KEYS))}")
    key = section.get("key")
    if not isinstance(key, str) or not key:
        raise SceneError(f"{where}: key: give the --set key this axis sweeps, e.g. key = \"material.bend\"")
    where = f"{where} ({key})"
    log = section.get("log", False)
    if "values" in section:
        values = section["values"]
        if not isinstance(values, list) or not values:
            raise SceneError(f"{where}: values: expected a non-empty list")
        if mode == "random":
            raise SceneError(f"{where}: a random sweep samples between start and stop; give those, not values")
        return Axis(key=key, values=tuple(values))
    start, stop = section.get("start"), section.get("stop")
    if not all(isinstance(v, (int, float)) and not isinstance(v, bool) and np.isfinite(v) for v in (start, stop)):
        raise SceneError(f"{where}: give values = [...], or start and stop (numbers)")
    if log and (start <= 0 or stop <= 0):
        raise SceneError(f"{where}: log = true needs start and stop > 0")
    if mode == "random":
        return Axis(key=key, values=(), start=float(start), stop=float(stop), log=bool(log))
    num = section.get("num")
    if not isinstance(num, int) or isinstance(num, bool) or num < 1:
        raise SceneError(f"{where}: num: expected a whole number of values >= 1")
    values = np.geomspace(start, stop, num) if log else np.linspace(start, stop, num)
    return Axis(key=key, values=tuple(float(v) for v in values), start=float(start), stop=float(stop), log=bool(log))


def _runs(axes: tuple[Axis, ...], mode: str, data: dict, label: str) -> tuple[PlannedRun, ...]:
    if mode == "grid":
        points = list(product(*(axis.values for axis in axes)))
    elif mode == "zip":
        lengths = {len(axis.values) for axis in axes}
        if len(lengths) > 1:
            counts = ", ".join(f"{axis.key}: {len(axis.values)}" for axis in axes)
            raise SceneError(f"{label}: mode = \"zip\" needs axes of one length ({counts})")
        points = list(zip(*(axis.values for axis in axes)))
    else:
        points = _latin_hypercube(axes, data, label)
    width = max(4, len(str(len(points) - 1)))
    return tuple(PlannedRun(id=f"{k:0{width}d}", values=tuple(point)) for k, point in enumerate(points))


def _latin_hypercube(axes: tuple[Axis, ...], data: dict, label: str) -> list[tuple[float, ...]]:
    """``samples`` points, one in each of ``samples`` equal slices of every axis (in log space where asked)."""
    from scipy.stats import qmc

    samples, seed = data.get("samples"), data.get("seed", 0)
    if not isinstance(samples, int) or isinstance(samples, bool) or samples < 1:
        raise SceneError(f"{label}: samples: a random sweep needs a whole number of samples >= 1")
    if not isinstance(seed, int) or isinstance(seed, bool):
        raise SceneError(f"{label}: seed: expected a whole number")
    unit = qmc.LatinHypercube(d=len(axes), seed=seed).random(samples)
    columns = []
    for axis, u in zip(axes, unit.T):
        if axis.log:
            columns.append(np.exp(np.log(axis.start) + u * (np.log(axis.stop) - np.log(axis.start))))
        else:
            columns.append(axis.start + u * (axis.stop - axis.start))
    return [tuple(float(v) for v in point) for point in zip(*columns)]
