"""Render properties panels of the post-processing (core/post/): bloom, exposure, grading.
Each shows only the settings its method reads (post_options.bloom_properties)."""

import bpy

from .core.post.post_options import bloom_properties, lut_message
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
        column = layout.column(align=True, heading="Viewport Adaptation")
        column.prop(props, "exposure_speed_up")
        column.prop(props, "exposure_speed_down")


class LUCENT_PT_color_grade(LucentPanel, bpy.types.Panel):
    bl_label = "Color Grade"
    bl_options = {"DEFAULT_CLOSED"}

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        props = context.scene.lucent
        layout.prop(props, "color_grade")
        if props.color_grade == "LUT":
            layout.template_ID(props, "color_grade_lut", open="image.open")
            message = lut_message(props.color_grade_lut)
            if message:
                layout.label(text=message, icon="ERROR")


class LUCENT_PT_outline(LucentPanel, bpy.types.Panel):
    bl_label = "Outlines"
    bl_options = {"DEFAULT_CLOSED"}

    def draw_header(self, context):
        self.layout.prop(context.scene.lucent, "outline", text="")

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        props = context.scene.lucent
        layout.active = props.outline
        layout.prop(props, "outline_width")
        layout.prop(props, "outline_color")
        column = layout.column(heading="Lines")
        column.prop(props, "outline_objects")
        column.prop(props, "outline_depth")
        threshold = column.column()
        threshold.active = props.outline_depth
        threshold.prop(props, "outline_depth_threshold")
        column.prop(props, "outline_creases")
        angle = column.column()
        angle.active = props.outline_creases
        angle.prop(props, "outline_crease_angle")
        if context.scene.render.use_motion_blur:
            layout.label(text="Not drawn with motion blur", icon="INFO")


class LUCENT_PT_viewport_trail(LucentPanel, bpy.types.Panel):
    """Thesis 7.3.1's exponential motion blur, for animation preview in the viewport."""

    bl_label = "Viewport Trail"
    bl_options = {"DEFAULT_CLOSED"}

    def draw_header(self, context):
        self.layout.prop(context.scene.lucent, "motion_trail", text="")

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        props = context.scene.lucent
        layout.active = props.motion_trail
        layout.prop(props, "motion_trail_time")
        layout.label(text="Viewport only: final renders use Motion Blur", icon="INFO")


CLASSES = (
    LUCENT_PT_bloom,
    LUCENT_PT_exposure,
    LUCENT_PT_color_grade,
    LUCENT_PT_outline,
    LUCENT_PT_viewport_trail,
)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)


def unregister():
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
