"""The accumulate pass: a batch of AA sample colours, weighted, into the accumulation target;
the first batch overwrites it, which saves clearing it and blending onto zeros."""

import gpu
from gpu_extras.batch import batch_for_shader

from ..graph.gpu_passes import GpuPass
from .surface_plan import ACCUMULATION, sample_color
from .surface_shader import accumulate_info


class AccumulatePass(GpuPass):
    kind = "accumulate"

    def __init__(self, renderer):
        super().__init__(renderer)
        self._triangle = None  # one full-screen triangle

    def free(self):
        self._triangle = None

    def execute(self, node, ctx):
        shader = self.renderer.shaders.get(
            ("accumulate", node.count), lambda: accumulate_info(node.count)
        )
        if self._triangle is None:
            corners = [(-1.0, -1.0), (3.0, -1.0), (-1.0, 3.0)]
            self._triangle = batch_for_shader(shader, "TRIS", {"corner": corners})
        fb = ctx.framebuffer(colors=(ACCUMULATION,))
        with fb.bind():
            gpu.state.blend_set("NONE" if node.first else "ADDITIVE_PREMULT")
            try:
                shader.bind()
                shader.uniform_float("sample_weight", node.weight)
                for i in range(node.count):
                    shader.uniform_sampler(f"sample_{i}", ctx.texture(sample_color(i)))
                self._triangle.draw(shader)
                ctx.draw_calls += 1
            finally:
                gpu.state.blend_set("NONE")
        return fb
