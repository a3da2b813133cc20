"""Headless OpenGL previews with moderngl on an EGL context (Mesa's software rasteriser works).

The cloth is lit from both sides with a different colour front (the side its counter-clockwise
triangles face) and back; colliders are grey; a checkered floor catches a soft shadow (a shadow map
filtered with 5 x 5 percentage-closer taps); 4x multisampling smooths the edges.
"""

import numpy as np

from clothsim.geometry.mesh import vertex_normals
from clothsim.render.camera import Camera, frame_points, orthographic
from clothsim.sim.recording import Animation

FRONT = (0.80, 0.24, 0.20)
BACK = (0.93, 0.84, 0.62)
COLLIDER = (0.56, 0.61, 0.68)
FLOOR = (0.86, 0.86, 0.84)
LIGHT = np.array([-0.35, -0.55, -1.0]) / np.linalg.norm([-0.35, -0.55, -1.0])

VERTEX = """
#version 330
uniform mat4 view_projection;
uniform mat4 light_projection;
uniform mat4 model;
in vec3 in_position;
in vec3 in_normal;
out vec3 v_normal;
out vec3 v_world;
out vec4 v_light;
void main() {
    vec4 world = model * vec4(in_position, 1.0);
    v_world = world.xyz;
    v_normal = mat3(model) * in_normal;
    v_light = light_projection * world;
    gl_Position = view_projection * world;
}
"""

FRAGMENT = """
#version 330
uniform vec3 light_direction;
uniform vec3 eye;
uniform vec3 front_color;
uniform vec3 back_color;
uniform float checker;
uniform sampler2DShadow shadow_map;
in vec3 v_normal;
in vec3 v_world;
in vec4 v_light;
out vec4 color;
float lit() {
    vec3 p = v_light.xyz / v_light.w * 0.5 + 0.5;
    if (p.x < 0.0 || p.x > 1.0 || p.y < 0.0 || p.y > 1.0 || p.z > 1.0) return 1.0;
    vec2 texel = 1.0 / vec2(textureSize(shadow_map, 0));
    float sum = 0.0;
    for (int i = -2; i <= 2; i++)
        for (int j = -2; j <= 2; j++)
            sum += texture(shadow_map, vec3(p.xy + vec2(i, j) * texel * 1.5, p.z - 0.0015));
    return sum / 25.0;
}
void main() {
    vec3 n = normalize(v_normal);
    vec3 base = front_color;
    if (!gl_FrontFacing) { n = -n; base = back_color; }
    if (checker > 0.0) {
        float cell = mod(floor(v_world.x / checker) + floor(v_world.y / checker), 2.0);
        base *= 0.92 + 0.08 * cell;
    }
    vec3 l = -light_direction;
    vec3 v = normalize(eye - v_world);
    float shadow = lit();
    float diffuse = max(dot(n, l), 0.0);
    float fill = 0.25 * max(dot(n, -l * vec3(1.0, 1.0, -1.0)), 0.0);
    float specular = pow(max(dot(n, normalize(l + v)), 0.0), 40.0) * 0.12;
    vec3 c = base * (0.30 + fill + 0.70 * diffuse * shadow) + specular * shadow;
    color = vec4(pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);
}
"""

DEPTH_FRAGMENT = """
#version 330
void main() {}
"""


def create_context():
    """Return a standalone moderngl context, EGL first (headless), then the platform default."""
    import moderngl

    try:
        return moderngl.create_standalone_context(backend="egl")
    except Exception:
        return moderngl.create_standalone_context()


def _model_matrix(center: np.ndarray, quaternion: np.ndarray) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    w, x, y, z = quaternion
    matrix = np.eye(4)
    matrix[:3, :3] = Rotation.from_quat([x, y, z, w]).as_matrix()
    matrix[:3, 3] = center
    return matrix


