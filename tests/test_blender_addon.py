"""The Blender add-on's parts that need no Blender: its fabric menu, its independence from clothsim's code, and
the job that runs `clothsim run` for it (progress, cancel, one-line errors). Blender itself: blender/tests."""

import ast
import importlib.util
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from clothsim.io.fabrics import preset_names

ADDON = Path(__file__).resolve().parent.parent / "blender" / "clothsim_blender"


def _module(name: str):
    spec = importlib.util.spec_from_file_location(f"clothsim_blender_{name}", ADDON / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_fabric_menu_lists_every_preset():
    assert sorted(_module("fabrics").PRESETS) == sorted(preset_names())


def test_the_addon_imports_nothing_from_clothsim():
    for path in ADDON.glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            names = [alias.name for alias in node.names] if isinstance(node, ast.Import) else []
            if isinstance(node, ast.ImportFrom) and node.level == 0:
                names = [node.module]
            assert not any(name.split(".")[0] == "clothsim" for name in names), f"{path.name} imports {names}"


def _scene(tmp_path: Path, frames: int) -> Path:
    scene = tmp_path / "scene.toml"
    scene.write_text(f"[cloth]\nresolution = [8, 8]\n[output]\nfps = 60\nframes = {frames}\n")
    return scene


def test_the_job_reports_progress_and_a_cancel_keeps_the_finished_frames(tmp_path):
    job_module = _module("job")
    command = job_module.clothsim_command(sys.executable, "")
    job = job_module.Job(command, _scene(tmp_path, 100_000), tmp_path / "run")
    deadline = time.monotonic() + 120
    while job.done < 3 and time.monotonic() < deadline and job.poll() is None:
        time.sleep(0.05)
    assert job.total == 100_000 and 0 < job.fraction < 1
    job.cancel()
    assert job.poll() == job_module.EXIT_INTERRUPTED
    assert "interrupted after frame" in job.message()
    x = np.load(tmp_path / "run" / "trajectory.npz")["x"]
    assert len(x) >= 4  # the initial state and every frame done before the cancel


def test_a_failed_job_gives_clothsim_s_one_line(tmp_path):
    job_module = _module("job")
    scene = _scene(tmp_path, 2)
    scene.write_text(scene.read_text() + "[material]\ndensity = -1.0\n")
    job = job_module.Job(job_module.clothsim_command(sys.executable, ""), scene, tmp_path / "run")
    assert job.wait() == 2
    assert job.message().startswith("clothsim: error:") and "density" in job.message()


def test_a_missing_clothsim_says_which_preference_to_set(tmp_path):
    job_module = _module("job")
    with pytest.raises(job_module.SetupError, match="Python environment .*nowhere"):
        job_module.clothsim_command(str(tmp_path / "nowhere" / "python"), "")


def test_a_clothsim_that_cannot_start_is_a_setup_error(tmp_path):
    job_module = _module("job")
    script = tmp_path / "clothsim"
    script.write_text("not a program")  # not executable
    with pytest.raises(job_module.SetupError, match="cannot start"):
        job_module.Job(job_module.clothsim_command("", str(script)), _scene(tmp_path, 2), tmp_path / "run")
