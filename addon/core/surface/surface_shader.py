"""GPUShaderCreateInfo of a SurfaceVariant (every binding, varying and source from the
variant, nothing decided here) and of the accumulate pass."""

import gpu

from ..blocks import FRAME, INSTANCES, LIGHTS, MATERIAL, SHADOW
from ..gpu.fullscreen import fullscreen_vertex_stage
from ..limits import MIP_LOD_BIAS_PER_SAMPLES
from ..shader_sources import join_sources
from ..variant import SurfaceVariant, accumulate_glsl

_TYPEDEFS = {
    "FrameBlock": FRAME,
    "LightBlock": LIGHTS,
    "MaterialBlock": MATERIAL,
    "ShadowBlock": SHADOW,
    "InstanceBlock": INSTANCES,
}


def surface_info(variant: SurfaceVariant) -> gpu.types.GPUShaderCreateInfo:
    iface = gpu.types.GPUStageInterfaceInfo("lucent_surface_iface")
    for interpolation, glsl_type, name in variant.varyings():
        getattr(iface, interpolation)(glsl_type, name)
    info = gpu.types.GPUShaderCreateInfo()
    for name, value in variant.defines().items():
        info.define(name, value)
    # A pixel's AA samples each read a footprint sqrt(samples) times smaller (texture_sampling.glsl).
    info.define(
        "MIP_LOD_BIAS", f"({MIP_LOD_BIAS_PER_SAMPLES} * log2(max(frame_block.sample_info.y, 1.0)))"
    )
    for location, (glsl_type, name) in enumerate(variant.vertex_inputs()):
        info.vertex_in(location, glsl_type, name)
    info.vertex_out(iface)
    # Per draw: model and normal matrices (112 bytes, within the portable 128 of Vulkan);
    # an instanced draw's come from its InstanceBlock.
    if not variant.instanced:
        info.push_constant("MAT4", "model_matrix")
        if not variant.crypto_buffer:  # the ids read no normal (surface_vert.glsl)
            info.push_constant("MAT3", "normal_matrix")
    if variant.geometry_buffer:
        info.push_constant("INT", "object_id")  # the instance: outlines between objects
    if variant.data_buffer:
        info.push_constant("VEC2", "pass_indices")  # the object's and material's Pass Index
    if variant.crypto_buffer:
        info.push_constant("VEC3", "crypto_ids")  # the object's, material's and asset's
    if variant.alpha == "HASHED":
        info.push_constant("INT", "alpha_seed")  # the instance: decorrelates objects' hashes
    blocks = variant.uniform_blocks()
    # One typedef_source call: a second one replaces the first.
    info.typedef_source("".join(_TYPEDEFS[struct].typedef() for _b, struct, _n in blocks))
    for binding, struct, name in blocks:
        info.uniform_buf(binding, struct, name)
    for unit, sampler_type, name in variant.samplers():
        info.sampler(unit, sampler_type, name)
    for location, (glsl_type, name) in enumerate(variant.fragment_outputs()):
        info.fragment_out(location, glsl_type, name)
    if variant.writes_parallax_depth and hasattr(info, "depth_write"):  # Blender 4.5+
        info.depth_write("ANY")
        info.define("LUCENT_PARALLAX_DEPTH", "1")  # parallax.glsl: the displaced point's depth
    library, after = variant.library(), variant.after_generated()
    generated, generated_after = variant.generated_glsl(), variant.generated_after_glsl()
    prelude = variant.parallax_prelude()
    for stage, main in (
        (info.vertex_source, "surface_vert"),
        (info.fragment_source, "surface_frag"),
    ):
        stage(
            prelude
            + join_sources(library, generated, [*after], generated_after)
            + join_sources([f"surface/{main}.glsl"])
        )
    return info


def accumulate_info(count: int) -> gpu.types.GPUShaderCreateInfo:
    info = gpu.types.GPUShaderCreateInfo()
    fullscreen_vertex_stage(info)
    info.push_constant("FLOAT", "sample_weight")
    for i in range(count):
        info.sampler(i, "FLOAT_2D", f"sample_{i}")
    info.fragment_out(0, "VEC4", "out_color")
    info.fragment_source(join_sources([], accumulate_glsl(count), ["surface/accumulate_frag.glsl"]))
    return info
