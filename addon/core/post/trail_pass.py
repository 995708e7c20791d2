"""The viewport's motion trail (thesis 7.3.1; post_plan.py TrailNode, shaders/post/
trail_frag.glsl): result = previous result * alpha + current frame * (1 - alpha). The pass
keeps the results (two textures, written in turn): its output is one of them, the history of
the next redraw. A first redraw, or one at another size, starts the history afresh."""

import math

import gpu

from ..graph.gpu_passes import GpuPass
from .post_shaders import post_info


def trail_alpha(time_constant: float, fps: float) -> float:
    """The history's weight per frame for an exponential trail of `time_constant` seconds at
    `fps` frames a second: exp(-1 / (fps * time_constant)); 0 without a trail."""
    if time_constant <= 0.0 or fps <= 0.0:
        return 0.0
    return math.exp(-1.0 / (fps * time_constant))


class TrailPass(GpuPass):
    kind = "trail"

    def __init__(self, renderer):
        super().__init__(renderer)
        self._results = []  # [(texture, framebuffer)] x 2
        self._next = 0  # which one this redraw writes
        self._fresh = True  # no history yet

    def free(self):
        self._results = []
        self._fresh = True

    def _targets(self, width, height):
        if (
            not self._results
            or self._results[0][0].width != width
            or (self._results[0][0].height != height)
        ):
            textures = [gpu.types.GPUTexture((width, height), format="RGBA32F") for _ in (0, 1)]
            self._results = [(t, gpu.types.GPUFrameBuffer(color_slots=(t,))) for t in textures]
            self._fresh = True

    def execute(self, node, ctx):
        graph = ctx.graph
        self._targets(graph.width, graph.height)
        texture, fb = self._results[self._next]
        history = self._results[1 - self._next][0]
        alpha = 0.0 if self._fresh else node.alpha
        shader = self.renderer.shaders.get(
            ("trail",),
            lambda: post_info(
                "trail_frag.glsl", ["current", "history"], push=[("FLOAT", "trail_alpha")]
            ),
        )
        with fb.bind():
            gpu.state.viewport_set(0, 0, graph.width, graph.height)
            gpu.state.depth_test_set("NONE")
            gpu.state.blend_set("NONE")
            shader.bind()
            shader.uniform_float("trail_alpha", alpha)
            shader.uniform_sampler("current", ctx.texture(node.reads[0]))
            shader.uniform_sampler("history", history)
            self.renderer.fullscreen_triangle(shader).draw(shader)
        ctx.draw_calls += 1
        ctx.provide(node.writes[0], texture)
        self._next, self._fresh = 1 - self._next, False
        return fb
