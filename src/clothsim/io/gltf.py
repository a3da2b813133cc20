"""glTF 2.0 binary (.glb): the cloth as one mesh animated by morph targets (one per frame, weights
keyed per frame), normals and UVs; colliders as meshes with (animated) node transforms, a deforming mesh
morphing as the cloth does. glTF is Y up: positions go (x, y, z) -> (x, z, -y)."""

from pathlib import Path

import numpy as np

from clothsim.geometry.mesh import vertex_normals
from clothsim.io.animation import AXES_Y_UP
from clothsim.io.atomic import atomic_write
from clothsim.sim.recording import Animation

FLOAT, UINT = 5126, 5125  # component types
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963


class _Binary:
    """Accumulates the binary chunk and the buffer views and accessors that describe it."""

    def __init__(self, gltf) -> None:
        self.gltf, self.chunks, self.size = gltf, [], 0

    def add(self, array: np.ndarray, kind: str, *, target: int | None = None, bounds: bool = False) -> int:
        import pygltflib

        data = np.ascontiguousarray(array)
        raw = data.tobytes()
        self.gltf.bufferViews.append(
            pygltflib.BufferView(buffer=0, byteOffset=self.size, byteLength=len(raw), target=target)
        )
        self.chunks.append(raw + b"\0" * (-len(raw) % 4))
        self.size += len(raw) + (-len(raw) % 4)
        flat = data.reshape(len(data), -1)
        accessor = pygltflib.Accessor(
            bufferView=len(self.gltf.bufferViews) - 1,
            componentType=UINT if data.dtype == np.uint32 else FLOAT,
            count=len(data),
            type=kind,
            min=flat.min(axis=0).tolist() if bounds else None,
            max=flat.max(axis=0).tolist() if bounds else None,
        )
        self.gltf.accessors.append(accessor)
        return len(self.gltf.accessors) - 1


def _y_up_quaternion(q: np.ndarray) -> list[float]:
    """(w, x, y, z) in the Z-up world -> glTF's (x, y, z, w) in Y-up."""
    w, vector = q[0], AXES_Y_UP @ q[1:]
    return [float(vector[0]), float(vector[1]), float(vector[2]), float(w)]


