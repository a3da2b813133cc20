"""Fitting on a real LocalCluster: CMA-ES recovers a cantilever's bending rigidity from its bending length (a
synthetic target, and denim's measured one), and the drape distance is what it says."""

import json
from pathlib import Path

import numpy as np
import pytest

from clothsim.core.errors import SceneError
from clothsim.io.fabrics import preset
from clothsim.io.scene import load_scene
from clothsim.run import run_scene
from clothsim.sweep.fit import read_fit, run_fit, surface_points, symmetric_mean_distance
from clothsim.sweep.runner import fit_on_dask

STRIP = ['"output.formats" = ["npz"]', '"cloth.resolution" = [12, 5]']


def write_fit(folder: Path, value: float, fixed: list[str], evaluations: int = 24) -> Path:
    path = folder / "fit.toml"
    path.write_text(
        f'scene = "cantilever"\nevaluations = {evaluations}\nbatch = 4\nseed = 2\n[set]\n' + "\n".join(fixed)
        + '\n[[parameters]]\nkey = "material.bend"\nbounds = [1e-6, 1e-3]\nlog = true\n'
        f'[target]\nmeasurement = "cantilever.bending_length"\nvalue = {value!r}\n'
    )  # fmt: skip
    return path


def test_fit_recovers_the_bending_rigidity_of_a_synthetic_cantilever(tmp_path):
    truth = 2.0e-5  # N m, a third of denim's
    overrides = ['output.formats=["npz"]', "cloth.resolution=[12, 5]", f"material.bend={truth}"]
    run_scene(load_scene("cantilever", overrides), tmp_path / "target")
    reading = json.loads((tmp_path / "target" / "run.json").read_text())["measurements"][0]["bending_length"]
    report = fit_on_dask(read_fit(write_fit(tmp_path, reading, STRIP)), tmp_path / "fit", workers=2)
    assert abs(report["best"]["values"]["material.bend"] / truth - 1) < 0.02
    assert report["best"]["objective"] <= 1e-5
    assert (tmp_path / "fit" / "fit.png").stat().st_size > 10_000
    assert len(report["evaluations"]) <= 24
    assert [e["run"] for e in report["evaluations"]] == [f"{k:04d}" for k in range(len(report["evaluations"]))]


def test_fit_finds_denim_from_its_measured_bending_length(tmp_path):
    denim = preset("11oz-black-denim")
    measured = denim.bending_length("warp")  # from the lab's B and areal density, as the Cusick and ASTM tests give
    fit = read_fit(write_fit(tmp_path, measured, ['"output.formats" = ["npz"]']))
    report = fit_on_dask(fit, tmp_path / "fit", workers=2)
    assert abs(report["best"]["values"]["material.bend"] / denim.bend[0] - 1) < 0.02


def test_the_drape_distance_is_zero_on_itself_and_the_gap_between_parallel_sheets():
    u, v = np.meshgrid(np.linspace(0, 0.2, 11), np.linspace(0, 0.2, 11), indexing="ij")
    x = np.column_stack([u.ravel(), v.ravel(), np.zeros(u.size)])
    cells = [(i * 11 + j, (i + 1) * 11 + j, i * 11 + j + 1) for i in range(10) for j in range(10)]
    cells += [((i + 1) * 11 + j, (i + 1) * 11 + j + 1, i * 11 + j + 1) for i in range(10) for j in range(10)]
    triangles = np.array(cells)
    scan = surface_points(x, triangles, spacing=0.001)  # a dense scan of the same sheet
    assert symmetric_mean_distance(scan, x, triangles) < 2e-4
    assert symmetric_mean_distance(scan + [0, 0, 0.01], x, triangles) == pytest.approx(0.01, rel=0.02)
    assert symmetric_mean_distance(scan[scan[:, 0] < 0.1], x, triangles) > 0.01  # half the sheet is missed


