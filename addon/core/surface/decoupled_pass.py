"""Decoupled shading's GPU passes (decoupled_plan.py): the geometry buffer at pixel centres
and at each sample's jitter (the GEOMETRY_BUFFER variant, the outlines' input), and the
resolve of each sample against the shaded centres (shaders/surface/decoupled_resolve_frag.glsl)."""

import gpu

from ..gpu.fullscreen import fullscreen_vertex_stage
from ..graph.gpu_passes import GpuPass
from ..shader_sources import join_sources
from .decoupled_plan import DECOUPLED_CENTRE, DECOUPLED_SAMPLE
from .surface_pass import draw_geometry_buffer
from .surface_plan import ACCUMULATION, SCENE_DEPTH, sample_color

# The resolve's score (decoupled_resolve_frag.glsl): squared pixels from where the sample
# looked, plus these times the relative depth gap and the octahedral normals' distance, so a
# centre on another side of a crease or a step in depth loses to one a pixel farther away.
DECOUPLED_DEPTH_WEIGHT = 10.0
DECOUPLED_FACING_WEIGHT = 2.0


class DecoupledGeometryPass(GpuPass):
    kind = "decoupled_geometry"

    def execute(self, node, ctx):
        return draw_geometry_buffer(ctx, node, DECOUPLED_CENTRE, SCENE_DEPTH)


class DecoupledSamplePass(GpuPass):
    kind = "decoupled_sample"

    def execute(self, node, ctx):
        draw_geometry_buffer(ctx, node, DECOUPLED_SAMPLE, SCENE_DEPTH)
        shader = self.renderer.shaders.get(("decoupled_resolve",), resolve_info)
        fb = ctx.framebuffer(colors=(ACCUMULATION,))
        with fb.bind():
            gpu.state.blend_set("NONE" if node.first else "ADDITIVE_PREMULT")
            try:
                shader.bind()
                shader.uniform_float("sample_offset", node.offset)
                shader.uniform_float("sample_weight", node.weight)
                shader.uniform_sampler("shaded", ctx.texture(sample_color(0)))
                shader.uniform_sampler("centre_geometry", ctx.texture(DECOUPLED_CENTRE))
                shader.uniform_sampler("sample_geometry", ctx.texture(DECOUPLED_SAMPLE))
                self.renderer.fullscreen_triangle(shader).draw(shader)
            finally:
                gpu.state.blend_set("NONE")
        ctx.draw_calls += 1
        return fb


def resolve_info() -> gpu.types.GPUShaderCreateInfo:
    info = gpu.types.GPUShaderCreateInfo()
    fullscreen_vertex_stage(info)
    info.define("DECOUPLED_DEPTH_WEIGHT", repr(DECOUPLED_DEPTH_WEIGHT))
    info.define("DECOUPLED_FACING_WEIGHT", repr(DECOUPLED_FACING_WEIGHT))
    info.push_constant("VEC2", "sample_offset")
    info.push_constant("FLOAT", "sample_weight")
    info.sampler(0, "FLOAT_2D", "shaded")
    info.sampler(1, "FLOAT_2D", "centre_geometry")
    info.sampler(2, "FLOAT_2D", "sample_geometry")
    info.fragment_out(0, "VEC4", "out_color")
    info.fragment_source(
        join_sources(["common/guards.glsl"], "", ["surface/decoupled_resolve_frag.glsl"])
    )
    return info
