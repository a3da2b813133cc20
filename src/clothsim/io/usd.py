"""USD: the cloth as a UsdGeom.Mesh with time-sampled points and normals, colliders as meshes with
(animated) transforms, a deforming mesh's points time-sampled too. Z up, metres, time codes = frames."""

import os
from pathlib import Path

import numpy as np

from clothsim.geometry.mesh import vertex_normals
from clothsim.sim.recording import Animation


def write_usd(out_dir: str | Path, animation: Animation, *, suffix: str = ".usdc") -> list[Path]:
    """Write ``<name><suffix>`` (.usdc binary, .usda text or .usdz package) with usd-core."""
    from clothsim.core.optional import require

    require("pxr", "export")
    from pxr import Gf, Sdf, Usd, UsdGeom, Vt

    trajectory = animation.trajectory
    path = Path(out_dir) / f"{animation.name}{suffix}"
    path.parent.mkdir(parents=True, exist_ok=True)
    layer_path = (
        path.with_name(f".{path.stem}.part.usdc") if suffix == ".usdz" else path.with_name(f".{path.name}.part{suffix}")
    )
    stage = Usd.Stage.CreateNew(str(layer_path))
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.z)
    UsdGeom.SetStageMetersPerUnit(stage, 1.0)
    stage.SetTimeCodesPerSecond(animation.fps)
    stage.SetFramesPerSecond(animation.fps)
    stage.SetStartTimeCode(0)
    stage.SetEndTimeCode(trajectory.frame_count)
    world = UsdGeom.Xform.Define(stage, "/World")
    stage.SetDefaultPrim(world.GetPrim())

    # the cloth, stitched particles welded into one point each (their uvs then face-varying)
    weld = trajectory.welded
    cloth = UsdGeom.Mesh.Define(stage, "/World/Cloth")
    cloth.CreateSubdivisionSchemeAttr(UsdGeom.Tokens.none)
    cloth.CreateOrientationAttr(UsdGeom.Tokens.rightHanded)
    cloth.CreateDoubleSidedAttr(True)
    cloth.CreateFaceVertexCountsAttr(Vt.IntArray([3] * len(weld.faces)))
    cloth.CreateFaceVertexIndicesAttr(Vt.IntArray(weld.faces.astype(int).ravel().tolist()))
    uv_scope = UsdGeom.Tokens.vertex if weld.trivial else UsdGeom.Tokens.faceVarying
    uv = trajectory.uv if weld.trivial else trajectory.uv[trajectory.triangles].reshape(-1, 2)
    st = UsdGeom.PrimvarsAPI(cloth).CreatePrimvar("st", Sdf.ValueTypeNames.TexCoord2fArray, uv_scope)
    st.Set(Vt.Vec2fArray.FromNumpy(uv.astype(np.float32)))
    points, normals = cloth.CreatePointsAttr(), cloth.CreateNormalsAttr()
    cloth.SetNormalsInterpolation(UsdGeom.Tokens.vertex)
    extent = cloth.CreateExtentAttr()
    for frame, x in enumerate(trajectory.x):
        p = weld.points(x)
        points.Set(Vt.Vec3fArray.FromNumpy(p.astype(np.float32)), frame)
        normals.Set(Vt.Vec3fArray.FromNumpy(vertex_normals(p, weld.faces).astype(np.float32)), frame)
        extent.Set(Vt.Vec3fArray([Gf.Vec3f(*p.min(axis=0).tolist()), Gf.Vec3f(*p.max(axis=0).tolist())]), frame)

    # the colliders
    UsdGeom.Scope.Define(stage, "/World/Colliders")
    for shape, static in zip(animation.colliders, animation.is_static):
        mesh = UsdGeom.Mesh.Define(stage, f"/World/Colliders/{shape.name}")
        mesh.CreateSubdivisionSchemeAttr(UsdGeom.Tokens.none)
        points = mesh.CreatePointsAttr(Vt.Vec3fArray.FromNumpy(shape.vertices.astype(np.float32)))
        if animation.is_deforming(shape):  # a deforming mesh: its points time-sampled, in its own frame
            for frame in range(trajectory.frame_count + 1):
                points.Set(Vt.Vec3fArray.FromNumpy(shape.frames[frame].astype(np.float32)), frame)
        mesh.CreateFaceVertexCountsAttr(Vt.IntArray([3] * len(shape.triangles)))
        mesh.CreateFaceVertexIndicesAttr(Vt.IntArray(shape.triangles.astype(int).ravel().tolist()))
        translate = mesh.AddTranslateOp(UsdGeom.XformOp.PrecisionDouble)
        orient = mesh.AddOrientOp(UsdGeom.XformOp.PrecisionDouble)
        frames = [0] if static else range(trajectory.frame_count + 1)
        for frame in frames:
            w, qx, qy, qz = animation.shape_q(shape)[frame]
            time = Usd.TimeCode.Default() if static else frame
            translate.Set(Gf.Vec3d(*animation.shape_x(shape)[frame].tolist()), time)
            orient.Set(Gf.Quatd(float(w), float(qx), float(qy), float(qz)), time)
    stage.GetRootLayer().Save()
    if suffix == ".usdz":
        from pxr import UsdUtils

        packaged = path.with_name(f".{path.name}.part.usdz")
        UsdUtils.CreateNewUsdzPackage(str(layer_path), str(packaged))
        os.replace(packaged, path)
        layer_path.unlink()
    else:
        os.replace(layer_path, path)
    return [path]
