"""The view layer's passes Lucent writes (core/passes.py): a Data panel under Blender's
Passes panel drawing exactly those flags (ui.py shows Blender's Passes parent and its Mist
Pass panel for Lucent: start, depth, falloff, what Mist reads). The passes Lucent does not
write are not drawn."""

import bpy

from .core.passes import RENDER_PASSES
from .ui import LucentPanel


class LUCENT_PT_passes_data(LucentPanel, bpy.types.Panel):
    bl_label = "Data"
    bl_context = "view_layer"
    bl_parent_id = "VIEWLAYER_PT_layer_passes"

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        layout.use_property_decorate = False
        view_layer = context.view_layer
        column = layout.column(heading="Include", align=True)
        for render_pass in RENDER_PASSES:
            column.prop(view_layer, render_pass.flag)


def register():
    bpy.utils.register_class(LUCENT_PT_passes_data)


def unregister():
    bpy.utils.unregister_class(LUCENT_PT_passes_data)
