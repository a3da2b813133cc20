"""Fitting scene parameters to a target: FIT.toml, the objective, and the search: Brent's bounded method for one
parameter (``scipy.optimize``), CMA-ES (``cma``'s ask/tell) over parallel batches for several.

FIT.toml::

    scene = "cantilever"
    evaluations = 60                      # the budget of runs (default 60)
    tolerance = 1e-5                      # stop when the best objective is this low (default 1e-5; points: 0)
    batch = 6                             # CMA-ES: runs asked for at once, in parallel (default: its own)
    seed = 1
    [set]                                 # fixed overrides
    [[parameters]]
    key = "material.bend"
    bounds = [1e-6, 1e-3]
    log = true
    [target]                              # one measurement ...
    measurement = "cantilever.bending_length"
    value = 0.0272                        # [m]
    # ... or several: [[target.measurements]] with name, value, weight
    # ... or a captured drape: points = "scan.ply" (a point cloud or mesh in the scene's frame, metres)

The objective is the weighted sum of squared relative errors of the measurements, or the symmetric mean
distance [m] between the target's points (a mesh's surface sampled every ~2 mm) and the last frame's cloth.
The search runs in the unit cube (log-scaled where asked), so every parameter moves on its own scale.
"""

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from clothsim.core.errors import SceneError
from clothsim.core.optional import require
from clothsim.io.atomic import write_json
from clothsim.io.scene import load_scene
from clothsim.sweep.plan import override, read_toml, scene_source

PENALTY = 1e6
"""The objective of a run that diverged or failed: worse than any run that finished."""
_TOP_KEYS = {"scene", "set", "parameters", "target", "evaluations", "batch", "seed", "tolerance"}


@dataclass(frozen=True)
class Parameter:
    key: str
    low: float
    high: float
    log: bool

    def value(self, unit: float) -> float:
        """The parameter at ``unit`` in [0, 1]."""
        if self.log:
            return float(np.exp(np.log(self.low) + unit * (np.log(self.high) - np.log(self.low))))
        return float(self.low + unit * (self.high - self.low))


@dataclass(frozen=True)
class FitPlan:
    scene: str
    fixed: tuple[str, ...]
    parameters: tuple[Parameter, ...]
    measurements: tuple[tuple[str, float, float], ...]  # (name, value, weight)
    points: np.ndarray | None
    evaluations: int
    tolerance: float
    batch: int | None
    seed: int
    label: str

    def overrides(self, unit: np.ndarray) -> list[str]:
        return [*self.fixed, *(override(p.key, p.value(u)) for p, u in zip(self.parameters, unit))]

    def objective(self, record: dict, x_last: np.ndarray | None, triangles: np.ndarray | None) -> float:
        """The objective of one finished evaluation (its sweep record, and its last frame's cloth)."""
        if record["status"] != "completed":
            return PENALTY
        if self.points is not None:
            return symmetric_mean_distance(self.points, x_last, triangles)
        total = 0.0
        for name, value, weight in self.measurements:
            measured = record["measurements"].get(name)
            if not isinstance(measured, (int, float)):
                return PENALTY
            total += weight * ((measured - value) / value) ** 2
        return total


def read_fit(path: str | Path) -> FitPlan:
    """Read and check FIT.toml; the scene at the bounds' corners is validated before anything runs.

    Raises:
        SceneError: A key, a bound, the target or its file is wrong.
    """
    path = Path(path)
    label = str(path)
    data = read_toml(path, "fit")
    unknown = sorted(set(data) - _TOP_KEYS)
    if unknown:
        raise SceneError(f"{label}: unknown key {unknown[0]!r}; a fit has {', '.join(sorted(_TOP_KEYS))}")
    folder = path.resolve().parent
    scene = scene_source(data, label, folder)
    sections = _tables(data.get("parameters"), f"{label}: parameters")
    parameters = tuple(_parameter(section, f"{label}: parameters[{k}]") for k, section in enumerate(sections))
    measurements, points = _target(data.get("target"), f"{label}: target", folder)
    evaluations, batch, seed = data.get("evaluations", 60), data.get("batch"), data.get("seed", 1)
    for name, value, least in (("evaluations", evaluations, 2), ("batch", batch, 2), ("seed", seed, 0)):
        if value is not None and (not isinstance(value, int) or isinstance(value, bool) or value < least):
            raise SceneError(f"{label}: {name}: expected a whole number >= {least}")
    tolerance = data.get("tolerance", 0.0 if points is not None else 1e-5)
    if not isinstance(tolerance, (int, float)) or isinstance(tolerance, bool) or not tolerance >= 0:
        raise SceneError(f"{label}: tolerance: expected a number >= 0")
    fixed = tuple(override(key, value) for key, value in data.get("set", {}).items())
    plan = FitPlan(scene=scene, fixed=fixed, parameters=parameters, measurements=measurements, points=points,
                   evaluations=evaluations, tolerance=float(tolerance), batch=batch, seed=seed,
                   label=label)  # fmt: skip
    for corner in (np.zeros(len(parameters)), np.ones(len(parameters))):
        try:
            load_scene(scene, plan.overrides(corner))
        except SceneError as error:
            raise SceneError(f"{label}: parameters at their bounds: {error}") from None
    return plan


