"""Occlusion culling's GPU passes (hiz_plan.py, core/occlusion_culling.py): the occluders'
depth at each sample's jitter reduced into the Hi-Z level (shaders/surface/hiz_reduce_frag.glsl),
then the level read back and tested against every draw's boxes on the CPU."""

import gpu

from ..gpu.fullscreen import fullscreen_vertex_stage
from ..gpu.readback import read_texture
from ..graph.gpu_passes import GpuPass
from ..occlusion_culling import HIZ_BLOCK, kept_instances, occluded_draws
from ..shader_sources import join_sources
from ..variant import DEPTH_ONLY
from .draws import depth_only, draw_surfaces
from .hiz_plan import HIZ_DEPTH, hiz_level
from .sample_camera import sample_frame


class HiZSamplePass(GpuPass):
    kind = "hiz_sample"

    def execute(self, node, ctx):
        _view_projection, frame_ubo = sample_frame(ctx, node, through_lens=False)
        depth_fb = ctx.framebuffer(depth=HIZ_DEPTH)
        with depth_fb.bind():
            depth_fb.clear(depth=1.0)
            draw_surfaces(ctx, _occluder_draws(ctx), frame_ubo)
        fold = node.level_in >= 0
        shader = self.renderer.shaders.get(("hiz_reduce", fold), lambda: reduce_info(fold))
        level_fb = ctx.framebuffer(colors=(hiz_level(node.level_out),))
        with level_fb.bind():
            shader.bind()
            shader.uniform_sampler("occluder_depth", ctx.texture(HIZ_DEPTH))
            if fold:
                shader.uniform_sampler("earlier_samples", ctx.texture(hiz_level(node.level_in)))
            self.renderer.fullscreen_triangle(shader).draw(shader)
        ctx.draw_calls += 1
        return level_fb


class HiZCullPass(GpuPass):
    kind = "hiz_cull"

    def execute(self, node, ctx):
        level = read_texture(ctx.texture(hiz_level(node.level)), 1)[..., 0]
        plan = ctx.frame.occlusion
        ctx.occluded, hidden_boxes = occluded_draws(plan, level)
        # An instanced draw partly hidden keeps the instances left (FrameContext.shaded_draws).
        ctx.occluded_instances = kept_instances(plan, ctx.frame.draws, ctx.occluded, hidden_boxes)
        ctx.occlusion_stats = {
            "occluders": len(plan.occluders),
            "tested": plan.draw_count,
            "culled": int(ctx.occluded.sum()),
            "instances_culled": int(hidden_boxes.sum()),
        }
        return None


def _occluder_draws(ctx) -> list:
    """The occluders' depth-only draws, made once a frame."""
    draws = ctx._occluder_draws
    if draws is None:
        chosen = [ctx.draws[i] for i in ctx.frame.occlusion.occluders]
        draws = ctx._occluder_draws = depth_only(ctx.renderer, chosen, DEPTH_ONLY)
    return draws


def reduce_info(fold: bool) -> gpu.types.GPUShaderCreateInfo:
    info = gpu.types.GPUShaderCreateInfo()
    fullscreen_vertex_stage(info)
    info.define("HIZ_BLOCK", str(HIZ_BLOCK))
    info.sampler(0, "FLOAT_2D", "occluder_depth")
    if fold:
        info.define("LUCENT_HIZ_FOLD", "1")
        info.sampler(1, "FLOAT_2D", "earlier_samples")
    info.fragment_out(0, "FLOAT", "out_farthest")
    info.fragment_source(join_sources(["surface/hiz_reduce_frag.glsl"]))
    return info
