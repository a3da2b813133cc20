"""The add-on in real Blender (the bpy module, in its own environment: `make test-blender`).

Blender's user folders go to a temporary directory, the extension zip is installed and enabled as a user
would, and bakes run this checkout's clothsim (CLOTHSIM_PYTHON, set by the Makefile).
"""

import os
import sys
import tempfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
os.environ["BLENDER_USER_RESOURCES"] = tempfile.mkdtemp(prefix="clothsim-blender-")
bpy = pytest.importorskip("bpy")

ADDON = "bl_ext.user_default.clothsim_blender"
ZIP = Path(os.environ.get("CLOTHSIM_ADDON_ZIP", ROOT / "dist" / "clothsim_blender.zip"))
PYTHON = os.environ.get("CLOTHSIM_PYTHON", str(ROOT / ".venv" / "bin" / "python"))


@pytest.fixture(scope="session")
def addon():
    assert ZIP.is_file(), f"{ZIP} is missing: make blender-addon"
    result = bpy.ops.extensions.package_install_files(filepath=str(ZIP), repo="user_default", enable_on_install=True)
    assert result == {"FINISHED"}
    preferences = bpy.context.preferences.addons[ADDON].preferences
    preferences.python = PYTHON
    return sys.modules[ADDON]


@pytest.fixture
def scene(addon, tmp_path):
    """An empty scene at 60 fps whose bakes go to tmp_path."""
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    for block in (bpy.data.meshes, bpy.data.actions):
        for item in list(block):
            block.remove(item)
    scene = bpy.context.scene
    scene.render.fps, scene.render.fps_base = 60, 1.0
    scene.frame_start, scene.frame_end = 1, 61
    scene.frame_set(1)
    scene.clothsim.directory = str(tmp_path / "bakes")
    scene.clothsim.overrides = ""
    scene.clothsim.solver = "DEFAULT"
    return scene
