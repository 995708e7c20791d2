"""Which light group an object (a light, or an emitter) and the world are in: the fields
Cycles draws in its own panels (CYCLES_OBJECT_PT_lightgroup, its world settings), drawn for
Lucent, which reads them (core/light_groups.py). The view layer's groups are Blender's own
Light Groups panel (ui.py)."""

import bpy

from .ui import LucentPanel


def _draw_group_field(layout, owner, view_layer):
    layout.use_property_split = True
    layout.use_property_decorate = False
    row = layout.row(align=True)
    row.prop_search(owner, "lightgroup", view_layer, "lightgroups", text="Light Group")
    add = row.column(align=True)
    # As Cycles: a group the view layer lacks can be added from here.
    add.enabled = bool(owner.lightgroup) and not any(
        group.name == owner.lightgroup for group in view_layer.lightgroups
    )
    add.operator("scene.view_layer_add_lightgroup", icon="ADD", text="").name = owner.lightgroup


class _LightGroupPanel(LucentPanel):
    """The Light Group field of the context's `owner` (an object or the world)."""

    bl_label = "Light Group"
    bl_options = {"DEFAULT_CLOSED"}
    owner = ""

    @classmethod
    def poll(cls, context):
        owner = getattr(context, cls.owner, None)
        return super().poll(context) and hasattr(owner, "lightgroup")

    def draw(self, context):
        _draw_group_field(self.layout, getattr(context, self.owner), context.view_layer)


class LUCENT_PT_object_light_group(_LightGroupPanel, bpy.types.Panel):
    bl_context = owner = "object"


class LUCENT_PT_world_light_group(_LightGroupPanel, bpy.types.Panel):
    bl_context = owner = "world"


register, unregister = bpy.utils.register_classes_factory(
    (LUCENT_PT_object_light_group, LUCENT_PT_world_light_group)
)
