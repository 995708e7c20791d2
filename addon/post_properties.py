"""scene.lucent's post-processing settings (read by core/post/post_options.py; drawn by
ui_post.py). Defaults: Blender's Glare node "Bloom" (threshold 1, size 0.5) where it has the
setting; legacy EEVEE's knee 0.5; Unreal's metering percentiles 10 / 90 (docs/POST.md)."""

import bpy
from bpy.props import (
    BoolProperty,
    EnumProperty,
    FloatProperty,
    FloatVectorProperty,
    IntProperty,
    PointerProperty,
)


def post_settings() -> dict:
    return {
        "bloom": BoolProperty(
            name="Bloom",
            description="Spread the light above a threshold around it (docs/POST.md)",
            default=False,
        ),
        "bloom_method": EnumProperty(
            name="Method",
            items=(
                (
                    "DUAL",
                    "Dual Filter",
                    "A 13-tap downsample chain with Karis' average against fireflies and tent "
                    "upsamples (Jimenez 2014, as the compositor's Glare Bloom): its light does "
                    "not depend on the Size",
                ),
                (
                    "THESIS",
                    "Thesis",
                    "The thesis's chain (7.3.3): 1/16 of the area, a 7 x 7 Gaussian, the "
                    "blurred image above the threshold added",
                ),
            ),
            default="DUAL",
        ),
        "bloom_threshold": FloatProperty(
            name="Threshold",
            description="Brightness (the largest of red, green, blue) above which light blooms",
            default=1.0,
            min=0.0,
            soft_max=10.0,
        ),
        "bloom_knee": FloatProperty(
            name="Knee",
            description="Softness of the threshold: the bloom fades in over this share of it "
            "on either side",
            default=0.5,
            min=0.0,
            max=1.0,
            subtype="FACTOR",
        ),
        "bloom_clamp": FloatProperty(
            name="Clamp",
            description="Highest brightness a pixel adds to the bloom (0: no clamp)",
            default=0.0,
            min=0.0,
            soft_max=100.0,
        ),
        "bloom_strength": FloatProperty(
            name="Strength",
            description="Share of the light above the threshold that blooms",
            default=0.1,
            min=0.0,
            soft_max=1.0,
            max=10.0,
        ),
        "bloom_size": FloatProperty(
            name="Size",
            description="How far the bloom reaches, as a share of the frame's smaller side "
            "(the chain's levels: log2 of it in pixels)",
            default=0.5,
            min=0.0,
            max=1.0,
            subtype="FACTOR",
        ),
        "bloom_tint": FloatVectorProperty(
            name="Tint",
            size=3,
            default=(1.0, 1.0, 1.0),
            min=0.0,
            subtype="COLOR",
        ),
        "bloom_blend": EnumProperty(
            name="Blend",
            items=(
                (
                    "SCATTER",
                    "Scatter",
                    "The blooming light is taken from where it was and spread: the frame's "
                    "light is kept",
                ),
                ("ADD", "Add", "The bloom is added on top, as the compositor's Glare node"),
            ),
            default="SCATTER",
        ),
        "bloom_kernel": EnumProperty(
            name="Kernel",
            items=(
                ("SEPARABLE", "Separable", "Two 7-tap passes (the thesis's way; the same image)"),
                ("FULL_2D", "7 x 7", "One 49-tap pass"),
            ),
            default="SEPARABLE",
        ),
        "auto_exposure": BoolProperty(
            name="Auto Exposure",
            description="Expose each frame from its own luminance, before the view transform "
            "(a still frame and each frame of an animation on its own: farm-safe)",
            default=False,
        ),
        "exposure_low_percent": FloatProperty(
            name="Low Percent",
            description="The darkest pixels left out of the metering",
            default=10.0,
            min=0.0,
            max=100.0,
            subtype="PERCENTAGE",
        ),
        "exposure_high_percent": FloatProperty(
            name="High Percent",
            description="Pixels up to this brightness percentile are metered",
            default=90.0,
            min=0.0,
            max=100.0,
            subtype="PERCENTAGE",
        ),
        "exposure_compensation": FloatProperty(
            name="Compensation",
            description="Stops added to the metered exposure",
            default=0.0,
            soft_min=-5.0,
            soft_max=5.0,
        ),
        "exposure_min_ev": FloatProperty(
            name="Min",
            description="The lowest exposure the meter may choose, in stops",
            default=-10.0,
            soft_min=-20.0,
            soft_max=20.0,
        ),
        "exposure_max_ev": FloatProperty(
            name="Max",
            description="The highest exposure the meter may choose, in stops",
            default=10.0,
            soft_min=-20.0,
            soft_max=20.0,
        ),
        "outline": BoolProperty(
            name="Outlines",
            description="Lines where the geometry changes: between objects, at silhouettes "
            "and folds, at creases (docs/POST.md)",
            default=False,
        ),
        "outline_width": FloatProperty(
            name="Width",
            description="Line width in pixels",
            default=1.5,
            min=0.5,
            soft_max=8.0,
            max=16.0,
            subtype="PIXEL",
        ),
        "outline_color": FloatVectorProperty(
            name="Color", size=3, default=(0.0, 0.0, 0.0), min=0.0, subtype="COLOR"
        ),
        "outline_objects": BoolProperty(
            name="Objects", description="Lines between objects and the background", default=True
        ),
        "outline_depth": BoolProperty(
            name="Depth",
            description="Lines where a surface's depth jumps off its tangent plane "
            "(silhouettes, folds)",
            default=True,
        ),
        "outline_depth_threshold": FloatProperty(
            name="Depth Threshold",
            description="The jump, as a share of the depth, that makes a line",
            default=0.02,
            min=0.0001,
            soft_max=0.2,
        ),
        "outline_creases": BoolProperty(
            name="Creases", description="Lines where the normal turns sharply", default=True
        ),
        "outline_crease_angle": FloatProperty(
            name="Crease Angle",
            description="Normals further apart than this make a line",
            default=0.7853981633974483,
            min=0.0,
            max=3.141592653589793,
            subtype="ANGLE",
        ),
        "dof_method": EnumProperty(
            name="Method",
            description="How the camera's depth of field is drawn",
            items=(
                (
                    "ACCUMULATE",
                    "Accumulate",
                    "Each render sample through another point of the lens: exact as the samples "
                    "grow (a sample each)",
                ),
                (
                    "GATHER",
                    "Gather",
                    "One frame through the lens's centre, blurred by each pixel's circle of "
                    "confusion in a foreground and a background layer: fast, approximate at "
                    "occlusion edges",
                ),
            ),
            default="ACCUMULATE",
        ),
        "dof_gather_points": IntProperty(
            name="Points",
            description="Points of the aperture each pixel gathers",
            default=48,
            min=4,
            soft_max=256,
            max=1024,
        ),
        "dof_max_size": FloatProperty(
            name="Max Size",
            description="The largest circle of confusion gathered, in pixels (larger blurs "
            "are clamped to it)",
            default=32.0,
            min=1.0,
            soft_max=128.0,
            max=512.0,
            subtype="PIXEL",
        ),
        "motion_blur_method": EnumProperty(
            name="Method",
            description="How Motion Blur is drawn in final renders",
            items=(
                (
                    "ACCUMULATE",
                    "Accumulate",
                    "The scene drawn at Steps times within the shutter: object, camera and "
                    "deformation motion, exact as the steps grow",
                ),
                (
                    "RECONSTRUCT",
                    "Reconstruct",
                    "One frame, blurred along each pixel's motion over the shutter (McGuire "
                    "et al. 2012): object and camera motion, fast, approximate where motions "
                    "cross",
                ),
            ),
            default="ACCUMULATE",
        ),
        "motion_samples": IntProperty(
            name="Samples",
            description="Points along the motion each pixel gathers",
            default=15,
            min=3,
            soft_max=63,
            max=255,
        ),
        "motion_max_blur": IntProperty(
            name="Max Blur",
            description="The longest blur, in pixels either side (longer motions are "
            "clamped to it)",
            default=32,
            min=2,
            soft_max=128,
            max=512,
            subtype="PIXEL",
        ),
        "motion_trail": BoolProperty(
            name="Viewport Trail",
            description="Thesis 7.3.1's motion blur for animation preview in the viewport: "
            "each redraw mixes in the previous one (not in final renders)",
            default=False,
        ),
        "motion_trail_time": FloatProperty(
            name="Trail Time",
            description="The trail's time constant: a redraw's weight falls to 1/e after this "
            "long, at the scene's frame rate",
            default=0.05,
            min=0.0,
            soft_max=1.0,
            subtype="TIME_ABSOLUTE",
            unit="TIME_ABSOLUTE",
        ),
        "exposure_speed_up": FloatProperty(
            name="Speed Up",
            description="Viewport playback: how fast the exposure adapts from a dark to a "
            "bright scene (per second; final renders expose each frame on its own)",
            default=3.0,
            min=0.0,
            soft_max=20.0,
        ),
        "exposure_speed_down": FloatProperty(
            name="Speed Down",
            description="Viewport playback: how fast the exposure adapts from a bright to a "
            "dark scene (per second)",
            default=1.0,
            min=0.0,
            soft_max=20.0,
        ),
        "color_grade": EnumProperty(
            name="Color Grade",
            description="A tone applied to the exposed frame before the view transform",
            items=(
                ("NONE", "None", ""),
                ("GREYSCALE", "Greyscale", "Luminance only (Rec. 709 weights)"),
                ("SEPIA", "Sepia", "The classic sepia tone"),
                ("LUT", "LUT Image", "A LUT image: a strip of N slices of N x N (N^2 x N)"),
            ),
            default="NONE",
        ),
        "color_grade_lut": PointerProperty(
            name="LUT",
            type=bpy.types.Image,
            description="A LUT strip (N^2 x N: 256 x 16, 1024 x 32), applied to the "
            "sRGB-encoded colour clamped to [0, 1]",
        ),
    }
