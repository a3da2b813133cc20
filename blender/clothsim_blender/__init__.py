"""clothsim in Blender: mark the cloth, its colliders and rigid bodies, bake with the clothsim command line and
play the result back as a point cache. The add-on imports nothing from clothsim; it writes a scene file, runs
`clothsim run` and reads the trajectory it writes."""

import bpy

from . import operators, panel, properties


def register():
    properties.register()
    for cls in operators.CLASSES + panel.CLASSES:
        bpy.utils.register_class(cls)


def unregister():
    for cls in reversed(operators.CLASSES + panel.CLASSES):
        bpy.utils.unregister_class(cls)
    properties.unregister()
