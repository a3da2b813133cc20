"""Path-traced stills with Mitsuba 3 on the CPU (optional extra ``pathtrace``).

The same scene as the OpenGL preview: the cloth with a diffuse front and back of different colours
(Mitsuba's ``twosided`` with two BSDFs), grey colliders, a floor, a sun (directional light) and a sky
(constant emitter). Uses the ``llvm_ad_rgb`` variant where a recent LLVM (Debian's libllvm19) is
installed, else ``scalar_rgb``: Dr.Jit's JIT aborts the process on older LLVM releases, so the check
is made before the variant is chosen.
"""

import glob
import re

import numpy as np

from clothsim.geometry.mesh import vertex_normals
from clothsim.render.camera import frame_points
from clothsim.render.gl import BACK, COLLIDER, FLOOR, FRONT, LIGHT, floor_quad, is_floor, scene_points
from clothsim.sim.recording import Animation

LLVM_MINIMUM = 19  # Dr.Jit aborted on LLVM 14 and 15 here


def _recent_llvm() -> bool:
    """True when a libLLVM of release LLVM_MINIMUM or newer is installed."""
    for path in glob.glob("/usr/lib/*/libLLVM*.so*") + glob.glob("/usr/lib/libLLVM*.so*"):
        match = re.search(r"libLLVM[-.](?:so\.)?(\d+)", path)
        if match and int(match.group(1)) >= LLVM_MINIMUM:
            return True
    return False


def _mitsuba():
    from clothsim.core.optional import require

    mi = require("mitsuba", "pathtrace")
    mi.set_variant("llvm_ad_rgb" if _recent_llvm() else "scalar_rgb")
    return mi


def _mesh(mi, name: str, vertices: np.ndarray, triangles: np.ndarray, bsdf: dict):
    """A Mitsuba mesh built from arrays, with its BSDF."""
    props = mi.Properties()
    props["bsdf"] = mi.load_dict(bsdf)
    mesh = mi.Mesh(name, len(vertices), len(triangles), has_vertex_normals=True, props=props)
    params = mi.traverse(mesh)
    params["vertex_positions"] = np.asarray(vertices, dtype=np.float32).ravel()
    params["faces"] = np.asarray(triangles, dtype=np.uint32).ravel()
    params["vertex_normals"] = vertex_normals(np.asarray(vertices, float), triangles).astype(np.float32).ravel()
    params.update()
    return mesh


def _diffuse(color) -> dict:
    return {"type": "diffuse", "reflectance": {"type": "rgb", "value": list(color)}}


def render_pathtraced(animation: Animation, frame: int, *, size: tuple[int, int] = (960, 540),
                      azimuth: float = -55.0, elevation: float = 22.0, samples: int = 64) -> np.ndarray:  # fmt: skip
    """Return a path-traced RGB image (height, width, 3) uint8 of ``frame``."""
    mi = _mitsuba()
    width, height = size
    points = scene_points(animation)
    camera = frame_points(points, azimuth=azimuth, elevation=elevation, aspect=width / height)
    t = animation.trajectory
    scene = {
        "type": "scene",
        "integrator": {"type": "path", "max_depth": 6},
        "sensor": {
            "type": "perspective",
            "fov": camera.fov,
            "fov_axis": "y",
            "to_world": mi.ScalarTransform4f().look_at(
                origin=camera.eye.tolist(), target=camera.target.tolist(), up=[0.0, 0.0, 1.0]
            ),  # fmt: skip
            "film": {"type": "hdrfilm", "width": width, "height": height, "rfilter": {"type": "gaussian"}},
            "sampler": {"type": "independent", "sample_count": samples},
        },
        "sun": {"type": "directional", "direction": LIGHT.tolist(), "irradiance": {"type": "rgb", "value": 2.0}},
        "sky": {"type": "constant", "radiance": {"type": "rgb", "value": 0.4}},
    }
    two_sided = {"type": "twosided", "front": _diffuse(FRONT), "back": _diffuse(BACK)}
    scene["cloth"] = _mesh(mi, "cloth", t.x[frame], t.triangles, two_sided)
    floor = floor_quad(animation, points)
    scene["floor"] = _mesh(mi, "floor", floor, np.array([[0, 1, 2], [0, 2, 3]]), _diffuse(FLOOR))
    for shape in animation.colliders:
        if not is_floor(animation, shape):
            world = animation.collider_world(shape, frame)
            scene[shape.name] = _mesh(mi, shape.name, world, shape.triangles, _diffuse(COLLIDER))
    image = mi.render(mi.load_dict(scene), spp=samples)
    bitmap = mi.util.convert_to_bitmap(image)
    return np.array(bitmap, copy=True)[:, :, :3]
