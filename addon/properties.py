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
            ("PCSS", "PCSS", "Penumbra from the light's radius (radius 0: hard shadows)"),
        ),
        default="PCF",
    )
    shadow_map_size: EnumProperty(
        name="Map Size",
        items=[(str(s), str(s), f"{s} x {s} texels per map") for s in (512, 1024, 2048, 4096)],
        default="2048",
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
        description="Jittered sub-pixel samples per viewport redraw",
        default=8,
        min=1,
        soft_max=32,
        max=1024,
    )


def _configured(self, _context):
    """Setting any model parameter (from the UI or a script) makes these settings the
    material's, instead of the mapping from its Principled BSDF."""
    if not self.use_lucent_settings:
        self.use_lucent_settings = True


DIFFUSE_MODELS = (
    ("LAMBERT", "Lambert", "Ideal diffuse: albedo / pi (Lambert 1760)"),
    ("OREN_NAYAR", "Oren-Nayar", "Rough diffuse surfaces (Oren & Nayar 1994)"),
    ("MINNAERT", "Minnaert", "Darkened limb, e.g. velvet or the Moon (Minnaert 1941)"),
)
SPECULAR_MODELS = (
    ("NONE", "None", "No highlight"),
    ("PHONG", "Phong", "(R.V)^n (Phong 1975)"),
    ("BLINN_PHONG", "Blinn-Phong", "(N.H)^n (Blinn 1977)"),
    ("SCHLICK", "Schlick", "Rational approximation of (R.V)^n (Schlick 1994)"),
    ("WARD_ISO", "Ward Isotropic", "Gaussian lobe of width sigma (Ward 1992)"),
    ("WARD_ANISO", "Ward Anisotropic", "Elliptic lobe, sigma x and y (Ward 1992)"),
)
SHADING_METHODS = (
    ("FLAT", "Flat", "One lighting evaluation per triangle, with its face normal"),
    ("GOURAUD", "Gouraud", "Lighting per vertex, colours interpolated"),
    ("PER_PIXEL", "Per Pixel", "Normals interpolated, lighting per pixel (Phong shading)"),
    ("HYBRID", "Hybrid", "Diffuse per vertex, specular per pixel"),
)


class LucentMaterialSettings(bpy.types.PropertyGroup):
    use_lucent_settings: BoolProperty(
        name="Lucent Models",
        description="Use these models and parameters; off: mapped from the Principled BSDF "
        "(Lambert diffuse, energy-normalised Blinn-Phong from Roughness and Specular IOR Level)",
        default=False,
    )
    diffuse_model: EnumProperty(
        name="Diffuse", items=DIFFUSE_MODELS, default="LAMBERT", update=_configured
    )
    specular_model: EnumProperty(
        name="Specular", items=SPECULAR_MODELS, default="NONE", update=_configured
    )
    shading_method: EnumProperty(
        name="Shading", items=SHADING_METHODS, default="PER_PIXEL", update=_configured
    )
    diffuse_weight: FloatProperty(
        name="Diffuse Weight", default=1.0, min=0.0, soft_max=1.0, max=10.0, update=_configured
    )
    specular_weight: FloatProperty(
        name="Specular Weight", default=0.5, min=0.0, soft_max=1.0, max=10.0, update=_configured
    )
    specular_color: FloatVectorProperty(
        name="Specular Color",
        subtype="COLOR",
        size=3,
        default=(1.0, 1.0, 1.0),
        min=0.0,
        soft_max=1.0,
        update=_configured,
    )
    roughness: FloatProperty(
        name="Roughness",
        description="Oren-Nayar sigma (radians)",
        default=0.3,
        min=0.0,
        soft_max=1.0,
        max=10.0,
        update=_configured,
    )
    minnaert_m: FloatProperty(
        name="Darkening",
        description="Minnaert exponent m (1: Lambert)",
        default=1.0,
        min=0.0,
        soft_max=2.0,
        max=4.0,
        update=_configured,
    )
    exponent: FloatProperty(
        name="Exponent",
        description="Specular exponent n",
        default=50.0,
        min=0.0,
        soft_max=1000.0,
        max=10000.0,
        update=_configured,
    )
    ward_sigma: FloatProperty(
        name="Sigma",
        description="Ward lobe width (RMS slope)",
        default=0.2,
        min=1e-4,
        soft_max=1.0,
        max=10.0,
        update=_configured,
    )
    ward_sigma_x: FloatProperty(
        name="Sigma X", default=0.1, min=1e-4, soft_max=1.0, max=10.0, update=_configured
    )
    ward_sigma_y: FloatProperty(
        name="Sigma Y", default=0.3, min=1e-4, soft_max=1.0, max=10.0, update=_configured
    )
    anisotropy_direction: FloatVectorProperty(
        name="Direction",
        description="Object-space direction; the tangent is N x direction",
        size=3,
        default=(0.0, 0.0, 1.0),
        subtype="DIRECTION",
        update=_configured,
    )
    ward_exact: BoolProperty(
        name="Exact Exponent",
        description="Ward's exact exponent; off: the thesis's cheaper approximation",
        default=True,
        update=_configured,
    )
    per_vertex_half_vector: BoolProperty(
        name="Half Vector per Vertex",
        description="Blinn-Phong's H computed per vertex and interpolated (the thesis's cheaper "
        "form, first 4 lights); off: exact per pixel",
        default=False,
        update=_configured,
    )
    energy_normalized: BoolProperty(
        name="Energy Normalized",
        description="Scale Phong/Blinn-Phong so the lobe conserves energy ((n+2)/2pi, (n+8)/8pi)",
        default=False,
        update=_configured,
    )


class LucentObjectSettings(bpy.types.PropertyGroup):
    shadow_receiver: BoolProperty(
        name="Planar Shadow Receiver",
        description="With planar shadows, casters are projected onto this object's plane",
        default=False,
    )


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
