"""Lucent's settings stored on Blender data (scene.lucent)."""

import bpy
from bpy.props import (
    BoolProperty,
    EnumProperty,
    FloatProperty,
    FloatVectorProperty,
    IntProperty,
    PointerProperty,
)

from .core import models
from .core.limits import TILE_SIZE_DEFAULT
from .post_properties import post_settings
from .property_updates import configured, look_chosen
from .snapshot.world_look import STUDIO_HDRIS


class LucentSceneSettings(bpy.types.PropertyGroup):
    aa_samples: IntProperty(
        name="Render Samples",
        description="Jittered sub-pixel samples averaged per pixel for final renders",
        default=8,
        min=1,
        soft_max=64,
        max=1024,
    )
    shadow_method: EnumProperty(
        name="Shadows",
        items=(
            ("MAP", "Shadow Maps", "Depth maps rendered from each light (thesis 7.2.3)"),
            (
                "VOLUME",
                "Shadow Volumes",
                "Exact hard shadows of closed casters, counted per pixel (thesis 7.2.2); open "
                "casters and lights past the 4th use shadow maps",
            ),
            (
                "PLANAR",
                "Planar",
                "Casters projected onto the objects marked as shadow receivers (thesis "
                "7.2.1); no other object receives shadows",
            ),
        ),
        default="MAP",
    )
    shadow_filter: EnumProperty(
        name="Filter",
        items=(
            ("NONE", "None", "One comparison per pixel: hard, aliased edges"),
            ("PCF", "PCF", "Percentage-closer filtering over a square kernel"),
            ("POISSON", "Poisson", "16 Poisson-disc comparisons"),
            (
                "PCSS",
                "PCSS",
                "Penumbra from the light's size: its radius, an area light's size, a sun's angle "
                "(radius 0: hard shadows)",
            ),
        ),
        default="PCSS",
    )
    shadow_evaluation: EnumProperty(
        name="Evaluate",
        items=(
            (
                "SAMPLE",
                "Every Sample",
                "Each light's shadow looked up at every AA sample of a pixel",
            ),
            (
                "PIXEL",
                "Once a Pixel",
                "Each light's shadow looked up once at each pixel's centre and read by its AA "
                "samples (faster with many shadowed lights; a sample beside a silhouette takes "
                "the centre's shadow)",
            ),
        ),
        default="SAMPLE",
    )
    shadow_map_size: EnumProperty(
        name="Map Size",
        items=[(str(s), str(s), f"{s} x {s} texels per map") for s in (512, 1024, 2048, 4096)],
        default="2048",
    )
    shadow_resolution: EnumProperty(
        name="Resolution",
        description="How many texels each spot, area-light map and point light's cube face gets",
        items=(
            ("FIXED", "Map Size", "Every map at Map Size"),
            (
                "SCREEN",
                "By Screen Size",
                "Each map gets the texels its receivers need, a texel no wider than the pixel "
                "that shows it, up to Map Size (distant lights cost less; suns' cascades "
                "stay at Map Size)",
            ),
        ),
        default="FIXED",
    )
    use_instancing: BoolProperty(
        name="Instancing",
        description="Draw the instances of one mesh and material together, their matrices "
        "in blocks of 128 (fewer draw calls; off: one draw per object, the same picture)",
        default=True,
    )
    aa_shading: EnumProperty(
        name="Shade",
        description="How often the surfaces are shaded for anti-aliasing",
        items=(
            ("SAMPLE", "Every Sample", "Shade every AA sample (the reference)"),
            (
                "PIXEL",
                "Once a Pixel",
                "Shade once at each pixel's centre; each AA sample only finds which surface it "
                "sees and takes the shading of the nearby centre that saw it (faster; loses "
                "the shading's detail inside a pixel)",
            ),
        ),
        default="SAMPLE",
    )
    use_occlusion_culling: BoolProperty(
        name="Occlusion Culling",
        description="Leave out of shading the objects hidden behind the frame's biggest opaque "
        "surfaces, found from their depth at every AA sample (the same picture)",
        default=True,
    )
    tile_size: IntProperty(
        name="Tile Size",
        description="Render frames wider or taller than this (or than the GPU's texture "
        "limit) in tiles of at most this many pixels a side: the same picture, in less GPU "
        "memory at a time",
        default=TILE_SIZE_DEFAULT,
        min=16,
        max=65536,
        subtype="PIXEL",
    )
    light_culling: EnumProperty(
        name="Light Culling",
        description="Frames with more than 64 lights: how each pixel finds the lights that "
        "reach it (each light reaches as far as the Light Threshold, or its Custom Distance)",
        items=(
            (
                "GRID",
                "Grid",
                "A grid of cells around the scene, each listing the lights " "that reach into it",
            ),
            (
                "NONE",
                "None",
                "Every light at every pixel, each out of its reach skipped: "
                "the grid's result, slower",
            ),
        ),
        default="GRID",
    )
    light_size_samples: IntProperty(
        name="Light Size Samples",
        description="Directions per light over which glossy highlights integrate the "
        "light's disc (point and spot radius, sun angle), turned each render sample; 1: "
        "from the light's centre. Time against error: docs/MATERIALS.md",
        default=4,
        min=1,
        max=64,
    )
    world_lobe_samples: IntProperty(
        name="World Lobe Samples",
        description="Directions per glossy lobe over which an HDRI world's reflections "
        "are averaged (each reading the world blurred to its share of the lobe), turned "
        "each pixel and render sample; 0: the split sum's prefiltered world (faster, less "
        "accurate on rough metals). Time against error: docs/WORLD.md",
        default=16,
        min=0,
        max=256,
    )
    world_occlusion: BoolProperty(
        name="Ambient Occlusion",
        description="Darken the world's light where nearby geometry hides the sky (GTAO from "
        "the frame's depth, within the world's AO Distance); skipped when the world is "
        "black. Off by default: it costs a 960x540 frame about a quarter of a second on a CPU "
        "GPU (docs/WORLD.md)",
        default=False,
    )
    world_occlusion_method: EnumProperty(
        name="Method",
        description="How the world's light is occluded",
        items=(
            (
                "SCREEN",
                "Screen Space",
                "GTAO from the frame's depth within the AO Distance: sees only what the camera "
                "sees",
            ),
            (
                "SKY_MAPS",
                "Sky Maps",
                "Depth maps of the whole scene from 64 directions, read at each pixel: the "
                "geometry's own visibility of the sky at any distance (the maps are kept while "
                "no object changes; an object's change draws them again)",
            ),
        ),
        default="SKY_MAPS",
    )
    motion_blur_steps: IntProperty(
        name="Steps",
        description="At most how many times within the shutter the scene is evaluated and "
        "drawn, the Render Samples shared among them (core/motion_blur.py; "
        "docs/POST.md)",
        default=16,
        min=1,
        soft_max=64,
        max=1024,
    )
    world_suns: IntProperty(
        name="Lights",
        description="At most how many regions of the world above the Sun Threshold become "
        "lights (each a sun with the Sun's Angle and Shadow): the brightest texel's, then "
        "compact ones holding at least 1 % of the world's light (an interior's lamps, the "
        "moon). 1: EEVEE's one sun. Each costs a shadowed light (docs/WORLD.md)",
        default=4,
        min=1,
        max=8,
    )
    world_look: EnumProperty(
        name="World",
        description="Light the frame with the scene's world, or with one of Blender's bundled "
        "studio HDRIs as EEVEE's Material Preview does (the scene's world is left unchanged)",
        items=[("SCENE", "Scene World", "The scene's own world")]
        + [(n, n.title(), f"Blender's bundled {n}.exr") for n in STUDIO_HDRIS],
        default="SCENE",
        update=look_chosen,
    )
    world_look_rotation: FloatProperty(
        name="Rotation",
        description="The studio HDRI turned about Z",
        default=0.0,
        subtype="ANGLE",
    )
    world_look_strength: FloatProperty(
        name="Strength", description="The studio HDRI's strength", default=1.0, min=0.0
    )
    world_look_blur: FloatProperty(
        name="Blur",
        description="Blur the studio HDRI behind the scene (its light is unchanged), as "
        "EEVEE's Material Preview does: 1 reads it at its coarsest mip level",
        default=0.0,
        min=0.0,
        max=1.0,
        subtype="FACTOR",
    )
    world_look_background: BoolProperty(
        name="Show Background",
        description="Draw the studio HDRI behind the scene (off: it lights the scene only and "
        "the film is empty there)",
        default=True,
    )
    texture_budget_mb: IntProperty(
        name="Texture Budget",
        description="GPU memory for image textures (with their mipmaps), in MiB; past it "
        "the largest images are drawn at half resolution, with a warning",
        default=2048,
        min=1,
        soft_max=16384,
        subtype="NONE",
    )
    shadow_kernel_radius: IntProperty(
        name="Kernel Radius",
        description="PCF: (2r+1)x(2r+1) texels; Poisson: the disc's radius in texels",
        default=1,
        min=0,
        max=8,
    )
    shadow_bias_constant: FloatProperty(
        name="Constant Bias",
        description="Depth bias in texels at the receiver",
        default=1.0,
        min=0.0,
        soft_max=4.0,
        max=32.0,
    )
    shadow_bias_slope: FloatProperty(
        name="Slope Bias",
        description="Extra bias in texels times tan(light angle)",
        default=1.0,
        min=0.0,
        soft_max=4.0,
        max=32.0,
    )
    shadow_normal_offset: FloatProperty(
        name="Normal Offset",
        description="Lookup moved along the normal, in texels",
        default=1.5,
        min=0.0,
        soft_max=4.0,
        max=32.0,
    )
    viewport_aa_samples: IntProperty(
        name="Viewport Samples",
        description=(
            "Jittered sub-pixel samples of the viewport's frame: the first redraw after a "
            "change draws a quick preview, each later redraw adds one sample until this many"
        ),
        default=8,
        min=1,
        soft_max=32,
        max=1024,
    )