def is_floor(animation: Animation, shape) -> bool:
    """True for a horizontal plane collider: pictures show it as the floor square, not as its own mesh."""
    if not shape.name.startswith("plane"):
        return False
    normal = _model_matrix(animation.shape_x(shape)[0], animation.shape_q(shape)[0])[:3, 2]
    return bool(normal[2] > 0.999)


def floor_height(animation: Animation) -> float:
    """The floor: a horizontal plane collider's height, else just below everything."""
    t = animation.trajectory
    for shape in animation.colliders:
        if is_floor(animation, shape):
            return float(animation.shape_x(shape)[0, 2])
    return float(t.x[..., 2].min()) - 0.01


def floor_quad(animation: Animation, points: np.ndarray) -> np.ndarray:
    """The four corners [m] of a floor square at ``floor_height``, wide enough to catch the shadow of ``points``."""
    low, high = points.min(axis=0), points.max(axis=0)
    center, half = 0.5 * (low + high), 2.25 * max(float(np.linalg.norm(high - low)), 0.5)
    z = floor_height(animation)
    return np.array(
        [[center[0] + dx * half, center[1] + dy * half, z] for dx, dy in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    )


def scene_points(animation: Animation) -> np.ndarray:
    """Every point a picture of the run should show: the cloth at every frame and the bounded colliders."""
    t = animation.trajectory
    points = [t.x.reshape(-1, 3)]
    for shape in animation.colliders:
        if not shape.name.startswith("plane"):
            for frame in range(0, t.frame_count + 1, max(1, t.frame_count // 20)):
                points.append(animation.collider_world(shape, frame))
    return np.concatenate(points).astype(np.float64)


class Renderer:
    """Draws frames of one run; reuses its context and buffers from frame to frame."""

    def __init__(
        self,
        animation: Animation,
        size: tuple[int, int],
        camera: Camera | None = None,
        *,
        azimuth: float = -55.0,
        elevation: float = 22.0,
    ) -> None:
        """Set up for ``size`` (width, height) [px]; without ``camera``, frame the run from azimuth, elevation [deg]."""
        self.animation, self.size = animation, size
        self.ctx = create_context()
        ctx = self.ctx
        self.program = ctx.program(vertex_shader=VERTEX, fragment_shader=FRAGMENT)
        self.depth_program = ctx.program(vertex_shader=VERTEX, fragment_shader=DEPTH_FRAGMENT)
        points = scene_points(animation)
        self.camera = camera or frame_points(points, azimuth=azimuth, elevation=elevation, aspect=size[0] / size[1])
        low, high = points.min(axis=0), points.max(axis=0)
        center = 0.5 * (low + high)
        extent = 0.75 * max(float(np.linalg.norm(high - low)), 0.5)
        self.floor = self._mesh(floor_quad(animation, points), np.array([[0, 1, 2], [0, 2, 3]]))
        self.cloth_triangles = animation.trajectory.triangles
        self.cloth = self._mesh(animation.trajectory.x[0], self.cloth_triangles, dynamic=True)
        self.colliders = [
            (shape, self._mesh(shape.vertices, shape.triangles, dynamic=animation.is_deforming(shape)))
            for shape in animation.colliders
            if not is_floor(animation, shape)
        ]
        # light: orthographic, looking along LIGHT at the scene's bounding sphere
        from clothsim.render.camera import look_at

        radius = 0.5 * float(np.linalg.norm(high - low)) + 0.1
        light_eye = center - LIGHT * 3 * radius
        self.light_projection = orthographic(radius * 1.2, 0.01, 6 * radius) @ look_at(
            light_eye, center, np.array([0.0, 1.0, 0.0])
        )
        self.shadow_texture = ctx.depth_texture((2048, 2048))
        self.shadow_texture.compare_func = "<="
        self.shadow_texture.repeat_x = self.shadow_texture.repeat_y = False
        self.shadow_fbo = ctx.framebuffer(depth_attachment=self.shadow_texture)
        width, height = size
        self.msaa_fbo = ctx.framebuffer(color_attachments=[ctx.renderbuffer(size, samples=4)],
                                        depth_attachment=ctx.depth_renderbuffer(size, samples=4))  # fmt: skip
        self.resolve_fbo = ctx.framebuffer(color_attachments=[ctx.renderbuffer(size)])
        near = 0.01
        far = float(np.linalg.norm(self.camera.eye - center)) + 8 * extent
        self.view_projection = self.camera.projection(width / height, near, far) @ self.camera.view()

    def _mesh(self, vertices: np.ndarray, triangles: np.ndarray, *, dynamic: bool = False):
        ctx = self.ctx
        vertices = np.asarray(vertices, dtype=np.float64)
        data = np.hstack([vertices, vertex_normals(vertices, np.asarray(triangles))]).astype("f4")
        vbo = ctx.buffer(data.tobytes(), dynamic=dynamic)
        ibo = ctx.buffer(np.asarray(triangles, dtype="i4").tobytes())
        arrays = [
            ctx.vertex_array(self.program, [(vbo, "3f 3f", "in_position", "in_normal")], ibo),
            ctx.vertex_array(self.depth_program, [(vbo, "3f 12x", "in_position")], ibo),  # normals unused
        ]
        return vbo, arrays

    def render(self, frame: int) -> np.ndarray:
        """Return frame ``frame`` as an RGB image, shape (height, width, 3), uint8."""
        import moderngl

        ctx, t = self.ctx, self.animation.trajectory
        x = t.x[frame].astype(np.float64)
        vbo, _ = self.cloth
        vbo.write(np.hstack([x, vertex_normals(x, self.cloth_triangles)]).astype("f4").tobytes())
        draws = [(self.cloth, np.eye(4), FRONT, BACK, 0.0), (self.floor, np.eye(4), FLOOR, FLOOR, 0.25)]
        for shape, mesh in self.colliders:
            if self.animation.is_deforming(shape):
                vertices = self.animation.shape_vertices(shape, frame)
                mesh[0].write(np.hstack([vertices, vertex_normals(vertices, shape.triangles)]).astype("f4").tobytes())
            model = _model_matrix(self.animation.shape_x(shape)[frame], self.animation.shape_q(shape)[frame])
            draws.append((mesh, model, COLLIDER, COLLIDER, 0.0))

        # shadow pass
        ctx.enable(moderngl.DEPTH_TEST)
        ctx.disable(moderngl.CULL_FACE)
        self.shadow_fbo.use()
        self.shadow_fbo.clear(depth=1.0)
        self.depth_program["view_projection"].write(self.light_projection.T.astype("f4").tobytes())
        for (_, arrays), model, *_ in draws[:1] + draws[2:]:  # the floor casts nothing
            self.depth_program["model"].write(model.T.astype("f4").tobytes())
            arrays[1].render()

        # colour pass
        self.msaa_fbo.use()
        self.msaa_fbo.clear(0.97, 0.97, 0.98, 1.0)
        program = self.program
        program["view_projection"].write(self.view_projection.T.astype("f4").tobytes())
        program["light_projection"].write(self.light_projection.T.astype("f4").tobytes())
        program["light_direction"].value = tuple(LIGHT)
        program["eye"].value = tuple(self.camera.eye)
        self.shadow_texture.use(location=0)
        program["shadow_map"].value = 0
        for (_, arrays), model, front, back, checker in draws:
            program["model"].write(model.T.astype("f4").tobytes())
            program["front_color"].value, program["back_color"].value = front, back
            program["checker"].value = checker
            arrays[0].render()
        ctx.copy_framebuffer(self.resolve_fbo, self.msaa_fbo)
        width, height = self.size
        image = np.frombuffer(self.resolve_fbo.read(components=3), dtype=np.uint8).reshape(height, width, 3)
        return image[::-1].copy()  # OpenGL rows run bottom to top

    def release(self) -> None:
        self.ctx.release()
