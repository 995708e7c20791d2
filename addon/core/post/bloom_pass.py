"""The bloom's passes (post_plan.py; shaders/post/bloom_*.glsl; twins in reference/bloom.py)."""

from ..graph.gpu_passes import GpuPass
from .post_shaders import draw_post

_BLUR_AXES = {"x": "ivec2(1, 0)", "y": "ivec2(0, 1)"}


class BloomHighlightsPass(GpuPass):
    kind = "bloom_highlights"

    def execute(self, node, ctx):
        def bind(shader):
            shader.uniform_float("bloom_params", (node.threshold, node.knee, node.maximum, 0.0))
            shader.uniform_int("frame_offset", node.offset)

        return draw_post(
            self,
            ctx,
            node,
            "bloom_highlights_frag.glsl",
            samplers=("frame_color",),
            push=(("VEC4", "bloom_params"), ("IVEC2", "frame_offset")),
            bind=bind,
        )


class BloomDownPass(GpuPass):
    kind = "bloom_down"

    def execute(self, node, ctx):
        defines = (("LUCENT_KARIS", "1"),) if node.karis else ()
        return draw_post(self, ctx, node, "bloom_down_frag.glsl", defines=defines)


class BloomUpPass(GpuPass):
    kind = "bloom_up"

    def execute(self, node, ctx):
        return draw_post(self, ctx, node, "bloom_up_frag.glsl", samplers=("level", "coarser"))


class BloomBoxPass(GpuPass):
    kind = "bloom_box"

    def execute(self, node, ctx):
        return draw_post(self, ctx, node, "bloom_box_frag.glsl")


class BloomBlurPass(GpuPass):
    kind = "bloom_blur"

    def execute(self, node, ctx):
        if node.axis == "2d":
            defines = (("LUCENT_BLUR_2D", "1"),)
        else:
            defines = (("LUCENT_BLUR_AXIS", _BLUR_AXES[node.axis]),)
        return draw_post(self, ctx, node, "bloom_blur_frag.glsl", defines=defines)
