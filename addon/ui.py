"""Lucent's panels, and Blender's own panels enabled for the LUCENT engine."""

import bpy

from .core import models
from .core.limits import UNIFORM_LIGHTS_MAX

ENGINE = "LUCENT"

# Blender panels that show settings Lucent reads (format, output, colour management, lights,
# materials, world), reused rather than redrawn.
BLENDER_PANELS = (
    "EEVEE_MATERIAL_PT_context_material",
    "EEVEE_MATERIAL_PT_surface",
    "EEVEE_WORLD_PT_surface",
    "DATA_PT_context_light",
    "DATA_PT_preview",
    "DATA_PT_EEVEE_light",
    "DATA_PT_EEVEE_light_distance",  # Custom Distance: the light's reach (core/light_table.py)
    "DATA_PT_spot",
    "DATA_PT_light",
    "MATERIAL_PT_preview",
    "WORLD_PT_context_world",
    "RENDER_PT_color_management",
    "RENDER_PT_color_management_curves",
    "DATA_PT_camera_dof",  # depth of field (core/camera_lens.py)
    "DATA_PT_camera_dof_aperture",
    "VIEWLAYER_PT_layer_passes",  # the parent of ui_passes.py's Data panel
    "EEVEE_WORLD_PT_mist",  # the Mist pass's start, depth and falloff (core/passes.py)
    "VIEWLAYER_PT_layer_passes_cryptomatte",  # kinds and levels (core/cryptomatte.py)
    "VIEWLAYER_PT_layer_passes_aov",  # the view layer's shader AOVs (core/aovs.py)
    "VIEWLAYER_PT_layer_passes_lightgroups",  # the light groups (core/light_groups.py)
)


class LucentPanel:
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "render"
    COMPAT_ENGINES = {ENGINE}

    @classmethod
    def poll(cls, context):
        return context.engine in cls.COMPAT_ENGINES


class LUCENT_PT_sampling(LucentPanel, bpy.types.Panel):
    bl_label = "Sampling"

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        props = context.scene.lucent
        col = layout.column(align=True)
        col.prop(props, "aa_samples", text="Render")
        col.prop(props, "viewport_aa_samples", text="Viewport")
        layout.prop(props, "aa_shading")
        layout.prop(props, "light_size_samples")
        layout.prop(props, "world_lobe_samples")
        layout.prop(props, "texture_budget_mb", text="Texture Budget (MiB)")
        layout.prop(props, "use_instancing")
        layout.prop(props, "use_occlusion_culling")
        layout.prop(props, "tile_size")


class LUCENT_PT_motion_blur(LucentPanel, bpy.types.Panel):
    """Blender's Motion Blur settings as Lucent reads them (core/motion_blur.py): the shutter's
    interval and curve, and how many times in it the scene is drawn."""

    bl_label = "Motion Blur"
    bl_options = {"DEFAULT_CLOSED"}

    def draw_header(self, context):
        self.layout.prop(context.scene.render, "use_motion_blur", text="")

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        render = context.scene.render
        layout.active = render.use_motion_blur
        column = layout.column()
        column.prop(render, "motion_blur_position", text="Position")
        column.prop(render, "motion_blur_shutter")
        props = context.scene.lucent
        column.prop(props, "motion_blur_method")
        if props.motion_blur_method == "ACCUMULATE":
            column.prop(props, "motion_blur_steps")
            layout.label(
                text="Final renders only: the viewport draws the frame's instant", icon="INFO"
            )
        else:
            column.prop(props, "motion_samples")
            column.prop(props, "motion_max_blur")
            layout.label(text="Object and camera motion; the viewport in playback", icon="INFO")


class LUCENT_PT_motion_blur_curve(LucentPanel, bpy.types.Panel):
    bl_label = "Shutter Curve"
    bl_parent_id = "LUCENT_PT_motion_blur"
    bl_options = {"DEFAULT_CLOSED"}

    def draw(self, context):
        render = context.scene.render
        self.layout.active = render.use_motion_blur
        self.layout.template_curve_mapping(render, "motion_blur_shutter_curve")


