"""Preview images: not blank, the cloth where it projects with its front and back colours, colliders
visible, a shadow on the floor; videos readable; a fallback without OpenGL."""

import dataclasses

import numpy as np
import pytest

from clothsim.geometry.colliders import ColliderPlane, ColliderSphere
from clothsim.geometry.grid import build_grid
from clothsim.render import gl
from clothsim.render.preview import render_frames
from clothsim.run import write_previews
from clothsim.sim.recording import Animation, Trajectory, shapes_of

SIZE = (320, 240)


def _opengl() -> bool:
    try:
        gl.create_context().release()
        return True
    except Exception:
        return False


needs_opengl = pytest.mark.skipif(not _opengl(), reason="no OpenGL 3.3 context (make system installs Mesa's EGL)")


def still_scene(*, flip: bool = False) -> Animation:
    """A 1 m cloth lying flat at z = 0.5 (front up, or down when flipped), a sphere beside it, a floor."""
    mesh = build_grid((10, 10), (1.0, 1.0), center=(0.0, 0.0, 0.5))
    triangles = mesh.triangles[:, [0, 2, 1]] if flip else mesh.triangles
    colliders = (ColliderSphere(center=(1.0, 0.0, 0.3), radius=0.3), ColliderPlane())
    x = np.stack([mesh.x, mesh.x]).astype(np.float32)
    centers = np.array([[[1.0, 0.0, 0.3], [0.0, 0.0, 0.0]]] * 2)
    trajectory = Trajectory(x=x, t=np.array([0.0, 0.1]), triangles=triangles, x_rest=mesh.x, uv=mesh.uv, scene="",
                            colliders_x=centers, colliders_q=np.tile((1.0, 0.0, 0.0, 0.0), (2, 2, 1)),
                            bodies_x=np.zeros((2, 0, 3)), bodies_q=np.zeros((2, 0, 4)))  # fmt: skip
    return Animation(name="still", trajectory=trajectory, fps=10.0, colliders=shapes_of(colliders, ["sphere", "plane"]))


def pixel_of(renderer, point):
    clip = renderer.view_projection @ np.append(point, 1.0)
    ndc = clip[:3] / clip[3]
    width, height = renderer.size
    return int((1 - (ndc[1] + 1) / 2) * height), int((ndc[0] + 1) / 2 * width)


@pytest.mark.parametrize("flip, expected", [(False, gl.FRONT), (True, gl.BACK)])
@needs_opengl
def test_cloth_shows_its_front_or_back_colour_where_it_projects(flip, expected):
    animation = still_scene(flip=flip)
    renderer = gl.Renderer(animation, SIZE, gl.frame_points(gl.scene_points(animation), elevation=60.0, aspect=4 / 3))
    image = renderer.render(1)
    assert image.shape == (240, 320, 3) and image.std() > 10  # not blank
    row, column = pixel_of(renderer, np.array([-0.2, 0.1, 0.5]))
    patch = image[row - 2 : row + 3, column - 2 : column + 3].reshape(-1, 3).mean(axis=0)
    hue = patch / patch.max()
    reference = np.array(expected) ** (1 / 2.2)  # the shader writes gamma-encoded colour
    reference = reference / reference.max()
    assert np.abs(hue - reference).max() < 0.2, (patch, expected)
    # the sphere beside the cloth is drawn in the collider grey-blue (blue the largest channel)
    row, column = pixel_of(renderer, np.array([1.0, 0.0, 0.6]))
    sphere = image[row - 1 : row + 2, column - 1 : column + 2].reshape(-1, 3).mean(axis=0)
    assert sphere[2] > sphere[0] and abs(sphere[2] - sphere[0]) > 5
    renderer.release()


@needs_opengl
def test_floor_shadow_under_the_cloth():
    animation = still_scene()
    renderer = gl.Renderer(animation, SIZE, gl.frame_points(gl.scene_points(animation), elevation=35.0, aspect=4 / 3))
    image = renderer.render(1).astype(float)
    # the light comes from above, a little from -x -y: the shadow falls towards +x +y of the cloth
    shadow_at = np.array([0.0, 0.0, 0.5]) + gl.LIGHT * (0.5 / -gl.LIGHT[2])
    row, column = pixel_of(renderer, shadow_at)
    far_row, far_column = pixel_of(renderer, np.array([-1.4, 1.2, 0.0]))
    if not (0 <= row < 240 and 0 <= column < 320 and 0 <= far_row < 240 and 0 <= far_column < 320):
        pytest.fail("test points left the picture")
    assert image[row, column].mean() < 0.8 * image[far_row, far_column].mean()
    renderer.release()


def test_png_mp4_gif_files(tmp_path):
    import imageio.v3 as iio

    animation = still_scene()
    written = write_previews(tmp_path, animation, ["png", "mp4", "gif"], size=SIZE)
    assert [p.name for p in written] == ["preview.png", "preview.mp4", "preview.gif"]
    assert iio.imread(tmp_path / "preview.png").shape == (240, 320, 3)
    video = iio.imread(tmp_path / "preview.mp4", plugin="FFMPEG")
    assert video.shape[0] == 2 and video.shape[1:3] == (240, 320)
    assert iio.imread(tmp_path / "preview.gif").shape[1:3] == (120, 160)


