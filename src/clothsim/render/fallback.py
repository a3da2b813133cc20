"""Preview without OpenGL: matplotlib's 3D axes, two-sided colours, no shadow. Slow but always there."""

import numpy as np

from clothsim.core.optional import require
from clothsim.render.gl import BACK, COLLIDER, FRONT, is_floor, scene_points
from clothsim.sim.recording import Animation


class FallbackRenderer:
    def __init__(self, animation: Animation, size: tuple[int, int], *, azimuth: float, elevation: float) -> None:
        require("matplotlib", "render")
        self.animation, self.size, self.azimuth, self.elevation = animation, size, azimuth, elevation
        points = scene_points(animation)
        self.low, self.high = points.min(axis=0), points.max(axis=0)

    def render(self, frame: int) -> np.ndarray:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from mpl_toolkits.mplot3d.art3d import Poly3DCollection

        t = self.animation.trajectory
        width, height = self.size
        figure = plt.figure(figsize=(width / 100, height / 100), dpi=100)
        axes = figure.add_subplot(projection="3d")
        triangles = t.x[frame][t.triangles]
        normals = np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0])
        eye = np.array([np.cos(np.radians(self.elevation)) * np.cos(np.radians(self.azimuth)),
                        np.cos(np.radians(self.elevation)) * np.sin(np.radians(self.azimuth)),
                        np.sin(np.radians(self.elevation))])  # fmt: skip
        colors = np.where((normals @ eye > 0)[:, None], FRONT, BACK)
        axes.add_collection3d(Poly3DCollection(triangles, facecolors=colors, linewidths=0))
        for shape in self.animation.colliders:
            if not is_floor(self.animation, shape):
                vertices = self.animation.collider_world(shape, frame)
                axes.add_collection3d(
                    Poly3DCollection(vertices[shape.triangles], facecolors=COLLIDER, linewidths=0, alpha=0.6)
                )
        center, radius = 0.5 * (self.low + self.high), 0.5 * np.max(self.high - self.low)
        for setter, c in zip((axes.set_xlim, axes.set_ylim, axes.set_zlim), center):
            setter(c - radius, c + radius)
        axes.view_init(elev=self.elevation, azim=self.azimuth)
        axes.set_axis_off()
        figure.canvas.draw()
        image = np.asarray(figure.canvas.buffer_rgba())[:, :, :3].copy()
        plt.close(figure)
        return image

    def release(self) -> None:
        pass