class LUCENT_PT_world_look(LucentPanel, bpy.types.Panel):
    """The material-preview look: a bundled studio HDRI instead of the scene's world."""

    bl_label = "Material Preview Look"
    bl_options = {"DEFAULT_CLOSED"}

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        props = context.scene.lucent
        layout.prop(props, "world_look")
        column = layout.column()
        column.active = props.world_look != "SCENE"
        column.prop(props, "world_look_rotation")
        column.prop(props, "world_look_strength")
        column.prop(props, "world_look_background")
        blur = column.column()
        blur.active = props.world_look_background
        blur.prop(props, "world_look_blur")


class LUCENT_PT_film(LucentPanel, bpy.types.Panel):
    bl_label = "Film"

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        rd = context.scene.render
        layout.prop(rd, "filter_size")
        layout.prop(rd, "film_transparent", text="Transparent")


class LUCENT_PT_lights(LucentPanel, bpy.types.Panel):
    """How a frame with many lights culls them (core/light_table.py)."""

    bl_label = "Lights"
    bl_options = {"DEFAULT_CLOSED"}

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        column = layout.column()
        column.prop(context.scene.eevee, "light_threshold")
        column.prop(context.scene.lucent, "light_culling")
        layout.label(text=f"Past {UNIFORM_LIGHTS_MAX} lights; fewer light every pixel", icon="INFO")


SHADOW_FILTER_PARAMETERS = {
    "NONE": (),
    "PCF": ("shadow_kernel_radius",),
    "POISSON": ("shadow_kernel_radius",),
    "PCSS": (),
}


class LUCENT_PT_shadows(LucentPanel, bpy.types.Panel):
    bl_label = "Shadows"

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        props = context.scene.lucent
        layout.prop(props, "shadow_method")
        layout.prop(props, "shadow_map_size")
        layout.prop(props, "shadow_resolution")
        layout.prop(props, "shadow_filter")
        for name in SHADOW_FILTER_PARAMETERS[props.shadow_filter]:
            layout.prop(props, name)
        layout.prop(props, "shadow_evaluation")
        column = layout.column(align=True, heading="Bias")
        column.prop(props, "shadow_bias_constant", text="Constant")
        column.prop(props, "shadow_bias_slope", text="Slope")
        column.prop(props, "shadow_normal_offset", text="Normal Offset")


class LUCENT_PT_light_shadow(LucentPanel, bpy.types.Panel):
    bl_label = "Shadow"
    bl_context = "data"

    @classmethod
    def poll(cls, context):
        return super().poll(context) and context.light is not None

    def draw_header(self, context):
        self.layout.prop(context.light, "use_shadow", text="")

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        light = context.light
        layout.active = light.use_shadow
        if light.type == "SUN":
            layout.prop(light, "angle", text="Angle (PCSS penumbra)")
        elif light.type == "AREA":
            layout.label(text="Penumbra from the light's size (PCSS)", icon="INFO")
        else:
            layout.prop(light, "shadow_soft_size", text="Radius (PCSS penumbra)")
        if context.scene.lucent.shadow_filter != "PCSS":
            layout.label(text="The light's size softens shadows with the PCSS filter", icon="INFO")


class LUCENT_PT_object_shadows(LucentPanel, bpy.types.Panel):
    bl_label = "Lucent Shadows"
    bl_context = "object"

    @classmethod
    def poll(cls, context):
        return (
            super().poll(context)
            and context.object is not None
            and context.scene.lucent.shadow_method == "PLANAR"
        )

    def draw(self, context):
        self.layout.use_property_split = True
        self.layout.prop(context.object.lucent, "shadow_receiver")


