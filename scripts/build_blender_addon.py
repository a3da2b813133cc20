"""Pack blender/clothsim_blender/ and the wheels its manifest names into an extension zip Blender installs.

Usage: python scripts/build_blender_addon.py WHEEL_FOLDER OUT.zip
"""

import sys
import tomllib
import zipfile
from pathlib import Path

ADDON = Path(__file__).resolve().parent.parent / "blender" / "clothsim_blender"


def main(wheels: Path, out: Path) -> None:
    manifest = tomllib.loads((ADDON / "blender_manifest.toml").read_text())
    out.parent.mkdir(parents=True, exist_ok=True)
    partial = out.with_name(out.name + ".partial")
    with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as archive:
        for path in sorted(ADDON.rglob("*")):
            if path.is_file() and "__pycache__" not in path.parts:
                archive.write(path, path.relative_to(ADDON).as_posix())
        for name in manifest.get("wheels", []):
            wheel = wheels / Path(name).name
            if not wheel.is_file():
                sys.exit(f"build_blender_addon: {wheel} is missing (the manifest names {name})")
            archive.write(wheel, Path(name).as_posix().removeprefix("./"))
    partial.replace(out)
    print(out)


if __name__ == "__main__":
    main(Path(sys.argv[1]), Path(sys.argv[2]))
