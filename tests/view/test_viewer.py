"""`clothsim view` in a real browser: Debian's Chromium driven by Playwright (never a browser download).

The page must show each run's frames exactly (positions read back from the page equal trajectory.npz),
redraw when scrubbed, colour the stretched corners of a pinned cloth, plot run.json's numbers, open a sweep's
runs from its table, and load without a console error. The server must refuse every path outside the page
and the runs, and listen on loopback only.
"""

import http.client
import shutil
import socket
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

from clothsim.io.scene import load_scene
from clothsim.run import run_scene
from clothsim.view.library import Library
from clothsim.view.server import SOFTWARE_WEBGL, ViewServer

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
browser_only = pytest.mark.skipif(CHROMIUM is None, reason="Chromium is not installed (make test installs it as root)")
SMALL = ['output.formats=["npz"]', "cloth.resolution=[12, 12]"]


@pytest.fixture(scope="module")
def runs(tmp_path_factory) -> dict[str, Path]:
    """A cloth hanging from two pinned corners, and one draped on a sphere (a collider to draw)."""
    root = tmp_path_factory.mktemp("runs")
    run_scene(load_scene("hanging", [*SMALL, "output.frames=30"]), root / "hanging")
    run_scene(load_scene("sphere", [*SMALL, "output.frames=20"]), root / "sphere")
    return {"hanging": root / "hanging", "sphere": root / "sphere"}


@pytest.fixture(scope="module")
def server(runs, tmp_path_factory):
    sweep = tmp_path_factory.mktemp("sweep")
    (sweep / "runs").mkdir()
    shutil.copytree(runs["sphere"], sweep / "runs" / "0001")
    shutil.copytree(runs["hanging"], sweep / "runs" / "0002")
    (sweep / "runs.csv").write_text("run,cloth.resolution,status\n0001,12,completed\n0002,12,completed\n")
    outside = tmp_path_factory.mktemp("outside") / "secret.txt"
    outside.write_text("not for the page")
    (runs["hanging"] / "link.txt").symlink_to(outside)
    served = ViewServer(Library([runs["hanging"], runs["sphere"], sweep]))
    served.start()
    yield served
    served.shutdown()
    served.server_close()


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        launched = playwright.chromium.launch(executable_path=CHROMIUM, args=SOFTWARE_WEBGL)
        yield launched
        launched.close()


@pytest.fixture
def page(browser):
    """A page that fails the test on any console error or uncaught exception."""
    opened = browser.new_page(viewport={"width": 1200, "height": 700})
    problems = []
    opened.on("console", lambda message: problems.append(message.text) if message.type == "error" else None)
    opened.on("pageerror", lambda error: problems.append(str(error)))
    yield opened
    opened.close()
    assert problems == []


def open_page(page, server, query: str = "") -> None:
    page.goto(server.url + query)
    page.evaluate("window.clothsim.ready")


def positions(page, run: int = 0) -> np.ndarray:
    return np.array(page.evaluate(f"Array.from(window.clothsim.positions({run}))")).reshape(-1, 3)


def trajectory(folder: Path) -> np.ndarray:
    with np.load(folder / "trajectory.npz") as data:
        return data["x"]


def picture(page) -> np.ndarray:
    import imageio.v3 as iio

    return iio.imread(page.locator("#view").screenshot()).astype(int)


@browser_only
def test_the_page_shows_every_frame_as_recorded(server, runs, page):
    open_page(page, server)
    x = trajectory(runs["hanging"])
    assert page.evaluate("window.clothsim.frameCount") == len(x) == 31
    for frame in (0, 15, 30):
        page.evaluate(f"window.clothsim.setFrame({frame})")
        assert np.abs(positions(page) - x[frame]).max() < 1e-5
    assert np.abs(positions(page, 1) - trajectory(runs["sphere"])[20]).max() < 1e-5  # side by side, shared timeline


@browser_only
def test_scrubbing_the_timeline_changes_the_picture(server, page):
    open_page(page, server, "?run=1")
    first = picture(page)
    page.locator("#timeline").fill("20")
    assert page.evaluate("window.clothsim.frame") == 20
    page.evaluate("new Promise(requestAnimationFrame)")
    changed = np.abs(picture(page) - first).sum(axis=2) > 30
    assert changed.mean() > 0.01


