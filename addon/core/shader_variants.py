"""The create-infos of Lucent's shaders: which library files and defines each variant uses."""

import gpu

from .light_block import TYPEDEF as LIGHT_TYPEDEF
from .shader_library import join_sources

# Per AA sample: the camera, jittered.
FRAME_TYPEDEF = "struct FrameBlock {\n  mat4 view_matrix;\n  mat4 view_projection_matrix;\n};\n"

SURFACE_FRAGMENT_LIBRARY = ("guards.glsl", "lights.glsl", "diffuse.glsl", "texture_sampling.glsl")


# Frames with at most this many lights get a surface shader with the light loop unrolled.
STATIC_LIGHTS_MAX = 16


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
    info = gpu.types.GPUShaderCreateInfo()
    for name in defines:
        info.define(name, "1")
    if light_kinds is not None:
        info.define("LUCENT_STATIC_LIGHTS", "1")
        lights = " ".join(f"LUCENT_LIGHT({i}, {kind})" for i, kind in enumerate(light_kinds))
        info.define("LUCENT_LIGHT_LIST", lights)
    info.vertex_in(0, "VEC3", "position")
    info.vertex_in(1, "VEC3", "normal")
    info.vertex_in(2, "VEC2", "uv")
    info.vertex_out(iface)
    # Per draw: 128 bytes of push constants, the portable minimum (Vulkan).
    info.push_constant("MAT4", "model_matrix")
    info.push_constant("MAT3", "normal_matrix")
    info.push_constant("VEC4", "base_color")
    info.typedef_source(FRAME_TYPEDEF + LIGHT_TYPEDEF)
    info.uniform_buf(0, "FrameBlock", "frame_block")
    info.uniform_buf(1, "LightBlock", "light_block")
    if "LUCENT_BASE_TEXTURE" in defines:
        info.sampler(0, "FLOAT_2D", "base_texture")
    info.fragment_out(0, "VEC4", "out_color")
    if camera_depth:
        info.fragment_out(1, "FLOAT", "out_depth")
    info.vertex_source(join_sources(["surface_vert.glsl"]))
    info.fragment_source(join_sources([*SURFACE_FRAGMENT_LIBRARY, "surface_frag.glsl"]))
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
