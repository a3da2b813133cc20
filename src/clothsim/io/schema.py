"""The scene schema: every key with its type, range, unit and default.

Units are written at the end of each description in brackets; error messages quote them.
"""

import difflib
import re
from pathlib import Path
from typing import Annotated, Literal

from pydantic import (
    AfterValidator,
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    PlainValidator,
    WithJsonSchema,
    field_validator,
    model_validator,
)

from clothsim.geometry.stencil import NEIGHBOURHOODS
from clothsim.io.animated_mesh import ANIMATED_MESH_SUFFIXES
from clothsim.io.fabrics import preset_names
from clothsim.sim.residual import DEFAULT_TOLERANCE
from clothsim.solvers import DEFAULT_SOLVER, SOLVERS


def _as_tuple(value):
    """TOML arrays arrive as lists; fixed-length vectors are tuples (strict mode converts nothing else)."""
    return tuple(value) if isinstance(value, list) else value


def _as_pair(value):
    """A grid's [nx, ny], or one number (a disc's rings, or a square grid) standing for both."""
    if isinstance(value, int) and not isinstance(value, bool):
        return (value, value)
    return _as_tuple(value)


def _integer(value):
    """Literal choices compare equal to floats (8.0 == 8); a count must be written as an integer."""
    if isinstance(value, bool) or not isinstance(value, int):
        raise ValueError("input should be 4, 8 or 24")
    return value


def _auto_or_count(value):
    """``"auto"`` or a whole number >= 1 (one error message, not one per union member)."""
    if value == "auto" or (isinstance(value, int) and not isinstance(value, bool) and value >= 1):
        return value
    raise ValueError('must be "auto" or an integer >= 1')


AutoCount = Annotated[
    Literal["auto"] | int,
    PlainValidator(_auto_or_count),
    WithJsonSchema({"anyOf": [{"const": "auto"}, {"type": "integer", "minimum": 1}]}),
]
Positive = Annotated[float, Field(gt=0)]
Vec3 = Annotated[tuple[float, float, float], BeforeValidator(_as_tuple)]
Positive3 = Annotated[tuple[Positive, Positive, Positive], BeforeValidator(_as_tuple)]
NonNegative = Annotated[float, Field(ge=0)]
WarpWeft = NonNegative | Annotated[tuple[NonNegative, NonNegative], BeforeValidator(_as_tuple)]


class Section(BaseModel):
    """A scene table: unknown keys, NaN and infinity are rejected, and nothing is coerced (no "1" for 1)."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False, strict=True)


def _increasing(keyframes) -> None:
    times = [key.t for key in keyframes]
    if any(b <= a for a, b in zip(times, times[1:])):
        raise ValueError("keyframes: times must increase")


class HandleKeyframeSection(Section):
    t: float = Field(ge=0, description="Time of this pose [s]")
    offset: Vec3 = Field((0.0, 0.0, 0.0), description="Move of the held particles' rest centroid [m]")
    rotation: Vec3 = Field((0.0, 0.0, 0.0), description="Rotation about that centroid, x then y then z [deg]")


def _selectors(value):
    """One pin selector or a list of them."""
    return [value] if isinstance(value, str) else value


class HandleSection(Section):
    pin: Annotated[list[str], BeforeValidator(_selectors)] = Field(
        description='The particles held: a pin selector or a list of them, as cloth.pin ("within:R" included)'
    )
    keyframes: list[HandleKeyframeSection] = Field(
        [], description="Poses over time, linear in the offset and slerp in the rotation; none: held still"
    )
    attach: str | None = Field(
        None,
        description='Follow an object rigidly from the particles\' offsets to it at t = 0: "bodies[K]" (two-way: the '
        'body feels the cloth\'s pull and weight) or "colliders[K]"; instead of keyframes',
    )
    release: float | None = Field(None, ge=0, description="When the handle lets go [s]; default: never")

    @field_validator("attach")
    @classmethod
    def _object(cls, attach: str | None) -> str | None:
        if attach is not None and not re.fullmatch(r"(bodies|colliders)\[\d+\]", attach):
            raise ValueError('expected "bodies[K]" or "colliders[K]"')
        return attach

    @model_validator(mode="after")
    def _one_motion(self):
        _increasing(self.keyframes)
        if self.keyframes and self.attach is not None:
            raise ValueError("give keyframes or attach, not both")
        if not self.pin:
            raise ValueError("pin: name the particles held")
        return self


class StitchSection(Section):
    a: Annotated[list[str], BeforeValidator(_selectors)] = Field(
        description="One side: a pin selector or a list of them; its particles in ascending index order"
    )
    b: Annotated[list[str], BeforeValidator(_selectors)] = Field(
        description="The other side, as many particles, joined to a's in ascending index order"
    )
    reverse: bool = Field(False, description="Join a's particles to b's in descending index order")
    sewing_time: NonNegative = Field(
        0.0, description="The pairs are pulled closed from their rest distance over this time, then held [s]"
    )


def _panel_edge(value):
    """A seam's side: ``"name:k"``, edge k of the named panel (from its corner k to corner k + 1)."""
    if not isinstance(value, str) or not re.fullmatch(r"[^:\s]+:\d+", value):
        raise ValueError('expected "panel:K", a panel\'s name and one of its outline edges, e.g. "front:2"')
    return value


