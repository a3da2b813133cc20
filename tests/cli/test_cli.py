import json
import subprocess
import sys

import numpy as np
import pytest

from clothsim.cli.main import main
from clothsim.run import build_simulation
from clothsim.sweep.plan import read_plan


def run_cli(capsys, *argv):
    code = main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_default_scene_end_to_end(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, out, err = run_cli(capsys, "run", "--set", "output.frames=3", "--quiet")
    assert code == 0, err
    report = json.loads((tmp_path / "out" / "sphere" / "run.json").read_text())
    assert f"sphere: 3 frames, {report['steps']} steps" in out and report["steps"] >= 3
    data = np.load(tmp_path / "out" / "sphere" / "trajectory.npz")
    assert data["x"].shape == (4, 1024, 3)
    assert report["spring_count"] == 11346


def test_progress_lines_count_every_frame_on_stdout(tmp_path, capsys):
    code, out, err = run_cli(capsys, "run", "--out", str(tmp_path), "--progress", "lines", "--set", "output.frames=3",
                             "--set", "cloth.resolution=[6, 6]")  # fmt: skip
    assert code == 0, err
    assert out.splitlines()[:3] == ["frame 1/3", "frame 2/3", "frame 3/3"] and "simulating" not in err


def test_scene_file_with_out_and_relaxation(tmp_path, capsys):
    scene = tmp_path / "drop.toml"
    scene.write_text('[cloth]\nresolution = [6, 6]\npin = ["edge:top"]\n[output]\nframes = 2\nformats = ["obj"]\n')
    code, _, err = run_cli(
        capsys, "run", str(scene), "--out", str(tmp_path / "o"), "--set", "solver.name=relaxation", "--quiet"
    )
    assert code == 0, err
    report = json.loads((tmp_path / "o" / "run.json").read_text())
    assert report["solver"] == "relaxation" and report["scene"] == "drop"
    assert (tmp_path / "o" / "obj" / "frame_0002.obj").is_file()


def test_scenes_lists_the_builtins(capsys):
    code, out, _ = run_cli(capsys, "scenes")
    assert code == 0
    lines = out.splitlines()
    assert any(line.startswith("sphere ") and "(default)" in line for line in lines)
    assert any(line.startswith("original ") for line in lines)


def test_check_validates_without_running(tmp_path, capsys):
    code, out, _ = run_cli(capsys, "check", "hanging")
    assert code == 0 and "hanging: ok (1024 particles" in out
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize(
    "argv, fragment",
    [
        (["run", "--set", "material.density=-0.2"], "material.density: -0.2"),
        (["run", "nope.toml"], "nope.toml: no such scene file"),
        (["run", "--set", "cloth.neighborhood=8"], "did you mean 'neighbourhood'?"),
        (["check", "--set", "cloth.pin=['edge:middle']"], "edge must be one of"),
        (["run", "--frobnicate"], "unrecognized arguments: --frobnicate"),
        (["launch"], "invalid choice: 'launch'"),
        (["check", "pickup", "--set", "cloth.pin=['corner:right-top']"],
         "cloth.handles[0].pin: particle 440 is also held by cloth.pin"),
        (["check", "pickup", "--set", "cloth.handles[0].attach='colliders[5]'"], "give keyframes or attach, not both"),
        (["check", "tablecloth", "--set", "cloth.handles=[{pin = 'edge:left', attach = 'bodies[1]'}]"],
         "cloth.handles[0].attach: there is no bodies[1]; the scene has 1 bodies"),
        (["check", "tablecloth", "--set", "cloth.handles=[{pin = 'edge:left', attach = 'body[0]'}]"],
         'expected "bodies[K]" or "colliders[K]"'),
        (["check", "pickup", "--set", "solver.name='relaxation'", "--set", "cloth.model='springs'"],
         "the relaxation solver has no time to move handles"),
        (["check", "--set", "cloth.stitches=[{a = 'edge:left', b = 'index:5'}]"],
         "cloth.stitches[0]: a selects 32 particles and b 1"),
        (["check", "--set", "cloth.stitches=[{a = 'edge:left', b = 'edge:top'}]"],
         "cloth.stitches[0]: particle 992 is on both sides"),
        (["check", "skirt", "--set", "cloth.seams[0].b='side:3'"], "cloth.seams[0].b: no panel named 'side'"),
        (["check", "skirt", "--set", "cloth.seams[0].b='back:0'"], "a seam joins edges of equal length (within 1 %)"),
        (["check", "skirt", "--set", "cloth.seams[0].a='front'"], 'expected "panel:K"'),
        (["check", "skirt", "--set", "cloth.panels[0].outline=[[0, 0], [1, 1], [1, 0], [0, 1]]"],
         "cloth.panels[0].outline: edges 0 and 2 cross"),
        (["check", "skirt", "--set", "cloth.pin=['outline:front:9']"], "front has outline edges 0..3"),
        (["check", "--set", "cloth.shape='panels'"], 'shape = "panels" needs [[cloth.panels]]'),
    ],
)
def test_bad_input_is_one_line_and_exit_code_2(capsys, argv, fragment):
    code, _, err = run_cli(capsys, *argv)
    assert code == 2
    assert err.count("\n") == 1 and fragment in err and "Traceback" not in err


def test_diverging_run_exits_3(tmp_path, capsys):
    code, _, err = run_cli(capsys, "run", "--out", str(tmp_path), "--quiet", "--set", "solver.substeps=2",
                           "--set", "cloth.resolution=[8, 8]")  # fmt: skip
    assert code == 3 and "diverged at frame" in err
    assert (tmp_path / "trajectory.npz").is_file()


def test_console_script_broken_scene_file(tmp_path):
    broken = tmp_path / "broken.toml"
    broken.write_text("[cloth]\nresolution = [32, 32]\nsize = [1.0, -1.0]\n")
    done = subprocess.run(
        [sys.executable, "-m", "clothsim", "run", str(broken)], capture_output=True, text=True, cwd=tmp_path
    )
    assert done.returncode == 2
    assert done.stderr.strip() == f"clothsim: error: {broken}: cloth.size[1]: -1.0 must be > 0 [m]"


def test_schema_is_json_and_the_reference_is_current(capsys):
    import pathlib

    code, out, _ = run_cli(capsys, "schema")
    schema = json.loads(out)
    assert code == 0 and {"cloth", "material", "solver", "colliders", "forces", "output"} <= set(schema["properties"])
    code, out, _ = run_cli(capsys, "schema", "--markdown")
    reference = pathlib.Path(__file__).parents[2] / "docs" / "scenes.md"
    assert out == reference.read_text(), "docs/scenes.md is stale: clothsim schema --markdown > docs/scenes.md"
    for key in (
        "`cloth.resolution`",
        "`material.springs.bend`",
        "`colliders[k].major_radius`",
        "`forces[k].gust.amplitude`",
    ):
        assert key in out


def test_checkpoint_flag_must_be_positive(capsys):
    code, _, err = run_cli(capsys, "run", "--checkpoint-every", "-2", "--quiet")
    assert code == 2 and "--checkpoint-every: -2 must be >= 0" in err


def without(modules: list[str], *argv: str, **options) -> subprocess.CompletedProcess:
    """``clothsim argv`` in a fresh interpreter where ``modules`` cannot be imported, as after a bare install."""
    code = (f"import sys; sys.modules.update(dict.fromkeys({modules!r})); from clothsim.cli.main import main; "
            f"sys.exit(main({list(argv)!r}))")  # fmt: skip
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600, **options)