def _model_property(parameter):
    """The Blender property of a models.Parameter."""
    common = {"name": parameter.label, "update": configured, **parameter.limits}
    if parameter.description:
        common["description"] = parameter.description
    if parameter.kind == "FLOAT":
        return FloatProperty(default=parameter.default, **common)
    if parameter.kind == "BOOL":
        return BoolProperty(default=parameter.default, **common)
    subtype = "COLOR" if parameter.kind == "COLOR" else "DIRECTION"
    return FloatVectorProperty(size=3, default=parameter.default, subtype=subtype, **common)


def _parallax_settings() -> dict:
    """Material > Settings under a parallax Surface Mapping (core/surface/parallax_options.py;
    the defaults are the shader's)."""
    from .core.surface.parallax_options import ParallaxOptions

    d = ParallaxOptions()
    steps = {"min": 1, "soft_max": 64, "max": 256}
    return {
        "parallax_min_steps": IntProperty(
            name="Min Steps",
            description="The relief's march steps for a view along the normal",
            default=d.min_steps,
            **steps,
        ),
        "parallax_max_steps": IntProperty(
            name="Max Steps",
            description="The march steps at grazing views (at least Min Steps)",
            default=d.max_steps,
            **steps,
        ),
        "parallax_refinement": IntProperty(
            name="Refinement",
            description="Secant steps refining the march's crossing",
            default=d.refinement,
            min=0,
            max=16,
        ),
        "parallax_self_shadows": EnumProperty(
            name="Self-Shadows",
            description="The relief's own shadows towards each light",
            items=(
                ("NONE", "None", "The relief casts no shadow on itself"),
                ("HARD", "Hard", "A point light's shadows, whatever the light's size"),
                (
                    "SOFT",
                    "Soft",
                    "The share of the light's disc (a sun's Angle, a light's Radius) the relief "
                    "leaves in view",
                ),
            ),
            default=d.self_shadows,
        ),
        "parallax_shadow_steps": IntProperty(
            name="Shadow Steps",
            description="Samples of the height towards each light",
            default=d.shadow_steps,
            min=1,
            soft_max=64,
            max=256,
        ),
        "parallax_clip_uv": BoolProperty(
            name="Clip to UV Bounds",
            description="A silhouette: drop pixels whose view ray leaves the UV square 0-1 "
            "(for a mesh unwrapped once over its image)",
            default=d.clip_uv,
        ),
    }