class WrapSection(Section):
    radius: Positive = Field(description="Radius of the cylinder the panel is bent around [m]")
    axis: Literal["x", "y"] = Field("y", description="The pattern axis the cylinder runs along")


class PanelSection(Section):
    name: str = Field(description='Unique name; seams and pins name its outline edges as "name:K"')
    outline: list[Annotated[tuple[float, float], BeforeValidator(_as_tuple)]] = Field(
        description="Corners in pattern space, counter-clockwise seen from the garment's outside; edge K runs from "
        "corner K to K + 1, the last back to the first [m]"
    )
    center: Vec3 = Field((0.0, 0.0, 1.0), description="Where the outline's area centroid goes [m]")
    rotation: Vec3 = Field(
        (0.0, 0.0, 0.0),
        description="Rotation about x, then y, then z, about the centroid; the panel's outside faces +z before it "
        "[deg]",
    )
    grain: float = Field(0.0, description="Warp direction in the pattern, from its x axis towards y [deg]")
    wrap: WrapSection | None = Field(
        None, description="Bend the panel around a cylinder before the rotation, its sides curling back (-z)"
    )


class SeamSection(Section):
    a: Annotated[str, BeforeValidator(_panel_edge)] = Field(description='One edge: "panel:K"')
    b: Annotated[str, BeforeValidator(_panel_edge)] = Field(description='The edge sewn to it, of equal length')
    reverse: bool = Field(False, description="Join a's start (corner K) to b's end instead of b's start")
    sewing_time: NonNegative = Field(
        0.5, description="The seam is pulled closed from its rest distance over this time, then held [s]"
    )


