"""Alembic (.abc) through the alembic3d bindings (optional extra ``alembic``): the cloth as an
animated poly mesh with UVs and normals, colliders as static or animated poly meshes. Y up like most
Alembic consumers ((x, y, z) -> (x, z, -y)) and clockwise winding, as Alembic expects."""

import os
from pathlib import Path

import numpy as np

from clothsim.io.animation import AXES_Y_UP
from clothsim.sim.recording import Animation


def write_alembic(out_dir: str | Path, animation: Animation) -> list[Path]:
    """Write ``<name>.abc``."""
    from clothsim.core.optional import require

    alembic = require("alembic3d", "alembic")
    imath = _imath(alembic)
    path = Path(out_dir) / f"{animation.name}.abc"
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_name(f".{path.name}.part")
    try:
        _write(alembic, imath, temporary, animation)
        os.replace(temporary, path)
    finally:
        temporary.unlink(missing_ok=True)
    return [path]


def _write(alembic, imath, temporary: Path, animation: Animation) -> None:
    Abc, AbcGeom = alembic.Abc, alembic.AbcGeom
    trajectory = animation.trajectory
    archive = Abc.OArchive(str(temporary))
    index = archive.addTimeSampling(alembic.AbcCoreAbstract.TimeSampling(1.0 / animation.fps, 0.0))
    top = archive.getTop()

    def write_mesh(name, frames_of_points, triangles, uv=None, uv_scope=AbcGeom.GeometryScope.kVertexScope):
        mesh = AbcGeom.OPolyMesh(top, name, index)
        schema = mesh.getSchema()
        clockwise = triangles[:, [0, 2, 1]].astype(np.int32).ravel()
        counts = imath.IntArray(len(triangles))
        indices = imath.IntArray(len(clockwise))
        for k in range(len(triangles)):
            counts[k] = 3
        for k, value in enumerate(clockwise.tolist()):
            indices[k] = value
        for points in frames_of_points:
            y_up = points.astype(np.float64) @ AXES_Y_UP.T
            positions = imath.V3fArray(len(y_up))
            for k, (a, b, c) in enumerate(y_up.tolist()):
                positions[k] = imath.V3f(a, b, c)
            sample = AbcGeom.OPolyMeshSchemaSample(positions, indices, counts)
            if uv is not None:
                coordinates = imath.V2fArray(len(uv))
                for k, (u, v) in enumerate(uv.tolist()):
                    coordinates[k] = imath.V2f(u, v)
                sample.setUVs(AbcGeom.OV2fGeomParamSample(coordinates, uv_scope))
            schema.set(sample)

    weld = trajectory.welded  # stitched particles as one point; their uvs then per face corner, clockwise too
    if weld.trivial:
        write_mesh("cloth", trajectory.x, trajectory.triangles, trajectory.uv)
    else:
        corner_uv = trajectory.uv[trajectory.triangles[:, [0, 2, 1]]].reshape(-1, 2)
        write_mesh("cloth", (weld.points(x) for x in trajectory.x), weld.faces, corner_uv,
                   AbcGeom.GeometryScope.kFacevaryingScope)  # fmt: skip
    for shape, static in zip(animation.colliders, animation.is_static):
        frames = range(1 if static else trajectory.frame_count + 1)
        write_mesh(shape.name, [animation.collider_world(shape, frame) for frame in frames], shape.triangles)
    del archive  # closes and flushes the file


def _imath(alembic):
    """The Imath types the bindings ship (module names differ between builds)."""
    import importlib

    for name in ("imath", "alembic3d.imath", "Imath"):
        try:
            return importlib.import_module(name)
        except ImportError:
            continue
    return getattr(alembic, "imath")