def _material_settings_class():
    """material.lucent: the choice of models and every parameter, all from core/models.py."""
    annotations = {
        "use_lucent_settings": BoolProperty(
            name="Lucent Models",
            description="Use these thesis models and parameters; off: the material's Principled "
            "BSDF as Cycles shades it (GGX, multiscatter, metals, coat, emission)",
            default=False,
        ),
    }
    annotations["cel_bands"] = IntProperty(
        name="Cel Bands",
        description="NPR: each light's diffuse light in this many flat tones, from dark to "
        "lit, whatever the lighting model (0 or 1: smooth; docs/POST.md)",
        default=0,
        min=0,
        soft_max=8,
        max=64,
    )
    annotations["normal_map_method"] = EnumProperty(
        name="Normal Map",
        description="How a tangent-space Normal Map node's normal meets the light",
        items=(
            ("PER_PIXEL", "Per Pixel", "The light and view directions per pixel, as Cycles"),
            (
                "VERTEX_LIGHT_SPACE",
                "Per-Vertex Light Space",
                "Thesis 7.1.3: light and view directions turned into tangent space at the "
                "vertices and interpolated (the first 4 lights; the rest per pixel)",
            ),
        ),
        default="PER_PIXEL",  # no `configured`: it keeps the material's Principled BSDF
    )
    annotations["surface_mapping"] = EnumProperty(
        name="Surface Mapping",
        description="How the material's Displacement output is drawn (docs/SURFACE_DETAIL.md)",
        items=(
            (
                "AUTO",
                "Auto",
                "As Cycles renders its Displacement method: Bump Only as a bump, a displacement "
                "by parallax occlusion mapping",
            ),
            ("NONE", "None", "The Displacement output is not drawn"),
            ("BUMP", "Bump", "The displacement bumps the normal"),
            (
                "PARALLAX",
                "Parallax",
                "Thesis 7.1.4: the uv moved by the height at the pixel along the view (offset "
                "limiting), one lookup; the bump gives the normal",
            ),
            (
                "POM",
                "Parallax Occlusion",
                "Thesis 7.1.5: the view ray marched through the relief (Min to Max Steps and "
                "the Refinement's secant steps), with its own shadows",
            ),
            (
                "EMBOSS",
                "Emboss",
                "Thesis 7.1.1: the height's difference towards each light lights the diffuse "
                "(the normal and the speculars stay)",
            ),
        ),
        default="AUTO",
    )
    annotations.update(_parallax_settings())
    choices = (
        ("diffuse_model", "Diffuse", models.DIFFUSE_MODELS, "LAMBERT"),
        ("specular_model", "Specular", models.SPECULAR_MODELS, "NONE"),
        ("shading_method", "Shading", models.SHADING_METHODS, "PER_PIXEL"),
    )
    annotations["environment_mapping"] = EnumProperty(
        name="Environment",
        items=[(k, label, text) for k, (label, text) in models.ENVIRONMENT_MAPPINGS.items()],
        default="NONE",
        update=configured,
    )
    for name, label, table, default in choices:
        annotations[name] = EnumProperty(
            name=label, items=models.enum_items(table), default=default, update=configured
        )
    for parameter in models.PARAMETERS.values():
        annotations[parameter.name] = _model_property(parameter)
    return type(
        "LucentMaterialSettings",
        (bpy.types.PropertyGroup,),
        {"__annotations__": annotations, "__doc__": "Lucent's lighting models of a material"},
    )