class ClothSection(Section):
    shape: Literal["grid", "disc", "panels"] = Field(
        "grid",
        description="Cloth builder: a rectangular particle grid, a disc with an isotropic triangulation, or a "
        "garment sewn from flat panels",
    )
    mesh: str | None = Field(
        None,
        description="Cloth from a mesh file (OBJ, STL, PLY; relative to the scene file) instead of a builder; "
        "its texture u gives the warp",
    )
    resolution: Annotated[
        tuple[Annotated[int, Field(ge=2)], Annotated[int, Field(ge=2)]], BeforeValidator(_as_pair)
    ] | None = Field(None, description="grid: particles along x (i) and y (j), each >= 2, default [32, 32]; "
                     "disc: rings of particles (one number), default 20")  # fmt: skip
    size: Annotated[tuple[Positive, Positive], BeforeValidator(_as_tuple)] = Field(
        (1.0, 1.0), description="grid only: side lengths along x and y [m]"
    )
    radius: Positive = Field(0.15, description="disc only: radius [m]")
    panels: list[PanelSection] = Field([], description="panels only: the garment's flat pieces")
    seams: list[SeamSection] = Field([], description="panels only: panel edges sewn together, then welded in exports")
    edge_length: Positive = Field(0.02, description="panels only: the triangles' edge length [m]")
    scale: Positive = Field(1.0, description="mesh only: scale of the file's vertices to metres [-]")
    center: Vec3 | None = Field(
        None,
        description="Where the builder's centre (or the mesh file's origin) goes, default [0, 0, 1] for "
        "builders and [0, 0, 0] for a mesh [m]",
    )
    rotation: Vec3 = Field((0.0, 0.0, 0.0), description="Rotation about x, then y, then z [deg]")
    model: Literal["springs", "continuum"] | None = Field(
        None,
        description="Elastic model: a spring network, or continuum membrane and bending; default continuum "
        "for xpbd, vbd, implicit_euler and any cloth that is not a grid, springs for relaxation and "
        "symplectic_euler on a grid",
    )
    neighbourhood: Annotated[Literal[4, 8, 24], BeforeValidator(_integer)] = Field(
        24, description=f"Spring stencil of a grid, one of {NEIGHBOURHOODS} (springs model)"
    )
    pin: list[str] = Field(
        [], description='Pinned particles: "edge:left", "corner:left-top", "i:A-B", "j:A-B" (grids), "index:K", '
        '"within:R", "outline:PANEL:K" (garments)'
    )
    handles: list[HandleSection] = Field(
        [], description="Particles moved by keyframes or by a body or collider, and let go at release"
    )
    stitches: list[StitchSection] = Field(
        [], description="Particle sets joined pair by pair at zero distance (a sheet's edges into a tube)"
    )
    thickness: Positive = Field(
        0.003, description="Thickness: layers of the cloth are kept this far apart, rigid bodies half of it [m]"
    )
    self_collision: bool = Field(True, description="Keep the cloth from passing through itself")
    self_friction: NonNegative = Field(0.3, description="Coulomb friction between layers of the cloth [-]")

    @model_validator(mode="after")
    def _panels_need_shape(self):
        if self.shape == "panels" and not self.panels:
            raise ValueError('shape = "panels" needs [[cloth.panels]]')
        if (self.panels or self.seams) and self.shape != "panels":
            raise ValueError('panels and seams need shape = "panels"')
        return self

    @field_validator("mesh")
    @classmethod
    def _exists(cls, path: str | None) -> str | None:
        if path is not None and not Path(path).is_file():
            raise ValueError("no such mesh file")
        return path

    @property
    def grid_resolution(self) -> tuple[int, int]:
        return (32, 32) if self.resolution is None else self.resolution

    @property
    def disc_rings(self) -> int:
        return 20 if self.resolution is None else self.resolution[0]


class SpringsSection(Section):
    structural: float = Field(200.0, ge=0, description="Stiffness of axis-neighbour springs [N/m]")
    shear: float = Field(50.0, ge=0, description="Stiffness of diagonal springs [N/m]")
    bend: float = Field(20.0, ge=0, description="Stiffness of springs two cells apart [N/m]")


class MaterialSection(Section):
    preset: str | None = Field(
        None,
        description="A measured fabric or a plain word for one (listed below); keys given here override it; "
        "without one, unspecified keys come from `cotton`",
    )
    density: float | None = Field(None, gt=0, description="Areal density [kg/m^2]")
    stretch: WarpWeft | None = Field(
        None, description="Uniaxial tensile stiffness E*h, one value or [warp, weft] [N/m]"
    )
    shear: NonNegative | None = Field(None, description="In-plane shear stiffness G*h [N/m]")
    poisson: float | None = Field(
        None, ge=-0.99, le=0.99, description="Poisson ratio nu_12: weft contraction per warp strain [-]"
    )
    bend: WarpWeft | None = Field(None, description="Bending rigidity, one value or [warp, weft] [N*m]")
    damping: float | None = Field(None, ge=0, description="Mass-proportional air damping, default 0.5 [1/s]")
    springs: SpringsSection | None = Field(
        None, description="Spring constants per class (springs model); default: derived from the SI material"
    )

    @field_validator("preset")
    @classmethod
    def _known(cls, name: str | None) -> str | None:
        if name is not None and name not in preset_names():
            close = difflib.get_close_matches(name, preset_names(), n=1)
            hint = f"; did you mean {close[0]!r}?" if close else ""
            raise ValueError(f"unknown preset{hint} (one of {', '.join(preset_names())})")
        return name