@pytest.mark.parametrize("text, fragment", [
    ('scene = "cantilever"\n[[parameters]]\nkey = "material.bend"\nbounds = [2, 1]\n[target]\nmeasurement = "a.b"\n'
     "value = 1\n", "bounds: expected [low, high]"),
    ('scene = "cantilever"\n[[parameters]]\nkey = "material.bnd"\nbounds = [1e-6, 1e-3]\n[target]\n'
     'measurement = "cantilever.bending_length"\nvalue = 0.02\n', "material.bnd"),
    ('scene = "cantilever"\n[[parameters]]\nkey = "material.bend"\nbounds = [1e-6, 1e-3]\n[target]\n'
     'measurement = "bending_length"\nvalue = 0.02\n', "<type>.<field>"),
    ('scene = "cantilever"\n[[parameters]]\nkey = "material.bend"\nbounds = [1e-6, 1e-3]\n[target]\n'
     'points = "missing.ply"\n', "missing.ply"),
])  # fmt: skip
def test_a_bad_fit_names_what_is_wrong(tmp_path, text, fragment):
    (tmp_path / "fit.toml").write_text(text)
    with pytest.raises(SceneError) as error:
        read_fit(tmp_path / "fit.toml")
    assert fragment in str(error.value)


def test_several_parameters_are_searched_by_cma_es_in_batches(tmp_path):
    """The CMA-ES branch on a target whose readings are known in closed form: each batch is one generation."""
    (tmp_path / "fit.toml").write_text(
        'scene = "sphere"\nevaluations = 400\nbatch = 8\nseed = 3\ntolerance = 1e-10\n'
        '[[parameters]]\nkey = "material.density"\nbounds = [0.1, 1.0]\n'
        '[[parameters]]\nkey = "material.damping"\nbounds = [0.01, 10.0]\nlog = true\n'
        '[target]\n[[target.measurements]]\nname = "a.mass"\nvalue = 0.42\n'
        '[[target.measurements]]\nname = "a.decay"\nvalue = 0.5\nweight = 2.0\n'
    )  # fmt: skip
    plan = read_fit(tmp_path / "fit.toml")
    batches = []

    def readings(batch):  # what a run would measure: its own density and damping
        batches.append(len(batch))
        results = []
        for _, overrides in batch:
            values = dict(item.split("=") for item in overrides)
            measured = {"a.mass": float(values["material.density"]), "a.decay": float(values["material.damping"])}
            results.append(({"status": "completed", "measurements": measured}, None, None))
        return results

    report = run_fit(plan, readings, tmp_path)
    best = report["best"]["values"]
    assert best["material.density"] == pytest.approx(0.42, rel=1e-4)
    assert best["material.damping"] == pytest.approx(0.5, rel=1e-4)
    assert set(batches[:-1]) == {8} and report["optimizer"]["name"] == "cma-es"
    assert json.loads((tmp_path / "fit.json").read_text())["best"] == report["best"]


def test_fit_finds_the_sphere_under_a_scanned_drape(tmp_path):
    """A target given as a point cloud (PLY): the drape over a sphere of 0.30 m, sampled densely; the fit finds
    the radius from the cloth's shape alone."""
    import trimesh

    fixed = ["cloth.resolution=[10, 10]", "output.frames=25", 'output.formats=["npz"]']
    run_scene(load_scene("sphere", [*fixed, "colliders[0].radius=0.30", "colliders[0].center=[0, 0, 0.3]"]),
              tmp_path / "scanned")  # fmt: skip
    with np.load(tmp_path / "scanned" / "trajectory.npz") as data:
        scan = surface_points(data["x"][-1].astype(float), data["triangles"], spacing=0.01)
    trimesh.PointCloud(scan).export(tmp_path / "scan.ply")
    (tmp_path / "fit.toml").write_text(
        'scene = "sphere"\nevaluations = 16\n[set]\n' + "\n".join(f'"{k}" = {v}' for k, v in
        (item.split("=") for item in [*fixed, "colliders[0].center=[0, 0, 0.3]"]))
        + '\n[[parameters]]\nkey = "colliders[0].radius"\nbounds = [0.2, 0.4]\n[target]\npoints = "scan.ply"\n'
    )  # fmt: skip
    report = fit_on_dask(read_fit(tmp_path / "fit.toml"), tmp_path / "fit", workers=2)
    assert report["best"]["values"]["colliders[0].radius"] == pytest.approx(0.30, abs=0.005)
    assert report["best"]["objective"] < 2e-3  # m
