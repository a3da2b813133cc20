"""The viewer: how long a 128 x 128, 600-frame run takes to open, and how many frames a second it plays.

Makes the run with the `original` scene (the relaxation solver, cheap per frame) at 128 x 128 for 600 frames,
then, in Debian's Chromium (Playwright, software WebGL), prints: the server's start (reading trajectory.npz,
118 MB of float32 positions), the page's open (index, arrays and the first frame drawn; `window.clothsim.ready`),
their sum (three tries: best and worst), and playback at 1x: distinct frames drawn per second against the run's
fps, plain and with the strain map, and the page's own work per frame (new positions, normals and colours,
without the draw, which software WebGL does on the CPU). Run: ``.venv/bin/python benchmarks/viewer.py``.
"""

import shutil
import tempfile
import time
from pathlib import Path

from playwright.sync_api import sync_playwright

from clothsim.io.scene import load_scene
from clothsim.run import run_scene
from clothsim.view.library import Library
from clothsim.view.server import SOFTWARE_WEBGL, ViewServer

UPDATE = """() => {
  const start = performance.now();
  for (let k = 0; k < 50; k++) window.clothsim.setFrame(k);  // the frame's arrays, normals, colours; no draw
  return (performance.now() - start) / 50;
}"""
SAMPLE = """async (seconds) => {
  const seen = new Set();
  const end = performance.now() + 1000 * seconds;
  while (performance.now() < end) {
    seen.add(window.clothsim.frame);
    await new Promise(requestAnimationFrame);
  }
  return seen.size / seconds;
}"""


def main() -> None:
    with tempfile.TemporaryDirectory() as root:
        run = Path(root) / "run"
        scene = load_scene("original", ["cloth.resolution=[128, 128]", "output.frames=600", "solver.small_amount=0.001",
                                        "cloth.self_collision=false", 'output.formats=["npz"]'])
        run_scene(scene, run)
        chromium = shutil.which("chromium")
        with sync_playwright() as playwright:
            browser = playwright.chromium.launch(executable_path=chromium, args=SOFTWARE_WEBGL)
            totals = []
            for _ in range(3):
                start = time.perf_counter()
                server = ViewServer(Library([run]))
                server.start()
                served = time.perf_counter()
                page = browser.new_page(viewport={"width": 1280, "height": 720})
                page.goto(server.url)
                page.evaluate("window.clothsim.ready")
                ready = time.perf_counter()
                totals.append(ready - start)
                print(f"server start {served - start:.2f} s, page open {ready - served:.2f} s, "
                      f"total {ready - start:.2f} s")  # fmt: skip
                if len(totals) < 3:
                    page.close()
                    server.shutdown()
                    server.server_close()
            print(f"128 x 128, 601 states: opens in {min(totals):.2f}-{max(totals):.2f} s")
            for colour in ("none", "strain"):
                page.select_option("#colour", colour)
                update = page.evaluate(UPDATE)
                page.click("#play")
                rate = page.evaluate(SAMPLE, 4)
                page.click("#play")
                print(f"playback at 1x, colour {colour}: {rate:.1f} frames drawn per second (the run's fps: "
                      f"{scene.output.fps:g}); the page's own work per frame {update:.1f} ms")  # fmt: skip
            browser.close()
            server.shutdown()


if __name__ == "__main__":
    main()