@browser_only
def test_the_strain_map_colours_the_stretched_pinned_corners(server, runs, page):
    open_page(page, server, "?run=0")
    page.evaluate("window.clothsim.setFrame(30)")
    plain = picture(page)
    page.select_option("#colour", "strain")
    page.evaluate("new Promise(requestAnimationFrame)")
    colours = np.array(page.evaluate("Array.from(window.clothsim.colours(0))")).reshape(-1, 3)
    x = trajectory(runs["hanging"])
    pinned = np.flatnonzero(np.all(x[0] == x[-1], axis=1))
    assert len(pinned) == 2
    warmth = colours[:, 0] - colours[:, 2]  # red minus blue
    assert warmth[pinned].min() > np.percentile(warmth, 90)
    assert np.abs(picture(page) - plain).sum(axis=2).max() > 60


@browser_only
def test_a_click_on_a_plot_jumps_to_that_frame(server, page):
    open_page(page, server, "?run=0")
    plot = page.locator(".plot[data-metric=largest_strain] .u-over")
    box = plot.bounding_box()
    plot.click(position={"x": box["width"] * 0.5, "y": box["height"] / 2})
    assert abs(page.evaluate("window.clothsim.frame") - 15) <= 1


@browser_only
def test_a_sweep_opens_as_a_table_of_its_runs(server, runs, page):
    page.goto(server.url)
    page.evaluate("window.clothsim.ready")
    assert page.locator("table.sweep tbody tr").count() == 2
    page.locator("table.sweep a", has_text="0002").click()
    page.wait_for_url("**?run=2%3A0002")
    page.evaluate("window.clothsim.ready")
    page.evaluate("window.clothsim.setFrame(30)")
    assert np.abs(positions(page) - trajectory(runs["hanging"])[30]).max() < 1e-5


def request(server, method: str, path: str) -> tuple[int, bytes]:
    """Send ``path`` exactly as written (no client-side normalisation of ``..``)."""
    connection = http.client.HTTPConnection(*server.server_address[:2], timeout=10)
    connection.putrequest(method, path, skip_accept_encoding=True)
    connection.endheaders()
    response = connection.getresponse()
    return response.status, response.read()


@pytest.mark.parametrize("path", [
    "/../../../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd", "/runs/0/..%2f..%2fetc%2fpasswd", "/runs/0/%2fetc%2fpasswd",
    "/runs/0//etc/passwd", "/runs/0/link.txt", "/runs/0/../1/run.json", "/runs/2:0001/..%2f..%2fruns.csv",
    "/api/runs/0/x.npy", "/api/runs/7/meta.json", "/runs/0/.hidden", "/..%5c..%5cetc%5cpasswd", "/static/../server.py",
    "/view/server.py", "/%252e%252e/etc/passwd",
])  # fmt: skip
def test_paths_outside_the_page_and_the_runs_are_not_found(server, path):
    status, body = request(server, "GET", path)
    assert status == 404
    assert b"not for the page" not in body and b"root:" not in body


def test_the_runs_files_and_arrays_are_served(server, runs):
    status, body = request(server, "GET", "/runs/0/run.json")
    assert status == 200 and body == (runs["hanging"] / "run.json").read_bytes()
    status, body = request(server, "GET", "/api/runs/1/positions.bin")
    assert status == 200
    x = trajectory(runs["sphere"])
    assert np.array_equal(np.frombuffer(body, "<f4").reshape(x.shape), x)
    assert request(server, "GET", "/api/runs/2:0002/meta.json")[0] == 200
    assert request(server, "POST", "/runs/0/run.json")[0] == 501  # nothing is written


