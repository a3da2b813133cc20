"""The README's picture of the viewer: two runs of the default scene side by side (the shipped one and a
softer cloth), strain map on, at frame 60, in Debian's Chromium. Writes docs/images/viewer.png."""

import shutil
import tempfile
from pathlib import Path

from playwright.sync_api import sync_playwright

from clothsim.io.scene import load_scene
from clothsim.run import run_scene
from clothsim.view.library import Library
from clothsim.view.server import SOFTWARE_WEBGL, ViewServer

IMAGE = Path(__file__).resolve().parent.parent / "docs" / "images" / "viewer.png"


def main() -> None:
    with tempfile.TemporaryDirectory() as root:
        frames = ["output.frames=120", 'output.formats=["npz"]']
        run_scene(load_scene("sphere", frames), Path(root) / "sphere")
        run_scene(load_scene("sphere", [*frames, "material.springs.structural=60"]), Path(root) / "soft_springs")
        server = ViewServer(Library([Path(root) / "sphere", Path(root) / "soft_springs"]))
        server.start()
        with sync_playwright() as playwright:
            browser = playwright.chromium.launch(executable_path=shutil.which("chromium"), args=SOFTWARE_WEBGL)
            page = browser.new_page(viewport={"width": 1280, "height": 640})
            page.goto(server.url)
            page.evaluate("window.clothsim.ready")
            page.select_option("#colour", "strain")
            page.evaluate("window.clothsim.setFrame(60)")
            page.screenshot(path=str(IMAGE))
            browser.close()
        server.shutdown()
    print(IMAGE)


if __name__ == "__main__":
    main()
