"""The world's shaders: its colour graph along a direction (a bake texel or a camera ray)
and the GGX prefilter of a baked map."""

import gpu

from ..gpu.fullscreen import fullscreen_vertex_stage
from ..shader_sources import join_sources
from ..surface.material_codegen import color_function, texture_sampler
from ..variant import GRAPH_LIBRARY

# The prefilter's GGX samples per texel (filtered importance sampling reads coarser source
# levels for the sparser samples, so a few dozen are smooth; scripts/world_report.py).
PREFILTER_SAMPLES = 1024


def _fullscreen(info):
    fullscreen_vertex_stage(info)
    info.fragment_out(0, "VEC4", "out_color")


def world_color_info(graph, texture_count: int, bake: bool) -> gpu.types.GPUShaderCreateInfo:
    """The world graph per fragment: into the bake's viewport (`bake`) or through the pixel's
    camera ray (behind the scene)."""
    info = gpu.types.GPUShaderCreateInfo()
    _fullscreen(info)
    info.push_constant("VEC4", "world_viewport")
    if bake:
        info.define("LUCENT_WORLD_BAKE", "1")
        # Each image read at the level whose texels the bake's cover (its width over the bake's).
        info.define(
            "ENVIRONMENT_LOD(image)",
            "max(log2(float(mip_base_size(image).x) / world_viewport.z), 0.0)",
        )
    else:
        info.push_constant("MAT4", "world_ray_matrix")
        info.push_constant("FLOAT", "world_background_blur")
        # The look's Blur: a share of the image's mip levels (0 sharp, as Cycles' camera rays).
        info.define(
            "ENVIRONMENT_LOD(image)",
            "world_background_blur * log2(float(mip_base_size(image).x))",
        )
    for slot in range(texture_count):
        info.sampler(slot, "FLOAT_2D", texture_sampler(slot))
    info.fragment_source(
        join_sources(
            [*GRAPH_LIBRARY, "world/world_inputs.glsl"],
            color_function("world_color", graph),
            ["world/world_frag.glsl"],
        )
    )
    return info


def prefilter_info() -> gpu.types.GPUShaderCreateInfo:
    info = gpu.types.GPUShaderCreateInfo()
    _fullscreen(info)
    info.push_constant("VEC4", "world_viewport")
    info.push_constant("FLOAT", "world_roughness")
    info.push_constant("INT", "world_samples")
    info.push_constant("INT", "world_source_level")
    info.sampler(0, "FLOAT_2D", "world_radiance")
    info.fragment_source(
        join_sources(
            [
                "common/guards.glsl",
                "lighting/lights.glsl",
                "common/texture_sampling.glsl",
                "lighting/ggx_sampling.glsl",
                "lighting/world_light.glsl",
                "world/prefilter_frag.glsl",
            ]
        )
    )
    return info