def _tables(value, where: str) -> list[dict]:
    if not isinstance(value, list) or not value or not all(isinstance(v, dict) for v in value):
        raise SceneError(f"{where}: give at least one [[parameters]] table with key and bounds")
    return value


def _parameter(section: dict, where: str) -> Parameter:
    unknown = sorted(set(section) - {"key", "bounds", "log"})
    if unknown:
        raise SceneError(f"{where}: unknown key {unknown[0]!r}; a parameter has key, bounds and log")
    key, bounds, log = section.get("key"), section.get("bounds"), section.get("log", False)
    if not isinstance(key, str) or not key:
        raise SceneError(f"{where}: key: give the --set key to fit, e.g. key = \"material.bend\"")
    numbers = isinstance(bounds, list) and len(bounds) == 2 and all(
        isinstance(b, (int, float)) and not isinstance(b, bool) and np.isfinite(b) for b in bounds)
    if not numbers or bounds[0] >= bounds[1]:
        raise SceneError(f"{where} ({key}): bounds: expected [low, high] with low < high")
    if log and bounds[0] <= 0:
        raise SceneError(f"{where} ({key}): log = true needs bounds > 0")
    return Parameter(key=key, low=float(bounds[0]), high=float(bounds[1]), log=bool(log))


def _target(section, where: str, folder: Path):
    if not isinstance(section, dict):
        raise SceneError(f"{where}: give [target] with measurement and value, [[target.measurements]], or points")
    if "points" in section:
        return (), _read_points(folder / str(section["points"]), where)
    entries = section.get("measurements") or [section]
    measurements = []
    for k, entry in enumerate(entries):
        name, value, weight = entry.get("measurement", entry.get("name")), entry.get("value"), entry.get("weight", 1.0)
        if not isinstance(name, str) or "." not in name:
            raise SceneError(f"{where}: measurement: give it as <type>.<field>, e.g. cantilever.bending_length")
        if not isinstance(value, (int, float)) or isinstance(value, bool) or value == 0 or not np.isfinite(value):
            raise SceneError(f"{where} ({name}): value: expected a non-zero number")
        measurements.append((name, float(value), float(weight)))
    return tuple(measurements), None


def _read_points(path: Path, where: str) -> np.ndarray:
    """A point cloud or a mesh's surface (sampled) [m], (P, 3)."""
    import trimesh

    try:
        loaded = trimesh.load(str(path), process=False)
    except (OSError, ValueError) as error:
        raise SceneError(f"{where}: points: {path}: cannot read: {error}") from None
    if isinstance(loaded, trimesh.Scene):
        loaded = loaded.to_geometry() if hasattr(loaded, "to_geometry") else loaded.dump(concatenate=True)
    vertices = np.asarray(getattr(loaded, "vertices", np.zeros((0, 3))), dtype=np.float64)
    faces = np.asarray(getattr(loaded, "faces", np.zeros((0, 3))), dtype=np.int64)
    if len(vertices) == 0 or not np.isfinite(vertices).all():
        raise SceneError(f"{where}: points: {path}: no points, or points that are not finite")
    return surface_points(vertices, faces) if len(faces) else vertices


