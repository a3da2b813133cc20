"""A run you can trust: checkpoints and resume, signals, determinism, memory and divergence checks."""

import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from clothsim.core.errors import SceneError
from clothsim.io.scene import load_scene
from clothsim.io.trajectory import read_trajectory
from clothsim.run import build_simulation, run_scene
from clothsim.sim.diagnostics import diagnose
from clothsim.sim.state import initial_state

# time-dependent on purpose: a keyframed sphere and gusting wind
SCENE = ["cloth.resolution=[8, 10]", "forces=[{type='wind', velocity=[3, 1, 0], gust={amplitude=1.0}}]"]


def scene(frames):
    return load_scene("curtain", [*SCENE, f"output.frames={frames}"])


def test_resume_extends_a_run_bit_for_bit(tmp_path):
    run_scene(scene(50), tmp_path / "whole")
    run_scene(scene(20), tmp_path / "parts")
    result = run_scene(scene(50), tmp_path / "parts", resume=True)
    per_frame = json.loads((tmp_path / "whole" / "run.json").read_text())["per_frame"]["substeps"]
    assert result.frames == 50 and result.steps == sum(per_frame[20:])  # the automatic steps chosen again
    whole = (tmp_path / "whole" / "trajectory.npz").read_bytes()
    assert (tmp_path / "parts" / "trajectory.npz").read_bytes() == whole
    report = json.loads((tmp_path / "parts" / "run.json").read_text())
    assert report["resumed_from_frame"] == 20 and report["status"] == "completed"


def test_resume_refuses_another_scene_or_a_finished_run(tmp_path):
    run_scene(scene(5), tmp_path)
    with pytest.raises(SceneError, match="different scene"):
        run_scene(load_scene("curtain", ["cloth.resolution=[8, 11]", "output.frames=9"]), tmp_path, resume=True)
    with pytest.raises(SceneError, match="already 5 frames"):
        run_scene(scene(5), tmp_path, resume=True)
    with pytest.raises(SceneError, match="no checkpoint"):
        run_scene(scene(5), tmp_path / "empty", resume=True)


def test_same_scene_same_bytes_whatever_the_thread_count(tmp_path):
    outputs = []
    for threads in ("1", "2"):
        out = tmp_path / threads
        command = [sys.executable, "-m", "clothsim", "run", "flag", "--quiet", "--out", str(out),
                   "--set", "output.frames=12", "--set", "cloth.resolution=[10, 6]"]  # fmt: skip
        done = subprocess.run(command, env=os.environ | {"NUMBA_NUM_THREADS": threads}, capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        assert json.loads((out / "run.json").read_text())["environment"]["threads"] == int(threads)
        outputs.append((out / "trajectory.npz").read_bytes())
    assert outputs[0] == outputs[1]


@pytest.mark.parametrize("number", [signal.SIGTERM, signal.SIGINT])
def test_a_signal_stops_after_a_frame_and_the_run_resumes(tmp_path, number):
    out = tmp_path / "run"
    command = [sys.executable, "-m", "clothsim", "run", "curtain", "--quiet", "--out", str(out),
               "--checkpoint-every", "5", *[arg for item in SCENE for arg in ("--set", item)],
               "--set", "output.frames=100000"]  # fmt: skip
    process = subprocess.Popen(command, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 120
    while not (out / "checkpoint.npz").exists() and time.time() < deadline:
        time.sleep(0.05)
    time.sleep(0.3)
    process.send_signal(number)
    _, err = process.communicate(timeout=60)
    assert process.returncode == 128 + number, err
    assert "interrupted after frame" in err and "--resume" in err and "Traceback" not in err
    report = json.loads((out / "run.json").read_text())
    assert report["status"] == "interrupted"
    stopped = read_trajectory(out / "trajectory.npz")
    assert stopped.frame_count == report["frames"] > 5
    # the stopped run continues to the same bytes as a run never stopped
    frames = stopped.frame_count + 3
    run_scene(scene(frames), out, resume=True)
    run_scene(scene(frames), tmp_path / "whole")
    assert (out / "trajectory.npz").read_bytes() == (tmp_path / "whole" / "trajectory.npz").read_bytes()


def test_memory_estimate_refuses_unless_forced(tmp_path, monkeypatch):
    monkeypatch.setattr("clothsim.run.guards._available_memory", lambda: 10_000_000)
    big = load_scene("sphere", ["output.frames=1000"])
    with pytest.raises(SceneError, match=r"needs about 2\d.\d MB .*but 10 MB are available.* pass --force"):
        run_scene(big, tmp_path)
    assert not (tmp_path / "trajectory.npz").exists()
    small = load_scene("sphere", ["output.frames=2", "cloth.resolution=[4, 4]", "output.formats=[]"])
    assert run_scene(small, tmp_path).frames == 2
    no_preview = ["output.frames=1000", "cloth.resolution=[4, 4]", "output.formats=[]"]
    assert run_scene(load_scene("sphere", no_preview), tmp_path).frames == 1000
    assert run_scene(big.model_copy(update={"output": big.output.model_copy(update={"frames": 3})}), tmp_path,
                     force=True).frames == 3  # fmt: skip


def test_a_huge_grid_is_refused_before_anything_is_allocated(capsys):
    from clothsim.cli.main import main

    assert main(["check", "--set", "cloth.resolution=[100000, 100000]"]) == 2
    err = capsys.readouterr().err
    assert "needs about" in err and "GB" in err and "10000000000 particles" in err


def test_an_output_folder_that_cannot_be_made_is_one_line(tmp_path, capsys):
    from clothsim.cli.main import main

    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    assert main(["run", "--quiet", "--out", str(blocker / "run"), "--set", "output.frames=1"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and str(blocker) in err


def test_diagnosis_names_the_worst_particle():
    model = build_simulation(load_scene("sphere", ["cloth.resolution=[4, 4]"])).model
    state = initial_state(model)
    assert diagnose(model, state) is None
    state.v[5] = (0.0, 2000.0, 0.0)
    assert "particle 5 moves at 2e+03 m/s" in diagnose(model, state)
    state.v[:] = (0.0, 0.0, 150.0)  # every particle a little below the speed limit, together far too fast
    assert "kinetic energy is 1.12e+04 J/kg" in diagnose(model, state)
    state.v[:] = 0.0
    state.x[7] += (50.0, 0.0, 0.0)
    assert "stretched" in diagnose(model, state) and "particle" in diagnose(model, state)
    state.x[3, 1] = np.inf
    assert diagnose(model, state) == "particle 3 has a non-finite position or velocity"