def write_glb(out_dir: str | Path, animation: Animation) -> list[Path]:
    """Write ``<name>.glb`` with pygltflib."""
    from clothsim.core.optional import require

    pygltflib = require("pygltflib", "export")
    trajectory = animation.trajectory
    gltf = pygltflib.GLTF2(asset=pygltflib.Asset(generator="clothsim", version="2.0"), scene=0)
    gltf.scenes.append(pygltflib.Scene(nodes=[]))
    binary = _Binary(gltf)
    times = binary.add(trajectory.t.astype(np.float32), "SCALAR", bounds=True)
    channels, samplers = [], []

    # the cloth: frame 0 as the base, every later frame a morph target
    # glTF gives each vertex one uv, so a welded point stays one vertex per particle: at one place, one normal
    weld = trajectory.welded
    points = np.array([weld.points(frame) @ AXES_Y_UP.T for frame in trajectory.x])
    x = points[:, weld.point_of]
    normals = np.array([vertex_normals(frame, weld.faces)[weld.point_of] for frame in points])
    indices = binary.add(trajectory.triangles.astype(np.uint32).ravel(), "SCALAR", target=ELEMENT_ARRAY_BUFFER)
    base, targets = _morph_targets(binary, x, normals)
    base["TEXCOORD_0"] = binary.add(np.column_stack([trajectory.uv[:, 0], 1.0 - trajectory.uv[:, 1]]).astype(
        np.float32), "VEC2", target=ARRAY_BUFFER)  # fmt: skip
    primitive = pygltflib.Primitive(
        attributes=pygltflib.Attributes(**base), indices=indices, targets=targets or None, material=0
    )
    gltf.materials.append(
        pygltflib.Material(
            name="cloth",
            doubleSided=True,
            pbrMetallicRoughness=pygltflib.PbrMetallicRoughness(
                baseColorFactor=[0.85, 0.3, 0.25, 1.0], metallicFactor=0.0, roughnessFactor=0.9
            ),
        )
    )
    gltf.meshes.append(pygltflib.Mesh(name="cloth", primitives=[primitive], weights=[0.0] * len(targets) or None))
    gltf.nodes.append(pygltflib.Node(name="cloth", mesh=0))
    gltf.scenes[0].nodes.append(0)
    _key_targets(pygltflib, binary, times, 0, len(targets), samplers, channels)

    # the colliders
    gltf.materials.append(pygltflib.Material(name="collider", pbrMetallicRoughness=pygltflib.PbrMetallicRoughness(
        baseColorFactor=[0.7, 0.72, 0.75, 1.0], metallicFactor=0.0, roughnessFactor=0.6)))  # fmt: skip
    for shape, static in zip(animation.colliders, animation.is_static):
        # a deforming mesh morphs like the cloth, frame by frame in its own frame
        count = trajectory.frame_count + 1 if animation.is_deforming(shape) else 1
        vertices = np.array([animation.shape_vertices(shape, k) @ AXES_Y_UP.T for k in range(count)])
        normals = np.array([vertex_normals(v, shape.triangles) for v in vertices])
        base, targets = _morph_targets(binary, vertices, normals)
        mesh_index = len(gltf.meshes)
        gltf.meshes.append(
            pygltflib.Mesh(
                name=shape.name,
                primitives=[
                    pygltflib.Primitive(
                        attributes=pygltflib.Attributes(**base),
                        material=1,
                        indices=binary.add(
                            shape.triangles.astype(np.uint32).ravel(), "SCALAR", target=ELEMENT_ARRAY_BUFFER
                        ),
                        targets=targets or None,
                    )
                ],
                weights=[0.0] * len(targets) or None,
            )
        )
        center = animation.shape_x(shape) @ AXES_Y_UP.T
        rotation = np.array([_y_up_quaternion(q) for q in animation.shape_q(shape)], dtype=np.float32)
        node = len(gltf.nodes)
        gltf.nodes.append(pygltflib.Node(name=shape.name, mesh=mesh_index, translation=center[0].tolist(),
                                         rotation=rotation[0].tolist()))  # fmt: skip
        gltf.scenes[0].nodes.append(node)
        _key_targets(pygltflib, binary, times, node, len(targets), samplers, channels)
        if not static:
            for path, values, kind in (
                ("translation", center.astype(np.float32), "VEC3"),
                ("rotation", rotation, "VEC4"),
            ):
                samplers.append(
                    pygltflib.AnimationSampler(input=times, output=binary.add(values, kind), interpolation="LINEAR")
                )
                channels.append(
                    pygltflib.AnimationChannel(
                        sampler=len(samplers) - 1, target=pygltflib.AnimationChannelTarget(node=node, path=path)
                    )
                )
    if channels:
        gltf.animations.append(pygltflib.Animation(name=animation.name, channels=channels, samplers=samplers))

    blob = b"".join(binary.chunks)
    gltf.buffers.append(pygltflib.Buffer(byteLength=len(blob)))
    gltf.set_binary_blob(blob)
    path = Path(out_dir) / f"{animation.name}.glb"
    with atomic_write(path, "wb") as stream:
        stream.write(b"".join(gltf.save_to_bytes()))
    return [path]


def _morph_targets(binary: _Binary, positions: np.ndarray, normals: np.ndarray) -> tuple[dict, list[dict]]:
    """Frame 0 of ``positions`` and ``normals`` (F, V, 3) as a primitive's attributes, every later frame as a morph
    target (its difference from frame 0): ``(attributes, targets)``."""
    base = {"POSITION": binary.add(positions[0].astype(np.float32), "VEC3", target=ARRAY_BUFFER, bounds=True),
            "NORMAL": binary.add(normals[0].astype(np.float32), "VEC3", target=ARRAY_BUFFER)}  # fmt: skip
    targets = [
        {"POSITION": binary.add((positions[k] - positions[0]).astype(np.float32), "VEC3", target=ARRAY_BUFFER,
                                bounds=True),
         "NORMAL": binary.add((normals[k] - normals[0]).astype(np.float32), "VEC3", target=ARRAY_BUFFER)}
        for k in range(1, len(positions))
    ]  # fmt: skip
    return base, targets


def _key_targets(pygltflib, binary: _Binary, times: int, node: int, count: int, samplers: list, channels: list) -> None:
    """Key a node's ``count`` morph targets so that frame k shows target k - 1 alone (nothing when count is 0)."""
    if not count:
        return
    weights = np.zeros((count + 1, count), dtype=np.float32)
    weights[np.arange(1, count + 1), np.arange(count)] = 1.0
    samplers.append(pygltflib.AnimationSampler(input=times, output=binary.add(weights.ravel(), "SCALAR"),
                                               interpolation="LINEAR"))  # fmt: skip
    channels.append(
        pygltflib.AnimationChannel(
            sampler=len(samplers) - 1, target=pygltflib.AnimationChannelTarget(node=node, path="weights")
        )
    )
