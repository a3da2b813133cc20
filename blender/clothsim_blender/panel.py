"""The clothsim panel in the Physics properties."""

import bpy


class CLOTHSIM_PT_physics(bpy.types.Panel):
    bl_label = "clothsim"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "physics"

    @classmethod
    def poll(cls, context):
        return context.object is not None and context.object.type == "MESH"

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        obj = context.object
        settings = obj.clothsim
        layout.prop(settings, "role")
        if settings.role == "CLOTH":
            layout.prop(settings, "preset")
            if settings.preset == "CUSTOM":
                for name in ("density", "stretch", "shear", "bend"):
                    layout.prop(settings, name)
            layout.prop(settings, "damping")
            layout.prop(settings, "thickness")
            layout.prop(settings, "self_collision")
            if settings.self_collision:
                layout.prop(settings, "self_friction")
            layout.prop_search(settings, "pin_group", obj, "vertex_groups")
        elif settings.role in ("AUTO", "COLLIDER"):
            layout.prop(settings, "shape")
            layout.prop(settings, "friction")
            layout.prop(settings, "collider_thickness")
        elif settings.role == "BODY":
            layout.prop(settings, "shape")
            layout.prop(settings, "mass")
            layout.prop(settings, "friction")
            layout.prop(settings, "restitution")

        scene = context.scene.clothsim
        box = layout.box()
        box.label(text="Simulation")
        box.prop(scene, "solver")
        box.prop(scene, "substeps")
        box.prop(scene, "tolerance")
        box.prop(scene, "wind")
        box.prop(scene, "directory")
        box.prop(scene, "overrides")
        row = layout.row()
        row.scale_y = 1.4
        row.operator("clothsim.bake", text=f"Bake {obj.name} as Cloth", icon="PHYSICS")
        row.operator("clothsim.clear", icon="X")


CLASSES = (CLOTHSIM_PT_physics,)
