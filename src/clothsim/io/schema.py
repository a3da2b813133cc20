"""The scene schema: every key with its type, range, unit and default.

Units are written at the end of each description in brackets; error messages quote them.
"""

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator

from clothsim.geometry.stencil import NEIGHBOURHOODS
from clothsim.solvers import SOLVERS

Vec3 = tuple[float, float, float]


class Section(BaseModel):
    """A scene table: unknown keys, NaN and infinity are rejected."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


class ClothSection(Section):
    shape: Literal["grid"] = Field("grid", description="Cloth builder: a rectangular particle grid")
    resolution: tuple[Annotated[int, Field(ge=2)], Annotated[int, Field(ge=2)]] = Field(
        (32, 32), description="Particles along x (i) and y (j), each >= 2"
    )
    size: tuple[Annotated[float, Field(gt=0)], Annotated[float, Field(gt=0)]] = Field(
        (1.0, 1.0), description="Side lengths along x and y [m]"
    )
    center: Vec3 = Field((0.0, 0.0, 1.0), description="Position of the grid's centre [m]")
    rotation: Vec3 = Field((0.0, 0.0, 0.0), description="Rotation about x, then y, then z [deg]")
    neighbourhood: Literal[4, 8, 24] = Field(24, description=f"Spring stencil, one of {NEIGHBOURHOODS}")
    pin: list[str] = Field(
        [], description='Pinned particles: "edge:left", "corner:left-top", "i:A-B", "j:A-B", "index:K"'
    )


class SpringsSection(Section):
    structural: float = Field(200.0, ge=0, description="Stiffness of axis-neighbour springs [N/m]")
    shear: float = Field(50.0, ge=0, description="Stiffness of diagonal springs [N/m]")
    bend: float = Field(20.0, ge=0, description="Stiffness of springs two cells apart [N/m]")


class MaterialSection(Section):
    density: float = Field(0.2, gt=0, description="Areal density [kg/m^2]")
    damping: float = Field(0.5, ge=0, description="Mass-proportional air damping [1/s]")
    springs: SpringsSection = Field(SpringsSection(), description="Spring constants per class")


class SolverSection(Section):
    name: str = Field("symplectic_euler", description="Solver: relaxation or symplectic_euler")
    substeps: int = Field(40, ge=1, description="Steps per frame")
    gravity_step: float = Field(0.0002, gt=0, description="relaxation only: fall per step [m/step]")
    small_amount: float = Field(0.004, gt=0, description="relaxation only: move per unit strain [m/step]")

    @field_validator("name")
    @classmethod
    def _registered(cls, name: str) -> str:
        if name not in SOLVERS:
            raise ValueError(f"must be one of {', '.join(sorted(SOLVERS))}")
        return name


class ColliderBase(Section):
    thickness: float = Field(0.002, ge=0, description="Contact offset kept from the surface [m]")
    friction: float = Field(0.3, ge=0, description="Coulomb friction coefficient [-]")


class PlaneSection(ColliderBase):
    type: Literal["plane"]
    point: Vec3 = Field((0.0, 0.0, 0.0), description="A point on the plane [m]")
    normal: Vec3 = Field((0.0, 0.0, 1.0), description="Outward normal, nonzero")

    @field_validator("normal")
    @classmethod
    def _nonzero(cls, normal: Vec3) -> Vec3:
        if not any(normal):
            raise ValueError("must be nonzero")
        return normal


class SphereSection(ColliderBase):
    type: Literal["sphere"]
    center: Vec3 = Field((0.0, 0.0, 0.0), description="Centre [m]")
    radius: float = Field(0.5, gt=0, description="Radius [m]")


ColliderSection = Annotated[PlaneSection | SphereSection, Field(discriminator="type")]

OUTPUT_FORMATS = ("npz", "obj")


class OutputSection(Section):
    fps: float = Field(60.0, gt=0, description="Frames per second of simulated time [1/s]")
    frames: int = Field(120, ge=1, description="Number of frames to simulate")
    formats: list[Literal["npz", "obj"]] = Field(
        ["npz"], description="What to write besides trajectory.npz and run.json: obj (one OBJ per frame)"
    )


class Scene(Section):
    name: str = Field("scene", description="Scene name; the default output folder is out/<name>/")
    description: str = Field("", description="One line about the scene")
    seed: int = Field(0, ge=0, description="Seed of every random choice the run makes")
    gravity: Vec3 = Field((0.0, 0.0, -9.81), description="Gravitational acceleration [m/s^2]")
    cloth: ClothSection = ClothSection()
    material: MaterialSection = MaterialSection()
    solver: SolverSection = SolverSection()
    colliders: list[ColliderSection] = Field([], description="Colliders, resolved in this order")
    output: OutputSection = OutputSection()
