"""The frame's last pass (post_plan.py CompositeNode; shaders/post/composite_frag.glsl): the
bloom added, the metered exposure applied, the colour graded."""

from ..gpu.textures import float_texture
from ..graph.gpu_passes import GpuPass
from .post_plan import BLOOM_HIGHLIGHTS, OUTLINE_MASK
from .post_shaders import draw_post


def composite_defines(node) -> list:
    defines = []
    bloom = node.bloom
    if bloom is not None:
        defines.append((f"LUCENT_BLOOM_{bloom.method}", "1"))
        if bloom.method == "DUAL" and bloom.scatter:
            defines.append(("LUCENT_BLOOM_SCATTER", "1"))
    if node.grade != "NONE":
        defines.append((f"LUCENT_GRADE_{node.grade}", "1"))
    if node.outline is not None:
        defines.append(("LUCENT_OUTLINE", "1"))
    return defines


class CompositePass(GpuPass):
    kind = "post_composite"

    def __init__(self, renderer):
        super().__init__(renderer)
        self._lut = (None, None)  # (the LUT's key, its texture)

    def free(self):
        self._lut = (None, None)

    def _lut_texture(self, lut):
        """The LUT image (post_options.LutData) on the GPU, uploaded once per content."""
        if self._lut[0] != lut.key:
            self._lut = (lut.key, float_texture(lut.values))
        return self._lut[1]

    def execute(self, node, ctx):
        bloom = node.bloom
        scatter = bloom is not None and bloom.method == "DUAL" and bloom.scatter
        textures = []  # the samplers after the frame's colour, in unit order
        if bloom is not None:
            textures.append(("bloom_image", ctx.texture(node.bloom_image)))
        if scatter:
            textures.append(("bloom_highlights", ctx.texture(BLOOM_HIGHLIGHTS)))
        if node.outline is not None:
            textures.append(("outline_mask", ctx.texture(OUTLINE_MASK)))
        lut = node.grade == "LUT"
        if lut:
            textures.append(("grade_lut_image", self._lut_texture(node.lut)))

        def bind(shader):
            scale = 2.0**ctx.exposure_ev if node.metered else 1.0
            if bloom is None:
                shader.uniform_float("post_params", (scale, 0.0, 0.0, 1.0))
            else:
                tint = tuple(bloom.strength * c for c in bloom.tint)
                shader.uniform_float("bloom_tint", (*tint, 0.0))
                levels = 1.0 / max(node.bloom_levels, 1)
                params = (scale, bloom.strength, bloom.threshold, levels)
                shader.uniform_float("post_params", params)
                if bloom.method == "DUAL":
                    shader.uniform_int("frame_offset", node.bloom_offset)
            if node.outline is not None:
                shader.uniform_float("outline_color", (*node.outline.color, 1.0))

        return draw_post(
            self,
            ctx,
            node,
            "composite_frag.glsl",
            samplers=("frame_color",),
            textures=textures,
            defines=composite_defines(node),
            push=(
                ("VEC4", "bloom_tint"),
                ("VEC4", "post_params"),
                ("IVEC2", "frame_offset"),
                ("VEC4", "outline_color"),
            ),
            libraries=("common/texture_sampling.glsl", "post/grade_lut.glsl") if lut else (),
            bind=bind,
        )