def test_fallback_without_opengl(monkeypatch):
    def broken():
        raise RuntimeError("no EGL here")

    monkeypatch.setattr(gl, "create_context", broken)
    with pytest.warns(UserWarning, match="drawing with matplotlib"):
        (image,) = list(render_frames(still_scene(), [1], size=SIZE))
    assert image.shape == (240, 320, 3) and image.std() > 10
    red = (image[:, :, 0].astype(int) - image[:, :, 2]) > 60
    assert red.mean() > 0.01  # the cloth's front colour is in the picture


def test_render_command(tmp_path, capsys):
    from clothsim.cli.main import main
    from clothsim.io.scene import load_scene
    from clothsim.run import run_scene

    run_scene(load_scene("sphere", ["output.frames=4", "cloth.resolution=[6, 6]", "output.formats=[]"]), tmp_path)
    assert main(["render", str(tmp_path), "--frames", "0-4:2", "--size", "160x120", "--camera", "30,40"]) == 0
    assert sorted(p.name for p in tmp_path.glob("preview_*.png")) == [
        "preview_0000.png",
        "preview_0002.png",
        "preview_0004.png",
    ]
    capsys.readouterr()
    for argv, message in ((["--frames", "0-9"], "frames must lie in 0..4"), (["--size", "big"], "--size big"),
                          (["--format", "avi"], "--format avi: unknown format")):  # fmt: skip
        assert main(["render", str(tmp_path), *argv]) == 2
        assert message in capsys.readouterr().err


def test_path_traced_still(tmp_path):
    from clothsim.render.pathtrace import render_pathtraced

    animation = still_scene()
    image = render_pathtraced(animation, 1, size=(160, 120), samples=16, elevation=60.0)
    assert image.shape == (120, 160, 3) and image.std() > 10
    red = (image[:, :, 0].astype(int) - image[:, :, 2]) > 40
    assert 0.02 < red.mean() < 0.8  # the cloth's front, seen from above


def test_render_high_quality_command(tmp_path, capsys):
    from clothsim.cli.main import main
    from clothsim.io.scene import load_scene
    from clothsim.run import run_scene

    run_scene(load_scene("sphere", ["output.frames=2", "cloth.resolution=[6, 6]", "output.formats=[]"]), tmp_path)
    assert main(["render", str(tmp_path), "--quality", "high", "--size", "64x48", "--samples", "4"]) == 0
    assert (tmp_path / "preview_high.png").is_file()


@needs_opengl
def test_a_tilted_plane_is_drawn_and_a_horizontal_one_is_the_floor():
    animation = still_scene()
    plane = animation.colliders[1]
    assert gl.is_floor(animation, plane)
    turned = np.array(animation.trajectory.colliders_q)
    turned[:, 1] = (np.cos(np.pi / 8), np.sin(np.pi / 8), 0.0, 0.0)  # 45 degrees about x
    leaning = Animation(name="lean", fps=10.0, colliders=animation.colliders,
                        trajectory=dataclasses.replace(animation.trajectory, colliders_q=turned))  # fmt: skip
    assert not gl.is_floor(leaning, plane)
    renderer = gl.Renderer(leaning, SIZE)
    assert [shape.name for shape, _ in renderer.colliders] == ["sphere_0", "plane_1"]
    renderer.release()


@needs_opengl
def test_a_deforming_collider_is_drawn_as_it_is_at_each_frame():
    """A ball beside the cloth that grows from 0.15 m to 0.3 m in radius between the two frames: a point 0.25 m
    above its centre shows the floor-lit background at frame 0 and the collider's grey-blue at frame 1."""
    import trimesh

    from clothsim.geometry.colliders import ColliderDeformingMesh

    sphere = trimesh.creation.icosphere(subdivisions=3, radius=1.0)
    v = np.asarray(sphere.vertices)
    ball = ColliderDeformingMesh(triangles=np.asarray(sphere.faces, np.int32), times=np.array([0.0, 0.1]),
                                 samples=np.stack([0.15 * v, 0.3 * v]), translate=(1.0, 0.0, 0.3))  # fmt: skip
    still = still_scene()
    shapes = shapes_of((ball, ColliderPlane()), ["mesh", "plane"], times=still.trajectory.t)
    animation = dataclasses.replace(still, colliders=shapes)
    renderer = gl.Renderer(animation, SIZE, gl.frame_points(gl.scene_points(animation), elevation=10.0, aspect=4 / 3))
    row, column = pixel_of(renderer, np.array([1.0, 0.0, 0.3 + 0.25]))
    small, large = (renderer.render(frame)[row - 1 : row + 2, column - 1 : column + 2].reshape(-1, 3).mean(axis=0)
                    for frame in (0, 1))  # fmt: skip
    renderer.release()
    assert large[2] > large[0] + 5  # the ball's grey-blue
    assert np.abs(small - large).max() > 10  # and not yet at frame 0