LucentMaterialSettings = _material_settings_class()


class LucentObjectSettings(bpy.types.PropertyGroup):
    shadow_receiver: BoolProperty(
        name="Planar Shadow Receiver",
        description="With planar shadows, casters are projected onto this object's plane",
        default=False,
    )
    lod_mesh: PointerProperty(
        name="Lower Detail",
        type=bpy.types.Mesh,
        description="A mesh drawn instead of the object's own where the object is small on "
        "screen (its faces take the object's material slots)",
    )
    lod_screen_size: FloatProperty(
        name="Below Screen Size",
        description="The lower-detail mesh is drawn where the object's bounding sphere spans "
        "less than this share of the frame's height",
        default=0.1,
        min=0.0,
        max=1.0,
        subtype="FACTOR",
    )


LucentSceneSettings.__annotations__.update(post_settings())

CLASSES = (LucentSceneSettings, LucentMaterialSettings, LucentObjectSettings)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    bpy.types.Scene.lucent = PointerProperty(type=LucentSceneSettings)
    bpy.types.Material.lucent = PointerProperty(type=LucentMaterialSettings)
    bpy.types.Object.lucent = PointerProperty(type=LucentObjectSettings)


def unregister():
    del bpy.types.Object.lucent
    del bpy.types.Material.lucent
    del bpy.types.Scene.lucent
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
