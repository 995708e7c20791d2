"""The create-infos of Lucent's shaders: which library files and defines each variant uses."""

import gpu

from .light_block import TYPEDEF as LIGHT_TYPEDEF
from .material_block import TYPEDEF as MATERIAL_TYPEDEF
from .shader_library import join_sources
from .shadow_maps import SHADOW_TYPEDEF

# Per AA sample: the camera, jittered; the eye for view-dependent models.
FRAME_TYPEDEF = """struct FrameBlock {
  mat4 view_matrix;
  mat4 view_projection_matrix;
  vec4 camera_position; /* w: 1 perspective, 0 orthographic */
  vec4 camera_forward;
};
"""

# Frames with at most this many lights get a surface shader with the light loop unrolled.
STATIC_LIGHTS_MAX = 16

# Lights whose Blinn-Phong half vector can be interpolated from the vertices (one varying
# each); further lights use the exact per-pixel H.
VERTEX_HALF_MAX = 4

PER_VERTEX_SHADING = ("LUCENT_SHADING_GOURAUD", "LUCENT_SHADING_HYBRID", "LUCENT_SHADING_FLAT")


# The function files the surface shader builds on (the probe tests compile exactly these).
SURFACE_FRAGMENT_LIBRARY = ("guards.glsl", "lights.glsl", "diffuse.glsl", "texture_sampling.glsl")


def _library(defines) -> list:
    """The shaders/ files a surface variant needs, in dependency order."""
    if "LUCENT_HOLDOUT" in defines:
        return ["guards.glsl"]
    files = list(SURFACE_FRAGMENT_LIBRARY)
    if any(d.startswith("LUCENT_SPECULAR_") for d in defines):
        files.append("specular.glsl")
    if "LUCENT_SHADOWS" in defines:
        files += ["shadow_math.glsl", "shadows.glsl"]
    return [*files, "shading.glsl"]


def surface_info(defines: tuple, light_kinds: tuple | None = None) -> gpu.types.GPUShaderCreateInfo:
    """`light_kinds`: the frame's light kind codes in light-block order. With them the light
    loop is unrolled and each light's kind is a constant, so a light runs only its own kind's
    code; a GPU without real branching (llvmpipe) otherwise runs every kind for every light."""
    iface = gpu.types.GPUStageInterfaceInfo("lucent_surface_iface")
    iface.smooth("VEC3", "v_world_position")
    iface.smooth("VEC3", "v_normal")
    iface.smooth("VEC2", "v_uv")
    camera_depth = "LUCENT_CAMERA_DEPTH" in defines  # the depth pass's second output
    if camera_depth:
        iface.smooth("FLOAT", "v_depth")
    # Lighting from the vertex stage: interpolated (Gouraud, hybrid) or one per triangle.
    interpolate = iface.flat if "LUCENT_SHADING_FLAT" in defines else iface.smooth
    if any(d in defines for d in PER_VERTEX_SHADING):
        interpolate("VEC3", "v_diffuse_light")
        if "LUCENT_SHADING_HYBRID" not in defines:
            interpolate("VEC3", "v_specular_light")
    if "LUCENT_VERTEX_HALF_VECTOR" in defines:
        for i in range(VERTEX_HALF_MAX):
            iface.smooth("VEC3", f"v_half_{i}")
    info = gpu.types.GPUShaderCreateInfo()
    for define in defines:
        name, _, value = define.partition("=")
        info.define(name, value or "1")
    if light_kinds is not None:
        info.define("LUCENT_STATIC_LIGHTS", "1")
        lights = " ".join(f"LUCENT_LIGHT({i}, {kind})" for i, kind in enumerate(light_kinds))
        info.define("LUCENT_LIGHT_LIST", lights)
    info.vertex_in(0, "VEC3", "position")
    info.vertex_in(1, "VEC3", "normal")
    info.vertex_in(2, "VEC2", "uv")
    if "LUCENT_SHADING_FLAT" in defines:
        info.vertex_in(3, "VEC3", "face_normal")
    info.vertex_out(iface)
    # Per draw: model and normal matrices (112 bytes, within the portable 128 of Vulkan).
    info.push_constant("MAT4", "model_matrix")
    info.push_constant("MAT3", "normal_matrix")
    # One typedef_source call: a second one replaces the first.
    shadow_typedef = SHADOW_TYPEDEF if "LUCENT_SHADOWS" in defines else ""
    info.typedef_source(FRAME_TYPEDEF + LIGHT_TYPEDEF + MATERIAL_TYPEDEF + shadow_typedef)
    info.uniform_buf(0, "FrameBlock", "frame_block")
    if "LUCENT_HOLDOUT" not in defines:
        info.uniform_buf(1, "LightBlock", "light_block")
        info.uniform_buf(2, "MaterialBlock", "material_block")
    if "LUCENT_BASE_TEXTURE" in defines:
        info.sampler(0, "FLOAT_2D", "base_texture")
    if "LUCENT_SHADOWS" in defines:
        info.uniform_buf(3, "ShadowBlock", "shadow_block")
        info.sampler(1, "FLOAT_2D_ARRAY", "shadow_atlas")
    for slot, _ in enumerate(d for d in defines if d.startswith("LUCENT_MASK_LIGHT_")):
        info.sampler(2 + slot, "FLOAT_2D", f"shadow_mask_{slot}")
    info.fragment_out(0, "VEC4", "out_color")
    if camera_depth:
        info.fragment_out(1, "FLOAT", "out_depth")
    library = _library(defines)
    info.vertex_source(join_sources([*library, "surface_vert.glsl"]))
    info.fragment_source(join_sources([*library, "surface_frag.glsl"]))
    return info


def accumulate_info(count: int) -> gpu.types.GPUShaderCreateInfo:
    info = gpu.types.GPUShaderCreateInfo()
    info.define("LUCENT_SAMPLE_COUNT", str(count))
    info.vertex_in(0, "VEC2", "corner")
    info.push_constant("FLOAT", "sample_weight")
    for i in range(count):
        info.sampler(i, "FLOAT_2D", f"sample_{i}")
    info.fragment_out(0, "VEC4", "out_color")
    info.vertex_source(join_sources(["fullscreen_vert.glsl"]))
    info.fragment_source(join_sources(["accumulate_frag.glsl"]))
    return info
