"""The settings the add-on keeps: per object (its role in the simulation), per scene, and its preferences.

Units are clothsim's: metres, kilograms, seconds (Blender's scene unit scale is not applied).
"""

import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, FloatVectorProperty, IntProperty, StringProperty

from .fabrics import PRESETS

ROLES = (
    ("AUTO", "Auto", "A collider when selected at bake time, otherwise left out"),
    ("CLOTH", "Cloth", "Simulated as cloth when it is the active object"),
    ("COLLIDER", "Collider", "Always a collider, selected or not"),
    ("BODY", "Rigid Body", "A rigid body: falls, pushes the cloth and is pushed back"),
    ("IGNORE", "Ignore", "Never part of the simulation"),
)
SOLVERS = (
    ("DEFAULT", "Default", "clothsim's default solver (implicit Euler), with its own steps"),
    ("implicit_euler", "Implicit Euler", "Backward Euler with Newton iterations: stable at large steps"),
    ("xpbd", "XPBD", "Extended position-based dynamics"),
    ("vbd", "VBD", "Vertex block descent"),
    ("symplectic_euler", "Symplectic Euler", "Explicit springs, many small steps"),
)


class ClothsimObject(bpy.types.PropertyGroup):
    role: EnumProperty(name="Role", items=ROLES, default="AUTO")
    # cloth
    preset: EnumProperty(
        name="Fabric", items=[(name, name, f"clothsim's {name} preset") for name in PRESETS]
        + [("CUSTOM", "Custom", "The values below")], default="cotton",
    )  # fmt: skip
    density: FloatProperty(name="Density", description="Areal density [kg/m^2]", default=0.15, min=1e-4)
    stretch: FloatProperty(name="Stretch", description="Tensile stiffness E*h [N/m]", default=500.0, min=0.0)
    shear: FloatProperty(name="Shear", description="In-plane shear stiffness G*h [N/m]", default=50.0, min=0.0)
    bend: FloatProperty(name="Bending", description="Bending rigidity [N*m]", default=1e-5, min=0.0, precision=7)
    damping: FloatProperty(name="Damping", description="Air damping [1/s]", default=0.5, min=0.0)
    thickness: FloatProperty(
        name="Thickness", description="Layers of the cloth are kept this far apart [m]", default=0.003, min=1e-5,
        precision=4,
    )  # fmt: skip
    self_collision: BoolProperty(name="Self-Collision", default=True)
    self_friction: FloatProperty(name="Self-Friction", default=0.3, min=0.0)
    pin_group: StringProperty(name="Pins", description="Vertex group of pinned vertices (weight at least 0.5)")
    # collider
    shape: EnumProperty(
        name="Shape",
        items=(
            ("AUTO", "Auto", "A plane, UV sphere, cube or cylinder collides as the exact surface; else the mesh"),
            ("MESH", "Mesh", "The object's triangles"),
            ("PLANE", "Plane", "The infinite plane through its origin, normal along its local Z"),
            ("SPHERE", "Sphere", "The sphere filling its bounding box"),
            ("BOX", "Box", "Its bounding box"),
            ("CYLINDER", "Cylinder", "The cylinder filling its bounding box, axis along its local Z"),
        ),
        default="AUTO",
    )
    friction: FloatProperty(name="Friction", description="Coulomb friction coefficient", default=0.3, min=0.0)
    collider_thickness: FloatProperty(
        name="Thickness", description="Contact offset kept from the surface [m]", default=0.002, min=0.0, precision=4
    )
    # rigid body
    mass: FloatProperty(name="Mass", description="Mass [kg]; 0: from a density of 1000 kg/m^3", default=0.0, min=0.0)
    restitution: FloatProperty(name="Restitution", default=0.2, min=0.0, max=1.0)
    # what the last bake changed, so that Clear can undo it
    baked_action: StringProperty(options={"HIDDEN"})
    previous_action: StringProperty(options={"HIDDEN"})
    rest_matrix: FloatVectorProperty(size=16, options={"HIDDEN"})


class ClothsimScene(bpy.types.PropertyGroup):
    solver: EnumProperty(name="Solver", items=SOLVERS, default="DEFAULT")
    substeps: IntProperty(name="Steps per Frame", description="0: chosen by clothsim", default=0, min=0)
    tolerance: FloatProperty(
        name="Tolerance", description="A step has converged when the residual force is below this fraction of the "
        "cloth's weight: smaller is more accurate and slower", default=1e-3, min=1e-8, max=1.0, precision=5,
    )  # fmt: skip
    wind: FloatVectorProperty(name="Wind", description="Wind velocity [m/s]", subtype="VELOCITY", size=3)
    directory: StringProperty(
        name="Cache", description="Where bakes are written, one folder per cloth", default="//clothsim",
        subtype="DIR_PATH",
    )  # fmt: skip
    overrides: StringProperty(
        name="Overrides", description="More scene keys, e.g. solver.tolerance=1e-4 output.formats=[\"usd\"]"
    )


class ClothsimPreferences(bpy.types.AddonPreferences):
    bl_idname = __package__

    python: StringProperty(
        name="Python", subtype="FILE_PATH",
        description="The interpreter of a Python environment where clothsim is installed (runs python -m clothsim)",
    )  # fmt: skip
    executable: StringProperty(
        name="clothsim", subtype="FILE_PATH", description="The clothsim executable, when no Python is given"
    )

    def draw(self, context):
        self.layout.prop(self, "python")
        self.layout.prop(self, "executable")
        self.layout.label(text="Both empty: clothsim is found on PATH.")


CLASSES = (ClothsimObject, ClothsimScene, ClothsimPreferences)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    bpy.types.Object.clothsim = bpy.props.PointerProperty(type=ClothsimObject)
    bpy.types.Scene.clothsim = bpy.props.PointerProperty(type=ClothsimScene)


def unregister():
    del bpy.types.Scene.clothsim
    del bpy.types.Object.clothsim
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
