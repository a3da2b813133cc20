"""Write the meshes the built-in scenes use (src/clothsim/scenes/meshes/). Run once; the files are committed."""

from pathlib import Path

import numpy as np
import trimesh

OUT = Path(__file__).resolve().parent.parent / "src" / "clothsim" / "scenes" / "meshes"


def boulder(seed: int = 4) -> trimesh.Trimesh:
    """A closed, lumpy rock about 0.6 m across: an icosphere pushed in and out by smooth noise."""
    sphere = trimesh.creation.icosphere(subdivisions=3, radius=0.3)
    rng = np.random.default_rng(seed)
    directions = rng.normal(size=(6, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    unit = sphere.vertices / np.linalg.norm(sphere.vertices, axis=1, keepdims=True)
    bumps = sum(0.04 * np.cos(3.0 * unit @ d + rng.uniform(0, 2 * np.pi)) for d in directions)
    vertices = sphere.vertices * (1.0 + bumps)[:, None] * np.array([1.2, 1.0, 0.8])
    return trimesh.Trimesh(vertices=vertices, faces=sphere.faces, process=True)


if __name__ == "__main__":
    OUT.mkdir(parents=True, exist_ok=True)
    mesh = boulder()
    assert mesh.is_watertight
    mesh.export(OUT / "boulder.obj")
    print(f"wrote {OUT / 'boulder.obj'}: {len(mesh.vertices)} vertices, {len(mesh.faces)} triangles")
