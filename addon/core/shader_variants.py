"""The create-infos of Lucent's shaders: which library files and defines each variant uses."""

import gpu

from .light_block import TYPEDEF as LIGHT_TYPEDEF
from .shader_library import join_sources

# Per AA sample: the camera, jittered.
FRAME_TYPEDEF = "struct FrameBlock {\n  mat4 view_matrix;\n  mat4 view_projection_matrix;\n};\n"

SURFACE_FRAGMENT_LIBRARY = ("guards.glsl", "lights.glsl", "diffuse.glsl", "texture_sampling.glsl")


def surface_info(defines: tuple) -> gpu.types.GPUShaderCreateInfo:
    iface = gpu.types.GPUStageInterfaceInfo("lucent_surface_iface")
    iface.smooth("VEC3", "v_world_position")
    iface.smooth("VEC3", "v_normal")
    iface.smooth("VEC2", "v_uv")
    iface.smooth("FLOAT", "v_depth")
    info = gpu.types.GPUShaderCreateInfo()
    for name in defines:
        info.define(name, "1")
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
    info.fragment_out(1, "FLOAT", "out_depth")
    info.vertex_source(join_sources(["surface_vert.glsl"]))
    info.fragment_source(join_sources([*SURFACE_FRAGMENT_LIBRARY, "surface_frag.glsl"]))
    return info


def accumulate_info() -> gpu.types.GPUShaderCreateInfo:
    info = gpu.types.GPUShaderCreateInfo()
    info.vertex_in(0, "VEC2", "corner")
    info.push_constant("FLOAT", "sample_weight")
    info.sampler(0, "FLOAT_2D", "sample_color")
    info.fragment_out(0, "VEC4", "out_color")
    info.vertex_source(join_sources(["fullscreen_vert.glsl"]))
    info.fragment_source(join_sources(["accumulate_frag.glsl"]))
    return info