class SolverSection(Section):
    name: str = Field(DEFAULT_SOLVER, description=f"Solver: {', '.join(SOLVERS)}")
    substeps: AutoCount = Field(
        "auto",
        description="Steps per frame; auto: chosen each frame from the solver's stability limit and from accuracy "
        "(no particle moves more than half an edge per step); relaxation: 40",
    )
    iterations: AutoCount = Field(
        "auto",
        description="xpbd, vbd: sweeps per step; implicit_euler: Newton iterations per step; auto: until the "
        "residual is below solver.tolerance, at most solver.max_iterations",
    )
    max_iterations: Annotated[int, Field(ge=1)] | None = Field(
        None, description="Most sweeps (Newton iterations) per step when iterations = auto; default: the solver's own"
    )
    tolerance: float = Field(
        DEFAULT_TOLERANCE,
        gt=0,
        description="xpbd, vbd, implicit_euler: a step has converged when the incremental potential's gradient is "
        "below this fraction of the cloth's weight [-]",
    )
    gravity_step: float = Field(0.0002, gt=0, description="relaxation only: fall per step [m/step]")
    small_amount: float = Field(0.004, gt=0, description="relaxation only: move per unit strain [m/step]")

    @field_validator("name")
    @classmethod
    def _registered(cls, name: str) -> str:
        if name not in SOLVERS:
            raise ValueError(f"must be one of {', '.join(sorted(SOLVERS))}")
        return name


def _nonzero(vector: Vec3) -> Vec3:
    if not any(vector):
        raise ValueError("must be nonzero")
    return vector


NonzeroVec3 = Annotated[Vec3, AfterValidator(_nonzero)]


class KeyframeSection(Section):
    t: float = Field(ge=0, description="Time of this pose [s]")
    center: Vec3 | None = Field(None, description="Collider centre at t [m]; default: its scene position")
    rotation: Vec3 = Field(
        (0.0, 0.0, 0.0), description="Rotation about the centre on top of its own, x then y then z [deg]"
    )


class ColliderBase(Section):
    thickness: float = Field(0.002, ge=0, description="Contact offset kept from the surface [m]")
    friction: float = Field(0.3, ge=0, description="Static Coulomb friction coefficient [-]")
    kinetic_friction: float | None = Field(
        None, ge=0, description="Sliding Coulomb coefficient, default = friction [-]"
    )
    velocity: Vec3 = Field((0.0, 0.0, 0.0), description="Velocity of the collider's centre [m/s]")
    angular_velocity: Vec3 = Field((0.0, 0.0, 0.0), description="Spin about the centre, world axes [rad/s]")
    keyframes: list[KeyframeSection] = Field([], description="Poses over time (instead of velocities)")

    @model_validator(mode="after")
    def _one_motion(self):
        _increasing(self.keyframes)
        if self.keyframes and (any(self.velocity) or any(self.angular_velocity)):
            raise ValueError("give keyframes or velocity/angular_velocity, not both")
        return self


class PlaneSection(ColliderBase):
    type: Literal["plane"]
    point: Vec3 = Field((0.0, 0.0, 0.0), description="A point on the plane [m]")
    normal: NonzeroVec3 = Field((0.0, 0.0, 1.0), description="Outward normal, nonzero")


class SphereSection(ColliderBase):
    type: Literal["sphere"]
    center: Vec3 = Field((0.0, 0.0, 0.0), description="Centre [m]")
    radius: float = Field(0.5, gt=0, description="Radius [m]")


class BoxSection(ColliderBase):
    type: Literal["box"]
    center: Vec3 = Field((0.0, 0.0, 0.0), description="Centre [m]")
    size: Positive3 = Field((1.0, 1.0, 1.0), description="Full extents [m]")
    rotation: Vec3 = Field((0.0, 0.0, 0.0), description="Rotation about x, then y, then z [deg]")


class CylinderSection(ColliderBase):
    type: Literal["cylinder"]
    center: Vec3 = Field((0.0, 0.0, 0.0), description="Centre [m]")
    radius: float = Field(0.5, gt=0, description="Radius [m]")
    height: float = Field(1.0, gt=0, description="Height along the axis, caps included [m]")
    axis: NonzeroVec3 = Field((0.0, 0.0, 1.0), description="Axis direction")


class CapsuleSection(ColliderBase):
    type: Literal["capsule"]
    p0: Vec3 = Field((0.0, 0.0, -0.5), description="One end of the axis segment [m]")
    p1: Vec3 = Field((0.0, 0.0, 0.5), description="The other end [m]")
    radius: float = Field(0.25, gt=0, description="Radius [m]")


