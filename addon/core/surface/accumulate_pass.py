"""The accumulate pass: a batch of AA sample colours, weighted, into the accumulation target;
the first batch overwrites it, which saves clearing it and blending onto zeros."""

import gpu

from ..graph.gpu_passes import GpuPass
from .surface_plan import ACCUMULATION, group_accumulation, group_sample, sample_color
from .surface_shader import accumulate_info


class AccumulatePass(GpuPass):
    kind = "accumulate"

    def execute(self, node, ctx):
        if node.group < 0:
            output, source = ACCUMULATION, sample_color
        else:  # a light group's (core/light_groups.py)
            output, source = group_accumulation(node.group), lambda i: group_sample(node.group, i)
        fb = ctx.framebuffer(colors=(output,))
        sources = [ctx.texture(source(i)) for i in range(node.count)]
        draw_weighted_sum(self.renderer, fb, sources, node.weight, add=not node.first)
        ctx.draw_calls += 1
        return fb


def draw_weighted_sum(renderer, framebuffer, sources, weight: float, *, add: bool):
    """`weight` times the sum of the `sources` textures into `framebuffer`, over what it holds
    (`add`, additive blending) or in its place; one full-screen draw (the viewport's running
    sum uses it too: viewport_progress.py)."""
    count = len(sources)
    shader = renderer.shaders.get(("accumulate", count), lambda: accumulate_info(count))
    with framebuffer.bind():
        gpu.state.blend_set("ADDITIVE_PREMULT" if add else "NONE")
        try:
            shader.bind()
            shader.uniform_float("sample_weight", weight)
            for i, source in enumerate(sources):
                shader.uniform_sampler(f"sample_{i}", source)
            renderer.fullscreen_triangle(shader).draw(shader)
        finally:
            gpu.state.blend_set("NONE")