class LUCENT_PT_object_lod(LucentPanel, bpy.types.Panel):
    bl_label = "Lucent Level of Detail"
    bl_context = "object"

    @classmethod
    def poll(cls, context):
        return (
            super().poll(context) and context.object is not None and context.object.type == "MESH"
        )

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        settings = context.object.lucent
        layout.prop(settings, "lod_mesh")
        row = layout.row()
        row.active = settings.lod_mesh is not None
        row.prop(settings, "lod_screen_size")


def visible_material_parameters(settings) -> list:
    """The settings the Lucent material panel draws, in order (tested without a UI): the
    chosen models' parameters only (core/models.py)."""
    return models.visible_parameters(
        settings.diffuse_model, settings.specular_model, settings.environment_mapping
    )


class MaterialPanel(LucentPanel):
    bl_context = "material"

    @classmethod
    def poll(cls, context):
        return super().poll(context) and context.material is not None


class LUCENT_PT_material_models(MaterialPanel, bpy.types.Panel):
    bl_label = "Lucent Lighting Models"

    def draw_header(self, context):
        self.layout.prop(context.material.lucent, "use_lucent_settings", text="")

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        settings = context.material.lucent
        if not settings.use_lucent_settings:
            layout.label(text="In use: the Principled BSDF, as Cycles shades it", icon="INFO")
        column = layout.column()
        column.active = settings.use_lucent_settings
        for name in visible_material_parameters(settings):
            column.prop(settings, name)


class LUCENT_PT_material_settings(MaterialPanel, bpy.types.Panel):
    """The material settings Lucent reads (snapshot/materials.py), and only those."""

    bl_label = "Settings"

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        material = context.material
        column = layout.column(heading="Backface Culling")
        column.prop(material, "use_backface_culling", text="Camera")
        if hasattr(material, "surface_render_method"):
            layout.prop(material, "surface_render_method", text="Render Method")
            if material.surface_render_method == "BLENDED":
                layout.prop(material, "use_transparency_overlap")
        layout.prop(material, "use_transparent_shadow")
        layout.prop(material.lucent, "cel_bands")
        if hasattr(material, "displacement_method"):  # a Displacement output (displacement.py)
            layout.prop(material, "displacement_method", text="Displacement")
            layout.prop(material.lucent, "surface_mapping")
            mapping = material.lucent.surface_mapping
            if mapping == "AUTO" and material.displacement_method != "BUMP":
                layout.label(text="Relief by parallax mapping: the mesh is not moved", icon="INFO")
                mapping = "POM"
            _draw_parallax_settings(layout, material.lucent, mapping)
        if hasattr(material, "cycles"):
            layout.prop(material.cycles, "use_bump_map_correction")
        if _has_tangent_normal_map(material):
            layout.prop(material.lucent, "normal_map_method")


def _draw_parallax_settings(layout, settings, mapping):
    """What the chosen Surface Mapping reads (core/surface/parallax_options.py)."""
    if mapping == "POM":
        column = layout.column(align=True)
        column.prop(settings, "parallax_min_steps")
        column.prop(settings, "parallax_max_steps")
        column.prop(settings, "parallax_refinement")
    if mapping in ("POM", "PARALLAX"):
        layout.prop(settings, "parallax_self_shadows")
        if settings.parallax_self_shadows != "NONE":
            layout.prop(settings, "parallax_shadow_steps")
        layout.prop(settings, "parallax_clip_uv")


def _has_tangent_normal_map(material) -> bool:
    tree = material.node_tree if material.use_nodes else None
    return tree is not None and any(
        n.type == "NORMAL_MAP" and n.space == "TANGENT" for n in tree.nodes
    )


class LUCENT_PT_world_visibility(LucentPanel, bpy.types.Panel):
    """The one ray visibility of the world Lucent reads: whether camera rays see it (the
    world behind the scene; its light is unchanged, as in Cycles)."""

    bl_label = "Visibility"
    bl_context = "world"
    bl_options = {"DEFAULT_CLOSED"}

    @classmethod
    def poll(cls, context):
        world = context.world
        return super().poll(context) and getattr(world, "cycles_visibility", None) is not None

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        layout.prop(context.world.cycles_visibility, "camera")