def surface_points(vertices: np.ndarray, triangles: np.ndarray, spacing: float = 0.002) -> np.ndarray:
    """Points on a triangle mesh about ``spacing`` [m] apart: its vertices and a barycentric grid per triangle."""
    a, b, c = (vertices[triangles[:, k]] for k in range(3))
    longest = np.max([np.linalg.norm(b - a, axis=1), np.linalg.norm(c - b, axis=1), np.linalg.norm(a - c, axis=1)])
    n = int(np.clip(np.ceil(longest / spacing), 1, 16))
    i, j = np.meshgrid(np.arange(n + 1), np.arange(n + 1), indexing="ij")
    inside = i + j <= n
    u, v = i[inside] / n, j[inside] / n
    points = a[:, None] + u[None, :, None] * (b - a)[:, None] + v[None, :, None] * (c - a)[:, None]
    return np.concatenate([vertices, points.reshape(-1, 3)])


def symmetric_mean_distance(target: np.ndarray, x: np.ndarray, triangles: np.ndarray) -> float:
    """The mean of (target points -> cloth surface) and (cloth vertices -> nearest target point) distances [m].

    A target point's distance to the surface is exact over the 8 triangles whose centroids are nearest to it.
    """
    import trimesh
    from scipy.spatial import cKDTree

    corners = x[triangles]
    count = min(8, len(triangles))
    nearest = cKDTree(corners.mean(axis=1)).query(target, k=count)[1].reshape(len(target), count)
    repeated = np.repeat(target, count, axis=0)
    closest = trimesh.triangles.closest_point(corners[nearest.ravel()], repeated)
    there = np.linalg.norm(closest - repeated, axis=1).reshape(-1, count).min(axis=1).mean()
    back = cKDTree(target).query(x)[0].mean()
    return float(0.5 * (there + back))


Evaluate = Callable[[list[tuple[str, list[str]]]], list[tuple[dict, np.ndarray | None, np.ndarray | None]]]
"""Runs a batch of (id, overrides) and returns, for each, its record and its last frame's cloth (x, triangles)."""


class _Scored:
    """The evaluations so far: each batch of points in the unit cube run, scored and recorded."""

    def __init__(self, plan: FitPlan, evaluate: Evaluate, log: Callable[[str], None]) -> None:
        self.plan, self.evaluate, self.log = plan, evaluate, log
        self.evaluations: list[dict] = []

    def __call__(self, units: list[np.ndarray]) -> list[float]:
        plan, first = self.plan, len(self.evaluations)
        batch = [(f"{first + k:04d}", plan.overrides(np.asarray(u))) for k, u in enumerate(units)]
        scores = []
        for (run_id, _), unit, (record, x, triangles) in zip(batch, units, self.evaluate(batch)):
            scores.append(plan.objective(record, x, triangles))
            values = {p.key: p.value(u) for p, u in zip(plan.parameters, unit)}
            self.evaluations.append({"run": run_id, "values": values, "objective": scores[-1],
                                     "status": record["status"], "measurements": record["measurements"]})  # fmt: skip
        best = self.best
        self.log(f"{len(self.evaluations)} evaluations: best objective {best['objective']:.4g} at "
                 + ", ".join(f"{k} = {v:.6g}" for k, v in best["values"].items()))
        return scores

    @property
    def best(self) -> dict:
        return min(self.evaluations, key=lambda e: e["objective"])

    @property
    def done(self) -> bool:
        return len(self.evaluations) >= self.plan.evaluations or self.best["objective"] <= self.plan.tolerance


class _Reached(Exception):
    """Ends a sequential search once the budget is spent or the tolerance met."""


def run_fit(plan: FitPlan, evaluate: Evaluate, out: Path, log: Callable[[str], None] = lambda line: None) -> dict:
    """Search ``plan``'s parameters until the budget is spent, the tolerance met or the optimiser converges;
    writes fit.json. One parameter: Brent's bounded method (``scipy.optimize.minimize_scalar``), one run at a
    time; more: CMA-ES (``cma``'s ask/tell), a batch of runs at a time, in parallel."""
    scored = _Scored(plan, evaluate, log)
    optimizer = _brent(plan, scored) if len(plan.parameters) == 1 else _cma(plan, scored)
    if scored.best["objective"] <= plan.tolerance:
        optimizer["stop"] = {"tolerance": plan.tolerance}
    report = {
        "scene": plan.scene,
        "parameters": [{"key": p.key, "bounds": [p.low, p.high], "log": p.log} for p in plan.parameters],
        "target": {"measurements": [{"name": n, "value": v, "weight": w} for n, v, w in plan.measurements]}
        if plan.points is None else {"points": len(plan.points)},
        "best": scored.best,
        "optimizer": optimizer,
        "evaluations": scored.evaluations,
    }  # fmt: skip
    write_json(out / "fit.json", report)
    return report