def test_the_command_serves_on_loopback_only(runs):
    process = subprocess.Popen([sys.executable, "-m", "clothsim", "view", str(runs["sphere"]), "--no-browser"],
                               stdout=subprocess.PIPE, text=True)  # fmt: skip
    try:
        line = process.stdout.readline().strip()
        assert line.startswith("serving http://127.0.0.1:") and line.endswith("/")
        port = int(line.rsplit(":", 1)[1].rstrip("/"))
        with socket.create_connection(("127.0.0.1", port), timeout=5):
            pass
        address = outward_address()
        if address is not None:
            with pytest.raises(OSError), socket.create_connection((address, port), timeout=2):
                pass
    finally:
        process.terminate()
        process.wait(timeout=10)


def outward_address() -> str | None:
    """This machine's address on its default route, if it has one."""
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as probe:
        try:
            probe.connect(("192.0.2.1", 9))  # TEST-NET-1: nothing is sent
        except OSError:
            return None
        address = probe.getsockname()[0]
    return None if address.startswith("127.") else address


def view(*arguments: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "clothsim", "view", *arguments, "--no-browser"],
                          capture_output=True, text=True, timeout=60)  # fmt: skip


def test_a_folder_that_is_not_a_run_is_one_line_and_exit_2(tmp_path):
    done = view(str(tmp_path))
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr.count("\n") == 1 and "not a run" in done.stderr and str(tmp_path) in done.stderr
    done = view(str(tmp_path / "missing"))
    assert done.returncode == 2 and "no such folder" in done.stderr and done.stderr.count("\n") == 1


def test_a_damaged_trajectory_is_one_line_and_exit_2(runs, tmp_path):
    shutil.copytree(runs["sphere"], tmp_path / "run")
    data = (tmp_path / "run" / "trajectory.npz").read_bytes()
    (tmp_path / "run" / "trajectory.npz").write_bytes(data[: len(data) // 2])
    done = view(str(tmp_path / "run"))
    assert done.returncode == 2 and "trajectory.npz" in done.stderr and done.stderr.count("\n") == 1
    assert "Traceback" not in done.stderr
    with zipfile.ZipFile(tmp_path / "run" / "trajectory.npz", "w") as archive:
        archive.writestr("x.npy", b"not an array")
    done = view(str(tmp_path / "run"))
    assert done.returncode == 2 and "trajectory.npz" in done.stderr and done.stderr.count("\n") == 1


def test_the_shipped_page_is_the_build_of_its_sources(tmp_path):
    """static/viewer.js must be what `make viewer` builds from viewer/src: no stale or hand-edited bundle."""
    viewer = Path(__file__).parents[2] / "viewer"
    esbuild = viewer / "node_modules" / ".bin" / "esbuild"
    if not esbuild.exists():
        pytest.skip("viewer/node_modules missing: make test installs it with npm")
    subprocess.run(["npm", "run", "--silent", "build", "--", f"--outfile={tmp_path / 'viewer.js'}"], cwd=viewer,
                   check=True, capture_output=True)  # fmt: skip
    shipped = Path(__file__).parents[2] / "src" / "clothsim" / "view" / "static"
    for name in ("viewer.js", "viewer.css"):
        assert (tmp_path / name).read_bytes() == (shipped / name).read_bytes(), f"{name} is stale: run make viewer"


@browser_only
def test_a_deforming_collider_is_shown_as_it_is_at_each_frame(tmp_path, browser):
    """The growing ball of ``tests.builders.growing_ball_scene``: its vertices in the page at frames 0, 3 and 6 are
    the cache's at those frames, served as ``shape0.bin``."""
    from tests.builders import growing_ball_scene

    scene, expected = growing_ball_scene(tmp_path)
    run_scene(load_scene(str(scene)), tmp_path / "run")
    served = ViewServer(Library([tmp_path / "run"]))
    served.start()
    opened = browser.new_page(viewport={"width": 800, "height": 600})
    problems = []
    opened.on("pageerror", lambda error: problems.append(str(error)))
    try:
        open_page(opened, served)
        for frame in (0, 3, 6):
            opened.evaluate(f"window.clothsim.setFrame({frame})")
            shown = np.array(opened.evaluate("Array.from(window.clothsim.shapePositions(0, 0))")).reshape(-1, 3)
            np.testing.assert_allclose(shown, expected[frame], atol=1e-6)
    finally:
        opened.close()
        served.shutdown()
        served.server_close()
    assert problems == []