class TorusSection(ColliderBase):
    type: Literal["torus"]
    center: Vec3 = Field((0.0, 0.0, 0.0), description="Centre [m]")
    major_radius: float = Field(0.4, gt=0, description="Radius of the ring's centre line [m]")
    minor_radius: float = Field(0.1, gt=0, description="Radius of the tube [m]")
    axis: NonzeroVec3 = Field((0.0, 0.0, 1.0), description="Axis through the hole")


class MeshSection(ColliderBase):
    type: Literal["mesh"]
    path: str = Field(
        description="OBJ, STL or PLY file, or an Alembic (.abc) or USD (.usd, .usda, .usdc, .usdz) file whose mesh "
        "moves with its own samples and times; relative to the scene file"
    )
    object: str | None = Field(
        None, description='Alembic or USD: the mesh\'s path in the file, e.g. "/body"; default: its only mesh'
    )
    scale: Positive | Positive3 = Field(1.0, description="Scale of the vertices [-]")
    rotation: Vec3 = Field((0.0, 0.0, 0.0), description="Rotation about the mesh origin, x then y then z [deg]")
    translate: Vec3 = Field((0.0, 0.0, 0.0), description="Where the mesh origin goes [m]")
    resolution: int = Field(64, ge=8, le=256, description="Distance-field nodes along the longest side")
    animation: str | None = Field(
        None,
        description="A deforming mesh: a PC2 or MDD point cache in the path mesh's vertex order, or an OBJ sequence "
        'pattern such as "walk/body_{:04d}.obj" (numbered from 0 or 1); relative to the scene file. Sample k is '
        "at t = k / animation_fps (MDD: its own times), positions in between are interpolated linearly",
    )
    animation_fps: Positive | None = Field(
        None, description="Samples per second of a PC2 cache or an OBJ sequence, default output.fps [1/s]"
    )

    @field_validator("path")
    @classmethod
    def _exists(cls, path: str) -> str:
        if not Path(path).is_file():
            raise ValueError("no such mesh file")
        return path

    @model_validator(mode="after")
    def _animated(self):
        if self.animation_fps is not None and self.animation is None:
            raise ValueError("animation_fps needs an animation")
        carries_animation = Path(self.path).suffix.lower() in ANIMATED_MESH_SUFFIXES
        if carries_animation and self.animation is not None:
            raise ValueError(f"{Path(self.path).name} carries its own animation; leave animation out")
        if self.object is not None and not carries_animation:
            raise ValueError("object names a mesh in an Alembic or USD file")
        return self

    @field_validator("animation")
    @classmethod
    def _readable(cls, animation: str | None) -> str | None:
        if animation is None:
            return None
        if "{" in animation:
            try:
                animation.format(0)
            except (IndexError, KeyError, ValueError):
                raise ValueError('an OBJ sequence pattern needs one number field such as {:04d}') from None
        elif Path(animation).suffix.lower() not in (".pc2", ".mdd"):
            raise ValueError("expected a .pc2 or .mdd point cache, or an OBJ sequence pattern with {}")
        elif not Path(animation).is_file():
            raise ValueError("no such point cache")
        return animation


ColliderSection = Annotated[
    PlaneSection | SphereSection | BoxSection | CylinderSection | CapsuleSection | TorusSection | MeshSection,
    Field(discriminator="type"),
]


class BodySectionBase(Section):
    center: Vec3 = Field((0.0, 0.0, 1.0), description="Centre of mass at t = 0 [m]")
    rotation: Vec3 = Field((0.0, 0.0, 0.0), description="Orientation at t = 0, about x then y then z [deg]")
    mass: Positive | None = Field(None, description="Mass [kg]; give this or density")
    density: Positive | None = Field(None, description="Density [kg/m^3], default 1000 when no mass is given")
    velocity: Vec3 = Field((0.0, 0.0, 0.0), description="Velocity at t = 0 [m/s]")
    angular_velocity: Vec3 = Field((0.0, 0.0, 0.0), description="Angular velocity at t = 0, world axes [rad/s]")
    friction: NonNegative = Field(0.3, description="Coulomb friction coefficient [-]")
    restitution: float = Field(0.2, ge=0, le=1, description="Coefficient of restitution of impacts [-]")

    @model_validator(mode="after")
    def _mass_or_density(self):
        if self.mass is not None and self.density is not None:
            raise ValueError("give mass or density, not both")
        return self