def _brent(plan: FitPlan, scored: _Scored) -> dict:
    import scipy
    from scipy.optimize import minimize_scalar

    def objective(unit: float) -> float:
        if scored.evaluations and scored.done:
            raise _Reached
        return scored([np.array([unit])])[0]

    stop = {"xatol": 1e-4}
    try:
        result = minimize_scalar(objective, bounds=(0.0, 1.0), method="bounded",
                                 options={"xatol": 1e-4, "maxiter": plan.evaluations})  # fmt: skip
        stop = {"converged": str(result.message)}
    except _Reached:
        stop = {"evaluations": plan.evaluations}
    return {"name": "brent (scipy.optimize.minimize_scalar, bounded)", "version": scipy.__version__, "stop": stop}


def _cma(plan: FitPlan, scored: _Scored) -> dict:
    cma = require("cma", "sweep")
    dimension = len(plan.parameters)
    options = {"bounds": [[0.0] * dimension, [1.0] * dimension], "seed": plan.seed, "verbose": -9,
               "maxfevals": plan.evaluations, "tolx": 1e-5, "tolfun": 1e-14}  # fmt: skip
    if plan.batch is not None:
        options["popsize"] = plan.batch
    strategy = cma.CMAEvolutionStrategy([0.5] * dimension, 0.3, options)
    while not strategy.stop() and not (scored.evaluations and scored.done):
        asked = strategy.ask()[: plan.evaluations - len(scored.evaluations)]
        scores = scored(asked)
        if len(asked) == strategy.popsize:  # a batch cut short by the budget ends the search untold
            strategy.tell(asked, scores)
    stop = {k: str(v) for k, v in strategy.stop().items()} or {"evaluations": plan.evaluations}
    return {"name": "cma-es", "version": cma.__version__, "popsize": strategy.popsize, "seed": plan.seed, "stop": stop}


def write_fit_figure(path: Path, report: dict, plan: FitPlan, best_x: np.ndarray | None) -> None:
    """fit.png: the objective against evaluations (and the best so far), and the best drape seen from the side
    (x-z) with the target's points over it, or its measurements against the target values."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from clothsim.io.atomic import atomic_write

    scores = np.array([e["objective"] for e in report["evaluations"]])
    figure, (history, drape) = plt.subplots(1, 2, figsize=(11, 4.2))
    history.semilogy(np.arange(1, len(scores) + 1), np.maximum(scores, 1e-300), ".", color="0.6", label="evaluation")
    history.semilogy(np.arange(1, len(scores) + 1), np.minimum.accumulate(np.maximum(scores, 1e-300)), color="C3",
                     label="best so far")  # fmt: skip
    history.set(xlabel="evaluation", ylabel="objective", title=report["optimizer"]["name"])
    history.legend()
    best = report["best"]
    if best_x is not None:
        drape.plot(best_x[:, 0], best_x[:, 2], ".", markersize=2, color="C3", label="best run, last frame")
    if plan.points is not None:
        drape.plot(plan.points[:, 0], plan.points[:, 2], ".", markersize=1, color="C0", alpha=0.5, label="target")
    else:
        measured = best["measurements"]
        lines = [f"{n}: {measured.get(n, float('nan')):.5g} (target {v:.5g})" for n, v, _ in plan.measurements]
        drape.set_title("\n".join(lines), fontsize=9)
    drape.set(xlabel="x [m]", ylabel="z [m]", aspect="equal")
    drape.legend(loc="best", fontsize=8)
    values = ", ".join(f"{k} = {v:.4g}" for k, v in best["values"].items())
    figure.suptitle(f"best: {values} (objective {best['objective']:.3g})", fontsize=10)
    figure.tight_layout()
    with atomic_write(path, "wb") as stream:
        figure.savefig(stream, format="png", dpi=110)
    plt.close(figure)