SHORT = ["--quiet", "--set", "cloth.resolution=[8, 8]", "--set", "output.frames=2"]


def test_without_the_render_extra_a_run_writes_everything_but_the_preview(tmp_path):
    done = without(["moderngl", "matplotlib", "imageio"], "run", "--out", str(tmp_path), *SHORT)
    assert done.returncode == 0, done.stderr
    assert done.stderr.count("\n") == 1 and done.stderr.startswith("warning: no preview (png, mp4): ")
    assert "clothsim[render]" in done.stderr
    assert {path.name for path in tmp_path.iterdir()} == {"trajectory.npz", "checkpoint.npz", "run.json"}
    assert any("no preview" in line for line in json.loads((tmp_path / "run.json").read_text())["warnings"])


def test_an_export_without_its_library_stops_before_simulating(tmp_path):
    done = without(["pygltflib"], "run", "--out", str(tmp_path), *SHORT, "--set", 'output.formats=["glb"]')
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr.count("\n") == 1 and "'glb'" in done.stderr and "clothsim[export]" in done.stderr
    assert not (tmp_path / "trajectory.npz").exists()


def test_warnings_are_one_line_without_a_source_line(tmp_path):
    done = without(["moderngl"], "run", "--out", str(tmp_path), *SHORT, "--set", 'output.formats=["png"]')
    assert done.returncode == 0, done.stderr
    assert done.stderr == "warning: OpenGL preview unavailable (import of moderngl halted; None in sys.modules); " \
                          "drawing with matplotlib instead\n"
    assert (tmp_path / "preview.png").exists()


