"""An animated mesh from an Alembic or USD file: its triangles and its positions at each of its samples.

Both formats carry their own times, topology and transforms. The mesh named by its object path (Alembic) or prim
path (USD) is read at every sample of its points, with its parents' transforms at that time applied, and converted
to clothsim's frame (metres, Z up); its faces are fanned into triangles, counter-clockwise from outside. Alembic
has no up axis in the file: it is read as Y up, the convention its writers follow (clothsim's own exporter
included), with clockwise faces; USD gives its up axis, metres per unit and orientation.
"""

from pathlib import Path

import numpy as np

from clothsim.core.errors import SceneError
from clothsim.io.animation import AXES_Y_UP

ANIMATED_MESH_SUFFIXES = (".abc", ".usd", ".usda", ".usdc", ".usdz")


def read_animated_mesh(path: str, object_path: str | None, *, where: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Return ``(triangles (T, 3) int32, times (F,) [s], positions (F, V, 3) [m, Z up])``.

    Args:
        path: An .abc, .usd, .usda, .usdc or .usdz file.
        object_path: The mesh's path in the file, e.g. ``/body``; None: the file's only mesh.
        where: The scene key, for messages.

    Raises:
        SceneError: The file cannot be read, holds no such mesh (the message lists the meshes it has), names no
            mesh when it has several, or its mesh changes topology between samples.
    """
    from clothsim.core.optional import require

    alembic = Path(path).suffix.lower() == ".abc"
    require("alembic3d" if alembic else "pxr", "alembic" if alembic else "export")
    reader = _read_alembic if alembic else _read_usd
    meshes, read = reader(path, where)
    if object_path is None:
        if len(meshes) != 1:
            raise SceneError(f"{where}.object: {path} holds {len(meshes)} meshes ({', '.join(meshes) or 'none'}); "
                             "name one")  # fmt: skip
        object_path = meshes[0]
    if object_path not in meshes:
        raise SceneError(f"{where}.object: {path} has no mesh {object_path!r} (it has {', '.join(meshes) or 'none'})")
    counts, indices, times, positions = read(object_path)
    triangles = _fan(counts, indices, where, path)
    return triangles, np.asarray(times, dtype=np.float64), positions


def _fan(counts, indices, where: str, path: str) -> np.ndarray:
    """Counter-clockwise faces of any size as triangles (0, k, k + 1)."""
    counts, indices = np.asarray(counts, dtype=np.int64), np.asarray(indices, dtype=np.int64)
    if counts.size == 0 or counts.min() < 3 or counts.sum() != len(indices):
        raise SceneError(f"{where}.path: {path}: its mesh has no faces, or faces of fewer than 3 corners")
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
    first = np.repeat(starts, counts - 2)
    offset = np.concatenate([np.arange(1, c - 1) for c in counts])
    return np.stack([indices[first], indices[first + offset], indices[first + offset + 1]], axis=1).astype(np.int32)


def _read_alembic(path: str, where: str):
    from alembic3d import Abc, AbcGeom

    try:
        top = Abc.IArchive(str(path)).getTop()
    except Exception as error:  # the bindings raise plain RuntimeErrors
        raise SceneError(f"{where}.path: {path}: not a readable Alembic archive: {error}") from None
    objects = {}

    def walk(node, name):
        for k in range(node.getNumChildren()):
            child = node.getChild(k)
            full = f"{name}/{child.getName()}"
            objects[full] = child
            walk(child, full)

    walk(top, "")
    meshes = [name for name, node in objects.items() if AbcGeom.IPolyMesh.matches(node.getHeader())]

    def read(object_path):
        node = objects[object_path]
        schema = AbcGeom.IPolyMesh(node, Abc.WrapExistingFlag.kWrapExisting).getSchema()
        parents = []
        parent = node.getParent()
        while parent.getName() != "ABC":
            if AbcGeom.IXform.matches(parent.getHeader()):
                parents.append(AbcGeom.IXform(parent, Abc.WrapExistingFlag.kWrapExisting).getSchema())
            parent = parent.getParent()
        sampling = schema.getTimeSampling()

        def at(time):  # by time: the bindings take an int for a time too
            return Abc.ISampleSelector(float(time), Abc.ISampleSelector.TimeIndexType.kNearIndex)

        first = schema.getValue(at(sampling.getSampleTime(0)))
        counts, indices = list(first.getFaceCounts()), list(first.getFaceIndices())
        times, positions = [], []
        for k in range(schema.getNumSamples()):
            t = sampling.getSampleTime(k)
            sample = schema.getValue(at(t))
            if list(sample.getFaceIndices()) != indices:
                raise SceneError(f"{where}.path: {path}: {object_path} changes its faces at sample {k}; a collider "
                                 "keeps one topology")  # fmt: skip
            p = np.array([tuple(v) for v in sample.getPositions()], dtype=np.float64)
            for xform in parents:  # Imath: row vectors, p' = p M, innermost first
                m = np.array(xform.getValue(at(t)).getMatrix(), dtype=np.float64).reshape(4, 4)
                p = p @ m[:3, :3] + m[3, :3]
            times.append(t)
            positions.append(p @ AXES_Y_UP)  # Y up -> Z up: the inverse of the exporter's p @ AXES_Y_UP.T
        reversed_faces = _reverse_each(counts, indices)  # clockwise -> counter-clockwise
        return counts, reversed_faces, np.asarray(times) - times[0], np.stack(positions)

    return meshes, read


def _read_usd(path: str, where: str):
    from pxr import Usd, UsdGeom

    stage = Usd.Stage.Open(str(path)) if Path(path).is_file() else None
    if stage is None:
        raise SceneError(f"{where}.path: {path}: not a readable USD stage")
    meshes = [str(prim.GetPath()) for prim in stage.Traverse() if prim.IsA(UsdGeom.Mesh)]
    to_z_up = AXES_Y_UP if UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.y else np.eye(3)
    scale = UsdGeom.GetStageMetersPerUnit(stage)

    def read(prim_path):
        mesh = UsdGeom.Mesh(stage.GetPrimAtPath(prim_path))
        counts = list(mesh.GetFaceVertexCountsAttr().Get())
        indices = list(mesh.GetFaceVertexIndicesAttr().Get())
        if mesh.GetOrientationAttr().Get() == UsdGeom.Tokens.leftHanded:
            indices = _reverse_each(counts, indices)
        codes = mesh.GetPointsAttr().GetTimeSamples() or [Usd.TimeCode.Default()]
        positions = []
        for code in codes:
            p = np.array(mesh.GetPointsAttr().Get(code), dtype=np.float64)
            m = np.array(mesh.ComputeLocalToWorldTransform(code), dtype=np.float64)  # row vectors, p' = p M
            positions.append((p @ m[:3, :3] + m[3, :3]) * scale @ to_z_up)
        per_second = stage.GetTimeCodesPerSecond()
        times = np.array([0.0 if isinstance(c, Usd.TimeCode) else c / per_second for c in codes])
        return counts, indices, times - times[0], np.stack(positions)

    return meshes, read


def _reverse_each(counts, indices) -> list[int]:
    """Each face's corners in the opposite order."""
    out, at = [], 0
    for count in counts:
        face = list(indices[at : at + count])
        out.extend([face[0], *face[:0:-1]])
        at += count
    return out