class BodySphereSection(BodySectionBase):
    type: Literal["sphere"]
    radius: Positive = Field(0.1, description="Radius [m]")


class BodyBoxSection(BodySectionBase):
    type: Literal["box"]
    size: Positive3 = Field((0.2, 0.2, 0.2), description="Full edge lengths along its own axes [m]")


BodySection = Annotated[BodySphereSection | BodyBoxSection, Field(discriminator="type")]


class GustSection(Section):
    amplitude: float = Field(ge=0, description="RMS gust speed [m/s]")
    period: float = Field(1.0, gt=0, description="Typical time between gusts [s]")
    seed: int | None = Field(None, ge=0, description="Seed of the turbulence; default: the scene seed")


class WindSection(Section):
    type: Literal["wind"]
    velocity: Vec3 = Field(description="Mean wind velocity [m/s]")
    model: Literal["aerodynamic", "normal"] = Field(
        "aerodynamic", description="Flat-plate drag and lift, or the original normal rule"
    )
    strength: float = Field(1.0, ge=0, description="normal model only: force per (normal . wind) [N s/m^3]")
    air_density: float = Field(1.2, gt=0, description="Air density [kg/m^3]")
    drag_coefficient: float = Field(1.2, ge=0, description="Drag coefficient C_d [-]")
    lift_coefficient: float = Field(0.5, ge=0, description="Lift coefficient C_l [-]")
    gust: GustSection | None = Field(None, description="Random turbulence on top of the mean wind")


class DragSection(Section):
    type: Literal["drag"]
    coefficient: float = Field(ge=0, description="Linear drag per particle [N s/m]")


ForceSection = Annotated[WindSection | DragSection, Field(discriminator="type")]


class CantileverMeasureSection(Section):
    type: Literal["cantilever"]


class DrapeMeasureSection(Section):
    type: Literal["drape"]
    support_radius: Positive = Field(0.09, description="Radius of the drape tester's support disc [m]")


MeasureSection = Annotated[CantileverMeasureSection | DrapeMeasureSection, Field(discriminator="type")]


OutputFormat = Literal["npz", "obj", "usd", "usda", "usdz", "glb", "abc", "pc2", "mdd", "png", "mp4", "gif"]


class OutputSection(Section):
    fps: float = Field(60.0, gt=0, description="Frames per second of simulated time [1/s]")
    frames: int = Field(120, ge=1, description="Number of frames to simulate")
    formats: list[OutputFormat] = Field(
        ["npz"],
        description="Written besides trajectory.npz and run.json: obj, usd (usdc), usda, usdz, glb, abc, pc2, mdd; "
        "png (last frame), mp4, gif (previews)",
    )
    resolution: Annotated[
        tuple[Annotated[int, Field(ge=16)], Annotated[int, Field(ge=16)]], BeforeValidator(_as_tuple)
    ] = Field((960, 540), description="Width and height of preview images and videos [px]")


class Scene(Section):
    name: str = Field("scene", description="Scene name; the default output folder is out/<name>/")
    description: str = Field("", description="One line about the scene")
    seed: int = Field(0, ge=0, description="Seed of every random choice the run makes")
    gravity: Vec3 = Field((0.0, 0.0, -9.81), description="Gravitational acceleration [m/s^2]")
    cloth: ClothSection = ClothSection()
    material: MaterialSection = MaterialSection()
    solver: SolverSection = SolverSection()
    colliders: list[ColliderSection] = Field([], description="Colliders, resolved in this order")
    bodies: list[BodySection] = Field(
        [], description="Rigid bodies: fall, hit the colliders and each other, push the cloth and are pushed back"
    )
    forces: list[ForceSection] = Field([], description="External forces: wind, drag")
    measurements: list[MeasureSection] = Field(
        [],
        description="Textile-lab readings of the last frame written to run.json: cantilever (a grid strip "
        "clamped by pinned leading columns: bending length), drape (a disc: Cusick drape coefficient and folds)",
    )
    output: OutputSection = OutputSection()