def test_a_closed_pipe_ends_the_command_quietly():
    process = subprocess.Popen([sys.executable, "-m", "clothsim", "scenes"], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)  # fmt: skip
    process.stdout.close()  # the reader has gone before anything is written, as `| head -1` after a line
    assert process.wait(timeout=60) == 141  # 128 + SIGPIPE, as other commands in a pipe
    assert process.stderr.read() == ""


@pytest.mark.parametrize("command, text, fragment", [
    ("sweep", 'scene = "sphere"\n[[axes]]\nkey = "material.densty"\nvalues = [0.1]\n', "material.densty"),
    ("sweep", 'scene = "sphere"\n[[axes]]\nkey = "material.density"\nvalues = [0.1, -2]\n', "run 0001"),
    ("fit", 'scene = "sphere"\n[[parameters]]\nkey = "material.density"\nbounds = [1, 0]\n[target]\n'
            'measurement = "a.b"\nvalue = 1\n', "parameters[0] (material.density): bounds"),
])  # fmt: skip
def test_a_bad_sweep_or_fit_is_one_line_before_anything_runs(tmp_path, capsys, command, text, fragment):
    (tmp_path / "plan.toml").write_text(text)
    assert main([command, str(tmp_path / "plan.toml"), "--out", str(tmp_path / "out")]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and fragment in error
    assert not (tmp_path / "out").exists()


def test_a_dry_run_counts_the_runs_and_their_cost_and_runs_nothing(tmp_path, capsys):
    (tmp_path / "sweep.toml").write_text('scene = "sphere"\n[set]\n"cloth.resolution" = [8, 8]\n"output.frames" = 10\n'
                                         '[[axes]]\nkey = "material.density"\nstart = 0.1\nstop = 0.3\nnum = 3\n'
                                         '[[axes]]\nkey = "material.damping"\nvalues = [0.1, 0.2]\n')  # fmt: skip
    code, out, err = run_cli(capsys, "sweep", str(tmp_path / "sweep.toml"), "--out", str(tmp_path / "out"),
                             "--dry-run", "--workers", "2")  # fmt: skip
    assert code == 0, err
    assert out.startswith("6 runs, ") and "particle-steps" in out and "on 2 workers" in out
    steps = float(out.split(" runs, ")[1].split(" particle-steps")[0])
    plan = read_plan(tmp_path / "sweep.toml")
    expected = sum(64 * 10 * build_simulation(plan.scene_of(run)).substeps.last for run in plan.runs)
    assert steps == pytest.approx(expected, rel=0.01)  # every run's particles x frames x steps a frame
    assert not (tmp_path / "out").exists()
