"""Render properties panels of the post-processing (core/post/): bloom, exposure, grading.
Each shows only the settings its method reads (post_options.bloom_properties)."""

import bpy

from .core.post.post_options import bloom_properties
from .ui import LucentPanel


class LUCENT_PT_bloom(LucentPanel, bpy.types.Panel):
    bl_label = "Bloom"
    bl_options = {"DEFAULT_CLOSED"}

    def draw_header(self, context):
        self.layout.prop(context.scene.lucent, "bloom", text="")

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        props = context.scene.lucent
        layout.active = props.bloom
        layout.prop(props, "bloom_method")
        for name in bloom_properties(props.bloom_method):
            layout.prop(props, name)


class LUCENT_PT_exposure(LucentPanel, bpy.types.Panel):
    """Auto exposure, in front of Blender's own Exposure (Color Management), which still
    applies after it."""

    bl_label = "Auto Exposure"
    bl_options = {"DEFAULT_CLOSED"}

    def draw_header(self, context):
        self.layout.prop(context.scene.lucent, "auto_exposure", text="")

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        props = context.scene.lucent
        layout.active = props.auto_exposure
        column = layout.column(align=True, heading="Metered")
        column.prop(props, "exposure_low_percent")
        column.prop(props, "exposure_high_percent")
        layout.prop(props, "exposure_compensation")
        column = layout.column(align=True, heading="Exposure Range")
        column.prop(props, "exposure_min_ev")
        column.prop(props, "exposure_max_ev")


class LUCENT_PT_color_grade(LucentPanel, bpy.types.Panel):
    bl_label = "Color Grade"
    bl_options = {"DEFAULT_CLOSED"}

    def draw(self, context):
        self.layout.use_property_split = True
        self.layout.prop(context.scene.lucent, "color_grade")


CLASSES = (LUCENT_PT_bloom, LUCENT_PT_exposure, LUCENT_PT_color_grade)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)


def unregister():
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