class LUCENT_PT_world_occlusion(LucentPanel, bpy.types.Panel):
    """The occlusion of the world's light: its method (sky maps, or screen-space GTAO within
    the world's own AO Distance, world.light_settings.distance, drawn for that method only)."""

    bl_label = "Ambient Occlusion"
    bl_context = "world"

    @classmethod
    def poll(cls, context):
        return super().poll(context) and context.world is not None

    def draw_header(self, context):
        self.layout.prop(context.scene.lucent, "world_occlusion", text="")

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        props = context.scene.lucent
        layout.active = props.world_occlusion
        layout.prop(props, "world_occlusion_method")
        if props.world_occlusion_method == "SCREEN":  # the sky maps search the whole scene
            layout.prop(context.world.light_settings, "distance")


class LUCENT_PT_world_sun(LucentPanel, bpy.types.Panel):
    """A bright sun inside the world taken out as a shadowed light (core/world/world_sun.py):
    Blender's own World > Sun settings (EEVEE's panel sits under light probe settings Lucent
    does not have), and how many regions become lights."""

    bl_label = "Sun"
    bl_context = "world"

    @classmethod
    def poll(cls, context):
        world = context.world
        return super().poll(context) and world is not None and hasattr(world, "sun_threshold")

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        world = context.world
        layout.prop(world, "sun_threshold", text="Threshold")
        column = layout.column()
        column.active = world.sun_threshold > 0.0
        column.prop(context.scene.lucent, "world_suns")
        column.prop(world, "sun_angle", text="Angle")
        column.prop(world, "use_sun_shadow", text="Shadow")


CLASSES = (
    LUCENT_PT_sampling,
    LUCENT_PT_motion_blur,
    LUCENT_PT_motion_blur_curve,
    LUCENT_PT_world_look,
    LUCENT_PT_film,
    LUCENT_PT_lights,
    LUCENT_PT_shadows,
    LUCENT_PT_light_shadow,
    LUCENT_PT_object_shadows,
    LUCENT_PT_object_lod,
    LUCENT_PT_material_models,
    LUCENT_PT_material_settings,
    LUCENT_PT_world_visibility,
    LUCENT_PT_world_occlusion,
    LUCENT_PT_world_sun,
)


def _blender_panels():
    panels = [getattr(bpy.types, name, None) for name in BLENDER_PANELS]
    panels += [
        p
        for p in bpy.types.Panel.__subclasses__()
        if "BLENDER_RENDER" in getattr(p, "COMPAT_ENGINES", ())
    ]
    return [p for p in panels if p is not None and hasattr(p, "COMPAT_ENGINES")]


def _draw_dof_note(self, context):
    """Under Blender's Depth of Field panel: how Lucent draws it (core/camera_lens.py, or
    gathered: core/post/dof_pass.py) and what that reads."""
    if context.engine != ENGINE or not context.camera.dof.use_dof:
        return
    props = context.scene.lucent
    layout = self.layout
    layout.use_property_split = True
    layout.prop(props, "dof_method", text="Lucent")
    if props.dof_method == "GATHER":
        layout.prop(props, "dof_gather_points")
        layout.prop(props, "dof_max_size")
    else:
        layout.label(
            text=f"A lens point per sample ({props.aa_samples} render, "
            f"{props.viewport_aa_samples} viewport)"
        )


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    for panel in _blender_panels():
        panel.COMPAT_ENGINES.add(ENGINE)
    if hasattr(bpy.types, "DATA_PT_camera_dof"):
        bpy.types.DATA_PT_camera_dof.append(_draw_dof_note)


def unregister():
    if hasattr(bpy.types, "DATA_PT_camera_dof"):
        bpy.types.DATA_PT_camera_dof.remove(_draw_dof_note)
    for panel in _blender_panels():
        panel.COMPAT_ENGINES.discard(ENGINE)
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
